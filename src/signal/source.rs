//! One way to fetch channels from either a CSV file or an ISO-MME folder:
//! by CSV column name, or by ISO/TS 13499 code or code pattern.

use super::iso_code::{FilterState, IsoCode, IsoPattern};
use super::units::{infer_unit, scale, Quantity};
use super::{ChannelTable, IsoMmeTest, Signal, SignalError};
use std::path::Path;

/// Where channels come from.
#[derive(Debug, Clone)]
pub enum ChannelSource {
    /// A CSV file, optionally resampled onto a grid of this interval (s).
    Csv(ChannelTable, Option<f64>),
    /// An ISO-MME folder (channels selected by ISO code).
    IsoMme(IsoMmeTest),
}

/// A channel as selected: its name (column or code), values in the base
/// unit of the quantity asked for, and what its code says of its filtering.
#[derive(Debug, Clone, PartialEq)]
pub struct Selected {
    /// CSV column or ISO code.
    pub name: String,
    /// Values in the base unit (g, N, N·m, m, deg, rad/s).
    pub signal: Signal,
    /// Raw or filtered at a CFC (a CSV column counts as raw).
    pub state: FilterState,
    /// ISO direction letter (`X`, `Y`, `Z`, `R`, …); none for a CSV column.
    pub direction: Option<char>,
}

impl ChannelSource {
    /// Opens `path`: a folder or `.mme` file is read as ISO-MME, any other
    /// file as CSV with the given time column (default: first) and optional
    /// resampling interval.
    pub fn open(
        path: &Path,
        time_column: Option<&str>,
        resample_dt: Option<f64>,
    ) -> Result<Self, SignalError> {
        let mme = path
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case("mme"));
        if path.is_dir() || mme {
            Ok(Self::IsoMme(IsoMmeTest::open(path)?))
        } else {
            Ok(Self::Csv(
                ChannelTable::read(path, time_column)?,
                resample_dt,
            ))
        }
    }

    /// The file or folder, as messages name it.
    pub fn path(&self) -> String {
        match self {
            Self::Csv(table, _) => table.path().to_string(),
            Self::IsoMme(test) => test.dir().display().to_string(),
        }
    }

    /// The channels `spec` names: a CSV column, or in an ISO-MME test every
    /// channel a code or pattern (`?` any character) matches. Where a raw
    /// (class `0`/`P`) and a filtered version of one channel both match,
    /// only the raw one is kept; where only filtered versions match, the
    /// first in index order. Values are converted as [`Self::channel`] does.
    pub fn select(
        &self,
        spec: &str,
        quantity: Quantity,
        unit: Option<&str>,
    ) -> Result<Vec<Selected>, SignalError> {
        let Self::IsoMme(test) = self else {
            let signal = self.channel(spec, quantity, unit)?;
            let (name, state) = (spec.trim().to_string(), FilterState::Raw);
            return Ok(vec![Selected {
                name,
                signal,
                state,
                direction: None,
            }]);
        };
        let path = self.path();
        let pattern = IsoPattern::parse(spec).map_err(|source| SignalError::Code {
            path: path.clone(),
            source,
        })?;
        let mut chosen: Vec<IsoCode> = Vec::new();
        for code in test.select(&pattern)? {
            let same = |c: &IsoCode| c.with_filter_class('0') == code.with_filter_class('0');
            match chosen.iter().position(same) {
                None => chosen.push(code),
                Some(i) if code.filter_state() == FilterState::Raw => chosen[i] = code,
                Some(_) => {}
            }
        }
        chosen
            .into_iter()
            .map(|code| {
                let state = code.filter_state();
                if state == FilterState::Other {
                    return Err(SignalError::FilterClass {
                        path: path.clone(),
                        code: code.to_string(),
                        class: code.filter_class(),
                    });
                }
                Ok(Selected {
                    name: code.to_string(),
                    signal: self.channel(code.as_str(), quantity, unit)?,
                    state,
                    direction: Some(code.direction()),
                })
            })
            .collect()
    }

    /// The one channel `spec` names ([`Self::select`]); an error when it
    /// matches several.
    pub fn select_one(
        &self,
        spec: &str,
        quantity: Quantity,
        unit: Option<&str>,
    ) -> Result<Selected, SignalError> {
        let mut found = self.select(spec, quantity, unit)?;
        if found.len() > 1 {
            return Err(SignalError::Ambiguous {
                path: self.path(),
                pattern: spec.trim().to_string(),
                count: found.len(),
                matches: found
                    .iter()
                    .map(|s| s.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        Ok(found.remove(0))
    }

    /// Channel `name` converted to the base unit of `quantity` (g, N, N·m,
    /// m, deg, rad/s). The unit is the channel's header unit (`(unit)`
    /// suffix, name suffix such as `_g`, ISO-MME `Unit` field); `unit`, when
    /// given, applies to channels whose header states none and must agree
    /// with one that does; with neither, the base unit is assumed.
    pub fn channel(
        &self,
        name: &str,
        quantity: Quantity,
        unit: Option<&str>,
    ) -> Result<Signal, SignalError> {
        let (signal, found_unit, path) = match self {
            Self::Csv(table, dt) => {
                let unit = infer_unit(table.header(name)?);
                (table.signal(name, *dt)?, unit, table.path().to_string())
            }
            Self::IsoMme(test) => {
                let (signal, unit) = test.channel(name)?;
                let unit = unit.filter(|u| !u.eq_ignore_ascii_case("novalue"));
                (signal, unit, test.dir().display().to_string())
            }
        };
        let k = match (unit, found_unit) {
            (Some(given), Some(header)) => {
                let k = scale(&header, quantity, &path, name)?;
                let kg = scale(given, quantity, &path, name)?;
                if (k - kg).abs() > 1e-12 * k.abs() {
                    return Err(SignalError::UnitConflict {
                        path,
                        column: name.trim().to_string(),
                        given: given.to_string(),
                        header,
                    });
                }
                k
            }
            (Some(u), None) => scale(u, quantity, &path, name)?,
            (None, Some(u)) => scale(&u, quantity, &path, name)?,
            (None, None) => return Ok(signal),
        };
        Ok(signal.map(|v| v * k))
    }
}
