//! `injury-sim run CASE.toml [--out DIR] [--force]`: run a case file, write its
//! channels, the kinematics filmstrip and report.html.

use clap::Args as ClapArgs;
use injury_sim::cases::case_report::{write_case_report, CaseReport};
use injury_sim::cases::results::first_contacts;
use injury_sim::cases::run::{record, write_channels};
use injury_sim::{assemble, model, simulate};
use std::path::{Path, PathBuf};

/// Arguments of `injury-sim run`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// The case file (TOML).
    case: PathBuf,
    /// Output folder (default: reports/<case name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also export the dummy channels as an ISO-MME test into this folder.
    #[arg(long, value_name = "DIR")]
    iso_mme: Option<PathBuf>,
    /// Run even when the output rows would take more than the memory limit (8 GiB).
    #[arg(long)]
    force: bool,
}

/// Runs the case and writes `channels.csv`, `kinematics.png` (a filmstrip
/// with the first touch of each contact group) and `report.html`; a run
/// that fails part-way still writes the channels it computed before
/// reporting the error.
pub fn execute(args: Args) -> Result<(), String> {
    let case = model::load_case(&args.case).map_err(|e| e.to_string())?;
    let system = assemble::assemble(&case).map_err(|e| e.to_string())?;
    if !args.force {
        simulate::check_memory(&system, &case, simulate::MEMORY_LIMIT)
            .map_err(|e| e.to_string())?;
    }
    let stem = args
        .case
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or("case".into());
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("reports").join(&stem));
    log::debug!(
        "{}: bodies {}, coordinates {}, surfaces {}, sensors {}; time step {} s, end time {} s",
        args.case.display(),
        system.model.bodies.len(),
        system.model.nq,
        system.contact.surfaces.len(),
        system.sensors.len(),
        system.run.time_step,
        system.run.end_time
    );
    super::report_folder::write_whole(&out, |dir| {
        write_report(&system, &args.case, stem, &out, dir)
    })?;
    export(&out, args.iso_mme.as_deref())
}

/// Runs `system` and writes its report into `dir`, the staging folder of
/// `out` (which messages name).
fn write_report(
    system: &assemble::System,
    case: &Path,
    stem: String,
    out: &Path,
    dir: &Path,
) -> Result<(), String> {
    let started = std::time::Instant::now();
    let recorded = record(system, case, dir)?;
    log::debug!("simulated in {:.3} s", started.elapsed().as_secs_f64());
    super::energy_warning::from_channels(&recorded.channels);
    let path = out.join("channels.csv");
    let wrote = || {
        log::info!(
            "wrote {} ({} samples, {} channels)",
            path.display(),
            recorded.channels.rows.len(),
            recorded.channels.names.len() - 1
        )
    };
    // Nothing to draw without surfaces: the channels alone.
    if system.contact.surfaces.is_empty() {
        write_channels(dir, &recorded.channels, &recorded.channel_info)?;
        wrote();
        return Ok(());
    }
    let events = first_contacts(&recorded.channels, |_| true)?
        .into_iter()
        .map(|(group, t)| (format!("{group} touches"), t))
        .collect();
    let facts = vec![
        ("case file".into(), case.display().to_string()),
        (
            "simulated time".into(),
            format!("{} s", system.run.end_time),
        ),
    ];
    if let Some(s) = &recorded.channels.settled {
        log::info!("{s}");
    }
    write_case_report(
        dir,
        CaseReport {
            title: stem,
            facts,
            rows: &[],
            charts: Vec::new(),
            recorded: &recorded,
            events,
        },
    )?;
    wrote();
    log::info!("wrote {}", out.join("report.html").display());
    Ok(())
}

/// The `--iso-mme DIR` export of report folder `out`, when asked for.
pub fn export(out: &Path, iso_mme: Option<&Path>) -> Result<(), String> {
    iso_mme.map_or(Ok(()), |dir| super::export::iso_mme(out, dir))
}
