//! The paper's Table 3 in one call: for each occupant configuration the SIS
//! linear range and A, and the lowest lifting entrance speeds of the SIS,
//! J-turn and RER, computed in parallel.

use super::data::{DynamicsFile, Tuning, Vehicle};
use super::error::VehicleError;
use super::run::Run;
use super::scenario::Scenario;
use super::search::{find_lift, Search, SearchSettings};
use super::sis::{linear_range, LinearRange};
use super::steer::{Manoeuvre, SteerScale};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Where the J-turn and RER steer scale A comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inputs {
    /// Table 3's inputs: SIS maximum 1.82°, A implied by its J-turn steer.
    Table3,
    /// The headline inputs: SIS maximum 1.86°, A = 0.745°.
    Headline,
    /// Table 3's SIS maximum with the model's own A (SIS at the top speed).
    Model,
}

impl Inputs {
    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Inputs::Table3 => "table3",
            Inputs::Headline => "headline",
            Inputs::Model => "model",
        }
    }
}

/// Runs the SIS at `speed` with maximum steer `sis_steer_deg` and finds its linear range.
pub fn characterise(
    file: &DynamicsFile,
    vehicle: &Vehicle,
    sis_steer_deg: f64,
    speed: f64,
) -> Result<(Run, LinearRange), VehicleError> {
    let scale = SteerScale {
        sis_steer_deg,
        a_deg: file.manoeuvres.headline_a_deg,
    };
    let run = Scenario::new(file, vehicle.clone(), Manoeuvre::Sis, scale).run(speed)?;
    let m = &file.manoeuvres;
    let range = linear_range(&run.samples, m.sis_delay_s, m.sis_delay_s + m.sis_ramp_s)?;
    Ok((run, range))
}

/// The steer scale of `inputs` for `vehicle`, with the model's linear range
/// when it was computed (model inputs).
pub fn steer_scale(
    file: &DynamicsFile,
    vehicle: &Vehicle,
    inputs: Inputs,
) -> Result<(SteerScale, Option<LinearRange>), VehicleError> {
    let m = &file.manoeuvres;
    Ok(match inputs {
        Inputs::Headline => (
            SteerScale {
                sis_steer_deg: m.headline_sis_steer_deg,
                a_deg: m.headline_a_deg,
            },
            None,
        ),
        Inputs::Table3 => (
            SteerScale {
                sis_steer_deg: m.table_sis_steer_deg,
                a_deg: file.configuration(vehicle.passengers)?.paper_a_deg,
            },
            None,
        ),
        Inputs::Model => {
            let (_, range) = characterise(file, vehicle, m.table_sis_steer_deg, m.sis_speed_m_s)?;
            (
                SteerScale {
                    sis_steer_deg: m.table_sis_steer_deg,
                    a_deg: range.a_deg,
                },
                Some(range),
            )
        }
    })
}

/// The search of one manoeuvre.
pub fn search(scenario: &Scenario) -> Result<Search, VehicleError> {
    find_lift(SearchSettings::from_data(&scenario.data), |v| {
        scenario.lift(v)
    })
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRow {
    pub passengers: u32,
    /// The SIS linear range at the top speed with Table 3's maximum steer.
    pub range: LinearRange,
    /// The A used for the J-turn and RER.
    pub a_deg: f64,
    pub sis: Search,
    pub j_turn: Search,
    pub rer: Search,
}

/// Runs `jobs` on all cores; results in job order.
pub fn parallel<T: Send, R: Send>(jobs: Vec<T>, work: impl Fn(T) -> R + Sync) -> Vec<R> {
    let n = jobs.len();
    let threads = std::thread::available_parallelism()
        .map_or(1, |c| c.get())
        .min(n.max(1));
    let queue: Vec<Mutex<Option<T>>> = jobs.into_iter().map(|j| Mutex::new(Some(j))).collect();
    let results: Vec<Mutex<Option<R>>> = (0..n).map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= n {
                    break;
                }
                let job = queue[i].lock().map(|mut j| j.take()).ok().flatten();
                if let Some(job) = job {
                    let r = work(job);
                    if let Ok(mut slot) = results[i].lock() {
                        *slot = Some(r);
                    }
                }
            });
        }
    });
    results
        .into_iter()
        .filter_map(|m| m.into_inner().ok().flatten())
        .collect()
}

/// Table 3 for every configuration of the file with `tuning` and `inputs`.
pub fn table(
    file: &DynamicsFile,
    tuning: Tuning,
    inputs: Inputs,
) -> Result<Vec<TableRow>, VehicleError> {
    let vehicles = file
        .configuration
        .iter()
        .map(|c| Vehicle::new(file, c.passengers, tuning))
        .collect::<Result<Vec<_>, _>>()?;
    let m = &file.manoeuvres;
    let ranges = parallel(vehicles.iter().collect(), |v| {
        characterise(file, v, m.table_sis_steer_deg, m.sis_speed_m_s).map(|r| r.1)
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    let mut jobs = Vec::new();
    for (v, range) in vehicles.iter().zip(&ranges) {
        let scale = match inputs {
            Inputs::Model => SteerScale {
                sis_steer_deg: m.table_sis_steer_deg,
                a_deg: range.a_deg,
            },
            _ => steer_scale(file, v, inputs)?.0,
        };
        for kind in [Manoeuvre::Sis, Manoeuvre::JTurn, Manoeuvre::Rer] {
            jobs.push(Scenario::new(file, v.clone(), kind, scale));
        }
    }
    let mut searches = parallel(jobs, |s| search(&s)).into_iter();
    let mut rows = Vec::new();
    for (v, range) in vehicles.iter().zip(ranges) {
        let (Some(sis), Some(j_turn), Some(rer)) =
            (searches.next(), searches.next(), searches.next())
        else {
            break;
        };
        let a_deg = match inputs {
            Inputs::Model => range.a_deg,
            _ => steer_scale(file, v, inputs)?.0.a_deg,
        };
        rows.push(TableRow {
            passengers: v.passengers,
            range,
            a_deg,
            sis: sis?,
            j_turn: j_turn?,
            rer: rer?,
        });
    }
    Ok(rows)
}
