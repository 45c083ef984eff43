//! Studies that survive their environment (issue 18): interrupted at random
//! points by SIGINT and SIGTERM and resumed, a study ends with the
//! study.csv of an uninterrupted one; a disk that fills part-way gives a
//! one-line error naming the file, leaves a study.csv of whole rows, and
//! the study resumes once there is room.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// 6 runs of 0.05 s: speed 20/25/30 km/h × headlamp padding scale 0.5/1.
const STUDY: &str = r#"
base = "pedestrian"
[factors]
speed = [20, 25, 30]
duration = 0.05
[padding.front]
surfaces = ["headlamp", "shield"]
scale = [0.5, 1.0]
thickness = 40
"#;

fn study(file: &Path, out: &Path, resume: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_injury-sim"));
    c.arg("study")
        .arg(file)
        .args(["--jobs", "1", "--out"])
        .arg(out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    if resume {
        c.arg("--resume");
    }
    c
}

/// The study file in a fresh folder and its uninterrupted study.csv (and
/// the wall time that took).
fn reference(dir: &Path, text: &str) -> (PathBuf, String, std::time::Duration) {
    let file = dir.join("study.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.join("reference");
    let start = std::time::Instant::now();
    let o = study(&file, &out, false).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    assert!(!csv.contains("failed"), "{csv}");
    (file, csv, start.elapsed())
}

/// Every row of `csv` (when it exists) is whole and is the reference's row
/// of the same run: an interruption or a full disk never leaves half a file.
fn consistent(csv: &Path, reference: &str) {
    let Ok(text) = std::fs::read_to_string(csv) else {
        return;
    };
    let mut lines = text.lines();
    let (header, rows): (_, Vec<&str>) = (lines.next().unwrap_or_default(), lines.collect());
    let full = reference.lines().next().unwrap();
    // Before the first run finishes the criteria columns are not known yet.
    let factors = &full[..full.find(",status,").unwrap()];
    match rows.is_empty() {
        true => assert!(header.starts_with(factors), "header of {text}"),
        false => assert_eq!(header, full, "header of {text}"),
    }
    for row in rows {
        assert!(
            reference.lines().any(|r| r == row),
            "row {row:?} of\n{text}"
        );
    }
}

/// 20 cycles of: resume a study of 20 runs, wait a random time (seeded,
/// up to about half a run's time), send
/// SIGINT or SIGTERM (and, one time in three, a second signal, which quits
/// at once); study.csv is whole after each, and a last resume ends with the
/// bytes of the uninterrupted study. About 20 s on 2 loaded cores.
#[cfg(unix)]
#[test]
fn interrupted_twenty_times_and_resumed_gives_the_same_bytes() {
    use std::os::unix::process::ExitStatusExt;
    let dir = tempfile::tempdir().unwrap();
    let text = STUDY
        .replace("[20, 25, 30]", "[20, 22.5, 25, 27.5, 30]")
        .replace("[0.5, 1.0]", "[0.5, 0.75, 1.0, 1.25]");
    let (file, expected, took) = reference(dir.path(), &text);
    assert_eq!(expected.lines().count(), 21);
    let out = dir.path().join("soak");
    let csv = out.join("study.csv");
    let mut rng = oorandom::Rand64::new(18);
    // Up to about half a run: the signal falls during start-up (before any
    // run), in a run or in the writing of study.csv.
    let window = took.as_millis() as u64 / 40;
    let mut interrupted = 0;
    for cycle in 0..20 {
        let child = study(&file, &out, true).spawn().unwrap();
        let pid = child.id() as i32;
        std::thread::sleep(std::time::Duration::from_millis(rng.rand_range(0..window)));
        let signal = [libc::SIGINT, libc::SIGTERM][rng.rand_range(0..2) as usize];
        // SAFETY: signalling our own child, which has not been waited for.
        unsafe { libc::kill(pid, signal) };
        if rng.rand_range(0..3) == 0 {
            std::thread::sleep(std::time::Duration::from_millis(rng.rand_range(0..200)));
            unsafe { libc::kill(pid, signal) };
        }
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        let st = o.status;
        // Done before the signal (0), stopped after the running run (1),
        // quit by the second signal (130), or killed before the handler
        // was set up (the signal itself); never a panic (101).
        assert!(
            matches!(st.code(), Some(0 | 1 | 130)) || st.signal() == Some(signal),
            "cycle {cycle}: {st:?}: {err}"
        );
        assert!(!err.contains("panicked"), "cycle {cycle}: {err}");
        consistent(&csv, &expected);
        interrupted += usize::from(!st.success());
    }
    eprintln!("{interrupted} of 20 cycles interrupted the study");
    // Most cycles stopped the study part-way (the last few may find it done).
    assert!(
        interrupted >= 15,
        "only {interrupted} of 20 cycles interrupted"
    );
    let o = study(&file, &out, true).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), expected);
}

/// The study's output folder on a tmpfs of 24 KiB, which fills part-way
/// (the runs' case files are a few KiB each): the study stops with a
/// one-line error naming the file it could not write, study.csv holds
/// whole rows, and, remounted larger, `--resume` finishes it with the bytes
/// of the uninterrupted study. Needs root to mount the tmpfs (the
/// project's machines and CI run as root); elsewhere it says so and passes.
#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_stops_the_study_cleanly_and_it_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("disk");
    std::fs::create_dir(&out).unwrap();
    let mount = |opts: &str| {
        Command::new("mount")
            .args(["-t", "tmpfs", "-o", opts, "tmpfs"])
            .arg(&out)
            .status()
            .is_ok_and(|s| s.success())
    };
    if !mount("size=24k") {
        eprintln!("skipped: cannot mount a tmpfs here (not root?)");
        return;
    }
    let unmount = Unmount(out.clone());
    let (file, expected, _) = reference(dir.path(), STUDY);
    let o = study(&file, &out, false).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let last = err
        .trim_end()
        .lines()
        .last()
        .unwrap_or_default()
        .to_string();
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        last.starts_with("error: ") && last.contains(out.to_str().unwrap()),
        "names the file: {err}"
    );
    assert!(last.contains("No space left on device"), "{err}");
    let csv = out.join("study.csv");
    consistent(&csv, &expected);
    assert!(
        !std::fs::read_to_string(&csv)
            .unwrap_or_default()
            .contains("failed"),
        "a full disk is not a failed run: {err}"
    );
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        !names.iter().any(|n| n.ends_with(".tmp")),
        "no temporary file left holding the space: {names:?}"
    );
    assert!(mount("remount,size=16m"));
    let o = study(&file, &out, true).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), expected);
    drop(unmount);
}

/// Unmounts the tmpfs even when an assertion fails.
struct Unmount(PathBuf);

impl Drop for Unmount {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}
