//! `injury-sim headform VEHICLE_FOLDER --speed KMH [--angle DEG] [--grid M]`:
//! the adult headform fired at a grid over the vehicle's front; writes
//! `reports/headform_<vehicle>_<speed>/`.

use super::data_root::data_root;
use clap::Args as ClapArgs;
use injury_sim::cases::headform::{
    HeadformMap, DEFAULT_ANGLE_DEG, DEFAULT_GRID_M, HEADFORM, TIME_STEP,
};
use injury_sim::cases::headform_report;
use std::path::PathBuf;

/// Arguments of `injury-sim headform`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// The vehicle folder, holding front.toml (e.g. vehicle_geometry/three_wheeler).
    vehicle: PathBuf,
    /// Headform speed, km/h (GTR 9 / UN R127: 35).
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// Impact angle to the horizontal, degrees, travelling rearward and downward.
    #[arg(long, default_value_t = DEFAULT_ANGLE_DEG, allow_hyphen_values = true)]
    angle: f64,
    /// Grid spacing on the front view, m (Euro NCAP: 0.1).
    #[arg(long, default_value_t = DEFAULT_GRID_M, allow_hyphen_values = true)]
    grid: f64,
    /// Output folder (default: reports/headform_<vehicle>_<speed>).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// Runs the map and writes the report.
pub fn execute(args: Args) -> Result<(), String> {
    let map = HeadformMap {
        vehicle: args.vehicle,
        speed_kmh: args.speed,
        angle_deg: args.angle,
        grid_m: args.grid,
        time_step_s: TIME_STEP,
    };
    map.check()?;
    let headform = data_root(HEADFORM)?.join(HEADFORM);
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("reports").join(map.name()));
    let started = std::time::Instant::now();
    let (result, ran) = super::report_folder::write_whole(&out, |dir| {
        let result = map.run(&headform, dir)?;
        let ran = started.elapsed().as_secs_f64();
        headform_report::write(&map, &result, dir)?;
        Ok((result, ran))
    })?;
    print!("{}", headform_report::summary(&result));
    log::info!(
        "{} shots in {ran:.1} s; report: {}",
        result.cells.len(),
        out.display()
    );
    Ok(())
}
