//! The rows of `criteria`: one record per test with the same columns in
//! every format — `test`, then per criterion its value (`NAME (UNIT)`) and,
//! where the protocol rates it, `NAME rating`. CSV through the csv crate,
//! JSON through serde; the table shows the same cells, one line per column.

use clap::ValueEnum;
use injury_sim::criteria::rows::Row;
use injury_sim::criteria::Protocol;
use serde::ser::{SerializeMap, Serializer};
use serde::Serialize;

/// Output format.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum Format {
    /// Aligned table for people: one line per criterion, one column per test.
    Table,
    /// A JSON array, one object per test.
    Json,
    /// CSV, one row per test.
    Csv,
}

/// One cell: a value, a rating, or nothing (the test lacks the criterion).
#[derive(Debug, Clone, PartialEq)]
enum Cell {
    Value(f64),
    Text(String),
    Empty,
}

impl Cell {
    fn text(&self) -> String {
        match self {
            Cell::Value(v) => v.to_string(),
            Cell::Text(t) => t.clone(),
            Cell::Empty => String::new(),
        }
    }
}

/// The records of all tests under one header.
struct Records {
    columns: Vec<String>,
    rows: Vec<Vec<Cell>>,
}

impl Records {
    fn of(tests: &[(String, Vec<Row>)]) -> Self {
        let mut columns = vec!["test".to_string()];
        for (_, rows) in tests {
            for r in rows {
                let mut add = |c: String| {
                    if !columns.contains(&c) {
                        columns.push(c);
                    }
                };
                add(r.column());
                if r.limit.is_some() {
                    add(format!("{} rating", r.criterion));
                }
            }
        }
        let rows = tests
            .iter()
            .map(|(test, rows)| {
                columns
                    .iter()
                    .map(|c| {
                        if c == "test" {
                            return Cell::Text(test.clone());
                        }
                        let value = rows.iter().find(|r| &r.column() == c);
                        let rating = rows
                            .iter()
                            .find(|r| format!("{} rating", r.criterion) == *c);
                        match (value, rating) {
                            (Some(r), _) => Cell::Value(r.value),
                            (_, Some(r)) => Cell::Text(rated(r)),
                            _ => Cell::Empty,
                        }
                    })
                    .collect()
            })
            .collect();
        Records { columns, rows }
    }
}

/// The rating and the colour band, e.g. `3.75/4 pts yellow`.
fn rated(r: &Row) -> String {
    match r.band {
        Some(b) => format!("{} {}", r.rating, b.name()),
        None => r.rating.clone(),
    }
}

/// One test's record as a JSON object, keys in column order.
struct Record<'a>(&'a [String], &'a [Cell]);

impl Serialize for Record<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0.iter().zip(self.1) {
            match v {
                Cell::Value(x) => map.serialize_entry(k, x)?,
                Cell::Text(t) => map.serialize_entry(k, t)?,
                Cell::Empty => map.serialize_entry(k, &None::<f64>)?,
            }
        }
        map.end()
    }
}

/// Prints the tests' rows in `format`.
pub fn print(
    format: Format,
    protocol: Protocol,
    tests: &[(String, Vec<Row>)],
) -> Result<(), String> {
    let records = Records::of(tests);
    let stdout = std::io::stdout().lock();
    let io = |e: std::io::Error| format!("writing the criteria to stdout: {e}");
    match format {
        Format::Csv => {
            let mut w = csv::Writer::from_writer(stdout);
            let csv_err = |e: csv::Error| format!("writing the criteria to stdout: {e}");
            w.write_record(&records.columns).map_err(csv_err)?;
            for row in &records.rows {
                w.write_record(row.iter().map(Cell::text))
                    .map_err(csv_err)?;
            }
            w.flush().map_err(io)
        }
        Format::Json => {
            let all: Vec<Record> = records
                .rows
                .iter()
                .map(|r| Record(&records.columns, r))
                .collect();
            let mut out = stdout;
            serde_json::to_writer_pretty(&mut out, &all)
                .map_err(|e| format!("writing the criteria to stdout: {e}"))?;
            use std::io::Write;
            writeln!(out).map_err(io)
        }
        Format::Table => table(protocol, tests, &records, stdout).map_err(io),
    }
}

/// The records transposed: a line per criterion with its unit, limit and
/// source, and the value and rating of each test.
fn table(
    protocol: Protocol,
    tests: &[(String, Vec<Row>)],
    records: &Records,
    mut out: impl std::io::Write,
) -> std::io::Result<()> {
    writeln!(out, "rated by {}", protocol.name())?;
    for (k, (test, _)) in tests.iter().enumerate() {
        writeln!(out, "test {}: {test}", k + 1)?;
    }
    write!(out, "{:<42} {:>10}", "criterion", "limit")?;
    for k in 0..tests.len() {
        write!(out, " {:>12} {:<18}", format!("test {}", k + 1), "rating")?;
    }
    writeln!(out, " limit source")?;
    let all_rows = tests.iter().flat_map(|(_, rows)| rows);
    for (c, column) in records.columns.iter().enumerate().skip(1) {
        let Some(row) = all_rows.clone().find(|r| &r.column() == column) else {
            continue; // a rating column, shown beside its value
        };
        let rating_col = records
            .columns
            .iter()
            .position(|x| *x == format!("{} rating", row.criterion));
        let limit = row
            .limit
            .map_or("-".to_string(), |(l, _)| format!("{l:.4}"));
        write!(out, "{column:<42} {limit:>10}")?;
        for cells in &records.rows {
            let value = match &cells[c] {
                Cell::Value(v) => format!("{v:.4}"),
                _ => "-".to_string(),
            };
            let rating = rating_col.map_or(String::new(), |i| cells[i].text());
            write!(out, " {value:>12} {rating:<18}")?;
        }
        writeln!(out, " {}", row.limit.map_or("", |(_, s)| s))?;
    }
    Ok(())
}
