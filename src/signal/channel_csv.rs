//! Reading a CSV of channels: one time column in seconds and named channels.
//!
//! Headers may be plain (`time_s`, `head_ax_g`, as in the NHTSA NCAP files) or
//! carry a unit, `NAME (UNIT)` (`time (s)`, `head_ax (m/s2)`, as in the
//! simulator's `channels.csv`). A column is selected by its full header or by
//! the name without the ` (UNIT)` suffix.

use super::resample::{resample_linear, uniform_grid, GridFault};
use super::units::split_header;
use super::{Signal, SignalError};
use std::path::Path;

/// A CSV of channels, parsed and checked (numbers finite, time strictly increasing).
#[derive(Debug, Clone)]
pub struct ChannelTable {
    path: String,
    headers: Vec<String>,
    time_column: usize,
    /// 1-based file line of each data row.
    lines: Vec<u64>,
    /// Column-major values, one vector per header.
    columns: Vec<Vec<f64>>,
}

impl ChannelTable {
    /// Reads `path`; the time column is `time_column` or, when `None`, the first.
    pub fn read(path: &Path, time_column: Option<&str>) -> Result<Self, SignalError> {
        let name = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| SignalError::Io {
            path: name.clone(),
            message: e.to_string(),
        })?;
        Self::from_reader(&name, file, time_column)
    }

    /// Parses CSV text from `reader`; `path` is used in messages.
    pub fn from_reader(
        path: &str,
        reader: impl std::io::Read,
        time_column: Option<&str>,
    ) -> Result<Self, SignalError> {
        let mut csv = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(reader);
        let malformed = |e: csv::Error| SignalError::Malformed {
            path: path.to_string(),
            line: e.position().map_or(0, |p| p.line()),
            message: e.to_string(),
        };
        let headers: Vec<String> = csv
            .headers()
            .map_err(malformed)?
            .iter()
            .map(str::to_string)
            .collect();
        if headers.iter().all(|h| h.is_empty()) {
            return Err(SignalError::EmptyFile {
                path: path.to_string(),
            });
        }
        let mut columns = vec![Vec::new(); headers.len()];
        let mut lines = Vec::new();
        for record in csv.records() {
            let record = record.map_err(malformed)?;
            let line = record.position().map_or(0, |p| p.line());
            for ((field, header), column) in record.iter().zip(&headers).zip(&mut columns) {
                let value = field
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| SignalError::NotANumber {
                        path: path.to_string(),
                        line,
                        column: header.clone(),
                        value: field.to_string(),
                    })?;
                column.push(value);
            }
            lines.push(line);
        }
        if lines.len() < 2 {
            return Err(SignalError::TooFewRows {
                path: path.to_string(),
                rows: lines.len(),
            });
        }
        let mut table = Self {
            path: path.to_string(),
            headers,
            time_column: 0,
            lines,
            columns,
        };
        if let Some(name) = time_column {
            table.time_column = table.find(name)?;
        }
        if let Some((k, fault)) = super::resample::first_non_increasing(table.time()) {
            return Err(table.grid_error(k, fault));
        }
        Ok(table)
    }

    /// The file name used in messages.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// Column headers in file order.
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// The time column (s).
    pub fn time(&self) -> &[f64] {
        &self.columns[self.time_column]
    }

    /// Index of the column whose full header, or header without ` (unit)`, is `name`.
    pub fn find(&self, name: &str) -> Result<usize, SignalError> {
        let name = name.trim();
        self.headers
            .iter()
            .position(|h| h == name)
            .or_else(|| self.headers.iter().position(|h| split_header(h).0 == name))
            .ok_or_else(|| SignalError::MissingColumn {
                path: self.path.clone(),
                name: name.to_string(),
                available: self.headers.join(", "),
            })
    }

    /// Raw values of the column `name` selects, one per time sample.
    pub fn values(&self, name: &str) -> Result<&[f64], SignalError> {
        Ok(&self.columns[self.find(name)?])
    }

    /// Full header of the column `name` selects.
    pub fn header(&self, name: &str) -> Result<&str, SignalError> {
        Ok(&self.headers[self.find(name)?])
    }

    /// Column `name` as a uniform [`Signal`]: resampled by linear interpolation
    /// when `resample_dt` is given, otherwise an error if sampling is not uniform.
    pub fn signal(&self, name: &str, resample_dt: Option<f64>) -> Result<Signal, SignalError> {
        let values = &self.columns[self.find(name)?];
        match resample_dt {
            Some(dt) => resample_linear(self.time(), values, dt),
            None => {
                let (t0, dt) = uniform_grid(self.time()).map_err(|(k, f)| self.grid_error(k, f))?;
                Ok(Signal::new(t0, dt, values.clone()))
            }
        }
    }

    fn grid_error(&self, k: usize, fault: GridFault) -> SignalError {
        let (path, line) = (self.path.clone(), self.lines[k]);
        let column = self.headers[self.time_column].clone();
        match fault {
            GridFault::NotIncreasing { value, previous } => SignalError::NonMonotoneTime {
                path,
                line,
                column,
                value,
                previous,
            },
            GridFault::NonUniform { step, dt } => SignalError::NonUniform {
                path,
                line,
                column,
                step,
                dt,
            },
        }
    }
}
