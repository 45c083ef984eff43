//! Running a generated case file into a report folder: write case.toml,
//! load, assemble, run, write channels.csv and (optionally) kinematics.png.
//! A run that fails part-way still writes the channels it computed.

use crate::report;
use crate::simulate::Channels;
use crate::{assemble, model, simulate};
use std::path::Path;

/// Writes `case_toml` as `out/case.toml`, then loads and assembles it;
/// nothing else is written (a study runs the system and keeps the criteria).
pub fn assemble_case(case_toml: &str, out: &Path) -> Result<assemble::System, String> {
    let case_path = out.join("case.toml");
    std::fs::create_dir_all(out).map_err(|e| format!("{}: cannot create: {e}", out.display()))?;
    report::write_atomically(&case_path, case_toml.as_bytes())
        .map_err(|e| format!("{}: cannot write: {e}", case_path.display()))?;
    let loaded = model::load_case(&case_path).map_err(|e| e.to_string())?;
    assemble::assemble(&loaded).map_err(|e| e.to_string())
}

/// Writes `case_toml` as `out/case.toml` and runs it; nothing else is
/// written (a study keeps only the criteria of the channels returned).
pub fn simulate_case(case_toml: &str, out: &Path) -> Result<Channels, String> {
    simulate::run(&assemble_case(case_toml, out)?).map_err(|f| f.to_string())
}

/// Writes `case_toml` as `out/case.toml`, runs it and writes
/// `out/channels.csv`; with `kinematics_title`, also `out/kinematics.png`
/// (snapshots every 20 ms). Returns the channels.
pub fn run_case(
    case_toml: &str,
    out: &Path,
    kinematics_title: Option<&str>,
) -> Result<Channels, String> {
    let case_path = out.join("case.toml");
    let system = assemble_case(case_toml, out)?;
    let mut recorder = report::SnapshotRecorder::new(&system.contact, report::SNAPSHOT_INTERVAL);
    let channels_path = out.join("channels.csv");
    let write_channels = |c: &Channels| {
        report::write_channels(&channels_path, c)
            .map_err(|e| format!("{}: cannot write: {e}", channels_path.display()))
    };
    let channels = match simulate::run_with(&system, &mut recorder) {
        Ok(c) => c,
        Err(failure) => {
            write_channels(&failure.channels)?;
            return Err(format!(
                "{}: {failure}; the channels up to then are in {}",
                case_path.display(),
                channels_path.display()
            ));
        }
    };
    write_channels(&channels)?;
    if let Some(title) = kinematics_title {
        report::write_kinematics_png(&out.join("kinematics.png"), recorder.snapshots(), title)
            .map_err(|e| e.to_string())?;
    }
    Ok(channels)
}
