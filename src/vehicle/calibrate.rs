//! Calibration in the open: Nelder–Mead (argmin) over three physically
//! bounded parameters — rear corner rate, tyre degressivity PKY2 and the
//! front cornering-stiffness factor — fitted to the paper's headline SIS
//! result (A = 0.745° at 15.23 m/s) and headline J-turn and RER lift speeds
//! (7.98 and 9.00 m/s, nominal 2-passenger row). The fit and its residuals
//! are written into the data file's `[calibration]` table; a sensitivity
//! table moves each estimated parameter over its range.

use super::data::{DynamicsFile, Tuning, Vehicle};
use super::error::VehicleError;
use super::report::refined;
use super::scenario::Scenario;
use super::steer::{Manoeuvre, SteerScale};
use super::table::{characterise, parallel, search};
use super::tyre::pey1_for_peak;
use crate::model::ModelError;
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Bounds of the fitted parameters: rear rate for a 1.5–2.5 Hz corner
/// frequency of the 2-passenger rear corner (178.7 kg), PKY2 over the
/// 1.5–6 range of published tyres, front factor 0.3–1.5.
pub const BOUNDS: [(f64, f64); 3] = [(15_900.0, 44_100.0), (1.5, 6.0), (0.3, 1.5)];
/// Nelder–Mead iterations at most.
const MAX_ITERATIONS: u64 = 40;

/// The model's headline results for one tuning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Headline {
    pub a_deg: f64,
    /// Lowest lifting speeds (None: no lift up to the search maximum), m/s.
    pub j_turn: Option<f64>,
    pub rer: Option<f64>,
}

fn headline_scenarios(file: &DynamicsFile, vehicle: &Vehicle) -> [Scenario; 2] {
    let scale = SteerScale {
        sis_steer_deg: file.manoeuvres.headline_sis_steer_deg,
        a_deg: file.headline.a_deg,
    };
    [Manoeuvre::JTurn, Manoeuvre::Rer].map(|m| Scenario::new(file, vehicle.clone(), m, scale))
}

/// The headline SIS A and J-turn/RER lift speeds of `file` with `tuning`.
pub fn headline(file: &DynamicsFile, tuning: Tuning) -> Result<Headline, VehicleError> {
    let vehicle = Vehicle::new(file, file.headline.passengers, tuning)?;
    let m = &file.manoeuvres;
    let (_, range) = characterise(file, &vehicle, m.headline_sis_steer_deg, m.sis_speed_m_s)?;
    let speeds = parallel(headline_scenarios(file, &vehicle).to_vec(), |s| {
        search(&s).map(|r| refined(&r))
    });
    let mut it = speeds.into_iter();
    let (Some(j), Some(r)) = (it.next(), it.next()) else {
        return Err(VehicleError::Calibration("a search thread failed".into()));
    };
    Ok(Headline {
        a_deg: range.a_deg,
        j_turn: j?,
        rer: r?,
    })
}

/// Relative residuals (model − paper)/paper of A, J-turn and RER speeds; a
/// missing lift counts as the search maximum.
pub fn residuals(file: &DynamicsFile, h: &Headline) -> [f64; 3] {
    let max = file.manoeuvres.search_max_m_s;
    let t = &file.headline;
    [
        (h.a_deg - t.a_deg) / t.a_deg,
        (h.j_turn.unwrap_or(max) - t.j_turn_m_s) / t.j_turn_m_s,
        (h.rer.unwrap_or(max) - t.rer_m_s) / t.rer_m_s,
    ]
}

fn tuning_at(u: &[f64]) -> Tuning {
    let p: Vec<f64> = u
        .iter()
        .zip(BOUNDS)
        .map(|(x, (lo, hi))| lo + x.clamp(0.0, 1.0) * (hi - lo))
        .collect();
    Tuning {
        rear_rate_n_m: p[0],
        pky2: p[1],
        front_cornering_scale: p[2],
    }
}

struct Problem<'a> {
    file: &'a DynamicsFile,
    evaluations: &'a AtomicU64,
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let outside: f64 = u.iter().map(|x| (x - x.clamp(0.0, 1.0)).powi(2)).sum();
        let h = headline(self.file, tuning_at(u))
            .map_err(|e| argmin::core::Error::msg(e.to_string()))?;
        Ok(residuals(self.file, &h).iter().map(|r| r * r).sum::<f64>() + outside)
    }
}

/// The result of a calibration.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    pub start: Tuning,
    pub tuning: Tuning,
    pub headline: Headline,
    /// Relative residuals (model − paper)/paper of A, J-turn, RER.
    pub residuals: [f64; 3],
    /// The same in their units (model − paper): deg, m/s, m/s.
    pub differences: [f64; 3],
    /// The paper's values: A (deg), J-turn and RER lift speeds (m/s).
    pub targets: [f64; 3],
    pub cost: f64,
    pub evaluations: u64,
    pub iterations: u64,
}

impl Fit {
    /// A few lines for the terminal.
    pub fn describe(&self) -> String {
        let s = |x: Option<f64>| x.map_or("no lift".into(), |v| format!("{v:.3} m/s"));
        format!(
            "calibration (Nelder–Mead, {} iterations, {} evaluations, cost {:.3e}):\n  rear corner rate {:.0} N/m (start {:.0}; bounds {:.0}–{:.0})\n  PKY2 {:.3} (start {:.3}; bounds {}–{})\n  front cornering factor {:.3} (start {:.3}; bounds {}–{})\n  headline A {:.4} deg (paper {}, residual {:+.2} %), J-turn {} (paper {}, {:+.2} %), RER {} (paper {}, {:+.2} %)",
            self.iterations, self.evaluations, self.cost,
            self.tuning.rear_rate_n_m, self.start.rear_rate_n_m, BOUNDS[0].0, BOUNDS[0].1,
            self.tuning.pky2, self.start.pky2, BOUNDS[1].0, BOUNDS[1].1,
            self.tuning.front_cornering_scale, self.start.front_cornering_scale, BOUNDS[2].0, BOUNDS[2].1,
            self.headline.a_deg, self.targets[0], 100.0 * self.residuals[0],
            s(self.headline.j_turn), self.targets[1], 100.0 * self.residuals[1],
            s(self.headline.rer), self.targets[2], 100.0 * self.residuals[2]
        )
    }
}

/// Fits the three parameters, starting from the file's estimates.
pub fn calibrate(file: &DynamicsFile) -> Result<Fit, VehicleError> {
    let start = file.estimates();
    let u0: Vec<f64> = [start.rear_rate_n_m, start.pky2, start.front_cornering_scale]
        .iter()
        .zip(BOUNDS)
        .map(|(v, (lo, hi))| ((v - lo) / (hi - lo)).clamp(0.0, 1.0))
        .collect();
    let mut simplex = vec![u0.clone()];
    for i in 0..3 {
        let mut u = u0.clone();
        u[i] = if u[i] > 0.5 { u[i] - 0.2 } else { u[i] + 0.2 };
        simplex.push(u);
    }
    let fail = |e: argmin::core::Error| VehicleError::Calibration(e.to_string());
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-5)
        .map_err(fail)?;
    let evaluations = AtomicU64::new(0);
    let problem = Problem {
        file,
        evaluations: &evaluations,
    };
    let result = Executor::new(problem, solver)
        .configure(|s| s.max_iters(MAX_ITERATIONS))
        .run()
        .map_err(fail)?;
    let state = result.state();
    let best = state
        .get_best_param()
        .cloned()
        .ok_or_else(|| VehicleError::Calibration("no best point".into()))?;
    let tuning = tuning_at(&best);
    let h = headline(file, tuning)?;
    let residuals = residuals(file, &h);
    let t = &file.headline;
    let differences = [t.a_deg, t.j_turn_m_s, t.rer_m_s]
        .iter()
        .zip(residuals)
        .map(|(target, r)| target * r)
        .collect::<Vec<_>>();
    Ok(Fit {
        start,
        tuning,
        headline: h,
        residuals,
        differences: [differences[0], differences[1], differences[2]],
        targets: [t.a_deg, t.j_turn_m_s, t.rer_m_s],
        cost: state.get_best_cost(),
        evaluations: evaluations.load(Ordering::Relaxed),
        iterations: state.get_iter(),
    })
}

/// Replaces (or appends) the `[calibration]` table at the end of the data
/// file with the fit, keeping everything above it, atomically.
pub fn write_calibration(path: &Path, fit: &Fit) -> Result<(), VehicleError> {
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
        file: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    let marker = "# Fitted by `injury-sim manoeuvre calibrate`";
    let head = text
        .find(marker)
        .map_or(text.as_str(), |i| &text[..i])
        .trim_end();
    let t = &fit.tuning;
    let h = &fit.headline;
    let max = |x: Option<f64>| x.unwrap_or(f64::NAN);
    let section = format!(
        "{head}\n\n{marker} (Nelder-Mead, {} iterations, {} evaluations, cost {:e}) [C]:\n\
         # rear rate ({}-{} N/m), PKY2 ({}-{}) and front cornering factor ({}-{}), fitted to the\n\
         # headline A and J-turn/RER lift speeds of [headline]. The model then gave\n\
         # A = {} deg, J-turn {} m/s, RER {} m/s (start: {} N/m, {}, {});\n\
         # residual_* = model - paper, in deg and m/s.\n\
         [calibration]\nrear_rate_n_m = {}\npky2 = {}\nfront_cornering_scale = {}\n\
         residual_a_deg = {}\nresidual_j_turn_m_s = {}\nresidual_rer_m_s = {}\nevaluations = {}\n",
        fit.iterations,
        fit.evaluations,
        fit.cost,
        BOUNDS[0].0,
        BOUNDS[0].1,
        BOUNDS[1].0,
        BOUNDS[1].1,
        BOUNDS[2].0,
        BOUNDS[2].1,
        h.a_deg,
        max(h.j_turn),
        max(h.rer),
        fit.start.rear_rate_n_m,
        fit.start.pky2,
        fit.start.front_cornering_scale,
        t.rear_rate_n_m,
        t.pky2,
        t.front_cornering_scale,
        fit.differences[0],
        fit.differences[1],
        fit.differences[2],
        fit.evaluations
    );
    DynamicsFile::parse(&section, path)?;
    crate::report::write_atomically(path, section.as_bytes()).map_err(|e| ModelError::Io {
        file: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    Ok(())
}

/// One line of the sensitivity table.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    pub parameter: String,
    pub low: f64,
    pub high: f64,
    /// J-turn and RER lift speeds at the low and the high end, m/s.
    pub j_turn: [Option<f64>; 2],
    pub rer: [Option<f64>; 2],
}

/// The sensitivity table with its base values.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityTable {
    pub base_j_turn: Option<f64>,
    pub base_rer: Option<f64>,
    pub lines: Vec<Sensitivity>,
}

type Variant = Box<dyn Fn(&mut DynamicsFile, &mut Tuning, f64) + Sync>;

/// Moves each estimated parameter over its range (the others at `tuning`)
/// and reports the headline J-turn and RER lift speeds.
pub fn sensitivity(file: &DynamicsFile, tuning: Tuning) -> Result<SensitivityTable, VehicleError> {
    let damping = |f: &mut DynamicsFile, _: &mut Tuning, zeta: f64| {
        f.suspension.front_damping_n_s_m *= zeta / 0.3;
        f.suspension.rear_damping_n_s_m *= zeta / 0.3;
    };
    let peak = |f: &mut DynamicsFile, t: &mut Tuning, deg: f64| {
        let v = Vehicle::new(f, f.headline.passengers, *t);
        if let Ok(v) = v {
            f.tyre.pey1 = pey1_for_peak(&v.tyre, deg.to_radians());
        }
    };
    let params: Vec<(&str, f64, f64, Variant)> = vec![
        (
            "front corner rate (N/m)",
            13_090.0,
            36_360.0,
            Box::new(|f, _, v| f.suspension.front_rate_n_m = v),
        ),
        (
            "rear corner rate (N/m)",
            BOUNDS[0].0,
            BOUNDS[0].1,
            Box::new(|_, t, v| t.rear_rate_n_m = v),
        ),
        ("damping ratio", 0.2, 0.4, Box::new(damping)),
        ("PKY1", 7.4, 9.25, Box::new(|f, _, v| f.tyre.pky1 = v)),
        (
            "PKY2",
            BOUNDS[1].0,
            BOUNDS[1].1,
            Box::new(|_, t, v| t.pky2 = v),
        ),
        ("peak slip angle (deg)", 10.0, 16.0, Box::new(peak)),
        (
            "front cornering factor",
            BOUNDS[2].0,
            BOUNDS[2].1,
            Box::new(|_, t, v| t.front_cornering_scale = v),
        ),
    ];
    let mut jobs = vec![(file.clone(), tuning)];
    for (_, lo, hi, set) in &params {
        for v in [*lo, *hi] {
            let (mut f, mut t) = (file.clone(), tuning);
            set(&mut f, &mut t, v);
            jobs.push((f, t));
        }
    }
    let mut scenarios = Vec::new();
    for (f, t) in &jobs {
        let vehicle = Vehicle::new(f, f.headline.passengers, *t)?;
        scenarios.extend(headline_scenarios(f, &vehicle));
    }
    let speeds = parallel(scenarios, |s| search(&s).map(|r| refined(&r)))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let lines = params
        .iter()
        .enumerate()
        .map(|(i, (name, lo, hi, _))| {
            let k = 2 + 4 * i;
            Sensitivity {
                parameter: name.to_string(),
                low: *lo,
                high: *hi,
                j_turn: [speeds[k], speeds[k + 2]],
                rer: [speeds[k + 1], speeds[k + 3]],
            }
        })
        .collect();
    Ok(SensitivityTable {
        base_j_turn: speeds[0],
        base_rer: speeds[1],
        lines,
    })
}

fn speed(x: Option<f64>) -> String {
    x.map_or("no lift".into(), |v| format!("{v:.3}"))
}

impl Sensitivity {
    /// Parameter, range and the four lift speeds as text.
    fn cells(&self) -> [String; 7] {
        [
            self.parameter.clone(),
            self.low.to_string(),
            self.high.to_string(),
            speed(self.j_turn[0]),
            speed(self.j_turn[1]),
            speed(self.rer[0]),
            speed(self.rer[1]),
        ]
    }
}

impl SensitivityTable {
    /// The table for the terminal.
    pub fn describe(&self) -> String {
        let mut s = format!(
            "sensitivity of the headline lift speeds (base: J-turn {} m/s, RER {} m/s)\n{:<26} {:>9} {:>9} | {:>8} {:>8} | {:>8} {:>8}\n",
            speed(self.base_j_turn), speed(self.base_rer), "parameter", "low", "high", "J low", "J high", "RER low", "RER high"
        );
        for l in &self.lines {
            let c = l.cells();
            s += &format!(
                "{:<26} {:>9} {:>9} | {:>8} {:>8} | {:>8} {:>8}\n",
                c[0], c[1], c[2], c[3], c[4], c[5], c[6]
            );
        }
        s
    }

    /// Writes sensitivity.csv.
    pub fn write(&self, path: &Path) -> Result<(), crate::report::ReportError> {
        let mut text = String::from("parameter,low,high,J-turn at low (m/s),J-turn at high (m/s),RER at low (m/s),RER at high (m/s)\n");
        text += &format!(
            "base,,,{},{},{},{}\n",
            speed(self.base_j_turn),
            speed(self.base_j_turn),
            speed(self.base_rer),
            speed(self.base_rer)
        );
        for l in &self.lines {
            text += &(l.cells().join(",") + "\n");
        }
        crate::report::write_atomically(path, text.as_bytes()).map_err(|e| {
            crate::report::ReportError::Io {
                path: path.to_path_buf(),
                source: e,
            }
        })
    }
}
