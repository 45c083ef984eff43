//! Contact force law (MADYMO style): loading table, unloading path with a
//! hysteresis slope, Hunt–Crossley damping, Coulomb friction with sticking;
//! series combination of two sides and of a padding layer over a structure.
//!
//! Damping follows Hunt & Crossley (1975): F = f(δ)·(1 + α·δ̇), with f the
//! elastic (table) force. It vanishes at first touch, where f(0) = 0, and grows
//! with the deflection, as a real material's does; a viscous c·δ̇ term would be
//! fully present at δ = 0 and give a force step no material produces. For an
//! elastic law the coefficient of restitution depends on α·v₀ alone
//! ([`hunt_crossley_restitution`]).

use crate::curve::Curve;
use nalgebra::Vector3;

/// Slip speed below which friction is scaled down linearly, m/s.
pub const FRICTION_REGULARISATION_SPEED: f64 = 0.01;

/// Default hysteresis slope as a multiple of the steepest loading slope.
const DEFAULT_HYSTERESIS_FACTOR: f64 = 100.0;

/// A compiled force–deflection law for one contact pair.
#[derive(Debug, Clone)]
pub struct ContactLaw {
    pub loading: Curve,
    /// Lower bound of the force while unloading (None: elastic, F = loading).
    pub unloading: Option<Curve>,
    /// Slope of the path from the loading to the unloading curve, N/m.
    pub hysteresis_slope: f64,
    /// Hunt–Crossley factor α against the deflection, s/m (constant for one
    /// side; for two sides in series the average of theirs weighted by each
    /// side's share of the deflection, so that each dissipates its own part).
    pub hunt_crossley: Curve,
    pub friction: f64,
    /// Deflection beyond which the run is declared diverged, m.
    pub max_deflection: f64,
    /// How the surface breaks (laminated glass), if it does.
    pub fracture: Option<Box<Fracture>>,
    /// Deflection up to which every side is within its own table, m:
    /// beyond it the force is extrapolated past the sourced data (the
    /// characteristic has bottomed out); ∞ when no side has a table end.
    pub sourced: f64,
}

/// Fracture of a brittle surface (laminated glass): once a contact's
/// elastic force reaches `force`, the surface is broken within `radius` of
/// that contact point for the rest of the run, and every contact there
/// follows `broken` (the interlayer's characteristic) instead.
#[derive(Debug, Clone)]
pub struct Fracture {
    /// Elastic force at which the surface breaks, N.
    pub force: f64,
    /// Radius of the broken region around the fracture point, m.
    pub radius: f64,
    /// The law of a contact on the broken region.
    pub broken: ContactLaw,
}

/// One side's fracture, before combination.
#[derive(Debug, Clone)]
pub struct SideFracture {
    /// Elastic force at which the side breaks, N.
    pub force: f64,
    /// Radius of the broken region, m.
    pub radius: f64,
    /// The side once broken.
    pub then: Box<Side>,
}

/// One side's characteristic (loading, optional unloading), before combination.
#[derive(Debug, Clone)]
pub struct Side {
    pub loading: Curve,
    pub unloading: Option<Curve>,
    /// Hunt–Crossley factor α against this side's deflection, s/m.
    pub hunt_crossley: Curve,
    pub friction: f64,
    pub max_deflection: f64,
    /// Deflection at which this side bottoms out (padding thickness).
    pub bottom_out: Option<f64>,
    /// Slope from loading to unloading, N/m (None: the default).
    pub hysteresis_slope: Option<f64>,
    /// How this side breaks, if it does.
    pub fracture: Option<SideFracture>,
    /// Deflection of the last point of its loading table, m (∞ for a
    /// linear stiffness and for the rigid side, which have no table end).
    pub table_end: f64,
}

/// What the law remembers of a contact between steps.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct History {
    /// Deflection of the characteristic (the penetration less `offset`), m.
    pub deflection: f64,
    /// Penetration at which the characteristic starts, m: zero for a contact
    /// that began at first touch; for one that appeared already penetrated
    /// (round a surface's edge, onto a feature with no history), the depth
    /// beyond one step's approach, so that it starts unloaded and creates no
    /// energy. It follows the penetration down when that becomes smaller.
    pub offset: f64,
    /// Elastic (table) force at that deflection, N.
    pub force: f64,
    /// Stretch of the tangential stick spring, m (world, in the tangent plane).
    pub stick: Vector3<f64>,
    /// Energy stored in that spring, J.
    pub stick_energy: f64,
    /// Whether the contact is on broken glass (it then follows the law's
    /// [`Fracture::broken`] law).
    pub broken: bool,
}

/// Friction force of one contact and the new state of its stick spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    pub force: Vector3<f64>,
    pub stick: Vector3<f64>,
    pub stick_energy: f64,
}

impl ContactLaw {
    /// The law of a single side.
    pub fn from_side(side: &Side) -> Self {
        if let Some(t) = side.bottom_out {
            // A padding layer alone bottoms onto a rigid structure, whose
            // force no table gives.
            let mut law = Self::series(side, &Side::rigid());
            law.sourced = law.sourced.min(t);
            return law;
        }
        let slope = side.loading.max_slope();
        ContactLaw {
            loading: side.loading.clone(),
            unloading: side.unloading.clone(),
            hysteresis_slope: side
                .hysteresis_slope
                .unwrap_or(DEFAULT_HYSTERESIS_FACTOR * slope),
            hunt_crossley: side.hunt_crossley.clone(),
            friction: side.friction,
            max_deflection: side.max_deflection,
            fracture: side.fracture.as_ref().map(|f| {
                Box::new(Fracture {
                    force: f.force,
                    radius: f.radius,
                    broken: ContactLaw::from_side(&f.then),
                })
            }),
            sourced: side.table_end,
        }
    }

    /// Two sides in series: the same force, deflections add.
    pub fn series(a: &Side, b: &Side) -> Self {
        let loading = series_curve(&a.loading, a.bottom_out, &b.loading, b.bottom_out);
        let unloading = match (&a.unloading, &b.unloading) {
            (None, None) => None,
            (ua, ub) => Some(series_curve(
                ua.as_ref().unwrap_or(&a.loading),
                a.bottom_out,
                ub.as_ref().unwrap_or(&b.loading),
                b.bottom_out,
            )),
        };
        let hunt_crossley = series_damping(a, b, &loading);
        // The same force passes through both sides: the pair leaves the
        // sourced range when the first side leaves its table.
        let end = sourced_force(a).min(sourced_force(b));
        let sourced = match end.is_finite() {
            true => inverse(&loading, None, end).1,
            false => f64::INFINITY,
        };
        let default_slope = DEFAULT_HYSTERESIS_FACTOR * loading.max_slope();
        let hysteresis_slope = match (a.hysteresis_slope, b.hysteresis_slope) {
            (Some(x), Some(y)) => x * y / (x + y),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => default_slope,
        };
        ContactLaw {
            loading,
            unloading,
            hysteresis_slope,
            hunt_crossley,
            friction: a.friction.max(b.friction),
            max_deflection: a.max_deflection.min(a.bottom_out.unwrap_or(f64::INFINITY))
                + b.max_deflection.min(b.bottom_out.unwrap_or(f64::INFINITY)),
            fracture: series_fracture(a, b),
            sourced,
        }
    }

    /// The law a contact follows: the broken one once it is on broken glass.
    #[inline]
    pub fn current(&self, broken: bool) -> &ContactLaw {
        match (&self.fracture, broken) {
            (Some(f), true) => &f.broken,
            _ => self,
        }
    }

    /// The force at the end of the sourced range ([`Self::sourced`]), N (∞ without an end).
    pub fn sourced_force(&self) -> f64 {
        match self.sourced.is_finite() {
            true => self.loading.eval(self.sourced),
            false => f64::INFINITY,
        }
    }

    /// Deepest penetration either state (intact or broken) allows, m.
    pub fn depth_limit(&self) -> f64 {
        self.fracture.as_ref().map_or(self.max_deflection, |f| {
            self.max_deflection.max(f.broken.max_deflection)
        })
    }

    /// Sets an unlimited `max_deflection` (a linear characteristic) of
    /// either state to `reach`.
    pub fn limit_depth(&mut self, reach: f64) {
        if !self.max_deflection.is_finite() {
            self.max_deflection = reach;
        }
        if let Some(f) = &mut self.fracture {
            f.broken.limit_depth(reach);
        }
    }

    /// The history of a contact loaded along the loading curve to `deflection`.
    pub fn on_loading_curve(&self, deflection: f64) -> History {
        History {
            deflection,
            force: self.loading.eval(deflection).max(0.0),
            ..History::default()
        }
    }

    /// The history of a contact that appears during the run at `depth`,
    /// closing at `rate`: penetration beyond one step's approach
    /// (`rate`·`dt`) did not come from loading this contact, so the
    /// characteristic starts there (`offset`) and the contact starts unloaded.
    pub fn appearing(depth: f64, rate: f64, dt: f64) -> History {
        History {
            offset: (depth - rate.max(0.0) * dt).max(0.0),
            ..History::default()
        }
    }

    /// Elastic (table) force at `deflection` (> 0) after the history `h`, N.
    #[inline]
    pub fn elastic(&self, deflection: f64, h: &History) -> f64 {
        let upper = self.loading.eval(deflection).max(0.0);
        match &self.unloading {
            None => upper,
            Some(u) => {
                let lower = u.eval(deflection).clamp(0.0, upper);
                (h.force + self.hysteresis_slope * (deflection - h.deflection)).clamp(lower, upper)
            }
        }
    }

    /// [`Self::elastic`] and its derivative with respect to the deflection
    /// (the slope of whichever branch — loading, unloading or the
    /// hysteresis path — gives the force; 0 where the force is clamped at 0).
    #[inline]
    pub fn elastic_with_slope(&self, deflection: f64, h: &History) -> (f64, f64) {
        let (loading, loading_slope) = self.loading.eval_with_slope(deflection);
        if loading <= 0.0 {
            return (0.0, 0.0);
        }
        let Some(u) = &self.unloading else {
            return (loading, loading_slope);
        };
        let (unloading, unloading_slope) = u.eval_with_slope(deflection);
        let lower = unloading.clamp(0.0, loading);
        let path = h.force + self.hysteresis_slope * (deflection - h.deflection);
        if path >= loading {
            (loading, loading_slope)
        } else if path > lower {
            (path, self.hysteresis_slope)
        } else if unloading > 0.0 && unloading < loading {
            (lower, unloading_slope)
        } else {
            (lower, if unloading > 0.0 { loading_slope } else { 0.0 })
        }
    }

    /// Energy the contact would give back if unloaded now, J.
    pub fn stored_energy(&self, deflection: f64, force: f64) -> f64 {
        match &self.unloading {
            None => self.loading.integral(deflection),
            Some(u) => {
                let lower = u.eval(deflection).max(0.0);
                u.integral(deflection) + (force - lower).powi(2) / (2.0 * self.hysteresis_slope)
            }
        }
    }

    /// Normal force magnitude from the elastic force at `deflection` and the
    /// deflection rate: f·(1 + α·δ̇), never pulling.
    #[inline]
    pub fn normal_force(&self, elastic: f64, deflection: f64, rate: f64) -> f64 {
        (elastic * (1.0 + self.hunt_crossley.eval(deflection) * rate)).max(0.0)
    }

    /// Coulomb friction with sticking (an elastic–plastic, "bristle" model):
    /// the contact carries a tangential spring of `stiffness` (the caller
    /// passes the secant normal stiffness F/δ) stretched by the slip, in
    /// parallel with a damper of
    /// μ·F_n / [`FRICTION_REGULARISATION_SPEED`]; their force is capped at
    /// μ·F_n, and while capped (sliding) the spring follows so that it holds
    /// exactly the sliding force. A tangential load below μ·F_n is therefore
    /// held with a spring stretch below μ·δ, without creep.
    #[inline]
    pub fn friction(
        &self,
        normal: f64,
        stiffness: f64,
        slip: &Vector3<f64>,
        n: &Vector3<f64>,
        previous: &Vector3<f64>,
        dt: f64,
    ) -> Friction {
        let cap = self.friction * normal;
        if cap <= 0.0 || stiffness <= 0.0 {
            return Friction {
                force: Vector3::zeros(),
                stick: Vector3::zeros(),
                stick_energy: 0.0,
            };
        }
        let k = stiffness;
        let c = cap / FRICTION_REGULARISATION_SPEED;
        let mut stick = previous - n * n.dot(previous) + slip * dt;
        let mut force = -stick * k - slip * c;
        let size = force.norm();
        if size > cap {
            force *= cap / size;
            stick = -force / k;
        }
        Friction {
            force,
            stick,
            stick_energy: 0.5 * k * stick.norm_squared(),
        }
    }
}

impl Side {
    /// A compiled law used as one side of a further series combination.
    pub fn from_law(law: &ContactLaw) -> Self {
        Side {
            loading: law.loading.clone(),
            unloading: law.unloading.clone(),
            hunt_crossley: law.hunt_crossley.clone(),
            friction: law.friction,
            max_deflection: law.max_deflection,
            bottom_out: None,
            hysteresis_slope: Some(law.hysteresis_slope),
            fracture: law.fracture.as_ref().map(|f| SideFracture {
                force: f.force,
                radius: f.radius,
                then: Box::new(Side::from_law(&f.broken)),
            }),
            table_end: law.sourced,
        }
    }

    /// A side that does not deform.
    pub fn rigid() -> Self {
        Side {
            loading: Curve::new(&[[0.0, 0.0], [1e-12, 0.0], [1.0, 1e18]]),
            unloading: None,
            hunt_crossley: constant(0.0),
            friction: 0.0,
            max_deflection: 0.0,
            bottom_out: None,
            hysteresis_slope: None,
            fracture: None,
            table_end: f64::INFINITY,
        }
    }
}

/// Force at which `side` leaves its table, N: ∞ without a table end, and
/// for a padding that bottoms out (its thickness) before its table ends —
/// beyond, it is crushed solid and the structure behind carries the force.
fn sourced_force(side: &Side) -> f64 {
    if !side.table_end.is_finite() || side.bottom_out.is_some_and(|t| t <= side.table_end) {
        return f64::INFINITY;
    }
    side.loading.eval(side.table_end)
}

/// Fracture of two sides in series: the same force passes through both, so
/// the pair breaks when either side's fracture force is reached (the lower
/// one), and the broken law is the series of both sides' broken states.
fn series_fracture(a: &Side, b: &Side) -> Option<Box<Fracture>> {
    let (fa, fb) = (a.fracture.as_ref(), b.fracture.as_ref());
    let (force, radius) = match (fa, fb) {
        (None, None) => return None,
        (Some(f), None) | (None, Some(f)) => (f.force, f.radius),
        (Some(x), Some(y)) if x.force <= y.force => (x.force, x.radius),
        (Some(_), Some(y)) => (y.force, y.radius),
    };
    let broken_a = fa.map_or(a, |f| &f.then);
    let broken_b = fb.map_or(b, |f| &f.then);
    Some(Box::new(Fracture {
        force,
        radius,
        broken: ContactLaw::series(broken_a, broken_b),
    }))
}

/// Deflection at which `loading` first reaches `force` (None: never).
pub fn deflection_at(loading: &Curve, force: f64) -> Option<f64> {
    let d = inverse(loading, None, force).0;
    d.is_finite().then_some(d)
}

/// A constant Hunt–Crossley factor α (s/m) as a curve.
pub fn constant(alpha: f64) -> Curve {
    Curve::new(&[[0.0, alpha], [1.0, alpha]])
}

/// α of two sides in series, against the combined deflection: each side
/// dissipates α_i·F·δ̇_i, and the two deflect in proportion to their
/// compliances, so α = (α_a·δ_a + α_b·δ_b)/(δ_a + δ_b) at the same force.
fn series_damping(a: &Side, b: &Side, combined: &Curve) -> Curve {
    if a.hunt_crossley == b.hunt_crossley {
        return a.hunt_crossley.clone();
    }
    let (alpha_a, alpha_b) = (&a.hunt_crossley, &b.hunt_crossley);
    let mut rows: Vec<[f64; 2]> = Vec::new();
    for (d, f) in combined.points().filter(|p| p.0 > 0.0) {
        let da = inverse(&a.loading, a.bottom_out, f).0;
        let db = inverse(&b.loading, b.bottom_out, f).0;
        let sum = da + db;
        let alpha = if sum > 0.0 && sum.is_finite() {
            (alpha_a.eval(da) * da + alpha_b.eval(db) * db) / sum
        } else {
            alpha_a.eval(0.0).max(alpha_b.eval(0.0))
        };
        rows.push([d, alpha]);
    }
    match rows.as_slice() {
        [] => constant(alpha_a.eval(0.0).max(alpha_b.eval(0.0))),
        [only] => constant(only[1]),
        _ => {
            // Constant beyond the ends, not extrapolated.
            let (first, last) = (rows[0], rows[rows.len() - 1]);
            rows.insert(0, [first[0] - 1.0, first[1]]);
            rows.insert(1, [first[0] - 0.5, first[1]]);
            rows.push([last[0] + 0.5, last[1]]);
            rows.push([last[0] + 1.0, last[1]]);
            Curve::new(&rows)
        }
    }
}

/// Coefficient of restitution of a Hunt–Crossley contact with an elastic
/// (non-hysteretic) characteristic struck at `speed`: the rebound speed
/// v₁ solves α·v₀ − ln(1 + α·v₀) = −α·v₁ − ln(1 − α·v₁), whatever the
/// characteristic and the mass (from m·v·dv = −f(δ)(1 + α·v)·dδ integrated
/// from first touch to separation). Returns v₁ / v₀.
pub fn hunt_crossley_restitution(alpha: f64, speed: f64) -> f64 {
    let x = alpha * speed;
    if x <= 0.0 {
        return 1.0;
    }
    let target = x - x.ln_1p();
    // g(y) = −y − ln(1 − y) rises from 0 at y = 0 to ∞ at y = 1.
    let g = |y: f64| -y - (-y).ln_1p();
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi) / x
}

/// Deflection of curve `c` at force `f`: the range of x with c(x) = f (a
/// plateau gives a range), capped at `cap`.
fn inverse(c: &Curve, cap: Option<f64>, f: f64) -> (f64, f64) {
    let pts: Vec<(f64, f64)> = c.points().collect();
    let cap = cap.unwrap_or(f64::INFINITY);
    let mut lo = None;
    let mut hi = None;
    for w in pts.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if y1 > y0 && f >= y0 && f <= y1 {
            let x = x0 + (f - y0) / (y1 - y0) * (x1 - x0);
            lo.get_or_insert(x);
            hi = Some(x);
        } else if y1 == y0 && f == y0 {
            lo.get_or_insert(x0);
            hi = Some(x1);
        }
    }
    let (xl, yl) = pts[pts.len() - 1];
    let end_slope = c.slope(xl);
    let beyond = || {
        if end_slope > 0.0 {
            xl + (f - yl) / end_slope
        } else {
            f64::INFINITY
        }
    };
    let lo = lo.unwrap_or_else(beyond);
    let hi = hi.unwrap_or(lo);
    (lo.min(cap), hi.min(cap))
}

/// Series combination of two force–deflection curves (optionally bottoming
/// out at a cap): δ(F) = δa(F) + δb(F), tabulated at every breakpoint force.
fn series_curve(a: &Curve, cap_a: Option<f64>, b: &Curve, cap_b: Option<f64>) -> Curve {
    let mut forces: Vec<f64> = a
        .points()
        .chain(b.points())
        .map(|p| p.1)
        .filter(|f| *f >= 0.0)
        .collect();
    for (c, cap) in [(a, cap_a), (b, cap_b)] {
        if let Some(t) = cap {
            forces.push(c.eval(t));
        }
    }
    forces.sort_by(f64::total_cmp);
    forces.dedup();
    let f_end = forces.last().copied().unwrap_or(0.0);
    // One more point past the tables so extrapolation keeps the series end slope.
    forces.push(2.0 * f_end.max(1.0));
    let mut rows: Vec<[f64; 2]> = Vec::with_capacity(2 * forces.len());
    for f in forces {
        let (al, ah) = inverse(a, cap_a, f);
        let (bl, bh) = inverse(b, cap_b, f);
        for d in [al + bl, ah + bh] {
            match rows.last() {
                Some(last) if d <= last[0] => {}
                _ if d.is_finite() => rows.push([d, f]),
                _ => {}
            }
        }
    }
    if rows.first().is_none_or(|r| r[0] > 0.0) {
        rows.insert(0, [0.0, 0.0]);
    }
    Curve::new(&rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn side(k: f64) -> Side {
        Side {
            loading: Curve::linear(k),
            unloading: None,
            hunt_crossley: constant(0.0),
            friction: 0.0,
            max_deflection: f64::INFINITY,
            bottom_out: None,
            hysteresis_slope: None,
            fracture: None,
            table_end: f64::INFINITY,
        }
    }

    /// Two linear springs in series: k = k1·k2/(k1 + k2).
    #[test]
    fn series_of_linear_springs() {
        let law = ContactLaw::series(&side(1e5), &side(3e5));
        let k = 1e5 * 3e5 / 4e5;
        for d in [0.001, 0.01, 0.5, 3.0] {
            let f = law.loading.eval(d);
            assert!((f - k * d).abs() < 1e-9 * k * d, "{d}: {f}");
        }
    }

    /// A padding of thickness t over a stiff structure: soft until t is
    /// crushed, then the structure's stiffness.
    #[test]
    fn padding_bottoms_out_onto_structure() {
        let mut pad = side(1e4);
        pad.bottom_out = Some(0.02);
        let law = ContactLaw::series(&pad, &side(1e7));
        let f_at_t = 1e4 * 0.02;
        let d_at_t = 0.02 + f_at_t / 1e7;
        assert!((law.loading.eval(0.01) - 1e4 * 0.01 / (1.0 + 1e4 / 1e7)).abs() < 1e-6 * 100.0);
        let f = law.loading.eval(d_at_t + 0.001);
        assert!((f - (f_at_t + 1e7 * 0.001)).abs() < 1e-6 * f, "{f}");
    }

    /// With unloading at a fraction r of loading, force follows loading up,
    /// drops with the hysteresis slope and then follows r·loading down.
    #[test]
    fn hysteresis_path() {
        let mut s = side(1e5);
        s.unloading = Some(Curve::linear(0.3e5));
        let law = ContactLaw::from_side(&s);
        let mut h = History::default();
        for d in [0.001, 0.002, 0.003] {
            let f = law.elastic(d, &h);
            assert!((f - 1e5 * d).abs() < 1e-9);
            h = History {
                deflection: d,
                force: f,
                ..History::default()
            };
        }
        let f = law.elastic(0.0029, &h);
        assert!((f - 0.3e5 * 0.0029).abs() < 1e-9, "{f}");
    }

    /// Small α·v₀: e ≈ 1 − (2/3)·α·v₀ (Hunt & Crossley's own result for the
    /// Hertz contact, here independent of the characteristic); none: e = 1.
    #[test]
    fn hunt_crossley_restitution_limits() {
        assert_eq!(hunt_crossley_restitution(0.0, 5.0), 1.0);
        let x = 1e-3;
        let e = hunt_crossley_restitution(x, 1.0);
        assert!((1.0 - e - 2.0 / 3.0 * x).abs() < x * x, "{e}"); // next term O(x²)
                                                                 // Large α·v₀: the rebound speed tends to 1/α (e·x → 1).
        let e = hunt_crossley_restitution(100.0, 1.0);
        assert!(e * 100.0 > 0.99 && e * 100.0 <= 1.0, "{e}");
    }

    /// Series damping weights each side's α by its share of the deflection.
    #[test]
    fn series_damping_is_deflection_weighted() {
        let mut a = side(1e5);
        a.hunt_crossley = constant(0.4);
        let b = side(3e5); // α = 0
        let law = ContactLaw::series(&a, &b);
        // Deflections share 3:1 (compliance), so α = 0.4 · 3/4.
        let alpha = law.hunt_crossley.eval(0.01);
        assert!((alpha - 0.3).abs() < 1e-9, "{alpha}");
    }

    /// A skin in series with glass that breaks: the pair breaks at the
    /// glass's fracture force, and the broken law is the skin in series with
    /// the interlayer (k_skin·k_pvb/(k_skin + k_pvb)).
    #[test]
    fn series_with_a_fracturing_side_breaks_into_the_series_of_the_broken_side() {
        let skin = side(3e6);
        let mut glass = side(1e6);
        glass.fracture = Some(SideFracture {
            force: 6500.0,
            radius: 0.2,
            then: Box::new(side(2e5)),
        });
        let law = ContactLaw::series(&skin, &glass);
        let f = law.fracture.as_ref().expect("fracture carried");
        assert_eq!((f.force, f.radius), (6500.0, 0.2));
        let k = 3e6 * 2e5 / 3.2e6;
        assert!((f.broken.loading.eval(0.01) - k * 0.01).abs() < 1e-6 * k);
        assert!(f.broken.fracture.is_none());
        assert!(std::ptr::eq(law.current(false), &law));
        assert!(std::ptr::eq(law.current(true), &f.broken));
        // A padding over it (Side::from_law) keeps the fracture.
        assert!(Side::from_law(&law).fracture.is_some());
    }

    /// The slope is that of the branch giving the force: loading above the
    /// history, the hysteresis path just below it, unloading further down,
    /// zero in compression; the force is `elastic`'s to the bit.
    #[test]
    fn elastic_slope_follows_the_branch() {
        let mut s = side(1e5);
        s.unloading = Some(Curve::linear(0.3e5));
        let law = ContactLaw::from_side(&s);
        let h = History {
            deflection: 0.003,
            force: 300.0,
            ..History::default()
        };
        let k = law.hysteresis_slope;
        let just_below = 0.003 - 0.1 * (300.0 - 90.0) / k;
        for (d, slope) in [(0.004, 1e5), (just_below, k), (0.001, 0.3e5), (-0.001, 0.0)] {
            let (f, df) = law.elastic_with_slope(d, &h);
            assert_eq!(f, law.elastic(d, &h), "{d}");
            assert!((df - slope).abs() < 1e-9 * slope.max(1.0), "{d}: {df}");
        }
    }
}
