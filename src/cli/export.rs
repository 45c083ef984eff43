//! `injury-sim export REPORT_DIR --iso-mme DIR`: a report folder's dummy
//! channels as an ISO-MME test (ISO/TS 13499); also the `--iso-mme DIR`
//! option of `run`, `pedestrian` and `occupant`.

use clap::Args as ClapArgs;
use injury_sim::report::iso_mme::export_report;
use std::path::{Path, PathBuf};

/// Arguments of `injury-sim export`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// A report folder (channels.csv and channels.json).
    report: PathBuf,
    /// Folder of the ISO-MME test (NAME.mme, Channel/NAME.chn, Channel/NAME.001 ...).
    #[arg(long, value_name = "DIR")]
    iso_mme: PathBuf,
}

/// Runs the command.
pub fn execute(args: Args) -> Result<(), String> {
    iso_mme(&args.report, &args.iso_mme)
}

/// Exports `report` into `dir` (replaced whole) and says so.
pub fn iso_mme(report: &Path, dir: &Path) -> Result<(), String> {
    if let (Ok(r), Ok(d)) = (report.canonicalize(), dir.canonicalize()) {
        if r == d {
            return Err(format!(
                "--iso-mme {}: is the report folder itself; give the ISO-MME test a folder of its own",
                dir.display()
            ));
        }
    }
    let n = super::report_folder::write_whole(dir, |staging| {
        export_report(report, staging).map_err(|e| e.to_string())
    })?;
    log::info!("wrote ISO-MME test {} ({n} channels)", dir.display());
    Ok(())
}
