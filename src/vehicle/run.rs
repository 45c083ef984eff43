//! Deterministic fixed-step RK4 integration of one manoeuvre: steps land on
//! the steer breakpoints, and the wheel-lift event (an unclamped corner
//! force reaching zero) and the countersteer trigger are located inside the
//! step by bisection on the step length.

use super::body::{forward_speed, horizontal_lateral, orientation, Plant, Rates, State};
use super::data::Wheel;
use super::error::VehicleError;
use super::steer::Program;

/// Event times are located to this, s.
const EVENT_TOLERANCE_S: f64 = 1e-9;
/// A run stops when the body has rolled this far (beyond the rigid tip-over
/// angle the wheel-only model no longer describes the vehicle), rad.
pub const ROLL_LIMIT_RAD: f64 = 0.6;

/// Integration settings of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    pub step_s: f64,
    /// Keep a sample this often (None: keep none, as in a speed search).
    pub record_interval_s: Option<f64>,
    /// Stop at the first wheel lift (speed search) or run on.
    pub stop_at_lift: bool,
}

/// The first wheel lift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lift {
    pub wheel: Wheel,
    pub time_s: f64,
    /// CG forward speed at lift, m/s.
    pub speed_m_s: f64,
    pub roll_rad: f64,
    /// Road-plane lateral acceleration at lift, m/s².
    pub lateral_m_s2: f64,
    pub state: State,
}

/// One recorded instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub state: State,
    pub steer: f64,
    pub rates: Rates,
}

/// What a run produced.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    pub lift: Option<Lift>,
    /// When the countersteer started (RER), s.
    pub trigger_s: Option<f64>,
    pub samples: Vec<Sample>,
    pub end_s: f64,
    /// Whether the run stopped at the roll limit.
    pub roll_limited: bool,
}

/// The ZYX roll angle of a state, rad.
fn roll(y: &State) -> f64 {
    orientation(y).euler_angles().0
}

/// One classical RK4 step of length `h` from `(t, y)` (the steer program
/// has no breakpoint inside the step).
pub fn rk4(plant: &Plant, program: &Program, t: f64, y: &State, h: f64) -> State {
    let f = |t: f64, y: &State| plant.rates(t, y, program.steer(t)).dy;
    let k1 = f(t, y);
    let k2 = f(t + h / 2.0, &(y + k1 * (h / 2.0)));
    let k3 = f(t + h / 2.0, &(y + k2 * (h / 2.0)));
    let k4 = f(t + h, &(y + k3 * h));
    let mut next = y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    let q = next.fixed_rows::<4>(3).normalize();
    next.fixed_rows_mut::<4>(3).copy_from(&q);
    next
}

/// The shortest sub-step `s ∈ (0, h]` after which `hit` holds (it does not
/// at 0 and does at `h`), and the state there.
fn locate(
    plant: &Plant,
    program: &Program,
    t: f64,
    y: &State,
    h: f64,
    hit: impl Fn(&State) -> bool,
) -> (f64, State) {
    let (mut lo, mut hi) = (0.0, h);
    let mut at_hi = rk4(plant, program, t, y, h);
    while hi - lo > EVENT_TOLERANCE_S {
        let mid = 0.5 * (lo + hi);
        let ym = rk4(plant, program, t, y, mid);
        if hit(&ym) {
            hi = mid;
            at_hi = ym;
        } else {
            lo = mid;
        }
    }
    (hi, at_hi)
}

fn sample(plant: &Plant, program: &Program, t: f64, y: &State) -> Sample {
    let steer = program.steer(t);
    Sample {
        t,
        state: *y,
        steer,
        rates: plant.rates(t, y, steer),
    }
}

/// Runs `program` from static equilibrium at forward speed `speed`.
pub fn simulate(
    plant: &Plant,
    mut program: Program,
    speed: f64,
    options: RunOptions,
    name: &str,
) -> Result<Run, VehicleError> {
    let h = options.step_s;
    let mut t = 0.0;
    let mut y = plant.initial_state(speed);
    let mut samples = Vec::new();
    let mut next_record = 0.0;
    let mut lift = None;
    let mut trigger_s = None;
    let mut roll_limited = false;
    while t < program.end_s - 1e-12 {
        if let Some(dt) = options.record_interval_s {
            if t >= next_record - 1e-9 {
                samples.push(sample(plant, &program, t, &y));
                next_record += dt;
            }
        }
        let grid = ((t / h + 1e-9).floor() + 1.0) * h;
        let mut t1 = grid.min(program.end_s);
        if let Some(b) = program.next_breakpoint(t) {
            t1 = t1.min(b);
        }
        let mut y1 = rk4(plant, &program, t, &y, t1 - t);
        if !y1.iter().all(|v| v.is_finite()) {
            return Err(VehicleError::Diverged {
                manoeuvre: name.into(),
                speed_m_s: speed,
                time_s: t1,
            });
        }
        let mut fire = false;
        if let Some(tr) = program.trigger {
            if t1 >= tr.from_s - 1e-12 {
                if t < tr.from_s - 1e-12 {
                    fire = tr.met(y1[10]);
                } else if !tr.met(y[10]) && tr.met(y1[10]) {
                    let (s, ys) = locate(plant, &program, t, &y, t1 - t, |z| tr.met(z[10]));
                    (t1, y1) = (t + s, ys);
                    fire = true;
                }
            }
        }
        if lift.is_none() {
            let up = |z: &State| plant.corners(z).iter().any(|c| c.0 <= 0.0);
            if up(&y1) {
                let (s, ys) = locate(plant, &program, t, &y, t1 - t, up);
                let i = (0..3).find(|&i| plant.corner(&ys, i).0 <= 0.0).unwrap_or(0);
                let rates = plant.rates(t + s, &ys, program.steer(t + s));
                lift = Some(Lift {
                    wheel: Wheel::ALL[i],
                    time_s: t + s,
                    speed_m_s: forward_speed(&ys),
                    roll_rad: roll(&ys),
                    lateral_m_s2: horizontal_lateral(&ys, &rates.acceleration),
                    state: ys,
                });
                if options.stop_at_lift {
                    if options.record_interval_s.is_some() {
                        samples.push(sample(plant, &program, t + s, &ys));
                    }
                    return Ok(Run {
                        lift,
                        trigger_s,
                        samples,
                        end_s: t + s,
                        roll_limited,
                    });
                }
                fire = false;
                (t1, y1) = (t + s, ys);
            }
        }
        if fire {
            program.countersteer(t1);
            trigger_s = Some(t1);
        }
        (t, y) = (t1, y1);
        if roll(&y).abs() > ROLL_LIMIT_RAD {
            roll_limited = true;
            break;
        }
    }
    if options.record_interval_s.is_some() {
        samples.push(sample(plant, &program, t, &y));
    }
    Ok(Run {
        lift,
        trigger_s,
        samples,
        end_s: t,
        roll_limited,
    })
}
