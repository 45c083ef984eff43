//! The study summary: for each line of the response plots (each speed), the
//! least padding that brings HIC15 under 1000 and under 700 — the stiffest
//! tested scale, or the thinnest tested thickness — with HIC15 there and the
//! level where HIC15 crosses the limit, interpolated linearly between that
//! tested level and the next one with less padding (which fails the limit).

use super::plan::Run;
use super::response::{layout, number, HIC15};
use super::spec::{Spec, Target};
use super::table::Results;
use crate::report::write_atomically;
use std::path::Path;

/// Column names of summary.csv.
pub const COLUMNS: [&str; 7] = [
    "line",
    "limit",
    "factor",
    "least padding (tested)",
    "HIC15 there",
    "crossing (interpolated)",
    "note",
];

/// One summary.csv row, as text.
fn row(fields: [String; 7]) -> Vec<String> {
    fields.to_vec()
}

/// Writes `out/summary.csv` and returns its findings as lines to print.
pub fn write(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    out: &Path,
) -> Result<Vec<String>, String> {
    let mut rows = Vec::new();
    let mut lines = Vec::new();
    let layout = layout(spec, plan);
    // Sort key sign: more padding is a lower scale (softer) or a thicker layer.
    let sense = layout
        .as_ref()
        .and_then(|l| match spec.factors[l.x].target {
            Target::Scale(_) => Some(-1.0),
            Target::Thickness(_) => Some(1.0),
            Target::Setting(_) => None,
        });
    match (&layout, sense) {
        (Some(layout), Some(sense)) => {
            let criteria = results.criteria();
            let x = &spec.factors[layout.x];
            for line in &layout.lines {
                // (level, HIC15) of finished runs, from most to least padding.
                let mut points: Vec<(f64, f64)> = line
                    .runs
                    .iter()
                    .filter_map(|&i| {
                        Some((
                            number(&plan[i], layout.x),
                            HIC15.value(results, &criteria, i)?,
                        ))
                    })
                    .collect();
                points.sort_by(|a, b| (sense * b.0).total_cmp(&(sense * a.0)));
                for &(limit, _) in HIC15.limits {
                    let (found, note) = least(&points, limit);
                    let text = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
                    let (level, hic, crossing) = match found {
                        Some((k, crossing)) => (Some(points[k].0), Some(points[k].1), crossing),
                        None => (None, None, None),
                    };
                    lines.push(format!(
                        "{}: HIC15 < {limit}: {}",
                        line.label,
                        match (level, hic) {
                            (Some(l), Some(h)) => format!(
                                "least padding {} (HIC15 {h:.0}){}",
                                x.at(&super::base::Value::Number(l)),
                                crossing.map_or(String::new(), |c| format!(
                                    ", crossing ≈ {c:.3} interpolated"
                                ))
                            ),
                            _ => note.clone(),
                        }
                    ));
                    rows.push(row([
                        line.label.clone(),
                        limit.to_string(),
                        x.column(),
                        text(level),
                        text(hic),
                        text(crossing),
                        note,
                    ]));
                }
            }
        }
        _ => lines
            .push("summary: no padding factor varies, so there is no least padding to find".into()),
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = COLUMNS.map(String::from).to_vec();
    for r in std::iter::once(header).chain(rows) {
        w.write_record(&r).map_err(|e| e.to_string())?;
    }
    let bytes = w.into_inner().map_err(|e| e.to_string())?;
    let path = out.join("summary.csv");
    write_atomically(&path, &bytes)
        .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    Ok(lines)
}

/// In `points` (level, HIC15) ordered from most to least padding: the
/// passing point with the least padding and the interpolated crossing
/// towards the next point (which fails), or why there is none.
fn least(points: &[(f64, f64)], limit: f64) -> (Option<(usize, Option<f64>)>, String) {
    let Some(k) = points.iter().rposition(|p| p.1 < limit) else {
        let why = if points.is_empty() {
            "no finished run"
        } else {
            "no tested level meets it"
        };
        return (None, why.into());
    };
    match points.get(k + 1) {
        None => (Some((k, None)), "the least padding tested meets it".into()),
        Some(&(x1, h1)) => {
            let (x0, h0) = points[k];
            let crossing = x0 + (limit - h0) * (x1 - x0) / (h1 - h0);
            (
                Some((k, Some(crossing))),
                "tested level; crossing interpolated linearly towards the next level".into(),
            )
        }
    }
}
