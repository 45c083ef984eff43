//! Injury results of a pedestrian run: head criteria and the surface the
//! head hit, the order of contacts, leg, knee and pelvis loads, each with its
//! pedestrian limit where one exists (UN GTR 9 / UN R127; Euro NCAP PTP;
//! EEVC WG17; failure values: Kerrigan et al. 2003 and the LLMS knee study).
//! Load cells are read as the criteria define them (SAE J211 axes): axial
//! compression, shear and bending apart (`criteria::load_cell`).

use super::pedestrian::G;
use super::results::{bric_row, first_contacts, info, peak, rated, Table};
use crate::criteria::hic::{HIC15_WINDOW, HIC36_WINDOW};
use crate::criteria::legform::EEVC_WG17_HIGHER;
use crate::criteria::load_cell::Components;
use crate::criteria::protocol::{
    FEMUR_BENDING_FAILURE, GTR9_HIC15, GTR9_HIC15_RELAXATION, TIBIA_BENDING_FAILURE,
};
use crate::criteria::rating::Band;
use crate::criteria::tibia::{tibia_index_series, HYBRID3_50M};
use crate::criteria::{hic, Hic};
use crate::report::SummaryRow;
use crate::signal::{Cfc, Signal};
use crate::simulate::Channels;

/// First touch of one `[[contact]]` group: (group name, time s).
pub type Event = (String, f64);

/// What the report shows of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Results {
    pub rows: Vec<SummaryRow>,
    /// Contacts with the vehicle in the order they first touched.
    pub events: Vec<Event>,
    /// Head resultant acceleration, CFC 1000, g.
    pub head_g: Signal,
    pub hic15: Hic,
    pub hic36: Hic,
    /// Leg and knee time histories for the plots.
    pub legs: Legs,
    /// Resultant of the pelvis contact forces, kN.
    pub pelvis_kn: Signal,
}

/// Leg and knee time histories, [left, right] unless labelled: femur axial
/// compression (kN) and bending moment (N·m), upper tibia lateral force
/// (kN), tibia bending moment per cell ("left upper", N·m), upper tibia
/// lateral acceleration where a leg has the accelerometer (g), knee bending
/// (deg) and shear (mm).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Legs {
    pub femur_axial_kn: Vec<Signal>,
    pub femur_moment_nm: Vec<Signal>,
    pub tibia_lateral_kn: Vec<Signal>,
    pub tibia_moment_nm: Vec<(String, Signal)>,
    pub tibia_accel_g: Vec<(String, Signal)>,
    pub knee_bending_deg: Vec<Signal>,
    pub knee_shear_mm: Vec<Signal>,
}

/// The six channels of load cell `cell` (fx, fy, fz, mx, my, mz), CFC 600,
/// and the components the criteria use.
fn components(t: &Table, cell: &str) -> Result<([Signal; 6], Components), String> {
    let c = |a: &str| t.filtered(&format!("{cell}_{a}"), Cfc::C600);
    let channels = [c("fx")?, c("fy")?, c("fz")?, c("mx")?, c("my")?, c("mz")?];
    let split = Components::of(&channels).map_err(|e| format!("{cell}: {e}"))?;
    Ok((channels, split))
}

/// Computes the results; `vehicle_speed(t)` is the vehicle's x velocity, m/s.
pub fn evaluate(
    channels: &Channels,
    vehicle_speed: impl Fn(f64) -> f64,
) -> Result<Results, String> {
    let t = Table(channels);
    let g = |n: &str| -> Result<Signal, String> { Ok(t.filtered(n, Cfc::C1000)?.map(|a| a / G)) };
    let head_g = Signal::resultant(&[g("head_ax")?, g("head_ay")?, g("head_az")?])
        .map_err(|e| e.to_string())?;
    let hic15 = hic(&head_g, HIC15_WINDOW).map_err(|e| format!("HIC15: {e}"))?;
    let hic36 = hic(&head_g, HIC36_WINDOW).map_err(|e| format!("HIC36: {e}"))?;
    let events = first_contacts(channels, |n| !n.ends_with("_road"))?;
    let band = Band::headform(hic15.value);
    let mut rows = vec![
        SummaryRow::new("HIC15", hic15.value, "")
            .limit(
                GTR9_HIC15,
                "UN GTR 9 / UN R127 adult headform (1700 on a relaxation zone)",
            )
            .protocol("UN GTR 9")
            .rating(match hic15.value {
                h if h <= GTR9_HIC15 => "met",
                h if h <= GTR9_HIC15_RELAXATION => "met on a relaxation zone only",
                _ => "exceeded",
            })
            .scored(band.name(), band.headform_points(), 1.0)
            .window(hic15.t1, hic15.t2)
            .note("band and points: Euro NCAP PTP headform bands 650/1000/1350/1700"),
        rated(
            "HIC36".into(),
            (hic36.value, hic36.t1),
            "",
            (
                1000.0,
                "tolerable HIC of the seed study (Mukherjee, Mohan & Gawade 2007)",
            ),
            "seed study",
        )
        .window(hic36.t1, hic36.t2),
    ];
    rows.push(info(
        "head peak resultant".into(),
        peak(&head_g, |a| a),
        "g",
        "no pedestrian limit: UN GTR 9 and Euro NCAP PTP judge the head by HIC15",
    ));
    let w = |a: &str| t.filtered(&format!("head_{a}"), Cfc::C60);
    rows.push(bric_row(&[w("avx")?, w("avy")?, w("avz")?])?);
    rows.push(head_impact(&t, &events, &vehicle_speed)?);
    let mut legs = Legs::default();
    for side in ["left", "right"] {
        let (_, femur) = components(&t, &format!("femur_{side}"))?;
        legs.femur_axial_kn
            .push(femur.compression.map(|v| v / 1000.0));
        rows.push(info(
            format!("femur axial compression {side}"),
            peak(&femur.compression, |v| v / 1000.0),
            "kN",
            "−Fz (SAE J211); no pedestrian limit (FMVSS 208 S6.5 10 kN is an occupant limit)",
        ));
        rows.push(info(
            format!("femur shear force {side}"),
            peak(&femur.shear, |v| v / 1000.0),
            "kN",
            "√(Fx² + Fy²) (SAE J211); no pedestrian limit",
        ));
        rows.push(
            rated(
                format!("femur bending moment {side}"),
                peak(&femur.bending, |v| v),
                "N.m",
                (
                    FEMUR_BENDING_FAILURE.0,
                    "femur lateral failure 382 ± 103 N·m (Kerrigan et al. 2003)",
                ),
                "biomechanics",
            )
            .note("√(Mx² + My²)"),
        );
        legs.femur_moment_nm.push(femur.bending);
        for cell in ["upper", "lower"] {
            let n = format!("tibia_{cell}_{side}");
            let ([_, fy, fz, mx, my, _], tibia) = components(&t, &n)?;
            rows.push(info(
                format!("tibia axial compression {cell} {side}"),
                peak(&tibia.compression, |v| v / 1000.0),
                "kN",
                "−Fz (SAE J211); no pedestrian limit (UN R94 8 kN is an occupant limit)",
            ));
            if cell == "upper" {
                legs.tibia_lateral_kn.push(fy.map(|v| v / 1000.0));
            }
            rows.push(info(
                format!("tibia lateral force {cell} {side}"),
                peak(&fy, |v| v.abs() / 1000.0),
                "kN",
                "|Fy| (SAE J211), the impact (shear) load; no pedestrian limit",
            ));
            rows.push(
                rated(
                    format!("tibia bending moment {cell} {side}"),
                    peak(&tibia.bending, |v| v),
                    "N.m",
                    (
                        TIBIA_BENDING_FAILURE.0,
                        "tibia lateral failure 291 ± 69 N·m (Kerrigan et al. 2003)",
                    ),
                    "biomechanics",
                )
                .note("√(Mx² + My²)"),
            );
            let ti =
                tibia_index_series(&mx, &my, &fz, HYBRID3_50M, false).map_err(|e| e.to_string())?;
            rows.push(info(
                format!("tibia index {cell} {side}"),
                peak(&ti, |v| v),
                "",
                "occupant criterion (UN R94, Hybrid III 50th critical values), no pedestrian limit",
            ));
            legs.tibia_moment_nm
                .push((format!("{side} {cell}"), tibia.bending));
        }
        if let Ok(a) = t.filtered(&format!("tibia_upper_{side}_ay"), Cfc::C180) {
            let a = a.map(|v| v / G);
            rows.push(
                rated(
                    format!("upper tibia acceleration {side}"),
                    peak(&a, f64::abs),
                    "g",
                    (
                        EEVC_WG17_HIGHER.tibia_accel,
                        "EEVC WG17 legform 150 g (UN GTR 9 / EC 78/2009 170 g)",
                    ),
                    "EEVC WG17",
                )
                .note("lateral (J211 y), CFC 180"),
            );
            legs.tibia_accel_g.push((side.to_string(), a));
        }
        let bend = t.filtered(&format!("knee_{side}_bending"), Cfc::C180)?;
        legs.knee_bending_deg.push(bend.map(f64::to_degrees));
        rows.push(
            rated(
                format!("knee bending {side}"),
                peak(&bend, |v| v.abs().to_degrees()),
                "deg",
                (EEVC_WG17_HIGHER.bending, "EEVC WG17 legform (UN GTR 9 19°)"),
                "EEVC WG17",
            )
            .note("ligament failure ≈ 16° (LLMS knee study)"),
        );
        let shear = t.filtered(&format!("knee_{side}_shear"), Cfc::C180)?;
        legs.knee_shear_mm.push(shear.map(|v| v * 1000.0));
        rows.push(
            rated(
                format!("knee shear {side}"),
                peak(&shear, |v| v.abs() * 1000.0),
                "mm",
                (EEVC_WG17_HIGHER.shear, "EEVC WG17 / UN GTR 9 legform"),
                "EEVC WG17",
            )
            .note("ligament failure ≈ 15 mm (LLMS knee study)"),
        );
    }
    let pelvis = pelvis_force(&t)?;
    rows.push(rated(
        "pelvis contact force".into(),
        peak(&pelvis, |v| v / 1000.0),
        "kN",
        (
            5.0,
            "Euro NCAP PTP upper legform sum of forces, higher limit",
        ),
        "Euro NCAP",
    ));
    rows.extend(super::plausibility::rows(channels)?);
    Ok(Results {
        rows,
        events,
        head_g,
        hic15,
        hic36,
        legs,
        pelvis_kn: pelvis.map(|v| v / 1000.0),
    })
}

/// Resultant of all pelvis contact forces, N (unfiltered: a contact force).
fn pelvis_force(t: &Table) -> Result<Signal, String> {
    let mut sum: Option<[Signal; 3]> = None;
    for g in t.groups().iter().filter(|g| g.starts_with("pelvis_")) {
        let c = [
            t.signal(&format!("{g}_fx"))?,
            t.signal(&format!("{g}_fy"))?,
            t.signal(&format!("{g}_fz"))?,
        ];
        sum = Some(match sum {
            None => c,
            Some(s) => [0, 1, 2].map(|i| {
                Signal::new(
                    s[i].t0,
                    s[i].dt,
                    s[i].values
                        .iter()
                        .zip(&c[i].values)
                        .map(|(a, b)| a + b)
                        .collect(),
                )
            }),
        });
    }
    let s = sum.ok_or("no pelvis contact channels")?;
    Signal::resultant(&s).map_err(|e| e.to_string())
}

/// Time, speed relative to the vehicle and surface of the first head contact.
fn head_impact(
    t: &Table,
    events: &[Event],
    vehicle_speed: &impl Fn(f64) -> f64,
) -> Result<SummaryRow, String> {
    let Some((group, time)) = events.iter().find(|e| e.0.starts_with("head_")) else {
        return Ok(SummaryRow::new(
            "head impact speed (relative to the vehicle)",
            f64::NAN,
            "m/s",
        )
        .note("no head contact with the vehicle in the simulated time"));
    };
    let (x, y, z) = (
        t.signal("head_cg_x")?,
        t.signal("head_cg_y")?,
        t.signal("head_cg_z")?,
    );
    let k = ((time - x.t0) / x.dt).round() as usize;
    let (a, b) = (k.saturating_sub(1), (k + 1).min(x.len() - 1));
    let h = (b - a).max(1) as f64 * x.dt;
    let v = [
        (x.values[b] - x.values[a]) / h - vehicle_speed(*time),
        (y.values[b] - y.values[a]) / h,
        (z.values[b] - z.values[a]) / h,
    ];
    let speed = v.iter().map(|c| c * c).sum::<f64>().sqrt();
    Ok(
        SummaryRow::new("head impact speed (relative to the vehicle)", speed, "m/s")
            .time(*time)
            .note(&format!("surface hit: {}", &group["head_".len()..])),
    )
}
