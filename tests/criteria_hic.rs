//! HIC: exactness of the pruned search against brute force, and closed-form
//! values of half-sine, haversine and triangular pulses (reference
//! FMVSS 208 S6.2; FMVSS 208 S6.2 definition).

use injury_sim::criteria::hic::{hic, HIC15_WINDOW, HIC36_WINDOW};
use injury_sim::criteria::CriteriaError;
use injury_sim::signal::Signal;

mod common;
use common::brute_force_hic;
use std::f64::consts::PI;

/// Deterministic pseudo-random numbers in [0, 1) (64-bit LCG).
fn lcg(seed: u64) -> impl FnMut() -> f64 {
    let mut s = seed;
    move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn pruned_search_equals_brute_force() {
    let mut rnd = lcg(7);
    let dt = 1e-4;
    // Crash-like: two humps plus noise; a signed channel (negative samples); pure noise.
    let cases: Vec<Vec<f64>> = vec![
        (0..1200)
            .map(|k| {
                let t = k as f64 * dt;
                let hump = |c: f64, s: f64, a: f64| a * (-((t - c) / s).powi(2)).exp();
                hump(0.04, 0.006, 45.0) + hump(0.07, 0.002, 80.0) + 3.0 * (rnd() - 0.5)
            })
            .collect(),
        (0..900)
            .map(|k| 30.0 * (k as f64 * 0.013).sin() + 10.0 * (rnd() - 0.5))
            .collect(),
        (0..700).map(|_| 100.0 * rnd()).collect(),
    ];
    for values in cases {
        let a = Signal::new(-0.01, dt, values);
        for window in [HIC15_WINDOW, HIC36_WINDOW] {
            let fast = hic(&a, window).unwrap();
            let (value, t1, t2) = brute_force_hic(&a, window);
            assert!(
                (fast.value - value).abs() <= 1e-9 * value,
                "{} vs {value}",
                fast.value
            );
            assert!((fast.t1 - t1).abs() < 1e-12 && (fast.t2 - t2).abs() < 1e-12);
            assert!(fast.t2 - fast.t1 <= window + 1e-12);
        }
    }
}

/// Golden-section maximum of a unimodal `f` on [lo, hi].
fn maximise(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    while hi - lo > 1e-13 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if f(x1) < f(x2) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    f(0.5 * (lo + hi))
}

/// Continuous HIC of a symmetric pulse of duration T and amplitude A. For a
/// symmetric unimodal pulse the best window of length x·T is centred on the
/// peak; `mean(x)` is the mean over that window divided by A. Derivations:
/// half-sine A·sin(πt/T): ∫ = (2AT/π)·sin(πx/2) → mean = 2 sin(πx/2)/(πx);
/// haversine A·sin²(πt/T): ∫ = A(xT/2 + (T/2π) sin πx) → mean = ½(1 + sin(πx)/(πx));
/// triangle: ∫ = (AT/2)·x(2 − x) → mean = 1 − x/2 (optimum x = 4/7).
/// HIC = A^2.5·T·max over 0 < x ≤ min(1, W/T) of x·mean(x)^2.5.
fn closed_form(mean: impl Fn(f64) -> f64, a: f64, t: f64, window: f64) -> f64 {
    let xmax = (window / t).min(1.0);
    a.powf(2.5) * t * maximise(|x| x * mean(x).powf(2.5), 1e-6, xmax)
}

type Shape = (&'static str, fn(f64) -> f64, fn(f64) -> f64);

const SHAPES: [Shape; 3] = [
    (
        "half-sine",
        |u| (PI * u).sin(),
        |x| 2.0 * (PI * x / 2.0).sin() / (PI * x),
    ),
    (
        "haversine",
        |u| (PI * u).sin().powi(2),
        |x| 0.5 * (1.0 + (PI * x).sin() / (PI * x)),
    ),
    (
        "triangle",
        |u| 1.0 - (2.0 * u - 1.0).abs(),
        |x| 1.0 - x / 2.0,
    ),
];

#[test]
fn closed_form_pulses_within_0_1_percent() {
    let amplitude = 60.0;
    // 10 ms pulses (window not binding for HIC15) and 30 / 60 ms pulses where it binds.
    for (duration, window) in [
        (0.010, HIC15_WINDOW),
        (0.030, HIC15_WINDOW),
        (0.060, HIC36_WINDOW),
        (0.020, HIC36_WINDOW),
    ] {
        for rate in [10_000.0_f64, 20_000.0] {
            for (name, shape, mean) in SHAPES {
                let dt = 1.0 / rate;
                let n = ((duration + 0.04) / dt).round() as usize;
                let values = (0..n)
                    .map(|k| {
                        let u = (k as f64 * dt - 0.01) / duration;
                        if (0.0..=1.0).contains(&u) {
                            amplitude * shape(u)
                        } else {
                            0.0
                        }
                    })
                    .collect();
                let a = Signal::new(-0.01, dt, values);
                let got = hic(&a, window).unwrap();
                let want = closed_form(mean, amplitude, duration, window);
                let err = (got.value - want) / want;
                println!(
                    "{name} T={duration} W={window} fs={rate}: {} vs {want}, rel err {err:.2e}",
                    got.value
                );
                assert!(
                    err.abs() < 1e-3,
                    "{name} T={duration} fs={rate}: {} vs {want}",
                    got.value
                );
                assert!(got.t2 - got.t1 <= window + 1e-12);
                if duration * 0.5 > window {
                    // Window-limited: the optimum uses the full window, centred on the peak.
                    assert!(
                        (got.t2 - got.t1 - window).abs() < 1e-9,
                        "{name}: {} {}",
                        got.t1,
                        got.t2
                    );
                    assert!(((got.t1 + got.t2) / 2.0 - duration / 2.0).abs() <= dt);
                }
            }
        }
    }
}

#[test]
fn half_sine_optimum_is_two_thirds_of_the_pulse() {
    // tan u = (5/3)·u with u = πx/2 gives x ≈ 0.670 (reference §3).
    let dt = 1e-5;
    let a = Signal::new(
        0.0,
        dt,
        (0..=1500)
            .map(|k| 50.0 * (PI * k as f64 / 1000.0).sin().max(0.0))
            .collect(),
    );
    let h = hic(&a, HIC15_WINDOW).unwrap();
    let x = (h.t2 - h.t1) / 0.010;
    assert!((x - 0.6695).abs() < 2e-3, "optimal window fraction {x}");
}

#[test]
fn record_shorter_than_window_is_an_error() {
    let a = Signal::new(0.0, 1e-4, vec![10.0; 100]);
    match hic(&a, HIC15_WINDOW) {
        Err(CriteriaError::TooShort {
            samples: 100,
            needed: 151,
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    let exact = Signal::new(0.0, 1e-4, vec![10.0; 151]);
    let h = hic(&exact, HIC15_WINDOW).unwrap();
    // Constant 10 g over exactly 15 ms: HIC = 0.015 · 10^2.5.
    assert!((h.value - 0.015 * 10f64.powf(2.5)).abs() < 1e-9);
    assert!((h.t2 - h.t1 - 0.015).abs() < 1e-12);
}

#[test]
fn non_finite_samples_are_rejected() {
    let mut v = vec![1.0; 400];
    v[17] = f64::NAN;
    let err = hic(&Signal::new(0.0, 1e-4, v), HIC15_WINDOW).unwrap_err();
    assert!(
        matches!(err, CriteriaError::NonFinite { index: 17, .. }),
        "{err}"
    );
}
