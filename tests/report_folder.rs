//! Report folders are replaced whole, refuse to replace what is not a
//! report, keep a failed run's channels, are named by every option that
//! changes the result, and every command finds its data from any folder.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn injury_sim(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .current_dir(cwd)
        .env_remove("INJURY_SIM_DATA")
        .args(args)
        .output()
        .expect("run injury-sim")
}

fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("cases/examples/head_drop.toml")
}

fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn a_rerun_replaces_the_folder_whole() {
    let dir = tempfile::tempdir().unwrap();
    let case = example();
    let args = ["run", case.to_str().unwrap(), "--out", "r", "-q"];
    assert!(injury_sim(dir.path(), &args).status.success());
    let first = files(&dir.path().join("r"));
    let channels = std::fs::read(dir.path().join("r/channels.csv")).unwrap();
    std::fs::write(dir.path().join("r/padding_effect.csv"), "stale").unwrap();
    std::fs::create_dir(dir.path().join("r/unpadded")).unwrap();
    assert!(injury_sim(dir.path(), &args).status.success());
    assert_eq!(
        files(&dir.path().join("r")),
        first,
        "nothing stale survives"
    );
    assert_eq!(
        std::fs::read(dir.path().join("r/channels.csv")).unwrap(),
        channels
    );
    assert_eq!(files(dir.path()), ["r"], "no staging folder left beside it");
}

#[test]
fn a_folder_that_is_not_a_report_is_left_alone() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("thesis")).unwrap();
    std::fs::write(dir.path().join("thesis/chapter1.tex"), "mine").unwrap();
    let case = example();
    let o = injury_sim(
        dir.path(),
        &["run", case.to_str().unwrap(), "--out", "thesis"],
    );
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains("thesis: exists and is not an injury-sim report folder"),
        "{e}"
    );
    assert_eq!(files(&dir.path().join("thesis")), ["chapter1.tex"]);
    // The working folder itself is never a report folder to replace.
    let o = injury_sim(dir.path(), &["run", case.to_str().unwrap(), "--out", "."]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is the working folder or contains it"));
}

#[test]
fn a_failed_run_keeps_its_channels_in_the_named_folder() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(example()).unwrap().replace(
        "position = [0.0, 0.0, 0.4760]",
        "position = [0.0, 0.0, -1.0]",
    );
    std::fs::write(dir.path().join("sunk.toml"), text).unwrap();
    let o = injury_sim(dir.path(), &["run", "sunk.toml", "--out", "r"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("the channels up to then are in r/channels.csv"),
        "{e}"
    );
    assert!(
        !e.contains("partial"),
        "the message names the report folder: {e}"
    );
    assert!(dir.path().join("r/channels.csv").is_file());
}

#[test]
fn a_bad_case_leaves_the_earlier_report_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let case = example();
    let ok = ["run", case.to_str().unwrap(), "--out", "r", "-q"];
    assert!(injury_sim(dir.path(), &ok).status.success());
    let before = files(&dir.path().join("r"));
    std::fs::write(dir.path().join("bad.toml"), "[simulation]\nend_time = -1\n").unwrap();
    let o = injury_sim(dir.path(), &["run", "bad.toml", "--out", "r"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(files(&dir.path().join("r")), before);
}

#[test]
fn certify_runs_from_any_folder() {
    let dir = tempfile::tempdir().unwrap();
    let o = injury_sim(dir.path(), &["certify", "head_drop", "--out", "cert", "-q"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(dir.path().join("cert/head_drop/checks.csv").is_file());
    let o = injury_sim(dir.path(), &["certify", "head_drop", "--root", "nowhere"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--root nowhere: no cases/certification/head_drop.toml there"));
}

#[test]
fn manoeuvre_folders_are_named_by_their_options() {
    let dir = tempfile::tempdir().unwrap();
    let run = |extra: &[&str]| {
        let mut args = vec!["manoeuvre", "straight", "--speed", "8", "-q"];
        args.extend_from_slice(extra);
        let o = injury_sim(dir.path(), &args);
        assert!(o.status.success(), "{}", stderr(&o));
    };
    run(&[]);
    run(&["--side-impact", "1", "--impact-duration", "0.1"]);
    run(&[
        "--mirror",
        "--side-impact",
        "1m/s",
        "--impact-duration",
        "0.1",
    ]);
    assert_eq!(
        files(&dir.path().join("reports/manoeuvre")),
        [
            "straight-0p-table3-8",
            "straight-0p-table3-mirror-side1m_s_0.1s-8",
            "straight-0p-table3-side1m_s_0.1s-8",
        ]
    );
}
