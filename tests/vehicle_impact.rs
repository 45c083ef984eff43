//! The lateral impact pulse against closed forms: a free body gains exactly
//! ΔV (and the angular impulse of the force's lever), and at rest the
//! pulse that capsizes the vehicle is bracketed by the energy to lift the
//! CG over the tipping axis, ½·I·ω² = m·g·Δh with I·ω = m·ΔV·ℓ (ℓ the
//! force's lever about the axis) — sharply on the rigid hinged vehicle,
//! coarsely on the compliant, sliding one.

mod rollover_common;

use injury_sim::vehicle::body::{orientation, Loading, Plant, State};
use injury_sim::vehicle::data::Wheel;
use injury_sim::vehicle::impact::SideImpact;
use injury_sim::vehicle::run::rk4;
use injury_sim::vehicle::steer::Program;
use injury_sim::vehicle::{Manoeuvre, SteerScale, Vehicle};
use nalgebra::Vector3;
use rollover_common::{
    coast, dynamics_file, hinged, tip_distance, tipping_axis, tipping_energy, G,
};

const STEP: f64 = 5e-4;
/// The pulse starts here, s.
const START: f64 = 0.1;

/// At rest on the level road under a pulse of `dv` (m/s), `duration` s at
/// `height` m, brakes `brake`: the lifted wheel and whether it capsized.
fn at_rest(
    v: &Vehicle,
    (dv, duration, height): (f64, f64, f64),
    brake: f64,
) -> (Option<Wheel>, bool) {
    let loading = Loading {
        brake,
        impact: Some(SideImpact::new(dv, duration, START, height).unwrap()),
        ..Loading::level(G)
    };
    let mut y = State::zeros();
    (y[2], y[3]) = (v.cg_height_m, 1.0);
    let r = coast(v, loading, y, 5.0, STEP, None);
    (
        r.lift.map(|l| l.wheel),
        r.outcome.is_some_and(|o| o.capsized()),
    )
}

/// The pulse (m/s) whose angular impulse about the fixed tipping axis,
/// m·ΔV·ℓ, less half gravity's angular impulse m·g·d·T over the pulse
/// (first order in ε = m·g·d·T/(I·ω_c)), gives the critical rate
/// ω_c = √(2·m·g·Δh/I); and ε.
fn closed_form(v: &Vehicle, height: f64, duration: f64) -> (f64, f64) {
    let (axis, front) = tipping_axis(v);
    let (i_axis, delta_e) = tipping_energy(v);
    let point = Vector3::new(0.0, 0.0, height - v.cg_height_m) - front;
    let lever = point.cross(&Vector3::y()).dot(&axis);
    let l_c = i_axis * (2.0 * delta_e / i_axis).sqrt();
    let gravity = v.mass_kg * G * tip_distance(v) * duration;
    ((l_c + gravity / 2.0) / (v.mass_kg * lever), gravity / l_c)
}

#[test]
fn a_free_body_gains_exactly_the_velocity_change_and_the_levers_angular_impulse() {
    let f = dynamics_file();
    let v = Vehicle::new(&f, 0, f.tuning()).unwrap();
    let (duration, above, n) = (0.1, 0.3, 200);
    let program = Program::new(
        Manoeuvre::Straight,
        &f.manoeuvres,
        SteerScale {
            sis_steer_deg: 1.0,
            a_deg: 0.0,
        },
        -1.0,
    );
    for dv in [0.5, -0.5] {
        let impact = SideImpact::new(dv, duration, START, v.cg_height_m + above).unwrap();
        let plant = Plant {
            vehicle: &v,
            loading: Loading {
                gravity: Vector3::zeros(),
                impact: Some(impact),
                ..Loading::level(G)
            },
            target_speed: None,
            body: None,
        };
        // High above the road (every corner free), 5 m/s forward, through the pulse.
        let mut y = State::zeros();
        (y[2], y[3], y[7]) = (10.0, 1.0, 5.0);
        let h = duration / n as f64;
        let mut roll = 0.0f64;
        for i in 0..n {
            y = rk4(&plant, &program, START + i as f64 * h, &y, h);
            roll = roll.max(orientation(&y).euler_angles().0.abs());
        }
        // Linear: the force is horizontal and across the unchanged heading.
        assert!(
            (y[8] - dv).abs() < 1e-9 * dv.abs(),
            "Δv_y {} for {dv}",
            y[8]
        );
        assert!((y[7] - 5.0).abs() < 1e-9 && y[9].abs() < 1e-9);
        // Angular: the lever 0.3 m above the CG turns with the roll φ, so the
        // roll impulse is m·ΔV·0.3·⟨cos φ⟩ (over Ixx; a pure roll has no gyroscopic term).
        let p0 = -v.mass_kg * dv * above / v.inertia.x;
        let bound = (1.0 - roll.cos()) * p0.abs() + 1e-9;
        assert!(
            y[10] * p0 > 0.0 && (y[10] - p0).abs() <= bound,
            "p {} vs {p0} ± {bound}",
            y[10]
        );
        assert!(y[11].abs() < 1e-9 && y[12].abs() < 1e-9);
    }
}

#[test]
fn on_the_rigid_hinged_vehicle_the_capsizing_pulse_is_the_energy_closed_form() {
    let (_, v) = hinged(0);
    for (duration, height) in [(0.02, v.cg_height_m), (0.05, v.cg_height_m), (0.05, 0.9)] {
        let (dv, eps) = closed_form(&v, height, duration);
        // Second order in ε left out, and 1 % for the hinge itself (its
        // springs ×1000 still give, its tyres slip by the angle that makes
        // their force).
        let tol = eps * eps + 0.01;
        for sign in [1.0, -1.0] {
            let below = at_rest(&v, (sign * dv * (1.0 - tol), duration, height), 2.0);
            let above = at_rest(&v, (sign * dv * (1.0 + tol), duration, height), 2.0);
            eprintln!(
                "T {duration} s at {height} m: ΔV* {:.3} m/s ± {:.1} %: {below:?} {above:?}",
                sign * dv,
                100.0 * tol
            );
            // Pushed left it tips onto its left side, lifting the right rear wheel.
            let lifted = if sign > 0.0 {
                Wheel::RearRight
            } else {
                Wheel::RearLeft
            };
            assert_eq!(below.1, false, "below the closed form it must recover");
            assert_eq!(
                above,
                (Some(lifted), true),
                "above the closed form it must capsize"
            );
        }
    }
}

#[test]
fn the_compliant_sliding_vehicle_capsizes_within_a_factor_of_two_of_the_closed_form() {
    let f = dynamics_file();
    let v = Vehicle::new(&f, 0, f.tuning()).unwrap();
    let (duration, height) = (0.1, v.cg_height_m);
    let (dv, _) = closed_form(&v, height, duration);
    let small = at_rest(&v, (0.5 * dv, duration, height), 0.0);
    let large = at_rest(&v, (2.0 * dv, duration, height), 0.0);
    eprintln!("ΔV* {dv:.3} m/s: half {small:?}, double {large:?}");
    assert!(!small.1);
    assert_eq!(large, (Some(Wheel::RearRight), true));
}
