//! The `injury-sim run` command end to end: output files, determinism,
//! one-line errors with a non-zero exit.

use std::process::Command;

fn injury_sim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
}

/// Runs the example case into `out`.
fn run_example(out: &std::path::Path) {
    let status = injury_sim()
        .arg("run")
        .arg(example())
        .arg("--out")
        .arg(out)
        .status()
        .unwrap();
    assert!(status.success());
}

fn example() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/examples/head_drop.toml")
}

/// Same input, same bytes out.
#[test]
fn same_case_twice_gives_identical_channels() {
    let dir = tempfile::tempdir().unwrap();
    let mut outputs = Vec::new();
    for k in 0..2 {
        let out = dir.path().join(format!("run{k}"));
        run_example(&out);
        outputs.push(std::fs::read(out.join("channels.csv")).unwrap());
    }
    assert!(outputs[0].len() > 1000);
    assert_eq!(outputs[0], outputs[1]);
}

/// The example's head drop: impact speed √(2·g·h) = 2.716 m/s onto k =
/// 2.5e6 N/m gives a peak of v·√(k·m)/m = 205.5 g.
#[test]
fn example_head_drop_peak() {
    let dir = tempfile::tempdir().unwrap();
    run_example(dir.path());
    let mut r = csv::Reader::from_path(dir.path().join("channels.csv")).unwrap();
    let i = r
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == "head_az (m/s2)")
        .unwrap();
    let peak = r
        .records()
        .map(|x| x.unwrap()[i].parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max)
        / 9.81;
    let v = (2.0 * 9.81 * 0.376_f64).sqrt();
    let expected = v * (2.5e6 * 4.54_f64).sqrt() / 4.54 / 9.81;
    // Output every 0.1 ms on a 4.2 ms half-sine: the sampled peak is within 0.3 %.
    assert!(
        (peak / expected - 1.0).abs() < 3e-3,
        "{peak} g vs {expected} g"
    );
}

/// Engine and criteria together: a linear-spring head drop is a half-sine
/// pulse of peak A = v·ω/g and duration π/ω, whose HIC is
/// 0.4146·π·(v/g)^2.5·ω^1.5 (closed form, Gibson & Ashby 1997 [D] of the
/// project's reference; 0.4146 = max over the window of (sin-average)^2.5 ·
/// window fraction). `injury-sim criteria` on the run's channels gives it.
#[test]
fn head_drop_hic_matches_half_sine_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    run_example(dir.path());
    let out = injury_sim()
        .args([
            "criteria",
            "--head-accel",
            "head_ax,head_ay,head_az",
            "--no-filter",
            "--format",
            "json",
        ])
        .arg(dir.path().join("channels.csv"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let json = &json[0];
    let hic = json["HIC36"].as_f64().unwrap();
    let (v, w) = ((2.0 * 9.81 * 0.376_f64).sqrt(), (2.5e6 / 4.54_f64).sqrt());
    let exact = 0.4146 * std::f64::consts::PI * (v / 9.81).powf(2.5) * w.powf(1.5);
    // 10 kHz samples on a 4.2 ms pulse: the window ends fall on samples (≈ 0.1 %).
    assert!((hic / exact - 1.0).abs() < 3e-3, "HIC {hic} vs {exact}");
    assert!(
        (json["HIC36 t2 (s)"].as_f64().unwrap() - json["HIC36 t1 (s)"].as_f64().unwrap()) < 4.3e-3
    );
}
