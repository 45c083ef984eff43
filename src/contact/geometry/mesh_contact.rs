//! Ellipsoid–triangle-mesh penetration.
//!
//! All work happens in the mesh's local frame. For each triangle whose box
//! meets the ellipsoid's box (parry BVH), with `x` the ellipsoid's deepest
//! point along −n of the triangle's patch:
//!
//! 1. **Face.** If `x` lies below the patch plane (0 < depth ≤ half-extent
//!    along n, i.e. the centre is in front) and inside the triangle, the
//!    contact is the patch plane's: depth, normal n, point = `x` projected.
//!    The value depends only on the patch, so several triangles of one flat
//!    patch finding it give the same contact, kept once (feature = patch).
//!    Edge tests include the edge with a rounding slack, except at convex
//!    creases, where face and crease use the very same number with opposite
//!    strict/inclusive sense, so each configuration belongs to exactly one.
//! 2. **Crease** (convex edge between two patches; edges at the mesh border
//!    and concave edges have none). When `x` lies beyond the crease for both
//!    patches, the normal sweeps the wedge between n1 and n2: the contact is
//!    the minimum over that arc of `depth(u) = h(u) − (c − p)·u` (the
//!    minimum translation that clears the wedge), found by Illinois
//!    regula falsi on its derivative; point on the crease line, accepted when
//!    on this mesh edge (feature = crease).
//! 3. **Corner** (interior vertex where ≥ 3 patches meet). When the vertex
//!    is inside the ellipsoid: depth = distance to the closest surface point,
//!    normal from that point to the vertex, accepted when every neighbouring
//!    vertex lies strictly behind the normal (the normal is in the corner's
//!    normal cone) and the centre is in front (feature = vertex).
//!
//! 4. **Valley** (patches meeting along a concave edge, e.g. a quad folded
//!    0.4° along its diagonal). Face contacts with two or more patches joined
//!    by concave edges are one penetration of one solid, so they become one
//!    contact: the minimum translation t with n_i·t ≥ depth_i for every
//!    patch i (the distance to the free wedge, found by trying each set of
//!    one to three active planes), normal t/|t|. Where only one plane binds
//!    this is that face's contact, so the merge is continuous; a ball on a
//!    near-flat fold is pushed as by one plane, not twice.
//!
//! Crease segments and corners are examined by their lowest-index triangle
//! only, and only when that triangle's plane is penetrated (necessary: its
//! normal bounds the minimum from above) and its deepest point `x` lies
//! beyond the crease (necessary) or beyond one of its edges at the corner
//! (necessary while the depth is below the ellipsoid's radius of curvature,
//! where the depth is geodesically convex in the normal; deeper pointed
//! ellipsoids may miss a corner contact).

use super::ellipsoid::SupportFrame;
use super::mesh::{encode_feature, Crease, FeatureKind, Segment, TriMeshSurface};
use super::{ContactPoint, Ellipsoid};
use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;

/// A contact in mesh-local coordinates.
#[derive(Debug, Clone, Copy)]
struct Local {
    depth: f64,
    normal: Vector3<f64>,
    point: Vector3<f64>,
    feature: u64,
}

/// Most face contacts of one ellipsoid with one mesh that are merged across
/// valleys (more are kept as they are).
const MAX_FACES: usize = 8;

/// Appends the contacts of ellipsoid `e` with mesh `m` placed by `pose`
/// (world ← mesh local) to `out`; at most one per feature. Allocates
/// nothing beyond `out`'s own growth.
pub fn ellipsoid_mesh(
    e: &Ellipsoid,
    m: &TriMeshSurface,
    pose: &Isometry3<f64>,
    out: &mut Vec<ContactPoint>,
) {
    let local = e.transformed(&pose.inverse());
    let frame = local.support_frame();
    let c = frame.centre;
    let half = frame.m.diagonal().map(f64::sqrt);
    let aabb = Aabb::new(
        Vector::new(c.x - half.x, c.y - half.y, c.z - half.z),
        Vector::new(c.x + half.x, c.y + half.y, c.z + half.z),
    );
    let start = out.len();
    let mut push = |l: Local| {
        if out[start..].iter().all(|o| o.feature != l.feature) {
            out.push(ContactPoint {
                depth: l.depth,
                normal: pose.rotation * l.normal,
                point: pose * Point3::from(l.point),
                feature: l.feature,
            });
        }
    };
    // Face contacts wait for the valley merge: (contact, patch).
    let mut faces = [(None::<Local>, 0u32); MAX_FACES];
    let mut n_faces = 0;
    for t in m.bvh.intersect_aabb(&aabb) {
        let face = &m.faces[t as usize];
        let patch = &m.patches[face.patch as usize];
        let plunge = frame.plunge(&patch.normal, patch.offset);
        if plunge.depth <= 0.0 {
            continue;
        }
        let beyond = face.beyond(&plunge.deepest);
        if plunge.is_contact() && face.inside(&beyond) {
            let l = Local {
                depth: plunge.depth,
                normal: patch.normal,
                point: plunge.surface_point(&patch.normal),
                feature: patch.feature,
            };
            let known = faces[..n_faces].iter().any(|f| f.1 == face.patch);
            if !known && n_faces < MAX_FACES {
                faces[n_faces] = (Some(l), face.patch);
                n_faces += 1;
            } else if !known {
                push(l);
            }
        }
        let segments = m.segments[face.segments.clone()].iter();
        for seg in segments.filter(|s| beyond[s.slot] > 0.0) {
            crease_contact(&frame, &m.creases[seg.crease as usize], seg).map(&mut push);
        }
        let corners = m.corners[face.corners.clone()].iter();
        for corner in corners.filter(|c| c.slots.iter().any(|&k| beyond[k] > 0.0)) {
            let (lo, hi) = corner.neighbours;
            let ring = m.neighbours[lo..hi].iter().map(|&w| m.vertices[w as usize]);
            corner_contact(&local, m.vertices[corner.vertex as usize], ring)
                .map(|(depth, normal)| Local {
                    depth,
                    normal,
                    point: m.vertices[corner.vertex as usize],
                    feature: encode_feature(FeatureKind::Vertex, corner.vertex),
                })
                .map(&mut push);
        }
    }
    merge_valleys(m, &frame, &mut faces[..n_faces]);
    faces[..n_faces].iter().filter_map(|f| f.0).for_each(push);
}

/// Replaces each group of face contacts joined by valleys with one contact
/// (see the module doc); the group's lowest feature id names it.
fn merge_valleys(m: &TriMeshSurface, frame: &SupportFrame, faces: &mut [(Option<Local>, u32)]) {
    let n = faces.len();
    if n < 2 || m.valleys.is_empty() {
        return;
    }
    // Group by valley connection (union by smallest index; n ≤ MAX_FACES).
    let mut group: [usize; MAX_FACES] = std::array::from_fn(|i| i);
    for i in 0..n {
        for j in i + 1..n {
            if m.is_valley(faces[i].1, faces[j].1) {
                let (gi, gj) = (group[i], group[j]);
                let (keep, drop) = (gi.min(gj), gi.max(gj));
                group[..n]
                    .iter_mut()
                    .filter(|g| **g == drop)
                    .for_each(|g| *g = keep);
            }
        }
    }
    for g in 0..n {
        let Some(first) = faces[g].0 else { continue };
        let mut members = [first; MAX_FACES];
        let mut count = 0;
        for l in (0..n).filter(|&i| group[i] == g).filter_map(|i| faces[i].0) {
            members[count] = l;
            count += 1;
        }
        if count < 2 {
            continue;
        }
        let members = &members[..count];
        let t = min_translation(members);
        let depth = t.norm();
        let normal = t / depth;
        let deepest = frame.plunge(&normal, 0.0).deepest;
        let feature = members.iter().map(|l| l.feature).min().unwrap_or(0);
        for i in (0..n).filter(|&i| group[i] == g) {
            faces[i].0 = (i == g).then_some(Local {
                depth,
                normal,
                point: deepest + normal * depth,
                feature,
            });
        }
    }
}

/// The shortest t with n_i·t ≥ d_i for every contact i (its normal n_i and
/// depth d_i): the KKT point of the active set, tried for every set of one
/// to three planes, that satisfies all constraints with multipliers ≥ 0.
fn min_translation(planes: &[Local]) -> Vector3<f64> {
    let k = planes.len();
    let mut best: Option<Vector3<f64>> = None;
    let feasible = |t: &Vector3<f64>| {
        planes
            .iter()
            .all(|p| p.normal.dot(t) >= p.depth * (1.0 - 1e-9) - 1e-15)
    };
    let mut consider = |t: Vector3<f64>| {
        if feasible(&t) && best.is_none_or(|b| t.norm_squared() < b.norm_squared()) {
            best = Some(t);
        }
    };
    for i in 0..k {
        consider(planes[i].normal * planes[i].depth);
        for j in i + 1..k {
            let (a, b) = (&planes[i], &planes[j]);
            let c = a.normal.dot(&b.normal);
            let det = 1.0 - c * c;
            if det > 1e-12 {
                let la = (a.depth - c * b.depth) / det;
                let lb = (b.depth - c * a.depth) / det;
                if la >= 0.0 && lb >= 0.0 {
                    consider(a.normal * la + b.normal * lb);
                }
            }
            for l in j + 1..k {
                let p = [a, b, &planes[l]];
                let g = nalgebra::Matrix3::from_fn(|r, s| p[r].normal.dot(&p[s].normal));
                let d = Vector3::new(p[0].depth, p[1].depth, p[2].depth);
                if let Some(lambda) = g.try_inverse().map(|gi| gi * d) {
                    if lambda.iter().all(|x| *x >= 0.0) {
                        consider(
                            p[0].normal * lambda.x
                                + p[1].normal * lambda.y
                                + p[2].normal * lambda.z,
                        );
                    }
                }
            }
        }
    }
    // The deepest single plane always bounds the answer from below; with no
    // feasible KKT point (nearly parallel planes) take the largest depth.
    best.unwrap_or_else(|| {
        let p = planes
            .iter()
            .max_by(|a, b| a.depth.total_cmp(&b.depth))
            .expect("two or more planes");
        p.normal * p.depth
    })
}

/// Contact with one mesh edge of a convex crease (see the module doc).
fn crease_contact(frame: &SupportFrame, cr: &Crease, seg: &Segment) -> Option<Local> {
    // How far the deepest point along −n_i lies beyond the crease, out of patch i;
    // the same expression as the face's edge test.
    let beyond =
        |n: &Vector3<f64>, m: &Vector3<f64>, d: f64| m.dot(&frame.plunge(n, 0.0).deepest) - d;
    let (b1, b2) = (beyond(&cr.n1, &cr.m1, cr.d1), beyond(&cr.n2, &cr.m2, cr.d2));
    if b1 <= 0.0 || b2 <= 0.0 {
        return None;
    }
    let dir = |theta: f64| cr.n1 * theta.cos() + cr.m1 * theta.sin();
    // d depth(u(θ))/dθ = (p − x(θ))·(e × u(θ)): −b1 at 0, +b2 at θ_max.
    let slope = |theta: f64| {
        let u = dir(theta);
        (cr.point - frame.plunge(&u, 0.0).deepest).dot(&cr.e.cross(&u))
    };
    let (mut lo, mut g_lo, mut hi, mut g_hi) = (0.0, -b1, cr.theta_max, b2);
    let mut theta = 0.0;
    let mut last_side = 0;
    for _ in 0..100 {
        theta = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        let g = slope(theta);
        if g == 0.0 || hi - lo <= 1e-15 {
            break;
        }
        if g < 0.0 {
            (lo, g_lo) = (theta, g);
            if last_side < 0 {
                g_hi *= 0.5;
            }
            last_side = -1;
        } else {
            (hi, g_hi) = (theta, g);
            if last_side > 0 {
                g_lo *= 0.5;
            }
            last_side = 1;
        }
    }
    let u = dir(theta);
    let plunge = frame.plunge(&u, u.dot(&cr.point));
    let point = plunge.surface_point(&u);
    let s = cr.e.dot(&(point - cr.point));
    (plunge.is_contact() && s >= seg.s0 && s <= seg.s1).then(|| Local {
        depth: plunge.depth,
        normal: u,
        point,
        feature: encode_feature(FeatureKind::Edge, seg.crease),
    })
}

/// Depth and normal of a corner contact at vertex `v` (see the module doc).
fn corner_contact(
    e: &Ellipsoid,
    v: Vector3<f64>,
    mut ring: impl Iterator<Item = Vector3<f64>>,
) -> Option<(f64, Vector3<f64>)> {
    let p = Point3::from(v);
    let level = e
        .pose
        .inverse_transform_point(&p)
        .coords
        .component_div(&e.semi_axes);
    if level.norm_squared() >= 1.0 {
        return None;
    }
    let gap = p - e.closest_surface_point(&p);
    let depth = gap.norm();
    let normal = gap / depth;
    let in_front = (e.centre() - p).dot(&normal) >= 0.0;
    (depth > 0.0 && in_front && ring.all(|w| (w - v).dot(&normal) < 0.0)).then_some((depth, normal))
}
