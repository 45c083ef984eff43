//! The robustness studies (cases/studies/robustness_*.toml) as a smoke
//! test: the same Latin hypercubes over the whole valid input space, 25
//! runs of each instead of 500. Every run must finish (none failed or
//! panicked) and carry a plausibility verdict. The full studies are run with
//! `injury-sim study cases/studies/robustness_pedestrian.toml` (and
//! `…_occupant.toml`); their figures are in README.md.

use injury_sim::study::{self, Outcome, Spec, BASES};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the shipped study `file` with `samples` runs; returns (runs, implausible).
fn smoke(file: &str, samples: usize) -> (usize, usize) {
    let path = root().join("cases/studies").join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("samples = 500\n"), "{file}: 500 samples");
    let text = text.replace("samples = 500\n", &format!("samples = {samples}\n"));
    let spec = Spec::parse(Path::new(file), &text, BASES).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let options = study::Options {
        jobs: 2,
        reports: false,
        resume: false,
        shard: None,
        out: dir.path().into(),
        root: root(),
    };
    let done =
        study::run_study(&spec, &options, &AtomicBool::new(false), |_| {}, |_, _| {}).unwrap();
    let failed: Vec<String> = done
        .results
        .records
        .values()
        .filter_map(|r| match &r.outcome {
            Outcome::Failed(why) => Some(format!("run {}: {why}", r.index)),
            Outcome::Done(_) => None,
        })
        .collect();
    assert!(failed.is_empty(), "{file}: {failed:?}");
    for r in done.results.records.values() {
        assert!(
            done.results.value(r.index, "plausibility").is_some(),
            "{file}: run {} has no plausibility verdict",
            r.index
        );
    }
    (done.results.records.len(), done.results.implausible())
}

#[test]
fn robustness_smoke_runs_finish_with_a_verdict() {
    for file in ["robustness_pedestrian.toml", "robustness_occupant.toml"] {
        let (runs, implausible) = smoke(file, 25);
        assert_eq!(runs, 25);
        eprintln!("{file}: {runs} runs, 0 failed, {implausible} implausible");
    }
}
