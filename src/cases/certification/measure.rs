//! Corridor quantities of each test, from the channels filtered with the
//! Part 572 channel classes (§572.36; 49 CFR 572 Subpart E):
//! head acceleration CFC 1000, neck moments CFC 600, thorax probe and chest
//! deflection CFC 180, knee probe CFC 600.

use super::{CertError, Check, Outcome, Test, Trace};
use crate::curve::Curve;
use crate::model::{CaseFile, Pulse};
use crate::signal::{Cfc, CfcFilter, Signal};
use crate::simulate::Channels;

/// Standard gravity, m/s² (the g of the Part 572 corridors).
const G: f64 = 9.80665;

/// Channels by name, on their uniform time grid.
pub struct Table<'a> {
    channels: &'a Channels,
    dt: f64,
}

impl<'a> Table<'a> {
    /// Wraps a run's channels (at least two samples).
    pub fn new(channels: &'a Channels) -> Result<Self, CertError> {
        match channels.rows.as_slice() {
            [a, b, ..] => Ok(Table {
                channels,
                dt: b[0] - a[0],
            }),
            _ => Err(CertError::Channel("fewer than two samples".into())),
        }
    }

    /// Time of every sample, ms.
    fn time_ms(&self) -> Vec<f64> {
        self.channels.rows.iter().map(|r| r[0] * 1e3).collect()
    }

    /// The raw column whose name is `name` followed by its unit.
    fn raw(&self, name: &str) -> Result<Vec<f64>, CertError> {
        let prefix = format!("{name} (");
        let k = self
            .channels
            .names
            .iter()
            .position(|n| n.starts_with(&prefix))
            .ok_or_else(|| CertError::Channel(format!("no channel '{name}'")))?;
        Ok(self.channels.rows.iter().map(|r| r[k]).collect())
    }

    /// The column `name` filtered with `cfc`.
    fn filtered(&self, name: &str, cfc: Cfc) -> Result<Vec<f64>, CertError> {
        let s = Signal::new(0.0, self.dt, self.raw(name)?);
        CfcFilter::new(cfc)
            .apply(&s)
            .map(|s| s.values)
            .map_err(|e| CertError::Channel(format!("{name}: {e}")))
    }
}

/// Index and value of the largest sample.
fn peak(y: &[f64]) -> (usize, f64) {
    y.iter().copied().enumerate().fold(
        (0, f64::NEG_INFINITY),
        |a, (i, v)| if v > a.1 { (i, v) } else { a },
    )
}

/// Time (ms) of the first sample after index `from` at or below zero (NaN: none).
fn first_zero(t: &[f64], y: &[f64], from: usize) -> f64 {
    (from..y.len())
        .find(|&k| y[k] <= 0.0)
        .map_or(f64::NAN, |k| t[k])
}

/// Largest rise after a fall, either side of the peak, as % of the peak:
/// 0 for a unimodal pulse (572.32: oscillations < 10 % of the peak).
fn secondary_peak_percent(y: &[f64]) -> f64 {
    let (k, p) = peak(y);
    let rebound = |it: &mut dyn Iterator<Item = f64>| {
        let mut low = f64::INFINITY;
        let mut worst: f64 = 0.0;
        for v in it {
            low = low.min(v);
            worst = worst.max(v - low);
        }
        worst
    };
    let after = rebound(&mut y[k..].iter().copied());
    let before = rebound(&mut y[..=k].iter().rev().copied());
    100.0 * after.max(before) / p
}

/// The g lines of a trace.
fn limits(pairs: &[(&str, f64)]) -> Vec<(String, f64)> {
    pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect()
}

/// §572.32: peak resultant 225–275 g, lateral ≤ 15 g, unimodal.
pub fn head_drop(ch: &Table) -> Result<Outcome, CertError> {
    let a: Vec<Vec<f64>> = ["head_ax", "head_ay", "head_az"]
        .iter()
        .map(|n| ch.filtered(n, Cfc::C1000))
        .collect::<Result<_, _>>()?;
    let res: Vec<f64> = (0..a[0].len())
        .map(|k| (a[0][k].powi(2) + a[1][k].powi(2) + a[2][k].powi(2)).sqrt() / G)
        .collect();
    let lateral = a[1].iter().fold(0.0f64, |m, v| m.max(v.abs())) / G;
    let t = ch.time_ms();
    let (_, p) = peak(&res);
    Ok(Outcome {
        test: Test::HeadDrop,
        checks: vec![
            Check::new("peak resultant acceleration", "g", p, 225.0, 275.0),
            Check::new("peak lateral acceleration", "g", lateral, 0.0, 15.0),
            Check::new(
                "secondary peak (unimodal)",
                "% of peak",
                secondary_peak_percent(&res),
                0.0,
                10.0,
            ),
        ],
        traces: vec![Trace {
            name: "resultant head acceleration (g)".into(),
            x_label: "time (ms)".into(),
            x: t,
            y: res,
            limits: limits(&[
                ("225 g, 49 CFR 572.32", 225.0),
                ("275 g, 49 CFR 572.32", 275.0),
            ]),
            window: None,
        }],
    })
}

/// Corridors of one neck pendulum test (§572.33; times in ms, angles in
/// degrees, moments in N·m as signed in the CFR).
pub struct NeckCorridors {
    /// +1 flexion, −1 extension: the sense of rotation and moment.
    pub sign: f64,
    /// Peak plane D rotation, deg.
    pub rotation: [f64; 2],
    /// Time of the rotation peak, ms.
    pub rotation_time: [f64; 2],
    /// Time the rotation comes back through 0, ms.
    pub rotation_zero: [f64; 2],
    /// Peak OC moment, N·m (signed).
    pub moment: [f64; 2],
    /// Time of the moment peak, ms.
    pub moment_time: [f64; 2],
    /// Time the moment first decays to 0, ms.
    pub moment_zero: [f64; 2],
    /// Pendulum deceleration at 10, 20 and 30 ms, g.
    pub pulse: [[f64; 2]; 3],
    /// Time the decaying pulse first crosses 5 g, ms.
    pub pulse_5g: [f64; 2],
}

/// §572.33 flexion corridors [V] (49 CFR 572.33).
pub const FLEXION: NeckCorridors = NeckCorridors {
    sign: 1.0,
    rotation: [64.0, 78.0],
    rotation_time: [57.0, 64.0],
    rotation_zero: [113.0, 128.0],
    moment: [88.1, 108.5],
    moment_time: [47.0, 58.0],
    moment_zero: [97.0, 107.0],
    pulse: [[22.5, 27.5], [17.6, 22.6], [12.5, 18.5]],
    pulse_5g: [34.0, 42.0],
};

/// §572.33 extension corridors [V] (49 CFR 572.33).
pub const EXTENSION: NeckCorridors = NeckCorridors {
    sign: -1.0,
    rotation: [81.0, 106.0],
    rotation_time: [72.0, 82.0],
    rotation_zero: [147.0, 174.0],
    moment: [-80.0, -52.9],
    moment_time: [65.0, 79.0],
    moment_zero: [120.0, 148.0],
    pulse: [[17.2, 21.2], [14.0, 19.0], [11.0, 16.0]],
    pulse_5g: [38.0, 46.0],
};

/// The prescribed pendulum deceleration |a_x| (g) of a `[pulse]` table at `t` s.
fn pulse_g(model: &CaseFile, t: f64) -> Result<f64, CertError> {
    let Some(Pulse::Table { table }) = &model.pulse else {
        return Err(CertError::Channel(
            "the neck case needs a [pulse] table".into(),
        ));
    };
    let rows: Vec<[f64; 2]> = table.iter().map(|r| [r[0], r[1].abs() / G]).collect();
    let last = rows.last().map_or(0.0, |r| r[0]);
    Ok(if t > last {
        0.0
    } else {
        Curve::new(&rows).eval(t)
    })
}

/// §572.33: the prescribed pendulum pulse, plane D rotation (head relative
/// to the pendulum = both neck pivots) and the OC moment (upper-neck My about
/// the condyle, CFC 600).
pub fn neck(
    ch: &Table,
    model: &CaseFile,
    test: Test,
    c: &NeckCorridors,
) -> Result<Outcome, CertError> {
    let mut checks = Vec::new();
    for (k, band) in c.pulse.iter().enumerate() {
        let ms = 10.0 * (k + 1) as f64;
        let name = format!("pendulum deceleration at {ms} ms");
        checks.push(Check::new(
            &name,
            "g",
            pulse_g(model, ms * 1e-3)?,
            band[0],
            band[1],
        ));
    }
    let crossing = (300..1000)
        .map(|k| k as f64 * 0.1)
        .find(|&ms| pulse_g(model, ms * 1e-3).is_ok_and(|g| g <= 5.0))
        .unwrap_or(f64::NAN);
    checks.push(Check::new(
        "pendulum pulse down to 5 g",
        "ms",
        crossing,
        c.pulse_5g[0],
        c.pulse_5g[1],
    ));
    let (lower, oc) = (ch.raw("neck_lower_flexion")?, ch.raw("neck_upper_flexion")?);
    let rot: Vec<f64> = lower
        .iter()
        .zip(&oc)
        .map(|(a, b)| c.sign * (a + b).to_degrees())
        .collect();
    let moment: Vec<f64> = ch
        .filtered("neck_upper_my", Cfc::C600)?
        .iter()
        .map(|m| c.sign * m)
        .collect();
    let t = ch.time_ms();
    let (kr, r) = peak(&rot);
    let (km, m) = peak(&moment);
    let ck = |n: &str, u, v, l: [f64; 2]| Check::new(n, u, v, l[0], l[1]);
    checks.extend([
        ck("peak rotation", "deg", r, c.rotation),
        ck("time of peak rotation", "ms", t[kr], c.rotation_time),
        ck(
            "rotation back through 0",
            "ms",
            first_zero(&t, &rot, kr),
            c.rotation_zero,
        ),
        ck("peak OC moment", "N.m", c.sign * m, c.moment),
        ck("time of peak OC moment", "ms", t[km], c.moment_time),
        ck(
            "OC moment decays to 0",
            "ms",
            first_zero(&t, &moment, km),
            c.moment_zero,
        ),
    ]);
    Ok(Outcome {
        test,
        checks,
        traces: vec![
            Trace {
                name: "plane D rotation (deg)".into(),
                x_label: "time (ms)".into(),
                x: t.clone(),
                y: rot.clone(),
                limits: vec![
                    (
                        format!("peak {:.0} deg lower, 49 CFR 572.33", c.rotation[0]),
                        c.rotation[0],
                    ),
                    (
                        format!("peak {:.0} deg upper, 49 CFR 572.33", c.rotation[1]),
                        c.rotation[1],
                    ),
                ],
                window: Some((
                    "time of peak".into(),
                    c.rotation_time[0],
                    c.rotation_time[1],
                )),
            },
            Trace {
                name: "OC moment (N.m)".into(),
                x_label: "time (ms)".into(),
                x: t,
                y: moment.iter().map(|v| c.sign * v).collect(),
                limits: vec![
                    (
                        format!("peak {:.1} N·m, 49 CFR 572.33", c.moment[0]),
                        c.moment[0],
                    ),
                    (
                        format!("peak {:.1} N·m, 49 CFR 572.33", c.moment[1]),
                        c.moment[1],
                    ),
                ],
                window: Some(("time of peak".into(), c.moment_time[0], c.moment_time[1])),
            },
        ],
    })
}

/// Mass of the body `name` in the case (the probe), kg.
fn body_mass(model: &CaseFile, name: &str) -> Result<f64, CertError> {
    model
        .bodies
        .iter()
        .find(|b| b.name == name)
        .map(|b| b.mass)
        .ok_or_else(|| CertError::Channel(format!("no body '{name}' in the case")))
}

/// Hysteresis of a force–deflection loop: (loading area − unloading area) /
/// loading area, %, loading up to the deepest deflection.
fn hysteresis_percent(d: &[f64], f: &[f64]) -> f64 {
    let (k, _) = peak(d);
    let area = |r: std::ops::Range<usize>| -> f64 {
        r.map(|i| 0.5 * (f[i] + f[i + 1]).max(0.0) * (d[i + 1] - d[i]))
            .sum()
    };
    let load = area(0..k);
    let unload = -area(k..d.len() - 1);
    100.0 * (load - unload) / load
}

/// §572.34: probe force 5160–5894 N, sternum deflection 63.5–72.6 mm,
/// hysteresis 69–85 %.
pub fn thorax(ch: &Table, model: &CaseFile) -> Result<Outcome, CertError> {
    let m = body_mass(model, "thorax_probe")?;
    let force: Vec<f64> = ch
        .filtered("thorax_probe_ax", Cfc::C180)?
        .iter()
        .map(|a| m * a)
        .collect();
    let defl: Vec<f64> = ch
        .filtered("chest_deflection", Cfc::C180)?
        .iter()
        .map(|d| -1e3 * d)
        .collect();
    let (_, fp) = peak(&force);
    let (_, dp) = peak(&defl);
    Ok(Outcome {
        test: Test::ThoraxImpact,
        checks: vec![
            Check::new("peak probe force", "N", fp, 5160.0, 5894.0),
            Check::new("peak sternum deflection", "mm", dp, 63.5, 72.6),
            Check::new(
                "hysteresis",
                "%",
                hysteresis_percent(&defl, &force),
                69.0,
                85.0,
            ),
        ],
        traces: vec![
            Trace {
                name: "probe force (N)".into(),
                x_label: "sternum deflection (mm)".into(),
                x: defl.clone(),
                y: force.clone(),
                limits: limits(&[
                    ("5160 N, 49 CFR 572.34", 5160.0),
                    ("5894 N, 49 CFR 572.34", 5894.0),
                ]),
                window: Some(("deflection corridor".into(), 63.5, 72.6)),
            },
            Trace {
                name: "sternum deflection (mm)".into(),
                x_label: "time (ms)".into(),
                x: ch.time_ms(),
                y: defl,
                limits: limits(&[
                    ("63.5 mm, 49 CFR 572.34", 63.5),
                    ("72.6 mm, 49 CFR 572.34", 72.6),
                ]),
                window: None,
            },
        ],
    })
}

/// §572.35(b): peak knee force (probe mass × deceleration) 4715–5783 N.
pub fn knee(ch: &Table, model: &CaseFile) -> Result<Outcome, CertError> {
    let m = body_mass(model, "knee_probe")?;
    let force: Vec<f64> = ch
        .filtered("knee_probe_ax", Cfc::C600)?
        .iter()
        .map(|a| m * a)
        .collect();
    let femur = ch.filtered("femur_left_fz", Cfc::C600)?;
    let (_, fp) = peak(&force);
    let t = ch.time_ms();
    Ok(Outcome {
        test: Test::KneeImpact,
        checks: vec![Check::new("peak knee force", "N", fp, 4715.0, 5783.0)],
        traces: vec![
            Trace {
                name: "knee probe force (N)".into(),
                x_label: "time (ms)".into(),
                x: t.clone(),
                y: force,
                limits: limits(&[
                    ("4715 N, 49 CFR 572.35(b)", 4715.0),
                    ("5783 N, 49 CFR 572.35(b)", 5783.0),
                ]),
                window: None,
            },
            Trace {
                name: "femur axial force (N)".into(),
                x_label: "time (ms)".into(),
                x: t,
                y: femur,
                limits: Vec::new(),
                window: None,
            },
        ],
    })
}

/// The abscissa where `y` first reaches `level` (linear between samples; NaN: never).
fn first_reach(x: &[f64], y: &[f64], level: f64) -> f64 {
    (1..y.len()).find(|&k| y[k] >= level).map_or(f64::NAN, |k| {
        let f = ((level - y[k - 1]) / (y[k] - y[k - 1])).clamp(0.0, 1.0);
        x[k - 1] + f * (x[k] - x[k - 1])
    })
}

/// §572.35(c): femur lifted about the left hip; the torque is the moment the
/// pelvis mount takes about the hip centre (J211 My, flexion negative; CFC
/// 60, quasi-static), the angle the hip joint's rotation. ≤ 94.9 N·m at 30°,
/// 203.4 N·m reached at 40–50°.
pub fn hip_flexion(ch: &Table) -> Result<Outcome, CertError> {
    let q: Vec<Vec<f64>> = (0..3)
        .map(|k| ch.raw(&format!("hip_left_q{k}")))
        .collect::<Result<_, _>>()?;
    let angle: Vec<f64> = (0..q[0].len())
        .map(|k| {
            (q[0][k].powi(2) + q[1][k].powi(2) + q[2][k].powi(2))
                .sqrt()
                .to_degrees()
        })
        .collect();
    let torque: Vec<f64> = ch
        .filtered("pelvis_mount_my", Cfc::C60)?
        .iter()
        .map(|m| -m)
        .collect();
    let at_30 = first_reach(&torque, &angle, 30.0);
    Ok(Outcome {
        test: Test::HipFlexion,
        checks: vec![
            Check::new("torque at 30°", "N.m", at_30, f64::NEG_INFINITY, 94.9),
            Check::new(
                "angle where 203.4 N.m is reached",
                "deg",
                first_reach(&angle, &torque, 203.4),
                40.0,
                50.0,
            ),
        ],
        traces: vec![Trace {
            name: "hip flexion torque (N.m)".into(),
            x_label: "flexion angle (deg)".into(),
            x: angle,
            y: torque,
            limits: limits(&[
                ("94.9 N·m, 49 CFR 572.35(c)", 94.9),
                ("203.4 N·m, 49 CFR 572.35(c)", 203.4),
            ]),
            window: Some(("203.4 N.m reached".into(), 40.0, 50.0)),
        }],
    })
}
