//! The files of a pedestrian report: summary.csv, the terminal table and the
//! PNG plots (head acceleration with the HIC windows, leg forces, knee).

use crate::cases::pedestrian::{PedestrianCase, G};
use crate::cases::pedestrian_results::{evaluate, Results};
use crate::report::{self, Plot, SummaryRow};
use crate::signal::Signal;
use crate::{assemble, model, simulate};
use std::path::Path;

/// Summary rows: every criterion (limit source in the note), then the first
/// contact of each body region with each vehicle surface.
pub fn summary_rows(r: &Results) -> Vec<SummaryRow> {
    let mut rows: Vec<SummaryRow> = r
        .rows
        .iter()
        .map(|row| {
            let mut s = SummaryRow::new(&row.criterion, row.value, row.unit).rating(&row.rating);
            if let Some((l, source)) = row.limit {
                s = s.limit(l).note(source);
            }
            match row.time {
                Some(t) => s.time(t),
                None => s,
            }
        })
        .collect();
    for (group, t) in &r.events {
        rows.push(
            SummaryRow::new(&format!("first contact {group}"), *t, "s")
                .time(*t)
                .note("body region_vehicle surface"),
        );
    }
    rows
}

fn times(s: &Signal) -> Vec<f64> {
    (0..s.len()).map(|k| s.time(k)).collect()
}

fn pair(title: &str, y: &str, s: &[Signal], limit: Option<(&str, f64)>) -> Plot {
    let mut p = Plot::new(title, "time (s)", y);
    for (side, sig) in ["left (struck)", "right"].iter().zip(s) {
        p = p.series(side, &times(sig), &sig.values);
    }
    match limit {
        Some((label, v)) => p.limit(label, v),
        None => p,
    }
}

/// Writes head_acceleration.png, leg_forces.png and knee.png into `out`.
pub fn write_plots(out: &Path, name: &str, r: &Results) -> Result<(), String> {
    let e = |e: report::ReportError| e.to_string();
    let head = Plot::new(
        &format!("{name}: head resultant acceleration (CFC 1000)"),
        "time (s)",
        "acceleration (g)",
    )
    .series("head CG", &times(&r.head_g), &r.head_g.values)
    .shade(
        &format!("HIC15 window ({:.0})", r.hic15.value),
        r.hic15.t1,
        r.hic15.t2,
    )
    .shade(
        &format!("HIC36 window ({:.0})", r.hic36.value),
        r.hic36.t1,
        r.hic36.t2,
    )
    .limit("80 g (3 ms limit, Euro NCAP)", 80.0);
    report::write_png(&out.join("head_acceleration.png"), &head).map_err(e)?;
    let legs = [
        pair(
            "femur resultant force (CFC 600)",
            "force (kN)",
            &r.femur_kn,
            Some(("10 kN FMVSS 208 (reference)", 10.0)),
        ),
        pair(
            "upper tibia lateral force (CFC 600)",
            "force (kN)",
            &r.tibia_lateral_kn,
            Some(("8 kN tibia compression limit (reference)", 8.0)),
        ),
    ];
    report::write_grid_png(&out.join("leg_forces.png"), &legs, 1).map_err(e)?;
    let knee = [
        pair(
            "knee lateral bending (CFC 180)",
            "angle (deg)",
            &r.knee_bending_deg,
            Some(("±15 deg EEVC legform", 15.0)),
        )
        .limit("", -15.0),
        pair(
            "knee lateral shear (CFC 180)",
            "shear (mm)",
            &r.knee_shear_mm,
            Some(("±6 mm EEVC legform", 6.0)),
        )
        .limit("", -6.0),
    ];
    report::write_grid_png(&out.join("knee.png"), &knee, 1).map_err(e)
}

/// What a finished pedestrian run hands back to the caller.
pub struct Report {
    /// Criteria rows, then one row per first contact.
    pub rows: Vec<SummaryRow>,
    pub results: Results,
}

/// Writes `out/case.toml` for `case` (its shared include at `common`), then
/// loads and assembles it. Nothing else is written: the study runner
/// simulates the system itself and keeps only the criteria.
pub fn assemble_case(
    case: &PedestrianCase,
    common: &Path,
    out: &Path,
) -> Result<assemble::System, String> {
    let case_path = out.join("case.toml");
    std::fs::create_dir_all(out).map_err(|e| format!("{}: cannot create: {e}", out.display()))?;
    report::write_atomically(
        &case_path,
        case.to_toml(&common.to_string_lossy()).as_bytes(),
    )
    .map_err(|e| format!("{}: cannot write: {e}", case_path.display()))?;
    let loaded = model::load_case(&case_path).map_err(|e| e.to_string())?;
    assemble::assemble(&loaded).map_err(|e| e.to_string())
}

/// The injury results of a finished run of `case`.
pub fn evaluate_case(
    case: &PedestrianCase,
    channels: &simulate::Channels,
) -> Result<Results, String> {
    let (v0, a) = (case.speed_kmh / 3.6, case.braking_g * G);
    evaluate(channels, |t| (v0 - a * t).max(0.0))
}

/// Runs `case` (its shared include at `common`) and writes the report folder
/// `out`: case.toml, channels.csv, summary.csv, the plots and kinematics.png.
/// A run that fails part-way still writes the channels it computed.
pub fn run_and_report(case: &PedestrianCase, common: &Path, out: &Path) -> Result<Report, String> {
    let case_path = out.join("case.toml");
    let system = assemble_case(case, common, out)?;
    let mut recorder = report::SnapshotRecorder::new(&system.contact, report::SNAPSHOT_INTERVAL);
    let channels_path = out.join("channels.csv");
    let write_channels = |c: &simulate::Channels| {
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
    let results = evaluate_case(case, &channels)?;
    let rows = summary_rows(&results);
    report::write_summary_csv(&out.join("summary.csv"), &rows).map_err(|e| e.to_string())?;
    write_plots(out, &case.name(), &results)?;
    let title = format!("{}: kinematics", case.name());
    report::write_kinematics_png(&out.join("kinematics.png"), recorder.snapshots(), &title)
        .map_err(|e| e.to_string())?;
    Ok(Report { rows, results })
}
