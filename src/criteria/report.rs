//! All criteria of a set of named channels in one call — what the
//! `injury-sim criteria` command prints and what report code can reuse.
//!
//! Each channel is filtered at the class its criterion asks for before
//! anything is combined (SAE J211-1; 49 CFR 572.36): head acceleration CFC
//! 1000; chest acceleration and deflection CFC 180 (49 CFR 572.36(i); VC:
//! UN R94); upper-neck Fx, Fz, My CFC 600 for Nij (FMVSS 208 S6.6(a)(1))
//! and neck forces CFC 1000 for the peak tension, compression and shear
//! (FMVSS 208 S6.6(c) via 49 CFR 572); femur and tibia loads CFC 600;
//! legform channels and knee slider displacement CFC 180; head angular
//! velocity CFC 60 for BrIC. A
//! channel that is already filtered ([`Filtering::Prefiltered`]) is never
//! filtered again.

use super::bric::{bric, Bric, TAKHOUNTS_2013};
use super::chest::{
    chest_deflection, viscous_criterion, HYBRID3_50M_VC_DEPTH, HYBRID3_50M_VC_SCALE,
};
use super::exceedance::DurationMode;
use super::femur::{femur, FemurCriteria};
use super::hic::{HIC15_WINDOW, HIC36_WINDOW};
use super::legform::Legform;
use super::neck::{neck_axial_peaks, nij, Nij, HYBRID3_50M as NIJ_50M, HYBRID3_CONDYLE_OFFSET};
use super::tibia::{tibia_compression, tibia_index, HYBRID3_50M};
use super::{clip, clip3ms::CLIP_DURATION, hic, Clip, CriteriaError, Hic, PeakAt};
use crate::signal::{Cfc, CfcFilter, Signal};

/// How one channel of a group was, or is to be, filtered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Filtering {
    /// Unfiltered: filtered at the criterion's class.
    Raw,
    /// Already filtered at this class: used as it is.
    Prefiltered(Cfc),
    /// Unfiltered, to be filtered at this class instead of the criterion's.
    At(Cfc),
}

/// Channels of one body region and a label naming them in messages.
#[derive(Debug, Clone)]
pub struct ChannelGroup {
    /// e.g. "head (head_ax, head_ay, head_az)".
    pub label: String,
    /// Which of several groups of a kind, e.g. "left", "upper left" (may be empty).
    pub part: String,
    /// The channels, in the order the region expects.
    pub signals: Vec<Signal>,
    /// The filtering of each channel; missing entries are [`Filtering::Raw`].
    pub filtering: Vec<Filtering>,
}

impl ChannelGroup {
    /// A group of raw channels with no part name.
    pub fn raw(label: impl Into<String>, signals: Vec<Signal>) -> Self {
        Self {
            label: label.into(),
            part: String::new(),
            signals,
            filtering: Vec::new(),
        }
    }
}

/// What to evaluate. Accelerations in g, forces in N, moments in N·m,
/// lengths in m, angles in degrees, angular velocities in rad/s; SAE J211
/// signs.
#[derive(Debug, Clone, Default)]
pub struct CriteriaInput {
    /// Head CG acceleration components (1 to 3).
    pub head: Option<ChannelGroup>,
    /// Thoracic spine acceleration components (1 to 3).
    pub chest: Option<ChannelGroup>,
    /// Chest (sternum–spine) deflection, negative in compression (one channel).
    pub chest_deflection: Option<ChannelGroup>,
    /// Upper-neck Fx, Fz, My (Hybrid III 50th intercepts).
    pub neck: Option<ChannelGroup>,
    /// Femur axial force Fz, one group per femur (compression negative).
    pub femur: Vec<ChannelGroup>,
    /// Tibia Mx, My, Fz, one group per load cell.
    pub tibia: Vec<ChannelGroup>,
    /// Hybrid III knee slider displacement (m, negative in compression), one group per knee.
    pub knee: Vec<ChannelGroup>,
    /// Legform upper tibia acceleration, knee bending angle, knee shear displacement.
    pub legform: Option<ChannelGroup>,
    /// Head angular velocity about x, y, z.
    pub bric: Option<ChannelGroup>,
    /// Apply the regulation CFC to each raw channel (false: use all as given).
    pub filter: bool,
    /// How the femur corridor counts exceedance time.
    pub femur_mode: DurationMode,
    /// Tibia Index only while the tibia is in compression.
    pub tibia_compression_only: bool,
}

/// Head results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadCriteria {
    /// HIC15.
    pub hic15: Hic,
    /// HIC36.
    pub hic36: Hic,
    /// Continuous 3 ms clip (g).
    pub clip3ms: Clip,
    /// Cumulative 3 ms value (g).
    pub clip3ms_cumulative: Clip,
    /// Peak resultant (g).
    pub peak: PeakAt,
}

/// Chest acceleration results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChestCriteria {
    /// Continuous 3 ms clip (g).
    pub clip3ms: Clip,
    /// Cumulative 3 ms value (g), the FMVSS 208 S6.3 reading.
    pub clip3ms_cumulative: Clip,
}

/// Chest deflection results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeflectionCriteria {
    /// Peak compression (mm, positive).
    pub peak_mm: PeakAt,
    /// Maximum viscous criterion (m/s), Hybrid III 50th SF and b.
    pub vc: PeakAt,
}

/// Upper-neck results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NeckCriteria {
    /// Nij (CFC 600 channels).
    pub nij: Nij,
    /// Peak tension (N, positive; CFC 1000).
    pub tension: PeakAt,
    /// Peak compression (N, positive; CFC 1000).
    pub compression: PeakAt,
    /// Peak |Fx| shear (N; CFC 1000).
    pub shear: PeakAt,
}

/// Tibia results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TibiaCriteria {
    /// Maximum per-sample Tibia Index (Hybrid III 50th critical values).
    pub index: PeakAt,
    /// Peak compression (N, positive).
    pub compression: PeakAt,
}

/// Everything computed; a region is `None` (or empty) when its channels were not given.
#[derive(Debug, Clone, PartialEq)]
pub struct CriteriaReport {
    /// Head.
    pub head: Option<HeadCriteria>,
    /// Chest acceleration.
    pub chest: Option<ChestCriteria>,
    /// Chest deflection and VC.
    pub deflection: Option<DeflectionCriteria>,
    /// Upper neck.
    pub neck: Option<NeckCriteria>,
    /// Each femur, with its part name.
    pub femur: Vec<(String, FemurCriteria)>,
    /// Each tibia load cell, with its part name.
    pub tibia: Vec<(String, TibiaCriteria)>,
    /// Each knee's peak slider compression (mm, positive), with its part name.
    pub knee: Vec<(String, PeakAt)>,
    /// Pedestrian legform (knee angle in deg, shear in mm).
    pub legform: Option<Legform>,
    /// Brain Injury Criterion.
    pub bric: Option<Bric>,
}

/// The channels of `g` filtered for a criterion of class `cfc`, after
/// checking their count against `(min, max, what)`.
fn prepare(
    input: &CriteriaInput,
    g: &ChannelGroup,
    cfc: Cfc,
    (min, max, expected): (usize, usize, &'static str),
) -> Result<Vec<Signal>, CriteriaError> {
    if !(min..=max).contains(&g.signals.len()) {
        let got = g.signals.len();
        let e = CriteriaError::ChannelCount { expected, got };
        return Err(in_group(&g.label, e));
    }
    let filter = |(k, s): (usize, &Signal)| {
        let how = g.filtering.get(k).copied().unwrap_or(Filtering::Raw);
        match how {
            _ if !input.filter => Ok(s.clone()),
            Filtering::Prefiltered(c) => {
                if c != cfc {
                    log::warn!(
                        "{}: channel {} is filtered at CFC {}, the criterion asks for CFC {}; used as filtered (give the raw channel to filter it at CFC {})",
                        g.label, k + 1, c.hz(), cfc.hz(), cfc.hz()
                    );
                }
                Ok(s.clone())
            }
            Filtering::Raw => CfcFilter::new(cfc).apply(s),
            Filtering::At(c) => CfcFilter::new(c).apply(s),
        }
    };
    let signals = g.signals.iter().enumerate().map(filter);
    signals
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| in_group(&g.label, e.into()))
}

/// Computes the criteria of every region present in `input`.
pub fn compute_report(input: &CriteriaInput) -> Result<CriteriaReport, CriteriaError> {
    const COMPONENTS: (usize, usize, &str) = (1, 3, "1 to 3 components");
    const ONE: (usize, usize, &str) = (1, 1, "1");
    let head = region(&input.head, |g| {
        head_criteria(&prepare(input, g, Cfc::C1000, COMPONENTS)?)
    })?;
    let chest = region(&input.chest, |g| {
        chest_criteria(&prepare(input, g, Cfc::C180, COMPONENTS)?)
    })?;
    let deflection = region(&input.chest_deflection, |g| {
        let d = prepare(input, g, Cfc::C180, ONE)?.remove(0).map(|d| -d);
        Ok(DeflectionCriteria {
            peak_mm: chest_deflection(&d.map(|d| d * 1e3))?,
            vc: viscous_criterion(&d, HYBRID3_50M_VC_SCALE, HYBRID3_50M_VC_DEPTH)?,
        })
    })?;
    let neck = region(&input.neck, |g| {
        let s = prepare(input, g, Cfc::C600, (3, 3, "3 (Fx, Fz, My)"))?;
        let f = prepare(input, g, Cfc::C1000, (3, 3, "3 (Fx, Fz, My)"))?;
        let (tension, compression) = neck_axial_peaks(&f[1])?;
        Ok(NeckCriteria {
            nij: nij(&s[0], &s[1], &s[2], NIJ_50M, HYBRID3_CONDYLE_OFFSET)?,
            tension,
            compression,
            shear: PeakAt::max_abs(&f[0])?,
        })
    })?;
    let legform = region(&input.legform, |g| {
        let s = prepare(
            input,
            g,
            Cfc::C180,
            (3, 3, "3 (acceleration, bending, shear)"),
        )?;
        Legform::evaluate(&s[0], &s[1], &s[2].map(|m| m * 1e3))
    })?;
    let bric_value = region(&input.bric, |g| {
        let s = prepare(input, g, Cfc::C60, (3, 3, "3 (ωx, ωy, ωz)"))?;
        bric(&[s[0].clone(), s[1].clone(), s[2].clone()], TAKHOUNTS_2013)
    })?;
    let femur = parts(&input.femur, |g| {
        femur(
            &prepare(input, g, Cfc::C600, (1, 1, "1 (Fz)"))?[0],
            input.femur_mode,
        )
    })?;
    let tibia = parts(&input.tibia, |g| {
        let s = prepare(input, g, Cfc::C600, (3, 3, "3 (Mx, My, Fz)"))?;
        tibia_criteria(&s, input.tibia_compression_only)
    })?;
    let knee = parts(&input.knee, |g| {
        let d = prepare(input, g, Cfc::C180, (1, 1, "1 (displacement)"))?.remove(0);
        PeakAt::max_of(&d, |x| (-1e3 * x).max(0.0))
    })?;
    Ok(CriteriaReport {
        head,
        chest,
        deflection,
        neck,
        femur,
        tibia,
        knee,
        legform,
        bric: bric_value,
    })
}

/// `f` of the group when there is one, its errors labelled with the group.
fn region<T>(
    g: &Option<ChannelGroup>,
    f: impl Fn(&ChannelGroup) -> Result<T, CriteriaError>,
) -> Result<Option<T>, CriteriaError> {
    g.as_ref()
        .map(|g| f(g).map_err(|e| in_group(&g.label, e)))
        .transpose()
}

/// `f` of each group with its part name, errors labelled with the group.
fn parts<T>(
    groups: &[ChannelGroup],
    f: impl Fn(&ChannelGroup) -> Result<T, CriteriaError>,
) -> Result<Vec<(String, T)>, CriteriaError> {
    groups
        .iter()
        .map(|g| {
            f(g).map(|r| (g.part.clone(), r))
                .map_err(|e| in_group(&g.label, e))
        })
        .collect()
}

fn in_group(label: &str, e: CriteriaError) -> CriteriaError {
    match e {
        CriteriaError::InGroup { .. } => e,
        e => CriteriaError::InGroup {
            label: label.to_string(),
            source: Box::new(e),
        },
    }
}

fn head_criteria(components: &[Signal]) -> Result<HeadCriteria, CriteriaError> {
    let a = Signal::resultant(components)?;
    Ok(HeadCriteria {
        hic15: hic(&a, HIC15_WINDOW)?,
        hic36: hic(&a, HIC36_WINDOW)?,
        clip3ms: clip(&a, CLIP_DURATION, DurationMode::Continuous)?,
        clip3ms_cumulative: clip(&a, CLIP_DURATION, DurationMode::Cumulative)?,
        peak: PeakAt::max(&a)?,
    })
}

fn chest_criteria(components: &[Signal]) -> Result<ChestCriteria, CriteriaError> {
    let a = Signal::resultant(components)?;
    Ok(ChestCriteria {
        clip3ms: clip(&a, CLIP_DURATION, DurationMode::Continuous)?,
        clip3ms_cumulative: clip(&a, CLIP_DURATION, DurationMode::Cumulative)?,
    })
}

fn tibia_criteria(s: &[Signal], compression_only: bool) -> Result<TibiaCriteria, CriteriaError> {
    Ok(TibiaCriteria {
        index: tibia_index(&s[0], &s[1], &s[2], HYBRID3_50M, compression_only)?,
        compression: tibia_compression(&s[2])?,
    })
}
