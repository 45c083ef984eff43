//! `injury-sim criteria` end to end: JSON keys, the simulator's `NAME (UNIT)`
//! headers, ISO-MME input, and one-line errors (no panic) for bad input.

use std::io::Write;
use std::process::{Command, Output};

const NCAP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ncap");
const MME: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/criteria/iso_mme_corolla"
);
const HEAD: &str = "head_ax_g,head_ay_g,head_az_g";

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("criteria")
        .args(args)
        .output()
        .unwrap()
}

/// The JSON record of the one test of a call.
fn json(args: &[&str]) -> serde_json::Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().map(Vec::len), Some(1), "{v}");
    v[0].clone()
}

#[test]
fn ncap_json_has_the_head_keys() {
    let file = format!("{NCAP}/toyota_corolla.csv");
    let v = json(&[&file, "--head-accel", HEAD, "--format", "json"]);
    for key in [
        "HIC15",
        "HIC15 t1 (s)",
        "HIC15 t2 (s)",
        "HIC36",
        "head 3 ms continuous (g)",
        "head 3 ms cumulative (g)",
    ] {
        assert!(v[key].is_f64(), "{key} missing in {v}");
    }
    assert_eq!(v["HIC15 rating"], "met green");
    // Independent value (tests/data/criteria/crosscheck_ncap.py), CFC 1000.
    assert!((v["HIC15"].as_f64().unwrap() - 205.703160726).abs() < 1e-6);
    assert!(
        (v["HIC15 t2 (s)"].as_f64().unwrap() - v["HIC15 t1 (s)"].as_f64().unwrap() - 0.015).abs()
            < 1e-9
    );
    let raw = json(&[
        &file,
        "--head-accel",
        HEAD,
        "--format",
        "json",
        "--no-filter",
    ]);
    assert!((raw["HIC15"].as_f64().unwrap() - 205.750978017).abs() < 1e-6);
}

#[test]
fn iso_mme_folder_by_channel_codes() {
    let codes = "11HEAD0000H3ACXA,11HEAD0000H3ACYA,11HEAD0000H3ACZA";
    // Filter class A: the channels are taken as CFC 1000 already, so they
    // are not filtered again — the HIC15 of the CSV's same values unfiltered
    // (205.703 would be a second CFC 1000 pass).
    let v = json(&[MME, "--head-accel", codes, "--format", "json"]);
    assert!((v["HIC15"].as_f64().unwrap() - 205.750978017).abs() < 1e-6);
    // The same three channels by one pattern.
    let v = json(&[MME, "--head-accel", "11HEAD0000H3AC?A", "--format", "json"]);
    assert!((v["HIC15"].as_f64().unwrap() - 205.750978017).abs() < 1e-6);
}

fn temp_csv(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new().suffix(".csv").tempfile().unwrap();
    f.write_all(text.as_bytes()).unwrap();
    f
}

/// A simulator-style file: 60 ms at 10 kHz, a 40 g, 30 ms half-sine head pulse
/// in m/s², femur and tibia loads.
fn simulator_csv() -> String {
    let mut s = String::from("time (s),head_ax (m/s2),head_ay (m/s2),head_az (m/s2),femur_l_fz (N),tibia_mx (Nm),tibia_my (Nm),tibia_fz (N)\n");
    for k in 0..600 {
        let t = k as f64 * 1e-4;
        let p = if (0.01..=0.04).contains(&t) {
            (std::f64::consts::PI * (t - 0.01) / 0.03).sin()
        } else {
            0.0
        };
        let a = 40.0 * 9.80665 * p;
        writeln!(
            s,
            "{t},{a},0,0,{},{},0,{}",
            -8000.0 * p,
            100.0 * p,
            -4000.0 * p
        )
        .unwrap();
    }
    s
}

use std::fmt::Write as _;

#[test]
fn simulator_headers_select_by_name_and_infer_units() {
    let f = temp_csv(&simulator_csv());
    let path = f.path().to_str().unwrap();
    let args = [
        path,
        "--head-accel",
        "head_ax,head_ay,head_az (m/s2)",
        "--femur-force",
        "femur_l_fz",
        "--tibia",
        "tibia_mx,tibia_my,tibia_fz",
        "--format",
        "json",
        "--no-filter",
    ];
    let v = json(&args);
    // 40 g half-sine of 30 ms, HIC15 window-limited: closed form (see criteria_hic.rs)
    // 40^2.5·0.03·(2/π)^2.5·x^−1.5·sin^2.5(πx/2) at x = 15/30.
    let x: f64 = 0.5;
    let want = 40f64.powf(2.5)
        * 0.03
        * (2.0 / std::f64::consts::PI).powf(2.5)
        * x.powf(-1.5)
        * (std::f64::consts::PI * x / 2.0).sin().powf(2.5);
    assert!(
        (v["HIC15"].as_f64().unwrap() - want).abs() < 1e-3 * want,
        "{v}"
    );
    let femur = &v["femur peak compression (N)"];
    assert!((femur.as_f64().unwrap() - 8000.0).abs() < 1e-6, "{v}");
    // 8 kN half-sine: D(F) = 30 ms·(1 − (2/π)·asin(F/8 kN)); U = max F/L(D(F))
    // with L = 9070 − 151 000·D (D < 10 ms) else 7560, scanned densely in F.
    let u = (1..=8000)
        .map(|f| f as f64)
        .map(|f| {
            let d = 0.03 * (1.0 - 2.0 / std::f64::consts::PI * (f / 8000.0).asin());
            f / if d < 0.01 {
                9070.0 - 151_000.0 * d
            } else {
                7560.0
            }
        })
        .fold(0.0, f64::max);
    // Sampling at 10 kHz (interpolated crossings) moves U by well under 1e-3.
    let mut ncap_args = args.to_vec();
    ncap_args.extend(["--protocol", "euro-ncap-frontal"]);
    let ncap = json(&ncap_args);
    let utilisation = &ncap["femur Euro NCAP corridor utilisation"];
    assert!(
        (utilisation.as_f64().unwrap() - u).abs() < 1e-3,
        "{u} {ncap}"
    );
    let ti = 100.0 / 225.0 + 4000.0 / 35_900.0;
    assert!((v["tibia index"].as_f64().unwrap() - ti).abs() < 1e-9);
}

#[test]
fn table_and_csv_formats() {
    let file = format!("{NCAP}/ford_f_150.csv");
    let out = run(&[&file, "--head-accel", HEAD]);
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(
        table.contains("HIC15") && table.contains("700") && table.contains("green"),
        "{table}"
    );
    let out = run(&[&file, "--head-accel", HEAD, "--format", "csv"]);
    let csv = String::from_utf8(out.stdout).unwrap();
    assert!(
        csv.starts_with("test,HIC15,HIC15 rating,HIC15 t1 (s),"),
        "{csv}"
    );
    assert!(
        csv.lines()
            .nth(1)
            .unwrap()
            .starts_with(&format!("{file},189.26")),
        "{csv}"
    );
}

/// Runs on a bad file and returns stderr, checking it is one line, names the file, and the exit code is 1.
fn failing(text: &str, args: &[&str], expect: &[&str]) {
    let f = temp_csv(text);
    let path = f.path().to_str().unwrap().to_string();
    let mut all = vec![path.as_str()];
    all.extend_from_slice(args);
    let out = run(&all);
    let all = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{all}");
    assert!(!all.contains("panicked"), "{all}");
    // Warnings (a resultant of one axis) may come first; the error is one line.
    let rest: Vec<&str> = all
        .lines()
        .filter(|l| !l.starts_with("warning: "))
        .collect();
    assert_eq!(rest.len(), 1, "{all}");
    let err = rest[0];
    assert!(err.starts_with("error: ") && err.contains(&path), "{err}");
    for e in expect {
        assert!(err.contains(e), "{err:?} should contain {e:?}");
    }
}

#[test]
fn bad_input_gives_one_line_errors() {
    let good = "time_s,a\n0,1\n0.0001,2\n0.0002,3\n";
    failing(
        good,
        &["--head-accel", "b"],
        &["no column 'b'", "time_s, a"],
    );
    failing(
        "time_s,a\n0,1\n0.0001,2\n0.00005,3\n",
        &["--head-accel", "a"],
        &["line 4", "'time_s'", "0.00005", "0.0001"],
    );
    failing(
        "time_s,a\n0,1\n0.0001,2\n0.0001,3\n",
        &["--head-accel", "a"],
        &["line 4", "not after"],
    );
    failing(
        "time_s,a\n0,1\n0.0001,2\n0.0003,3\n0.0004,3\n",
        &["--head-accel", "a"],
        &["line 4", "non-uniform", "2.0000e-4", "--resample 1.0000e-4"],
    );
    failing("", &["--head-accel", "a"], &["empty file"]);
    failing(
        "time_s,a\n0,1\n0.0001,x1\n",
        &["--head-accel", "a"],
        &["line 3", "column 'a'", "'x1'"],
    );
    failing(
        "time_s,a\n0,1\n0.0001,\n",
        &["--head-accel", "a"],
        &["line 3", "column 'a'", "''"],
    );
    failing(
        good,
        &["--head-accel", "a", "--no-filter"],
        &[
            "head (a)",
            "3 samples",
            "HIC over a 15.000 ms window",
            "151",
        ],
    );
    failing(
        "time_s,a\n0,1\n0.0001,2,7\n",
        &["--head-accel", "a"],
        &["line 3"],
    );
    failing(
        good,
        &["--tibia", "a,a"],
        &["--tibia takes 3 channel(s), got 2: a,a"],
    );
    failing(good, &[], &["no channels selected"]);
    failing(
        good,
        &["--femur-force", "a", "--time-column", "t"],
        &["no column 't'"],
    );
    failing(
        "time (s),f (mm)\n0,1\n0.0001,2\n",
        &["--femur-force", "f"],
        &["unit 'mm'", "column 'f'"],
    );
}

#[test]
fn non_uniform_sampling_is_accepted_with_resample() {
    let mut s = String::from("time_s,a\n");
    let mut t = 0.0;
    for k in 0..400 {
        writeln!(s, "{t},{}", 30.0 + (k % 3) as f64).unwrap();
        t += if k % 2 == 0 { 1e-4 } else { 1.5e-4 };
    }
    let f = temp_csv(&s);
    let path = f.path().to_str().unwrap();
    let out = run(&[path, "--head-accel", "a", "--format", "json"]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&[
        path,
        "--head-accel",
        "a",
        "--format",
        "json",
        "--resample",
        "0.0001",
    ]);
    assert!(v["HIC15"].as_f64().unwrap() > 0.015 * 30f64.powf(2.5));
}

/// `--protocol` rates by one protocol only: FMVSS 208 (the default) gives
/// HIC15 against 700 and no Euro NCAP points or pedestrian band; Euro NCAP
/// gives points; GTR 9 rates HIC15 against the headform limit 1000 alone.
/// The same HIC15 value in all three.
#[test]
fn protocol_selects_one_set_of_limits() {
    let file = format!("{NCAP}/ford_f_150.csv");
    let table = |protocol: Option<&str>| {
        let mut args = vec![file.as_str(), "--head-accel", HEAD];
        if let Some(p) = protocol {
            args.extend(["--protocol", p]);
        }
        let out = run(&args);
        assert!(out.status.success(), "{out:?}");
        String::from_utf8(out.stdout).unwrap()
    };
    let hic15_line = |text: &str| {
        text.lines()
            .find(|l| l.starts_with("HIC15 "))
            .unwrap()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    };
    let default = table(None);
    assert_eq!(default, table(Some("fmvss208")), "the default is fmvss208");
    let line = hic15_line(&default);
    assert!(
        line.ends_with("met green FMVSS 208 S6.2(b)") && line.contains(" 700.0000 "),
        "{line}"
    );
    assert!(!default.contains("pts") && !default.contains("headform") && !default.contains("NCAP"));
    let ncap = table(Some("euro-ncap-frontal"));
    assert!(hic15_line(&ncap).contains("/4 pts"), "{ncap}");
    assert!(!ncap.contains("FMVSS") && !ncap.contains("GTR"), "{ncap}");
    let gtr = table(Some("gtr9-pedestrian"));
    let gtr_line = hic15_line(&gtr);
    assert!(
        gtr_line.contains(" 1000.0000 ")
            && gtr_line.ends_with("met green UN GTR 9 / UN R127 adult headform"),
        "{gtr_line}"
    );
    assert!(!gtr.contains("FMVSS") && !gtr.contains("Euro NCAP") && !gtr.contains(" 700.0000 "));
    let value = |l: &str| l.split(' ').nth(2).unwrap().to_string();
    assert_eq!(value(&line), value(&gtr_line));
}

/// `--help` lists the protocols and the default; an unknown one is clap's
/// usage error (exit 2) naming the value and the possible ones.
#[test]
fn protocol_help_and_bad_value() {
    let help = run(&["--help"]);
    let text = String::from_utf8(help.stdout).unwrap();
    for p in [
        "fmvss208",
        "euro-ncap-frontal",
        "gtr9-pedestrian",
        "[default: fmvss208]",
    ] {
        assert!(text.contains(p), "{p} missing from --help:\n{text}");
    }
    let file = format!("{NCAP}/ford_f_150.csv");
    let out = run(&[&file, "--head-accel", HEAD, "--protocol", "euro-ncap-side"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    let first = err.lines().next().unwrap();
    assert!(
        first.starts_with("error: invalid value 'euro-ncap-side' for '--protocol"),
        "{err}"
    );
    assert!(
        err.contains("fmvss208, euro-ncap-frontal, gtr9-pedestrian") && !err.contains("panicked")
    );
}

/// Chest deflection of a steady compression ramp D(t) = v·t (the J211
/// channel negative in compression): the CFC 180 filter passes a linear
/// trend unchanged, so the peak is v·t_end and VC = 1.3·(D/0.229 m)·v at
/// the last sample the 4-point difference reaches (UN R94 SF and b).
#[test]
fn chest_deflection_and_vc_of_a_ramp() {
    let (v, dt, n) = (1.0, 1e-4, 400);
    let mut s = String::from("time (s),sternum (m)\n");
    for k in 0..n {
        writeln!(s, "{},{}", k as f64 * dt, -v * k as f64 * dt).unwrap();
    }
    let f = temp_csv(&s);
    let args = [f.path().to_str().unwrap(), "--chest-deflection", "sternum"];
    let out = json(&[&args[..], &["--format", "json"]].concat());
    let peak = v * (n - 1) as f64 * dt;
    let got = out["chest deflection (mm)"].as_f64().unwrap();
    // Rounding through the two filter passes: ~5e-10 of the value.
    assert!((got - peak * 1e3).abs() < 1e-8 * peak * 1e3, "{out}");
    let vc = 1.3 * v * (n - 3) as f64 * dt / 0.229 * v;
    // The slope near the record's end, through the padding: ~5e-8 of it.
    assert!(
        (out["VC (m/s)"].as_f64().unwrap() - vc).abs() < 1e-6 * vc,
        "{out}"
    );
    assert_eq!(out["chest deflection rating"], "met green");
}

/// Legform peaks of constant channels (a constant passes the CFC 180
/// filter exactly), the bending angle given in rad and the shear in m,
/// rated against GTR 9 (170 g, 19°, 6 mm).
#[test]
fn legform_peaks_in_degrees_and_millimetres() {
    let mut s = String::from("time (s),tibia_a (g),knee_bend (rad),knee_shear (m)\n");
    for k in 0..300 {
        writeln!(s, "{},-120,0.4,0.007", k as f64 * 1e-4).unwrap();
    }
    let f = temp_csv(&s);
    let path = f.path().to_str().unwrap();
    let args = [
        path,
        "--legform",
        "tibia_a,knee_bend,knee_shear",
        "--protocol",
        "gtr9-pedestrian",
        "--format",
        "json",
    ];
    let v = json(&args);
    assert!((v["legform tibia acceleration (g)"].as_f64().unwrap() - 120.0).abs() < 1e-9);
    let deg = 0.4f64.to_degrees();
    assert!(
        (v["knee bending angle (deg)"].as_f64().unwrap() - deg).abs() < 1e-9,
        "{v}"
    );
    assert!((v["knee shear displacement (mm)"].as_f64().unwrap() - 7.0).abs() < 1e-9);
    assert_eq!(v["knee bending angle rating"], "exceeded red");
    assert_eq!(v["knee shear displacement rating"], "exceeded red");
    assert_eq!(v["legform tibia acceleration rating"], "met green");
}
