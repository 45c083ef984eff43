//! The scalar root finder of the quasi-static belt updates.

/// Bracket width at which a root counts as found, m of webbing.
const TOLERANCE: f64 = 1e-13;
/// Iteration cap (the Illinois method needs about ten for these tables).
const MAX_ITERATIONS: usize = 100;

/// The root of a non-increasing `f` in [lo, hi] with f(lo) > 0 ≥ f(hi):
/// the Illinois variant of regula falsi (superlinear on piecewise-linear
/// tables, never leaves the bracket). Returns `lo` when f(lo) ≤ 0 and `hi`
/// when f(hi) > 0.
pub fn decreasing_root(mut f: impl FnMut(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let mut f_lo = f(lo);
    if f_lo <= 0.0 {
        return lo;
    }
    let mut f_hi = f(hi);
    if f_hi > 0.0 {
        return hi;
    }
    let mut side = 0i8;
    for _ in 0..MAX_ITERATIONS {
        if hi - lo <= TOLERANCE * (1.0 + lo.abs().max(hi.abs())) {
            break;
        }
        let mut x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x);
        if fx > 0.0 {
            (lo, f_lo) = (x, fx);
            if side == 1 {
                f_hi *= 0.5;
            }
            side = 1;
        } else {
            (hi, f_hi) = (x, fx);
            if side == -1 {
                f_lo *= 0.5;
            }
            side = -1;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_kinked_and_flat_roots() {
        // A kink: slope 10 then 1; root at 1.5 + 0.5 = 2.0.
        let f = |x: f64| {
            if x < 1.5 {
                15.0 - 10.0 * x
            } else {
                0.5 - (x - 1.5)
            }
        };
        assert!((decreasing_root(f, 0.0, 10.0) - 2.0).abs() < 1e-12);
        // Zero over [3, ∞): the left end of the zero set.
        let g = |x: f64| (3.0 - x).max(0.0);
        assert!((decreasing_root(g, 0.0, 10.0) - 3.0).abs() < 1e-12);
    }
}
