//! SAE J211-1 (Appendix C) / ISO 6487 channel-frequency-class filters.
//!
//! The phaseless "4-pole" CFC filter is a 2-pole Butterworth low-pass section
//! run once forward and once backward over the record (SAE J211-1 Appendix C;
//! FMVSS 208 S4.13 requires a phaseless filter and names this one). With
//! sample interval T:
//!
//! * ω_d = 2π · CFC · k, with k = 2.0775 (SAE J211-1) or 1.25·5/3 = 2.0833 (ISO 6487)
//! * ω_a = tan(ω_d·T/2) (bilinear pre-warping)
//! * D = 1 + √2·ω_a + ω_a²; a0 = ω_a²/D, a1 = 2·a0, a2 = a0,
//!   b1 = −2(ω_a² − 1)/D, b2 = (−1 + √2·ω_a − ω_a²)/D
//! * Y[n] = a0·X[n] + a1·X[n−1] + a2·X[n−2] + b1·Y[n−1] + b2·Y[n−2]
//!
//! (SAE J211-1 Appendix C). The constant k puts the −3 dB point of
//! the squared response at ≈ CFC/0.6 (F_N).
//!
//! **Start and end handling** (§2.3): J211-1 leaves start-up to the user and
//! recommends at least 10 ms of padding. We pad both ends by odd (point)
//! reflection, x[−k] = 2·x[0] − x[k] and x[N−1+k] = 2·x[N−1] − x[N−1−k], over
//! `padding` seconds (default 10 ms, at most N − 1 samples), and start each
//! pass in the steady state of its first input value (past inputs and outputs
//! equal to it). A constant record therefore stays exactly constant to its ends,
//! and a linear trend passes without an edge transient.

use super::{Signal, SignalError};

/// A standard channel frequency class (SAE J211-1 Table 1 / ISO 6487).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cfc {
    /// CFC 1000: head acceleration, neck forces.
    C1000,
    /// CFC 600: femur, tibia, neck moments, Nij channels.
    C600,
    /// CFC 180: thoracic spine acceleration, chest deflection.
    C180,
    /// CFC 60: vehicle structure, sled, belt loads.
    C60,
}

impl Cfc {
    /// The class number, which is also F_H, the end of the flat band (Hz).
    pub fn hz(self) -> f64 {
        match self {
            Cfc::C1000 => 1000.0,
            Cfc::C600 => 600.0,
            Cfc::C180 => 180.0,
            Cfc::C60 => 60.0,
        }
    }

    /// F_N, the frequency where the corridor's −3 dB region lies (Hz) [R J211].
    pub fn f_n(self) -> f64 {
        match self {
            Cfc::C1000 => 1650.0,
            Cfc::C600 => 1000.0,
            Cfc::C180 => 300.0,
            Cfc::C60 => 100.0,
        }
    }
}

/// Design constant k of ω_d = 2π·CFC·k.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DesignConstant {
    /// SAE J211-1 Appendix C: 2.0775 (default).
    #[default]
    Sae,
    /// ISO 6487: 1.25 · 5/3 = 2.08333….
    Iso,
}

impl DesignConstant {
    /// Numerical value of k.
    pub fn value(self) -> f64 {
        match self {
            DesignConstant::Sae => 2.0775,
            DesignConstant::Iso => 1.25 * 5.0 / 3.0,
        }
    }
}

/// Coefficients of the 2-pole section in J211's sign convention (b terms added).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    /// Feed-forward coefficients a0, a1, a2.
    pub a: [f64; 3],
    /// Feedback coefficients b1, b2.
    pub b: [f64; 2],
}

/// A configured CFC filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CfcFilter {
    /// Channel frequency class.
    pub cfc: Cfc,
    /// Design constant (SAE or ISO).
    pub constant: DesignConstant,
    /// Odd-reflection padding at each end (s); J211-1 recommends ≥ 10 ms.
    pub padding: f64,
}

impl CfcFilter {
    /// The J211-1 filter of class `cfc` with the SAE constant and 10 ms padding.
    pub fn new(cfc: Cfc) -> Self {
        Self {
            cfc,
            constant: DesignConstant::Sae,
            padding: 0.010,
        }
    }

    /// Appendix C coefficients for sample interval `dt` (s). Fails when the
    /// sampling rate is too low for the bilinear design (ω_d·T/2 ≥ π/2).
    pub fn coefficients(&self, dt: f64) -> Result<Coefficients, SignalError> {
        let wd = 2.0 * std::f64::consts::PI * self.cfc.hz() * self.constant.value();
        if !(dt.is_finite() && dt > 0.0 && wd * dt / 2.0 < std::f64::consts::FRAC_PI_2) {
            return Err(SignalError::Parameter {
                name: "sample interval",
                value: dt,
                message: "must be > 0 and the sampling rate above 2·k·CFC (use ≥ 10·CFC)",
            });
        }
        let wa = (wd * dt / 2.0).tan();
        let s2 = std::f64::consts::SQRT_2;
        let d = 1.0 + s2 * wa + wa * wa;
        let a0 = wa * wa / d;
        Ok(Coefficients {
            a: [a0, 2.0 * a0, a0],
            b: [-2.0 * (wa * wa - 1.0) / d, (-1.0 + s2 * wa - wa * wa) / d],
        })
    }

    /// Filters `signal` forward and backward with padding (see module docs).
    pub fn apply(&self, signal: &Signal) -> Result<Signal, SignalError> {
        let c = self.coefficients(signal.dt)?;
        let x = &signal.values;
        let n = x.len();
        if n < 2 {
            return Err(SignalError::TooShort {
                what: "CFC filtering",
                samples: n,
                needed: 2,
            });
        }
        if !(self.padding.is_finite() && self.padding >= 0.0) {
            return Err(SignalError::Parameter {
                name: "padding",
                value: self.padding,
                message: "must be a finite number of seconds ≥ 0",
            });
        }
        let pad = ((self.padding / signal.dt - 1e-9).ceil() as usize).min(n - 1);
        let mut padded = Vec::with_capacity(n + 2 * pad);
        padded.extend((1..=pad).rev().map(|k| 2.0 * x[0] - x[k]));
        padded.extend_from_slice(x);
        padded.extend((1..=pad).map(|k| 2.0 * x[n - 1] - x[n - 1 - k]));
        run_section(&c, &mut padded);
        padded.reverse();
        run_section(&c, &mut padded);
        padded.reverse();
        Ok(Signal::new(
            signal.t0,
            signal.dt,
            padded[pad..pad + n].to_vec(),
        ))
    }
}

/// Runs the recursion in place, starting in the steady state of the first value.
fn run_section(c: &Coefficients, x: &mut [f64]) {
    let Some(&first) = x.first() else { return };
    let (mut x1, mut x2, mut y1, mut y2) = (first, first, first, first);
    for v in x.iter_mut() {
        let x0 = *v;
        let y0 = c.a[0] * x0 + c.a[1] * x1 + c.a[2] * x2 + c.b[0] * y1 + c.b[1] * y2;
        (x2, x1, y2, y1) = (x1, x0, y1, y0);
        *v = y0;
    }
}
