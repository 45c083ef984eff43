//! Seated Hybrid III in the three-wheeler (issue 6): every seat file
//! (cases/common/seat_*.toml) places the dummy without initial-penetration
//! error, it stays seated under gravity for 0.2 s, and its knees start inside
//! the reference knee-gap band with the head below the roof frame
//! ([E]: knee gap 0.05–0.15 m; roof frame inside
//! at z 1.62–1.66).

mod common;

use injury_sim::contact::geometry::Ellipsoid;
use injury_sim::contact::set::{Frame, Shape};
use injury_sim::curve::Curve;
use injury_sim::dynamics::{kinematics, Data};
use injury_sim::model::{load_case, CaseFile, SurfaceShape};
use injury_sim::{assemble, simulate};
use nalgebra::Vector3;
use std::path::Path;

/// Seat file, its cushion surface and its knee zone.
const SEATS: [(&str, &str, &str); 4] = [
    ("seat_driver", "driver_seat_cushion", "driver_knee_zone"),
    (
        "seat_passenger_left",
        "bench_cushion",
        "passenger_knee_zone",
    ),
    (
        "seat_passenger_centre",
        "bench_cushion",
        "passenger_knee_zone",
    ),
    (
        "seat_passenger_right",
        "bench_cushion",
        "passenger_knee_zone",
    ),
];

/// Height of the dummy's H-point above its loaded seat plane, m
/// (dummies/hybrid3_50m.toml: H-point (0.137, 0, 0.086) in the data frame).
const H_POINT_HEIGHT: f64 = 0.086;

/// Bodies whose weight reaches the floor through the knees and feet: the
/// lower legs in full, the upper legs (femur_upper + femur_lower) half.
const LOWER_LEG: [&str; 4] = ["tibia_upper", "tibia", "tibia_lower", "foot"];
const UPPER_LEG: [&str; 2] = ["femur_upper", "femur_lower"];

fn load(seat: &str, dir: &Path) -> CaseFile {
    let seat_file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("cases/common")
        .join(format!("{seat}.toml"));
    let case = common::write(
        dir,
        &format!("{seat}_settle.toml"),
        &format!(
            "include = [{:?}]\n[simulation]\nend_time = 0.2\ntime_step = 2e-5\n",
            seat_file
        ),
    );
    load_case(&case).expect("seat case loads")
}

/// Seat-borne weight, N: everything but the lower legs and half the thighs.
fn seated_weight(case: &CaseFile) -> f64 {
    let mass: f64 = case
        .bodies
        .iter()
        .map(|b| {
            let stem = b.name.trim_end_matches("_l").trim_end_matches("_r");
            if LOWER_LEG.contains(&stem) {
                0.0
            } else if UPPER_LEG.contains(&stem) {
                0.5 * b.mass
            } else {
                b.mass
            }
        })
        .sum();
    mass * 9.81
}

fn table(case: &CaseFile, name: &str) -> Curve {
    let c = case
        .characteristics
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no characteristic {name}"));
    Curve::new(c.loading.as_ref().expect("a loading table"))
}

/// Deflection of a monotone force–deflection curve at force `f` (bisection).
fn deflection_at(curve: &Curve, f: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, curve.x_max());
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if curve.eval(mid) < f {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// Static sag of the buttocks on the cushion at force `f`: pelvis flesh and
/// seat foam in series (same force, deflections add).
fn sag(case: &CaseFile, f: f64) -> f64 {
    deflection_at(&table(case, "pelvis_flesh"), f) + deflection_at(&table(case, "seat_foam"), f)
}

fn plane_top(case: &CaseFile, surface: &str) -> (Vector3<f64>, Vector3<f64>) {
    let s = case
        .surfaces
        .iter()
        .find(|s| s.name == surface)
        .unwrap_or_else(|| panic!("no surface {surface}"));
    match &s.shape {
        SurfaceShape::Plane { point, normal, .. } => {
            (Vector3::from(*point), Vector3::from(*normal).normalize())
        }
        _ => panic!("{surface} is not a plane"),
    }
}

fn column(c: &simulate::Channels, name: &str) -> Vec<f64> {
    common::col(c, name)
}

/// Every seat: the run of 0.2 s under gravity alone completes (no initial
/// penetration beyond a characteristic, nothing diverges) and the H-point
/// stays put. The cushion tops sit the predicted static sag s(W) above the
/// dummy's loaded seat plane (W the seat-borne weight, s from the pelvis
/// flesh and seat foam tables in series); the seat's real share of the
/// weight is uncertain (backrest, thigh and foot shares: ±30 %), which moves
/// the equilibrium by at most d = max |s(1.3 W) − s(W)|, |s(W) − s(0.7 W)|,
/// and a start off equilibrium by d swings at most 2 d. So the H-point must
/// stay within 2 d, and the kinetic energy below W · 2 d (the work of a fall
/// through that tolerance).
#[test]
fn every_seat_settles() {
    let dir = tempfile::tempdir().unwrap();
    for (seat, cushion, _) in SEATS {
        let case = load(seat, dir.path());
        let w = seated_weight(&case);
        let s = sag(&case, w);
        let d = (sag(&case, 1.3 * w) - s).max(s - sag(&case, 0.7 * w));
        let tol = 2.0 * d;

        let system = assemble::assemble(&case).expect("assembles");
        let c = simulate::run(&system).unwrap_or_else(|e| panic!("{seat}: {e}"));
        let hz = column(&c, "h_point_z (m)");
        let (top, _) = plane_top(&case, cushion);
        let seat_plane = hz[0] - H_POINT_HEIGHT;
        assert!(
            (top.z - seat_plane - s).abs() < 1e-3,
            "{seat}: cushion top {:.4} is {:.4} m above the seat plane, predicted sag {s:.4}",
            top.z,
            top.z - seat_plane
        );
        for axis in ["x", "y", "z"] {
            let p = column(&c, &format!("h_point_{axis} (m)"));
            let moved = p.iter().map(|v| (v - p[0]).abs()).fold(0.0, f64::max);
            assert!(
                moved < tol,
                "{seat}: H-point {axis} moved {moved:.4} m (tolerance {tol:.4})"
            );
        }
        let ke = column(&c, "energy_kinetic (J)");
        let ke_max = ke.iter().cloned().fold(0.0, f64::max);
        assert!(
            ke_max < w * tol,
            "{seat}: kinetic energy reached {ke_max:.3} J (bound {:.3} J)",
            w * tol
        );
    }
}

/// Every seat: each knee ellipsoid starts 0.05–0.15 m from the seat's knee
/// zone, measured along the zone's normal ([E] knee gaps), and the head
/// top is below every roof tube.
#[test]
fn knee_gaps_and_headroom() {
    let dir = tempfile::tempdir().unwrap();
    for (seat, _, knee_zone) in SEATS {
        let case = load(seat, dir.path());
        let system = assemble::assemble(&case).expect("assembles");
        let mut data = Data::new(&system.model);
        kinematics::forward(&system.model, &system.initial, &mut data);
        let ellipsoid = |name: &str| -> Ellipsoid {
            let s = system
                .contact
                .surfaces
                .iter()
                .find(|s| s.name == name)
                .unwrap_or_else(|| panic!("no ellipsoid {name}"));
            match (&s.frame, &s.shape) {
                (Frame::Body(b), Shape::Ellipsoid { semi_axes, local }) => {
                    Ellipsoid::new(*semi_axes, data.pose[*b] * local)
                }
                _ => panic!("{name} is not a body ellipsoid"),
            }
        };
        let (point, normal) = plane_top(&case, knee_zone);
        for knee in ["knee_l", "knee_r"] {
            let e = ellipsoid(knee);
            let gap = (point - e.centre().coords).dot(&-normal) - e.support_distance(&-normal);
            assert!(
                (0.05..=0.15).contains(&gap),
                "{seat}: {knee} starts {gap:.4} m from {knee_zone}"
            );
        }
        let head = ellipsoid("head_skin");
        let head_top = head.centre().z + head.support_distance(&Vector3::z());
        for tube in [
            "roof_frame_front",
            "roof_hoop_middle",
            "roof_hoop_rear",
            "roof_rail_left",
            "roof_rail_right",
        ] {
            let t = ellipsoid_surface(&case, tube);
            assert!(
                head_top < t,
                "{seat}: head top {head_top:.4} m is not below {tube} (bottom {t:.4} m)"
            );
        }
    }
}

/// Lowest point of a world-fixed ellipsoid surface (roof tubes are axis-aligned).
fn ellipsoid_surface(case: &CaseFile, name: &str) -> f64 {
    let s = case
        .surfaces
        .iter()
        .find(|s| s.name == name)
        .unwrap_or_else(|| panic!("no surface {name}"));
    match &s.shape {
        SurfaceShape::Ellipsoid {
            semi_axes,
            center,
            rpy,
        } => {
            assert_eq!(*rpy, [0.0; 3], "{name}: expected an axis-aligned tube");
            center[2] - semi_axes[2]
        }
        _ => panic!("{name} is not an ellipsoid"),
    }
}
