//! The study's `report.html`: the study in words, the findings, the study
//! table (sortable, each run linked to its own report page when the runs
//! were reported) and the response plots.

use super::plan::Run;
use super::run::run_dir;
use super::spec::{Design, Levels, Spec};
use super::table::{self, Results};
use crate::report::{self, Cell, Figure, Page, Section};
use std::path::Path;

/// A long decimal to six significant digits (integers and text as they are).
fn short(text: &str) -> String {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() && x.fract() != 0.0 && text.len() > 8 => {
            let magnitude = x.abs().log10().floor() as i32;
            format!("{x:.*}", (5 - magnitude).clamp(0, 9) as usize)
        }
        _ => text.to_string(),
    }
}

/// The study in words: file, base case, design, runs, factors and levels.
fn facts(spec: &Spec, plan: &[Run], results: &Results) -> Vec<(String, String)> {
    let design = match spec.design {
        Design::Factorial => "factorial (every combination of the levels)".to_string(),
        Design::LatinHypercube { .. } => {
            "Latin hypercube (every factor varies at once; one sample per stratum)".to_string()
        }
    };
    let mut items = vec![
        ("study file".into(), spec.path.display().to_string()),
        ("base case".into(), spec.base.kind().to_string()),
        ("design".into(), design),
        (
            "runs".into(),
            format!(
                "{} planned, {} finished, {} failed",
                plan.len(),
                results.records.len(),
                results.failed()
            ),
        ),
    ];
    for f in &spec.factors {
        let levels = match &f.levels {
            Levels::Discrete(v) => v
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            Levels::Continuous { from, to } => format!("any value from {from} to {to}"),
        };
        let unit = if f.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", f.unit)
        };
        items.push((f.name.clone(), format!("{levels}{unit}")));
    }
    items.push((
        "program".into(),
        format!("injury-sim {}", env!("CARGO_PKG_VERSION")),
    ));
    items
}

/// Writes `out/report.html`: facts, the summary `findings`, the study table
/// and the `figures`.
pub fn write(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    out: &Path,
    figures: Vec<Figure>,
    findings: &[String],
) -> Result<(), String> {
    let (columns, rows) = table::rows(spec, plan, results);
    let rows = rows
        .into_iter()
        .map(|row| {
            row.into_iter()
                .enumerate()
                .map(|(k, text)| {
                    let page = (k == 0)
                        .then(|| text.parse::<usize>().ok())
                        .flatten()
                        .map(|i| run_dir(out, i, plan.len()).join("report.html"))
                        .filter(|p| p.is_file());
                    let link = page.and_then(|p| {
                        p.strip_prefix(out)
                            .ok()
                            .map(|r| r.to_string_lossy().replace('\\', "/"))
                    });
                    Cell {
                        text: short(&text),
                        link,
                    }
                })
                .collect()
        })
        .collect();
    let page = Page {
        title: format!("study {}", spec.path.file_stem().map_or(String::new(), |s| s.to_string_lossy().into_owned())),
        sections: vec![
            Section::Facts {
                heading: "Study".into(),
                items: facts(spec, plan, results),
            },
            Section::Text {
                heading: "Findings".into(),
                text: findings.join("\n"),
            },
            Section::Table {
                heading: "Runs (click a column to sort; a run number links to its report when the runs were reported)".into(),
                columns,
                rows,
            },
            Section::Figures {
                heading: "Response plots".into(),
                figures,
            },
        ],
    };
    report::write_html(&out.join("report.html"), &page).map_err(|e| e.to_string())
}
