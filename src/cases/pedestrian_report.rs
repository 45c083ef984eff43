//! The files of a pedestrian report: summary.csv, the terminal table and the
//! PNG plots (head acceleration with the HIC windows, leg forces, knee).

use crate::cases::pedestrian::{PedestrianCase, G};
use crate::cases::pedestrian_results::{evaluate, Results};
use crate::cases::plots::{head_plot, times};
use crate::cases::results::Row;
use crate::cases::run::run_case;
use crate::report::{self, Plot, SummaryRow};
use crate::signal::Signal;
use std::path::Path;

/// Summary rows: every criterion (limit source in the note), then the first
/// contact of each body region with each vehicle surface.
pub fn summary_rows(r: &Results) -> Vec<SummaryRow> {
    let mut rows: Vec<SummaryRow> = r.rows.iter().map(Row::summary).collect();
    for (group, t) in &r.events {
        rows.push(
            SummaryRow::new(&format!("first contact {group}"), *t, "s")
                .time(*t)
                .note("body region_vehicle surface"),
        );
    }
    rows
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
    let head = head_plot(name, &r.head_g, &r.hic15, &r.hic36);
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

/// The injury results of a finished run of `case`.
pub fn evaluate_case(
    case: &PedestrianCase,
    channels: &crate::simulate::Channels,
) -> Result<Results, String> {
    let (v0, a) = (case.speed_kmh / 3.6, case.braking_g * G);
    evaluate(channels, |t| (v0 - a * t).max(0.0))
}

/// Runs `case` (its shared include at `common`) and writes the report folder
/// `out`: case.toml, channels.csv, summary.csv, the plots and kinematics.png.
/// A run that fails part-way still writes the channels it computed.
pub fn run_and_report(case: &PedestrianCase, common: &Path, out: &Path) -> Result<Report, String> {
    let title = format!("{}: kinematics", case.name());
    let channels = run_case(&case.to_toml(&common.to_string_lossy()), out, Some(&title))?;
    let results = evaluate_case(case, &channels)?;
    let rows = summary_rows(&results);
    report::write_summary_csv(&out.join("summary.csv"), &rows).map_err(|e| e.to_string())?;
    write_plots(out, &case.name(), &results)?;
    Ok(Report { rows, results })
}
