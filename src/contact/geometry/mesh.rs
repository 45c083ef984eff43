//! Triangle-mesh contact surface: validation, flat patches, convex creases
//! and corners, and parry's BVH over the triangles.
//!
//! Preprocessing (once, when the mesh is built) groups the mesh into the
//! features a contact can belong to:
//! - a **patch** is a maximal edge-connected set of coplanar triangles
//!   (normals within 0.5° of the patch's first triangle, vertices within
//!   1e-6 of the mesh's bounding-box diagonal of its plane: the rounding of
//!   a mesh written with 6 decimals or as float32, as CAD and FE tools write
//!   them, but not a real fold); all its triangles share one normal and
//!   offset, so a flat region meshed into many triangles behaves exactly like
//!   one plane and yields at most one contact, whichever triangle finds it;
//! - a **crease** is the line where two patches meet along manifold, convex
//!   edges (the neighbour's triangle lies behind the plane);
//! - a **corner** is an interior vertex (closed fan of manifold edges) where
//!   at least three patches meet;
//! - a **valley** is a pair of patches meeting along a concave edge (the
//!   neighbour's triangle lies in front of the plane): contacts with both
//!   are one contact (see `mesh_contact`).
//!
//! A mesh is rejected, naming the triangle, when it is empty, not finite,
//! has a degenerate or duplicated triangle, an edge used by more than two
//! triangles (non-manifold) or two neighbours wound against each other
//! (their normals would point to opposite sides).

use super::mesh_io::MeshDataError as DataError;
use nalgebra::{Point3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};
use std::collections::BTreeMap;

/// Which kind of mesh feature a contact's `feature` id names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeatureKind {
    /// A flat patch, named by its lowest triangle index.
    Face,
    /// A convex crease between two patches, named by crease index.
    Edge,
    /// A convex corner, named by vertex index.
    Vertex,
}

/// Encodes a mesh feature id as `kind << 32 | index` (kind 0 face, 1 edge,
/// 2 vertex).
pub(crate) fn encode_feature(kind: FeatureKind, index: u32) -> u64 {
    ((kind as u64) << 32) | u64::from(index)
}

/// Splits a mesh contact's `feature` into its kind and index.
pub fn decode_feature(feature: u64) -> Option<(FeatureKind, u32)> {
    let kind = match feature >> 32 {
        0 => FeatureKind::Face,
        1 => FeatureKind::Edge,
        2 => FeatureKind::Vertex,
        _ => return None,
    };
    Some((kind, feature as u32))
}

/// One in-plane edge test of a triangle: inside when `m·x − d ≤ slack`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Side {
    pub m: Vector3<f64>,
    pub d: f64,
    pub slack: f64,
}

/// A triangle: its patch, its three edge tests and the crease segments and
/// corners it owns (it is their lowest-index triangle).
#[derive(Debug, Clone)]
pub(crate) struct Face {
    pub patch: u32,
    pub sides: [Side; 3],
    pub segments: std::ops::Range<usize>,
    pub corners: std::ops::Range<usize>,
}

impl Face {
    /// How far `x` lies beyond each edge (`m·x − d`, > 0 outside).
    pub fn beyond(&self, x: &Vector3<f64>) -> [f64; 3] {
        self.sides.map(|s| s.m.dot(x) - s.d)
    }

    /// Whether the edge distances from [`Face::beyond`] put the point inside.
    pub fn inside(&self, beyond: &[f64; 3]) -> bool {
        beyond.iter().zip(&self.sides).all(|(b, s)| *b <= s.slack)
    }
}

/// A flat patch: shared unit normal, plane offset `normal·x = offset`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Patch {
    pub normal: Vector3<f64>,
    pub offset: f64,
    pub feature: u64,
}

/// A convex crease between patches 1 and 2. `e = n1 × n2 / |…|`; rotating
/// `n1` about `e` by `theta_max` gives `n2`; `m1 = e × n1` and `m2 = n2 × e`
/// are the in-plane directions pointing out of each patch across the crease;
/// `d_i = m_i·point`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Crease {
    pub point: Vector3<f64>,
    pub e: Vector3<f64>,
    pub n1: Vector3<f64>,
    pub n2: Vector3<f64>,
    pub m1: Vector3<f64>,
    pub m2: Vector3<f64>,
    pub d1: f64,
    pub d2: f64,
    pub theta_max: f64,
}

/// One mesh edge on a crease: parameter range along `e` from `point`, and
/// the edge slot of its owner triangle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment {
    pub crease: u32,
    pub slot: usize,
    pub s0: f64,
    pub s1: f64,
}

/// A convex corner: the vertex, the owner triangle's two edge slots at it
/// and the range of its neighbours.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Corner {
    pub vertex: u32,
    pub slots: [usize; 2],
    pub neighbours: (usize, usize),
}

/// A triangle mesh prepared for ellipsoid contact. Triangles wind
/// counter-clockwise seen from the front (outward normal by the right-hand
/// rule); ellipsoids are kept on the front side.
#[derive(Debug, Clone)]
pub struct TriMeshSurface {
    pub(crate) vertices: Vec<Vector3<f64>>,
    pub(crate) triangles: Vec<[u32; 3]>,
    pub(crate) faces: Vec<Face>,
    pub(crate) patches: Vec<Patch>,
    pub(crate) creases: Vec<Crease>,
    pub(crate) segments: Vec<Segment>,
    pub(crate) corners: Vec<Corner>,
    pub(crate) neighbours: Vec<u32>,
    /// Patch pairs (lower first, sorted) meeting along a concave edge.
    pub(crate) valleys: Vec<(u32, u32)>,
    pub(crate) bvh: Bvh,
}

/// Largest angle between two triangles of one flat patch: cos 0.5°.
const COPLANAR_COS: f64 = 0.999_961_923_064_171;
/// Largest distance of a patch's vertex from its plane, as a fraction of the
/// mesh's bounding-box diagonal (float32 rounding is 6e-8 of a coordinate).
const FLAT_TOL: f64 = 1e-6;
/// Rounding slack of the inclusive geometric tests, same fraction.
const REL_TOL: f64 = 1e-12;

/// Checks that a mesh is usable: non-empty, finite coordinates, indices in
/// range, no degenerate triangle (repeated index or area below 1e-12 of its
/// longest edge squared).
pub(crate) fn validate(vertices: &[Point3<f64>], triangles: &[[u32; 3]]) -> Result<(), DataError> {
    if vertices.is_empty() || triangles.is_empty() {
        return Err(DataError::Empty);
    }
    if let Some(i) = vertices
        .iter()
        .position(|v| !v.coords.iter().all(|c| c.is_finite()))
    {
        return Err(DataError::NonFinite { vertex: i });
    }
    for (t, tri) in triangles.iter().enumerate() {
        if let Some(&index) = tri.iter().find(|&&i| i as usize >= vertices.len()) {
            let count = vertices.len();
            return Err(DataError::IndexOutOfRange {
                triangle: t,
                index,
                count,
            });
        }
        let [a, b, c] = tri.map(|i| vertices[i as usize]);
        let longest = (b - a)
            .norm_squared()
            .max((c - b).norm_squared())
            .max((a - c).norm_squared());
        let area = (b - a).cross(&(c - a)).norm();
        if !(area.is_finite() && longest.is_finite()) {
            return Err(DataError::TooLarge { triangle: t });
        }
        if area <= REL_TOL * longest {
            return Err(DataError::Degenerate { triangle: t });
        }
    }
    let mut seen: BTreeMap<[u32; 3], usize> = BTreeMap::new();
    for (t, tri) in triangles.iter().enumerate() {
        let mut key = *tri;
        key.sort_unstable();
        if let Some(&first) = seen.get(&key) {
            return Err(DataError::Duplicate { triangle: t, first });
        }
        seen.insert(key, t);
    }
    let mut directed: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let edge = (tri[k], tri[(k + 1) % 3]);
            // An edge used twice in one direction: a third triangle on it
            // (non-manifold) when the other direction is used too, else two
            // neighbours wound against each other.
            if let Some(&other) = directed.get(&edge) {
                let undirected = directed.contains_key(&(edge.1, edge.0));
                return Err(match undirected {
                    true => DataError::NonManifold {
                        triangle: t,
                        a: edge.0,
                        b: edge.1,
                    },
                    false => DataError::Winding { triangle: t, other },
                });
            }
            directed.insert(edge, t);
        }
    }
    Ok(())
}

impl TriMeshSurface {
    /// Builds the surface from vertices and counter-clockwise triangles.
    pub fn new(vertices: &[Point3<f64>], triangles: &[[u32; 3]]) -> Result<Self, DataError> {
        validate(vertices, triangles)?;
        let v: Vec<Vector3<f64>> = vertices.iter().map(|p| p.coords).collect();
        let (lo, hi) = v
            .iter()
            .fold((v[0], v[0]), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
        // Rounding slack for inclusive tests: 1e-12 × bounding-box diagonal.
        let slack = REL_TOL * (hi - lo).norm();
        let flat = FLAT_TOL * (hi - lo).norm();
        let cross: Vec<Vector3<f64>> = triangles
            .iter()
            .map(|t| {
                (v[t[1] as usize] - v[t[0] as usize]).cross(&(v[t[2] as usize] - v[t[0] as usize]))
            })
            .collect();
        let adjacency = adjacency(triangles);
        let (patch_of, patches) = flood_patches(&v, triangles, &cross, &adjacency, flat);
        let mut valleys = Vec::new();
        let mut creases = Vec::new();
        let mut crease_of = BTreeMap::new();
        let mut owned_segments = Vec::new();
        let mut faces: Vec<Face> = Vec::with_capacity(triangles.len());
        for (f, tri) in triangles.iter().enumerate() {
            let np = patches[patch_of[f] as usize].normal;
            let sides = std::array::from_fn(|k| {
                let (a, b) = (v[tri[k] as usize], v[tri[(k + 1) % 3] as usize]);
                let m = (b - a).cross(&np).normalize();
                let plain = Side {
                    m,
                    d: m.dot(&a),
                    slack,
                };
                let Some(g) = adjacency[f][k] else {
                    return plain;
                };
                let (p1, p2) = (patch_of[f].min(patch_of[g]), patch_of[f].max(patch_of[g]));
                if p1 == p2 {
                    return plain;
                }
                let (n1, n2) = (patches[p1 as usize].normal, patches[p2 as usize].normal);
                let e = n1.cross(&n2);
                let mine_is_1 = patch_of[f] == p1;
                let outward = if mine_is_1 {
                    e.cross(&n1)
                } else {
                    n2.cross(&e)
                };
                if e.norm() < 1e-9 || outward.dot(&m) <= 0.0 {
                    // Concave (or parallel): no crease; contacts with both
                    // patches near this edge are merged into one.
                    valleys.push((p1, p2));
                    return plain;
                }
                let c = *crease_of.entry((p1, p2)).or_insert_with(|| {
                    creases.push(make_crease(a, n1, n2));
                    creases.len() as u32 - 1
                });
                let cr = &creases[c as usize];
                if f < g {
                    let (s0, s1) = (cr.e.dot(&(a - cr.point)), cr.e.dot(&(b - cr.point)));
                    owned_segments.push((
                        f,
                        Segment {
                            crease: c,
                            slot: k,
                            s0: s0.min(s1) - slack,
                            s1: s0.max(s1) + slack,
                        },
                    ));
                }
                match mine_is_1 {
                    true => Side {
                        m: cr.m1,
                        d: cr.d1,
                        slack: 0.0,
                    },
                    false => Side {
                        m: cr.m2,
                        d: cr.d2,
                        slack: 0.0,
                    },
                }
            });
            faces.push(Face {
                patch: patch_of[f],
                sides,
                segments: 0..0,
                corners: 0..0,
            });
        }
        valleys.sort_unstable();
        valleys.dedup();
        let segments = group_by_owner(owned_segments, &mut faces, |f| &mut f.segments);
        let (owned_corners, neighbours) = find_corners(v.len(), triangles, &adjacency, &patch_of);
        let corners = group_by_owner(owned_corners, &mut faces, |f| &mut f.corners);
        let to_glam = |p: Vector3<f64>| Vector::new(p.x, p.y, p.z);
        let boxes: Vec<Aabb> = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| v[i as usize]);
                Aabb::new(to_glam(a.inf(&b).inf(&c)), to_glam(a.sup(&b).sup(&c)))
            })
            .collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        Ok(Self {
            vertices: v,
            triangles: triangles.to_vec(),
            faces,
            patches,
            creases,
            segments,
            corners,
            neighbours,
            valleys,
            bvh,
        })
    }

    /// Whether patches `p` and `q` meet along a concave edge.
    pub(crate) fn is_valley(&self, p: u32, q: u32) -> bool {
        self.valleys.binary_search(&(p.min(q), p.max(q))).is_ok()
    }

    /// Number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.faces.len()
    }

    /// Vertex positions in the mesh's own frame.
    pub fn vertices(&self) -> &[Vector3<f64>] {
        &self.vertices
    }

    /// Vertex indices of each triangle, counter-clockwise seen from the front.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }
}

/// For each triangle and edge slot k (vertex k → k+1), the neighbouring
/// triangle across that edge when exactly two triangles share it with
/// opposite windings (a manifold, consistently oriented edge).
fn adjacency(triangles: &[[u32; 3]]) -> Vec<[Option<usize>; 3]> {
    let mut edges: BTreeMap<(u32, u32), Vec<(usize, usize)>> = BTreeMap::new();
    for (f, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            edges
                .entry((t[k], t[(k + 1) % 3]))
                .or_default()
                .push((f, k));
        }
    }
    let mut adj = vec![[None; 3]; triangles.len()];
    for (&(a, b), users) in &edges {
        let reverse = edges.get(&(b, a));
        if let (&[(f, k)], Some(&[(g, _)])) = (users.as_slice(), reverse.map(Vec::as_slice)) {
            adj[f][k] = Some(g);
        }
    }
    adj
}

/// Groups triangles into flat patches by flood fill from the lowest
/// unassigned triangle; returns each triangle's patch and the patches.
fn flood_patches(
    v: &[Vector3<f64>],
    triangles: &[[u32; 3]],
    cross: &[Vector3<f64>],
    adjacency: &[[Option<usize>; 3]],
    flat: f64,
) -> (Vec<u32>, Vec<Patch>) {
    let mut patch_of = vec![u32::MAX; triangles.len()];
    let mut patches = Vec::new();
    let mut stack = Vec::new();
    for seed in 0..triangles.len() {
        if patch_of[seed] != u32::MAX {
            continue;
        }
        let id = patches.len() as u32;
        let (n0, p0) = (cross[seed].normalize(), v[triangles[seed][0] as usize]);
        let mut sum = Vector3::zeros();
        patch_of[seed] = id;
        stack.push(seed);
        while let Some(f) = stack.pop() {
            sum += cross[f];
            for g in adjacency[f].iter().flatten().copied() {
                let flat = cross[g].normalize().dot(&n0) >= COPLANAR_COS
                    && triangles[g]
                        .iter()
                        .all(|&i| n0.dot(&(v[i as usize] - p0)).abs() <= flat);
                if patch_of[g] == u32::MAX && flat {
                    patch_of[g] = id;
                    stack.push(g);
                }
            }
        }
        let normal = sum.normalize();
        let feature = encode_feature(FeatureKind::Face, seed as u32);
        patches.push(Patch {
            normal,
            offset: normal.dot(&p0),
            feature,
        });
    }
    (patch_of, patches)
}

fn make_crease(point: Vector3<f64>, n1: Vector3<f64>, n2: Vector3<f64>) -> Crease {
    let cross = n1.cross(&n2);
    let e = cross.normalize();
    let (m1, m2) = (e.cross(&n1), n2.cross(&e));
    let theta_max = cross.norm().atan2(n1.dot(&n2));
    Crease {
        point,
        e,
        n1,
        n2,
        m1,
        m2,
        d1: m1.dot(&point),
        d2: m2.dot(&point),
        theta_max,
    }
}

/// Interior vertices (every incident edge manifold) where three or more
/// patches meet, each with its owner (lowest incident triangle); also the
/// flat list of their neighbouring vertices.
fn find_corners(
    num_vertices: usize,
    triangles: &[[u32; 3]],
    adjacency: &[[Option<usize>; 3]],
    patch_of: &[u32],
) -> (Vec<(usize, Corner)>, Vec<u32>) {
    let mut incident: Vec<Vec<(usize, usize)>> = vec![Vec::new(); num_vertices];
    for (f, t) in triangles.iter().enumerate() {
        for (k, &i) in t.iter().enumerate() {
            incident[i as usize].push((f, k));
        }
    }
    let mut corners = Vec::new();
    let mut neighbours = Vec::new();
    for (vertex, around) in incident.iter().enumerate() {
        // Both edges of each incident triangle at this vertex: slots k and k+2.
        let interior = around
            .iter()
            .all(|&(f, k)| adjacency[f][k].is_some() && adjacency[f][(k + 2) % 3].is_some());
        let mut patches: Vec<u32> = around.iter().map(|&(f, _)| patch_of[f]).collect();
        patches.sort_unstable();
        patches.dedup();
        if around.is_empty() || !interior || patches.len() < 3 {
            continue;
        }
        let start = neighbours.len();
        let mut ring: Vec<u32> = around
            .iter()
            .flat_map(|&(f, _)| triangles[f])
            .filter(|&i| i as usize != vertex)
            .collect();
        ring.sort_unstable();
        ring.dedup();
        neighbours.extend(ring);
        let (owner, k) = around.iter().copied().min().unwrap_or_default();
        corners.push((
            owner,
            Corner {
                vertex: vertex as u32,
                slots: [k, (k + 2) % 3],
                neighbours: (start, neighbours.len()),
            },
        ));
    }
    (corners, neighbours)
}

/// Sorts `(owner, item)` by owner and records each face's range.
fn group_by_owner<T: Copy>(
    mut owned: Vec<(usize, T)>,
    faces: &mut [Face],
    range: impl Fn(&mut Face) -> &mut std::ops::Range<usize>,
) -> Vec<T> {
    owned.sort_by_key(|&(f, _)| f);
    for (i, &(f, _)) in owned.iter().enumerate() {
        let r = range(&mut faces[f]);
        if r.start == r.end {
            *r = i..i;
        }
        r.end = i + 1;
    }
    owned.into_iter().map(|(_, t)| t).collect()
}
