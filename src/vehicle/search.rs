//! The paper's entrance-speed search: from the start speed up in coarse
//! steps until a wheel lifts, then down in fine steps until none does, then
//! bisection between the last fine pair to the tolerance. The answer is the
//! lowest lifting entrance speed found.

use super::data::ManoeuvreData;
use super::run::Lift;

/// Search settings, m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchSettings {
    pub start: f64,
    pub coarse_step: f64,
    pub fine_step: f64,
    pub tolerance: f64,
    pub max: f64,
}

impl SearchSettings {
    /// The settings of the data file.
    pub fn from_data(d: &ManoeuvreData) -> Self {
        SearchSettings {
            start: d.search_start_m_s,
            coarse_step: d.search_coarse_step_m_s,
            fine_step: d.search_fine_step_m_s,
            tolerance: d.search_tolerance_m_s,
            max: d.search_max_m_s,
        }
    }
}

/// Which stage of the search a trial belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Coarse,
    Fine,
    Bisect,
}

impl Phase {
    /// Lower-case name for `search.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Coarse => "coarse",
            Phase::Fine => "fine",
            Phase::Bisect => "bisect",
        }
    }
}

/// One trial run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trial {
    pub speed: f64,
    pub phase: Phase,
    pub lift: Option<Lift>,
}

/// The search's answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Found {
    /// First lifting speed of the coarse steps.
    pub coarse: f64,
    /// Lowest lifting speed on the fine grid.
    pub grid: f64,
    /// Lowest lifting speed after bisection.
    pub refined: f64,
    /// The lift at `refined`.
    pub lift: Lift,
}

/// Every trial, and the answer unless no wheel lifted up to the maximum.
#[derive(Debug, Clone, PartialEq)]
pub struct Search {
    pub trials: Vec<Trial>,
    pub found: Option<Found>,
}

/// Runs the search with `lift(speed)` telling whether (and how) a wheel lifts.
pub fn find_lift<E>(
    s: SearchSettings,
    mut lift: impl FnMut(f64) -> Result<Option<Lift>, E>,
) -> Result<Search, E> {
    let mut trials = Vec::new();
    let mut trial =
        |speed: f64, phase: Phase, trials: &mut Vec<Trial>| -> Result<Option<Lift>, E> {
            let l = lift(speed)?;
            trials.push(Trial {
                speed,
                phase,
                lift: l,
            });
            Ok(l)
        };
    let mut k = 0;
    let (coarse, coarse_lift) = loop {
        let v = s.start + k as f64 * s.coarse_step;
        if v > s.max + 1e-9 {
            return Ok(Search {
                trials,
                found: None,
            });
        }
        if let Some(l) = trial(v, Phase::Coarse, &mut trials)? {
            break (v, l);
        }
        k += 1;
    };
    let (mut hi, mut hi_lift) = (coarse, coarse_lift);
    let mut n = 1;
    let lo = loop {
        let v = coarse - n as f64 * s.fine_step;
        if v <= 0.0 {
            break 0.0;
        }
        match trial(v, Phase::Fine, &mut trials)? {
            Some(l) => (hi, hi_lift) = (v, l),
            None => break v,
        }
        n += 1;
    };
    let grid = hi;
    let mut lo = lo;
    while hi - lo > s.tolerance {
        let mid = 0.5 * (lo + hi);
        match trial(mid, Phase::Bisect, &mut trials)? {
            Some(l) => (hi, hi_lift) = (mid, l),
            None => lo = mid,
        }
    }
    Ok(Search {
        trials,
        found: Some(Found {
            coarse,
            grid,
            refined: hi,
            lift: hi_lift,
        }),
    })
}
