//! `injury-sim study` (issue 7): the plan (factorial count and order, Latin
//! hypercube strata and seed), study files checked before any run, results
//! byte-identical with --jobs 1, --jobs 2 and two merged shards, resume,
//! Ctrl-C, failed runs marked while the others go on, the Slurm script.
//! The short runs (0.05 s of a 20/30 km/h pedestrian impact: the legs are
//! struck, the head not yet) keep the suite fast; their values are what
//! the pedestrian case computes, checked in tests/pedestrian.rs.

use injury_sim::study::{self, plan, Levels, Outcome, Spec, Value, BASES};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};

fn injury_sim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_injury-sim"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn parse(text: &str) -> Result<Spec, String> {
    Spec::parse(Path::new("s.toml"), text, BASES)
}

fn numbers(runs: &[study::Run], f: usize) -> Vec<f64> {
    runs.iter()
        .map(|r| match r.values[f] {
            Value::Number(x) => x,
            Value::Text(_) => f64::NAN,
        })
        .collect()
}

/// 4 runs of 0.05 s: speed 20/30 × headlamp padding scale 0.5/1.
const SMALL: &str = r#"
base = "pedestrian"
[factors]
speed = [20, 30]
duration = 0.05
[padding.front]
surfaces = ["headlamp", "shield"]
scale = [0.5, 1.0]
thickness = 40
"#;

#[test]
fn factorial_plan_has_every_combination_last_factor_fastest() {
    let spec = parse(
        r#"base = "pedestrian"
[factors]
speed = [10, 20]
side = ["left", "right"]
[padding.frame]
surfaces = ["frame_upper"]
scale = { from = 0.5, to = 1.5, steps = 3 }
thickness = 30"#,
    )
    .unwrap();
    let runs = plan(&spec);
    assert_eq!(runs.len(), 2 * 2 * 3);
    let columns: Vec<String> = spec.factors.iter().map(|f| f.column()).collect();
    assert_eq!(
        columns,
        [
            "speed (km/h)",
            "side",
            "frame scale",
            "frame thickness (mm)"
        ]
    );
    assert_eq!(numbers(&runs, 2)[..4], [0.5, 1.0, 1.5, 0.5]);
    assert_eq!(runs[3].values[1], Value::Text("right".into()));
    assert_eq!(numbers(&runs, 0), [[10.0; 6], [20.0; 6]].concat());
    // The zone's surfaces get the run's layer, thickness in m.
    let p = spec.point(&runs[4].values);
    assert_eq!((p.padding[0].scale, p.padding[0].thickness_m), (1.0, 0.03));
}

#[test]
fn latin_hypercube_puts_one_sample_in_each_stratum_and_is_seed_stable() {
    let text = |seed: u64| {
        format!(
            r#"base = "pedestrian"
design = "latin_hypercube"
samples = 16
seed = {seed}
[factors]
speed = {{ from = 10, to = 30 }}
offset = {{ from = 0.0, to = 0.3 }}
[padding.frame]
surfaces = ["frame_upper"]
scale = {{ from = 0.25, to = 2.0 }}"#
        )
    };
    let spec = parse(&text(7)).unwrap();
    let runs = plan(&spec);
    assert_eq!(runs.len(), 16);
    for (f, factor) in spec.factors.iter().enumerate() {
        let Levels::Continuous { from, to } = factor.levels else {
            panic!("continuous")
        };
        let mut strata: Vec<usize> = numbers(&runs, f)
            .iter()
            .map(|x| ((x - from) / (to - from) * 16.0).floor() as usize)
            .collect();
        strata.sort();
        assert_eq!(strata, (0..16).collect::<Vec<_>>(), "{}", factor.name);
    }
    assert_eq!(
        plan(&parse(&text(7)).unwrap()),
        runs,
        "same seed, same plan"
    );
    assert_ne!(
        plan(&parse(&text(8)).unwrap()),
        runs,
        "another seed, another plan"
    );
}

#[test]
fn bad_study_files_give_one_line_errors_naming_the_field() {
    let bases = BASES;
    let err = |body: &str| {
        let text = format!("base = \"pedestrian\"\n{body}");
        let e = Spec::parse(Path::new("s.toml"), &text, bases)
            .err()
            .expect("an error");
        assert!(!e.contains('\n') && e.starts_with("s.toml: "), "{e}");
        e
    };
    assert!(err("[factors]\nspeedd = [10]").contains("factors.speedd: unknown factor"));
    assert!(err("[factors]\nseat = [\"driver\"]")
        .contains("factors.seat: applies to the occupant base case, not to pedestrian"));
    let e = Spec::parse(
        Path::new("s.toml"),
        "base = \"occupant\"\n[factors]\noffset = 0.3",
        bases,
    )
    .err()
    .expect("an error");
    assert!(
        e.contains("factors.offset: applies to the pedestrian base case, not to occupant"),
        "{e}"
    );
    assert!(err("[factors]\nspeed = []").contains("factors.speed: []: the list is empty"));
    assert!(
        err("[factors]\nspeed = { from = 30, to = 10, steps = 3 }").contains("the range is empty")
    );
    assert!(err("[factors]\nspeed = { from = 10, to = 30, steps = 0 }").contains("steps = 0"));
    assert!(
        err("[factors]\nspeed = { from = 10, to = 30 }").contains("a factorial design needs steps")
    );
    assert!(err("[factors]\nside = [\"up\"]").contains("up: must be one of left, right"));
    assert!(
        err("[padding.k]\nsurfaces = [\"driver_knee_zone\"]\nscale = 1").contains(
            "padding.k.surfaces: 'driver_knee_zone' is not a surface of the pedestrian base case"
        )
    );
    assert!(err("[padding.k]\nsurfaces = [\"roof_rail\"]").contains("padding.k.scale: missing"));
    assert!(err("design = \"latin_hypercube\"\nsamples = 4").contains("seed: missing"));
    let e = Spec::parse(Path::new("s.toml"), "base = \"bus\"", bases)
        .err()
        .unwrap();
    assert!(
        e.contains("base: 'bus' is not a base case (pedestrian, occupant)"),
        "{e}"
    );
}

/// Out-of-range values are found by checking every planned run before the
/// first starts: nothing is run or written.
#[test]
fn a_bad_value_stops_the_study_before_any_run() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    std::fs::write(&file, SMALL.replace("speed = [20, 30]", "speed = [20, 90]")).unwrap();
    let out = dir.path().join("out");
    let o = injury_sim()
        .arg("study")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("bad.toml: run 2 (speed 90 km/h, duration 0.05 s, front scale 0.5, front thickness 40 mm): --speed 90"), "{stderr}");
    assert!(!out.exists(), "nothing written before the check");
}

fn run_cli(study: &Path, out: &Path, extra: &[&str]) {
    let o = injury_sim()
        .arg("study")
        .arg(study)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

const RESULT_FILES: [&str; 5] = [
    "study.csv",
    "summary.csv",
    "hic15.png",
    "femur_tibia.png",
    "hic15_map.png",
];

#[test]
fn jobs_1_jobs_2_and_merged_shards_give_identical_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("small.toml");
    std::fs::write(&file, SMALL).unwrap();
    let d = |n: &str| dir.path().join(n);
    run_cli(&file, &d("one"), &["--jobs", "1"]);
    run_cli(&file, &d("two"), &["--jobs", "2"]);
    run_cli(&file, &d("s1"), &["--shard", "1/2"]);
    run_cli(&file, &d("s2"), &["--shard", "2/2"]);
    let o = injury_sim()
        .args(["study", "merge"])
        .arg(d("s1"))
        .arg(d("s2"))
        .arg("--out")
        .arg(d("merged"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(d("one/study.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5, "{csv}");
    // Every run finished (run 2, the thigh past the end of the half-scale
    // padded headlamp's table, is "implausible: …", its results kept).
    assert!(
        csv.lines()
            .skip(1)
            .all(|l| l.contains(",ok,") || l.contains(",\"implausible: ")),
        "{csv}"
    );
    assert!(
        std::fs::read_to_string(d("s1/study.csv"))
            .unwrap()
            .lines()
            .count()
            == 3
    );
    for f in RESULT_FILES {
        let one = std::fs::read(d("one").join(f)).unwrap();
        assert_eq!(
            one,
            std::fs::read(d("two").join(f)).unwrap(),
            "{f}: jobs 1 vs 2"
        );
        assert_eq!(
            one,
            std::fs::read(d("merged").join(f)).unwrap(),
            "{f}: jobs 1 vs merged shards"
        );
    }
}

fn small_spec(dir: &Path, text: &str) -> Spec {
    let file = dir.join("small.toml");
    std::fs::write(&file, text).unwrap();
    Spec::read(&file).unwrap()
}

fn options(out: &Path, resume: bool) -> study::Options {
    study::Options {
        jobs: 2,
        reports: false,
        resume,
        shard: None,
        out: out.into(),
        root: root(),
    }
}

/// Stopping after two runs (what Ctrl-C does) leaves a valid study.csv of
/// the finished ones; --resume runs only the others and ends with the bytes
/// of an uninterrupted study.
#[test]
fn an_interrupted_study_resumes_with_only_the_missing_runs() {
    let dir = tempfile::tempdir().unwrap();
    let spec = small_spec(dir.path(), SMALL);
    let out = dir.path().join("out");
    let stop = AtomicBool::new(false);
    let mut opts = options(&out, false);
    opts.jobs = 1;
    let first = study::run_study(
        &spec,
        &opts,
        &stop,
        |_| {},
        |_, r| {
            if r.records.len() == 2 {
                stop.store(true, Ordering::SeqCst);
            }
        },
    )
    .unwrap();
    assert!(first.interrupted);
    // The worker may have taken the next run before the stop: it finishes.
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    let rows = csv.lines().count() - 1;
    assert!(rows == 2 || rows == 3, "two or three finished runs:\n{csv}");
    assert!(
        !out.join("hic15.png").exists(),
        "no plots of a partial study"
    );
    let again = study::run_study(
        &spec,
        &options(&out, false),
        &AtomicBool::new(false),
        |_| {},
        |_, _| {},
    );
    assert!(again.err().unwrap().contains("add --resume"));
    let mut todo = 0;
    let resumed = study::run_study(
        &spec,
        &options(&out, true),
        &AtomicBool::new(false),
        |n| todo = n,
        |_, _| {},
    )
    .unwrap();
    assert_eq!((todo, resumed.interrupted), (4 - rows, false));
    let fresh = dir.path().join("fresh");
    study::run_study(
        &spec,
        &options(&fresh, false),
        &AtomicBool::new(false),
        |_| {},
        |_, _| {},
    )
    .unwrap();
    for f in RESULT_FILES {
        assert_eq!(
            std::fs::read(out.join(f)).unwrap(),
            std::fs::read(fresh.join(f)).unwrap(),
            "{f}"
        );
    }
}

/// A run that fails (0.01 s is too short for a 15 ms HIC window) is marked
/// with its error and the others finish.
#[test]
fn a_failing_run_is_marked_and_the_others_go_on() {
    let dir = tempfile::tempdir().unwrap();
    let spec = small_spec(
        dir.path(),
        &SMALL.replace("duration = 0.05", "duration = [0.05, 0.01]"),
    );
    let out = dir.path().join("out");
    let done = study::run_study(
        &spec,
        &options(&out, false),
        &AtomicBool::new(false),
        |_| {},
        |_, _| {},
    )
    .unwrap();
    assert_eq!((done.results.records.len(), done.results.failed()), (8, 4));
    for r in done.results.records.values() {
        let short = plan(&spec)[r.index].values[1] == Value::Number(0.01);
        match &r.outcome {
            Outcome::Failed(why) => assert!(short && why.contains("HIC15: 101 samples"), "{why}"),
            Outcome::Done(v) => {
                assert!(!short && v.iter().any(|(c, x)| c == "HIC15" && x.is_finite()))
            }
        }
    }
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    assert_eq!(
        csv.lines().filter(|l| l.contains(",failed,")).count(),
        4,
        "{csv}"
    );
}

/// A real SIGINT: the running run finishes, study.csv holds the finished
/// ones and is valid (--resume reads it and completes the study), and the
/// exit status says the study is unfinished.
#[test]
fn ctrl_c_leaves_a_valid_study_csv() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("long.toml");
    std::fs::write(
        &file,
        SMALL
            .replace("duration = 0.05", "duration = 0.3")
            .replace("[0.5, 1.0]", "[0.5, 0.75, 1.0, 1.25]"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let child = injury_sim()
        .arg("study")
        .arg(&file)
        .args(["--jobs", "1", "--out"])
        .arg(&out)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let csv = out.join("study.csv");
    let start = std::time::Instant::now();
    while std::fs::read_to_string(&csv).map_or(0, |s| s.lines().count()) < 2 {
        assert!(start.elapsed().as_secs() < 60, "no run finished");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && stderr.contains("--resume to go on"),
        "{stderr}"
    );
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count() - 1;
    assert!(
        (1..8).contains(&rows),
        "{rows} runs finished before the interrupt took effect"
    );
    run_cli(&file, &out, &["--resume"]);
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 9);
}

#[test]
fn emit_slurm_writes_a_job_array_and_runs_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("small.toml");
    std::fs::write(&file, SMALL).unwrap();
    let out = dir.path().join("out");
    run_cli(&file, &out, &["--emit-slurm", "2"]);
    let script = std::fs::read_to_string(out.join("study.slurm")).unwrap();
    assert!(script.contains("#SBATCH --array=0-1"), "{script}");
    assert!(
        script.contains("--shard $((SLURM_ARRAY_TASK_ID + 1))/2"),
        "{script}"
    );
    assert!(script.contains("study merge"), "{script}");
    assert!(!out.join("study.csv").exists());
}

/// The committed study files parse and every planned run passes its base
/// case's checks (what `injury-sim study` verifies before the first run).
#[test]
fn committed_study_files_are_valid() {
    let dir = root().join("cases/studies");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    for f in files {
        let spec = Spec::read(&f).unwrap_or_else(|e| panic!("{e}"));
        let runs = plan::plan(&spec);
        assert!(!runs.is_empty(), "{}", f.display());
        study::check_plan(&spec, &runs).unwrap_or_else(|e| panic!("{e}"));
    }
}
