//! Brain Injury Criterion, BrIC (Takhounts et al. 2013, Stapp Car Crash
//! Journal 57:243–266):
//!
//! BrIC = √((ωx/ωxC)² + (ωy/ωyC)² + (ωz/ωzC)²)
//!
//! with ωx, ωy, ωz the peak absolute head angular velocities about the head
//! axes (rad/s), each taken over the whole record (their peaks may fall at
//! different times), and the critical values of the 2013 paper, the average
//! of its CSDM- and MPS-based values: ωxC = 66.25, ωyC = 56.45,
//! ωzC = 42.87 rad/s (CSDM 66.20/59.10/44.25, MPS 66.30/53.80/41.50).
//! Channels filtered at CFC 60 before the peaks are taken (as NHTSA
//! processes its angular-rate channels; a secondary source, the paper
//! states no class).

use super::{check_same_grid, CriteriaError, PeakAt};
use crate::signal::Signal;

/// Critical angular velocities about x, y, z (rad/s).
pub type BricCritical = [f64; 3];

/// Takhounts et al. 2013, average of the CSDM- and MPS-based values (rad/s).
pub const TAKHOUNTS_2013: BricCritical = [66.25, 56.45, 42.87];

/// BrIC and the three peaks it was formed from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bric {
    /// The criterion (dimensionless).
    pub value: f64,
    /// Peak |ω| about x, y, z (rad/s) and their times.
    pub peaks: [PeakAt; 3],
}

/// BrIC of head angular velocities `w = [ωx, ωy, ωz]` (rad/s, one grid).
pub fn bric(w: &[Signal; 3], critical: BricCritical) -> Result<Bric, CriteriaError> {
    check_same_grid("BrIC (ωx, ωy, ωz)", &w.each_ref())?;
    let peaks = [
        PeakAt::max_abs(&w[0])?,
        PeakAt::max_abs(&w[1])?,
        PeakAt::max_abs(&w[2])?,
    ];
    let value = peaks
        .iter()
        .zip(critical)
        .map(|(p, c)| (p.value / c).powi(2))
        .sum::<f64>()
        .sqrt();
    Ok(Bric { value, peaks })
}
