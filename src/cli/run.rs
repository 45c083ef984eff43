//! `injury-sim run CASE.toml [--out DIR]`: run a case file, write its channels.

use clap::Args as ClapArgs;
use injury_sim::{assemble, model, report, simulate};
use std::path::PathBuf;

/// Arguments of `injury-sim run`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// The case file (TOML).
    case: PathBuf,
    /// Output folder (default: reports/<case name>).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs the case and writes `channels.csv` and `kinematics.png` (outlines
/// every 20 ms); a run that fails part-way still writes what it computed
/// before reporting the error.
pub fn execute(args: Args) -> Result<(), String> {
    let case = model::load_case(&args.case).map_err(|e| e.to_string())?;
    let system = assemble::assemble(&case).map_err(|e| e.to_string())?;
    let stem = args
        .case
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or("case".into());
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("reports").join(&stem));
    let path = out.join("channels.csv");
    let mut recorder = report::SnapshotRecorder::new(&system.contact, report::SNAPSHOT_INTERVAL);
    let result = simulate::run_with(&system, &mut recorder);
    let channels = match &result {
        Ok(c) => c,
        Err(failure) => &failure.channels,
    };
    report::write_channels(&path, channels)
        .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    if result.is_ok() {
        super::energy_warning::from_channels(channels);
    }
    println!(
        "wrote {} ({} samples, {} channels)",
        path.display(),
        channels.rows.len(),
        channels.names.len() - 1
    );
    // Nothing to draw without surfaces, or when the run failed before its first sample.
    let drawn = match system.contact.surfaces.is_empty() || recorder.snapshots().is_empty() {
        true => Ok(()),
        false => {
            let kinematics = out.join("kinematics.png");
            let title = format!("{stem}: kinematics");
            report::write_kinematics_png(&kinematics, recorder.snapshots(), &title)
                .map(|()| println!("wrote {}", kinematics.display()))
        }
    };
    result.map_err(|failure| {
        format!(
            "{}: {failure}; the channels up to then are in {}",
            args.case.display(),
            path.display()
        )
    })?;
    drawn.map_err(|e| e.to_string())
}
