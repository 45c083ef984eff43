//! One manoeuvre on one vehicle: the steer scale, the turn direction, the
//! controller (on in the SIS and the straight run) and the integration
//! settings, an optional lateral impact, runnable at any entrance speed.

use super::body::{Loading, Plant};
use super::body_contact::{BodyContactData, BodyContacts};
use super::data::{DynamicsFile, ManoeuvreData, Vehicle};
use super::error::VehicleError;
use super::impact::SideImpact;
use super::road::{Pothole, PotholeSpec, Road, Side};
use super::run::{simulate, Lift, Run, RunOptions};
use super::steer::{Manoeuvre, Program, SteerScale};

/// Entrance speeds above this are refused, m/s (the vehicle's top speed is 15.3).
pub const MAX_SPEED_M_S: f64 = 40.0;

/// A manoeuvre ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub vehicle: Vehicle,
    pub manoeuvre: Manoeuvre,
    pub data: ManoeuvreData,
    pub scale: SteerScale,
    /// −1: first steer to the right (the paper); +1: mirror image.
    pub sense: f64,
    pub step_s: f64,
    pub record_interval_s: f64,
    /// Body–road contacts after a lift (None: wheels only).
    pub body: Option<BodyContacts>,
    /// A lateral impact pulse on the body (None: none).
    pub impact: Option<SideImpact>,
    /// The road under the tyres.
    pub road: Road,
}

/// Checks an entrance speed: finite, above 0 and at most [`MAX_SPEED_M_S`].
pub fn check_speed(speed: f64) -> Result<(), VehicleError> {
    if speed.is_finite() && speed > 0.0 && speed <= MAX_SPEED_M_S {
        Ok(())
    } else {
        Err(VehicleError::request(
            "speed",
            speed,
            format!("entrance speed must be above 0 and at most {MAX_SPEED_M_S} m/s"),
        ))
    }
}

impl Scenario {
    /// The paper's right-hand manoeuvre with the file's settings.
    pub fn new(
        file: &DynamicsFile,
        vehicle: Vehicle,
        manoeuvre: Manoeuvre,
        scale: SteerScale,
    ) -> Self {
        Scenario {
            vehicle,
            manoeuvre,
            data: file.manoeuvres.clone(),
            scale,
            sense: -1.0,
            step_s: file.integration.step_s,
            record_interval_s: file.integration.record_interval_s,
            body: None,
            impact: None,
            road: Road::Level,
        }
    }

    /// The same manoeuvre with the lateral impact `impact`, which must end
    /// before the manoeuvre does.
    pub fn with_impact(mut self, impact: SideImpact) -> Result<Self, VehicleError> {
        let end = self.program().end_s;
        if impact.end_s() >= end {
            return Err(VehicleError::request(
                "impact-time",
                impact.start_s,
                format!(
                    "the pulse must end before the {} manoeuvre does at {end} s",
                    self.manoeuvre.name()
                ),
            ));
        }
        self.impact = Some(impact);
        Ok(self)
    }

    /// The same manoeuvre with the body–road contacts of `data`.
    pub fn with_body_contacts(mut self, data: &BodyContactData) -> Self {
        self.body = Some(BodyContacts::new(
            data,
            self.vehicle.cg_to_rear_m,
            self.vehicle.cg_height_m,
        ));
        self
    }

    /// The pothole of `spec` on the path its rear wheel follows at entrance
    /// speed `speed` on the level road (`Side::Inner`: the wheel on the
    /// inside of the first steer), by default where it is at the steer's
    /// last knot (the end of the 1 s lead-in for a straight run).
    pub fn place_pothole(&self, spec: &PotholeSpec, speed: f64) -> Result<Pothole, VehicleError> {
        spec.check(self.vehicle.rolling_radius_m)?;
        let level = Scenario {
            road: Road::Level,
            ..self.clone()
        };
        let run = level.run(speed)?;
        // Corners: front, rear left, rear right; the first steer turns to `sense`.
        let left_inside = self.sense > 0.0;
        let corner = match (spec.side, left_inside) {
            (Side::Inner, true) | (Side::Outer, false) => 1,
            _ => 2,
        };
        let default_s = self.program().last_knot_s().max(self.data.sis_delay_s);
        spec.place(&run, &self.vehicle.corners[corner].position, default_s)
    }

    /// The steer program.
    pub fn program(&self) -> Program {
        Program::new(self.manoeuvre, &self.data, self.scale, self.sense)
    }

    /// The plant at entrance speed `speed` (the controller holds it in the SIS).
    pub fn plant(&self, speed: f64) -> Plant<'_> {
        Plant {
            vehicle: &self.vehicle,
            loading: Loading {
                impact: self.impact,
                road: self.road,
                ..Loading::level(self.vehicle.gravity_m_s2)
            },
            target_speed: matches!(self.manoeuvre, Manoeuvre::Sis | Manoeuvre::Straight)
                .then_some(speed),
            body: self.body.as_ref(),
        }
    }

    /// Runs at entrance speed `speed`, recording samples, through the whole
    /// manoeuvre and, after a lift, on until its outcome is decided.
    pub fn run(&self, speed: f64) -> Result<Run, VehicleError> {
        self.run_recording(speed, Some(self.record_interval_s))
    }

    /// [`Self::run`] keeping no samples (a map needs the outcome alone).
    pub fn outcome(&self, speed: f64) -> Result<Run, VehicleError> {
        self.run_recording(speed, None)
    }

    fn run_recording(&self, speed: f64, record: Option<f64>) -> Result<Run, VehicleError> {
        check_speed(speed)?;
        let options = RunOptions {
            step_s: self.step_s,
            record_interval_s: record,
            stop_at_lift: false,
        };
        simulate(
            &self.plant(speed),
            self.program(),
            speed,
            options,
            self.manoeuvre.name(),
        )
    }

    /// The first wheel lift at entrance speed `speed`, if any (no recording;
    /// the run stops at the lift).
    pub fn lift(&self, speed: f64) -> Result<Option<Lift>, VehicleError> {
        check_speed(speed)?;
        let options = RunOptions {
            step_s: self.step_s,
            record_interval_s: None,
            stop_at_lift: true,
        };
        let run = simulate(
            &self.plant(speed),
            self.program(),
            speed,
            options,
            self.manoeuvre.name(),
        )?;
        Ok(run.lift)
    }
}
