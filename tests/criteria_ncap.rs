//! The criteria on real measured data: driver head accelerations of three US
//! NCAP 35 mph frontal tests (tests/data/ncap, a copy of shared/data/nhtsa-ncap-driver-head-me123,
//! see its SOURCE.md; no official values exist for these files).
//!
//! Expected numbers come from `tests/data/criteria/crosscheck_ncap.py`, an
//! independent pure-Python implementation (own J211 filter, brute-force HIC
//! over all sample pairs, 3 ms clip on a 1/100-sample window grid). The filter
//! and HIC agree to rounding, so the tolerance is 1e-8 relative; the Python clip
//! is a grid search that can only under-estimate, by less than ~1e-4 g here.

use injury_sim::criteria::hic::{hic, HIC15_WINDOW, HIC36_WINDOW};

mod common;
use common::brute_force_hic;
use injury_sim::criteria::report::{compute_report, ChannelGroup, CriteriaInput};
use injury_sim::criteria::{clip, DurationMode};
use injury_sim::signal::{Cfc, CfcFilter, ChannelTable, Signal};
use std::path::Path;

const NCAP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ncap");

struct Expected {
    file: &'static str,
    hic15: (f64, f64, f64),
    hic36: (f64, f64, f64),
    clip3ms: f64,
    raw_hic15: f64,
}

/// From crosscheck_ncap.py (CFC 1000 rows, and HIC15 of the raw rows).
const EXPECTED: [Expected; 3] = [
    Expected {
        file: "toyota_corolla",
        hic15: (205.703160726, 0.0747, 0.0897),
        hic36: (345.464504731, 0.0676, 0.1036),
        clip3ms: 46.716355,
        raw_hic15: 205.750978017,
    },
    Expected {
        file: "honda_cr_v",
        hic15: (177.592495124, 0.0745, 0.0895),
        hic36: (330.509342527, 0.0587, 0.0947),
        clip3ms: 43.317064,
        raw_hic15: 177.625934574,
    },
    Expected {
        file: "ford_f_150",
        hic15: (189.269371534, 0.0731, 0.0881),
        hic36: (317.840438563, 0.0653, 0.1013),
        clip3ms: 45.672321,
        raw_hic15: 189.282437817,
    },
];

fn components(file: &str) -> Vec<Signal> {
    let t = ChannelTable::read(&Path::new(NCAP).join(format!("{file}.csv")), None).unwrap();
    ["head_ax_g", "head_ay_g", "head_az_g"]
        .iter()
        .map(|c| t.signal(c, None).unwrap())
        .collect()
}

fn input(file: &str, filter: bool) -> CriteriaInput {
    CriteriaInput {
        head: Some(ChannelGroup::raw(file, components(file))),
        filter,
        ..CriteriaInput::default()
    }
}

#[test]
fn head_criteria_match_the_independent_implementation() {
    for e in &EXPECTED {
        let head = compute_report(&input(e.file, true)).unwrap().head.unwrap();
        for (got, want) in [(head.hic15, e.hic15), (head.hic36, e.hic36)] {
            assert!(
                (got.value - want.0).abs() < 1e-8 * want.0,
                "{}: {} vs {}",
                e.file,
                got.value,
                want.0
            );
            assert!(
                (got.t1 - want.1).abs() < 1e-9 && (got.t2 - want.2).abs() < 1e-9,
                "{}: {got:?}",
                e.file
            );
        }
        assert!(head.hic15.t2 - head.hic15.t1 <= HIC15_WINDOW + 1e-12);
        assert!(head.hic36.t2 - head.hic36.t1 <= HIC36_WINDOW + 1e-12);
        let dc = head.clip3ms.value - e.clip3ms;
        // The script prints 6 decimals (±5e-7).
        assert!(
            (-1e-6..2e-4).contains(&dc),
            "{}: clip {} vs grid search {}",
            e.file,
            head.clip3ms.value,
            e.clip3ms
        );
        // Sanity: one smooth airbag pulse, so cumulative ≥ continuous, both below the peak.
        assert!(head.clip3ms_cumulative.value >= head.clip3ms.value);
        assert!(head.clip3ms_cumulative.value < head.peak.value);
        // The interval holding the level lasts at least 3 ms (longer when the
        // level is a local minimum of the noisy record).
        assert!(head.clip3ms.t_end - head.clip3ms.t_start >= 0.003 - 1e-9);
        let raw = compute_report(&input(e.file, false)).unwrap().head.unwrap();
        assert!((raw.hic15.value - e.raw_hic15).abs() < 1e-8 * e.raw_hic15);
    }
}

#[test]
fn pruned_hic_equals_brute_force_on_measured_data() {
    for e in &EXPECTED {
        let filtered: Vec<Signal> = components(e.file)
            .iter()
            .map(|c| CfcFilter::new(Cfc::C1000).apply(c).unwrap())
            .collect();
        let a = Signal::resultant(&filtered).unwrap();
        // A signed single channel too: −x carries the airbag load.
        let minus_x = components(e.file)[0].map(|v| -v);
        for s in [&a, &minus_x] {
            for window in [HIC15_WINDOW, HIC36_WINDOW] {
                let (fast, slow) = (hic(s, window).unwrap().value, brute_force_hic(s, window).0);
                assert!(
                    (fast - slow).abs() <= 1e-9 * slow,
                    "{}: {fast} vs {slow}",
                    e.file
                );
            }
        }
    }
}

#[test]
fn window_limited_pulse_uses_the_full_window() {
    // All three HIC15 windows are exactly 15 ms long, so an implementation that
    // stops one sample short of W (reference §3 pitfalls) would come out lower.
    for e in &EXPECTED {
        assert!((e.hic15.2 - e.hic15.1 - 0.015).abs() < 1e-9);
        let a = Signal::resultant(&components(e.file)).unwrap();
        let full = hic(&a, HIC15_WINDOW).unwrap().value;
        let short = hic(&a, HIC15_WINDOW - 1e-4).unwrap().value;
        assert!(short < full, "{}", e.file);
    }
}

#[test]
fn continuous_clip_is_a_window_minimum() {
    // Definition check on measured data: no 3 ms sample window has a minimum
    // above the clip value (the interpolated clip ≥ the sample-window form).
    let a = Signal::resultant(&components("toyota_corolla")).unwrap();
    let c = clip(&a, 0.003, DurationMode::Continuous).unwrap();
    let sample_form = a
        .values
        .windows(31)
        .map(|w| w.iter().copied().fold(f64::MAX, f64::min))
        .fold(f64::MIN, f64::max);
    assert!(
        sample_form <= c.value + 1e-9 && c.value - sample_form < 1.0,
        "{sample_form} vs {}",
        c.value
    );
}
