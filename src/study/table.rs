//! study.csv and timing.csv: one row per finished run in plan order,
//! numbers in Rust's shortest round-trip form, so the file is the same bytes
//! whatever order, core or shard the runs finished on, and reads back to the
//! same values. Wall times go to timing.csv, which is not reproducible.

use super::plan::Run;
use super::spec::Spec;
use crate::report::write_atomically;
use std::collections::BTreeMap;
use std::path::Path;

/// The start of the status of a finished run that is not plausible,
/// followed by the reasons.
pub const IMPLAUSIBLE: &str = "implausible: ";

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Criteria values by study.csv column (`criterion (unit)`), in report order.
    Done(Vec<(String, f64)>),
    /// The one-line reason it failed or diverged.
    Failed(String),
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub index: usize,
    pub outcome: Outcome,
    /// Why a finished run is not plausible (its plausibility verdict's
    /// reasons); its results are kept.
    pub implausible: Option<String>,
}

/// Finished runs by plan index, and their wall times, s.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Results {
    pub records: BTreeMap<usize, Record>,
    pub wall_s: BTreeMap<usize, f64>,
    /// The limit of each criterion column that has one, as the runs of this
    /// session reported it (not in study.csv).
    pub limits: BTreeMap<String, f64>,
}

impl Results {
    /// The criteria columns: every criterion of the finished runs, in the
    /// order of first appearance in plan order.
    pub fn criteria(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for r in self.records.values() {
            if let Outcome::Done(values) = &r.outcome {
                for (c, _) in values {
                    if !out.contains(c) {
                        out.push(c.clone());
                    }
                }
            }
        }
        out
    }

    /// The value of `column` in run `index`, if it finished and has it.
    pub fn value(&self, index: usize, column: &str) -> Option<f64> {
        match &self.records.get(&index)?.outcome {
            Outcome::Done(v) => v.iter().find(|(c, _)| c == column).map(|(_, x)| *x),
            Outcome::Failed(_) => None,
        }
    }

    /// How many finished runs are not plausible.
    pub fn implausible(&self) -> usize {
        self.records
            .values()
            .filter(|r| r.implausible.is_some())
            .count()
    }

    /// How many finished runs failed.
    pub fn failed(&self) -> usize {
        self.records
            .values()
            .filter(|r| matches!(r.outcome, Outcome::Failed(_)))
            .count()
    }
}

fn csv_bytes(rows: impl IntoIterator<Item = Vec<String>>) -> Result<Vec<u8>, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for row in rows {
        w.write_record(&row).map_err(|e| e.to_string())?;
    }
    w.into_inner().map_err(|e| e.to_string())
}

/// The study table: header (run, factors, status, criteria, error) and one
/// row per finished run, in plan order.
pub fn rows(spec: &Spec, plan: &[Run], results: &Results) -> (Vec<String>, Vec<Vec<String>>) {
    let criteria = results.criteria();
    let mut header = vec!["run".to_string()];
    header.extend(spec.factors.iter().map(|f| f.column()));
    header.push("status".into());
    header.extend(criteria.iter().cloned());
    header.push("error".into());
    let rows = results.records.values().map(|r| {
        let mut row = vec![r.index.to_string()];
        row.extend(plan[r.index].values.iter().map(|v| v.to_string()));
        match &r.outcome {
            Outcome::Done(_) => {
                row.push(match &r.implausible {
                    Some(why) => format!("{IMPLAUSIBLE}{why}"),
                    None => "ok".into(),
                });
                row.extend(criteria.iter().map(|c| {
                    results
                        .value(r.index, c)
                        .map_or(String::new(), |x| x.to_string())
                }));
                row.push(String::new());
            }
            Outcome::Failed(why) => {
                row.push("failed".into());
                row.extend(criteria.iter().map(|_| String::new()));
                row.push(why.clone());
            }
        }
        row
    });
    (header, rows.collect())
}

/// Writes `dir/study.csv` (the [`rows`]: run, every factor, status, every
/// criterion, error) and `dir/timing.csv` (run, wall_s), atomically.
pub fn write(dir: &Path, spec: &Spec, plan: &[Run], results: &Results) -> Result<(), String> {
    let (header, rows) = rows(spec, plan, results);
    let put = |name: &str, bytes: Vec<u8>| {
        let path = dir.join(name);
        write_atomically(&path, &bytes)
            .map_err(|e| format!("{}: cannot write: {e}", path.display()))
    };
    put("study.csv", csv_bytes(std::iter::once(header).chain(rows))?)?;
    let timing = results
        .wall_s
        .iter()
        .map(|(i, t)| vec![i.to_string(), format!("{t:.3}")]);
    put(
        "timing.csv",
        csv_bytes(std::iter::once(vec!["run".into(), "wall_s".into()]).chain(timing))?,
    )
}

/// Reads `dir/study.csv` (and timing.csv when present) written for `spec`
/// and `plan`; rows of another study are an error.
pub fn read(dir: &Path, spec: &Spec, plan: &[Run]) -> Result<Results, String> {
    let path = dir.join("study.csv");
    let at = |line: u64, why: String| format!("{}: line {line}: {why}", path.display());
    let mut r = csv::Reader::from_path(&path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    let header: Vec<String> = r
        .headers()
        .map_err(|e| at(1, e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let n = spec.factors.len();
    let columns = spec.factors.iter().map(|f| f.column());
    let expected: Vec<String> = std::iter::once("run".into())
        .chain(columns)
        .chain(["status".into()])
        .collect();
    if header.len() < n + 3
        || header[..n + 2] != expected[..]
        || header[header.len() - 1] != "error"
    {
        return Err(at(
            1,
            format!(
                "the columns are not those of {} (expected {}, …, error)",
                spec.path.display(),
                expected.join(", ")
            ),
        ));
    }
    let criteria = &header[n + 2..header.len() - 1];
    let mut results = Results::default();
    for (k, row) in r.records().enumerate() {
        let line = k as u64 + 2;
        let row = row.map_err(|e| at(line, e.to_string()))?;
        let index: usize = row[0]
            .parse()
            .map_err(|_| at(line, format!("run '{}' is not a run number", &row[0])))?;
        let planned = plan.get(index).ok_or_else(|| {
            at(
                line,
                format!("run {index} is not in the plan of {} runs", plan.len()),
            )
        })?;
        if planned
            .values
            .iter()
            .zip(row.iter().skip(1))
            .any(|(v, s)| v.to_string() != s)
        {
            return Err(at(
                line,
                format!(
                    "run {index}: the factor values differ from the plan of {}",
                    spec.path.display()
                ),
            ));
        }
        let status = &row[n + 1];
        let implausible = status.strip_prefix(IMPLAUSIBLE).map(str::to_string);
        let outcome = match status {
            s if s == "ok" || implausible.is_some() => {
                let mut values = Vec::new();
                for (c, s) in criteria.iter().zip(row.iter().skip(n + 2)) {
                    if !s.is_empty() {
                        let x = s
                            .parse()
                            .map_err(|_| at(line, format!("{c} '{s}' is not a number")))?;
                        values.push((c.clone(), x));
                    }
                }
                Outcome::Done(values)
            }
            "failed" => Outcome::Failed(row[row.len() - 1].to_string()),
            s => {
                return Err(at(
                    line,
                    format!("status '{s}': expected ok, {IMPLAUSIBLE}… or failed"),
                ))
            }
        };
        results.records.insert(
            index,
            Record {
                index,
                outcome,
                implausible,
            },
        );
    }
    if let Ok(mut t) = csv::Reader::from_path(dir.join("timing.csv")) {
        for row in t.records().flatten() {
            if let (Some(Ok(i)), Some(Ok(s))) =
                (row.get(0).map(str::parse), row.get(1).map(str::parse))
            {
                results.wall_s.insert(i, s);
            }
        }
    }
    Ok(results)
}
