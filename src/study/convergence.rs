//! Time-step convergence: when a study varies `time_step`, each group of
//! runs that differ in nothing else is compared with its finest step. For
//! every criterion the error is |value − fine| / |fine|, except that a
//! criterion below its limit is measured against the limit (a femur force
//! of 50 N against a 10 kN limit changing by 18 N is not a 36 % error an
//! engineer cares about; 1 % of the limit is what can change a rating).
//! The group's converged step is the largest such that it and every finer
//! step have all criteria within [`TOLERANCE`] (a coarse step that lands
//! close by chance after a finer one failed does not count). Written as
//! `convergence.csv`.

use super::base::Value;
use super::plan::Run;
use super::spec::{Spec, Target};
use super::table::Results;
use crate::cases::plausibility::PLAUSIBILITY;
use crate::cases::results::ENERGY_BALANCE;
use crate::report::write_atomically;
use std::path::Path;

/// A step is converged when every criterion is this close to the finest step's.
pub const TOLERANCE: f64 = 0.01;

/// Columns of convergence.csv.
pub const COLUMNS: [&str; 7] = [
    "case",
    "time_step (s)",
    "criterion",
    "value",
    "finest step value",
    "error (%)",
    "converged",
];

/// One group's comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// The other factors' values, e.g. `speed=30 offset=0.3`.
    pub case: String,
    /// Steps in increasing order with their worst error and its criterion.
    pub steps: Vec<(f64, f64, String)>,
    /// Largest step up to which every step has all criteria within [`TOLERANCE`].
    pub converged: Option<f64>,
}

/// The criterion's unit: the text in brackets of a study.csv column.
fn unit(column: &str) -> &str {
    column
        .rsplit_once('(')
        .map_or("", |(_, u)| u.trim_end_matches(')'))
}

/// Compares the runs of `plan` by time step; empty unless `time_step` varies.
/// Returns the groups and the CSV rows.
pub fn compare(spec: &Spec, plan: &[Run], results: &Results) -> (Vec<Group>, Vec<Vec<String>>) {
    let Some(k) = spec
        .factors
        .iter()
        .position(|f| matches!(f.target, Target::Setting("time_step")))
    else {
        return (Vec::new(), Vec::new());
    };
    let criteria: Vec<String> = results
        .criteria()
        .into_iter()
        .filter(|c| {
            !c.starts_with("first contact")
                && !c.starts_with(ENERGY_BALANCE)
                && !c.starts_with(PLAUSIBILITY)
                && !matches!(unit(c), "s" | "ms")
        })
        .collect();
    let label = |r: &Run| {
        spec.factors
            .iter()
            .zip(&r.values)
            .enumerate()
            .filter(|(i, _)| *i != k)
            .map(|(_, (f, v))| format!("{}={v}", f.name))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let step = |r: &Run| match r.values[k] {
        Value::Number(x) => x,
        Value::Text(_) => f64::NAN,
    };
    // Each run's group, once; the groups in plan order.
    let labels: Vec<String> = plan.iter().map(label).collect();
    let mut cases: Vec<&String> = Vec::new();
    for l in &labels {
        if !cases.contains(&l) {
            cases.push(l);
        }
    }
    let (mut groups, mut rows) = (Vec::new(), Vec::new());
    for case in cases {
        let mut runs: Vec<&Run> = plan
            .iter()
            .zip(&labels)
            .filter(|(_, l)| *l == case)
            .map(|(r, _)| r)
            .collect();
        runs.sort_by(|a, b| step(a).total_cmp(&step(b)));
        let Some(fine) = runs.first() else { continue };
        let value = |r: &Run, c: &str| results.value(r.index, c);
        let floor = |c: &str| results.limits.get(c).copied().unwrap_or(0.0).abs();
        let mut group = Group {
            case: case.clone(),
            steps: Vec::new(),
            converged: None,
        };
        let mut all_within = true;
        for r in &runs {
            let mut worst = (0.0_f64, String::new());
            let mut complete = true;
            for c in &criteria {
                let (Some(v), Some(f)) = (value(r, c), value(fine, c)) else {
                    complete &= value(fine, c).is_none();
                    continue;
                };
                let error = (v - f).abs() / f.abs().max(floor(c)).max(f64::MIN_POSITIVE);
                if error > worst.0 {
                    worst = (error, c.clone());
                }
                rows.push(vec![
                    case.clone(),
                    step(r).to_string(),
                    c.clone(),
                    v.to_string(),
                    f.to_string(),
                    format!("{:.3}", 100.0 * error),
                    (error <= TOLERANCE).to_string(),
                ]);
            }
            all_within &= complete && worst.0 <= TOLERANCE;
            if all_within {
                group.converged = Some(step(r));
            }
            group.steps.push((step(r), worst.0, worst.1));
        }
        groups.push(group);
    }
    (groups, rows)
}

/// Writes `out/convergence.csv` when the study varies `time_step`; returns
/// the summary lines (one per group: each step's worst error).
pub fn write(
    spec: &Spec,
    plan: &[Run],
    results: &Results,
    out: &Path,
) -> Result<Vec<String>, String> {
    let (groups, rows) = compare(spec, plan, results);
    if groups.is_empty() {
        return Ok(Vec::new());
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    let header = COLUMNS.map(String::from).to_vec();
    for row in std::iter::once(header).chain(rows) {
        w.write_record(&row).map_err(|e| e.to_string())?;
    }
    let bytes = w.into_inner().map_err(|e| e.to_string())?;
    let path = out.join("convergence.csv");
    write_atomically(&path, &bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut lines = Vec::new();
    for g in &groups {
        let steps: Vec<String> = g
            .steps
            .iter()
            .map(|(dt, e, c)| format!("{dt} s: {:.2} % ({c})", 100.0 * e))
            .collect();
        lines.push(format!(
            "{}: largest step within {} %: {}; worst error per step: {}",
            g.case,
            100.0 * TOLERANCE,
            g.converged.map_or("none".into(), |d| format!("{d} s")),
            steps.join(", ")
        ));
    }
    lines.push(format!("convergence table in {}", path.display()));
    Ok(lines)
}
