//! The recorded motion as JSON for the report page's animated view: each
//! surface's geometry once, in its frame's coordinates (ellipsoids by semi-
//! axes and local pose, meshes and rectangles as triangles, infinite planes
//! by point and normal), then per instant the pose of every frame, the
//! touching surfaces, the belt paths and the position markers.

use super::kinematics::{Event, Snapshot, WorldShape};
use crate::contact::set::Frame;
use nalgebra::{Isometry3, Point3, UnitQuaternion};
use serde_json::{json, Value};

/// Rounds to `digits` decimals (0.1 mm for positions keeps the page small
/// and is far below a pixel).
fn round(x: f64, digits: i32) -> f64 {
    let f = 10f64.powi(digits);
    (x * f).round() / f
}

fn point(p: &Point3<f64>) -> [f64; 3] {
    [round(p.x, 4), round(p.y, 4), round(p.z, 4)]
}

/// A pose as [x, y, z, qw, qx, qy, qz].
fn pose(p: &Isometry3<f64>) -> [f64; 7] {
    let t = p.translation.vector;
    let q: &UnitQuaternion<f64> = &p.rotation;
    let r = |x: f64| round(x, 5);
    [
        round(t.x, 4),
        round(t.y, 4),
        round(t.z, 4),
        r(q.w),
        r(q.i),
        r(q.j),
        r(q.k),
    ]
}

/// The animation of `snapshots` (all of one run, same surfaces in the same
/// order) with the filmstrip `events` as jump marks; `None` without snapshots.
pub fn animation_json(snapshots: &[Snapshot], events: &[Event]) -> Option<Value> {
    let first = snapshots.first()?;
    let mut frames: Vec<Frame> = Vec::new();
    let mut frame_of = Vec::new();
    for s in &first.surfaces {
        let k = frames
            .iter()
            .position(|f| *f == s.frame)
            .unwrap_or_else(|| {
                frames.push(s.frame);
                frames.len() - 1
            });
        frame_of.push(k);
    }
    // Pose of the first surface on each frame, per snapshot.
    let frame_pose = |snap: &Snapshot, k: usize| {
        let i = frame_of
            .iter()
            .position(|&f| f == k)
            .expect("every frame has a surface");
        snap.frame_poses[i]
    };
    let surfaces: Vec<Value> = first
        .surfaces
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let to_local = first.frame_poses[i].inverse();
            let body = matches!(s.frame, Frame::Body(_));
            let mut v = match &s.shape {
                WorldShape::Ellipsoid(e) => json!({
                    "kind": "ellipsoid",
                    "axes": [e.semi_axes.x, e.semi_axes.y, e.semi_axes.z],
                    "local": pose(&(to_local * e.pose)),
                }),
                WorldShape::Mesh { mesh, pose: p } => {
                    let local = to_local * p;
                    let vertices: Vec<f64> = mesh
                        .vertices()
                        .iter()
                        .flat_map(|v| point(&(local * Point3::from(*v))))
                        .collect();
                    let triangles: Vec<u32> = mesh.triangles().iter().flatten().copied().collect();
                    json!({"kind": "mesh", "vertices": vertices, "triangles": triangles})
                }
                WorldShape::Plane(p) => match p.rectangle {
                    Some(r) => {
                        let (u, w) = (r.u.into_inner() * r.half_u, p.normal.cross(&r.u) * r.half_v);
                        let vertices: Vec<f64> = [u + w, w - u, -u - w, u - w]
                            .iter()
                            .flat_map(|c| point(&(to_local * (p.point + c))))
                            .collect();
                        json!({"kind": "mesh", "vertices": vertices, "triangles": [0, 1, 2, 0, 2, 3]})
                    }
                    None => json!({
                        "kind": "plane",
                        "point": point(&p.point),
                        "normal": [p.normal.x, p.normal.y, p.normal.z],
                    }),
                },
            };
            v["name"] = json!(s.name);
            v["body"] = json!(body);
            v["frame"] = json!(frame_of[i]);
            v
        })
        .collect();
    let poses: Vec<Vec<f64>> = snapshots
        .iter()
        .map(|s| {
            (0..frames.len())
                .flat_map(|k| pose(&frame_pose(s, k)))
                .collect()
        })
        .collect();
    let touching: Vec<Vec<usize>> = snapshots
        .iter()
        .map(|s| {
            s.surfaces
                .iter()
                .enumerate()
                .filter(|(_, p)| p.touching)
                .map(|(i, _)| i)
                .collect()
        })
        .collect();
    let belts: Vec<Vec<Vec<f64>>> = snapshots
        .iter()
        .map(|s| {
            s.belts
                .iter()
                .map(|b| b.iter().flat_map(point).collect())
                .collect()
        })
        .collect();
    let marker_names: Vec<&str> = first.markers.iter().map(|m| m.0.as_str()).collect();
    let markers: Vec<Vec<f64>> = snapshots
        .iter()
        .map(|s| s.markers.iter().flat_map(|m| point(&m.1)).collect())
        .collect();
    let times: Vec<f64> = snapshots.iter().map(|s| round(s.time, 6)).collect();
    Some(json!({
        "times": times,
        "frames": frames.len(),
        "surfaces": surfaces,
        "poses": poses,
        "touching": touching,
        "belts": belts,
        "marker_names": marker_names,
        "markers": markers,
        "events": events,
    }))
}
