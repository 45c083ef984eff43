//! `injury-sim study STUDY.toml [--jobs N] [--out DIR] [--resume] [--shard I/N]
//! [--reports] [--emit-slurm [TASKS]]` and `injury-sim study merge DIR... --out DIR`:
//! parametric studies over a base case (src/study).

use super::data_root::data_root;
use clap::{Args as ClapArgs, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use injury_sim::study::{self, plan, slurm, Finished, Options, Outcome, Spec};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Arguments of `injury-sim study`.
#[derive(ClapArgs, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    #[command(subcommand)]
    merge: Option<Merge>,
    /// The study file (TOML; see cases/studies/).
    #[arg(required = true)]
    study: Option<PathBuf>,
    /// Runs at once (default: every core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Output folder (default: reports/studies/<study name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Go on with the runs already in OUT/study.csv.
    #[arg(long)]
    resume: bool,
    /// Run only the I-th of N slices of the plan (join them with `study merge`).
    #[arg(long, value_name = "I/N")]
    shard: Option<String>,
    /// Also write each run's full report (channels, summary, PNGs) in OUT/runs/NNN/.
    #[arg(long)]
    reports: bool,
    /// Write OUT/study.slurm, a Slurm job array of TASKS shards (default: one per run), and run nothing.
    #[arg(long, value_name = "TASKS", num_args = 0..=1, default_missing_value = "0")]
    emit_slurm: Option<usize>,
}

#[derive(Subcommand, Debug)]
enum Merge {
    /// Join the results of shard folders into one study folder.
    Merge {
        /// Shard folders (each holds study.toml and study.csv).
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output folder (default: the shards' parent folder).
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

/// Stop flag set by Ctrl-C or SIGTERM (Slurm's time limit, scancel): no
/// further run starts; a second signal exits at once.
static STOP: AtomicBool = AtomicBool::new(false);

/// Runs the command.
pub fn execute(args: Args) -> Result<(), String> {
    if args.jobs == Some(0) {
        return Err("--jobs 0: give at least 1 run at once".into());
    }
    if let Some(Merge::Merge { dirs, out }) = args.merge {
        return merge(&dirs, out);
    }
    let path = args.study.ok_or("name the study file")?;
    let spec = Spec::read(&path)?;
    let stem = path
        .file_stem()
        .map_or("study".into(), |s| s.to_string_lossy().into_owned());
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("reports/studies").join(stem));
    let root = data_root(spec.base.common())?;
    let all_cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    if let Some(tasks) = args.emit_slurm {
        let runs = plan(&spec);
        study::check_plan(&spec, &runs)?;
        let tasks = if tasks == 0 {
            runs.len()
        } else {
            tasks.min(runs.len())
        };
        let abs = |p: &Path| std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()));
        let text = slurm::script(
            &abs(&path)?,
            &abs(&out)?,
            &root,
            tasks,
            args.jobs.unwrap_or(1),
            runs.len(),
        );
        let file = out.join("study.slurm");
        injury_sim::report::write_atomically(&file, text.as_bytes())
            .map_err(|e| format!("{}: cannot write: {e}", file.display()))?;
        log::info!(
            "{}: {tasks} array tasks for {} runs; submit with `sbatch {}`",
            file.display(),
            runs.len(),
            file.display()
        );
        return Ok(());
    }
    let options = Options {
        jobs: args.jobs.unwrap_or(all_cores).max(1),
        reports: args.reports,
        resume: args.resume,
        shard: args
            .shard
            .as_deref()
            .map(study::plan::parse_shard)
            .transpose()?,
        out: out.clone(),
        root,
    };
    ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        log::warn!("interrupted: finishing the running runs (Ctrl-C again to quit now; study.csv stays valid)");
    })
    .map_err(|e| format!("cannot catch Ctrl-C: {e}"))?;
    let bar = ProgressBar::hidden();
    let mut failed = 0;
    let finished = study::run_study(
        &spec,
        &options,
        &STOP,
        |n| {
            bar.set_length(n as u64);
            // No bar under --quiet (indicatif itself draws none off a terminal).
            if log::log_enabled!(log::Level::Info) {
                bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            }
            bar.set_style(
                ProgressStyle::with_template(
                    "{bar:32} {pos}/{len} runs, {msg}, {elapsed} elapsed, {eta} left",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar.set_message("0 failed");
        },
        |record, _| {
            if matches!(record.outcome, Outcome::Failed(_)) {
                failed += 1;
                bar.set_message(format!("{failed} failed"));
            }
            bar.inc(1);
        },
    )?;
    bar.finish_and_clear();
    report(&finished, &out, options.shard.is_some());
    match finished.interrupted {
        true => Err(format!(
            "interrupted: {} of {} runs are in {}; run the same command with --resume to go on",
            finished.results.records.len(),
            finished.plan.len(),
            out.join("study.csv").display()
        )),
        false => Ok(()),
    }
}

/// Where the results are and how many runs they hold (a warning when some
/// failed or are implausible).
fn report(f: &Finished, out: &Path, shard: bool) {
    let (done, failed) = (f.results.records.len(), f.results.failed());
    let implausible = f.results.implausible();
    let level = match failed + implausible {
        0 => log::Level::Info,
        _ => log::Level::Warn,
    };
    log::log!(
        level,
        "{}: {done} of {} runs in study.csv ({failed} failed, {implausible} implausible)",
        out.join("study.csv").display(),
        f.plan.len(),
    );
    if shard && !f.interrupted {
        log::info!("shard done: join the shards with `injury-sim study merge DIR...`");
    }
    for n in &f.notes {
        log::info!("{n}");
    }
}

fn merge(dirs: &[PathBuf], out: Option<PathBuf>) -> Result<(), String> {
    let out = out
        .or_else(|| dirs.first().and_then(|d| d.parent()).map(Path::to_path_buf))
        .unwrap_or_else(|| PathBuf::from("."));
    let refs: Vec<&Path> = dirs.iter().map(PathBuf::as_path).collect();
    let (spec, plan, results) = study::merge::merge(&refs, &out)?;
    let complete = plan.iter().all(|r| results.records.contains_key(&r.index));
    let notes = match complete {
        true => study::write_outputs(&spec, &plan, &results, &out)?,
        false => vec![format!(
            "{} runs are in none of the folders: plots and summary are left out until they are",
            plan.len() - results.records.len()
        )],
    };
    let f = Finished {
        interrupted: false,
        plan,
        results,
        notes,
    };
    report(&f, &out, false);
    Ok(())
}
