//! The shield's lower edge as a geometry to sweep: its height and
//! half-width at the rear ends (where it meets the floor sill), the two
//! estimates the rollover outcome hinges on. The edge is a chain of slender
//! ellipsoids (`lower_edge.toml`); each is read as the segment between the
//! ends of its long axis, the segment ends are moved by one map
//! (x, y, z) → (x, s·y, z + Δz) — wider by s, lower or higher by Δz, the
//! shape kept — and the ellipsoids rebuilt along the moved segments with
//! their tube radius unchanged.

use super::body_contact::{BodyContactData, Group, Surface};
use super::error::VehicleError;
use nalgebra::{UnitQuaternion, Vector3};

/// The edge's rear ends at static ride, frame V.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeGeometry {
    /// Height of the lowest segment end (the rear ends' centreline), m.
    pub height_m: f64,
    /// Largest |y| of a segment end (the rear ends' centreline), m.
    pub half_width_m: f64,
}

/// The ends of a surface's long (local x) axis.
fn ends(s: &Surface) -> [Vector3<f64>; 2] {
    let a = s.rotation * Vector3::x() * s.semi_axes.x;
    [s.center - a, s.center + a]
}

fn shield(data: &BodyContactData) -> impl Iterator<Item = &Surface> {
    data.surfaces.iter().filter(|s| s.group == Group::Shield)
}

/// The edge geometry of `data` (None: it has no shield surfaces).
pub fn edge_geometry(data: &BodyContactData) -> Option<EdgeGeometry> {
    let points: Vec<Vector3<f64>> = shield(data).flat_map(ends).collect();
    (!points.is_empty()).then(|| EdgeGeometry {
        height_m: points.iter().map(|p| p.z).fold(f64::INFINITY, f64::min),
        half_width_m: points.iter().map(|p| p.y.abs()).fold(0.0, f64::max),
    })
}

/// The meaningful heights (the edge's tube clear of the road at rest, up
/// to the top of the floor sill it is joined to) and half-widths (above 0,
/// up to the body's widest contact surface), m.
pub fn edge_limits(data: &BodyContactData) -> ((f64, f64), (f64, f64)) {
    let tube = shield(data).map(|s| s.semi_axes.z).fold(0.0, f64::max);
    let others = || data.surfaces.iter().filter(|s| s.group != Group::Shield);
    let sill_top = others()
        .filter(|s| s.group == Group::Sill)
        .map(|s| s.center.z + s.semi_axes.z)
        .fold(f64::NEG_INFINITY, f64::max);
    let body = others()
        .map(|s| s.center.y.abs() + s.semi_axes.y)
        .fold(0.0, f64::max);
    ((tube, sill_top), (0.0, body))
}

/// `data` with its shield edge moved to `to` (each a one-line error when
/// outside [`edge_limits`], naming `shield-height` or `shield-half-width`).
pub fn with_edge(
    data: &BodyContactData,
    to: EdgeGeometry,
) -> Result<BodyContactData, VehicleError> {
    let from = edge_geometry(data).ok_or_else(|| {
        VehicleError::request(
            "shield-height",
            to.height_m,
            format!("{} has no shield surfaces", data.path.display()),
        )
    })?;
    let ((z0, z1), (_, w1)) = edge_limits(data);
    let h = to.height_m;
    if !(h.is_finite() && h > z0 && h <= z1) {
        return Err(VehicleError::request(
            "shield-height",
            h,
            format!(
                "the edge's rear ends must lie above {z0} m (its tube then clears the road at rest) and at most at the floor sill's top, {z1:.3} m"
            ),
        ));
    }
    let w = to.half_width_m;
    if !(w.is_finite() && w > 0.0 && w <= w1) {
        return Err(VehicleError::request(
            "shield-half-width",
            w,
            format!("must be above 0 and at most the body's half-width, {w1:.3} m"),
        ));
    }
    let (s, dz) = (w / from.half_width_m, h - from.height_m);
    let moved = |p: Vector3<f64>| Vector3::new(p.x, s * p.y, p.z + dz);
    let mut out = data.clone();
    for surface in out.surfaces.iter_mut().filter(|x| x.group == Group::Shield) {
        let [a, b] = ends(surface).map(moved);
        let d = b - a;
        let yaw = d.y.atan2(d.x);
        let pitch = -d.z.atan2(d.x.hypot(d.y));
        surface.center = (a + b) / 2.0;
        surface.semi_axes.x = d.norm() / 2.0;
        surface.rotation = UnitQuaternion::from_euler_angles(0.0, pitch, yaw);
    }
    Ok(out)
}
