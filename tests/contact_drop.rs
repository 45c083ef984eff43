//! Drop tests against the linear spring–mass solution: a mass m hitting a
//! linear characteristic k at speed v has peak force v·√(k·m) and contact
//! time π·√(m/k); with unloading at a fraction r of loading it rebounds with
//! kinetic energy r times the impact energy.

mod common;
use common::*;

const M: f64 = 4.54;
const K: f64 = 2.5e5;
const V: f64 = 2.0;

fn drop_case(characteristic: &str, surface: &str, x: f64, y: f64) -> String {
    format!(
        "[simulation]\nend_time = 0.035\ntime_step = 1e-5\noutput_rate = 100000\ngravity = [0.0, 0.0, 0.0]\n\
         {characteristic}\n{surface}\n{}\n[[contact]]\nname = \"floor\"\na = [\"ball\"]\nb = [\"ground\"]\n\
         [[sensor]]\nname = \"floor\"\nkind = \"contact_force\"\ncontact = \"floor\"\n",
        free_body("ball", M, [x, y, 0.1005], [0.0, 0.0, -V], 0.1, Some("skin"))
    )
}

const LINEAR: &str = "[[characteristic]]\nname = \"skin\"\nstiffness = 2.5e5\n";
const PLANE: &str = "[[surface]]\nname = \"ground\"\nshape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

/// Peak force (from the accelerometer, F = m·a) and contact duration.
fn peak_and_duration(c: &injury_sim::simulate::Channels) -> (f64, f64) {
    let t = col(c, "time (s)");
    let az = col(c, "ball_acc_az (m/s2)");
    let peak = az.iter().map(|a| a.abs()).fold(0.0, f64::max) * M;
    let on: Vec<f64> = t
        .iter()
        .zip(&az)
        .filter(|(_, a)| a.abs() > 0.0)
        .map(|(t, _)| *t)
        .collect();
    (peak, on[on.len() - 1] - on[0])
}

#[test]
fn linear_drop_peak_force_and_contact_time() {
    let (peak, duration) = peak_and_duration(&run(&drop_case(LINEAR, PLANE, 0.0, 0.0)));
    let peak_exact = V * (K * M).sqrt();
    let duration_exact = std::f64::consts::PI * (M / K).sqrt();
    assert!(
        (peak / peak_exact - 1.0).abs() < 5e-3,
        "peak {peak} vs {peak_exact}"
    );
    // Sampled every step (1e-5 s) on a 13.4 ms contact: resolution 0.1 %.
    assert!(
        (duration / duration_exact - 1.0).abs() < 5e-3,
        "duration {duration} vs {duration_exact}"
    );
}

#[test]
fn hysteresis_rebound_energy_matches_unloading_ratio() {
    let r = 0.3;
    let ch = format!("[[characteristic]]\nname = \"skin\"\nstiffness = 2.5e5\nunloading_factor = {r}\nhysteresis_slope = 2.5e8\n");
    let c = run(&drop_case(&ch, PLANE, 0.0, 0.0));
    let ke = col(&c, "energy_kinetic (J)");
    let e_in = 0.5 * M * V * V;
    let e_out = ke[ke.len() - 1];
    assert!(
        (e_out / e_in / r - 1.0).abs() < 1e-2,
        "rebound energy ratio {} vs {r}",
        e_out / e_in
    );
    // The energy account closes: what the ball lost is in the dissipated column.
    let lost = col(&c, "energy_dissipated (J)");
    assert!((lost[lost.len() - 1] - (e_in - e_out)).abs() < 1e-2 * e_in);
}

/// Hunt–Crossley damping on an elastic characteristic: no force at first
/// touch (the first sample in contact carries at most 1 % of the peak,
/// where a viscous c·v would be at its largest), and the rebound speed is
/// the law's closed form e(α·v₀), whatever the stiffness, within 1 %.
#[test]
fn hunt_crossley_drop_starts_at_zero_and_rebounds_at_the_closed_form() {
    use injury_sim::contact::characteristic::hunt_crossley_restitution;
    for (alpha, table) in [
        (0.2, "stiffness = 2.5e5"),
        (
            0.5,
            "loading = [[0.0, 0.0], [0.01, 1000.0], [0.02, 5000.0], [0.05, 40000.0]]",
        ),
    ] {
        let ch = format!("[[characteristic]]\nname = \"skin\"\n{table}\nhunt_crossley = {alpha}\n");
        let c = run(&drop_case(&ch, PLANE, 0.0, 0.0));
        let force = col(&c, "floor_fz (N)");
        let peak = force.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
        let first = force.iter().find(|f| f.abs() > 0.0).expect("contact");
        assert!(
            first.abs() <= 0.01 * peak,
            "first sample {first} N of peak {peak} N"
        );
        let z = col(&c, "ball_z (m)");
        let n = z.len();
        let rebound = (z[n - 1] - z[n - 2]) / 1e-5;
        let e = hunt_crossley_restitution(alpha, V);
        assert!(
            (rebound / V / e - 1.0).abs() < 1e-2,
            "alpha {alpha}: e {} vs closed form {e}",
            rebound / V
        );
    }
}

/// A flat 2 m × 2 m mesh of 10 × 10 squares (200 triangles), z = 0, normals up.
fn flat_mesh_obj() -> String {
    let n = 10;
    let mut s = String::new();
    for j in 0..=n {
        for i in 0..=n {
            s += &format!("v {} {} 0\n", -1.0 + 0.2 * i as f64, -1.0 + 0.2 * j as f64);
        }
    }
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i + 1;
            let (b, c, d) = (a + 1, a + n + 2, a + n + 1);
            s += &format!("f {a} {b} {c}\nf {a} {c} {d}\n");
        }
    }
    s
}

/// The same drop onto the mesh gives the analytic plane's peak force within
/// 1 % whether the ball lands inside a face, on an edge or on a vertex.
#[test]
fn mesh_drop_equals_plane_on_face_edge_and_vertex() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = write(dir.path(), "floor.obj", &flat_mesh_obj());
    let surface = format!(
        "[[surface]]\nname = \"ground\"\nshape = \"mesh\"\nfile = \"{}\"\n",
        mesh.display()
    );
    let (plane_peak, _) = peak_and_duration(&run(&drop_case(LINEAR, PLANE, 0.0, 0.0)));
    for (what, x, y) in [
        ("face", 0.07, 0.03),
        ("edge", 0.1, 0.05),
        ("diagonal edge", 0.1, 0.1 + 1e-9),
        ("vertex", 0.2, 0.4),
    ] {
        let (peak, _) = peak_and_duration(&run(&drop_case(LINEAR, &surface, x, y)));
        assert!(
            (peak / plane_peak - 1.0).abs() < 1e-2,
            "{what}: {peak} vs plane {plane_peak}"
        );
    }
}

/// A solid sphere launched sliding (no spin) on a plane with Coulomb
/// friction μ decelerates at μ·g until it rolls, then rolls at 5/7 of the
/// launch speed; sliding lasts 2·v0/(7·μ·g). Tests friction, its moment
/// and the rotational dynamics together.
#[test]
fn sliding_sphere_ends_rolling_at_five_sevenths() {
    let (m, r, v0, mu) = (1.0, 0.1, 2.0, 0.3);
    let k = 1e6;
    let sag = m * 9.81 / k;
    let case = format!(
        "[simulation]\nend_time = 0.6\ntime_step = 1e-5\noutput_rate = 1000\n\
         [[characteristic]]\nname = \"skin\"\nstiffness = {k}\nfriction = {mu}\nhunt_crossley = 200.0\n{}{PLANE}\
         [[contact]]\na = [\"ball\"]\nb = [\"ground\"]\n",
        free_body("ball", m, [0.0, 0.0, r - sag], [v0, 0.0, 0.0], r, Some("skin"))
    );
    let c = run(&case);
    let (t, x) = (col(&c, "time (s)"), col(&c, "ball_x (m)"));
    let v: Vec<f64> = (1..t.len())
        .map(|i| (x[i] - x[i - 1]) / (t[i] - t[i - 1]))
        .collect();
    let v_end = v[v.len() - 1];
    assert!(
        (v_end / (5.0 / 7.0 * v0) - 1.0).abs() < 1e-2,
        "rolling speed {v_end}"
    );
    let t_slide = 2.0 * v0 / (7.0 * mu * 9.81);
    let t_reach = t[1 + v
        .iter()
        .position(|&vi| vi < 5.0 / 7.0 * v0 * 1.002)
        .unwrap()];
    assert!(
        (t_reach / t_slide - 1.0).abs() < 0.03,
        "sliding lasted {t_reach} s vs {t_slide} s"
    );
    // The energy account closes with friction and damping at work: 2/7 of
    // the launch energy is dissipated, the balance error stays below 1 %.
    let e0 = 0.5 * m * v0 * v0;
    let balance = col(&c, "energy_balance_error (J)")
        .iter()
        .map(|e| e.abs())
        .fold(0.0, f64::max);
    assert!(balance < 1e-2 * e0, "energy balance error {balance} J");
    let lost = col(&c, "energy_dissipated (J)");
    assert!(
        (lost[lost.len() - 1] / (2.0 / 7.0 * e0) - 1.0).abs() < 2e-2,
        "dissipated {}",
        lost[lost.len() - 1]
    );
}

/// The contact-force sensor reads what the accelerometer implies (F = m·a;
/// the accelerometer is in SAE axes, z down).
#[test]
fn contact_force_sensor_equals_mass_times_acceleration() {
    let c = run(&drop_case(LINEAR, PLANE, 0.0, 0.0));
    let (fz, f, az) = (
        col(&c, "floor_fz (N)"),
        col(&c, "floor_f (N)"),
        col(&c, "ball_acc_az (m/s2)"),
    );
    assert!(fz.iter().cloned().fold(0.0, f64::max) > 1000.0);
    for i in 0..fz.len() {
        assert!(
            (fz[i] - (-M * az[i])).abs() < 1e-6 * (1.0 + fz[i].abs()),
            "{} vs {}",
            fz[i],
            -M * az[i]
        );
        assert!((f[i] - fz[i].abs()).abs() < 1e-9 * (1.0 + f[i]));
    }
}

/// A flat puck (ellipsoid 0.1 × 0.1 × 0.02 m) on a plane tilted by θ:
/// with tan θ < μ static friction holds it (no creep: the stick spring
/// carries the load); with tan θ > μ it slides down at g·(sin θ − μ·cos θ).
#[test]
fn static_friction_holds_on_an_incline_and_releases_beyond_it() {
    let mu: f64 = 0.5;
    let slide = |theta: f64| {
        let (s, c) = theta.sin_cos();
        let case = format!(
            "[simulation]\nend_time = 1.0\noutput_rate = 1000\ngravity = [{}, 0.0, {}]\n\
             [[characteristic]]\nname = \"pad\"\nstiffness = 1e6\nfriction = {mu}\nhunt_crossley = 50.0\n\
             [[body]]\nname = \"puck\"\nmass = 1.0\nposition = [0.0, 0.0, {}]\ninertia = [0.0026, 0.0026, 0.004]\n\
             [[body.ellipsoid]]\nname = \"puck_e\"\nsemi_axes = [0.1, 0.1, 0.02]\ncharacteristic = \"pad\"\n\
             [[joint]]\nname = \"free\"\nkind = \"free\"\nparent = \"world\"\nchild = \"puck\"\n\
             {PLANE}[[contact]]\na = [\"puck\"]\nb = [\"ground\"]\n\
             [[sensor]]\nname = \"puck\"\nkind = \"position\"\nbody = \"puck\"\n",
            // Tilting gravity instead of the plane: the same physics, exact axes.
            -9.81 * s,
            -9.81 * c,
            0.02 - 9.81 * c / 1e6
        );
        let c = run(&case);
        let x = col(&c, "puck_x (m)");
        x[x.len() - 1] - x[0]
    };
    let held = slide(0.8 * mu.atan());
    assert!(
        held.abs() < 1e-4,
        "crept {held} m in 1 s below the friction angle"
    );
    let theta: f64 = 1.2 * mu.atan();
    let expected = -0.5 * 9.81 * (theta.sin() - mu * theta.cos());
    let moved = slide(theta);
    assert!(
        (moved / expected - 1.0).abs() < 0.02,
        "slid {moved} m, expected {expected}"
    );
}

/// A crushable-foam padding of a plateau stress: the column model makes the
/// force plateau and the crush depth scale with the layer thickness
/// (Gibson & Ashby 1997 [D]: F_t(δ) = (t/t0)·F_t0(δ·t0/t)). The ball
/// stops where the work of the plateau, λ·F0·(δ − λ·δ_ramp/2), equals its
/// kinetic energy (λ = t/t0).
#[test]
fn padding_thickness_scales_force_plateau_and_crush() {
    const F0: f64 = 2000.0;
    const RAMP: f64 = 0.002;
    let foam = format!(
        "[[characteristic]]\nname = \"skin\"\nstiffness = 1e9\n\
         [[characteristic]]\nname = \"steel\"\nstiffness = 1e9\n\
         [[characteristic]]\nname = \"foam\"\nloading = [[0.0, 0.0], [{RAMP}, {F0}], [0.04, {F0}], [0.045, 80000.0]]\nthickness = 0.05\n"
    );
    for t in [0.025, 0.05, 0.1] {
        let lambda = t / 0.05;
        let plane = format!(
            "{PLANE}characteristic = \"steel\"\npadding = {{ characteristic = \"foam\", thickness = {t} }}\n"
        );
        let c = run(&drop_case(&foam, &plane, 0.0, 0.0));
        let (peak, _) = peak_and_duration(&c);
        // Plateau force: the rigid skin and steel add nothing (series with 1e9 N/m).
        assert!(
            (peak / (lambda * F0) - 1.0).abs() < 2e-3,
            "t = {t}: plateau {peak} N vs {}",
            lambda * F0
        );
        let z = col(&c, "ball_z (m)");
        let crush = 0.1 - z.iter().copied().fold(f64::INFINITY, f64::min);
        let expected = 0.5 * M * V * V / (lambda * F0) + 0.5 * lambda * RAMP;
        assert!(
            (crush / expected - 1.0).abs() < 1e-2,
            "t = {t}: crush {crush} m vs {expected} m"
        );
    }
}

/// A small ellipsoid crushing a soft surface deeper than its own half-extent
/// (a knee into thick padding): the contact holds past the centre, so the
/// drop stays the spring–mass solution — peak v·√(k·m), contact time
/// π·√(m/k), depth v·√(m/k) = 1.5 radii here.
#[test]
fn soft_plane_contact_holds_deeper_than_the_half_extent() {
    let r = 0.02;
    let depth = 1.5 * r;
    let k = M * V * V / (depth * depth);
    let case = format!(
        "[simulation]\nend_time = 0.08\ntime_step = 1e-5\noutput_rate = 100000\ngravity = [0.0, 0.0, 0.0]\n\
         [[characteristic]]\nname = \"skin\"\nstiffness = {k}\n{PLANE}characteristic = \"skin\"\n{}\n\
         [[contact]]\nname = \"floor\"\na = [\"ball\"]\nb = [\"ground\"]\ncharacteristic = \"skin\"\n",
        free_body("ball", M, [0.0, 0.0, r + 1e-4], [0.0, 0.0, -V], r, Some("skin"))
    );
    let c = run(&case);
    let (peak, duration) = peak_and_duration(&c);
    assert!(
        (peak / (V * (k * M).sqrt()) - 1.0).abs() < 5e-3,
        "peak {peak}"
    );
    assert!(
        (duration / (std::f64::consts::PI * (M / k).sqrt()) - 1.0).abs() < 5e-3,
        "duration {duration}"
    );
    let z = col(&c, "ball_z (m)");
    let deepest = r - z.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        (deepest / depth - 1.0).abs() < 5e-3,
        "depth {deepest} vs {depth}"
    );
}

/// A finite plane (a partition 1 m high) is entered through its face only:
/// a ball that is beside the rectangle's lower edge, already past the plane
/// by 0.07 m, and then rises level with it meets no face (it came round the
/// edge) and keeps its speed; the same ball striking the face head-on at
/// 10 m/s bounces with the spring–mass peak force v·√(k·m).
#[test]
fn finite_plane_is_entered_through_its_face_not_round_its_edge() {
    let wall = "[[surface]]\nname = \"wall\"\nshape = \"plane\"\npoint = [0.0, 0.0, 0.5]\nnormal = [-1.0, 0.0, 0.0]\nu = [0.0, 1.0, 0.0]\nhalf_size = [1.0, 0.5]\ncharacteristic = \"skin\"\n";
    let case = |position: [f64; 3], velocity: [f64; 3]| {
        format!(
            "[simulation]\nend_time = 0.2\ntime_step = 1e-5\noutput_rate = 100000\ngravity = [0.0, 0.0, 0.0]\n{LINEAR}{wall}{}\n\
             [[contact]]\nname = \"wall\"\na = [\"ball\"]\nb = [\"wall\"]\ncharacteristic = \"skin\"\n\
             [[sensor]]\nname = \"wall\"\nkind = \"contact_force\"\ncontact = \"wall\"\n",
            free_body("ball", M, position, velocity, 0.1, Some("skin"))
        )
    };
    let round_edge = run(&case([-0.03, 0.0, -0.25], [0.0, 0.0, 2.0]));
    let f = col(&round_edge, "wall_f (N)");
    assert!(
        f.iter().all(|&f| f == 0.0),
        "force {}",
        f.iter().fold(0.0_f64, |m, v| m.max(*v))
    );
    let z = col(&round_edge, "ball_z (m)");
    assert!((z[z.len() - 1] - (-0.25 + 0.4)).abs() < 1e-9);
    let head_on = run(&case([-0.1005, 0.0, 0.5], [10.0, 0.0, 0.0]));
    let peak = col(&head_on, "wall_f (N)")
        .iter()
        .fold(0.0_f64, |m, v| m.max(*v));
    assert!(
        (peak / (10.0 * (K * M).sqrt()) - 1.0).abs() < 5e-3,
        "peak {peak}"
    );
}
