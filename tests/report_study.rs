//! A study's report folder: report.html with the run table linked to each
//! run's page (when the runs were reported); a Latin hypercube gets no
//! least-padding summary (its other factors vary with the padding).

use std::path::Path;
use std::process::Command;

fn study(dir: &Path, name: &str, text: &str, extra: &[&str]) -> std::path::PathBuf {
    let file = dir.join(format!("{name}.toml"));
    std::fs::write(&file, text).unwrap();
    let out = dir.join(name);
    let status = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("study")
        .arg(&file)
        .args(extra)
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success(), "{name}");
    out
}

#[test]
fn factorial_study_page_links_every_reported_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = study(
        dir.path(),
        "fact",
        r#"base = "pedestrian"
design = "factorial"
[factors]
speed = 20
offset = 0.0
duration = 0.1
[padding.windshield]
surfaces = ["windshield"]
scale = [0.5, 1.0]
thickness = 50
"#,
        &["--reports"],
    );
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    for run in ["0", "1"] {
        let link = format!("runs/{run}/report.html");
        assert!(
            html.contains(&format!("<a href=\"{link}\">{run}</a>")),
            "{link}"
        );
        assert!(out.join(&link).is_file(), "{link}");
    }
    assert!(html.contains("data:image/png;base64,"), "plots embedded");
    // The factorial summary gives least-padding rows.
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(summary.lines().count() > 1, "{summary}");
}

#[test]
fn latin_hypercube_has_no_least_padding_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = study(
        dir.path(),
        "lhs",
        r#"base = "pedestrian"
design = "latin_hypercube"
samples = 3
seed = 1
[factors]
speed = 20
offset = { from = 0.0, to = 0.3 }
duration = 0.1
[padding.frame]
surfaces = ["frame_upper"]
scale = { from = 0.25, to = 2.0 }
"#,
        &[],
    );
    let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 1, "header only:\n{summary}");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("Latin hypercube varies every factor at once"));
    assert!(out.join("hic15.png").is_file());
}
