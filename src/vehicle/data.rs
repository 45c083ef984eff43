//! The vehicle data file (`vehicle_geometry/three_wheeler/dynamics.toml`):
//! serde schema, range checks naming file, field and value, and the resolved
//! [`Vehicle`] of one occupant configuration.

use super::error::VehicleError;
use super::tyre::MagicFormula;
use crate::model::ModelError;
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Geometry shared by every configuration.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    pub wheelbase_m: f64,
    pub track_m: f64,
    pub rolling_radius_m: f64,
    pub gravity_m_s2: f64,
}

/// Equivalent corner springs and dampers.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    pub front_rate_n_m: f64,
    pub rear_rate_n_m: f64,
    pub front_damping_n_s_m: f64,
    pub rear_damping_n_s_m: f64,
}

/// Tyre data: magic-formula lateral coefficients and longitudinal terms.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreData {
    pub fz0_n: f64,
    pub pdy1: f64,
    pub pdy2: f64,
    pub pcy1: f64,
    pub pky1: f64,
    pub pky2: f64,
    pub pey1: f64,
    pub pey2: f64,
    pub front_cornering_scale: f64,
    pub mu_x: f64,
    pub rolling_resistance: f64,
    pub low_speed_m_s: f64,
    pub smoothing_m_s: f64,
}

/// Which lever turns yaw rate into rear-wheel speeds in the controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerArm {
    /// √(b² + c²), as printed in the paper.
    Paper,
    /// c = t/2, the exact rolling kinematics.
    HalfTrack,
}

/// The speed controller of the slowly increasing steer.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerData {
    pub gain_n_m_per_m_s: f64,
    pub arm: ControllerArm,
}

/// When the road-edge-recovery countersteer starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TriggerMode {
    /// Roll rate (in the sense of the first roll) first reaches ≥ threshold.
    AtLeast,
    /// Roll rate first falls to ≤ threshold (NHTSA's fishhook, near peak roll).
    AtMost,
}

/// Manoeuvre timing, steer scaling and the entrance-speed search.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManoeuvreData {
    pub sis_delay_s: f64,
    pub sis_ramp_s: f64,
    pub sis_hold_s: f64,
    pub sis_return_s: f64,
    pub sis_end_s: f64,
    pub sis_speed_m_s: f64,
    pub headline_sis_steer_deg: f64,
    pub table_sis_steer_deg: f64,
    pub headline_a_deg: f64,
    pub j_turn_steer_factor: f64,
    pub j_turn_rate_factor: f64,
    pub j_turn_end_s: f64,
    pub rer_steer_factor: f64,
    pub rer_rate_factor: f64,
    pub rer_trigger_deg_s: f64,
    pub rer_trigger: TriggerMode,
    pub rer_hold_s: f64,
    pub rer_end_s: f64,
    pub search_start_m_s: f64,
    pub search_coarse_step_m_s: f64,
    pub search_fine_step_m_s: f64,
    pub search_tolerance_m_s: f64,
    pub search_max_m_s: f64,
}

/// Integrator settings.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Integration {
    pub step_s: f64,
    pub record_interval_s: f64,
}

/// One occupant configuration (a Table 2 row) and its Table 3 results.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    pub passengers: u32,
    pub mass_kg: f64,
    pub cg_to_front_m: f64,
    pub cg_to_rear_m: f64,
    pub cg_height_m: f64,
    pub ixx_kg_m2: f64,
    pub iyy_kg_m2: f64,
    pub izz_kg_m2: f64,
    pub paper_a_deg: f64,
    pub paper_sis_m_s: f64,
    pub paper_j_turn_m_s: f64,
    pub paper_rer_m_s: f64,
}

/// The paper's headline results: the calibration targets.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Headline {
    pub passengers: u32,
    pub a_deg: f64,
    pub j_turn_m_s: f64,
    pub rer_m_s: f64,
}

/// Fitted parameters written by `injury-sim manoeuvre calibrate`, with the
/// residuals of the fit.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    pub rear_rate_n_m: f64,
    pub pky2: f64,
    pub front_cornering_scale: f64,
    pub residual_a_deg: f64,
    pub residual_j_turn_m_s: f64,
    pub residual_rer_m_s: f64,
    pub evaluations: u64,
}

/// The whole data file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsFile {
    pub geometry: Geometry,
    pub suspension: Suspension,
    pub tyre: TyreData,
    pub controller: ControllerData,
    pub manoeuvres: ManoeuvreData,
    pub integration: Integration,
    pub configuration: Vec<Configuration>,
    pub headline: Headline,
    pub calibration: Option<Calibration>,
    #[serde(skip)]
    pub path: PathBuf,
}

/// The three parameters the calibration may change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tuning {
    /// Rear corner rate, N/m.
    pub rear_rate_n_m: f64,
    /// Magic-formula degressivity PKY2.
    pub pky2: f64,
    /// Front cornering-stiffness factor.
    pub front_cornering_scale: f64,
}

impl DynamicsFile {
    /// Reads and checks a data file.
    pub fn load(path: &Path) -> Result<Self, VehicleError> {
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
            file: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        Self::parse(&text, path)
    }

    /// Parses and checks data-file text; `path` names it in errors.
    pub fn parse(text: &str, path: &Path) -> Result<Self, VehicleError> {
        let mut file: DynamicsFile = toml::from_str(text).map_err(|e| ModelError::Parse {
            file: path.to_path_buf(),
            reason: e.message().to_string(),
        })?;
        file.path = path.to_path_buf();
        file.check()?;
        Ok(file)
    }

    /// The estimated parameters (the values in the body of the file).
    pub fn estimates(&self) -> Tuning {
        Tuning {
            rear_rate_n_m: self.suspension.rear_rate_n_m,
            pky2: self.tyre.pky2,
            front_cornering_scale: self.tyre.front_cornering_scale,
        }
    }

    /// The calibrated parameters if the file has them, else the estimates.
    pub fn tuning(&self) -> Tuning {
        self.calibration
            .as_ref()
            .map_or(self.estimates(), |c| Tuning {
                rear_rate_n_m: c.rear_rate_n_m,
                pky2: c.pky2,
                front_cornering_scale: c.front_cornering_scale,
            })
    }

    /// The configuration row for `passengers`.
    pub fn configuration(&self, passengers: u32) -> Result<&Configuration, VehicleError> {
        self.configuration
            .iter()
            .find(|c| c.passengers == passengers)
            .ok_or_else(|| {
                VehicleError::request(
                    "passengers",
                    passengers,
                    format!("no such configuration in {}", self.path.display()),
                )
            })
    }

    fn check(&self) -> Result<(), VehicleError> {
        let f = &self.path;
        let positive = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ModelError::invalid(f, field, v, "must be positive"))
            }
        };
        let non_negative = |field: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(ModelError::invalid(f, field, v, "must be zero or positive"))
            }
        };
        let g = &self.geometry;
        positive("geometry.wheelbase_m", g.wheelbase_m)?;
        positive("geometry.track_m", g.track_m)?;
        positive("geometry.rolling_radius_m", g.rolling_radius_m)?;
        positive("geometry.gravity_m_s2", g.gravity_m_s2)?;
        let s = &self.suspension;
        positive("suspension.front_rate_n_m", s.front_rate_n_m)?;
        positive("suspension.rear_rate_n_m", s.rear_rate_n_m)?;
        non_negative("suspension.front_damping_n_s_m", s.front_damping_n_s_m)?;
        non_negative("suspension.rear_damping_n_s_m", s.rear_damping_n_s_m)?;
        let t = &self.tyre;
        positive("tyre.fz0_n", t.fz0_n)?;
        positive("tyre.pdy1", t.pdy1)?;
        positive("tyre.pky1", t.pky1)?;
        positive("tyre.pky2", t.pky2)?;
        positive("tyre.front_cornering_scale", t.front_cornering_scale)?;
        positive("tyre.mu_x", t.mu_x)?;
        positive("tyre.low_speed_m_s", t.low_speed_m_s)?;
        positive("tyre.smoothing_m_s", t.smoothing_m_s)?;
        non_negative("tyre.rolling_resistance", t.rolling_resistance)?;
        if !(t.pcy1 > 0.0 && t.pcy1 < 2.0) {
            return Err(ModelError::invalid(
                f,
                "tyre.pcy1",
                t.pcy1,
                "shape factor must lie in (0, 2)",
            )
            .into());
        }
        if !(t.pey1.is_finite() && t.pey1 <= 1.0) || !t.pey2.is_finite() || !t.pdy2.is_finite() {
            return Err(ModelError::invalid(
                f,
                "tyre.pey1",
                t.pey1,
                "curvature must be finite and at most 1",
            )
            .into());
        }
        positive(
            "controller.gain_n_m_per_m_s",
            self.controller.gain_n_m_per_m_s,
        )?;
        let m = &self.manoeuvres;
        for (field, v) in [
            ("manoeuvres.sis_ramp_s", m.sis_ramp_s),
            ("manoeuvres.sis_return_s", m.sis_return_s),
            ("manoeuvres.sis_speed_m_s", m.sis_speed_m_s),
            (
                "manoeuvres.headline_sis_steer_deg",
                m.headline_sis_steer_deg,
            ),
            ("manoeuvres.table_sis_steer_deg", m.table_sis_steer_deg),
            ("manoeuvres.headline_a_deg", m.headline_a_deg),
            ("manoeuvres.j_turn_steer_factor", m.j_turn_steer_factor),
            ("manoeuvres.j_turn_rate_factor", m.j_turn_rate_factor),
            ("manoeuvres.rer_steer_factor", m.rer_steer_factor),
            ("manoeuvres.rer_rate_factor", m.rer_rate_factor),
            ("manoeuvres.rer_trigger_deg_s", m.rer_trigger_deg_s),
            ("manoeuvres.search_start_m_s", m.search_start_m_s),
            (
                "manoeuvres.search_coarse_step_m_s",
                m.search_coarse_step_m_s,
            ),
            ("manoeuvres.search_fine_step_m_s", m.search_fine_step_m_s),
            ("manoeuvres.search_tolerance_m_s", m.search_tolerance_m_s),
            ("manoeuvres.search_max_m_s", m.search_max_m_s),
        ] {
            positive(field, v)?;
        }
        for (field, v) in [
            ("manoeuvres.sis_delay_s", m.sis_delay_s),
            ("manoeuvres.sis_hold_s", m.sis_hold_s),
            ("manoeuvres.rer_hold_s", m.rer_hold_s),
        ] {
            non_negative(field, v)?;
        }
        positive("integration.step_s", self.integration.step_s)?;
        positive(
            "integration.record_interval_s",
            self.integration.record_interval_s,
        )?;
        if self.configuration.is_empty() {
            return Err(ModelError::invalid(
                f,
                "configuration",
                "[]",
                "at least one row is needed",
            )
            .into());
        }
        for (i, c) in self.configuration.iter().enumerate() {
            let field = |name: &str| format!("configuration[{i}].{name}");
            positive(&field("mass_kg"), c.mass_kg)?;
            positive(&field("cg_height_m"), c.cg_height_m)?;
            positive(&field("ixx_kg_m2"), c.ixx_kg_m2)?;
            positive(&field("iyy_kg_m2"), c.iyy_kg_m2)?;
            positive(&field("izz_kg_m2"), c.izz_kg_m2)?;
            positive(&field("paper_a_deg"), c.paper_a_deg)?;
            for (name, v) in [
                ("cg_to_front_m", c.cg_to_front_m),
                ("cg_to_rear_m", c.cg_to_rear_m),
            ] {
                if !(v.is_finite() && v > 0.0 && v < g.wheelbase_m) {
                    return Err(ModelError::invalid(
                        f,
                        field(name),
                        v,
                        format!(
                            "the CG must lie inside the wheelbase (0, {} m)",
                            g.wheelbase_m
                        ),
                    )
                    .into());
                }
            }
            let sum = c.cg_to_front_m + c.cg_to_rear_m;
            if (sum - g.wheelbase_m).abs() > 1e-3 {
                return Err(ModelError::invalid(
                    f,
                    field("cg_to_rear_m"),
                    c.cg_to_rear_m,
                    format!(
                        "a + b = {sum} m differs from the wheelbase {} m",
                        g.wheelbase_m
                    ),
                )
                .into());
            }
        }
        if let Some(c) = &self.calibration {
            positive("calibration.rear_rate_n_m", c.rear_rate_n_m)?;
            positive("calibration.pky2", c.pky2)?;
            positive("calibration.front_cornering_scale", c.front_cornering_scale)?;
        }
        Ok(())
    }
}

/// Which corner: the steered front wheel and the two driven rear wheels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wheel {
    Front,
    RearLeft,
    RearRight,
}

impl Wheel {
    /// The three corners in state order.
    pub const ALL: [Wheel; 3] = [Wheel::Front, Wheel::RearLeft, Wheel::RearRight];

    /// A short name for tables and channel headers.
    pub fn name(self) -> &'static str {
        match self {
            Wheel::Front => "front",
            Wheel::RearLeft => "rear left",
            Wheel::RearRight => "rear right",
        }
    }
}

/// One corner: a body-fixed point at the static tyre contact, a vertical
/// unilateral spring–damper, and a tyre.
#[derive(Debug, Clone, PartialEq)]
pub struct Corner {
    /// Contact point in body axes relative to the CG, m (z = −h: on the road
    /// in the static pose).
    pub position: Vector3<f64>,
    pub rate_n_m: f64,
    pub damping_n_s_m: f64,
    /// Static normal load, N (exact: three contacts are statically determinate).
    pub static_load_n: f64,
    /// Factor on the tyre's cornering stiffness.
    pub cornering_scale: f64,
}

/// Everything the equations of motion need for one configuration, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    pub passengers: u32,
    pub mass_kg: f64,
    /// Principal moments of inertia about the CG (body x, y, z), kg·m².
    pub inertia: Vector3<f64>,
    pub cg_to_front_m: f64,
    pub cg_to_rear_m: f64,
    pub cg_height_m: f64,
    pub wheelbase_m: f64,
    pub track_m: f64,
    pub rolling_radius_m: f64,
    pub gravity_m_s2: f64,
    pub corners: [Corner; 3],
    pub tyre: MagicFormula,
    pub mu_x: f64,
    pub rolling_resistance: f64,
    pub low_speed_m_s: f64,
    pub smoothing_m_s: f64,
    pub controller_gain: f64,
    pub controller_arm: ControllerArm,
}

impl Vehicle {
    /// The vehicle with `passengers` occupants and the given tuning.
    pub fn new(file: &DynamicsFile, passengers: u32, tuning: Tuning) -> Result<Self, VehicleError> {
        let c = file.configuration(passengers)?;
        for (field, v) in [
            ("rear_rate_n_m", tuning.rear_rate_n_m),
            ("pky2", tuning.pky2),
            ("front_cornering_scale", tuning.front_cornering_scale),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(VehicleError::request(field, v, "must be positive"));
            }
        }
        let g = &file.geometry;
        let (a, b, h, t) = (c.cg_to_front_m, c.cg_to_rear_m, c.cg_height_m, g.track_m);
        let l = a + b;
        let weight = c.mass_kg * g.gravity_m_s2;
        let s = &file.suspension;
        let corner = |x: f64, y: f64, rate: f64, damping: f64, load: f64, scale: f64| Corner {
            position: Vector3::new(x, y, -h),
            rate_n_m: rate,
            damping_n_s_m: damping,
            static_load_n: load,
            cornering_scale: scale,
        };
        let rear_load = weight * a / (2.0 * l);
        let corners = [
            corner(
                a,
                0.0,
                s.front_rate_n_m,
                s.front_damping_n_s_m,
                weight * b / l,
                tuning.front_cornering_scale,
            ),
            corner(
                -b,
                t / 2.0,
                tuning.rear_rate_n_m,
                s.rear_damping_n_s_m,
                rear_load,
                1.0,
            ),
            corner(
                -b,
                -t / 2.0,
                tuning.rear_rate_n_m,
                s.rear_damping_n_s_m,
                rear_load,
                1.0,
            ),
        ];
        let ty = &file.tyre;
        Ok(Vehicle {
            passengers,
            mass_kg: c.mass_kg,
            inertia: Vector3::new(c.ixx_kg_m2, c.iyy_kg_m2, c.izz_kg_m2),
            cg_to_front_m: a,
            cg_to_rear_m: b,
            cg_height_m: h,
            wheelbase_m: l,
            track_m: t,
            rolling_radius_m: g.rolling_radius_m,
            gravity_m_s2: g.gravity_m_s2,
            corners,
            tyre: MagicFormula {
                fz0: ty.fz0_n,
                pcy1: ty.pcy1,
                pdy1: ty.pdy1,
                pdy2: ty.pdy2,
                pey1: ty.pey1,
                pey2: ty.pey2,
                pky1: ty.pky1,
                pky2: tuning.pky2,
            },
            mu_x: ty.mu_x,
            rolling_resistance: ty.rolling_resistance,
            low_speed_m_s: ty.low_speed_m_s,
            smoothing_m_s: ty.smoothing_m_s,
            controller_gain: file.controller.gain_n_m_per_m_s,
            controller_arm: file.controller.arm,
        })
    }
}
