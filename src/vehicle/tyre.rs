//! Tyre forces: Magic Formula 5.2 pure lateral force with load-dependent
//! (degressive) cornering stiffness (Pacejka 2012, ch. 4), combined slip by
//! the friction ellipse with the drive force taking priority, and rolling
//! resistance.

/// Magic Formula 5.2 lateral coefficients (no camber, no shifts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MagicFormula {
    /// Nominal load Fz0, N.
    pub fz0: f64,
    /// Shape factor C.
    pub pcy1: f64,
    /// Peak friction at Fz0 and its load dependence.
    pub pdy1: f64,
    pub pdy2: f64,
    /// Curvature E at Fz0 and its load dependence (E is capped at 1).
    pub pey1: f64,
    pub pey2: f64,
    /// Cornering stiffness Ky = PKY1·Fz0·sin(2·atan(Fz/(PKY2·Fz0))).
    pub pky1: f64,
    pub pky2: f64,
}

impl MagicFormula {
    /// Cornering stiffness dFy/dα at α = 0, N/rad (before any scale):
    /// PKY1·Fz0·sin(2·atan(x)) with x = Fz/(PKY2·Fz0), evaluated as the
    /// identical 2x/(1 + x²).
    pub fn cornering_stiffness(&self, fz: f64) -> f64 {
        let x = fz / (self.pky2 * self.fz0);
        self.pky1 * self.fz0 * 2.0 * x / (1.0 + x * x)
    }

    /// Pure lateral force, N, at slip angle `alpha` (rad) and load `fz` (N),
    /// with the cornering stiffness multiplied by `scale`. Zero without load.
    pub fn lateral_force(&self, alpha: f64, fz: f64, scale: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        let dfz = (fz - self.fz0) / self.fz0;
        let d = (self.pdy1 + self.pdy2 * dfz) * fz;
        let c = self.pcy1;
        let b = scale * self.cornering_stiffness(fz) / (c * d);
        let e = (self.pey1 + self.pey2 * dfz).min(1.0);
        let ba = b * alpha;
        d * (c * (ba - e * (ba - ba.atan())).atan()).sin()
    }
}

/// The lateral force left beside a longitudinal force `fx` on a tyre with
/// load `fz` and longitudinal friction `mu_x` (friction ellipse, the drive
/// force first): `fy0·√(1 − (fx/(μx·Fz))²)`.
pub fn combined_lateral(fy0: f64, fx: f64, mu_x: f64, fz: f64) -> f64 {
    if fz <= 0.0 {
        return 0.0;
    }
    let u = (fx / (mu_x * fz)).clamp(-1.0, 1.0);
    fy0 * (1.0 - u * u).sqrt()
}

/// A force opposing the rolling direction, N, along the wheel heading:
/// −f·Fz·tanh(vx/ε) (rolling resistance; a brake with f its share of the load).
pub fn rolling_resistance(coefficient: f64, fz: f64, vx: f64, smoothing: f64) -> f64 {
    -coefficient * fz.max(0.0) * (vx / smoothing).tanh()
}

/// The curvature PEY1 that puts the force peak of `mf` at slip `alpha_peak`
/// (rad) at the nominal load: C·atan(Bα − E(Bα − atan Bα)) = π/2 there.
pub fn pey1_for_peak(mf: &MagicFormula, alpha_peak: f64) -> f64 {
    let b = mf.cornering_stiffness(mf.fz0) / (mf.pcy1 * mf.pdy1 * mf.fz0);
    let ba = b * alpha_peak;
    (ba - (std::f64::consts::PI / (2.0 * mf.pcy1)).tan()) / (ba - ba.atan())
}
