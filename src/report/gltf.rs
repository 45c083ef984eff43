//! `kinematics.glb`: the recorded motion as binary glTF 2.0 for Blender and
//! any glTF viewer. One node and one mesh per surface — ellipsoids as a
//! shared unit sphere scaled by their semi-axes, meshes and rectangles by
//! their triangles, an infinite ground plane as a 20 m square — and one
//! animation whose channels move every surface not fixed in the world
//! (translation and rotation per snapshot, linear). A root node turns the
//! project's z-up axes into glTF's y-up. Written by hand: the container is
//! a JSON chunk and a binary chunk (glTF 2.0 specification, §4.4).

use super::atomic::write_atomically;
use super::error::ReportError;
use super::kinematics::{Snapshot, WorldShape};
use crate::contact::set::Frame;
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde_json::{json, Value};
use std::path::Path;

/// Latitude and longitude steps of the unit sphere.
const SPHERE: (usize, usize) = (12, 24);
/// Half side of the square drawn for an infinite plane, m.
const PLANE_HALF: f64 = 10.0;
/// glTF component types and buffer targets.
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// The binary chunk being filled and the accessors that view it.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    /// Appends `data` as a buffer view (4-byte aligned) and returns an
    /// accessor over it of `kind` ("VEC3", …), with min/max when given.
    fn floats(
        &mut self,
        data: &[f32],
        kind: &str,
        width: usize,
        target: Option<u32>,
        bounds: bool,
    ) -> usize {
        let offset = self.bin.len();
        self.bin.extend(data.iter().flat_map(|x| x.to_le_bytes()));
        let mut view = json!({"buffer": 0, "byteOffset": offset, "byteLength": data.len() * 4});
        if let Some(t) = target {
            view["target"] = json!(t);
        }
        self.views.push(view);
        let mut accessor = json!({
            "bufferView": self.views.len() - 1,
            "componentType": FLOAT,
            "count": data.len() / width,
            "type": kind,
        });
        if bounds {
            let column = |k: usize| data.iter().skip(k).step_by(width).copied();
            let min: Vec<f32> = (0..width)
                .map(|k| column(k).fold(f32::INFINITY, f32::min))
                .collect();
            let max: Vec<f32> = (0..width)
                .map(|k| column(k).fold(f32::NEG_INFINITY, f32::max))
                .collect();
            accessor["min"] = json!(min);
            accessor["max"] = json!(max);
        }
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    fn indices(&mut self, data: &[u32]) -> usize {
        let offset = self.bin.len();
        self.bin.extend(data.iter().flat_map(|x| x.to_le_bytes()));
        self.views.push(json!({"buffer": 0, "byteOffset": offset, "byteLength": data.len() * 4, "target": ELEMENT_ARRAY_BUFFER}));
        self.accessors.push(json!({
            "bufferView": self.views.len() - 1,
            "componentType": UNSIGNED_INT,
            "count": data.len(),
            "type": "SCALAR",
        }));
        self.accessors.len() - 1
    }

    /// A triangle primitive: (positions, normals or none, indices) accessors.
    fn primitive(
        &mut self,
        positions: &[f32],
        normals: Option<&[f32]>,
        indices: &[u32],
        material: usize,
    ) -> Value {
        let mut attributes =
            json!({"POSITION": self.floats(positions, "VEC3", 3, Some(ARRAY_BUFFER), true)});
        if let Some(n) = normals {
            attributes["NORMAL"] = json!(self.floats(n, "VEC3", 3, Some(ARRAY_BUFFER), false));
        }
        json!({"attributes": attributes, "indices": self.indices(indices), "material": material})
    }
}

/// The unit sphere: positions (also its normals) and triangle indices.
fn unit_sphere() -> (Vec<f32>, Vec<u32>) {
    let (nl, nm) = SPHERE;
    let mut p = Vec::new();
    for i in 0..=nl {
        let theta = std::f64::consts::PI * i as f64 / nl as f64;
        for j in 0..=nm {
            let phi = std::f64::consts::TAU * j as f64 / nm as f64;
            let v = [
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ];
            p.extend(v.map(|x| x as f32));
        }
    }
    let at = |i: usize, j: usize| (i * (nm + 1) + j) as u32;
    let mut t = Vec::new();
    for i in 0..nl {
        for j in 0..nm {
            t.extend([
                at(i, j),
                at(i + 1, j),
                at(i + 1, j + 1),
                at(i, j),
                at(i + 1, j + 1),
                at(i, j + 1),
            ]);
        }
    }
    (p, t)
}

/// The node pose of surface `k` in `snap` (world ← node): an ellipsoid's or
/// mesh's pose, or a plane's point with axes (u, n × u, n).
fn pose(snap: &Snapshot, k: usize) -> Isometry3<f64> {
    match &snap.surfaces[k].shape {
        WorldShape::Ellipsoid(e) => e.pose,
        WorldShape::Mesh { pose, .. } => *pose,
        WorldShape::Plane(p) => {
            let n = p.normal.into_inner();
            let u = p.rectangle.map_or_else(
                || {
                    n.cross(&Vector3::x())
                        .try_normalize(1e-9)
                        .unwrap_or(Vector3::y())
                },
                |r| r.u.into_inner(),
            );
            let r = Rotation3::from_basis_unchecked(&[u, n.cross(&u), n]);
            Isometry3::from_parts(
                Translation3::from(p.point.coords),
                UnitQuaternion::from_rotation_matrix(&r),
            )
        }
    }
}

/// The triangles of surface `k` in node coordinates (positions, indices);
/// `None` for an ellipsoid (the shared unit sphere).
fn geometry(snap: &Snapshot, k: usize) -> Option<(Vec<f32>, Vec<u32>)> {
    match &snap.surfaces[k].shape {
        WorldShape::Ellipsoid(_) => None,
        WorldShape::Mesh { mesh, .. } => Some((
            mesh.vertices()
                .iter()
                .flat_map(|v| [v.x as f32, v.y as f32, v.z as f32])
                .collect(),
            mesh.triangles().iter().flatten().copied().collect(),
        )),
        WorldShape::Plane(p) => {
            let (hu, hv) = p
                .rectangle
                .map_or((PLANE_HALF, PLANE_HALF), |r| (r.half_u, r.half_v));
            let corners = [(hu, hv), (-hu, hv), (-hu, -hv), (hu, -hv)];
            let positions = corners
                .iter()
                .flat_map(|&(a, b)| [a as f32, b as f32, 0.0])
                .collect();
            Some((positions, vec![0, 1, 2, 0, 2, 3]))
        }
    }
}

/// The glTF document and binary chunk of `snapshots`; an error if there are none.
fn document(snapshots: &[Snapshot]) -> Result<(Value, Vec<u8>), String> {
    let first = snapshots.first().ok_or("no snapshots were recorded")?;
    let mut b = Builder::default();
    let (sphere, sphere_indices) = unit_sphere();
    let sphere_primitive = b.primitive(&sphere, Some(&sphere), &sphere_indices, 0);
    let (mut meshes, mut nodes) = (Vec::new(), Vec::new());
    for (k, s) in first.surfaces.iter().enumerate() {
        let body = matches!(s.frame, Frame::Body(_));
        let primitive = match geometry(first, k) {
            None => {
                let mut p = sphere_primitive.clone();
                p["material"] = json!(if body { 0 } else { 1 });
                p
            }
            Some((positions, indices)) => b.primitive(&positions, None, &indices, 1),
        };
        meshes.push(json!({"name": s.name, "primitives": [primitive]}));
        let p = pose(first, k);
        let q = p.rotation.coords;
        let mut node = json!({
            "name": s.name,
            "mesh": meshes.len() - 1,
            "translation": [p.translation.x, p.translation.y, p.translation.z],
            "rotation": [q.x, q.y, q.z, q.w],
        });
        if let WorldShape::Ellipsoid(e) = &s.shape {
            node["scale"] = json!([e.semi_axes.x, e.semi_axes.y, e.semi_axes.z]);
        }
        nodes.push(node);
    }
    let times: Vec<f32> = snapshots.iter().map(|s| s.time as f32).collect();
    let input = b.floats(&times, "SCALAR", 1, None, true);
    let (mut samplers, mut channels) = (Vec::new(), Vec::new());
    for (k, _) in first
        .surfaces
        .iter()
        .enumerate()
        .filter(|(_, s)| s.frame != Frame::World)
    {
        let poses: Vec<Isometry3<f64>> = snapshots.iter().map(|snap| pose(snap, k)).collect();
        let t: Vec<f32> = poses
            .iter()
            .flat_map(|p| {
                p.translation
                    .vector
                    .iter()
                    .map(|&x| x as f32)
                    .collect::<Vec<_>>()
            })
            .collect();
        let r: Vec<f32> = poses
            .iter()
            .flat_map(|p| {
                p.rotation
                    .coords
                    .iter()
                    .map(|&x| x as f32)
                    .collect::<Vec<_>>()
            })
            .collect();
        for (path, data, kind, width) in [("translation", t, "VEC3", 3), ("rotation", r, "VEC4", 4)]
        {
            let output = b.floats(&data, kind, width, None, false);
            samplers.push(json!({"input": input, "output": output, "interpolation": "LINEAR"}));
            channels
                .push(json!({"sampler": samplers.len() - 1, "target": {"node": k, "path": path}}));
        }
    }
    // z up → y up: −90° about x.
    let h = std::f64::consts::FRAC_1_SQRT_2;
    nodes.push(json!({"name": "injury-sim (z up)", "rotation": [-h, 0.0, 0.0, h], "children": (0..first.surfaces.len()).collect::<Vec<_>>()}));
    let mut doc = json!({
        "asset": {"version": "2.0", "generator": format!("injury-sim {}", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"nodes": [nodes.len() - 1]}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": [
            {"name": "body", "pbrMetallicRoughness": {"baseColorFactor": [0.36, 0.51, 0.71, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.8}},
            {"name": "surface", "doubleSided": true, "pbrMetallicRoughness": {"baseColorFactor": [0.75, 0.75, 0.75, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.9}},
        ],
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{"byteLength": b.bin.len()}],
    });
    if !channels.is_empty() {
        doc["animations"] = json!([{"name": "run", "samplers": samplers, "channels": channels}]);
    }
    Ok((doc, b.bin))
}

/// `bytes` padded with `fill` to a multiple of 4.
fn padded(mut bytes: Vec<u8>, fill: u8) -> Vec<u8> {
    while bytes.len() % 4 != 0 {
        bytes.push(fill);
    }
    bytes
}

/// Writes `snapshots` to `path` as binary glTF 2.0, atomically.
pub fn write_glb(path: &Path, snapshots: &[Snapshot]) -> Result<(), ReportError> {
    let (doc, bin) = document(snapshots).map_err(|reason| ReportError::Data {
        path: path.to_path_buf(),
        title: "kinematics.glb".into(),
        reason,
    })?;
    let json = padded(doc.to_string().into_bytes(), b' ');
    let bin = padded(bin, 0);
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((json.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(json);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(bin);
    write_atomically(path, &out).map_err(|e| ReportError::io(path, e))
}
