//! Running the runs of a plan on `jobs` threads: each worker takes the next
//! run, a failed, diverged or panicking run is recorded as failed and the
//! others go on, and study.csv is rewritten (atomically) after every
//! finished run, so an interruption leaves a valid file of finished runs.

use super::plan::Run;
use super::spec::Spec;
use super::table::{self, Outcome, Record, Results};
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

/// How the runs are carried out.
pub struct Execution<'a> {
    /// Worker threads.
    pub jobs: usize,
    /// Write each run's full report (channels, summary, PNGs) in `runs/NNN/`.
    pub reports: bool,
    /// The data root (holds the base case's shared include).
    pub root: &'a Path,
    /// The study's output folder.
    pub out: &'a Path,
    /// Set (e.g. by Ctrl-C) to start no further run; running ones finish.
    pub stop: &'a AtomicBool,
}

/// The folder of run `index`: `runs/NNN` with as many digits as the plan needs.
pub fn run_dir(out: &Path, index: usize, plan_len: usize) -> std::path::PathBuf {
    let width = plan_len.saturating_sub(1).to_string().len();
    out.join("runs").join(format!("{index:0width$}"))
}

/// Runs one planned run; the outcome does not depend on the thread or on
/// the other runs (each has its own system and state). Also returns the
/// limits of its criteria columns.
fn one(
    spec: &Spec,
    run: &Run,
    plan_len: usize,
    ex: &Execution,
) -> (Outcome, Vec<(String, f64)>, Option<String>) {
    let dir = run_dir(ex.out, run.index, plan_len);
    let point = spec.point(&run.values);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        spec.base.run(&point, ex.root, &dir, ex.reports)
    }));
    // Messages name the run's folder relative to the study folder, so they
    // are the same whichever --out or shard the run was in.
    let prefix = format!("{}{}", ex.out.display(), std::path::MAIN_SEPARATOR);
    match result {
        Ok(Ok(rows)) => {
            let column = |r: &crate::report::SummaryRow| match r.unit.as_str() {
                "" => r.criterion.clone(),
                u => format!("{} ({u})", r.criterion),
            };
            let limits = rows
                .iter()
                .filter_map(|r| r.limit.map(|l| (column(r), l)))
                .collect();
            (
                Outcome::Done(rows.iter().map(|r| (column(r), r.value)).collect()),
                limits,
                crate::cases::plausibility::implausible(&rows).map(str::to_string),
            )
        }
        Ok(Err(why)) => (
            Outcome::Failed(why.replace(&prefix, "").replace('\n', " ")),
            Vec::new(),
            None,
        ),
        Err(_) => (
            Outcome::Failed(
                "the run panicked (a bug: please report it with the study file)".into(),
            ),
            Vec::new(),
            None,
        ),
    }
}

/// Runs the plan indices `todo`, adding each finished run to `results`,
/// rewriting study.csv after each and then calling `done(record, results)`.
pub fn execute(
    spec: &Spec,
    plan: &[Run],
    todo: &[usize],
    results: &mut Results,
    ex: &Execution,
    mut done: impl FnMut(&Record, &Results),
) -> Result<(), String> {
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(Record, f64, Vec<(String, f64)>)>();
    std::thread::scope(|s| {
        for _ in 0..ex.jobs.clamp(1, todo.len().max(1)) {
            let (tx, next) = (tx.clone(), &next);
            s.spawn(move || loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                if ex.stop.load(Ordering::SeqCst) || k >= todo.len() {
                    break;
                }
                let run = &plan[todo[k]];
                let start = Instant::now();
                let (outcome, limits, implausible) = one(spec, run, plan.len(), ex);
                let record = Record {
                    index: run.index,
                    outcome,
                    implausible,
                };
                if tx
                    .send((record, start.elapsed().as_secs_f64(), limits))
                    .is_err()
                {
                    break;
                }
            });
        }
        drop(tx);
        for (record, wall, limits) in rx {
            results.wall_s.insert(record.index, wall);
            results.limits.extend(limits);
            results.records.insert(record.index, record.clone());
            if let Err(e) = table::write(ex.out, spec, plan, results) {
                ex.stop.store(true, Ordering::SeqCst);
                return Err(e);
            }
            done(&record, results);
        }
        Ok(())
    })
}
