//! `injury-sim manoeuvre map j-turn --passengers 0..3 --speeds 6:12:0.25
//! [--shield-height A:B:S] [--shield-half-width A:B:S] [--jobs N]`: a
//! rollover map (src/vehicle/map.rs) as map.csv and map.png.

use super::manoeuvre::{body_data, load, option_tags, passengers, pothole, scenario, Args};
use injury_sim::vehicle::map::{levels, lowest_capsize, run_map, write_map_csv, Configuration};
use injury_sim::vehicle::map_png::write_map_png;
use injury_sim::vehicle::road::Road;
use injury_sim::vehicle::shield_edge::{edge_geometry, with_edge, EdgeGeometry};
use injury_sim::vehicle::{Manoeuvre, Scenario};
use std::path::PathBuf;
use std::time::Instant;

/// The passenger counts of "N" or "A..B" (both ends included).
fn passenger_range(text: &str) -> Result<Vec<u32>, String> {
    let Some((a, b)) = text.split_once("..") else {
        return Ok(vec![passengers(text)?]);
    };
    let bad =
        || format!("--passengers {text}: expected a count 0..3 or a range within 0..3, e.g. 0..3");
    let (a, b) = (
        passengers(a).map_err(|_| bad())?,
        passengers(b).map_err(|_| bad())?,
    );
    if a > b {
        return Err(bad());
    }
    Ok((a..=b).collect())
}

/// The levels of a range option, with the option's name in its error.
fn option_levels(name: &str, text: &str) -> Result<Vec<f64>, String> {
    levels(name, text).map_err(|e| format!("--{e}"))
}

/// Runs the command.
pub fn execute(args: &Args) -> Result<(), String> {
    let manoeuvre: Manoeuvre = args
        .mapped
        .ok_or("manoeuvre map: name the manoeuvre to map: sis, j-turn, rer or straight")?
        .into();
    if args.speed.is_some() || args.find_lift {
        return Err("manoeuvre map: give the speeds as --speeds START:END:STEP (m/s), not --speed or --find-lift".into());
    }
    let speeds = option_levels(
        "speeds",
        args.speeds
            .as_deref()
            .ok_or("manoeuvre map: --speeds START:END:STEP (m/s) is required, e.g. 6:12:0.25")?,
    )?;
    for &v in &speeds {
        injury_sim::vehicle::scenario::check_speed(v).map_err(|e| format!("--speeds: {e}"))?;
    }
    if args.jobs == Some(0) {
        return Err("--jobs 0: give at least 1 run at once".into());
    }
    let counts = passenger_range(&args.passengers)?;
    let file = load(args)?;
    let body = body_data(args)?;
    let sweep = args.shield_height.is_some() || args.shield_half_width.is_some();
    // Each configuration with its body contacts.
    let mut configs: Vec<(Configuration, _)> = Vec::new();
    if sweep {
        let data = body
            .as_ref()
            .ok_or("--shield-height and --shield-half-width need the body contacts (not --no-body-contact)")?;
        let own = edge_geometry(data).ok_or("the body-contact file has no shield surfaces")?;
        let heights = match &args.shield_height {
            Some(t) => option_levels("shield-height", t)?,
            None => vec![own.height_m],
        };
        let widths = match &args.shield_half_width {
            Some(t) => option_levels("shield-half-width", t)?,
            None => vec![own.half_width_m],
        };
        for &p in &counts {
            for &height_m in &heights {
                for &half_width_m in &widths {
                    let edge = EdgeGeometry {
                        height_m,
                        half_width_m,
                    };
                    let moved = with_edge(data, edge).map_err(|e| format!("--{e}"))?;
                    let c = Configuration {
                        passengers: p,
                        edge: Some(edge),
                    };
                    configs.push((c, Some(moved)));
                }
            }
        }
    } else {
        for &p in &counts {
            let c = Configuration {
                passengers: p,
                edge: None,
            };
            configs.push((c, body.clone()));
        }
    }
    let mut scenarios: Vec<Scenario> = Vec::new();
    let mut inputs = None;
    for (c, data) in &configs {
        let (s, i) = scenario(args, &file, manoeuvre, c.passengers, data.as_ref())?;
        scenarios.push(s);
        inputs = Some(i);
    }
    let inputs = inputs.ok_or("manoeuvre map: no configurations")?;
    let hole = pothole(args)?;
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let start = Instant::now();
    let cells = run_map(&scenarios, &speeds, jobs, |s, v| match &hole {
        Some(spec) => {
            let mut placed = s.clone();
            placed.road = Road::Pothole(s.place_pothole(spec, v)?);
            placed.outcome(v)
        }
        None => s.outcome(v),
    });
    let wall = start.elapsed().as_secs_f64();
    let configurations: Vec<Configuration> = configs.iter().map(|c| c.0).collect();
    let name = format!(
        "map-{}-{}p-{}{}-speeds{}",
        manoeuvre.name(),
        args.passengers.trim(),
        inputs.name(),
        option_tags(args),
        args.speeds.as_deref().unwrap_or_default().trim()
    );
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("reports/manoeuvre").join(name));
    let title = format!(
        "Three-wheeler {} rollover map (inputs {}): outcome by entrance speed and configuration",
        manoeuvre.name(),
        inputs.name()
    );
    super::report_folder::write_whole(&out, |dir| {
        write_map_csv(&dir.join("map.csv"), &configurations, &cells).map_err(|e| e.to_string())?;
        write_map_png(
            &dir.join("map.png"),
            &title,
            &configurations,
            &speeds,
            &cells,
        )
        .map_err(|e| e.to_string())
    })?;
    println!(
        "{} map: {} configurations x {} speeds = {} runs in {wall:.1} s on {jobs} threads",
        manoeuvre.name(),
        configurations.len(),
        speeds.len(),
        cells.len()
    );
    for (k, c) in configurations.iter().enumerate() {
        let first = lowest_capsize(&cells, k).map_or("none".into(), |v| format!("{v} m/s"));
        println!("  {:<34} lowest capsize speed: {first}", c.label());
    }
    log::info!("map: {}", out.display());
    Ok(())
}
