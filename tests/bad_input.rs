//! Bad input gives a one-line error naming the file, the field and the value,
//! a non-zero exit and no panic; a diverging run says when and where, and
//! keeps the channels computed so far.

use std::path::Path;
use std::process::Command;

const GOOD: &str = r#"
[simulation]
end_time = 0.05

[[characteristic]]
name = "skin"
loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]

[[body]]
name = "ball"
mass = 1.0
position = [0.0, 0.0, 0.2]
inertia = [0.004, 0.004, 0.004]

[[body.ellipsoid]]
name = "ball_e"
semi_axes = [0.1, 0.1, 0.1]
characteristic = "skin"

[[joint]]
name = "free"
kind = "free"
parent = "world"
child = "ball"

[[surface]]
name = "ground"
shape = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[contact]]
a = ["ball"]
b = ["ground"]

[[sensor]]
name = "ball"
kind = "position"
body = "ball"
"#;

/// Runs `injury-sim run` on `toml` (written as case.toml in `dir`); returns stderr.
fn fails(dir: &Path, toml: &str) -> String {
    let case = dir.join("case.toml");
    std::fs::write(&case, toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("run")
        .arg(&case)
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "expected failure for:\n{toml}");
    assert_eq!(
        out.status.code(),
        Some(1),
        "exit code (a panic gives 101): {err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(
        err.contains("case.toml") || err.contains(".obj") || err.contains(".stl"),
        "names the file: {err}"
    );
    err
}

/// Runs `injury-sim run` on `toml` in a fresh folder; its output and stderr.
fn run_text(toml: &str) -> (std::process::Output, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("case.toml"), toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .args(["run", "case.toml", "--out", "out"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    (out, err)
}

fn check(toml: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let err = fails(dir.path(), toml);
    for n in needles {
        assert!(err.contains(n), "{err:?} should mention {n:?}");
    }
}

#[test]
fn the_good_case_runs() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("case.toml"), GOOD).unwrap();
    let st = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("run")
        .arg(dir.path().join("case.toml"))
        .arg("--out")
        .arg(dir.path().join("out"))
        .status()
        .unwrap();
    assert!(st.success());
}

#[test]
fn malformed_toml() {
    check(&GOOD.replace("mass = 1.0", "mass = = 1.0"), &["line 11"]);
}

#[test]
fn unknown_field() {
    check(
        &GOOD.replace("mass = 1.0", "mass = 1.0\nmas = 2.0"),
        &["unknown field", "mas"],
    );
}

#[test]
fn joint_naming_unknown_body() {
    check(
        &GOOD.replace("child = \"ball\"", "child = \"bal\""),
        &["joint 'free' child", "bal", "no body"],
    );
}

#[test]
fn negative_mass() {
    check(
        &GOOD.replace("mass = 1.0", "mass = -1.0"),
        &["body 'ball' mass", "-1"],
    );
}

#[test]
fn inertia_not_positive_definite_or_not_triangle() {
    check(
        &GOOD.replace(
            "inertia = [0.004, 0.004, 0.004]",
            "inertia = [0.004, -0.004, 0.004]",
        ),
        &["inertia", "positive definite"],
    );
    check(
        &GOOD.replace(
            "inertia = [0.004, 0.004, 0.004]",
            "inertia = [0.001, 0.001, 0.004]",
        ),
        &["inertia", "triangle"],
    );
}

#[test]
fn zero_semi_axis() {
    check(
        &GOOD.replace("semi_axes = [0.1, 0.1, 0.1]", "semi_axes = [0.1, 0.0, 0.1]"),
        &["ellipsoid 'ball_e' semi_axes[1]", "0"],
    );
}

#[test]
fn non_monotone_loading_curve() {
    check(
        &GOOD.replace("[0.02, 3000.0]", "[0.005, 3000.0]"),
        &["characteristic 'skin' loading[2]", "increase"],
    );
    check(
        &GOOD.replace("[0.02, 3000.0]", "[0.02, 500.0]"),
        &["loading[2]", "decrease"],
    );
}

#[test]
fn nan_and_infinite_numbers() {
    check(
        &GOOD.replace("position = [0.0, 0.0, 0.2]", "position = [0.0, nan, 0.2]"),
        &["body 'ball' position", "NaN"],
    );
    check(&GOOD.replace("mass = 1.0", "mass = inf"), &["mass", "inf"]);
}

#[test]
fn missing_and_malformed_mesh() {
    let mesh = |file: &str| {
        GOOD.replace(
            "shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]",
            &format!("shape = \"mesh\"\nfile = \"{file}\""),
        )
    };
    check(
        &mesh("nowhere.obj"),
        &["surface 'ground' file", "nowhere.obj"],
    );
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 7\n").unwrap();
    let err = fails(dir.path(), &mesh("bad.obj"));
    assert!(err.contains("bad.obj"), "{err}");
    std::fs::write(
        dir.path().join("bad.stl"),
        "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
    )
    .unwrap();
    let err = fails(dir.path(), &mesh("bad.stl"));
    assert!(err.contains("bad.stl"), "{err}");
}

/// A square of two triangles (1-2-3, 1-3-4) plus `extra` faces.
fn square_obj(extra: &str) -> String {
    format!("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\nf 1 2 3\nf 1 3 4\n{extra}")
}

/// Mesh faults that double a stiffness or let a ball through: each names
/// the file and the triangle.
#[test]
fn duplicated_flipped_and_non_manifold_triangles() {
    let mesh = GOOD.replace(
        "shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]",
        "shape = \"mesh\"\nfile = \"m.obj\"",
    );
    for (extra, needles) in [
        ("f 3 1 2\n", &["m.obj", "triangle 2 repeats triangle 0"][..]),
        (
            "f 1 3 5\n",
            &[
                "m.obj",
                "triangle 2: edge 0-2 is shared by more than two triangles",
            ][..],
        ),
        (
            "f 2 3 5\n",
            &["m.obj", "triangle 2 is wound against its neighbour 0"][..],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("m.obj"), square_obj(extra)).unwrap();
        let err = fails(dir.path(), &mesh);
        for n in needles {
            assert!(err.contains(n), "{err:?} should mention {n:?}");
        }
    }
}

/// A linear characteristic has no table to end, so without
/// `max_deflection` a ball could sink through the surface silently; its
/// deepest allowed penetration is 90 % of where the plane would lose it
/// (the ball's whole 0.2 m thickness), and a run that gets there stops
/// with the usual message.
#[test]
fn linear_pad_without_bottoming_stops_at_the_ball_s_size() {
    let soft = GOOD
        .replace(
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]",
            "stiffness = 10.0",
        )
        .replace("end_time = 0.05", "end_time = 1.0");
    let (out, err) = run_text(&soft);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("deeper than its characteristic allows (0.1800 m)"),
        "{err}"
    );
}

/// An unloading table above the loading table would give energy back that
/// was never put in.
#[test]
fn unloading_above_loading() {
    check(
        &GOOD.replace(
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]",
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]\nunloading = [[0.0, 0.0], [0.01, 1500.0], [0.02, 2000.0]]",
        ),
        &["characteristic 'skin' unloading", "0.01", "above the loading"],
    );
}

/// The same pair in two contacts would count its force twice.
#[test]
fn the_same_pair_twice() {
    check(
        &GOOD.replace(
            "[[contact]]\na = [\"ball\"]\nb = [\"ground\"]",
            "[[contact]]\na = [\"ball\"]\nb = [\"ground\"]\n[[contact]]\nname = \"again\"\na = [\"ball_e\"]\nb = [\"ground\"]",
        ),
        &["contact 'again'", "ball_e", "ground", "already"],
    );
}

#[test]
fn initial_penetration_deeper_than_table() {
    check(
        &GOOD.replace("position = [0.0, 0.0, 0.2]", "position = [0.0, 0.0, 0.05]"),
        &["initial penetration", "ball_e", "ground", "t = 0.000000"],
    );
}

/// A much too stiff contact for the step diverges: the error names the time
/// and the body, and the channels up to then are on disk.
#[test]
fn diverging_run_reports_time_and_body_and_keeps_channels() {
    let dir = tempfile::tempdir().unwrap();
    let toml = GOOD
        .replace(
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]",
            "stiffness = 1e12",
        )
        .replace("end_time = 0.05", "end_time = 0.5\ntime_step = 1e-4")
        .replace("position = [0.0, 0.0, 0.2]", "position = [0.0, 0.0, 0.2]\n");
    let err = fails(dir.path(), &toml);
    assert!(err.contains("run stopped at t ="), "{err}");
    assert!(err.contains("ball"), "{err}");
    let csv = std::fs::read_to_string(dir.path().join("out/channels.csv")).unwrap();
    assert!(csv.lines().count() > 10, "channels kept");
}

/// A run whose energy balance error exceeds 2 % of the energy in play (a
/// stiff contact at a coarse step: ω·dt = 1) finishes, but says so on the
/// terminal, naming the time and the contact.
#[test]
fn energy_balance_warning_names_time_and_contact() {
    let stiff =
        GOOD.replace(
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 3000.0]]",
            "stiffness = 1e8",
        )
        .replace("end_time = 0.05", "end_time = 0.05\ntime_step = 1e-4")
        .replace(
            "child = \"ball\"",
            "child = \"ball\"\nvelocity = [0.0, 0.0, -2.0]",
        )
        .replace(
            "[[contact]]\na = [\"ball\"]",
            "[[contact]]\nname = \"floor\"\na = [\"ball\"]",
        ) + "[[sensor]]\nname = \"floor\"\nkind = \"contact_force\"\ncontact = \"floor\"\n";
    let (out, err) = run_text(&stiff);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("warning: energy balance error"), "{err}");
    assert!(
        err.contains("(limit 2 %) at t = 0.0") && err.contains("contact 'floor'"),
        "{err}"
    );
}

/// Run sizes that would exhaust memory or never end, and bodies too heavy
/// to be meant: one-line errors before the run.
#[test]
fn run_size_and_mass_bounds() {
    check(
        &GOOD.replace("end_time = 0.05", "end_time = 0.05\ntime_step = 1e-300"),
        &["simulation.time_step", "1e-300", "steps"],
    );
    check(
        &GOOD.replace("end_time = 0.05", "end_time = 1e12"),
        &["simulation.time_step", "steps"],
    );
    check(
        &GOOD.replace("end_time = 0.05", "end_time = 1000.0\noutput_rate = 100000"),
        &[
            "simulation.output_rate",
            "1.0000e8 rows of 10 columns",
            "9.686 GiB",
        ],
    );
    check(
        &GOOD.replace("mass = 1.0", "mass = 1e300"),
        &["body 'ball' mass", "1e300"],
    );
}

/// A mesh scaled until its triangles' size would overflow is refused (it
/// leaves the scene), not left to make NaN normals.
#[test]
fn mesh_scaled_past_finite() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("m.obj"), square_obj("")).unwrap();
    let mesh = GOOD.replace(
        "shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]",
        "shape = \"mesh\"\nfile = \"m.obj\"\nscale = 1e308",
    );
    let err = fails(dir.path(), &mesh);
    assert!(
        err.contains("m.obj") && err.contains("beyond the ±1e4 m"),
        "{err}"
    );
}

/// Only one file of a case may set [simulation]: a second one names both.
#[test]
fn second_simulation_table() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("base.toml"), GOOD).unwrap();
    let err = fails(
        dir.path(),
        "include = [\"base.toml\"]\n[simulation]\nend_time = 0.1\n",
    );
    assert!(
        err.contains("base.toml") && err.contains("only one file"),
        "{err}"
    );
}

/// `study --jobs 0` and `certify --root` on a folder without the tests.
#[test]
fn jobs_zero_and_missing_certification_root() {
    let err = error_of_command(
        "study",
        &["cases/studies/pedestrian_head_padding.toml", "--jobs", "0"],
    );
    assert!(err.contains("--jobs 0"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().to_string_lossy().to_string();
    let err = error_of_command("certify", &["--root", &root]);
    assert!(
        err.contains("no cases/certification/head_drop.toml there"),
        "{err}"
    );
}

fn error_of_command(command: &str, args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg(command)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{command} {args:?}");
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A duplicated key names itself; a body starting wholly below the ground
/// plane (it would fall through unseen) stops the run at t = 0.
#[test]
fn duplicate_key_and_body_below_the_ground() {
    check(
        &GOOD.replace("mass = 1.0", "mass = 1.0\nmass = 2.0"),
        &["line 11", "duplicate key `mass`"],
    );
    check(
        &GOOD.replace("position = [0.0, 0.0, 0.2]", "position = [0.0, 0.0, -0.5]"),
        &["'ball_e' starts wholly behind the plane 'ground'"],
    );
}
