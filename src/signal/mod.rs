//! Sampled channels: the uniform [`Signal`] type, reading channels from CSV and
//! ISO-MME folders, resampling onto a uniform grid and SAE J211-1 CFC filtering.
//!
//! Processing order follows SAE J211-1 practice (reference
//! SAE J211-1; 49 CFR 572.36): uniform time base first, then unit conversion,
//! then the CFC filter on each measured component, then derived channels.

pub mod cfc;
pub mod channel_csv;
mod error;
pub mod iso_code;
pub mod iso_mme;
pub mod resample;
pub mod source;
pub mod units;

pub use cfc::{Cfc, CfcFilter, DesignConstant};
pub use channel_csv::ChannelTable;
pub use error::SignalError;
pub use iso_code::{FilterState, IsoCode, IsoCodeError, IsoPattern};
pub use iso_mme::IsoMmeTest;
pub use resample::resample_linear;
pub use source::{ChannelSource, Selected};
pub use units::Quantity;

/// A channel sampled on a uniform grid: sample `k` is at `t0 + k·dt` seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// Time of the first sample (s).
    pub t0: f64,
    /// Sample interval (s), > 0.
    pub dt: f64,
    /// Sample values.
    pub values: Vec<f64>,
}

impl Signal {
    /// A signal of `values` starting at `t0` with interval `dt`.
    pub fn new(t0: f64, dt: f64, values: Vec<f64>) -> Self {
        Self { t0, dt, values }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Time of sample `k` (s).
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// Duration spanned by the samples, `(n − 1)·dt` (s).
    pub fn duration(&self) -> f64 {
        self.len().saturating_sub(1) as f64 * self.dt
    }

    /// The same grid with every value mapped through `f`.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> Signal {
        Signal::new(
            self.t0,
            self.dt,
            self.values.iter().map(|&v| f(v)).collect(),
        )
    }

    /// True when `other` has the same length, interval and start time.
    pub fn same_grid(&self, other: &Signal) -> bool {
        self.len() == other.len()
            && (self.dt - other.dt).abs() <= 1e-9 * self.dt
            && (self.t0 - other.t0).abs() <= 1e-6 * self.dt
    }

    /// Sample-wise Euclidean norm of components on a common grid,
    /// √(x² + y² + …). Fails when the grids differ.
    pub fn resultant(components: &[Signal]) -> Result<Signal, SignalError> {
        let first = components.first().ok_or(SignalError::NoComponents)?;
        if components.iter().any(|c| !c.same_grid(first)) {
            return Err(SignalError::GridMismatch);
        }
        let values = (0..first.len())
            .map(|k| {
                components
                    .iter()
                    .map(|c| c.values[k].powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        Ok(Signal::new(first.t0, first.dt, values))
    }
}
