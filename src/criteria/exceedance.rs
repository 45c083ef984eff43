//! Time above a level and force–duration corridors.
//!
//! The duration D(F) for which a signal is at or above F is measured on the
//! linearly interpolated signal (level crossings interpolated between
//! samples), either **cumulatively** (all intervals summed) or **continuously**
//! (the longest single interval). Reference FMVSS 208 S6.3; Euro NCAP AOP and §7.2:
//! FMVSS 208 S6.3 words the chest 3 ms rule cumulatively; Euro NCAP and UN R94
//! duration corridors are usually evaluated on cumulative exceedance time
//! [R TB021, AK-MDF]; the continuous reading is an option.

use crate::signal::Signal;

/// How separate intervals above a level are combined.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DurationMode {
    /// Sum of all intervals (the default, Euro NCAP AOP).
    #[default]
    Cumulative,
    /// Longest single interval.
    Continuous,
}

/// Time at or above a level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exceedance {
    /// Duration (s) per the mode.
    pub duration: f64,
    /// Start of the longest interval (continuous) or of the first (cumulative) (s).
    pub t_start: f64,
    /// End of the longest interval (continuous) or of the last (cumulative) (s).
    pub t_end: f64,
}

/// Duration for which the interpolated `s` is ≥ `level`.
pub fn exceedance(s: &Signal, level: f64, mode: DurationMode) -> Exceedance {
    let x = &s.values;
    let (mut total, mut first, mut last) = (0.0, f64::NAN, f64::NAN);
    let (mut run_start, mut best) = (f64::NAN, (0.0, f64::NAN, f64::NAN));
    if x.len() == 1 && x[0] >= level {
        run_start = s.t0;
        first = s.t0;
        last = s.t0;
    }
    for k in 0..x.len().saturating_sub(1) {
        let (a, b, ta) = (x[k], x[k + 1], s.time(k));
        let cross = |f: f64| ta + f * s.dt;
        let (enter, leave) = match (a >= level, b >= level) {
            (true, true) => (Some(ta), None),
            (true, false) => (Some(ta), Some(cross((a - level) / (a - b)))),
            (false, true) => (Some(cross((level - a) / (b - a))), None),
            (false, false) => (None, None),
        };
        let Some(enter) = enter else { continue };
        if run_start.is_nan() {
            run_start = enter;
        }
        if first.is_nan() {
            first = enter;
        }
        let end = leave.unwrap_or(ta + s.dt);
        total += end - enter;
        last = end;
        if leave.is_some() || k + 2 == x.len() {
            if end - run_start > best.0 {
                best = (end - run_start, run_start, end);
            }
            run_start = f64::NAN;
        }
    }
    match mode {
        DurationMode::Cumulative => Exceedance {
            duration: total,
            t_start: first,
            t_end: last,
        },
        DurationMode::Continuous => Exceedance {
            duration: best.0,
            t_start: best.1,
            t_end: best.2,
        },
    }
}

/// The highest level whose duration is at least `duration` (s), by bisection on
/// the level to 1e-12 of the signal's range, snapped to a sample value when the
/// duration jumps there. `None` when even the lowest sample
/// level is not held that long.
pub fn level_held_for(s: &Signal, duration: f64, mode: DurationMode) -> Option<f64> {
    let enough = |level: f64| exceedance(s, level, mode).duration >= duration * (1.0 - 1e-12);
    let lo0 = s.values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi0 = s.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !enough(lo0) {
        return None;
    }
    let (mut lo, mut hi) = (lo0, hi0);
    if enough(hi) {
        return Some(hi);
    }
    let tol = 1e-12 * (hi0 - lo0).max(hi0.abs()).max(f64::MIN_POSITIVE);
    while hi - lo > tol {
        let mid = 0.5 * (lo + hi);
        if enough(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // Where D jumps (a run splits at a local minimum) the answer is that sample value.
    let snapped = s
        .values
        .iter()
        .copied()
        .filter(|&v| v >= lo && v <= hi && enough(v));
    Some(snapped.fold(lo, f64::max))
}

/// A limit that depends on exceedance duration: piecewise linear through
/// `(duration s, limit)` points sorted by duration, constant outside them.
#[derive(Debug, Clone, PartialEq)]
pub struct Corridor {
    /// Breakpoints `(duration, limit)`.
    pub points: Vec<(f64, f64)>,
}

impl Corridor {
    /// Limit at exceedance duration `d` (s).
    pub fn limit(&self, d: f64) -> f64 {
        let p = &self.points;
        match p.iter().position(|&(pd, _)| pd > d) {
            Some(0) => p[0].1,
            None => p.last().map_or(f64::INFINITY, |q| q.1),
            Some(k) => {
                let ((d0, l0), (d1, l1)) = (p[k - 1], p[k]);
                l0 + (l1 - l0) * (d - d0) / (d1 - d0)
            }
        }
    }
}

/// Result of checking a signal against a [`Corridor`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CorridorCheck {
    /// U = max over levels F of F / L(D(F)); ≥ 1 means the corridor is reached.
    pub utilisation: f64,
    /// `utilisation ≥ 1` (the criterion is met only when F < L(D(F)) for all F).
    pub exceeded: bool,
    /// Governing level F.
    pub level: f64,
    /// Its exceedance duration D(F) (s).
    pub duration: f64,
}

/// Checks `s` (positive = loading, e.g. femur compression) against `corridor`.
///
/// Exact on the interpolated signal: between consecutive sample values D(F) is
/// linear in F, so F / L(D(F)) is monotone on each piece and its maximum lies at
/// a sample value or at a level where D(F) equals a corridor breakpoint
/// duration (found by bisection). Levels are visited from the top and the scan
/// stops once F / min L cannot beat the best utilisation.
pub fn corridor_check(s: &Signal, corridor: &Corridor, mode: DurationMode) -> CorridorCheck {
    let mut levels: Vec<f64> = s.values.iter().copied().filter(|&v| v > 0.0).collect();
    levels.extend(
        corridor
            .points
            .iter()
            .filter_map(|&(d, _)| level_held_for(s, d, mode)),
    );
    levels.retain(|&v| v > 0.0);
    levels.sort_unstable_by(|a, b| b.total_cmp(a));
    levels.dedup();
    let min_limit = corridor
        .points
        .iter()
        .map(|p| p.1)
        .fold(f64::INFINITY, f64::min);
    let mut best = CorridorCheck {
        utilisation: 0.0,
        exceeded: false,
        level: 0.0,
        duration: 0.0,
    };
    for f in levels {
        if f / min_limit <= best.utilisation {
            break;
        }
        let d = exceedance(s, f, mode).duration;
        let u = f / corridor.limit(d);
        if u > best.utilisation {
            best = CorridorCheck {
                utilisation: u,
                exceeded: u >= 1.0,
                level: f,
                duration: d,
            };
        }
    }
    best
}
