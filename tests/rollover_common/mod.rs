//! Helpers shared by the rollover tests: the rigid hinged vehicle, its
//! tipping axis and the closed forms of tipping over it.
#![allow(dead_code)]

use injury_sim::vehicle::body::{Loading, Plant, State};
use injury_sim::vehicle::run::{simulate_from, Run, RunOptions};
use injury_sim::vehicle::steer::Program;
use injury_sim::vehicle::{DynamicsFile, Manoeuvre, SteerScale, Vehicle, DYNAMICS_FILE};
use nalgebra::{Unit, Vector3};
use std::path::Path;

pub const G: f64 = 9.81;

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The vehicle file as shipped.
pub fn dynamics_file() -> DynamicsFile {
    DynamicsFile::load(&root().join(DYNAMICS_FILE)).unwrap()
}

/// The rigid vehicle (corner springs ×1000, damping ×√1000) whose two
/// remaining contacts are held as a hinge, as in vehicle_exact.rs's
/// critical-rate test: linear tyres with friction 8, slip and brake
/// smoothing over 0.01 m/s, brakes of friction 2; no rolling resistance.
pub fn hinged(passengers: u32) -> (DynamicsFile, Vehicle) {
    let mut f = dynamics_file();
    f.suspension.front_rate_n_m *= 1000.0;
    f.suspension.rear_rate_n_m *= 1000.0;
    f.suspension.front_damping_n_s_m *= 1000f64.sqrt();
    f.suspension.rear_damping_n_s_m *= 1000f64.sqrt();
    f.tyre.pdy1 *= 10.0;
    f.tyre.rolling_resistance = 0.0;
    f.tyre.low_speed_m_s = 0.01;
    f.tyre.smoothing_m_s = 0.01;
    let mut tuning = f.estimates();
    tuning.rear_rate_n_m = f.suspension.rear_rate_n_m;
    let v = Vehicle::new(&f, passengers, tuning).unwrap();
    (f, v)
}

/// The tipping axis of the vehicle rolling onto its left side: a unit
/// vector from the front contact to the left rear contact, and the front
/// contact, both relative to the CG in the static pose.
pub fn tipping_axis(v: &Vehicle) -> (Unit<Vector3<f64>>, Vector3<f64>) {
    let front = Vector3::new(v.cg_to_front_m, 0.0, -v.cg_height_m);
    let rear = Vector3::new(-v.cg_to_rear_m, v.track_m / 2.0, -v.cg_height_m);
    (Unit::new_normalize(rear - front), front)
}

/// The CG's horizontal distance from the tipping axis, m: (t/2)·a/√((a + b)² + (t/2)²).
pub fn tip_distance(v: &Vehicle) -> f64 {
    let (a, b, t) = (v.cg_to_front_m, v.cg_to_rear_m, v.track_m);
    (t / 2.0) * a / (a + b).hypot(t / 2.0)
}

/// The moment of inertia about the tipping axis, kg·m², and the energy to
/// lift the CG over it, ΔE = m·g·(√(d² + h²) − h), J, with d the CG's
/// horizontal distance from the axis.
pub fn tipping_energy(v: &Vehicle) -> (f64, f64) {
    let (d, h) = (tip_distance(v), v.cg_height_m);
    let (axis, _) = tipping_axis(v);
    let r = d.hypot(h);
    let i_axis = axis.dot(&v.inertia.component_mul(&axis)) + v.mass_kg * r * r;
    (i_axis, v.mass_kg * G * (r - h))
}

/// The static tip-over angle atan(d/h) and the critical rate √(2ΔE/I_axis)
/// about the tipping axis.
pub fn closed_forms(v: &Vehicle) -> (f64, f64) {
    let (d, h) = (tip_distance(v), v.cg_height_m);
    let (i_axis, delta_e) = tipping_energy(v);
    ((d / h).atan(), (2.0 * delta_e / i_axis).sqrt())
}

/// Runs `v` under `loading` from state `y` with zero steer and the speed
/// controller off for `end` s at step `step`, recording every `record` s.
pub fn coast(
    v: &Vehicle,
    loading: Loading,
    y: State,
    end: f64,
    step: f64,
    record: Option<f64>,
) -> Run {
    let plant = Plant {
        vehicle: v,
        loading,
        target_speed: None,
        body: None,
    };
    let mut data = dynamics_file().manoeuvres;
    data.j_turn_end_s = end;
    let scale = SteerScale {
        sis_steer_deg: 1.0,
        a_deg: 0.0,
    };
    let program = Program::new(Manoeuvre::Straight, &data, scale, -1.0);
    let options = RunOptions {
        step_s: step,
        record_interval_s: record,
        stop_at_lift: false,
    };
    simulate_from(&plant, program, (0.0, y), options, "coast").unwrap()
}
