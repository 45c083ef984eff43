//! Head Injury Criterion (FMVSS 208 S6.2, 49 CFR 571.208):
//!
//! HIC = max over t1 < t2, t2 − t1 ≤ W, of (t2 − t1)·[(1/(t2 − t1))∫_{t1}^{t2} a dt]^2.5
//!
//! with a the resultant head acceleration in g and t in s; W = 15 ms (HIC15) or
//! 36 ms (HIC36). FMVSS 208 says "not more than" W apart, so t2 − t1 = W is
//! admissible (FMVSS 208 S6.2).
//!
//! **Algorithm.** Exhaustive over sample pairs (i, j), 0 < j − i ≤ w with
//! w = ⌊W/Δt⌋ (a relative tolerance of 1e-9 keeps the W-long window when W/Δt
//! is an integer), integral by the trapezoidal rule through prefix sums V,
//! ΔV = V[j] − V[i]. Windows with ΔV ≤ 0 are skipped (a signed channel).
//! To stay exact yet fast, starts are visited in decreasing order of the bound
//!
//! h(i, j) = ΔV·(ΔV/Δt)^1.5 ≤ B(i) = (P[i+w] − P[i])·(max a[i..=i+w])^1.5,
//!
//! where P is the prefix integral of max(a, 0): the trapezoid mean never exceeds
//! the largest sample in the window, and ΔV never exceeds the positive area of
//! the longest window. The search stops at the first start with B(i) < best,
//! since no later start can beat it. The comparison uses h² = ΔV⁵/Δt³, which
//! needs no powers. The result is a sample-pair HIC: for a pulse ~50 samples
//! long it is ≈ 0.1 % below the continuous-time value.

use super::{check_finite, too_short, CriteriaError};
use crate::signal::Signal;
use std::collections::VecDeque;

/// HIC value and the window where it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hic {
    /// HIC (dimensionless; from g and s).
    pub value: f64,
    /// Window start (s).
    pub t1: f64,
    /// Window end (s).
    pub t2: f64,
}

/// HIC15 window (s).
pub const HIC15_WINDOW: f64 = 0.015;
/// HIC36 window (s).
pub const HIC36_WINDOW: f64 = 0.036;

/// HIC of `a` (g) with window limit `window` (s). Needs at least one full window
/// of samples. When no window has a positive integral the value is 0 at t0.
pub fn hic(a: &Signal, window: f64) -> Result<Hic, CriteriaError> {
    if !(window.is_finite() && window > 0.0) {
        return Err(CriteriaError::Parameter {
            name: "HIC window",
            value: window,
            message: "a positive number of seconds",
        });
    }
    check_finite(a)?;
    let w = (window / a.dt * (1.0 + 1e-9)).floor() as usize;
    let n = a.len();
    if w == 0 || n < w + 1 {
        let what = format!("HIC over a {:.3} ms window", window * 1e3);
        return Err(too_short(&what, a, w.max(1) + 1));
    }
    let x = &a.values;
    let half_dt = 0.5 * a.dt;
    let mut v = vec![0.0; n];
    let mut p = vec![0.0; n];
    for k in 1..n {
        v[k] = v[k - 1] + half_dt * (x[k - 1] + x[k]);
        p[k] = p[k - 1] + half_dt * (x[k - 1].max(0.0) + x[k].max(0.0));
    }
    let window_max = sliding_max(x, w);
    let mut starts: Vec<(usize, f64)> = (0..n - 1)
        .map(|i| {
            let m = window_max[i].max(0.0);
            // Inflated by 1e-12 so that rounding never prunes a start that ties.
            let bound_sq = (p[(i + w).min(n - 1)] - p[i]).powi(2) * m.powi(3) * (1.0 + 1e-12);
            (i, bound_sq)
        })
        .collect();
    starts.sort_unstable_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
    let dt3: Vec<f64> = (0..=w).map(|k| (k as f64 * a.dt).powi(3)).collect();
    let mut best = (0.0_f64, 0, 0);
    for &(i, bound_sq) in &starts {
        if bound_sq < best.0 || bound_sq == 0.0 {
            break;
        }
        for j in i + 1..=(i + w).min(n - 1) {
            let dv = v[j] - v[i];
            if dv > 0.0 {
                let dv2 = dv * dv;
                let h2 = dv2 * dv2 * dv / dt3[j - i];
                if h2 > best.0 || (h2 == best.0 && (i, j) < (best.1, best.2)) {
                    best = (h2, i, j);
                }
            }
        }
    }
    Ok(Hic {
        value: best.0.sqrt(),
        t1: a.time(best.1),
        t2: a.time(best.2),
    })
}

/// `out[i] = max(x[i..=min(i + w, n − 1)])`, by a monotone deque in O(n).
fn sliding_max(x: &[f64], w: usize) -> Vec<f64> {
    let n = x.len();
    let mut out = vec![0.0; n];
    let mut deque: VecDeque<usize> = VecDeque::new();
    for i in (0..n).rev() {
        while deque.back().is_some_and(|&k| x[k] <= x[i]) {
            deque.pop_back();
        }
        deque.push_back(i);
        while deque.front().is_some_and(|&k| k > i + w) {
            deque.pop_front();
        }
        out[i] = deque.front().map_or(x[i], |&k| x[k]);
    }
    out
}
