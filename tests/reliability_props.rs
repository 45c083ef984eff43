//! Properties (issue 18): the readers (case and study TOML, OBJ, STL,
//! channel CSV, ISO-MME) return a value or an error on arbitrary bytes and
//! never panic; a generated head drop in the valid range (mass, radius,
//! drop height, stiffness, time step, output rate) either runs with finite
//! channels or stops with a one-line error. The fuzz targets in fuzz/ run
//! the same readers for longer.

use injury_sim::contact::geometry::read_mesh;
use injury_sim::model::load_case;
use injury_sim::signal::{ChannelTable, IsoMmeTest};
use injury_sim::study::{Spec, BASES};
use injury_sim::{assemble, simulate};
use proptest::prelude::*;
use std::path::Path;

fn bytes() -> impl Strategy<Value = Vec<u8>> {
    prop_oneof![
        proptest::collection::vec(any::<u8>(), 0..600),
        // Mostly printable text, so the parsers get past their first byte.
        "[ -~\n]{0,600}".prop_map(String::into_bytes),
    ]
}

/// Text near each format: its keywords and numbers in random order.
fn near(words: &'static [&'static str]) -> impl Strategy<Value = Vec<u8>> {
    let token = prop_oneof![
        proptest::sample::select(words).prop_map(str::to_string),
        any::<f64>().prop_map(|x| x.to_string()),
        (-5i64..50).prop_map(|x| x.to_string()),
        proptest::sample::select(&[" ", "\n", ",", "/", "=", "[", "]", "\"", ":"][..])
            .prop_map(str::to_string),
    ];
    proptest::collection::vec(token, 0..80).prop_map(|t| t.concat().into_bytes())
}

const OBJ: &[&str] = &["v", "f", "vn", "vt", "o", "g", "#", "1/1", "-1", "mtllib"];
const STL: &[&str] = &[
    "solid", "facet", "normal", "outer", "loop", "vertex", "endloop", "endfacet", "endsolid",
];
const CSV: &[&str] = &[
    "time (s)", "t", "a (g)", "x (m)", "nan", "inf", "1e308", "0.001",
];
const MME: &[&str] = &[
    "Number of channels :",
    "Name of channel 001 :",
    "11HEAD0000H3ACXA",
    "Channel code :",
    "Time of first sample :",
    "Sampling interval :",
    "Number of samples :",
    "Unit :",
    "g",
];
const TOML: &[&str] = &[
    "[simulation]",
    "end_time",
    "time_step",
    "[[body]]",
    "name",
    "mass",
    "position",
    "inertia",
    "[[joint]]",
    "kind",
    "\"free\"",
    "include",
    "[[surface]]",
    "shape",
    "\"mesh\"",
    "file",
    "base",
    "\"pedestrian\"",
    "[factors]",
    "speed",
    "[padding.f]",
    "surfaces",
    "scale",
    "design",
    "\"lhs\"",
    "samples",
    "{ from = 1, to = 2 }",
];

fn in_dir(name: &str, data: &[u8]) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, data).unwrap();
    (dir, path)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn mesh_readers_never_panic(obj in prop_oneof![bytes(), near(OBJ)], stl in prop_oneof![bytes(), near(STL)]) {
        let (_d, path) = in_dir("m.obj", &obj);
        let _ = read_mesh(&path);
        let (_d, path) = in_dir("m.stl", &stl);
        let _ = read_mesh(&path);
    }

    #[test]
    fn channel_csv_never_panics(data in prop_oneof![bytes(), near(CSV)]) {
        if let Ok(t) = ChannelTable::from_reader("p.csv", data.as_slice(), None) {
            for name in t.headers().to_vec() {
                // Not resampled: an arbitrary time span may ask for up to
                // the 1e8-sample cap (800 MB); see the test below.
                let _ = t.signal(&name, None);
            }
        }
    }

    #[test]
    fn iso_mme_never_panics(mme in bytes(), chn in near(MME), channel in near(MME)) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("Channel")).unwrap();
        std::fs::write(dir.path().join("t.mme"), mme).unwrap();
        std::fs::write(dir.path().join("Channel/t.chn"), chn).unwrap();
        std::fs::write(dir.path().join("Channel/t.001"), channel).unwrap();
        if let Ok(test) = IsoMmeTest::open(dir.path()) {
            for code in test.codes().map(str::to_string).collect::<Vec<_>>() {
                let _ = test.channel(&code);
            }
        }
    }

    #[test]
    fn toml_loaders_never_panic(data in prop_oneof![bytes(), near(TOML)]) {
        let (_d, path) = in_dir("c.toml", &data);
        let _ = load_case(&path);
        let _ = Spec::parse(Path::new("s.toml"), &String::from_utf8_lossy(&data), BASES);
    }
}

/// Found by the channel_csv fuzz target: a time column spanning 1.1e50 s
/// resampled at 0.1 ms overflowed the sample count (a panic, or an
/// allocation that aborts); it is an error naming the interval.
#[test]
fn resampling_a_huge_time_span_is_an_error() {
    let csv = b"time (s),a (g)\n0,1\n1.1e50,3\n";
    let t = ChannelTable::from_reader("p.csv", &csv[..], None).unwrap();
    let err = t.signal("a (g)", Some(1e-4)).unwrap_err().to_string();
    assert!(
        err.contains("resampling interval") && err.contains("1e8 samples"),
        "{err}"
    );
    // 1 s at 0.1 ms is fine: 10001 samples.
    let csv = b"time (s),a (g)\n0,1\n1,3\n";
    let t = ChannelTable::from_reader("p.csv", &csv[..], None).unwrap();
    assert_eq!(t.signal("a (g)", Some(1e-4)).unwrap().values.len(), 10001);
}

/// A ball of `mass` and `radius` dropped from `gap` above a plane with a
/// linear skin of `stiffness`, at `time_step` with output every `every` steps.
#[derive(Debug, Clone)]
struct Drop {
    mass: f64,
    radius: f64,
    gap: f64,
    stiffness: f64,
    time_step: f64,
    every: u32,
    end_time: f64,
}

fn drops() -> impl Strategy<Value = Drop> {
    (
        0.1f64..50.0,
        0.01f64..0.5,
        0.0f64..1.0,
        1e3f64..1e8,
        -6.0f64..-3.0,
        1u32..20,
        0.005f64..0.1,
    )
        .prop_map(|(mass, radius, gap, stiffness, lg, every, end_time)| Drop {
            mass,
            radius,
            gap,
            stiffness,
            time_step: 10f64.powf(lg),
            every,
            end_time,
        })
}

fn case(d: &Drop) -> String {
    // A solid sphere's inertia, 2/5 m r².
    let i = 0.4 * d.mass * d.radius * d.radius;
    format!(
        r#"[simulation]
end_time = {}
time_step = {:e}
output_rate = {:e}
[[characteristic]]
name = "skin"
stiffness = {:e}
max_deflection = {}
[[body]]
name = "ball"
mass = {}
position = [0.0, 0.0, {}]
inertia = [{i:e}, {i:e}, {i:e}]
[[body.ellipsoid]]
name = "ball_e"
semi_axes = [{r}, {r}, {r}]
characteristic = "skin"
[[joint]]
name = "free"
kind = "free"
parent = "world"
child = "ball"
[[surface]]
name = "ground"
shape = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[contact]]
a = ["ball"]
b = ["ground"]
[[sensor]]
name = "ball"
kind = "accelerometer"
body = "ball"
"#,
        d.end_time,
        d.time_step,
        1.0 / (d.time_step * d.every as f64),
        d.stiffness,
        d.radius,
        d.mass,
        d.gap + d.radius,
        r = d.radius,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Too stiff for the step, a drop may diverge: that must be a one-line
    /// error naming the case, never NaN in the channels or a panic.
    #[test]
    fn a_valid_head_drop_runs_finite_or_fails_in_one_line(d in drops()) {
        let (_dir, path) = in_dir("drop.toml", case(&d).as_bytes());
        let one_line = |e: String| {
            prop_assert!(!e.contains('\n'), "{e}");
            prop_assert!(!e.is_empty());
            Ok(())
        };
        let loaded = match load_case(&path) {
            Ok(c) => c,
            Err(e) => return one_line(e.to_string()),
        };
        let system = match assemble::assemble(&loaded) {
            Ok(s) => s,
            Err(e) => return one_line(e.to_string()),
        };
        match simulate::run(&system) {
            Ok(c) => {
                // The memory check's count is the rows the run kept.
                let expected = (d.end_time / d.time_step).round() as usize / d.every as usize + 1;
                prop_assert_eq!(c.rows.len(), expected);
                let row = (c.names.len() * 8 + std::mem::size_of::<Vec<f64>>()) as f64;
                prop_assert_eq!(simulate::output_bytes(&system), expected as f64 * row);
                prop_assert!(c.rows.iter().flatten().all(|x| x.is_finite()), "non-finite channel");
            }
            Err(f) => one_line(f.to_string())?,
        }
    }
}
