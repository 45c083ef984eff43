//! SIS characterisation: the linear range of lateral acceleration against
//! handlebar angle over the steer ramp, its midpoint, and the angle A there
//! (which scales the J-turn and RER steers).
//!
//! The range is found as follows (the paper gives only its outcome): the
//! lower end a_lo is the first ramp point after the steer-onset transient
//! (where the local slope da_y/dδ has settled: it changes by less than 0.5 %
//! over the next 0.2 s); the upper end a_hi is the largest lateral
//! acceleration for which every point from a_lo up to it lies within 2 % of
//! a_hi of the least-squares line through those points. A is the steer on
//! the fitted line at the midpoint (a_lo + a_hi)/2.

use super::body::horizontal_lateral;
use super::error::VehicleError;
use super::run::Sample;

/// Allowed deviation from the line, as a fraction of a_hi and of the slope.
const LINEARITY: f64 = 0.02;
/// The onset transient is over when the local slope changes by less than
/// this fraction over two windows.
const SETTLED: f64 = 0.005;
/// Half-width of the window of the local slope, samples.
const SLOPE_WINDOW: usize = 10;

/// The linear range of one SIS run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearRange {
    /// Lateral accelerations at the ends and the middle, m/s².
    pub low: f64,
    pub high: f64,
    pub mid: f64,
    /// Steer at the middle, deg.
    pub a_deg: f64,
    /// Slope of the fitted line, m/s² per degree.
    pub slope: f64,
}

fn fit(d: &[f64], a: &[f64]) -> (f64, f64) {
    let n = d.len() as f64;
    let (md, ma) = (d.iter().sum::<f64>() / n, a.iter().sum::<f64>() / n);
    let sdd: f64 = d.iter().map(|x| (x - md) * (x - md)).sum();
    let sda: f64 = d.iter().zip(a).map(|(x, y)| (x - md) * (y - ma)).sum();
    let slope = sda / sdd;
    (ma - slope * md, slope)
}

/// The linear range of the ramp samples between `ramp_start` and `ramp_end`
/// (s); steer in degrees and lateral acceleration both taken positive in the
/// turn direction.
pub fn linear_range(
    samples: &[Sample],
    ramp_start: f64,
    ramp_end: f64,
) -> Result<LinearRange, VehicleError> {
    let ramp: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.t > ramp_start && s.t <= ramp_end && s.steer != 0.0)
        .collect();
    let too_short = || {
        VehicleError::request(
            "sis samples",
            ramp.len(),
            "too few ramp samples for a linear range",
        )
    };
    if ramp.len() < 4 * SLOPE_WINDOW {
        return Err(too_short());
    }
    let sense = ramp[0].steer.signum();
    let d: Vec<f64> = ramp
        .iter()
        .map(|s| (s.steer * sense).to_degrees())
        .collect();
    let a: Vec<f64> = ramp
        .iter()
        .map(|s| sense * horizontal_lateral(&s.state, &s.rates.acceleration))
        .collect();
    let n = d.len();
    let local: Vec<f64> = (0..n)
        .map(|k| {
            let (i, j) = (
                k.saturating_sub(SLOPE_WINDOW),
                (k + SLOPE_WINDOW).min(n - 1),
            );
            (a[j] - a[i]) / (d[j] - d[i])
        })
        .collect();
    let lo = (0..n - 2 * SLOPE_WINDOW)
        .find(|&k| (local[k + 2 * SLOPE_WINDOW] - local[k]).abs() <= SETTLED * local[k].abs())
        .ok_or_else(too_short)?;
    let linear = |end: usize| {
        let line = fit(&d[lo..=end], &a[lo..=end]);
        let tol = LINEARITY * a[end].abs();
        (lo..=end)
            .all(|k| (a[k] - (line.0 + line.1 * d[k])).abs() <= tol)
            .then_some(line)
    };
    let mut best = None;
    for end in lo + 2 * SLOPE_WINDOW..n {
        match linear(end) {
            Some(line) => best = Some((end, line)),
            None => break,
        }
    }
    let (end, line) = best.ok_or_else(too_short)?;
    let mid = 0.5 * (a[lo] + a[end]);
    Ok(LinearRange {
        low: a[lo],
        high: a[end],
        mid,
        a_deg: (mid - line.0) / line.1,
        slope: line.1,
    })
}
