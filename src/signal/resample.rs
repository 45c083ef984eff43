//! Time-axis checks and resampling of irregular samples onto a uniform grid.
//!
//! Simulation output is often written at irregular solver steps; J211-1
//! filtering and the HIC window search assume a uniform grid, so irregular
//! records are resampled first, by linear interpolation (reference
//! SAE J211-1; 49 CFR 572.36, step 1).

use super::{Signal, SignalError};

/// Relative tolerance on each time step when deciding that sampling is uniform.
pub const UNIFORM_TOLERANCE: f64 = 0.01;

/// Why a time axis is not a uniform grid, at sample `index`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum GridFault {
    /// `t[index] ≤ t[index − 1]`: a step back or a duplicated instant.
    NotIncreasing {
        /// t[index].
        value: f64,
        /// t[index − 1].
        previous: f64,
    },
    /// The step ending at `index` differs from the median step by more than 1 %.
    NonUniform {
        /// t[index] − t[index − 1].
        step: f64,
        /// Median step.
        dt: f64,
    },
}

/// First sample at which `t` fails to increase strictly, if any.
pub(crate) fn first_non_increasing(t: &[f64]) -> Option<(usize, GridFault)> {
    (1..t.len()).find(|&k| t[k] <= t[k - 1]).map(|k| {
        let fault = GridFault::NotIncreasing {
            value: t[k],
            previous: t[k - 1],
        };
        (k, fault)
    })
}

/// `(t0, dt)` when `t` (at least two samples) increases strictly with every step
/// within [`UNIFORM_TOLERANCE`] of the median step; otherwise the first fault.
/// The returned `dt` is the mean step (t_last − t0)/(n − 1).
pub(crate) fn uniform_grid(t: &[f64]) -> Result<(f64, f64), (usize, GridFault)> {
    if let Some(fault) = first_non_increasing(t) {
        return Err(fault);
    }
    let n = t.len();
    let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_unstable_by(f64::total_cmp);
    let typical = steps[steps.len() / 2];
    match (1..n).find(|&k| ((t[k] - t[k - 1]) - typical).abs() > UNIFORM_TOLERANCE * typical) {
        Some(k) => Err((
            k,
            GridFault::NonUniform {
                step: t[k] - t[k - 1],
                dt: typical,
            },
        )),
        None => Ok((t[0], (t[n - 1] - t[0]) / (n - 1) as f64)),
    }
}

/// Most samples a resampled signal may have (800 MB of values): a time
/// column far longer than a crash test, or not in seconds, is an error
/// rather than an allocation that fails.
const MAX_RESAMPLED: f64 = 1e8;

/// Linear interpolation of `(t, v)` onto `t[0] + k·dt`, k = 0 … ⌊(t_last − t[0])/dt⌋.
pub fn resample_linear(t: &[f64], v: &[f64], dt: f64) -> Result<Signal, SignalError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(SignalError::Parameter {
            name: "resampling interval",
            value: dt,
            message: "must be a finite number of seconds > 0",
        });
    }
    if t.len() < 2 || t.len() != v.len() {
        return Err(SignalError::TooShort {
            what: "resampling (equal-length time and value arrays)",
            samples: t.len().min(v.len()),
            needed: 2,
        });
    }
    if let Some((index, _)) = first_non_increasing(t) {
        return Err(SignalError::NotIncreasing {
            index,
            value: t[index],
        });
    }
    let t0 = t[0];
    let span = (t[t.len() - 1] - t0) / dt + 1e-9;
    if span.is_nan() || span >= MAX_RESAMPLED {
        return Err(SignalError::Parameter {
            name: "resampling interval",
            value: dt,
            message:
                "gives more than 1e8 samples over the time column's span (is the time in seconds?)",
        });
    }
    let n = span.floor() as usize + 1;
    let mut seg = 0;
    let values = (0..n)
        .map(|k| {
            let tk = t0 + k as f64 * dt;
            while seg + 2 < t.len() && t[seg + 1] < tk {
                seg += 1;
            }
            let f = ((tk - t[seg]) / (t[seg + 1] - t[seg])).clamp(0.0, 1.0);
            v[seg] + f * (v[seg + 1] - v[seg])
        })
        .collect();
    Ok(Signal::new(t0, dt, values))
}
