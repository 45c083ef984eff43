//! Reliability at the command line (issue 18): a run too large for memory
//! is refused before it starts (and `--force` overrides the check), every
//! point and length of a case stays inside the scene after scaling, and
//! output into a pipe closed early (`| head`) ends quietly for `run`,
//! `criteria` and `study`.

use std::path::Path;
use std::process::{Command, Output, Stdio};

/// The head drop of cases/examples, shortened to 0.05 s.
fn head_drop() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/examples/head_drop.toml");
    std::fs::read_to_string(path)
        .unwrap()
        .replace("end_time = 0.3", "end_time = 0.05")
}

fn injury_sim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
}

/// `injury-sim run` of `toml` (as c.toml, with `files` beside it) plus `extra` arguments.
fn run(toml: &str, files: &[(&str, &str)], extra: &[&str]) -> (Output, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("c.toml"), toml).unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let out = injury_sim()
        .args(["run", "c.toml", "--out", "out"])
        .args(extra)
        .current_dir(dir.path())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (out, err)
}

/// A one-line error with exit code 1 (a panic gives 101) naming the case file.
fn one_line_error(toml: &str, files: &[(&str, &str)], needles: &[&str]) {
    let (out, err) = run(toml, files, &[]);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(err.contains("c.toml"), "names the file: {err}");
    for n in needles {
        assert!(err.contains(n), "{err:?} should mention {n:?}");
    }
}

/// 1000 s at 100 kHz output: 1e8 rows of the head drop's 14 columns (time,
/// acceleration and its resultant, ...) are 1e8 × (14 × 8 + 24) B =
/// 12.67 GiB, over the 8 GiB limit; refused before
/// the run, with the size. `--force` skips the check: the run then starts
/// (and here stops at t = 0 on a head placed wholly below the plate).
#[test]
fn output_larger_than_the_memory_limit_is_refused_unless_forced() {
    let big = head_drop().replace("end_time = 0.05", "end_time = 1000.0\noutput_rate = 100000");
    let big = big.replace("output_rate = 10000\n", "");
    one_line_error(
        &big,
        &[],
        &[
            "simulation.output_rate = 100000.0",
            "1.0000e8 rows of 14 columns",
            "12.666 GiB",
            "8 GiB limit",
            "--force",
        ],
    );
    let below = big.replace("[0.0, 0.0, 0.4760]", "[0.0, 0.0, -0.5]");
    let (out, err) = run(&below, &[], &["--force"]);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("starts wholly behind the plane"), "{err}");
    // Just under the limit (1e8 rows of 10 columns would be 9.7 GiB; 6e7 of
    // 14 are 7.60 GiB) the check passes: it is the size, not the duration.
    let under = head_drop().replace("end_time = 0.05", "end_time = 6000.0");
    let under = under.replace("[0.0, 0.0, 0.4760]", "[0.0, 0.0, -0.5]");
    let (out, err) = run(&under, &[], &[]);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("starts wholly behind the plane"), "{err}");
}

const SQUARE: &str = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n";

fn as_mesh(toml: &str, extra: &str) -> String {
    toml.replace(
        "shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]",
        &format!("shape = \"mesh\"\nfile = \"sq.obj\"\n{extra}"),
    )
}

/// Points and lengths past 10 km, given or reached by scaling a mesh, are
/// refused with the field and value; before, a body at 1.7e308 m ran into a
/// NaN energy, semi-axes of 1e300 m into an empty filmstrip, and a mesh
/// offset by 1.7e308 m ran as if it were not there.
#[test]
fn geometry_beyond_the_scene_is_refused() {
    let case = head_drop();
    one_line_error(
        &case.replace("[0.0, 0.0, 0.4760]", "[1.7e308, 0.0, 0.4760]"),
        &[],
        &["body 'head' position", "1.7e308", "within ±1e4 m"],
    );
    one_line_error(
        &case.replace("[0.1, 0.1, 0.1]", "[1e300, 1e300, 1e300]"),
        &[],
        &[
            "ellipsoid 'head_skin' semi_axes[0]",
            "1e300",
            "at most 1e4 m",
        ],
    );
    one_line_error(
        &case.replace("point = [0.0, 0.0, 0.0]", "point = [0.0, -2e4, 0.0]"),
        &[],
        &["surface 'plate' point", "within ±1e4 m"],
    );
    let square = [("sq.obj", SQUARE)];
    one_line_error(
        &as_mesh(&case, "offset = [1.7e308, 0.0, 0.0]"),
        &square,
        &["surface 'plate' offset", "within ±1e4 m"],
    );
    // Vertices of 1 m scaled by 2e4, or by 5e3 and offset by 6e3 m, leave the scene.
    for extra in ["scale = 2e4", "scale = 5e3\noffset = [6e3, 0.0, 0.0]"] {
        one_line_error(
            &as_mesh(&case, extra),
            &square,
            &["sq.obj", "vertex 1", "beyond the ±1e4 m"],
        );
    }
    // A millimetre mesh scaled to metres is still fine.
    let mm = "v -1000 -1000 0\nv 1000 -1000 0\nv 1000 1000 0\nv -1000 1000 0\nf 1 2 3\nf 1 3 4\n";
    let (out, err) = run(&as_mesh(&case, "scale = 0.001"), &[("sq.obj", mm)], &[]);
    assert!(out.status.success(), "{err}");
}

/// Spawns `args` with stdout (and, with `close_stderr`, stderr) a pipe
/// closed before the command writes, in the repository; waits for it.
fn with_closed_pipe(args: &[&str], close_stderr: bool) -> (std::process::ExitStatus, String) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut child = injury_sim()
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    if close_stderr {
        drop(child.stderr.take());
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Exit 0, or killed by SIGPIPE (13) as other command-line tools are; never
/// a panic (exit 101) or another signal.
#[cfg(unix)]
fn quiet(status: std::process::ExitStatus, err: &str, what: &str) {
    use std::os::unix::process::ExitStatusExt;
    assert!(!err.contains("panicked"), "{what}: {err}");
    assert!(
        status.success() || status.signal() == Some(libc::SIGPIPE),
        "{what}: {status:?}: {err}"
    );
}

/// `run`, `criteria` and `study` with their output piped into a reader
/// that has gone (`… | head`, `… 2>&1 | head`).
#[cfg(unix)]
#[test]
fn closed_pipes_end_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("c.toml");
    std::fs::write(&case, head_drop()).unwrap();
    let study = dir.path().join("s.toml");
    std::fs::write(
        &study,
        "base = \"pedestrian\"\n[factors]\nspeed = [20, 30]\nduration = 0.02\n",
    )
    .unwrap();
    let (case, study) = (case.to_str().unwrap(), study.to_str().unwrap());
    let (run_out, study_out) = (dir.path().join("run"), dir.path().join("study"));
    let commands: [Vec<&str>; 3] = [
        vec!["run", case, "--out", run_out.to_str().unwrap()],
        vec![
            "criteria",
            "tests/data/ncap/toyota_corolla.csv",
            "--head-accel",
            "head_ax_g,head_ay_g,head_az_g",
            "--format",
            "csv",
        ],
        vec![
            "study",
            study,
            "--jobs",
            "1",
            "--out",
            study_out.to_str().unwrap(),
        ],
    ];
    for args in &commands {
        for close_stderr in [false, true] {
            // A second study into the same folder needs --resume.
            let mut args = args.clone();
            if args[0] == "study" && close_stderr {
                args.push("--resume");
            }
            let (status, err) = with_closed_pipe(&args, close_stderr);
            quiet(
                status,
                &err,
                &format!("{args:?}, stderr closed {close_stderr}"),
            );
        }
    }
    // With only stdout closed the commands did their work.
    assert!(run_out.join("channels.csv").is_file());
    let rows = std::fs::read_to_string(study_out.join("study.csv")).unwrap();
    assert_eq!(rows.lines().count(), 3, "{rows}");
}
