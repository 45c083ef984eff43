//! Channel conventions: head angular velocity and acceleration against
//! closed forms, the vehicle channels against the pulse and braking
//! profile they come from, resultants, channels_filtered.csv against the
//! CFC filter, and the naming rules' errors.

mod common;
use common::*;
use injury_sim::report::{filter_channels, ChannelList};
use injury_sim::signal::{Cfc, CfcFilter, Signal};
use injury_sim::simulate::Channels;
use std::f64::consts::PI;

/// Loads, assembles and runs `toml`; returns the channels and their description.
fn run_described(toml: &str) -> (Channels, ChannelList) {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "case.toml", toml);
    let case = injury_sim::model::load_case(&path).unwrap();
    let system = injury_sim::assemble::assemble(&case).unwrap();
    let channels = injury_sim::simulate::run(&system).unwrap();
    let list = ChannelList::of(&system, &channels.names);
    (channels, list)
}

/// The assembly error of `toml`, as text.
fn assembly_error(toml: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "case.toml", toml);
    match injury_sim::model::load_case(&path).and_then(|c| injury_sim::assemble::assemble(&c)) {
        Ok(_) => panic!("the case assembled"),
        Err(e) => e.to_string(),
    }
}

/// A 1 kg body "b" with isotropic inertia 0.01 kg·m².
const BODY: &str = "[[body]]\nname = \"b\"\nmass = 1.0\nrpy = [0.0, 0.0, 1.5707963267948966]\ninertia = [0.01, 0.01, 0.01]\n";

/// A free body yawed 90° (body x = world y, body y = world −x) spinning at
/// 3 rad/s about world x, no torque: the spin axis is its body −y axis, so
/// in J211 axes (y right = −body y) it reads ω = (0, +3, 0) and zero
/// angular acceleration throughout.
#[test]
fn free_spin_reads_its_rate_in_j211_axes() {
    let (c, _) = run_described(&format!(
        "[simulation]\nend_time = 0.05\ngravity = [0.0, 0.0, 0.0]\n{BODY}\
         [[joint]]\nname = \"f\"\nkind = \"free\"\nparent = \"world\"\nchild = \"b\"\nangular_velocity = [3.0, 0.0, 0.0]\n\
         [[sensor]]\nname = \"b\"\nkind = \"angular_rate\"\nbody = \"b\"\n"
    ));
    for (name, want) in [
        ("b_avx (rad/s)", 0.0),
        ("b_avy (rad/s)", 3.0),
        ("b_avz (rad/s)", 0.0),
        ("b_avr (rad/s)", 3.0),
        ("b_aax (rad/s2)", 0.0),
        ("b_aay (rad/s2)", 0.0),
        ("b_aaz (rad/s2)", 0.0),
        ("b_aar (rad/s2)", 0.0),
    ] {
        for v in col(&c, name) {
            assert!((v - want).abs() < 1e-9, "{name}: {v}, want {want}");
        }
    }
}

/// A torsional pendulum: the body on a revolute joint about world z with a
/// spring k = 3.9478 N·m/rad (Ω = √(k/I) = 2π·3.16 rad/s), released from
/// θ0 = 0.2 rad. Closed form θ = θ0·cos Ωt, so in J211 axes (z down = −axis)
/// ω_z = θ0·Ω·sin Ωt and α_z = θ0·Ω²·cos Ωt. Sampled exactly, α_z = (k/I)·θ
/// at every instant (the dynamics of the sampled state); against the closed
/// form within 1e-3 of the amplitude (the integrator's phase error, Ω·dt/2
/// ≈ 1e-4 per unit of amplitude, with margin).
#[test]
fn torsional_pendulum_matches_the_closed_form() {
    let (k, inertia, theta0): (f64, f64, f64) = (3.9478, 0.01, 0.2);
    let (c, _) = run_described(&format!(
        "[simulation]\nend_time = 0.5\ntime_step = 1e-5\ngravity = [0.0, 0.0, 0.0]\n{BODY}\
         [[joint]]\nname = \"pin\"\nkind = \"revolute\"\nparent = \"world\"\nchild = \"b\"\naxis = [0.0, 0.0, 1.0]\ninitial = [{theta0}]\n\
         [[joint.resistance]]\nstiffness = {k}\n\
         [[sensor]]\nname = \"b\"\nkind = \"angular_rate\"\nbody = \"b\"\n\
         [[sensor]]\nname = \"pin\"\nkind = \"joint_angle\"\njoint = \"pin\"\ncoordinates = [\"angle\"]\n"
    ));
    let omega = (k / inertia).sqrt();
    let (t, q) = (col(&c, "time (s)"), col(&c, "pin_angle (rad)"));
    let (w, a) = (col(&c, "b_avz (rad/s)"), col(&c, "b_aaz (rad/s2)"));
    for i in 0..t.len() {
        assert!(
            (a[i] - k / inertia * q[i]).abs() < 1e-9 * k / inertia,
            "t {}",
            t[i]
        );
        let (s, co) = (omega * t[i]).sin_cos();
        let w_want = theta0 * omega * s;
        let a_want = theta0 * omega * omega * co;
        assert!(
            (w[i] - w_want).abs() < 1e-3 * theta0 * omega,
            "t {}: ω {} vs {w_want}",
            t[i],
            w[i]
        );
        assert!(
            (a[i] - a_want).abs() < 1e-3 * theta0 * omega * omega,
            "t {}: α {} vs {a_want}",
            t[i],
            a[i]
        );
    }
    // The resultants are the magnitudes of the one component.
    let wr = col(&c, "b_avr (rad/s)");
    assert!(wr.iter().zip(&w).all(|(r, w)| (r - w.abs()).abs() < 1e-12));
}

/// A half-sine pulse of Δv = −8 m/s over 0.1 s: vehicle_ax is the pulse,
/// a = −(π·8/0.2)·sin(πt/0.1), and vehicle_dvx its integral
/// −4·(1 − cos(πt/0.1)); a free body at rest in the vehicle frame moves
/// backward relative to it at exactly −vehicle_dvx (checked on the body's
/// position, an independent route through the dynamics).
#[test]
fn vehicle_channels_carry_the_crash_pulse() {
    let (c, list) = run_described(&format!(
        "[simulation]\nend_time = 0.15\ngravity = [0.0, 0.0, 0.0]\n\
         [pulse]\nshape = \"half_sine\"\ndelta_v = [-8.0, 0.0, 0.0]\nduration = 0.1\n{}\
         [[sensor]]\nname = \"vehicle\"\nkind = \"vehicle\"\n",
        free_body("p", 2.0, [0.0; 3], [0.0; 3], 0.1, None)
    ));
    let t = col(&c, "time (s)");
    let (a, dv) = (col(&c, "vehicle_ax (m/s2)"), col(&c, "vehicle_dvx (m/s)"));
    let x = col(&c, "p_x (m)");
    for i in 0..t.len() {
        let s = (t[i] / 0.1).min(1.0);
        let a_want = if t[i] <= 0.1 {
            -(PI * 8.0 / 0.2) * (PI * s).sin()
        } else {
            0.0
        };
        assert!(
            (a[i] - a_want).abs() < 1e-9,
            "t {}: {} vs {a_want}",
            t[i],
            a[i]
        );
        let dv_want = -4.0 * (1.0 - (PI * s).cos());
        assert!(
            (dv[i] - dv_want).abs() < 1e-12,
            "t {}: {} vs {dv_want}",
            t[i],
            dv[i]
        );
        if i > 0 {
            // Central difference of x at the mid-time, against −Δv there.
            let v = (x[i] - x[i - 1]) / (t[i] - t[i - 1]);
            let mid = 0.5 * (dv[i] + dv[i - 1]);
            assert!((v + mid).abs() < 1e-3, "t {}: body {v} vs {}", t[i], -mid);
        }
    }
    assert_eq!(
        col(&c, "vehicle_ay (m/s2)")
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs())),
        0.0
    );
    let ax = list
        .channels
        .iter()
        .find(|c| c.name == "vehicle_ax")
        .unwrap();
    assert_eq!(ax.cfc, Some(60));
    assert!(
        ax.frame.starts_with("SAE J211 vehicle axes"),
        "{}",
        ax.frame
    );
}

/// A kinematic vehicle braking from 10 m/s at 2 m/s², yawed 180° (driving
/// along world −x): in its own axes it reads vx = 10 − 2t and ax = −2.
#[test]
fn vehicle_channels_follow_the_braking_profile() {
    let (c, _) = run_described(&format!(
        "[simulation]\nend_time = 0.02\ngravity = [0.0, 0.0, 0.0]\n\
         [[kinematic]]\nname = \"car\"\nrpy = [0.0, 0.0, {PI}]\nvelocity = [-10.0, 0.0, 0.0]\ndeceleration = 2.0\n{}\
         [[sensor]]\nname = \"vehicle\"\nkind = \"vehicle\"\nkinematic = \"car\"\n",
        free_body("p", 1.0, [0.0; 3], [0.0; 3], 0.1, None)
    ));
    let t = col(&c, "time (s)");
    let (a, v) = (col(&c, "vehicle_ax (m/s2)"), col(&c, "vehicle_vx (m/s)"));
    let vy = col(&c, "vehicle_vy (m/s)");
    for i in 0..t.len() {
        assert!((a[i] + 2.0).abs() < 1e-12, "ax {}", a[i]);
        assert!((v[i] - (10.0 - 2.0 * t[i])).abs() < 1e-12, "vx {}", v[i]);
        assert!(vy[i].abs() < 1e-12, "vy {}", vy[i]);
    }
}

/// channels_filtered.csv: a classed column is the CFC filter of the raw one
/// bit for bit, a resultant is recombined from the filtered components,
/// an unclassed column is copied; a 100 Hz sine through CFC 1000 (well
/// inside the pass band) keeps its amplitude within SAE J211-1's pass-band
/// tolerance (+0.5/−1 dB) and, by the filter's own gain 1/(1 + (f/2.0775·CFC)⁴),
/// within 1e-4.
#[test]
fn filtered_channels_are_the_cfc_filter_of_the_raw_ones() {
    let (c, list) = run_described(&format!(
        "[simulation]\nend_time = 0.05\ngravity = [0.0, 0.0, 0.0]\n{BODY}\
         [[joint]]\nname = \"pin\"\nkind = \"revolute\"\nparent = \"world\"\nchild = \"b\"\naxis = [0.0, 0.0, 1.0]\ninitial = [0.2]\n\
         [[joint.resistance]]\nstiffness = 3948.0\n\
         [[sensor]]\nname = \"head\"\nkind = \"accelerometer\"\nbody = \"b\"\npoint = [0.05, 0.0, 0.0]\n\
         [[sensor]]\nname = \"head\"\nkind = \"angular_rate\"\nbody = \"b\"\n\
         [[sensor]]\nname = \"pin\"\nkind = \"joint_angle\"\njoint = \"pin\"\n"
    ));
    let filtered = filter_channels(&c, &list).unwrap();
    assert_eq!(filtered.names, c.names);
    let dt = c.rows[1][0] - c.rows[0][0];
    let raw = |name: &str| Signal::new(0.0, dt, col(&c, name));
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (name, cfc) in [
        ("time (s)", None),
        ("head_ax (m/s2)", Some(Cfc::C1000)),
        ("head_avz (rad/s)", Some(Cfc::C60)),
        ("head_aaz (rad/s2)", Some(Cfc::C60)),
        ("pin_q0 (rad)", None),
    ] {
        let want = match cfc {
            Some(k) => CfcFilter::new(k).apply(&raw(name)).unwrap().values,
            None => col(&c, name),
        };
        assert_eq!(bits(&col(&filtered, name)), bits(&want), "{name}");
    }
    // The raw resultant is the norm of the raw components (the point is off
    // the pin: tangential and centripetal parts both there).
    let [x, y, z, r] = ["ax", "ay", "az", "ar"].map(|k| col(&c, &format!("head_{k} (m/s2)")));
    for i in 0..r.len() {
        let want = (x[i] * x[i] + y[i] * y[i] + z[i] * z[i]).sqrt();
        assert!(
            (r[i] - want).abs() <= 1e-15 * want.max(1.0),
            "{} vs {want}",
            r[i]
        );
    }
    assert!(x.iter().any(|v| v.abs() > 1.0) && y.iter().any(|v| v.abs() > 1.0));
    let parts = ["ax", "ay", "az"]
        .map(|k| Signal::new(0.0, dt, col(&filtered, &format!("head_{k} (m/s2)"))));
    assert_eq!(
        bits(&col(&filtered, "head_ar (m/s2)")),
        bits(&Signal::resultant(&parts).unwrap().values)
    );
    let pin = list.channels.iter().find(|c| c.name == "pin_q0").unwrap();
    assert_eq!(pin.cfc, None);
    assert!(
        pin.filtered.starts_with("copied unfiltered"),
        "{}",
        pin.filtered
    );

    // A 100 Hz sine at 10 kHz through CFC 1000, read away from the ends.
    let n = 2000;
    let mut sine = Channels {
        names: vec!["time (s)".into(), "head_ax (m/s2)".into()],
        rows: (0..n)
            .map(|i| {
                let t = i as f64 * 1e-4;
                vec![t, (2.0 * PI * 100.0 * t).sin()]
            })
            .collect(),
        settled: None,
        peaks: Default::default(),
    };
    let mut one = list.clone();
    one.channels = vec![list.channels[0].clone(), list.channels[1].clone()];
    let out = filter_channels(&sine, &one).unwrap();
    let peak = out.rows[500..1500]
        .iter()
        .fold(0.0_f64, |m, r| m.max(r[1].abs()));
    let db = 20.0 * peak.log10();
    assert!((-1.0..=0.5).contains(&db), "gain {db} dB");
    assert!((peak - 1.0).abs() < 1e-4, "gain {peak}");
    // A description that does not fit the columns is an error, not a guess.
    sine.names.push("extra (m)".into());
    sine.rows.iter_mut().for_each(|r| r.push(0.0));
    assert!(filter_channels(&sine, &one).is_err());
}

/// Two sensors giving the same column, a coordinate list of the wrong
/// length, and an override of a shared name are one-line errors naming
/// the field and value.
#[test]
fn naming_mistakes_are_clear_errors() {
    let body = free_body("p", 1.0, [0.0; 3], [0.0; 3], 0.1, None);
    let e = assembly_error(&format!(
        "[simulation]\nend_time = 0.01\n{body}[[sensor]]\nname = \"p_acc\"\nkind = \"accelerometer\"\nbody = \"p\"\n"
    ));
    assert!(e.contains("sensor.name") && e.contains("p_acc_ax"), "{e}");
    let e = assembly_error(&format!(
        "[simulation]\nend_time = 0.01\n{body}[[sensor]]\nname = \"q\"\nkind = \"joint_angle\"\njoint = \"p_free\"\ncoordinates = [\"a\"]\n"
    ));
    assert!(
        e.contains("coordinates") && e.contains("6 coordinates"),
        "{e}"
    );
    let e = assembly_error(&format!(
        "[simulation]\nend_time = 0.01\n{body}[[sensor]]\nname = \"p\"\nkind = \"angular_rate\"\nbody = \"p\"\n\
         [override.sensor.p]\nbody = \"p\"\n"
    ));
    assert!(
        e.contains("override.sensor.p") && e.contains("cannot tell them apart"),
        "{e}"
    );
    assert!(!e.contains('\n'), "{e}");
}

/// An output rate too low for a channel's class (1 kHz for CFC 1000: the
/// filter needs more than 2·2.0775·1000 samples a second) leaves the column
/// unfiltered in channels_filtered.csv, and channels.json says why.
#[test]
fn a_class_the_output_rate_cannot_carry_is_not_applied() {
    let (c, list) = run_described(&format!(
        "[simulation]\nend_time = 0.01\noutput_rate = 1000\ngravity = [0.0, 0.0, -9.81]\n{BODY}\
         [[joint]]\nname = \"f\"\nkind = \"free\"\nparent = \"world\"\nchild = \"b\"\n\
         [[sensor]]\nname = \"head\"\nkind = \"accelerometer\"\nbody = \"b\"\n\
         [[sensor]]\nname = \"head\"\nkind = \"angular_rate\"\nbody = \"b\"\n"
    ));
    let get = |n: &str| list.channels.iter().find(|c| c.name == n).unwrap();
    let ax = get("head_ax");
    assert_eq!(ax.cfc, None);
    assert!(
        ax.filtered
            .contains("1000 Hz, is too low for its class, CFC 1000"),
        "{}",
        ax.filtered
    );
    assert_eq!(get("head_avx").cfc, Some(60));
    let filtered = filter_channels(&c, &list).unwrap();
    assert_eq!(col(&filtered, "head_ax (m/s2)"), col(&c, "head_ax (m/s2)"));
}
