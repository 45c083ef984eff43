//! Femur axial force (load cell Fz, CFC 600; negative in compression, SAE J211).
//!
//! * FMVSS 208 S6.5: axial force ≤ 2250 lbf = 10 008 N in each upper leg.
//! * Euro NCAP (frontal, Hybrid III 50th) lower performance limit: a
//!   force–duration corridor, 9.07 kN at 0 ms falling linearly to 7.56 kN at
//!   10 ms and constant beyond [X pyisomme; R Euro NCAP AOP]; higher limit 3.8 kN.
//! * UN R94: 9.07 kN → 7.58 kN at 10 ms (a separate preset) [X pyisomme, crashmetrics].
//!
//! The corridor is applied to the **exceedance duration** of each compression
//! level (cumulative by default, Euro NCAP AOP).

use super::exceedance::{corridor_check, Corridor, CorridorCheck, DurationMode};
use super::{check_finite, CriteriaError, PeakAt};
use crate::signal::Signal;

/// 1 lbf in N (exact by definition of the pound-force).
pub const NEWTONS_PER_LBF: f64 = 4.448_221_615_260_5;

/// FMVSS 208 S6.5 femur axial force limit, 2250 lbf (N).
pub const FMVSS208_FEMUR_LIMIT: f64 = 2250.0 * NEWTONS_PER_LBF;

/// Euro NCAP femur compression corridor (lower performance limit), N vs s.
pub fn euro_ncap_corridor() -> Corridor {
    Corridor {
        points: vec![(0.0, 9070.0), (0.010, 7560.0)],
    }
}

/// UN R94 femur force criterion, N vs s.
pub fn un_r94_corridor() -> Corridor {
    Corridor {
        points: vec![(0.0, 9070.0), (0.010, 7580.0)],
    }
}

/// Femur results: peak compression and the corridor check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FemurCriteria {
    /// Peak compression as a positive force (N) and its time.
    pub peak_compression: PeakAt,
    /// Peak compression > FMVSS 208 limit.
    pub fmvss208_exceeded: bool,
    /// Euro NCAP corridor check on the compression.
    pub ncap_corridor: CorridorCheck,
}

/// Evaluates femur force `fz` (N, compression negative).
pub fn femur(fz: &Signal, mode: DurationMode) -> Result<FemurCriteria, CriteriaError> {
    check_finite(fz)?;
    let compression = fz.map(|f| (-f).max(0.0));
    let peak = PeakAt::max(&compression)?;
    Ok(FemurCriteria {
        peak_compression: peak,
        fmvss208_exceeded: peak.value > FMVSS208_FEMUR_LIMIT,
        ncap_corridor: corridor_check(&compression, &euro_ncap_corridor(), mode),
    })
}
