//! Upper-neck criteria: Nij (FMVSS 208 S6.6) and peak tension/compression.
//!
//! At each instant the load is in exactly one of four modes (tension or
//! compression × flexion or extension) and
//!
//! Nij = |Fz|/Fzc + |Mocy|/Myc, with Mocy = My − D·Fx
//!
//! the moment about the occipital condyle (D = 0.01778 m for the Hybrid III;
//! Euro NCAP TB021 via pyisomme; Oasys T/HIS "NIJ"). Critical values for the
//! Hybrid III 50th male (FMVSS 208 S6.6): Fzc 6806 N tension, 6160 N
//! compression; Myc 310 N·m flexion, 135 N·m extension. Fx, Fz, My all CFC 600
//! for Nij (S6.6(a)(1)). Signs (SAE J211): Fz > 0 tension, Mocy > 0 flexion.
//! Peak loads (S6.6(c)): tension ≤ 4170 N, compression ≤ 4000 N.

use super::{check_finite, check_same_grid, CriteriaError, PeakAt};
use crate::signal::Signal;

/// Nij intercepts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NijCritical {
    /// Fzc in tension (N).
    pub tension: f64,
    /// Fzc in compression (N).
    pub compression: f64,
    /// Myc in flexion (N·m).
    pub flexion: f64,
    /// Myc in extension (N·m).
    pub extension: f64,
}

/// Hybrid III 50th male intercepts, FMVSS 208 S6.6(b)(1).
pub const HYBRID3_50M: NijCritical = NijCritical {
    tension: 6806.0,
    compression: 6160.0,
    flexion: 310.0,
    extension: 135.0,
};

/// Occipital condyle offset D of the Hybrid III upper-neck load cell (m).
pub const HYBRID3_CONDYLE_OFFSET: f64 = 0.01778;

/// FMVSS 208 S6.6(c) peak upper-neck tension (N).
pub const FMVSS208_NECK_TENSION: f64 = 4170.0;
/// FMVSS 208 S6.6(c) peak upper-neck compression (N).
pub const FMVSS208_NECK_COMPRESSION: f64 = 4000.0;

/// One of the four Nij load modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NijMode {
    /// Fz ≥ 0, Mocy < 0.
    TensionExtension,
    /// Fz ≥ 0, Mocy ≥ 0.
    TensionFlexion,
    /// Fz < 0, Mocy < 0.
    CompressionExtension,
    /// Fz < 0, Mocy ≥ 0.
    CompressionFlexion,
}

/// Nij result: overall maximum, its mode and time, and the maximum of each mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nij {
    /// Maximum Nij over time and modes.
    pub value: f64,
    /// Time of the maximum (s).
    pub time: f64,
    /// Mode of the maximum.
    pub mode: NijMode,
    /// Maxima of NTE, NTF, NCE, NCF (0 when a mode never occurs).
    pub mode_peaks: [f64; 4],
}

/// Nij from upper-neck Fx, Fz (N) and My (N·m) with condyle offset `d` (m).
pub fn nij(
    fx: &Signal,
    fz: &Signal,
    my: &Signal,
    c: NijCritical,
    d: f64,
) -> Result<Nij, CriteriaError> {
    check_inputs(fx, fz, my)?;
    let mut best = Nij {
        value: 0.0,
        time: fz.t0,
        mode: NijMode::TensionFlexion,
        mode_peaks: [0.0; 4],
    };
    for k in 0..fz.len() {
        let (mode, value) = nij_at(fx.values[k], fz.values[k], my.values[k], c, d);
        let slot = &mut best.mode_peaks[mode as usize];
        *slot = slot.max(value);
        if value > best.value {
            (best.value, best.time, best.mode) = (value, fz.time(k), mode);
        }
    }
    Ok(best)
}

/// Nij(t) of each sample (the mode that applies at that instant).
pub fn nij_series(
    fx: &Signal,
    fz: &Signal,
    my: &Signal,
    c: NijCritical,
    d: f64,
) -> Result<Signal, CriteriaError> {
    check_inputs(fx, fz, my)?;
    let values = (0..fz.len())
        .map(|k| nij_at(fx.values[k], fz.values[k], my.values[k], c, d).1)
        .collect();
    Ok(Signal::new(fz.t0, fz.dt, values))
}

/// Fx, Fz and My on one time grid, all finite.
fn check_inputs(fx: &Signal, fz: &Signal, my: &Signal) -> Result<(), CriteriaError> {
    check_same_grid("Nij (Fx, Fz, My)", &[fx, fz, my])?;
    [fx, fz, my].into_iter().try_for_each(check_finite)
}

/// The mode and Nij of one sample: Fz (N), the moment about the occipital
/// condyles My − d·Fx (N·m), each over its critical value for the mode.
fn nij_at(fx: f64, fz: f64, my: f64, c: NijCritical, d: f64) -> (NijMode, f64) {
    let m = my - d * fx;
    let (mode, fc, mc) = match (fz >= 0.0, m >= 0.0) {
        (true, false) => (NijMode::TensionExtension, c.tension, c.extension),
        (true, true) => (NijMode::TensionFlexion, c.tension, c.flexion),
        (false, false) => (NijMode::CompressionExtension, c.compression, c.extension),
        (false, true) => (NijMode::CompressionFlexion, c.compression, c.flexion),
    };
    (mode, fz.abs() / fc + m.abs() / mc)
}

/// Peak upper-neck tension and compression (both positive, N) from Fz.
pub fn neck_axial_peaks(fz: &Signal) -> Result<(PeakAt, PeakAt), CriteriaError> {
    Ok((
        PeakAt::max_of(fz, |f| f.max(0.0))?,
        PeakAt::max_of(fz, |f| (-f).max(0.0))?,
    ))
}
