//! Chest deflection and the Viscous Criterion (FMVSS 208 S6.4; Euro NCAP AOP).
//!
//! * Peak sternum-to-spine deflection, CFC 180. FMVSS 208: ≤ 63 mm (S6.4(b))
//!   or 76 mm (S6.4(a)).
//! * VC(t) = SF·(D(t)/b)·dD/dt, maximised over time; Hybrid III 50th SF = 1.3,
//!   b = 0.229 m [X pyisomme]; dD/dt by the 4-point central difference
//!   [8(D(t+δ) − D(t−δ)) − (D(t+2δ) − D(t−2δ))]/(12δ) (UN R94 Annex [R],
//!   dynasaur [X]), which is exact for polynomials up to degree 4. VC is not
//!   defined at the first and last two samples.

use super::{check_finite, too_short, CriteriaError, PeakAt};
use crate::signal::Signal;

/// Hybrid III 50th VC scale factor SF.
pub const HYBRID3_50M_VC_SCALE: f64 = 1.3;
/// Hybrid III 50th VC deformation constant b (m).
pub const HYBRID3_50M_VC_DEPTH: f64 = 0.229;
/// FMVSS 208 S6.4(b) chest deflection limit (mm).
pub const FMVSS208_DEFLECTION_MM: f64 = 63.0;

/// Peak compressive deflection of `d` (compression positive, any length unit).
pub fn chest_deflection(d: &Signal) -> Result<PeakAt, CriteriaError> {
    PeakAt::max(d)
}

/// Maximum VC (m/s) of deflection `d` (m, compression positive).
pub fn viscous_criterion(d: &Signal, scale: f64, depth: f64) -> Result<PeakAt, CriteriaError> {
    check_finite(d)?;
    if d.len() < 5 {
        return Err(too_short(
            "the viscous criterion (4-point difference)",
            d,
            5,
        ));
    }
    let x = &d.values;
    let vc: Vec<f64> = (2..x.len() - 2)
        .map(|k| {
            let rate = (8.0 * (x[k + 1] - x[k - 1]) - (x[k + 2] - x[k - 2])) / (12.0 * d.dt);
            scale * x[k] / depth * rate
        })
        .collect();
    PeakAt::max(&Signal::new(d.time(2), d.dt, vc))
}
