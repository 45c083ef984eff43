//! The occupant command: its inputs (seat, belt, pulse file) and, with the
//! interior and belts, the sled checks of a 30 km/h rigid-wall impact.

use injury_sim::cases::occupant::{Belt, CrashPulse, OccupantCase, Seat};
use std::path::Path;
use std::process::Command;

/// A 30 km/h half-sine of 0.1 s written as a measured pulse in g, sampled at
/// 10 kHz (the rate of the NCAP channels), with a header unit.
fn half_sine_csv(dir: &Path, unit: &str, scale: f64) -> std::path::PathBuf {
    let (v, t_end) = (30.0 / 3.6, 0.1);
    let mut s = format!("time (s),ax ({unit})\n");
    for k in 0..=1000 {
        let t = k as f64 * 1e-4;
        let a =
            -std::f64::consts::PI * v / (2.0 * t_end) * (std::f64::consts::PI * t / t_end).sin();
        s += &format!("{t},{}\n", a * scale);
    }
    let p = dir.join(format!("pulse_{unit}.csv").replace('/', ""));
    std::fs::write(&p, s).unwrap();
    p
}

/// A measured pulse in g or m/s² removes the Δv of the half-sine it samples:
/// trapezoid error of a 1000-interval half-sine is (π/1000)²/12 ≈ 8e-7.
#[test]
fn measured_pulse_in_g_or_si_gives_the_impact_speed() {
    let dir = tempfile::tempdir().unwrap();
    for (unit, scale) in [("g", 1.0 / 9.80665), ("m/s2", 1.0)] {
        let pulse = CrashPulse::read_csv(&half_sine_csv(dir.path(), unit, scale)).unwrap();
        let dv = pulse.delta_v(0.0);
        assert!((dv / (30.0 / 3.6) - 1.0).abs() < 1e-5, "{unit}: Δv {dv}");
        let case = OccupantCase {
            pulse,
            ..OccupantCase::new(30.0, Seat::Driver, Belt::None)
        };
        case.check().unwrap();
        let wrong = OccupantCase {
            speed_kmh: 50.0,
            ..case
        };
        let e = wrong.check().unwrap_err();
        assert!(
            e.contains("removes 30.0 km/h but --speed is 50 km/h"),
            "{e}"
        );
    }
}

#[test]
fn pulse_file_with_time_going_back_is_rejected_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.csv");
    std::fs::write(
        &p,
        "time (s),ax (g)\n0.0,0\n0.001,-5\n0.0005,-8\n0.002,-3\n",
    )
    .unwrap();
    let e = CrashPulse::read_csv(&p).unwrap_err();
    assert!(e.contains("bad.csv") && e.contains("line 4"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    std::fs::write(&p, "time (s),ax\n0.0,0\n0.001,-5\n").unwrap();
    let e = CrashPulse::read_csv(&p).unwrap_err();
    assert!(e.contains("no unit"), "{e}");
}

fn error_of(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("occupant")
        .args(args)
        .output()
        .expect("runs");
    assert!(!o.status.success(), "{args:?} should fail");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Bad arguments: one-line errors, non-zero exit, no run.
#[test]
fn bad_arguments() {
    let base = ["--speed", "30", "--seat", "driver", "--belt", "lap"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    for (args, says) in [
        (
            vec!["--speed", "30", "--seat", "roof", "--belt", "lap"],
            "--seat roof: unknown seat (seats: driver, passenger-left, passenger-centre, passenger-right)",
        ),
        (
            vec!["--speed", "30", "--seat", "driver", "--belt", "4-point"],
            "--belt 4-point: unknown belt",
        ),
        (
            vec!["--speed", "-30", "--seat", "driver", "--belt", "lap"],
            "--speed -30",
        ),
        (with(&["--pulse-duration", "2"]), "--pulse-duration 2"),
        (with(&["--pulse", "/nonexistent/pulse.csv"]), "/nonexistent/pulse.csv"),
        (with(&["--padding", "bonnet=1"]), "unknown surface 'bonnet'"),
    ] {
        let e = error_of(&args);
        assert!(e.contains(says), "{args:?}: {e}");
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: {e}");
    }
}

/// The template writes the committed case files (cases/occupant/), so
/// `injury-sim occupant` and `injury-sim run` run the same case.
#[test]
fn template_is_the_case_files() {
    for seat in Seat::ALL {
        for belt in Belt::ALL {
            let case = OccupantCase::new(30.0, seat, belt);
            let path = format!("cases/occupant/{}.toml", case.name());
            let file = std::fs::read_to_string(&path).expect("case file");
            assert_eq!(case.to_toml("../.."), file, "{path}");
        }
    }
}
