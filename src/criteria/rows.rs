//! The criteria of a [`CriteriaReport`] as rows rated by one protocol:
//! value, limit, rating and colour band. A criterion the protocol sets no
//! limit for is listed with its value alone. Limits: FMVSS 208 (S6.2–S6.6),
//! the Euro NCAP AOP sliding scales (`rating`), UN GTR 9 / UN R127 and the
//! EEVC WG17 / GTR 9 legform (`legform`).

use super::femur::FMVSS208_FEMUR_LIMIT;
use super::legform::GTR9_PHASE1;
use super::neck::{FMVSS208_NECK_COMPRESSION, FMVSS208_NECK_TENSION};
use super::protocol::{Protocol, GTR9_HIC15, GTR9_HIC15_RELAXATION};
use super::rating::{self, Band, PerformanceLimits, FEMUR_COMPRESSION};
use super::report::CriteriaReport;
use super::{chest::FMVSS208_DEFLECTION_MM, risk};

/// One rated criterion.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Criterion name, with its part ("femur peak compression left").
    pub criterion: String,
    /// Value.
    pub value: f64,
    /// Unit ("" for dimensionless).
    pub unit: &'static str,
    /// Limit and its source.
    pub limit: Option<(f64, &'static str)>,
    /// Rating text (Euro NCAP points, or met/exceeded; empty without a limit).
    pub rating: String,
    /// Colour band.
    pub band: Option<Band>,
}

impl Row {
    /// The column name of the value: `criterion (unit)`, or the bare
    /// criterion when dimensionless.
    pub fn column(&self) -> String {
        match self.unit {
            "" => self.criterion.clone(),
            u => format!("{} ({u})", self.criterion),
        }
    }
}

impl CriteriaReport {
    /// Rows judged by `protocol` only.
    pub fn rows(&self, protocol: Protocol) -> Vec<Row> {
        use Protocol::*;
        let mut rows = Vec::new();
        if let Some(h) = &self.head {
            let hic15 = h.hic15.value;
            rows.push(match protocol {
                Fmvss208 => checked("HIC15", hic15, "", 700.0, "FMVSS 208 S6.2(b)"),
                EuroNcapFrontal => scored("HIC15", hic15, "", 700.0, &rating::HEAD_HIC15),
                Gtr9Pedestrian => headform(hic15),
            });
            rows.push(info("HIC15 t1", h.hic15.t1, "s"));
            rows.push(info("HIC15 t2", h.hic15.t2, "s"));
            rows.push(match protocol {
                Fmvss208 => checked("HIC36", h.hic36.value, "", 1000.0, "FMVSS 208 S6.2(a)"),
                _ => info("HIC36", h.hic36.value, ""),
            });
            rows.push(info("HIC36 t1", h.hic36.t1, "s"));
            rows.push(info("HIC36 t2", h.hic36.t2, "s"));
            let clip = h.clip3ms.value;
            rows.push(match protocol {
                EuroNcapFrontal => {
                    scored("head 3 ms continuous", clip, "g", 80.0, &rating::HEAD_3MS)
                }
                _ => info("head 3 ms continuous", clip, "g"),
            });
            let cumulative = h.clip3ms_cumulative.value;
            rows.push(info("head 3 ms cumulative", cumulative, "g"));
            rows.push(info("head peak", h.peak.value, "g"));
            let risk = risk::head_ais3_nhtsa(hic15);
            rows.push(info("head AIS3+ risk NHTSA", risk, ""));
        }
        if let Some(b) = &self.bric {
            rows.push(info("BrIC", b.value, ""));
            for (axis, p) in ["x", "y", "z"].iter().zip(b.peaks) {
                rows.push(info(
                    &format!("head peak angular velocity {axis}"),
                    p.value,
                    "rad/s",
                ));
            }
        }
        if let Some(n) = &self.neck {
            let (nij, t, c) = (n.nij.value, n.tension.value, n.compression.value);
            if protocol == Fmvss208 {
                rows.push(checked("Nij", nij, "", 1.0, "FMVSS 208 S6.6(a)"));
                let s = "FMVSS 208 S6.6(c)";
                rows.push(checked("neck tension", t, "N", FMVSS208_NECK_TENSION, s));
                rows.push(checked(
                    "neck compression",
                    c,
                    "N",
                    FMVSS208_NECK_COMPRESSION,
                    s,
                ));
            } else {
                rows.push(info("Nij", nij, ""));
                rows.push(info("neck tension", t, "N"));
                rows.push(info("neck compression", c, "N"));
            }
            rows.push(info("neck shear", n.shear.value, "N"));
        }
        if let Some(c) = &self.chest {
            rows.push(info("chest 3 ms continuous", c.clip3ms.value, "g"));
            let cumulative = c.clip3ms_cumulative.value;
            rows.push(match protocol {
                Fmvss208 => checked(
                    "chest 3 ms cumulative",
                    cumulative,
                    "g",
                    60.0,
                    "FMVSS 208 S6.3",
                ),
                _ => info("chest 3 ms cumulative", cumulative, "g"),
            });
        }
        if let Some(d) = &self.deflection {
            let (mm, vc) = (d.peak_mm.value, d.vc.value);
            rows.push(match protocol {
                Fmvss208 => checked(
                    "chest deflection",
                    mm,
                    "mm",
                    FMVSS208_DEFLECTION_MM,
                    "FMVSS 208 S6.4(b)",
                ),
                EuroNcapFrontal => scored(
                    "chest deflection",
                    mm,
                    "mm",
                    42.0,
                    &rating::CHEST_DEFLECTION,
                ),
                Gtr9Pedestrian => info("chest deflection", mm, "mm"),
            });
            rows.push(match protocol {
                EuroNcapFrontal => scored("VC", vc, "m/s", 1.0, &rating::VISCOUS_CRITERION),
                _ => info("VC", vc, "m/s"),
            });
        }
        for (part, f) in &self.femur {
            let name = named("femur peak compression", part);
            let p = f.peak_compression.value;
            rows.push(match protocol {
                Fmvss208 => checked(&name, p, "N", FMVSS208_FEMUR_LIMIT, "FMVSS 208 S6.5"),
                EuroNcapFrontal => {
                    scored(&name, p, "N", FEMUR_COMPRESSION.lower, &FEMUR_COMPRESSION)
                }
                Gtr9Pedestrian => info(&name, p, "N"),
            });
            if protocol == EuroNcapFrontal {
                rows.push(checked(
                    &named("femur Euro NCAP corridor utilisation", part),
                    f.ncap_corridor.utilisation,
                    "",
                    1.0,
                    "Euro NCAP 9.07→7.56 kN [X]",
                ));
            }
        }
        for (part, t) in &self.tibia {
            let (ti, c) = (t.index.value, t.compression.value);
            let (ti_name, c_name) = (named("tibia index", part), named("tibia compression", part));
            if protocol == EuroNcapFrontal {
                rows.push(scored(&ti_name, ti, "", 1.3, &rating::TIBIA_INDEX));
                rows.push(scored(&c_name, c, "N", 8000.0, &rating::TIBIA_COMPRESSION));
            } else {
                rows.push(info(&ti_name, ti, ""));
                rows.push(info(&c_name, c, "N"));
            }
        }
        for (part, k) in &self.knee {
            let name = named("knee slider compression", part);
            rows.push(match protocol {
                EuroNcapFrontal => scored(&name, k.value, "mm", 15.0, &rating::KNEE_SLIDER),
                _ => info(&name, k.value, "mm"),
            });
        }
        if let Some(l) = &self.legform {
            let source = "UN GTR 9 / EC 78/2009 legform";
            let values = [
                (
                    "legform tibia acceleration",
                    l.tibia_accel.value,
                    "g",
                    GTR9_PHASE1.tibia_accel,
                ),
                (
                    "knee bending angle",
                    l.bending.value,
                    "deg",
                    GTR9_PHASE1.bending,
                ),
                (
                    "knee shear displacement",
                    l.shear.value,
                    "mm",
                    GTR9_PHASE1.shear,
                ),
            ];
            for (name, value, unit, limit) in values {
                rows.push(match protocol {
                    Gtr9Pedestrian => checked(name, value, unit, limit, source),
                    _ => info(name, value, unit),
                });
            }
        }
        rows
    }
}

/// `name` followed by its part, when there is one.
fn named(name: &str, part: &str) -> String {
    match part {
        "" => name.to_string(),
        p => format!("{name} {p}"),
    }
}

/// The GTR 9 / UN R127 headform reading of HIC15: met at ≤ 1000, allowed
/// only on the relaxation zone at ≤ 1700, else exceeded.
fn headform(hic15: f64) -> Row {
    let (rating, band) = if hic15 <= GTR9_HIC15 {
        ("met", Band::Green)
    } else if hic15 <= GTR9_HIC15_RELAXATION {
        ("relaxation zone only (≤ 1700)", Band::Orange)
    } else {
        ("exceeded", Band::Red)
    };
    Row {
        limit: Some((GTR9_HIC15, "UN GTR 9 / UN R127 adult headform")),
        rating: rating.to_string(),
        band: Some(band),
        ..info("HIC15", hic15, "")
    }
}

fn info(criterion: &str, value: f64, unit: &'static str) -> Row {
    Row {
        criterion: criterion.to_string(),
        value,
        unit,
        limit: None,
        rating: String::new(),
        band: None,
    }
}

fn checked(
    criterion: &str,
    value: f64,
    unit: &'static str,
    limit: f64,
    source: &'static str,
) -> Row {
    let exceeded = value > limit;
    Row {
        limit: Some((limit, source)),
        rating: if exceeded { "exceeded" } else { "met" }.to_string(),
        band: Some(if exceeded { Band::Red } else { Band::Green }),
        ..info(criterion, value, unit)
    }
}

/// A row on a Euro NCAP sliding scale; `limit` is the line it is drawn against.
fn scored(
    criterion: &str,
    value: f64,
    unit: &'static str,
    limit: f64,
    scale: &PerformanceLimits,
) -> Row {
    let points = scale.points(value, 4.0);
    Row {
        limit: Some((limit, scale.source)),
        rating: format!("{points:.2}/4 pts"),
        band: Some(Band::from_points(points, 4.0)),
        ..info(criterion, value, unit)
    }
}
