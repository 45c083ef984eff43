//! Injury criteria as plain functions on sampled signals ([`Signal`]), usable
//! on simulated channels and measured test data alike. Each returns its value
//! and where it occurred. Definitions, limits and sources: reference
//! docs/references.md (FMVSS 208, 49 CFR 572, SAE J211-1, Euro NCAP).
//!
//! Units: acceleration in g, time in s, force in N, moment in N·m.
//! Sign convention SAE J211: femur/tibia axial force negative in compression,
//! neck Fz positive in tension.

pub mod bric;
pub mod chest;
pub mod clip3ms;
pub mod exceedance;
pub mod femur;
pub mod hic;
pub mod legform;
pub mod load_cell;
pub mod neck;
pub mod protocol;
pub mod rating;
pub mod report;
pub mod risk;
pub mod rows;
pub mod tibia;

pub use clip3ms::{clip, Clip};
pub use exceedance::{Corridor, CorridorCheck, DurationMode};
pub use hic::{hic, Hic};
pub use protocol::Protocol;
pub use report::{compute_report, CriteriaInput, CriteriaReport};

use crate::signal::{Signal, SignalError};

/// Errors of the criteria layer.
#[derive(Debug, thiserror::Error)]
pub enum CriteriaError {
    /// Fewer samples than the criterion's window needs.
    #[error(
        "{samples} samples ({duration_ms:.3} ms) are fewer than the {needed} that {what} needs"
    )]
    TooShort {
        /// Criterion and window, e.g. "HIC15 (15 ms window)".
        what: String,
        /// Samples present.
        samples: usize,
        /// Record duration (ms).
        duration_ms: f64,
        /// Samples needed.
        needed: usize,
    },
    /// Channels that must share a time grid do not.
    #[error("{what}: channels differ in length or time grid ({a} vs {b} samples)")]
    GridMismatch {
        /// What was combined.
        what: &'static str,
        /// Samples of the first.
        a: usize,
        /// Samples of the other.
        b: usize,
    },
    /// A sample is NaN or infinite.
    #[error("sample {index} at t = {time} s is {value}, not a finite number")]
    NonFinite {
        /// 0-based index.
        index: usize,
        /// Its time (s).
        time: f64,
        /// The value.
        value: f64,
    },
    /// A parameter is out of range.
    #[error("{name} = {value} is out of range ({message})")]
    Parameter {
        /// Parameter.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        message: &'static str,
    },
    /// A channel group has the wrong number of channels.
    #[error("{got} channel(s) given, {expected} expected")]
    ChannelCount {
        /// What the group takes, e.g. "1 to 3".
        expected: &'static str,
        /// Channels given.
        got: usize,
    },
    /// Filtering or combining channels failed.
    #[error(transparent)]
    Signal(#[from] SignalError),
    /// An error in one channel group, prefixed with the group's label.
    #[error("{label}: {source}")]
    InGroup {
        /// Group label, e.g. "head (head_ax, head_ay, head_az)".
        label: String,
        /// The error.
        source: Box<CriteriaError>,
    },
}

/// A peak value and the time it occurred.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakAt {
    /// The value.
    pub value: f64,
    /// Its time (s).
    pub time: f64,
}

impl PeakAt {
    /// Largest sample of `s` (first one on ties).
    pub fn max(s: &Signal) -> Result<PeakAt, CriteriaError> {
        Self::max_of(s, |v| v)
    }

    /// Largest |sample| of `s`, reported as a positive value.
    pub fn max_abs(s: &Signal) -> Result<PeakAt, CriteriaError> {
        Self::max_of(s, f64::abs)
    }

    /// Largest `f(sample)` of `s`.
    pub fn max_of(s: &Signal, f: impl Fn(f64) -> f64) -> Result<PeakAt, CriteriaError> {
        check_finite(s)?;
        let (k, value) = s
            .values
            .iter()
            .map(|&v| f(v))
            .enumerate()
            .fold(None, |best: Option<(usize, f64)>, (k, v)| match best {
                Some((_, b)) if b >= v => best,
                _ => Some((k, v)),
            })
            .ok_or_else(|| too_short("a peak value", s, 1))?;
        Ok(PeakAt {
            value,
            time: s.time(k),
        })
    }
}

/// Fails on the first non-finite sample.
pub(crate) fn check_finite(s: &Signal) -> Result<(), CriteriaError> {
    match s.values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(CriteriaError::NonFinite {
            index,
            time: s.time(index),
            value: s.values[index],
        }),
        None => Ok(()),
    }
}

/// The `TooShort` error for `s` and a criterion needing `needed` samples.
pub(crate) fn too_short(what: &str, s: &Signal, needed: usize) -> CriteriaError {
    CriteriaError::TooShort {
        what: what.to_string(),
        samples: s.len(),
        duration_ms: s.duration() * 1e3,
        needed,
    }
}

/// Fails unless all signals share `first`'s grid.
pub(crate) fn check_same_grid(
    what: &'static str,
    signals: &[&Signal],
) -> Result<(), CriteriaError> {
    let Some(first) = signals.first() else {
        return Ok(());
    };
    match signals.iter().find(|s| !s.same_grid(first)) {
        Some(s) => Err(CriteriaError::GridMismatch {
            what,
            a: first.len(),
            b: s.len(),
        }),
        None => Ok(()),
    }
}
