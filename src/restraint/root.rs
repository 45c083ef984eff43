//! The scalar root finders of the quasi-static belt updates.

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

/// Newton steps before [`newton_root`] hands the bracket to the Illinois
/// method (a smooth piece of these tables needs three or four).
const NEWTON_ITERATIONS: usize = 8;

/// The root of a non-increasing `f` (returning value and slope) in
/// [lo, hi], as [`decreasing_root`] finds it but by Newton steps from
/// `start` (quadratic on a smooth piece, so a small move from a good start
/// costs two or three evaluations where regula falsi over the whole bracket
/// needs a dozen). Every evaluation narrows the bracket; a step that leaves
/// it, a flat slope (a kink or a slack segment), or no convergence within
/// [`NEWTON_ITERATIONS`] (cycling on a corner) hands the narrowed bracket to
/// [`decreasing_root`]. Once the next step is within the tolerance it is
/// taken without another evaluation. Returns `lo` when `start` is `lo` and
/// f(lo) ≤ 0.
pub fn newton_root(
    mut f: impl FnMut(f64) -> (f64, f64),
    mut lo: f64,
    mut hi: f64,
    start: f64,
) -> f64 {
    let mut x = start;
    for _ in 0..NEWTON_ITERATIONS {
        let (fx, slope) = f(x);
        if fx > 0.0 {
            lo = x;
        } else if x <= lo {
            return lo;
        } else {
            hi = x;
        }
        if slope.is_nan() || slope >= 0.0 {
            break;
        }
        let step = fx / slope;
        let next = x - step;
        if step.abs() <= TOLERANCE * (1.0 + x.abs()) {
            return next.clamp(lo, hi);
        }
        if !(next > lo && next < hi) {
            break;
        }
        x = next;
    }
    decreasing_root(|y| f(y).0, lo, hi)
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

    #[test]
    fn newton_finds_smooth_kinked_and_flat_roots() {
        // Smooth: 1/(1+x) − 0.25, root 3.
        let smooth = |x: f64| (1.0 / (1.0 + x) - 0.25, -1.0 / (1.0 + x).powi(2));
        assert!((newton_root(smooth, 0.0, 100.0, 0.0) - 3.0).abs() < 1e-12);
        // A corner where Newton alone would cycle: slope −1 then −100.
        let corner = |x: f64| {
            if x < 1.0 {
                (1.01 - x, -1.0)
            } else {
                (0.01 - 100.0 * (x - 1.0), -100.0)
            }
        };
        assert!((newton_root(corner, 0.0, 10.0, 0.0) - 1.0001).abs() < 1e-12);
        // Flat beyond 3: the left end of the zero set, via the fallback.
        let flat = |x: f64| if x < 3.0 { (3.0 - x, -1.0) } else { (0.0, 0.0) };
        assert!((newton_root(flat, 0.0, 10.0, 0.0) - 3.0).abs() < 1e-12);
        assert_eq!(newton_root(flat, 5.0, 10.0, 5.0), 5.0);
        // From inside the bracket, on either side of the root.
        assert!((newton_root(smooth, 0.0, 100.0, 50.0) - 3.0).abs() < 1e-12);
        assert!((newton_root(smooth, 0.0, 100.0, 1.0) - 3.0).abs() < 1e-12);
    }
}
