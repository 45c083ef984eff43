//! The "3 ms" value of head and chest resultant acceleration: the highest
//! level the signal stays at or above for 3 ms.
//!
//! * [`DurationMode::Cumulative`]: total time above the level, summed over all
//!   intervals — the FMVSS 208 S6.3 chest rule (60 g "except for intervals whose
//!   cumulative duration is not more than 3 milliseconds").
//! * [`DurationMode::Continuous`]: one uninterrupted 3 ms interval, i.e. the
//!   largest of the minima over all 3 ms windows (Oasys T/HIS "3ms Clip";
//!   Altair `clip`), the usual "3 ms clip" of post-processors.
//!
//! Both are evaluated on the linearly interpolated signal (crossings
//! interpolated), and the level is found by bisection to 1e-12 of the range
//! (FMVSS 208 S6.3; Euro NCAP AOP). Closed forms for a pulse of amplitude A
//! and duration T ≥ τ: half-sine A·cos(πτ/2T), haversine A·cos²(πτ/2T),
//! symmetric triangle A·(1 − τ/T).

use super::exceedance::{exceedance, level_held_for, DurationMode};
use super::{check_finite, too_short, CriteriaError};
use crate::signal::Signal;

/// The 3 ms duration (s).
pub const CLIP_DURATION: f64 = 0.003;

/// A clip level and the interval that holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clip {
    /// Level (same unit as the signal, g).
    pub value: f64,
    /// Start of the interval (longest one, or first one when cumulative) (s).
    pub t_start: f64,
    /// End of the interval (longest one, or last one when cumulative) (s).
    pub t_end: f64,
}

/// The highest level `a` holds for `duration` (s) in `mode`.
pub fn clip(a: &Signal, duration: f64, mode: DurationMode) -> Result<Clip, CriteriaError> {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(CriteriaError::Parameter {
            name: "clip duration",
            value: duration,
            message: "a positive number of seconds",
        });
    }
    check_finite(a)?;
    let what = format!("a {:.3} ms clip", duration * 1e3);
    let needed = (duration / a.dt * (1.0 - 1e-9)).ceil() as usize + 1;
    let value = level_held_for(a, duration, mode).ok_or_else(|| too_short(&what, a, needed))?;
    let held = exceedance(a, value, mode);
    Ok(Clip {
        value,
        t_start: held.t_start,
        t_end: held.t_end,
    })
}
