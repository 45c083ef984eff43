//! The entrance-speed search and the integrator against independent checks:
//! a synthetic predicate, an adaptive Dormand–Prince oracle (ode_solvers),
//! mirror symmetry, step convergence, and the quasi-static SIS lift speed of
//! linear tyres.

use injury_sim::vehicle::body::{Plant, State};
use injury_sim::vehicle::data::Wheel;
use injury_sim::vehicle::run::Lift;
use injury_sim::vehicle::search::{find_lift, SearchSettings};
use injury_sim::vehicle::steer::Program;
use injury_sim::vehicle::table::search;
use injury_sim::vehicle::{DynamicsFile, Manoeuvre, Scenario, SteerScale, Vehicle};
use ode_solvers::{Dopri5, System};

fn file() -> DynamicsFile {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("vehicle_geometry/three_wheeler/dynamics.toml");
    DynamicsFile::load(&path).unwrap()
}

fn j_turn(f: &DynamicsFile, p: u32) -> Scenario {
    let v = Vehicle::new(f, p, f.estimates()).unwrap();
    let scale = SteerScale {
        sis_steer_deg: 1.82,
        a_deg: f.configuration(p).unwrap().paper_a_deg,
    };
    Scenario::new(f, v, Manoeuvre::JTurn, scale)
}

fn settings() -> SearchSettings {
    SearchSettings {
        start: 5.0,
        coarse_step: 1.0,
        fine_step: 0.1,
        tolerance: 0.005,
        max: 30.0,
    }
}

#[test]
fn e18_search_on_a_synthetic_predicate() {
    let lift = |v: f64| -> Result<Option<Lift>, ()> {
        Ok((v >= 7.981).then_some(Lift {
            wheel: Wheel::RearRight,
            time_s: 1.0,
            speed_m_s: v,
            roll_rad: 0.0,
            lateral_m_s2: 0.0,
            state: State::zeros(),
        }))
    };
    let s = find_lift(settings(), lift).unwrap();
    let f = s.found.unwrap();
    assert_eq!(f.coarse, 8.0);
    assert!((f.grid - 8.0).abs() < 1e-12, "grid {}", f.grid);
    assert!(
        f.refined >= 7.981 && f.refined - 7.981 <= 0.005,
        "refined {}",
        f.refined
    );
    assert_eq!(format!("{:.2}", f.refined), "7.98");
    let never = |_: f64| -> Result<Option<Lift>, ()> { Ok(None) };
    let none = find_lift(settings(), never).unwrap();
    assert!(none.found.is_none());
    assert_eq!(none.trials.len(), 26, "5, 6, …, 30 m/s");
}

struct Oracle<'a> {
    plant: Plant<'a>,
    program: Program,
}

impl System<f64, State> for Oracle<'_> {
    fn system(&self, t: f64, y: &State, dy: &mut State) {
        *dy = self.plant.rates(t, y, self.program.steer(t)).dy;
    }

    fn solout(&mut self, _t: f64, y: &State, _dy: &State) -> bool {
        (0..3).any(|i| self.plant.corner(y, i).0 <= 0.0)
    }
}

/// First lift time by Dopri5 (rtol = atol = 1e-10, dense output every
/// 0.1 ms, the crossing interpolated linearly), or None.
fn oracle_lift(s: &Scenario, speed: f64) -> Option<f64> {
    let program = s.program();
    let end = program.end_s;
    let plant = s.plant(speed);
    let y0 = plant.initial_state(speed);
    let oracle = Oracle {
        plant: plant.clone(),
        program,
    };
    let mut solver = Dopri5::new(oracle, 0.0, end, 1e-4, y0, 1e-10, 1e-10);
    solver.integrate().unwrap();
    let force = |y: &State| {
        (0..3)
            .map(|i| plant.corner(y, i).0)
            .fold(f64::INFINITY, f64::min)
    };
    let (t, y) = (solver.x_out(), solver.y_out());
    (1..t.len()).find(|&k| force(&y[k]) <= 0.0).map(|k| {
        let (f0, f1) = (force(&y[k - 1]), force(&y[k]));
        t[k - 1] + (t[k] - t[k - 1]) * f0 / (f0 - f1)
    })
}

#[test]
fn oracle_dopri5_agrees_on_lift_time_and_lift_speed() {
    let f = file();
    let s = j_turn(&f, 0);
    let found = search(&s).unwrap().found.unwrap();
    let ours = s.lift(found.refined + 0.05).unwrap().unwrap().time_s;
    let theirs = oracle_lift(&s, found.refined + 0.05).unwrap();
    assert!(
        (ours - theirs).abs() < 1e-3,
        "lift time RK4 {ours} s, Dopri5 {theirs} s"
    );
    let oracle = find_lift(settings(), |v| -> Result<Option<Lift>, ()> {
        Ok(oracle_lift(&s, v).map(|t| Lift {
            wheel: Wheel::RearRight,
            time_s: t,
            speed_m_s: v,
            roll_rad: 0.0,
            lateral_m_s2: 0.0,
            state: State::zeros(),
        }))
    })
    .unwrap()
    .found
    .unwrap();
    assert!(
        (found.refined - oracle.refined).abs() <= 0.005,
        "lift speed RK4 {} m/s, Dopri5 {} m/s",
        found.refined,
        oracle.refined
    );
}

#[test]
fn e19_mirror_image_lifts_at_the_same_speed_on_the_other_wheel() {
    let f = file();
    let right = j_turn(&f, 1);
    let mut left = right.clone();
    left.sense = 1.0;
    let (r, l) = (
        search(&right).unwrap().found.unwrap(),
        search(&left).unwrap().found.unwrap(),
    );
    assert!(
        (r.refined - l.refined).abs() <= 1e-12 * r.refined,
        "{} vs {}",
        r.refined,
        l.refined
    );
    assert_eq!(r.lift.wheel, Wheel::RearRight);
    assert_eq!(l.lift.wheel, Wheel::RearLeft);
    assert!((r.lift.time_s - l.lift.time_s).abs() < 1e-9);
}

#[test]
fn e20_halving_the_step_moves_the_lift_speed_by_less_than_the_tolerance() {
    let f = file();
    for kind in [Manoeuvre::JTurn, Manoeuvre::Rer] {
        let mut s = j_turn(&f, 2);
        s.manoeuvre = kind;
        let coarse = search(&s).unwrap().found.unwrap().refined;
        s.step_s /= 2.0;
        let fine = search(&s).unwrap().found.unwrap().refined;
        assert!(
            (coarse - fine).abs() < 0.005,
            "{kind:?}: h {coarse} m/s, h/2 {fine} m/s"
        );
    }
}

#[test]
fn e9_sis_lift_speed_of_neutral_linear_tyres_is_quasi_static() {
    // Linear load-proportional tyres (K = 0), default springs, 0 passengers:
    // the inner rear lifts at a_y,L = t·a/(2hL) − 2·N_R/(k_r·t) = 5.43 m/s²,
    // reached on the SIS hold when V² · sin δmax / L = a_y,L. Rolling
    // resistance off: the outer rear's larger share is a yaw moment (about
    // 2.5 % of the tyres' at 0.55 g) that the steady-turn relation leaves out.
    let mut f = file();
    f.tyre.rolling_resistance = 0.0;
    f.tyre.pdy1 *= 10.0;
    f.tyre.pky2 = 1e6;
    f.tyre.pky1 = 3.5e6;
    let v = Vehicle::new(&f, 0, f.estimates()).unwrap();
    let (a, h, l, t) = (v.cg_to_front_m, v.cg_height_m, v.wheelbase_m, v.track_m);
    let ay_lift = 9.81
        * (t * a / (2.0 * h * l) - 2.0 * v.corners[2].static_load_n / (v.corners[2].rate_n_m * t));
    assert!((ay_lift - 5.43).abs() < 0.01, "a_y,L {ay_lift}");
    let s = Scenario::new(
        &f,
        v,
        Manoeuvre::Sis,
        SteerScale {
            sis_steer_deg: 1.82,
            a_deg: 1.0,
        },
    );
    let found = search(&s).unwrap().found.unwrap();
    let lift = found.lift;
    let delta = 1.82f64.to_radians();
    let predicted = (ay_lift * l / delta.sin()).sqrt();
    assert!(
        lift.time_s > 21.0,
        "lift at the full steer, not on the ramp: {} s",
        lift.time_s
    );
    // The lift itself happens at the compliant threshold (as in e4)...
    assert!(
        ((-lift.lateral_m_s2 - ay_lift) / ay_lift).abs() < 0.015,
        "a_y at lift {} m/s², threshold {ay_lift} m/s²",
        -lift.lateral_m_s2
    );
    // ...and the speed at lift is the neutral-steer quasi-static one within
    // 2 %, not the 1 % first hoped for: at 1.82° two second-order effects of
    // the model remain, a 2.4 % understeer (the outer rear rolls faster, so
    // the more loaded tyre has the smaller slip angle; measured r/δ = 0.976
    // V/L at 15 m/s) and the roll transient where the steer ramp ends.
    assert!(
        ((lift.speed_m_s - predicted) / predicted).abs() < 0.02,
        "speed at lift {} m/s, quasi-static {predicted} m/s (entrance {} m/s)",
        lift.speed_m_s,
        found.refined
    );
}
