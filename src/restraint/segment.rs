//! One webbing segment: its unstretched length (the webbing it holds), its
//! current length and the characteristic evaluated on the strain.

use crate::contact::characteristic::{ContactLaw, History};
use nalgebra::Vector3;

/// A segment between two consecutive belt points.
#[derive(Debug, Clone, Copy, Default)]
pub struct Segment {
    /// Webbing in the segment (unstretched length), m.
    pub rest: f64,
    /// Distance between its points this step, m.
    pub length: f64,
    /// Unit vector from its first point to its second.
    pub dir: Vector3<f64>,
    /// Strain (length / rest − 1) and elastic force of the current rest length.
    pub strain: f64,
    pub force: f64,
    /// Energy stored in the webbing, J (rest × energy per unit length).
    pub energy: f64,
    /// Change of the elastic force this step from the motion of the points
    /// alone (webbing as at the previous step), N.
    pub stretched_by: f64,
    /// Strain and elastic force at the end of the previous step.
    pub history: History,
    /// Length at the previous step, m.
    pub last_length: f64,
    /// Damping part of the tension applied since the previous step, N.
    pub damping: f64,
    /// Tension applied to the points this step (elastic + damping, ≥ 0), N.
    pub tension: f64,
}

impl Segment {
    /// Elastic tension if the segment held `rest` of webbing at the current
    /// length (compression carries no force).
    #[inline]
    pub fn tension_at(&self, law: &ContactLaw, rest: f64) -> f64 {
        law.elastic(self.length / rest - 1.0, &self.history)
    }

    /// [`Self::tension_at`] and its derivative with respect to `rest`, N/m
    /// (≤ 0: more webbing, less tension).
    #[inline]
    pub fn tension_and_slope_at(&self, law: &ContactLaw, rest: f64) -> (f64, f64) {
        let stretch = self.length / rest;
        let (t, dt) = law.elastic_with_slope(stretch - 1.0, &self.history);
        (t, -dt * stretch / rest)
    }

    /// Sets the webbing in the segment and evaluates strain, force and energy.
    #[inline]
    pub fn set_rest(&mut self, law: &ContactLaw, rest: f64) {
        self.rest = rest;
        self.strain = self.length / rest - 1.0;
        self.force = law.elastic(self.strain, &self.history);
        self.energy = if self.strain > 0.0 {
            rest * law.stored_energy(self.strain, self.force)
        } else {
            0.0
        };
    }
}
