//! A tripped rollover over a kerb against its closed form. The rigid
//! vehicle slides sideways, without tyre friction, into a kerb whose face
//! lies along its tipping axis (front contact to the left rear contact), so
//! both contacts on the axis strike the face at once. The face's forces act
//! at points on the axis, so the angular momentum about the axis is kept
//! through the impact: I_axis·ω = m·v·h (h the CG's height above the axis
//! on the road). The vehicle then turns over the axis if ½·I_axis·ω² ≥
//! m·g·(√(d² + h²) − h): the critical sliding speed is
//! v_c = (I_axis/(m·h))·√(2·m·g·Δh/I_axis).
//!
//! Tolerance from the model's compliance: the face is a spring–damper,
//! over-damped (ζ ≈ 5 on the corner masses), whose restitution
//! ≈ k·m_c/c² (about 1–2 %) adds to ω, and the rigid vehicle's corner
//! springs (×1000, as over-damped) let the axis move by well under 1 mm
//! and rebound as little: 3 % on ω and v_c.

mod rollover_common;

use injury_sim::vehicle::body::{Loading, Plant, State};
use injury_sim::vehicle::outcome::Outcome;
use injury_sim::vehicle::road::{Kerb, Road};
use injury_sim::vehicle::run::Run;
use injury_sim::vehicle::Vehicle;
use nalgebra::{Vector2, Vector3};
use rollover_common::{
    closed_forms, coast, dynamics_file, tip_distance, tipping_axis, tipping_energy, G,
};

const STEP: f64 = 2e-4;
const TOLERANCE: f64 = 0.03;
/// Damping ratio of the rigid vehicle's corners.
const ZETA: f64 = 5.0;

/// The rigid vehicle (corner springs ×1000) whose corners are over-damped
/// (ζ = 5 on each corner's static mass, so that, like the face, they
/// hardly rebound: the closed form's impact is plastic) on tyres with
/// almost no friction (sliding sideways freely), no rolling resistance.
fn rigid_sliding(passengers: u32) -> Vehicle {
    let mut f = dynamics_file();
    f.suspension.front_rate_n_m *= 1000.0;
    f.suspension.rear_rate_n_m *= 1000.0;
    f.tyre.pdy1 *= 1e-4;
    f.tyre.rolling_resistance = 0.0;
    let mut tuning = f.estimates();
    tuning.rear_rate_n_m = f.suspension.rear_rate_n_m;
    let mut v = Vehicle::new(&f, passengers, tuning).unwrap();
    for c in &mut v.corners {
        c.damping_n_s_m = 2.0 * ZETA * (c.rate_n_m * c.static_load_n / G).sqrt();
    }
    v
}

/// The kerb (0.1 m high) whose face runs along the tipping axis, 1 mm out
/// from the vehicle at rest (CG at the origin).
fn kerb_along_axis(v: &Vehicle) -> Kerb {
    let (axis, front) = tipping_axis(v);
    let normal = Vector2::new(-axis.y, axis.x).normalize();
    let normal = if normal.y > 0.0 { normal } else { -normal };
    Kerb {
        height_m: 0.1,
        normal,
        offset_m: normal.dot(&Vector2::new(front.x, front.y)) + 1e-3,
    }
}

/// Slides the vehicle at `speed` toward the kerb and runs 4 s.
fn slide(v: &Vehicle, speed: f64) -> Run {
    let kerb = kerb_along_axis(v);
    let loading = Loading {
        road: Road::Kerb(kerb),
        ..Loading::level(G)
    };
    let mut y: State = Plant {
        vehicle: v,
        loading,
        target_speed: None,
        body: None,
    }
    .initial_state(0.0);
    y[7] = speed * kerb.normal.x;
    y[8] = speed * kerb.normal.y;
    coast(v, loading, y, 4.0, STEP, Some(STEP))
}

#[test]
fn a_kerb_trips_the_vehicle_at_the_critical_sliding_speed() {
    let v = rigid_sliding(0);
    let (i_axis, _) = tipping_energy(&v);
    let (_, omega_c) = closed_forms(&v);
    let h = v.cg_height_m;
    let v_c = omega_c * i_axis / (v.mass_kg * h);
    let (axis, _) = tipping_axis(&v);
    // Angular momentum about the axis through the impact, at 0.9 v_c: the
    // face and the road push at points on the axis; only gravity's moment
    // m·g·d takes from it once the inner rear wheel has unloaded, so at the
    // peak rate (the impact's end, t_p) ω lies between
    // (m·v·h − m·g·d·(t_p − t_0))/I_axis and m·v·h/I_axis (t_0: the wheels
    // reach the face), widened by the face's restitution (2 %).
    let speed = 0.9 * v_c;
    let run = slide(&v, speed);
    let rate = |s: &injury_sim::vehicle::run::Sample| {
        Vector3::new(s.state[10], s.state[11], s.state[12])
            .dot(&axis)
            .abs()
    };
    let peak = run
        .samples
        .iter()
        .take_while(|s| s.t < 0.05)
        .max_by(|a, b| rate(a).total_cmp(&rate(b)))
        .unwrap();
    let (omega_p, t_p, t_0) = (rate(peak), peak.t, 1e-3 / speed);
    let upper = v.mass_kg * speed * h / i_axis;
    let lower = upper - v.mass_kg * G * tip_distance(&v) * (t_p - t_0) / i_axis;
    eprintln!(
        "v_c {v_c:.3} m/s; at 0.9 v_c peak ω {omega_p:.4} rad/s at {t_p:.4} s, closed form {lower:.4}..{upper:.4}"
    );
    assert!(
        omega_p >= lower * 0.98 && omega_p <= upper * 1.02,
        "{omega_p} outside {lower}..{upper}"
    );
    let slow = slide(&v, (1.0 - TOLERANCE) * v_c);
    let fast = slide(&v, (1.0 + TOLERANCE) * v_c);
    eprintln!("slow {:?}\nfast {:?}", slow.outcome, fast.outcome);
    assert!(
        matches!(slow.outcome, Some(Outcome::Recovered { .. })),
        "{:?}",
        slow.outcome
    );
    assert!(
        fast.outcome.is_some_and(|o| o.capsized()),
        "{:?}",
        fast.outcome
    );
}

#[test]
fn kerbs_are_checked() {
    let ok = Kerb::beside_path(0.15, 1.0, 1.0, 0.2, 0.575).unwrap();
    assert_eq!(ok.normal, Vector2::new(0.0, 1.0));
    let road = Road::Kerb(ok);
    // On the road, against the face, on the top.
    assert_eq!(road.under(&Vector3::new(0.0, 0.9, 0.0)).face, None);
    let face = road.under(&Vector3::new(0.0, 1.01, 0.0));
    assert_eq!(face.z, 0.0);
    assert!((face.face.unwrap().1 - 0.01).abs() < 1e-12);
    let top = road.under(&Vector3::new(0.0, 1.3, 0.14));
    assert_eq!((top.z, top.face), (0.15, None));
    for (h, d) in [(0.0, 1.0), (0.25, 1.0), (f64::NAN, 1.0), (0.1, 0.5)] {
        assert!(Kerb::beside_path(h, d, 1.0, 0.2, 0.575).is_err(), "{h} {d}");
    }
}

fn cli_error(args: &[&str]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("manoeuvre")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(!out.status.success(), "{args:?} should fail");
    let err = String::from_utf8_lossy(&out.stderr).trim().to_string();
    assert_eq!(err.lines().count(), 1, "{args:?}: {err:?}");
    err
}

#[test]
fn bad_kerbs_are_one_line_errors() {
    let run = |kerb: &str| {
        cli_error(&[
            "straight",
            "--speed",
            "8",
            "--kerb",
            kerb,
            "--out",
            "/nonexistent/never",
        ])
    };
    assert!(run("0.5@1.0").contains("at most the wheel radius"));
    assert!(run("0@1.0").contains("above 0"));
    assert!(run("0.1@0.3").contains("half-track"));
    assert!(run("0.1").contains("HEIGHT@DISTANCE"));
    assert!(run("x@1").contains("HEIGHT@DISTANCE"));
    let both = cli_error(&[
        "straight",
        "--speed",
        "8",
        "--kerb",
        "0.1@1",
        "--pothole",
        "0.1@inner",
    ]);
    assert!(both.contains("--kerb and --pothole"), "{both}");
}
