//! The vehicle's recorded 6-DOF motion driving the cab of a case
//! (`[vehicle_motion]`, `injury-sim occupant --vehicle-motion`): the
//! rotating frame's loads against closed forms, the reduction to today's
//! crash-pulse case, bad motion files, and the manoeuvre → occupant → run
//! round trip.

mod common;
use common::*;
use nalgebra::{UnitQuaternion, Vector3};
use std::path::{Path, PathBuf};
use std::process::Command;

const HEADER: &str = "time (s),x (m),y (m),z (m),roll (rad),pitch (rad),yaw (rad),qw,qx,qy,qz,vx (m/s),vy (m/s),vz (m/s),p (rad/s),q (rad/s),r (rad/s),ax (m/s2),ay (m/s2),az (m/s2),p_dot (rad/s2),q_dot (rad/s2),r_dot (rad/s2)";

/// A motion file of rows (t, rotation, origin acceleration, Ω), Ω̇ = 0;
/// position, Euler angles and velocity are not read and written as 0.
fn motion_csv(
    dir: &Path,
    rows: impl Iterator<Item = (f64, UnitQuaternion<f64>, Vector3<f64>, Vector3<f64>)>,
) -> PathBuf {
    let mut text = format!("{HEADER}\n");
    for (t, q, a, w) in rows {
        let q = q.quaternion();
        text.push_str(&format!(
            "{t},0,0,0,0,0,0,{},{},{},{},0,0,0,{},{},{},{},{},{},0,0,0\n",
            q.w, q.i, q.j, q.k, w.x, w.y, w.z, a.x, a.y, a.z
        ));
    }
    write(dir, "motion.csv", &text)
}

/// A cab turning at constant Ω about a fixed axis through frame V's origin, for 1 s.
fn spinning(dir: &Path, omega: Vector3<f64>) -> PathBuf {
    motion_csv(
        dir,
        (0..=1000).map(move |i| {
            let t = i as f64 * 1e-3;
            let q = UnitQuaternion::from_scaled_axis(omega * t);
            (t, q, Vector3::zeros(), omega)
        }),
    )
}

/// One free body of asymmetric inertia at `c0`, with two markers, its
/// initial velocity and angular velocity relative to the cab.
fn body_case(gravity: f64, c0: [f64; 3], v: Vector3<f64>, w: Vector3<f64>) -> String {
    format!(
        "[simulation]\nend_time = 1.0\ntime_step = 1e-5\noutput_rate = 1000\ngravity = [0.0, 0.0, {gravity}]\n\
         [vehicle_motion]\nfile = \"motion.csv\"\n\
         [[body]]\nname = \"b\"\nmass = 3.0\nposition = {c0:?}\ninertia = [0.03, 0.05, 0.07]\n\
         [[joint]]\nname = \"b_free\"\nkind = \"free\"\nparent = \"world\"\nchild = \"b\"\n\
         velocity = [{}, {}, {}]\nangular_velocity = [{}, {}, {}]\n\
         [[sensor]]\nname = \"m0\"\nkind = \"position\"\nbody = \"b\"\n\
         [[sensor]]\nname = \"m1\"\nkind = \"position\"\nbody = \"b\"\npoint = [0.3, -0.2, 0.1]\n\
         [[sensor]]\nname = \"acc\"\nkind = \"accelerometer\"\nbody = \"b\"\npoint = [0.3, -0.2, 0.1]\n",
        v.x, v.y, v.z, w.x, w.y, w.z
    )
}

fn run_in(dir: &Path, toml: &str) -> injury_sim::simulate::Channels {
    let path = write(dir, "case.toml", toml);
    let case = injury_sim::model::load_case(&path).expect("case loads");
    let system = injury_sim::assemble::assemble(&case).expect("case assembles");
    injury_sim::simulate::run(&system).expect("run completes")
}

fn marker(c: &injury_sim::simulate::Channels, name: &str, k: usize) -> Vector3<f64> {
    let at = |axis: &str| col(c, &format!("{name}_{axis} (m)"))[k];
    Vector3::new(at("x"), at("y"), at("z"))
}

/// Largest distance between the markers and where `expected(t, m_world0)` puts them.
fn worst(
    c: &injury_sim::simulate::Channels,
    c0: Vector3<f64>,
    expected: impl Fn(f64, Vector3<f64>) -> Vector3<f64>,
) -> f64 {
    let t = col(c, "time (s)");
    let d = Vector3::new(0.3, -0.2, 0.1);
    (0..t.len())
        .flat_map(|k| {
            [("m0", c0), ("m1", c0 + d)].map(|(n, m)| (marker(c, n, k) - expected(t[k], m)).norm())
        })
        .fold(0.0, f64::max)
}

/// A body at rest in the world, seen from a cab turning at Ω = (0.6, 0, 2)
/// rad/s (not a principal axis of the body, so the gyroscopic moments are
/// in play) under gravity: it falls freely, p(t) = p0 + ½·g·t², and in cab
/// axes every one of its points is R(t)ᵀ·p(t), R(t) = exp(Ω̂·t). Its
/// accelerometer reads the free fall's kinematic acceleration, g, in its
/// own (unturned) axes. Semi-implicit Euler at 1e-5 s over 1 s (120° of
/// turn) errs by O(dt·|Ω|·|v|) ≈ 1e-4 m: the bound is 2e-4 m, against a
/// 4.9 m fall and 0.5 m circles; the accelerometer 1e-3 of g.
#[test]
fn a_body_at_rest_in_the_world_circles_in_a_turning_cab() {
    let dir = tempfile::tempdir().unwrap();
    let omega = Vector3::new(0.6, 0.0, 2.0);
    spinning(dir.path(), omega);
    let c0 = Vector3::new(0.4, 0.1, 0.2);
    let c = run_in(
        dir.path(),
        &body_case(-9.81, c0.into(), -omega.cross(&c0), -omega),
    );
    let g = Vector3::new(0.0, 0.0, -9.81);
    let err = worst(&c, c0, |t, m| {
        UnitQuaternion::from_scaled_axis(omega * t).inverse() * (m + 0.5 * g * t * t)
    });
    assert!(err < 2e-4, "marker off the closed form by {err} m");
    for (axis, expected) in [("ax", 0.0), ("ay", 0.0), ("az", 9.81)] {
        let a = col(&c, &format!("acc_{axis} (m/s2)"));
        let off = a.iter().map(|a| (a - expected).abs()).fold(0.0, f64::max);
        assert!(off < 1e-2, "accelerometer {axis} off by {off} m/s²");
    }
}

/// A body at rest relative to a cab turning at Ω about z, gravity off: let
/// go, it flies in a straight line in the world at Ω×c0, p(t) = c0 +
/// (Ω×c0)·t, which in the cab is a spiral R(t)ᵀ·p(t) (centrifugal and
/// Coriolis loads both at work). Same step and bound as above.
#[test]
fn a_body_let_go_in_a_turning_cab_flies_straight_in_the_world() {
    let dir = tempfile::tempdir().unwrap();
    let omega = Vector3::new(0.0, 0.0, 2.0);
    spinning(dir.path(), omega);
    let c0 = Vector3::new(0.5, 0.0, 0.0);
    let c = run_in(
        dir.path(),
        &body_case(0.0, c0.into(), Vector3::zeros(), Vector3::zeros()),
    );
    let t = col(&c, "time (s)");
    let k = t.len() - 1;
    let expected = |t: f64| {
        UnitQuaternion::from_scaled_axis(omega * t).inverse() * (c0 + omega.cross(&c0) * t)
    };
    let err = (0..=k)
        .map(|i| (marker(&c, "m0", i) - expected(t[i])).norm())
        .fold(0.0, f64::max);
    assert!(err < 2e-4, "CG off the straight line by {err} m");
    // The spiral is not a circle: 1 s out, the CG is √(1 + (Ω t)²)·r0 from the axis.
    let r_end = marker(&c, "m0", k).xy().norm();
    assert!((r_end - 0.5 * 5f64.sqrt()).abs() < 2e-4, "radius {r_end}");
    // No force acts on it, only the frame's loads (up to Ω²r ≈ 4.5 m/s²
    // here): the acceleration it feels, which the plausibility check
    // bounds, stays zero to rounding.
    let felt = c.peaks.bodies[0].acceleration;
    assert!(felt < 1e-6, "felt acceleration {felt} m/s²");
}

fn injury_sim(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .args(args)
        .output()
        .expect("runs")
}

fn ok(args: &[&str]) {
    let o = injury_sim(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// (criterion, value) of a report's summary.csv.
fn summary(dir: &Path) -> Vec<(String, f64)> {
    let mut r = csv::Reader::from_path(dir.join("summary.csv")).unwrap();
    r.records()
        .map(|x| {
            let x = x.unwrap();
            (x[0].to_string(), x[1].parse().unwrap_or(f64::NAN))
        })
        .collect()
}

/// A pure translation along x with the crash pulse: a motion file of
/// today's half-sine (30 km/h over 0.1 s, sampled at 10 kHz) gives today's
/// `occupant` case. The motion's rows are linear between samples, which
/// differs from the sine by (π·h/T)²/8 ≈ 1e-6; the bound is the 1 % every
/// occupant criterion is converged to at this step (DECISIONS 18), and
/// HIC15, femur and chest agree to 1e-4.
#[test]
fn a_translation_with_the_pulse_gives_today_s_occupant_case() {
    let dir = tempfile::tempdir().unwrap();
    let (v, duration) = (30.0 / 3.6, 0.1);
    let motion = motion_csv(
        dir.path(),
        (0..=2500).map(|i| {
            let t = i as f64 * 1e-4;
            let a = if t <= duration {
                -std::f64::consts::PI * v / (2.0 * duration)
                    * (std::f64::consts::PI * t / duration).sin()
            } else {
                0.0
            };
            (
                t,
                UnitQuaternion::identity(),
                Vector3::new(a, 0.0, 0.0),
                Vector3::zeros(),
            )
        }),
    );
    let (a, b) = (dir.path().join("pulse"), dir.path().join("motion"));
    let seat = ["--seat", "passenger-left", "--belt", "none"];
    ok(&[
        &["occupant", "--speed", "30"],
        &seat[..],
        &["--out", a.to_str().unwrap()],
    ]
    .concat());
    let m = motion.to_str().unwrap();
    ok(&[
        &["occupant", "--vehicle-motion", m],
        &seat[..],
        &["--out", b.to_str().unwrap()],
    ]
    .concat());
    let (today, driven) = (summary(&a), summary(&b));
    for (name, x) in &today {
        let y = driven
            .iter()
            .find(|r| &r.0 == name)
            .map(|r| r.1)
            .expect(name);
        let tight =
            ["HIC15", "femur force left", "chest 3 ms (cumulative)"].contains(&name.as_str());
        let bound = if tight { 1e-4 } else { 1e-2 };
        if x.abs() > 1e-9 {
            assert!(
                ((y - x) / x).abs() < bound,
                "{name}: {x} today, {y} on the motion"
            );
        }
    }
}

/// Each bad motion file gives a one-line error naming the file, the column
/// (and row) and the value.
#[test]
fn bad_motion_files_are_one_line_errors() {
    let dir = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(spinning(dir.path(), Vector3::new(0.0, 0.0, 1.0))).unwrap();
    let case = body_case(-9.81, [0.0, 0.0, 1.0], Vector3::zeros(), Vector3::zeros());
    let error = |motion: &str, case: &str| {
        write(dir.path(), "motion.csv", motion);
        let path = write(dir.path(), "case.toml", case);
        let loaded = injury_sim::model::load_case(&path).expect("case loads");
        let e = injury_sim::assemble::assemble(&loaded)
            .unwrap_err()
            .to_string();
        assert!(!e.contains('\n') && e.contains("motion.csv"), "{e}");
        e
    };
    let lines: Vec<&str> = good.lines().collect();
    let without = lines
        .iter()
        .map(|l| l.rsplit_once(',').unwrap().0)
        .collect::<Vec<_>>()
        .join("\n");
    let e = error(&without, &case);
    assert!(e.contains("column 'r_dot (rad/s2)' is missing"), "{e}");
    // Row 4 of the file (data row 3): qw = 1.5, then ax = NaN.
    let with_field = |i: usize, value: &str| {
        let mut rows = lines.clone();
        let fields: Vec<&str> = lines[3].split(',').collect();
        let changed = fields
            .iter()
            .enumerate()
            .map(|(k, f)| if k == i { value } else { f })
            .collect::<Vec<_>>()
            .join(",");
        rows[3] = &changed;
        rows.join("\n")
    };
    let e = error(&with_field(7, "1.5"), &case);
    assert!(
        e.contains("row 4, column 'qw'") && e.contains("not 1"),
        "{e}"
    );
    let e = error(&with_field(17, "NaN"), &case);
    assert!(
        e.contains("row 4, column 'ax (m/s2)' = NaN") && e.contains("finite"),
        "{e}"
    );
    let e = error(&good, &case.replace("end_time = 1.0", "end_time = 1.5"));
    assert!(
        e.contains("covers 0 to 1 s but the occupant run needs 0 to 1.5 s"),
        "{e}"
    );
    let e = error(
        &good,
        &case.replace(
            "file = \"motion.csv\"",
            "file = \"motion.csv\"\nstart = -0.5",
        ),
    );
    assert!(e.contains("needs -0.5 to 0.5 s"), "{e}");
    // At the command line: one line on stderr, non-zero exit.
    write(dir.path(), "motion.csv", &without);
    let m = dir.path().join("motion.csv");
    let e = error_of(
        "occupant",
        &[
            "--vehicle-motion",
            m.to_str().unwrap(),
            "--seat",
            "driver",
            "--belt",
            "none",
            "--out",
            dir.path().join("o").to_str().unwrap(),
        ],
    );
    assert_eq!(e.trim().lines().count(), 1, "{e}");
    assert!(e.contains("column 'r_dot (rad/s2)' is missing"), "{e}");
}

/// Manoeuvre → motion.csv and state.toml → occupant from the lift →
/// `injury-sim run` on the case.toml it wrote: the same channels, byte for byte.
#[test]
fn manoeuvre_to_occupant_to_run_is_byte_identical() {
    let dir = tempfile::tempdir().unwrap();
    let (m, a, b) = (
        dir.path().join("jturn"),
        dir.path().join("occupant"),
        dir.path().join("rerun"),
    );
    ok(&[
        "manoeuvre",
        "j-turn",
        "--speed",
        "9",
        "--passengers",
        "1",
        "--state-at",
        "lift",
        "--out",
        m.to_str().unwrap(),
    ]);
    let state = std::fs::read_to_string(m.join("state.toml")).unwrap();
    assert!(state.contains("start = 2.45"), "{state}");
    // From 1 s before the lift (roll −1.7°, settling in 1 s, not 3.6 s).
    let start = "1.5";
    assert!(
        state.contains("[vehicle_motion]\nfile = \"motion.csv\""),
        "{state}"
    );
    let json = std::fs::read_to_string(m.join("motion.json")).unwrap();
    assert!(
        json.contains("p_dot (rad/s2)") && json.contains("cg_in_frame_v_m"),
        "{json}"
    );
    let motion = m.join("motion.csv");
    ok(&[
        "occupant",
        "--vehicle-motion",
        motion.to_str().unwrap(),
        "--motion-start",
        start,
        "--duration",
        "0.1",
        "--seat",
        "passenger-right",
        "--belt",
        "none",
        "--out",
        a.to_str().unwrap(),
    ]);
    ok(&[
        "run",
        a.join("case.toml").to_str().unwrap(),
        "--out",
        b.to_str().unwrap(),
    ]);
    let (x, y) = (
        std::fs::read(a.join("channels.csv")).unwrap(),
        std::fs::read(b.join("channels.csv")).unwrap(),
    );
    assert!(x == y, "channels differ between occupant and run");
}
