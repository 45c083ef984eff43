//! The injury summary: one row per criterion value, as `summary.csv` and as
//! an aligned table for the terminal.

use super::atomic::write_atomically;
use super::error::ReportError;
use std::path::Path;

/// Column names of `summary.csv`, in order.
pub const SUMMARY_COLUMNS: [&str; 7] = [
    "quantity", "value", "unit", "limit", "rating", "time_s", "note",
];

/// One summary line, e.g. HIC15 = 412 (limit 700, rating "good", at 0.0123 s).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SummaryRow {
    pub quantity: String,
    pub value: f64,
    pub unit: String,
    /// The limit the value is judged against, if any (same unit).
    pub limit: Option<f64>,
    /// The rating, e.g. "good", "pass", or empty.
    pub rating: String,
    /// When the value occurred, s.
    pub time_s: Option<f64>,
    pub note: String,
}

impl SummaryRow {
    /// A row without limit, rating, time or note.
    pub fn new(quantity: &str, value: f64, unit: &str) -> Self {
        SummaryRow {
            quantity: quantity.into(),
            value,
            unit: unit.into(),
            ..SummaryRow::default()
        }
    }

    /// Sets the limit.
    pub fn limit(mut self, limit: f64) -> Self {
        self.limit = Some(limit);
        self
    }

    /// Sets the rating.
    pub fn rating(mut self, rating: &str) -> Self {
        self.rating = rating.into();
        self
    }

    /// Sets the time of occurrence, s.
    pub fn time(mut self, time_s: f64) -> Self {
        self.time_s = Some(time_s);
        self
    }

    /// Sets the note.
    pub fn note(mut self, note: &str) -> Self {
        self.note = note.into();
        self
    }

    /// The cells: numbers as shortest round-trip decimals, absent values empty.
    fn cells(&self) -> [String; 7] {
        let opt = |x: Option<f64>| x.map_or(String::new(), |v| v.to_string());
        [
            self.quantity.clone(),
            self.value.to_string(),
            self.unit.clone(),
            opt(self.limit),
            self.rating.clone(),
            opt(self.time_s),
            self.note.clone(),
        ]
    }
}

/// Writes `rows` to `path` as CSV with the header [`SUMMARY_COLUMNS`], atomically.
pub fn write_summary_csv(path: &Path, rows: &[SummaryRow]) -> Result<(), ReportError> {
    let io = |e: std::io::Error| ReportError::io(path, e);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(SUMMARY_COLUMNS).map_err(|e| io(e.into()))?;
    for row in rows {
        w.write_record(row.cells()).map_err(|e| io(e.into()))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| io(std::io::Error::other(e.to_string())))?;
    write_atomically(path, &bytes).map_err(io)
}

/// Four significant digits, without exponent for everyday magnitudes.
pub(crate) fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return x.to_string();
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&magnitude) {
        return format!("{x:.3e}");
    }
    format!("{x:.*}", (3 - magnitude).max(0) as usize)
}

/// The rows as a table for the terminal: a header line, then one line per
/// row; text left-aligned, numbers right-aligned (four significant digits),
/// columns padded to a common width.
pub fn format_table(rows: &[SummaryRow]) -> String {
    let opt = |x: Option<f64>| x.map_or(String::new(), short);
    let header = [
        "quantity", "value", "unit", "limit", "rating", "time (s)", "note",
    ]
    .map(String::from);
    let lines: Vec<[String; 7]> = std::iter::once(header)
        .chain(rows.iter().map(|r| {
            [
                r.quantity.clone(),
                short(r.value),
                r.unit.clone(),
                opt(r.limit),
                r.rating.clone(),
                opt(r.time_s),
                r.note.clone(),
            ]
        }))
        .collect();
    let widths: Vec<usize> = (0..7)
        .map(|c| {
            lines
                .iter()
                .map(|l| l[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let numeric = [false, true, false, true, false, true, false];
    let mut out = String::new();
    for line in &lines {
        let cells: Vec<String> = line
            .iter()
            .zip(&widths)
            .zip(numeric)
            .map(|((cell, &w), right)| match right {
                true => format!("{cell:>w$}"),
                false => format!("{cell:<w$}"),
            })
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}
