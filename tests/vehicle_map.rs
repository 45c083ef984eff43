//! Rollover maps (`injury-sim manoeuvre map`): the same map.csv whatever
//! the number of threads, each cell the run a single manoeuvre gives, the
//! lift boundary where the independent lift search puts it, the shield
//! edge moved exactly where asked, and one-line errors for bad ranges.

use injury_sim::vehicle::body_contact::BodyContactData;
use injury_sim::vehicle::map::{class, levels, run_map, Summary};
use injury_sim::vehicle::shield_edge::{edge_geometry, edge_limits, with_edge, EdgeGeometry};
use injury_sim::vehicle::table::{search, steer_scale};
use injury_sim::vehicle::{
    DynamicsFile, Inputs, Manoeuvre, Scenario, Vehicle, BODY_CONTACT_FILE, DYNAMICS_FILE,
};
use nalgebra::Vector3;
use std::path::Path;
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn body() -> BodyContactData {
    BodyContactData::load(&root().join(BODY_CONTACT_FILE)).unwrap()
}

fn j_turn(passengers: u32, data: Option<&BodyContactData>) -> Scenario {
    let file = DynamicsFile::load(&root().join(DYNAMICS_FILE)).unwrap();
    let vehicle = Vehicle::new(&file, passengers, file.tuning()).unwrap();
    let (scale, _) = steer_scale(&file, &vehicle, Inputs::Table3).unwrap();
    let s = Scenario::new(&file, vehicle, Manoeuvre::JTurn, scale);
    match data {
        Some(d) => s.with_body_contacts(d),
        None => s,
    }
}

fn cli(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("manoeuvre")
        .args(args)
        .current_dir(root())
        .output()
        .unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).trim().to_string(),
    )
}

#[test]
fn speed_ranges_are_exact_decimals() {
    let v = levels("speeds", "6:7:0.25").unwrap();
    assert_eq!(v, [6.0, 6.25, 6.5, 6.75, 7.0]);
    // 0.1 steps accumulate no float noise and reach the end.
    let v = levels("speeds", "0.1:0.7:0.1").unwrap();
    assert_eq!(v.len(), 7);
    assert_eq!(v[2].to_string(), "0.3");
    assert_eq!(levels("speeds", "8").unwrap(), [8.0]);
}

/// map.csv from 1 and 2 threads is byte-identical; it has one row of 15
/// cells per configuration and speed, in that order.
#[test]
fn the_map_does_not_depend_on_the_threads() {
    let dir = tempfile::tempdir().unwrap();
    let mut files = Vec::new();
    for jobs in ["1", "2"] {
        let out = dir.path().join(jobs);
        let o = out.to_string_lossy().into_owned();
        let args = [
            "map",
            "j-turn",
            "--passengers",
            "2..3",
            "--speeds",
            "7:8.5:0.5",
            "--jobs",
            jobs,
            "--out",
            &o,
        ];
        let (ok, err) = cli(&args);
        assert!(ok, "{err}");
        assert!(out.join("map.png").is_file());
        files.push(std::fs::read_to_string(out.join("map.csv")).unwrap());
    }
    assert_eq!(files[0], files[1]);
    let rows: Vec<csv::StringRecord> = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(files[0].as_bytes())
        .records()
        .map(Result::unwrap)
        .collect();
    assert_eq!(rows.len(), 1 + 2 * 4);
    assert!(rows.iter().all(|r| r.len() == 15), "{rows:?}");
    let order: Vec<(&str, &str)> = rows[1..].iter().map(|r| (&r[0], &r[3])).collect();
    assert_eq!(order[0], ("2", "7"));
    assert_eq!(order[3], ("2", "8.5"));
    assert_eq!(order[4], ("3", "7"));
}

/// Each cell is the single run (with its recorded samples) at that speed,
/// and a wheel lifts exactly at the speeds at and above the lowest lifting
/// speed of the bisection search (which stops at the lift, without body
/// contacts), so the map's lift boundary is where the search puts it.
#[test]
fn cells_are_single_runs_and_the_lift_boundary_is_the_search_s() {
    let data = body();
    let scenarios = [j_turn(2, Some(&data))];
    let speeds = [7.5, 7.75, 8.25];
    let map = run_map(&scenarios, &speeds, 2, |s, v| s.outcome(v));
    let lowest = search(&j_turn(2, None))
        .unwrap()
        .found
        .expect("the 2-passenger J-turn lifts")
        .refined;
    assert!(lowest > 7.5 && lowest < 8.25, "{lowest}");
    for cell in &map {
        let recorded = Summary::of(&scenarios[0].run(cell.speed_m_s).unwrap());
        assert_eq!(cell.result.as_ref().unwrap(), &recorded);
        let lifted = recorded.lift.is_some();
        assert_eq!(lifted, cell.speed_m_s >= lowest, "at {}", cell.speed_m_s);
        assert_eq!(class(&cell.result) == "no lift", !lifted);
    }
}

/// Moving the edge to its own geometry changes nothing; moving it puts its
/// rear ends exactly where asked, keeps the tube radius and the shape (the
/// nose segments scale across by the same factor).
#[test]
fn the_shield_edge_moves_where_asked() {
    let data = body();
    let own = edge_geometry(&data).unwrap();
    // The generator's rear vertex (1.35, ±0.575, 0.28) with the ellipsoid's
    // 10 % overshoot beyond the vertex.
    assert!((own.height_m - 0.276).abs() < 0.002, "{own:?}");
    assert!((own.half_width_m - 0.581).abs() < 0.002, "{own:?}");
    let same = with_edge(&data, own).unwrap();
    for (a, b) in data.surfaces.iter().zip(&same.surfaces) {
        assert!((a.center - b.center).norm() < 1e-12, "{}", a.name);
        assert!((a.semi_axes - b.semi_axes).norm() < 1e-12, "{}", a.name);
        assert!(a.rotation.angle_to(&b.rotation) < 1e-12, "{}", a.name);
    }
    let to = EdgeGeometry {
        height_m: 0.22,
        half_width_m: 0.62,
    };
    let moved = with_edge(&data, to).unwrap();
    let got = edge_geometry(&moved).unwrap();
    assert!((got.height_m - 0.22).abs() < 1e-12 && (got.half_width_m - 0.62).abs() < 1e-12);
    let s = 0.62 / own.half_width_m;
    for (a, b) in data.surfaces.iter().zip(&moved.surfaces) {
        if a.name.starts_with("lower_edge") {
            let expect = Vector3::new(a.center.x, s * a.center.y, a.center.z + 0.22 - own.height_m);
            assert!((b.center - expect).norm() < 1e-12, "{}", a.name);
            assert_eq!(b.semi_axes.y, a.semi_axes.y);
        } else {
            assert_eq!(a.center, b.center, "{}", a.name);
        }
    }
    let ((z0, z1), (_, w1)) = edge_limits(&data);
    assert_eq!(z0, 0.025);
    assert!((z1 - 0.33).abs() < 1e-12 && (w1 - 0.66).abs() < 1e-12);
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let (ok, err) = cli(args);
    assert!(!ok, "{args:?} should fail");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err:?}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err:?} lacks {n:?}");
    }
}

#[test]
fn bad_map_requests_are_one_line_errors() {
    fn map<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        let mut a = vec!["map", "j-turn", "--out", "/nonexistent/never"];
        a.extend_from_slice(extra);
        a
    }
    fails_with(
        &map(&["--speeds", "6:12:0"]),
        &["speeds", "6:12:0", "step must be above 0"],
    );
    fails_with(&map(&["--speeds", "6:12:-1"]), &["step must be above 0"]);
    fails_with(
        &map(&["--speeds", "12:6:0.5"]),
        &["start must not lie above the end"],
    );
    fails_with(&map(&["--speeds", "6-12"]), &["START:END:STEP"]);
    fails_with(&map(&["--speeds", "0:2:1"]), &["speed", "above 0"]);
    fails_with(
        &map(&["--speeds", "6:7:1", "--passengers", "0..4"]),
        &["--passengers 0..4"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--passengers", "3..1"]),
        &["--passengers 3..1"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--passengers", "-1"]),
        &["--passengers -1"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--shield-height", "0.2:0.35:0.05"]),
        &["shield-height", "0.35", "floor sill"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--shield-height", "0.01"]),
        &["shield-height", "clears the road"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--shield-half-width", "0"]),
        &["shield-half-width", "above 0"],
    );
    fails_with(
        &map(&["--speeds", "6:7:1", "--shield-half-width", "0.7"]),
        &["shield-half-width", "half-width"],
    );
    fails_with(
        &map(&[
            "--speeds",
            "6:7:1",
            "--shield-height",
            "0.25",
            "--no-body-contact",
        ]),
        &["--no-body-contact"],
    );
    fails_with(&map(&["--speeds", "6:7:1", "--jobs", "0"]), &["--jobs 0"]);
    fails_with(&map(&["--speed", "8"]), &["--speeds"]);
    fails_with(&["map", "--speeds", "6:7:1"], &["name the manoeuvre"]);
    fails_with(&["j-turn", "rer", "--speed", "8"], &["only after `map`"]);
}
