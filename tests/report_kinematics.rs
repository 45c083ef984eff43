//! kinematics.png: snapshots recorded during a run (surfaces, belts,
//! markers, which surfaces touch) and drawn as a filmstrip of side and front
//! views.

use injury_sim::cases::run::record;
use injury_sim::contact::geometry::{Plane, TriMeshSurface};
use injury_sim::contact::set::{ContactModel, Frame, FrameMotion, Shape, SurfaceModel};
use injury_sim::report::{
    write_kinematics_png, ReportError, Scene, Snapshot, SnapshotRecorder, SNAPSHOT_INTERVAL,
    TOUCH_N,
};
use injury_sim::sensors::SensorKind;
use injury_sim::{assemble, model, simulate};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, UnitVector3, Vector3, Vector6};
use std::path::PathBuf;
use std::sync::Arc;

fn out(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("report")
        .join(name)
}

fn decode(path: &PathBuf) -> image::RgbImage {
    image::open(path).expect("a PNG that decodes").to_rgb8()
}

/// A stick pedestrian pivoting about its feet onto a moving wedge-shaped
/// vehicle front: body 0 tilts back by up to 75° over 140 ms, the vehicle
/// (kinematic 0) drives forward at 8 m/s from x = −1.2 m.
struct Motion(f64);

impl FrameMotion for Motion {
    fn pose(&self, frame: Frame) -> Isometry3<f64> {
        let t = self.0;
        match frame {
            Frame::World => Isometry3::identity(),
            Frame::Body(_) => Isometry3::from_parts(
                Translation3::new(0.0, 0.0, 0.0),
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -1.3 * (t / 0.14).min(1.0)),
            ),
            Frame::Kinematic(_) => Isometry3::translation(-1.2 + 8.0 * t, 0.0, 0.0),
        }
    }
    fn velocity(&self, _frame: Frame) -> Vector6<f64> {
        Vector6::zeros()
    }
}

fn ellipsoid(name: &str, body: usize, semi: [f64; 3], at: [f64; 3], tilt: f64) -> SurfaceModel {
    SurfaceModel {
        name: name.into(),
        frame: Frame::Body(body),
        shape: Shape::Ellipsoid {
            semi_axes: Vector3::from(semi),
            local: Isometry3::from_parts(
                Translation3::new(at[0], at[1], at[2]),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), tilt),
            ),
        },
    }
}

fn scene() -> ContactModel {
    let mut c = ContactModel::default();
    let z = UnitVector3::new_normalize(Vector3::z());
    c.surfaces.push(SurfaceModel {
        name: "ground".into(),
        frame: Frame::World,
        shape: Shape::Plane(Plane::infinite(Point3::origin(), z)),
    });
    for (i, y) in [(0, 0.1), (1, -0.1)] {
        c.surfaces
            .push(ellipsoid("leg", i, [0.06, 0.06, 0.42], [0.0, y, 0.45], 0.0));
    }
    c.surfaces.push(ellipsoid(
        "pelvis",
        2,
        [0.12, 0.18, 0.1],
        [0.0, 0.0, 0.95],
        0.0,
    ));
    c.surfaces.push(ellipsoid(
        "torso",
        2,
        [0.12, 0.2, 0.28],
        [0.0, 0.0, 1.3],
        0.2,
    ));
    c.surfaces.push(ellipsoid(
        "head",
        3,
        [0.1, 0.08, 0.12],
        [0.0, 0.0, 1.7],
        0.0,
    ));
    // Wedge vehicle front: bumper at x = 0, bonnet rising to 0.9 m at x = −0.8.
    let v: Vec<Point3<f64>> = [
        [0.0, -0.7, 0.25],
        [0.0, 0.7, 0.25],
        [0.0, 0.7, 0.6],
        [0.0, -0.7, 0.6],
        [-0.8, -0.7, 0.25],
        [-0.8, 0.7, 0.25],
        [-0.8, 0.7, 0.9],
        [-0.8, -0.7, 0.9],
    ]
    .map(Point3::from)
    .to_vec();
    let quads = [
        [0, 1, 2, 3],
        [4, 7, 6, 5],
        [0, 3, 7, 4],
        [1, 5, 6, 2],
        [3, 2, 6, 7],
        [0, 4, 5, 1],
    ];
    let tris: Vec<[u32; 3]> = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    c.surfaces.push(SurfaceModel {
        name: "front".into(),
        frame: Frame::Kinematic(0),
        shape: Shape::Mesh {
            mesh: Arc::new(TriMeshSurface::new(&v, &tris).unwrap()),
            local: Isometry3::identity(),
        },
    });
    let screen_normal = UnitVector3::new_normalize(Vector3::new(0.6, 0.0, 0.8));
    let windscreen = Plane::rectangle(
        Point3::new(-1.05, 0.0, 1.1),
        screen_normal,
        Vector3::y(),
        0.65,
        0.3,
    )
    .unwrap();
    c.surfaces.push(SurfaceModel {
        name: "windscreen".into(),
        frame: Frame::Kinematic(0),
        shape: Shape::Plane(windscreen),
    });
    c
}

/// Pixels of exactly `rgb`.
fn count(img: &image::RgbImage, rgb: [u8; 3]) -> usize {
    img.pixels().filter(|p| p.0 == rgb).count()
}

#[test]
fn synthetic_pedestrian_filmstrip_has_a_panel_per_instant_and_event() {
    let contact = scene();
    let snapshots: Vec<Snapshot> = (0..=120)
        .map(|k| k as f64 * SNAPSHOT_INTERVAL)
        .map(|t| Snapshot::capture(&Scene::surfaces(&contact), &Motion(t), t))
        .collect();
    let path = out("kinematics_synthetic.png");
    let plain = write_kinematics_png(
        &path,
        &snapshots,
        "Pedestrian impact at 8 m/s (synthetic)",
        &[],
    )
    .unwrap();
    let img = decode(&path);
    // 0, 20, …, 120 ms: 7 panels, one strip of side and front rows.
    let with_event = write_kinematics_png(
        &out("kinematics_synthetic_event.png"),
        &snapshots,
        "Pedestrian impact at 8 m/s (synthetic)",
        &[("bonnet contact".into(), 0.0513)],
    )
    .unwrap();
    let img_event = image::load_from_memory(&with_event).unwrap().to_rgb8();
    assert_ne!(plain, with_event);
    assert!(
        img_event.height() > img.height(),
        "an eighth panel (the event) wraps the strip: {} vs {} px",
        img_event.height(),
        img.height()
    );
    // Bodies in one fill, vehicle surfaces in the grey fill; nothing touches
    // (no contact channels were given): the orange is the legend's 26 × 16
    // swatch alone.
    assert!(count(&img, [92, 130, 180]) > 5000);
    assert!(count(&img, [190, 190, 190]) > 2000);
    assert_eq!(count(&img, [235, 110, 20]), 26 * 16);
}

#[test]
fn head_drop_run_records_a_snapshot_every_interval_and_observing_changes_nothing() {
    let case = model::load_case(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("cases/examples/head_drop.toml"),
    )
    .unwrap();
    let system = assemble::assemble(&case).unwrap();
    let mut recorder = SnapshotRecorder::new(Scene::of(&system), SNAPSHOT_INTERVAL);
    let channels = simulate::run_with(&system, &mut recorder).unwrap();
    assert_eq!(
        channels,
        simulate::run(&system).unwrap(),
        "observing changes nothing"
    );
    let times: Vec<f64> = recorder.snapshots().iter().map(|s| s.time).collect();
    let expected = (system.run.end_time / SNAPSHOT_INTERVAL).round() as usize + 1;
    assert_eq!(times.len(), expected, "{times:?}");
    for (k, t) in times.iter().enumerate() {
        assert!((t - k as f64 * SNAPSHOT_INTERVAL).abs() < 1e-9, "{times:?}");
    }
    // The head_cg marker is the head_cg channel, sample for sample.
    let col = |n: &str| channels.names.iter().position(|h| h == n).unwrap();
    let (cx, cz) = (col("head_cg_x (m)"), col("head_cg_z (m)"));
    for s in recorder.snapshots() {
        let row = channels
            .rows
            .iter()
            .find(|r| (r[0] - s.time).abs() < 1e-12)
            .unwrap();
        let (_, p) = s.markers.iter().find(|m| m.0 == "head_cg").unwrap();
        assert!((p.x - row[cx]).abs() < 1e-12 && (p.z - row[cz]).abs() < 1e-12);
    }
    let path = out("kinematics_head_drop.png");
    write_kinematics_png(
        &path,
        recorder.snapshots(),
        "Head drop 0.376 m onto a rigid plate",
        &[],
    )
    .unwrap();
    assert!(count(&decode(&path), [92, 130, 180]) > 500);
}

/// The surfaces marked as touching are those of contact groups whose force
/// channel is above the touch threshold, and the head touches at the head
/// impact the channels record.
#[test]
fn touching_surfaces_agree_with_the_contact_force_channels() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let file = root.join("cases/pedestrian_offset_30.toml");
    let system = assemble::assemble(&model::load_case(&file).unwrap()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let recorded = record(&system, &file, dir.path()).unwrap();
    let c = &recorded.channels;
    let force = |group: &str, t: f64| {
        let k = c
            .names
            .iter()
            .position(|n| *n == format!("{group}_f (N)"))
            .unwrap();
        c.rows.iter().find(|r| (r[0] - t).abs() < 1e-9).unwrap()[k]
    };
    let groups: Vec<&str> = c
        .names
        .iter()
        .filter_map(|n| n.strip_suffix("_f (N)"))
        .collect();
    let mut head_touches = 0;
    // Contact-force sensors: (group, pairs).
    let sensor_groups: Vec<(&str, &[usize])> = system
        .sensors
        .iter()
        .filter_map(|s| match &s.kind {
            SensorKind::ContactForce { pairs } => Some((s.name.as_str(), pairs.as_slice())),
            _ => None,
        })
        .collect();
    for s in &recorded.snapshots {
        for (i, p) in s.surfaces.iter().enumerate().filter(|(_, p)| p.touching) {
            // A loaded group has a pair with this surface on one side.
            let loaded = sensor_groups.iter().any(|(g, pairs)| {
                force(g, s.time) > TOUCH_N
                    && pairs.iter().any(|&k| {
                        let pair = &system.contact.pairs[k];
                        pair.a == i || pair.b == i
                    })
            });
            assert!(
                loaded,
                "{} touches at {} s with no contact force on it",
                p.name, s.time
            );
        }
        let head = s
            .surfaces
            .iter()
            .find(|p| p.name.contains("head_skin"))
            .unwrap();
        let head_force: f64 = groups
            .iter()
            .filter(|g| g.starts_with("head_"))
            .map(|g| force(g, s.time))
            .sum();
        if head.touching {
            assert!(
                head_force > TOUCH_N,
                "head touches at {} s without force",
                s.time
            );
            head_touches += 1;
        }
        if head_force > 1000.0 {
            assert!(
                head.touching,
                "{head_force} N on the head at {} s, not highlighted",
                s.time
            );
        }
    }
    assert!(
        head_touches >= 2,
        "head touching in {head_touches} snapshots"
    );
}

#[test]
fn nothing_to_draw_is_an_error_naming_the_file() {
    let path = out("kinematics_empty.png");
    let err = write_kinematics_png(&path, &[], "empty", &[]).unwrap_err();
    assert!(matches!(err, ReportError::Data { .. }));
    assert!(err.to_string().contains("kinematics_empty.png"), "{err}");
}

#[test]
fn run_command_writes_kinematics_png_and_report_html_beside_the_channels() {
    let dir = tempfile::tempdir().unwrap();
    let case = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("cases/examples/head_drop.toml");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_injury-sim"))
        .arg("run")
        .arg(case)
        .arg("--out")
        .arg(dir.path())
        .status()
        .unwrap();
    assert!(status.success());
    assert!(count(&decode(&dir.path().join("kinematics.png")), [92, 130, 180]) > 500);
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    assert!(html.contains("id=\"animation-data\""));
}
