//! Tibia Index and tibia compression (SAE J1727; Oasys T/HIS "Tibia Index";
//! UN R94; SAE J1727):
//!
//! TI(t) = |M_R(t)/(M_R)c| + |F_Z(t)/(F_Z)c|, M_R = √(Mx² + My²),
//!
//! evaluated **per sample** (forces and moments of one load cell at the same
//! instant, CFC 600) and maximised over time, separately for the upper and
//! lower load cell. Adding max |M_R| and max |F_Z| taken at different instants
//! (as one open-source tool effectively does) over-estimates TI.
//! Option: compression only (TI = 0 while Fz ≥ 0), as pyisomme and crashmetrics
//! implement the Euro NCAP data-processing rule [X]; T/HIS uses all samples.

use super::{check_finite, check_same_grid, CriteriaError, PeakAt};
use crate::signal::Signal;

/// Critical moment (N·m) and force (N) of the Tibia Index.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TibiaCritical {
    /// (M_R)c, N·m.
    pub moment: f64,
    /// (F_Z)c, N.
    pub force: f64,
}

/// Hybrid III 50th male: 225 N·m, 35.9 kN [V T/HIS, Websat].
pub const HYBRID3_50M: TibiaCritical = TibiaCritical {
    moment: 225.0,
    force: 35_900.0,
};

/// Maximum over time of the per-sample Tibia Index of one load cell.
pub fn tibia_index(
    mx: &Signal,
    my: &Signal,
    fz: &Signal,
    critical: TibiaCritical,
    compression_only: bool,
) -> Result<PeakAt, CriteriaError> {
    PeakAt::max(&tibia_index_series(mx, my, fz, critical, compression_only)?)
}

/// The per-sample Tibia Index of one load cell, TI(t).
pub fn tibia_index_series(
    mx: &Signal,
    my: &Signal,
    fz: &Signal,
    critical: TibiaCritical,
    compression_only: bool,
) -> Result<Signal, CriteriaError> {
    check_same_grid("tibia index (Mx, My, Fz)", &[mx, my, fz])?;
    for s in [mx, my, fz] {
        check_finite(s)?;
    }
    let ti = (0..fz.len())
        .map(|k| {
            let (f, m) = (fz.values[k], mx.values[k].hypot(my.values[k]));
            if compression_only && f >= 0.0 {
                0.0
            } else {
                (m / critical.moment).abs() + (f / critical.force).abs()
            }
        })
        .collect();
    Ok(Signal::new(fz.t0, fz.dt, ti))
}

/// Peak tibia compression (N, positive) from axial force `fz` (compression negative).
pub fn tibia_compression(fz: &Signal) -> Result<PeakAt, CriteriaError> {
    PeakAt::max_of(fz, |f| (-f).max(0.0))
}
