//! The inertial loads of a rotating cab frame on each body of the tree.
//!
//! The run integrates the motion relative to the cab. The uniform part of
//! the frame's field (the origin's acceleration and gravity in cab axes)
//! enters as the base acceleration, as a crash pulse does; what depends on
//! where a body is and how it moves is added here as an external load on
//! each body, exactly (the Newton–Euler equations of a rigid body in a
//! frame turning at Ω with Ω̇):
//!
//! F = −m·(Ω̇×c + Ω×(Ω×c) + 2Ω×u)
//! M_c = −(I·Ω̇ + I·(Ω×ω) + Ω×(I·Ω) + Ω×(I·ω) + ω×(I·Ω))
//!
//! with c and u the centre of gravity's position and velocity relative to
//! the cab, ω the body's angular velocity relative to the cab and I its
//! inertia about c in cab axes. M_c is I·α + ω_abs×I·ω_abs written with
//! ω_abs = Ω + ω and α = Ω̇ + ω̇ + Ω×ω, less the relative equation's own
//! I·ω̇ + ω×I·ω.

use super::cab::CabSample;
use crate::dynamics::spatial::{join, point_velocity, top};
use crate::dynamics::{Data, Model};
use nalgebra::Point3;

/// Adds the rotating frame's loads to `data.f_ext` (from the kinematics in
/// `data`) and returns their power on the relative motion, W.
pub fn apply(model: &Model, data: &mut Data, cab: &CabSample) -> f64 {
    let (w, wd) = (cab.omega, cab.omega_dot);
    let mut power = 0.0;
    for (i, body) in model.bodies.iter().enumerate() {
        let pose = &data.pose[i];
        let c = (pose * Point3::from(body.cg)).coords;
        let r = pose.rotation.to_rotation_matrix();
        let ic = r.matrix() * body.inertia * r.matrix().transpose();
        let v = &data.vel[i];
        let (omega, u) = (top(v), point_velocity(v, &c));
        let f = -body.mass * cab.transport(&c, &u);
        let iw = ic * w;
        let iomega = ic * omega;
        let m =
            -(ic * wd + ic * w.cross(&omega) + w.cross(&iw) + w.cross(&iomega) + omega.cross(&iw));
        data.f_ext[i] += join(&(m + c.cross(&f)), &f);
        power += f.dot(&u) + m.dot(&omega);
    }
    power
}
