//! `injury-sim pedestrian --speed KMH --offset M [...]`: the three-wheeler
//! front striking the standing 50th pedestrian; writes the case file and the
//! report to `reports/<case>/`.

use super::data_root::data_root;
use clap::Args as ClapArgs;
use injury_sim::cases::padding::Padding;
use injury_sim::cases::pedestrian::{PedestrianCase, Side, COMMON, PADDING_THICKNESS_M, TIME_STEP};
use injury_sim::cases::pedestrian_report;
use injury_sim::report;
use std::path::PathBuf;

/// Arguments of `injury-sim pedestrian`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// Vehicle speed at impact, km/h.
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// Pedestrian centreline from the vehicle centreline, m (0 = central; positive to the vehicle's left).
    #[arg(long, allow_hyphen_values = true)]
    offset: f64,
    /// Side of the pedestrian the vehicle strikes.
    #[arg(long, value_parser = ["left", "right"], default_value = "left")]
    side: String,
    /// Vehicle braking, g.
    #[arg(long, default_value_t = injury_sim::cases::pedestrian::DEFAULT_BRAKING_G, allow_hyphen_values = true)]
    braking: f64,
    /// Longest simulated time, s (the run ends earlier once the head has been clear of the vehicle for 20 ms).
    #[arg(long, default_value_t = injury_sim::cases::pedestrian::DEFAULT_DURATION_S, allow_hyphen_values = true)]
    duration: f64,
    /// Add EPS padding to a vehicle surface with this force scale, 50 mm thick
    /// unless a thickness in mm follows `@`, e.g. `windshield=1` or `roof_rail=0.8@30`.
    #[arg(long, num_args = 1.., value_name = "SURFACE=SCALE[@MM]")]
    padding: Vec<String>,
    /// Output folder (default: reports/<case name>).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs the case and writes the report.
pub fn execute(args: Args) -> Result<(), String> {
    let case = PedestrianCase {
        speed_kmh: args.speed,
        offset_m: args.offset,
        side: if args.side == "right" {
            Side::Right
        } else {
            Side::Left
        },
        braking_g: args.braking,
        duration_s: args.duration,
        padding: args
            .padding
            .iter()
            .map(|p| Padding::parse(p, PADDING_THICKNESS_M))
            .collect::<Result<_, _>>()?,
        time_step_s: TIME_STEP,
    };
    case.check()?;
    let common = data_root(COMMON)?.join(COMMON);
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("reports").join(case.name()));
    let done = pedestrian_report::run_and_report(&case, &common, &out)?;
    let (rows, results) = (&done.rows, &done.results);
    super::energy_warning::from_rows(&results.rows);
    print!(
        "{}\n{}",
        case.name(),
        report::format_table(&rows[..rows.len() - results.events.len()])
    );
    let order: Vec<String> = results
        .events
        .iter()
        .map(|(g, t)| format!("{g} {:.1} ms", t * 1e3))
        .collect();
    println!(
        "contacts in order: {}\nreport: {}",
        order.join(", "),
        out.display()
    );
    Ok(())
}
