//! `injury-sim manoeuvre sis|j-turn|rer|straight --passengers N (--speed V | --find-lift)`
//! (optionally with a lateral impact, `--side-impact DV --impact-duration S`,
//! and a pothole, `--pothole DEPTH@inner|outer`),
//! `injury-sim manoeuvre table` and `injury-sim manoeuvre calibrate`: the
//! three-wheeler's rollover manoeuvres (src/vehicle).

use super::data_root::data_root;
use clap::{Args as ClapArgs, ValueEnum};
use injury_sim::report::{format_table, SummaryRow};
use injury_sim::vehicle::body::orientation;
use injury_sim::vehicle::body::State;
use injury_sim::vehicle::body_contact::BodyContactData;
use injury_sim::vehicle::calibrate::{calibrate, sensitivity, write_calibration};
use injury_sim::vehicle::data::{TriggerMode, Wheel};
use injury_sim::vehicle::impact::{SideImpact, DEFAULT_START_S};
use injury_sim::vehicle::motion_file::{write_motion, write_state};
use injury_sim::vehicle::report::{refined, write_run, write_search, write_table};
use injury_sim::vehicle::road::{PotholeSpec, Road, Side};
use injury_sim::vehicle::run::Run;
use injury_sim::vehicle::search::Search;
use injury_sim::vehicle::sis::linear_range;
use injury_sim::vehicle::table::{search, steer_scale, table};
use injury_sim::vehicle::{
    DynamicsFile, Inputs, Manoeuvre, Scenario, Vehicle, BODY_CONTACT_FILE, DYNAMICS_FILE,
};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// Arguments of `injury-sim manoeuvre`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// What to run.
    #[arg(value_enum)]
    kind: Kind,
    /// Passengers behind the driver, 0..3 (Table 2 rows).
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    passengers: i64,
    /// Entrance speed, m/s.
    #[arg(long, allow_hyphen_values = true)]
    speed: Option<f64>,
    /// Search for the lowest entrance speed at which a wheel lifts.
    #[arg(long)]
    find_lift: bool,
    /// Steer scale of the J-turn and RER.
    #[arg(long, value_enum, default_value_t = InputsArg::Table3)]
    inputs: InputsArg,
    /// First steer to the left instead of the paper's right.
    #[arg(long)]
    mirror: bool,
    /// RER countersteer trigger (default: the vehicle data file's).
    #[arg(long, value_enum)]
    rer_trigger: Option<TriggerArg>,
    /// RER trigger threshold, deg/s.
    #[arg(long, allow_hyphen_values = true)]
    rer_threshold: Option<f64>,
    /// Use the estimated parameters, not the calibrated ones.
    #[arg(long)]
    uncalibrated: bool,
    /// Vehicle data file (default: the three-wheeler's).
    #[arg(long)]
    vehicle: Option<PathBuf>,
    /// Body–road contact file used after a wheel lifts (default: the three-wheeler's).
    #[arg(long)]
    body_contact: Option<PathBuf>,
    /// Leave out the body–road contacts (wheels only after a lift).
    #[arg(long)]
    no_body_contact: bool,
    /// Lateral impact: the velocity change it gives the free body, m/s
    /// ("3m/s" or "3"; positive toward the vehicle's left), a half-sine force pulse.
    #[arg(long, allow_hyphen_values = true)]
    side_impact: Option<String>,
    /// Duration of the impact pulse, s (required with --side-impact).
    #[arg(long, allow_hyphen_values = true)]
    impact_duration: Option<f64>,
    /// Start of the impact pulse, s (default 1.0: the end of the straight lead-in).
    #[arg(long, allow_hyphen_values = true)]
    impact_time: Option<f64>,
    /// Height of the impact above the road, m (default: the CG height; a
    /// car's bumper is at 0.41-0.51 m, the 49 CFR 581 test zone).
    #[arg(long, allow_hyphen_values = true)]
    impact_height: Option<f64>,
    /// A pothole on a rear wheel's path: DEPTH@inner or DEPTH@outer (m; the
    /// wheel on the inside or outside of the first steer), e.g. 0.152@inner.
    #[arg(long, allow_hyphen_values = true)]
    pothole: Option<String>,
    /// Pothole width across the path, m [E: a hole wider than the 0.1 m tyre].
    #[arg(long, default_value_t = 0.6, allow_hyphen_values = true)]
    pothole_width: f64,
    /// Pothole length along the path, m [E: longer than the tyre's contact
    /// patch, so that a point-follower tyre is fair].
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pothole_length: f64,
    /// Distance the wheel travels before the pothole's near edge, m
    /// (default: where it is when the steer reaches its hold).
    #[arg(long, allow_hyphen_values = true)]
    pothole_at: Option<f64>,
    /// Output folder (default: reports/manoeuvre/<run>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write the vehicle state at the first wheel lift (`lift`) or at
    /// the recorded sample nearest a time T (s) as state.toml, initial
    /// conditions for an occupant case on motion.csv.
    #[arg(long, value_name = "lift|T")]
    state_at: Option<String>,
}

/// The positional choice of `injury-sim manoeuvre`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum Kind {
    /// Sine with increasing steer.
    Sis,
    /// J-turn.
    JTurn,
    /// Road-edge recovery.
    Rer,
    /// Straight ahead at constant speed, no steer (for a lateral impact or a pothole).
    Straight,
    /// Table 3: the lowest lifting speeds of every manoeuvre and passenger count.
    Table,
    /// Fit the tuning parameters to the paper and write them into the vehicle data file.
    Calibrate,
}

/// The choices of `--inputs`, named as [`Inputs::name`].
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum InputsArg {
    /// Table 3's inputs: SIS maximum 1.82°, A implied by its J-turn steer.
    Table3,
    /// The headline inputs: SIS maximum 1.86°, A = 0.745°.
    Headline,
    /// Table 3's SIS maximum with the model's own A.
    Model,
}

impl From<InputsArg> for Inputs {
    fn from(i: InputsArg) -> Self {
        match i {
            InputsArg::Table3 => Inputs::Table3,
            InputsArg::Headline => Inputs::Headline,
            InputsArg::Model => Inputs::Model,
        }
    }
}

/// The choices of `--rer-trigger`.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
enum TriggerArg {
    /// The roll rate first reaches at least the threshold.
    AtLeast,
    /// The roll rate first falls to at most the threshold (near peak roll).
    AtMost,
}

impl From<TriggerArg> for TriggerMode {
    fn from(t: TriggerArg) -> Self {
        match t {
            TriggerArg::AtLeast => TriggerMode::AtLeast,
            TriggerArg::AtMost => TriggerMode::AtMost,
        }
    }
}

fn load(args: &Args) -> Result<DynamicsFile, String> {
    let path = match &args.vehicle {
        Some(p) => p.clone(),
        None => data_root(DYNAMICS_FILE)?.join(DYNAMICS_FILE),
    };
    DynamicsFile::load(&path).map_err(|e| e.to_string())
}

/// A velocity change, m/s: "3m/s" or "3".
fn parse_delta_v(s: &str) -> Result<f64, String> {
    let number = s.trim().strip_suffix("m/s").unwrap_or(s).trim();
    number.parse().map_err(|_| {
        format!("--side-impact {s:?}: expected a velocity change in m/s, e.g. 3m/s or -3")
    })
}

/// The lateral impact of the options, if any (the pulse needs a duration).
fn side_impact(args: &Args, cg_height_m: f64) -> Result<Option<SideImpact>, String> {
    let Some(dv) = &args.side_impact else {
        if args.impact_duration.is_some()
            || args.impact_time.is_some()
            || args.impact_height.is_some()
        {
            return Err(
                "--impact-duration, --impact-time and --impact-height need --side-impact DV".into(),
            );
        }
        return Ok(None);
    };
    let duration = args
        .impact_duration
        .ok_or("--side-impact needs --impact-duration S (the pulse's duration, s, e.g. 0.1)")?;
    SideImpact::new(
        parse_delta_v(dv)?,
        duration,
        args.impact_time.unwrap_or(DEFAULT_START_S),
        args.impact_height.unwrap_or(cg_height_m),
    )
    .map(Some)
    .map_err(|e| format!("--{e}"))
}

/// The pothole of the options, if any: "DEPTH@inner" or "DEPTH@outer".
fn pothole(args: &Args) -> Result<Option<PotholeSpec>, String> {
    let Some(text) = &args.pothole else {
        return Ok(None);
    };
    let bad = || {
        format!(
            "--pothole {text:?}: expected DEPTH@inner or DEPTH@outer, depth in m, e.g. 0.152@inner"
        )
    };
    let (depth, side) = text.split_once('@').ok_or_else(bad)?;
    let side = match side {
        "inner" => Side::Inner,
        "outer" => Side::Outer,
        _ => return Err(bad()),
    };
    Ok(Some(PotholeSpec {
        depth_m: depth.trim().parse().map_err(|_| bad())?,
        width_m: args.pothole_width,
        length_m: args.pothole_length,
        side,
        at_m: args.pothole_at,
    }))
}

fn passengers(p: i64) -> Result<u32, String> {
    if (0..=3).contains(&p) {
        Ok(p as u32)
    } else {
        Err(format!("--passengers {p}: expected 0, 1, 2 or 3"))
    }
}

/// Runs the command.
pub fn execute(args: Args) -> Result<(), String> {
    let manoeuvre = match args.kind {
        Kind::Sis => Manoeuvre::Sis,
        Kind::JTurn => Manoeuvre::JTurn,
        Kind::Rer => Manoeuvre::Rer,
        Kind::Straight => Manoeuvre::Straight,
        Kind::Table => return run_table(&args),
        Kind::Calibrate => return run_calibrate(&args),
    };
    let file = load(&args)?;
    let p = passengers(args.passengers)?;
    let inputs = Inputs::from(args.inputs);
    let tuning = if args.uncalibrated {
        file.estimates()
    } else {
        file.tuning()
    };
    let vehicle = Vehicle::new(&file, p, tuning).map_err(|e| e.to_string())?;
    let (scale, _) = steer_scale(&file, &vehicle, inputs).map_err(|e| e.to_string())?;
    let mut scenario = Scenario::new(&file, vehicle, manoeuvre, scale);
    if !args.no_body_contact {
        let path = match &args.body_contact {
            Some(p) => p.clone(),
            None => data_root(BODY_CONTACT_FILE)?.join(BODY_CONTACT_FILE),
        };
        let data = BodyContactData::load(&path).map_err(|e| e.to_string())?;
        scenario = scenario.with_body_contacts(&data);
    }
    if args.mirror {
        scenario.sense = 1.0;
    }
    if let Some(impact) = side_impact(&args, scenario.vehicle.cg_height_m)? {
        scenario = scenario.with_impact(impact).map_err(|e| format!("--{e}"))?;
    }
    if let Some(t) = args.rer_trigger {
        scenario.data.rer_trigger = t.into();
    }
    if let Some(th) = args.rer_threshold {
        if !(th.is_finite() && th > 0.0) {
            return Err(format!(
                "--rer-threshold {th}: must be a positive roll rate in deg/s"
            ));
        }
        scenario.data.rer_trigger_deg_s = th;
    }
    let name = format!("{}-{p}p-{}", manoeuvre.name(), inputs.name());
    let (speed, found) = if args.find_lift {
        let s = search(&scenario).map_err(|e| e.to_string())?;
        let out = args
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("reports/manoeuvre").join(format!("{name}-search")));
        write_search(&out.join("search.csv"), &s).map_err(|e| e.to_string())?;
        match s.found {
            Some(f) => {
                println!(
                    "{name}: lowest lifting entrance speed {:.2} m/s ({:.1} km/h), {} wheel at {:.3} s; 0.1 m/s grid {:.1} m/s, coarse {:.0} m/s; {} trials",
                    f.refined, f.refined * 3.6, f.lift.wheel.name(), f.lift.time_s, f.grid, f.coarse, s.trials.len()
                );
                (f.refined, Some((s, out)))
            }
            None => {
                println!(
                    "{name}: no wheel lift up to {} m/s ({} trials; search.csv in {})",
                    scenario.data.search_max_m_s,
                    s.trials.len(),
                    out.display()
                );
                return Ok(());
            }
        }
    } else {
        let v = args
            .speed
            .ok_or("--speed V (m/s) or --find-lift is required")?;
        (v, None)
    };
    if let Some(spec) = pothole(&args)? {
        let hole = scenario
            .place_pothole(&spec, speed)
            .map_err(|e| format!("--{e}"))?;
        scenario.road = Road::Pothole(hole);
    }
    let run = scenario.run(speed).map_err(|e| e.to_string())?;
    let out = match (&args.out, &found) {
        (_, Some((_, out))) => out.clone(),
        (Some(o), None) => o.clone(),
        (None, None) => PathBuf::from("reports/manoeuvre").join(format!("{name}-{speed}")),
    };
    let rows = summary(&scenario, &run, speed, inputs, found.as_ref().map(|f| &f.0));
    let title = format!("{} {}p {:.2} m/s", manoeuvre.name(), p, speed);
    write_run(&out, &title, &run, &rows).map_err(|e| e.to_string())?;
    let cg_in_v = nalgebra::Vector3::new(
        scenario.vehicle.cg_to_rear_m,
        0.0,
        scenario.vehicle.cg_height_m,
    );
    write_motion(&out, &run, &cg_in_v).map_err(|e| e.to_string())?;
    if let Some(at) = &args.state_at {
        let (what, t, y) = state_at(at, &run)?;
        write_state(&out.join("state.toml"), &what, t, &y, &cg_in_v).map_err(|e| e.to_string())?;
    }
    print!("{}", format_table(&rows));
    log::info!("report: {}", out.display());
    Ok(())
}

/// The instant `--state-at` names: its description, time and state.
fn state_at(at: &str, run: &Run) -> Result<(String, f64, State), String> {
    if at == "lift" {
        let l = run
            .lift
            .as_ref()
            .ok_or("--state-at lift: no wheel lifted in this run")?;
        return Ok((
            format!("the {} wheel's lift", l.wheel.name()),
            l.time_s,
            l.state,
        ));
    }
    let t: f64 = at
        .parse()
        .ok()
        .filter(|t: &f64| t.is_finite())
        .ok_or_else(|| format!("--state-at {at}: give `lift` or a time in s"))?;
    let s = run
        .samples
        .iter()
        .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
        .filter(|_| t >= run.samples[0].t && t <= run.end_s)
        .ok_or_else(|| {
            format!(
                "--state-at {at}: the run covers {} to {} s",
                run.samples.first().map_or(0.0, |s| s.t),
                run.end_s
            )
        })?;
    Ok((format!("the sample nearest {t} s"), s.t, s.state))
}

fn summary(
    s: &Scenario,
    run: &Run,
    speed: f64,
    inputs: Inputs,
    search: Option<&Search>,
) -> Vec<SummaryRow> {
    let mut rows = vec![
        SummaryRow::new("passengers", s.vehicle.passengers as f64, "").note(s.manoeuvre.name()),
        SummaryRow::new("entrance speed", speed, "m/s").note(&format!("{:.2} km/h", speed * 3.6)),
        SummaryRow::new("A", s.scale.a_deg, "deg").note(&format!("inputs: {}", inputs.name())),
        SummaryRow::new("SIS maximum steer", s.scale.sis_steer_deg, "deg"),
    ];
    if let Some(f) = search.and_then(|s| s.found) {
        rows.push(SummaryRow::new(
            "lowest lifting speed, refined",
            f.refined,
            "m/s",
        ));
        rows.push(SummaryRow::new(
            "lowest lifting speed, 0.1 m/s grid",
            f.grid,
            "m/s",
        ));
        rows.push(SummaryRow::new(
            "first lifting speed, coarse",
            f.coarse,
            "m/s",
        ));
    }
    match &run.lift {
        Some(l) => {
            let i = Wheel::ALL.iter().position(|&w| w == l.wheel).unwrap_or(0);
            let y = &l.state;
            let p = Vector3::new(y[0], y[1], y[2]) + orientation(y) * s.vehicle.corners[i].position;
            let note = if s.road.height(p.x, p.y) < 0.0 {
                format!("{} (unloaded over the pothole)", l.wheel.name())
            } else {
                l.wheel.name().to_string()
            };
            rows.push(SummaryRow::new("lift time", l.time_s, "s").note(&note));
            rows.push(SummaryRow::new("speed at lift", l.speed_m_s, "m/s"));
            rows.push(SummaryRow::new(
                "roll at lift",
                l.roll_rad.to_degrees(),
                "deg",
            ));
            rows.push(SummaryRow::new(
                "lateral acceleration at lift",
                l.lateral_m_s2 / s.vehicle.gravity_m_s2,
                "g",
            ));
        }
        None => rows.push(SummaryRow::new("lift time", f64::NAN, "s").note("no wheel lifted")),
    }
    if let Some(p) = &s.impact {
        rows.push(
            SummaryRow::new(
                "side impact impulse",
                p.impulse_n_s(s.vehicle.mass_kg),
                "N s",
            )
            .note(&format!(
                "dV {} m/s, half-sine {} s from {} s at {} m",
                p.delta_v_m_s, p.duration_s, p.start_s, p.height_m
            )),
        );
        if run.outcome.is_none() {
            rows.push(
                SummaryRow::new("outcome", run.end_s, "s").note("recovered (no wheel lifted)"),
            );
        }
    }
    if let Road::Pothole(p) = &s.road {
        rows.push(
            SummaryRow::new("pothole depth", p.depth_m, "m").note(&format!(
                "{:.2} x {:.2} m, near edge {:.2} m along the wheel's path, centre ({:.2}, {:.2}) m",
                2.0 * p.half_width_m, 2.0 * p.half_length_m, p.at_m, p.centre.x, p.centre.y
            )),
        );
    }
    if let Some(t) = run.trigger_s {
        rows.push(SummaryRow::new("countersteer start", t, "s"));
    }
    let c = &run.contact;
    rows.push(SummaryRow::new(
        "peak |roll|",
        c.peak_roll_rad.to_degrees(),
        "deg",
    ));
    if let Some(o) = &run.outcome {
        rows.push(SummaryRow::new("outcome", o.time_s(), "s").note(&o.describe()));
    }
    match c.shield_first_s {
        Some(t) => {
            rows.push(
                SummaryRow::new("shield first contact", t, "s").note(&format!(
                    "roll {:.1} deg",
                    c.shield_first_roll_rad.to_degrees()
                )),
            );
            rows.push(
                SummaryRow::new("shield peak force", c.shield_peak_n / 1000.0, "kN")
                    .note(&format!("at {:.3} s", c.shield_peak_s)),
            );
        }
        None if s.body.is_some() => {
            rows.push(SummaryRow::new("shield first contact", f64::NAN, "s").note("no contact"))
        }
        None => rows.push(
            SummaryRow::new("body contacts", f64::NAN, "").note("left out (--no-body-contact)"),
        ),
    }
    if s.manoeuvre == Manoeuvre::Sis {
        let min_speed = run
            .samples
            .iter()
            .map(|x| injury_sim::vehicle::body::forward_speed(&x.state))
            .fold(f64::INFINITY, f64::min);
        rows.push(SummaryRow::new("SIS speed drop", speed - min_speed, "m/s"));
        let d = &s.data;
        if let Ok(r) = linear_range(&run.samples, d.sis_delay_s, d.sis_delay_s + d.sis_ramp_s) {
            rows.push(SummaryRow::new("linear range low", r.low, "m/s^2"));
            rows.push(SummaryRow::new("linear range high", r.high, "m/s^2"));
            rows.push(SummaryRow::new("linear range mid", r.mid, "m/s^2"));
            rows.push(SummaryRow::new("steer at mid (model A)", r.a_deg, "deg"));
        }
    }
    rows
}

fn default_out(args: &Args, name: &str) -> PathBuf {
    args.out
        .clone()
        .unwrap_or_else(|| Path::new("reports/manoeuvre").join(name))
}

fn run_table(args: &Args) -> Result<(), String> {
    let file = load(args)?;
    let inputs = Inputs::from(args.inputs);
    let tuning = if args.uncalibrated {
        file.estimates()
    } else {
        file.tuning()
    };
    let rows = table(&file, tuning, inputs).map_err(|e| e.to_string())?;
    let out = default_out(args, &format!("table-{}", inputs.name()));
    write_table(&out.join("table.csv"), &file, &rows).map_err(|e| e.to_string())?;
    let f = |x: Option<f64>| x.map_or("no lift".to_string(), |v| format!("{v:.2}"));
    println!(
        "Table 3 (inputs: {}; model | paper), lowest lifting entrance speed m/s",
        inputs.name()
    );
    println!("pass  SIS low  high   mid  A model  A used |   SIS    paper |  J-turn  paper |   RER    paper");
    for r in &rows {
        let c = file
            .configuration(r.passengers)
            .map_err(|e| e.to_string())?;
        println!(
            "{:>4}  {:>7.2} {:>5.2} {:>5.2} {:>8.3} {:>7.3} | {:>7} {:>6.2} | {:>7} {:>6.2} | {:>7} {:>6.2}",
            r.passengers, r.range.low, r.range.high, r.range.mid, r.range.a_deg, r.a_deg,
            f(refined(&r.sis)), c.paper_sis_m_s, f(refined(&r.j_turn)), c.paper_j_turn_m_s, f(refined(&r.rer)), c.paper_rer_m_s
        );
    }
    log::info!("table: {}", out.join("table.csv").display());
    Ok(())
}

fn run_calibrate(args: &Args) -> Result<(), String> {
    let path = match &args.vehicle {
        Some(p) => p.clone(),
        None => data_root(DYNAMICS_FILE)?.join(DYNAMICS_FILE),
    };
    let file = load(args)?;
    let fit = calibrate(&file).map_err(|e| e.to_string())?;
    println!("{}", fit.describe());
    write_calibration(&path, &fit).map_err(|e| e.to_string())?;
    log::info!("written: [calibration] in {}", path.display());
    let out = default_out(args, "calibration");
    let table = sensitivity(&file, fit.tuning).map_err(|e| e.to_string())?;
    table
        .write(&out.join("sensitivity.csv"))
        .map_err(|e| e.to_string())?;
    print!("{}", table.describe());
    log::info!("sensitivity: {}", out.join("sensitivity.csv").display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_names_are_the_library_s() {
        let all = [Inputs::Table3, Inputs::Headline, Inputs::Model];
        super::super::assert_names::<InputsArg, Inputs>(&all, Inputs::name);
    }
}
