//! 3 ms clip, femur corridor, tibia index, Nij, chest VC, legform, risk curves
//! and ratings against closed forms and hand-computed answers (reference
//! FMVSS 208 S6.3; Euro NCAP AOP; FMVSS 208 S6.4; FMVSS 208 S6.6; FMVSS 208 S6.5; UN R94; SAE J1727; UN GTR 9; EEVC WG17; Prasad & Mertz 1985; NHTSA NCAP 2008).

use injury_sim::criteria::chest::viscous_criterion;
use injury_sim::criteria::exceedance::{corridor_check, exceedance};
use injury_sim::criteria::femur::{euro_ncap_corridor, femur, FMVSS208_FEMUR_LIMIT};
use injury_sim::criteria::legform::{Legform, EEVC_WG17_HIGHER, EURO_NCAP_LOWER};
use injury_sim::criteria::neck::{nij, NijMode, HYBRID3_50M as NECK, HYBRID3_CONDYLE_OFFSET};
use injury_sim::criteria::rating::{Band, HEAD_HIC15};
use injury_sim::criteria::tibia::{tibia_index, HYBRID3_50M as TIBIA};
use injury_sim::criteria::{clip, risk, DurationMode};
use injury_sim::signal::Signal;
use std::f64::consts::PI;

fn sampled(dt: f64, n: usize, f: impl Fn(f64) -> f64) -> Signal {
    Signal::new(0.0, dt, (0..n).map(|k| f(k as f64 * dt)).collect())
}

#[test]
fn clip_closed_forms() {
    // τ = 3 ms, pulse 0 < t < T: half-sine A·cos(πτ/2T), haversine A·cos²(πτ/2T),
    // triangle A(1 − τ/T). Linear interpolation under-reads a concave curve by at
    // most max|a''|·dt²/8, which bounds the error.
    let (a, t, tau) = (80.0, 0.010, 0.003);
    let c = (PI * tau / (2.0 * t)).cos();
    type Pulse = (fn(f64) -> f64, f64, f64);
    let pulses: [Pulse; 3] = [
        (|u| (PI * u).sin(), c, PI * PI),
        (|u| (PI * u).sin().powi(2), c * c, 2.0 * PI * PI),
        (|u| 1.0 - (2.0 * u - 1.0).abs(), 1.0 - tau / t, 0.0),
    ];
    for dt in [1e-4, 5e-5] {
        for (shape, factor, curvature) in pulses {
            let s = sampled(dt, (0.02 / dt) as usize, |x| {
                if x < t {
                    a * shape(x / t)
                } else {
                    0.0
                }
            });
            let bound = a * curvature / (t * t) * dt * dt / 8.0 + 1e-9;
            for mode in [DurationMode::Continuous, DurationMode::Cumulative] {
                let got = clip(&s, tau, mode).unwrap().value;
                let want = a * factor;
                assert!(
                    got <= want + 1e-9 && want - got <= bound,
                    "{got} vs {want} (bound {bound})"
                );
            }
        }
    }
}

#[test]
fn continuous_and_cumulative_clip_differ_for_two_peaks() {
    // Two triangles, peak 100 g, base 4 ms, 5 ms apart. Continuous: one triangle
    // must hold 3 ms → 100(1 − 3/4) = 25 g. Cumulative: both add up,
    // 2·4 ms·(1 − L/100) = 3 ms → L = 62.5 g. Exact: the vertices are samples.
    let tri = |x: f64, c: f64| (100.0 * (1.0 - (x - c).abs() / 0.002)).max(0.0);
    let s = sampled(1e-4, 200, |x| tri(x, 0.004) + tri(x, 0.011));
    let cont = clip(&s, 0.003, DurationMode::Continuous).unwrap();
    let cum = clip(&s, 0.003, DurationMode::Cumulative).unwrap();
    assert!((cont.value - 25.0).abs() < 1e-9, "{}", cont.value);
    assert!((cum.value - 62.5).abs() < 1e-9, "{}", cum.value);
    assert!((cont.t_start - 0.0025).abs() < 1e-9 && (cont.t_end - 0.0055).abs() < 1e-9);
    let short = sampled(1e-4, 20, |_| 50.0);
    assert!(clip(&short, 0.003, DurationMode::Continuous).is_err());
}

/// Compression plateaus of `level` N lasting `ms` each, at the given start times (ms).
fn plateaus(level: f64, ms: f64, starts: &[f64]) -> Signal {
    sampled(1e-4, 600, |x| {
        let on = starts
            .iter()
            .any(|&s| x >= s * 1e-3 - 1e-9 && x <= (s + ms) * 1e-3 + 1e-9);
        if on {
            -level
        } else {
            0.0
        }
    })
}

#[test]
fn femur_corridor_cumulative_and_continuous() {
    // Corridor 9.07 kN @ 0 → 7.56 kN @ ≥ 10 ms. One 8 kN plateau of 12 ms:
    // U = 8000/7560 in either mode.
    let one = femur(&plateaus(8000.0, 12.0, &[10.0]), DurationMode::Cumulative).unwrap();
    assert!((one.ncap_corridor.utilisation - 8000.0 / 7560.0).abs() < 1e-9);
    assert!(one.ncap_corridor.exceeded && !one.fmvss208_exceeded);
    assert!((one.peak_compression.value - 8000.0).abs() < 1e-12);
    // Two 6 ms plateaus: cumulative 12 ms → exceeded; continuous 6 ms →
    // L = 9070 − 151 000·0.006 = 8164 N, U = 8000/8164 → met.
    let two = plateaus(8000.0, 6.0, &[5.0, 30.0]);
    let cum = femur(&two, DurationMode::Cumulative).unwrap().ncap_corridor;
    let cont = femur(&two, DurationMode::Continuous).unwrap().ncap_corridor;
    assert!(cum.exceeded && (cum.duration - 0.012).abs() < 1e-9);
    assert!(
        !cont.exceeded && (cont.utilisation - 8000.0 / 8164.0).abs() < 1e-9,
        "{cont:?}"
    );
    // FMVSS 208: 2250 lbf.
    assert!((FMVSS208_FEMUR_LIMIT - 10_008.5).abs() < 0.1);
    assert!(
        femur(&plateaus(10_100.0, 1.0, &[5.0]), DurationMode::Cumulative)
            .unwrap()
            .fmvss208_exceeded
    );
}

#[test]
fn corridor_check_equals_a_dense_independent_scan() {
    // A two-hump compression trace; reference: durations counted on cell
    // midpoints of a 100× finer linear interpolation (1 µs cells), 4000 levels.
    // Its errors: ≤ 0.5 µs per edge × 4 edges → L off by ≤ 0.3 N (U by 4e-5
    // relative), and the level grid (peak/4000 ≈ 2 N) can only under-read U by
    // ≤ 3e-4 relative.
    let s = sampled(1e-4, 500, |x| {
        7000.0 * (-((x - 0.015) / 0.004).powi(2)).exp()
            + 8500.0 * (-((x - 0.03) / 0.002).powi(2)).exp()
    });
    let corridor = euro_ncap_corridor();
    for mode in [DurationMode::Cumulative, DurationMode::Continuous] {
        let exact = corridor_check(&s, &corridor, mode).utilisation;
        let fine: Vec<f64> = (0..(s.len() - 1) * 100)
            .map(|i| {
                let (k, f) = (i / 100, ((i % 100) as f64 + 0.5) / 100.0);
                s.values[k] + f * (s.values[k + 1] - s.values[k])
            })
            .collect();
        let peak = s.values.iter().copied().fold(0.0, f64::max);
        let scan_duration = |level: f64| {
            let (mut total, mut run, mut longest) = (0.0, 0.0, 0.0_f64);
            for v in &fine {
                if *v >= level {
                    total += 1e-6;
                    run += 1e-6;
                    longest = longest.max(run);
                } else {
                    run = 0.0;
                }
            }
            if mode == DurationMode::Cumulative {
                total
            } else {
                longest
            }
        };
        let scan = (1..4000)
            .map(|l| peak * l as f64 / 4000.0)
            .map(|level| level / corridor.limit(scan_duration(level)))
            .fold(0.0, f64::max);
        // The interpolated duration itself, at one level (≤ 4 edges × 0.5 µs apart).
        let (d, d_scan) = (exceedance(&s, 5000.0, mode).duration, scan_duration(5000.0));
        assert!((d - d_scan).abs() < 2.1e-6 && d > 0.001, "{d} vs {d_scan}");
        let diff = (exact - scan) / exact;
        assert!((-5e-5..5e-4).contains(&diff), "{mode:?}: {exact} vs {scan}");
    }
}

#[test]
fn tibia_index_is_per_sample() {
    // Moment peak 200 N·m at 10 ms (in slight tension, Fz = +1 kN); compression
    // peak 20 kN at 20 ms with no moment.
    let bump = |x: f64, c: f64| if (x - c).abs() < 5e-5 { 1.0 } else { 0.0 };
    let mx = sampled(1e-4, 400, |x| 200.0 * bump(x, 0.010));
    let my = sampled(1e-4, 400, |_| 0.0);
    let fz = sampled(1e-4, 400, |x| {
        1000.0 * bump(x, 0.010) - 20_000.0 * bump(x, 0.020)
    });
    let ti = tibia_index(&mx, &my, &fz, TIBIA, false).unwrap();
    let at_moment = 200.0 / 225.0 + 1000.0 / 35_900.0;
    assert!((ti.value - at_moment).abs() < 1e-12 && (ti.time - 0.010).abs() < 1e-12);
    // max|M|/Mc + max|F|/Fc from different instants would give 1.446.
    assert!(ti.value < 200.0 / 225.0 + 20_000.0 / 35_900.0 - 0.5);
    let compression_only = tibia_index(&mx, &my, &fz, TIBIA, true).unwrap();
    assert!((compression_only.value - 20_000.0 / 35_900.0).abs() < 1e-12);
    // Resultant moment of Mx and My: 3-4-5.
    let (mx, my) = (sampled(1e-4, 10, |_| 135.0), sampled(1e-4, 10, |_| 180.0));
    let ti = tibia_index(&mx, &my, &sampled(1e-4, 10, |_| -3590.0), TIBIA, false).unwrap();
    assert!((ti.value - (225.0 / 225.0 + 0.1)).abs() < 1e-12);
    assert!(tibia_index(&mx, &my, &sampled(1e-4, 9, |_| 0.0), TIBIA, false).is_err());
}

#[test]
fn nij_modes_and_condyle_offset() {
    // 0–1 ms: half the tension and flexion intercepts → NTF = 1.0.
    // 1–2 ms: compression 3080 N with Fx = 1000 N, My = 0 → Mocy = −17.78 N·m,
    // NCE = 0.5 + 17.78/135.
    let dt = 1e-4;
    let first = |x: f64| x < 0.001 - 1e-9;
    let fx = sampled(dt, 20, |x| if first(x) { 0.0 } else { 1000.0 });
    let fz = sampled(dt, 20, |x| if first(x) { 3403.0 } else { -3080.0 });
    let my = sampled(dt, 20, |x| if first(x) { 155.0 } else { 0.0 });
    let n = nij(&fx, &fz, &my, NECK, HYBRID3_CONDYLE_OFFSET).unwrap();
    let nce = 0.5 + 1000.0 * 0.01778 / 135.0;
    assert_eq!(n.mode, NijMode::TensionFlexion);
    assert!((n.value - 1.0).abs() < 1e-12 && n.time == 0.0);
    assert!((n.mode_peaks[NijMode::CompressionExtension as usize] - nce).abs() < 1e-12);
    assert_eq!(n.mode_peaks[NijMode::TensionExtension as usize], 0.0);
}

#[test]
fn viscous_criterion_of_a_quadratic_deflection() {
    // D = α t²: the 4-point difference is exact, VC(t) = SF·(αt²/b)·2αt.
    let (alpha, dt) = (400.0, 1e-4);
    let d = sampled(dt, 200, |t| alpha * t * t);
    let vc = viscous_criterion(&d, 1.3, 0.229).unwrap();
    let t = 197.0 * dt;
    let want = 1.3 * alpha * t * t / 0.229 * 2.0 * alpha * t;
    assert!((vc.value - want).abs() < 1e-9 * want && (vc.time - t).abs() < 1e-12);
    assert!(viscous_criterion(&sampled(dt, 4, |t| t), 1.3, 0.229).is_err());
}

#[test]
fn legform_limits() {
    let peak = |v: f64| sampled(1e-4, 50, move |t| v * (PI * t / 0.005).sin());
    let l = Legform::evaluate(&peak(-160.0), &peak(14.0), &peak(5.0)).unwrap();
    assert!((l.tibia_accel.value - 160.0).abs() < 1e-9);
    assert!(!l.meets(&EEVC_WG17_HIGHER) && l.meets(&EURO_NCAP_LOWER));
}

#[test]
fn risk_curves() {
    // Φ reference values (tables): Φ(1) = 0.841344746068543, Φ(−1.96) = 0.024997895148220.
    assert!((risk::normal_cdf(1.0) - 0.841_344_746_068_543).abs() < 1e-13);
    assert!((risk::normal_cdf(-1.96) - 0.024_997_895_148_220).abs() < 1e-13);
    assert!((risk::normal_cdf(-8.0) - 6.220_960_574_271_78e-16).abs() < 1e-20);
    assert_eq!(risk::normal_cdf(0.0), 0.5);
    // NHTSA HIC15 AIS3+ (reference §12, computed there): 4.7 %, 11.2 %, 23.1 %.
    for (hic, p) in [(500.0, 0.047), (700.0, 0.112), (1000.0, 0.231)] {
        assert!((risk::head_ais3_nhtsa(hic) - p).abs() < 5e-4, "{hic}");
    }
    // Prasad–Mertz at HIC 1000: 1/(1 + e^1.59) = 16.9 %.
    assert!((risk::head_ais4_prasad_mertz(1000.0) - 1.0 / (1.0 + 1.59f64.exp())).abs() < 1e-12);
    assert!((risk::femur_kth_ais2(10.0) - 1.0 / (1.0 + 0.5989f64.exp())).abs() < 1e-12);
    assert!((risk::combined(&[0.1, 0.2]) - 0.28).abs() < 1e-12);
}

#[test]
fn ratings_and_headform_bands() {
    assert_eq!(HEAD_HIC15.points(400.0, 4.0), 4.0);
    assert!((HEAD_HIC15.points(600.0, 4.0) - 2.0).abs() < 1e-12);
    assert_eq!(HEAD_HIC15.points(800.0, 4.0), 0.0);
    assert_eq!(Band::from_points(4.0, 4.0), Band::Green);
    assert_eq!(Band::from_points(2.0, 4.0), Band::Orange);
    assert_eq!(Band::from_points(0.0, 4.0), Band::Red);
    let bands: Vec<Band> = [649.9, 650.0, 999.0, 1000.0, 1350.0, 1699.9, 1700.0]
        .map(Band::headform)
        .to_vec();
    use Band::*;
    assert_eq!(bands, [Green, Yellow, Yellow, Orange, Brown, Brown, Red]);
    assert_eq!(Yellow.headform_points(), 0.75);
}

#[test]
fn report_rejects_wrong_channel_counts() {
    use injury_sim::criteria::report::{compute_report, ChannelGroup, CriteriaInput};
    let s = sampled(1e-4, 500, |_| -1000.0);
    let input = CriteriaInput {
        femur: vec![ChannelGroup::raw("femur (a, b)", vec![s.clone(), s])],
        filter: true,
        ..CriteriaInput::default()
    };
    let err = compute_report(&input).unwrap_err().to_string();
    assert_eq!(err, "femur (a, b): 2 channel(s) given, 1 (Fz) expected");
}
