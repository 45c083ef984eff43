//! Piecewise-linear tables y(x) with their running integral (for energies).

/// A table of points, x strictly increasing, linear in between and extended
/// beyond the ends with the end segments' slopes.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    /// ∫ y dx from x[0] to x[i].
    area: Vec<f64>,
}

impl Curve {
    /// Builds a curve from rows [x, y] (validated by the model layer: at least
    /// two rows, x increasing, all finite).
    pub fn new(rows: &[[f64; 2]]) -> Self {
        let x: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let y: Vec<f64> = rows.iter().map(|r| r[1]).collect();
        let mut area = vec![0.0; x.len()];
        for i in 1..x.len() {
            area[i] = area[i - 1] + 0.5 * (y[i] + y[i - 1]) * (x[i] - x[i - 1]);
        }
        Curve { x, y, area }
    }

    /// The straight line y = k·x.
    pub fn linear(k: f64) -> Self {
        Curve::new(&[[0.0, 0.0], [1.0, k]])
    }

    /// The same curve with every y multiplied by `s`.
    pub fn scaled(&self, s: f64) -> Self {
        self.stretched(1.0, s)
    }

    /// The curve with every x multiplied by `sx` and every y by `sy` (> 0).
    pub fn stretched(&self, sx: f64, sy: f64) -> Self {
        Curve {
            x: self.x.iter().map(|v| v * sx).collect(),
            y: self.y.iter().map(|v| v * sy).collect(),
            area: self.area.iter().map(|v| v * sx * sy).collect(),
        }
    }

    /// Index of the segment holding x (end segments extended).
    #[inline]
    fn segment(&self, x: f64) -> usize {
        let n = self.x.len();
        if n <= 2 || x <= self.x[1] {
            return 0;
        }
        if x >= self.x[n - 2] {
            return n - 2;
        }
        self.x.partition_point(|&xi| xi <= x) - 1
    }

    /// y at x.
    #[inline]
    pub fn eval(&self, x: f64) -> f64 {
        let i = self.segment(x);
        let t = (x - self.x[i]) / (self.x[i + 1] - self.x[i]);
        self.y[i] + t * (self.y[i + 1] - self.y[i])
    }

    /// y and the slope dy/dx at x (one table look-up).
    #[inline]
    pub fn eval_with_slope(&self, x: f64) -> (f64, f64) {
        let i = self.segment(x);
        let slope = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]);
        let t = (x - self.x[i]) / (self.x[i + 1] - self.x[i]);
        (self.y[i] + t * (self.y[i + 1] - self.y[i]), slope)
    }

    /// Slope dy/dx at x.
    pub fn slope(&self, x: f64) -> f64 {
        let i = self.segment(x);
        (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i])
    }

    /// Steepest slope of any segment.
    pub fn max_slope(&self) -> f64 {
        (0..self.x.len() - 1)
            .map(|i| (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]))
            .fold(0.0, f64::max)
    }

    /// ∫ y dx from 0 to x.
    pub fn integral(&self, x: f64) -> f64 {
        self.integral_from_start(x) - self.integral_from_start(0.0)
    }

    fn integral_from_start(&self, x: f64) -> f64 {
        let i = self.segment(x);
        let (x0, y0) = (self.x[i], self.y[i]);
        self.area[i] + 0.5 * (y0 + self.eval(x)) * (x - x0)
    }

    /// The last tabulated x.
    pub fn x_max(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// The table's rows.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x.iter().copied().zip(self.y.iter().copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_extrapolates_and_integrates() {
        let c = Curve::new(&[[-1.0, -2.0], [0.0, 0.0], [1.0, 1.0], [3.0, 5.0]]);
        assert_eq!(c.eval(0.5), 0.5);
        assert_eq!(c.eval(4.0), 7.0); // last slope 2
        assert_eq!(c.eval(-2.0), -4.0); // first slope 2
        assert_eq!(c.eval_with_slope(2.0), (c.eval(2.0), 2.0));
        assert!((c.integral(1.0) - 0.5).abs() < 1e-15);
        assert!((c.integral(3.0) - (0.5 + 6.0)).abs() < 1e-15);
        assert!((c.integral(-1.0) - 1.0).abs() < 1e-15); // ∫0^-1 2x dx = 1
        assert!((c.integral(4.0) - (6.5 + 6.0)).abs() < 1e-12);
    }
}
