//! Pedestrian lower-legform criteria: peak upper-tibia acceleration (g), knee
//! bending angle (deg) and knee shear displacement (mm), each the peak absolute
//! value over the impact, compared with protocol limits
//! (EEVC WG17; UN GTR 9; Euro NCAP PTP).

use super::{CriteriaError, PeakAt};
use crate::signal::Signal;

/// Limits of the three legform criteria.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegformLimits {
    /// Upper tibia acceleration (g).
    pub tibia_accel: f64,
    /// Knee bending angle (deg).
    pub bending: f64,
    /// Knee shear displacement (mm).
    pub shear: f64,
}

/// EEVC WG17 legform, Euro NCAP higher performance limit: 150 g, 15°, 6 mm [V EuroMotor].
pub const EEVC_WG17_HIGHER: LegformLimits = LegformLimits {
    tibia_accel: 150.0,
    bending: 15.0,
    shear: 6.0,
};

/// Euro NCAP (pre-2014) legform lower performance limit: 200 g, 20°, 7 mm [R EN-PTP].
pub const EURO_NCAP_LOWER: LegformLimits = LegformLimits {
    tibia_accel: 200.0,
    bending: 20.0,
    shear: 7.0,
};

/// EC 78/2009 / GTR 9 phase 1: 170 g, 19°, 6 mm [R GTR 9].
pub const GTR9_PHASE1: LegformLimits = LegformLimits {
    tibia_accel: 170.0,
    bending: 19.0,
    shear: 6.0,
};

/// Peak legform values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Legform {
    /// Peak |upper tibia acceleration| (g).
    pub tibia_accel: PeakAt,
    /// Peak |knee bending angle| (deg).
    pub bending: PeakAt,
    /// Peak |knee shear displacement| (mm).
    pub shear: PeakAt,
}

impl Legform {
    /// Peaks of the three channels.
    pub fn evaluate(
        accel: &Signal,
        bending: &Signal,
        shear: &Signal,
    ) -> Result<Self, CriteriaError> {
        Ok(Self {
            tibia_accel: PeakAt::max_abs(accel)?,
            bending: PeakAt::max_abs(bending)?,
            shear: PeakAt::max_abs(shear)?,
        })
    }

    /// True when every peak is at or below its limit.
    pub fn meets(&self, limits: &LegformLimits) -> bool {
        self.tibia_accel.value <= limits.tibia_accel
            && self.bending.value <= limits.bending
            && self.shear.value <= limits.shear
    }
}
