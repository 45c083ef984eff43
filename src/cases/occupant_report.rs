//! The files of an occupant report: summary.csv, the terminal table and the
//! PNG plots (head with the HIC windows; chest and neck; femur against the
//! Euro NCAP corridor; knee contacts and belt forces), and kinematics.png.

use crate::cases::occupant::OccupantCase;
use crate::cases::occupant_results::{evaluate, femur_corridor_kn, Results};
use crate::cases::plots::{head_plot, times};
use crate::cases::results::Row;
use crate::cases::run::run_case;
use crate::criteria::femur::FMVSS208_FEMUR_LIMIT;
use crate::report::{self, Plot, SummaryRow};
use crate::signal::Signal;
use std::path::Path;

/// What a finished occupant run hands back to the caller.
pub struct Report {
    pub rows: Vec<SummaryRow>,
    pub results: Results,
}

fn sides(title: &str, y: &str, s: &[Signal; 2]) -> Plot {
    let mut p = Plot::new(title, "time (s)", y);
    for (side, sig) in ["left", "right"].iter().zip(s) {
        p = p.series(side, &times(sig), &sig.values);
    }
    p
}

/// Writes head_acceleration.png, chest_neck.png, femur.png and restraint.png.
pub fn write_plots(out: &Path, name: &str, r: &Results) -> Result<(), String> {
    let e = |e: report::ReportError| e.to_string();
    report::write_png(
        &out.join("head_acceleration.png"),
        &head_plot(name, &r.head_g, &r.hic15, &r.hic36),
    )
    .map_err(e)?;
    let chest_neck = [
        Plot::new(
            "chest resultant acceleration (CFC 180)",
            "time (s)",
            "acceleration (g)",
        )
        .series("spine", &times(&r.chest_g), &r.chest_g.values)
        .limit("60 g 3 ms, FMVSS 208", 60.0),
        Plot::new("chest deflection (CFC 180)", "time (s)", "deflection (mm)")
            .series(
                "sternum to spine",
                &times(&r.chest_deflection_mm),
                &r.chest_deflection_mm.values,
            )
            .limit("63 mm FMVSS 208", 63.0)
            .limit("42 mm Euro NCAP lower limit", 42.0),
        Plot::new("upper neck forces (CFC 600)", "time (s)", "force (kN)")
            .series(
                "Fz (tension +)",
                &times(&r.neck_kn[0]),
                &r.neck_kn[0].values,
            )
            .series("Fx (shear)", &times(&r.neck_kn[1]), &r.neck_kn[1].values)
            .limit("4.17 kN tension, FMVSS 208", 4.17)
            .limit("4.0 kN compression, FMVSS 208", -4.0),
    ];
    report::write_grid_png(&out.join("chest_neck.png"), &chest_neck, 1).map_err(e)?;
    let corridor = femur_corridor_kn();
    let (cx, cy): (Vec<f64>, Vec<f64>) = corridor.into_iter().unzip();
    let mut duration = Plot::new(
        "femur compression held for a cumulative duration vs the Euro NCAP corridor",
        "cumulative exceedance duration (ms)",
        "force (kN)",
    )
    .series("Euro NCAP lower performance limit", &cx, &cy);
    for (side, c) in ["left", "right"].iter().zip(&r.femur_duration_curves) {
        let (x, y): (Vec<f64>, Vec<f64>) = c.iter().copied().unzip();
        duration = duration.series(side, &x, &y);
    }
    let femur = [
        sides(
            "femur axial compression (CFC 600)",
            "force (kN)",
            &r.femur_kn,
        )
        .limit("10 kN FMVSS 208", FMVSS208_FEMUR_LIMIT / 1000.0)
        .limit("3.8 kN Euro NCAP higher limit", 3.8),
        duration,
    ];
    report::write_grid_png(&out.join("femur.png"), &femur, 1).map_err(e)?;
    let mut restraint = vec![sides(
        "knee contact force with the interior",
        "force (kN)",
        &r.knee_kn,
    )];
    if !r.belt_kn.is_empty() {
        let mut belts = Plot::new("belt segment forces", "time (s)", "force (kN)");
        for (label, f) in &r.belt_kn {
            belts = belts.series(label, &times(f), &f.values);
        }
        restraint.push(belts);
    }
    report::write_grid_png(&out.join("restraint.png"), &restraint, 1).map_err(e)
}

/// Runs `case` (data files under `root`) and writes the report folder `out`:
/// case.toml, channels.csv, summary.csv, the plots and kinematics.png. A run
/// that fails part-way still writes the channels it computed.
pub fn run_and_report(case: &OccupantCase, root: &Path, out: &Path) -> Result<Report, String> {
    let title = format!("{}: kinematics (vehicle frame)", case.name());
    let channels = run_case(&case.to_toml(&root.to_string_lossy()), out, Some(&title))?;
    let results = evaluate(&channels)?;
    let rows: Vec<SummaryRow> = results.rows.iter().map(Row::summary).collect();
    report::write_summary_csv(&out.join("summary.csv"), &rows).map_err(|e| e.to_string())?;
    write_plots(out, &case.name(), &results)?;
    Ok(Report { rows, results })
}

/// What the padding of `case` changes: runs the same case unpadded into
/// `out/unpadded/` and writes `out/padding_effect.csv`, one row per
/// criterion with the padded value and, in the note, the unpadded value and
/// the change in per cent.
pub fn padding_effect(
    case: &OccupantCase,
    padded: &Report,
    root: &Path,
    out: &Path,
) -> Result<Vec<SummaryRow>, String> {
    let bare = OccupantCase {
        padding: Vec::new(),
        ..case.clone()
    };
    let baseline = run_and_report(&bare, root, &out.join("unpadded"))?;
    let rows: Vec<SummaryRow> = padded
        .results
        .rows
        .iter()
        .zip(&baseline.results.rows)
        .filter(|(p, b)| p.criterion == b.criterion && b.value != 0.0)
        .map(|(p, b)| {
            let change = 100.0 * (p.value / b.value - 1.0);
            SummaryRow::new(&p.criterion, p.value, p.unit).note(&format!(
                "unpadded {:.4} {}, change {change:+.1} %",
                b.value, b.unit
            ))
        })
        .collect();
    report::write_summary_csv(&out.join("padding_effect.csv"), &rows).map_err(|e| e.to_string())?;
    Ok(rows)
}
