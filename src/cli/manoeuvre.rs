//! `injury-sim manoeuvre sis|j-turn|rer|straight --passengers N (--speed V | --find-lift)`
//! (optionally with a lateral impact, `--side-impact DV --impact-duration S`,
//! and a pothole, `--pothole DEPTH@inner|outer`),
//! `injury-sim manoeuvre table`, `injury-sim manoeuvre calibrate` and
//! `injury-sim manoeuvre map j-turn --passengers 0..3 --speeds 6:12:0.25`
//! (src/cli/manoeuvre_map.rs): the three-wheeler's rollover manoeuvres
//! (src/vehicle).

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
use injury_sim::vehicle::road::{Kerb, PotholeSpec, Road, Side};
use injury_sim::vehicle::run::Run;
use injury_sim::vehicle::search::Search;
use injury_sim::vehicle::sis::linear_range;
use injury_sim::vehicle::table::{search, steer_scale, table};
use injury_sim::vehicle::{
    DynamicsFile, Inputs, Manoeuvre, Scenario, Vehicle, BODY_CONTACT_FILE, DYNAMICS_FILE,
};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

/// Default pothole width across the path, m (see `--pothole-width`).
const DEFAULT_POTHOLE_WIDTH_M: f64 = 0.6;
/// Default pothole length along the path, m (see `--pothole-length`).
const DEFAULT_POTHOLE_LENGTH_M: f64 = 1.0;

/// Arguments of `injury-sim manoeuvre`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// What to run.
    #[arg(value_enum)]
    kind: Kind,
    /// With `map`: the manoeuvre to map.
    #[arg(value_enum)]
    pub(super) mapped: Option<Mapped>,
    /// Passengers behind the driver, 0..3 (Table 2 rows); with `map` also a
    /// range, e.g. 0..3 (both ends included).
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub(super) passengers: String,
    /// Entrance speed, m/s.
    #[arg(long, allow_hyphen_values = true)]
    pub(super) speed: Option<f64>,
    /// Search for the lowest entrance speed at which a wheel lifts.
    #[arg(long)]
    pub(super) find_lift: bool,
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
    #[arg(long, default_value_t = DEFAULT_POTHOLE_WIDTH_M, allow_hyphen_values = true)]
    pothole_width: f64,
    /// Pothole length along the path, m [E: longer than the tyre's contact
    /// patch, so that a point-follower tyre is fair].
    #[arg(long, default_value_t = DEFAULT_POTHOLE_LENGTH_M, allow_hyphen_values = true)]
    pothole_length: f64,
    /// Distance the wheel travels before the pothole's near edge, m
    /// (default: where it is when the steer reaches its hold).
    #[arg(long, allow_hyphen_values = true)]
    pothole_at: Option<f64>,
    /// With `map`: entrance speeds START:END:STEP (m/s), e.g. 6:12:0.25.
    #[arg(long, allow_hyphen_values = true)]
    pub(super) speeds: Option<String>,
    /// With `map`: heights of the shield edge's rear ends, m, START:END:STEP
    /// or one value (default: the body-contact file's).
    #[arg(long, allow_hyphen_values = true)]
    pub(super) shield_height: Option<String>,
    /// With `map`: half-widths of the shield edge's rear ends, m,
    /// START:END:STEP or one value (default: the body-contact file's).
    #[arg(long, allow_hyphen_values = true)]
    pub(super) shield_half_width: Option<String>,
    /// With `map`: runs at once (default: every core).
    #[arg(long)]
    pub(super) jobs: Option<usize>,
    /// A kerb along the initial path on the outer side of the first steer
    /// (the side a positive --side-impact pushes toward): HEIGHT@DISTANCE,
    /// m, the face DISTANCE from the path's centreline, e.g. 0.15@1.0.
    #[arg(long, allow_hyphen_values = true)]
    pub(super) kerb: Option<String>,
    /// Output folder (default: reports/manoeuvre/<run>).
    #[arg(long)]
    pub(super) out: Option<PathBuf>,
    /// Also write the vehicle state at the first wheel lift (`lift`) or at
    /// the recorded sample nearest a time T (s) as state.toml, initial
    /// conditions for an occupant case on motion.csv.
    #[arg(long, value_name = "lift|T")]
    pub(super) state_at: Option<String>,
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
    /// A rollover map of one manoeuvre over passengers (and shield edges) and speeds.
    Map,
}

/// The manoeuvres `map` can map.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq)]
pub(super) enum Mapped {
    /// Sine with increasing steer.
    Sis,
    /// J-turn.
    JTurn,
    /// Road-edge recovery.
    Rer,
    /// Straight ahead (with a lateral impact, a pothole or a kerb).
    Straight,
}

impl From<Mapped> for Manoeuvre {
    fn from(m: Mapped) -> Self {
        match m {
            Mapped::Sis => Manoeuvre::Sis,
            Mapped::JTurn => Manoeuvre::JTurn,
            Mapped::Rer => Manoeuvre::Rer,
            Mapped::Straight => Manoeuvre::Straight,
        }
    }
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

pub(super) fn load(args: &Args) -> Result<DynamicsFile, String> {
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
pub(super) fn pothole(args: &Args) -> Result<Option<PotholeSpec>, String> {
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

/// A passenger count, 0..3.
pub(super) fn passengers(p: &str) -> Result<u32, String> {
    match p.trim().parse::<u32>() {
        Ok(n) if n <= 3 => Ok(n),
        _ => Err(format!("--passengers {p}: expected 0, 1, 2 or 3")),
    }
}

/// The body-contact data of the options (None: `--no-body-contact`).
pub(super) fn body_data(args: &Args) -> Result<Option<BodyContactData>, String> {
    if args.no_body_contact {
        return Ok(None);
    }
    let path = match &args.body_contact {
        Some(p) => p.clone(),
        None => data_root(BODY_CONTACT_FILE)?.join(BODY_CONTACT_FILE),
    };
    BodyContactData::load(&path)
        .map(Some)
        .map_err(|e| e.to_string())
}

/// The scenario of the options for `manoeuvre` with `p` passengers and the
/// body contacts `body`; also the steer inputs used.
pub(super) fn scenario(
    args: &Args,
    file: &DynamicsFile,
    manoeuvre: Manoeuvre,
    p: u32,
    body: Option<&BodyContactData>,
) -> Result<(Scenario, Inputs), String> {
    let inputs = Inputs::from(args.inputs);
    let tuning = if args.uncalibrated {
        file.estimates()
    } else {
        file.tuning()
    };
    let vehicle = Vehicle::new(file, p, tuning).map_err(|e| e.to_string())?;
    let (scale, _) = steer_scale(file, &vehicle, inputs).map_err(|e| e.to_string())?;
    let mut scenario = Scenario::new(file, vehicle, manoeuvre, scale);
    if let Some(data) = body {
        scenario = scenario.with_body_contacts(data);
    }
    if args.mirror {
        scenario.sense = 1.0;
    }
    if let Some(impact) = side_impact(args, scenario.vehicle.cg_height_m)? {
        scenario = scenario.with_impact(impact).map_err(|e| format!("--{e}"))?;
    }
    if let Some(t) = args.rer_trigger {
        scenario.data.rer_trigger = t.into();
    }
    if let Some(text) = &args.kerb {
        if args.pothole.is_some() {
            return Err("--kerb and --pothole: give one of them (the road has one feature)".into());
        }
        let bad = || format!("--kerb {text:?}: expected HEIGHT@DISTANCE in m, e.g. 0.15@1.0");
        let (h, d) = text.split_once('@').ok_or_else(bad)?;
        let number = |x: &str| x.trim().parse::<f64>().map_err(|_| bad());
        let v = &scenario.vehicle;
        let kerb = Kerb::beside_path(
            number(h)?,
            number(d)?,
            -scenario.sense,
            v.rolling_radius_m,
            v.track_m / 2.0,
        )
        .map_err(|e| format!("--{e}"))?;
        scenario.road = Road::Kerb(kerb);
    }
    if let Some(th) = args.rer_threshold {
        if !(th.is_finite() && th > 0.0) {
            return Err(format!(
                "--rer-threshold {th}: must be a positive roll rate in deg/s"
            ));
        }
        scenario.data.rer_trigger_deg_s = th;
    }
    Ok((scenario, inputs))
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
        Kind::Map => return super::manoeuvre_map::execute(&args),
    };
    if args.mapped.is_some() {
        return Err(format!(
            "manoeuvre {}: a second manoeuvre is given only after `map`",
            manoeuvre.name()
        ));
    }
    let file = load(&args)?;
    let p = passengers(&args.passengers)?;
    let body = body_data(&args)?;
    let (mut scenario, inputs) = scenario(&args, &file, manoeuvre, p, body.as_ref())?;
    let name = run_name(&args, manoeuvre, p, inputs);
    let (speed, found) = if args.find_lift {
        let s = search(&scenario).map_err(|e| e.to_string())?;
        let out = args
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("reports/manoeuvre").join(format!("{name}-search")));
        match s.found {
            Some(f) => {
                println!(
                    "{name}: lowest lifting entrance speed {:.2} m/s ({:.1} km/h), {} wheel at {:.3} s; 0.1 m/s grid {:.1} m/s, coarse {:.0} m/s; {} trials",
                    f.refined, f.refined * 3.6, f.lift.wheel.name(), f.lift.time_s, f.grid, f.coarse, s.trials.len()
                );
                (f.refined, Some((s, out)))
            }
            None => {
                super::report_folder::write_whole(&out, |dir| {
                    write_search(&dir.join("search.csv"), &s).map_err(|e| e.to_string())
                })?;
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
    let cg_in_v = nalgebra::Vector3::new(
        scenario.vehicle.cg_to_rear_m,
        0.0,
        scenario.vehicle.cg_height_m,
    );
    super::report_folder::write_whole(&out, |dir| {
        if let Some((s, _)) = &found {
            write_search(&dir.join("search.csv"), s).map_err(|e| e.to_string())?;
        }
        write_run(dir, &title, &run, &rows).map_err(|e| e.to_string())?;
        write_motion(dir, &run, &cg_in_v).map_err(|e| e.to_string())?;
        if let Some(at) = &args.state_at {
            let (what, t, y) = state_at(at, &run)?;
            write_state(&dir.join("state.toml"), &what, t, &y, &cg_in_v)
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    })?;
    print!("{}", format_table(&rows));
    log::info!("report: {}", out.display());
    Ok(())
}

/// A run's folder name: the manoeuvre, passengers and inputs, then every
/// other option that changes the result, so that runs with different
/// options never share a folder.
fn run_name(args: &Args, manoeuvre: Manoeuvre, p: u32, inputs: Inputs) -> String {
    format!(
        "{}-{p}p-{}{}",
        manoeuvre.name(),
        inputs.name(),
        option_tags(args)
    )
}

/// `-TAG` for every option besides the manoeuvre, passengers, inputs and
/// speed that changes a run's result.
pub(super) fn option_tags(args: &Args) -> String {
    let stem = |f: &Path| {
        f.file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned()
    };
    let tags = [
        args.mirror.then(|| "mirror".to_string()),
        args.rer_trigger.and_then(|t| {
            t.to_possible_value()
                .map(|v| format!("trigger_{}", v.get_name()))
        }),
        args.rer_threshold.map(|t| format!("threshold{t}deg_s")),
        args.uncalibrated.then(|| "uncalibrated".to_string()),
        args.vehicle
            .as_deref()
            .map(|f| format!("vehicle_{}", stem(f))),
        args.body_contact
            .as_deref()
            .map(|f| format!("body_{}", stem(f))),
        args.no_body_contact.then(|| "no_body_contact".to_string()),
        args.side_impact.as_ref().map(|dv| {
            let dv = dv.trim().trim_end_matches("m/s").trim();
            format!("side{dv}m_s_{}s", args.impact_duration.unwrap_or(f64::NAN))
        }),
        args.impact_time.map(|t| format!("impact_at{t}s")),
        args.impact_height.map(|h| format!("impact_h{h}m")),
        args.pothole
            .as_ref()
            .map(|h| format!("pothole{}", h.trim())),
        args.pothole.as_ref().and_then(|_| {
            (args.pothole_width != DEFAULT_POTHOLE_WIDTH_M
                || args.pothole_length != DEFAULT_POTHOLE_LENGTH_M)
                .then(|| format!("{}x{}m", args.pothole_width, args.pothole_length))
        }),
        args.pothole
            .as_ref()
            .and(args.pothole_at)
            .map(|a| format!("at{a}m")),
        args.kerb.as_ref().map(|k| format!("kerb{}", k.trim())),
        args.shield_height
            .as_ref()
            .map(|h| format!("shield_h{}", h.trim())),
        args.shield_half_width
            .as_ref()
            .map(|w| format!("shield_w{}", w.trim())),
    ];
    tags.into_iter()
        .flatten()
        .map(|t| format!("-{t}"))
        .collect()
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
    if let Road::Kerb(k) = &s.road {
        rows.push(
            SummaryRow::new("kerb height", k.height_m, "m").note(&format!(
                "face {:.2} m from the path, on the {}",
                k.offset_m,
                if k.normal.y > 0.0 { "left" } else { "right" }
            )),
        );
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
    super::report_folder::write_whole(&out, |dir| {
        write_table(&dir.join("table.csv"), &file, &rows).map_err(|e| e.to_string())
    })?;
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
    super::report_folder::write_whole(&out, |dir| {
        table
            .write(&dir.join("sensitivity.csv"))
            .map_err(|e| e.to_string())
    })?;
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
