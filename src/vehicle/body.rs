//! Equations of motion of the vehicle: one rigid body (13 states: CG
//! position, orientation quaternion, CG velocity in world axes, angular
//! velocity in body axes) on three unilateral corner spring–dampers, with
//! the tyre forces applied at the road contacts (the road's height under
//! each, src/vehicle/road.rs), a lateral impact, and the body–road contacts
//! that take over once a wheel has lifted (src/vehicle/body_contact.rs).

use super::body_contact::{BodyContacts, BodyLoads};
use super::controller::{arm_length, rear_torques};
use super::data::Vehicle;
use super::impact::SideImpact;
use super::road::{Road, KERB_FACE_DAMPING_N_S_M, KERB_FACE_STIFFNESS_N_M};
use super::tyre::{combined_lateral, rolling_resistance};
use crate::contact::characteristic::History;
use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3};

/// The state: X, Y, Z (m); quaternion w, i, j, k; world velocity (m/s);
/// body angular velocity p, q, r (rad/s).
pub type State = SVector<f64, 13>;

/// External loading of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loading {
    /// Gravity in world axes at t = 0, m/s² (a tilt table rotates it).
    pub gravity: Vector3<f64>,
    /// Rate of change of the gravity vector, m/s³ (quasi-static ramps).
    pub gravity_rate: Vector3<f64>,
    /// Brake force on every wheel as a fraction of its load (ideal,
    /// load-proportional braking; smoothed like rolling resistance).
    pub brake: f64,
    /// A lateral impact pulse on the body (src/vehicle/impact.rs).
    pub impact: Option<SideImpact>,
    /// The road under the tyres (src/vehicle/road.rs).
    pub road: Road,
}

impl Loading {
    /// Level road, gravity `g` downwards, no brakes.
    pub fn level(g: f64) -> Self {
        Loading {
            gravity: Vector3::new(0.0, 0.0, -g),
            gravity_rate: Vector3::zeros(),
            brake: 0.0,
            impact: None,
            road: Road::Level,
        }
    }
}

/// One corner's forces and slip at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelForces {
    /// Spring plus damper force before the unilateral clamp, N (lift at ≤ 0).
    pub unclamped_n: f64,
    pub normal_n: f64,
    /// Lateral and longitudinal force in the tyre's road-plane axes, N.
    pub lateral_n: f64,
    pub longitudinal_n: f64,
    pub slip_rad: f64,
    /// Corner compression, m (negative: the wheel is off the road by that much).
    pub compression_m: f64,
}

/// Time derivative of the state and the quantities computed on the way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    pub dy: State,
    pub wheels: [WheelForces; 3],
    /// CG acceleration in world axes, m/s².
    pub acceleration: Vector3<f64>,
    /// Rear torques (left, right), N·m.
    pub torques: [f64; 2],
    /// Forces of the body–road contacts.
    pub body: BodyLoads,
    /// Power of the wheel forces (normal and tangential) on the body, W.
    pub wheel_power_w: f64,
}

/// The vehicle under a loading, with the speed controller on (`target_speed`) or off.
#[derive(Debug, Clone)]
pub struct Plant<'a> {
    pub vehicle: &'a Vehicle,
    pub loading: Loading,
    pub target_speed: Option<f64>,
    /// Body–road contacts (None: wheels only).
    pub body: Option<&'a BodyContacts>,
}

/// The orientation of a state.
pub fn orientation(y: &State) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(y[3], y[4], y[5], y[6]))
}

/// Forward speed of the CG along the body x axis, m/s.
pub fn forward_speed(y: &State) -> f64 {
    let v = Vector3::new(y[7], y[8], y[9]);
    (orientation(y).inverse() * v).x
}

/// Lateral acceleration in the road plane, perpendicular to the heading, m/s²
/// (positive to the left).
pub fn horizontal_lateral(y: &State, acceleration: &Vector3<f64>) -> f64 {
    let heading = orientation(y) * Vector3::x();
    let h = Vector3::new(heading.x, heading.y, 0.0).normalize();
    acceleration.dot(&Vector3::new(-h.y, h.x, 0.0))
}

impl Plant<'_> {
    /// Static equilibrium at forward speed `speed`: level, CG at height h,
    /// every corner compressed by its static load over its rate.
    pub fn initial_state(&self, speed: f64) -> State {
        let mut y = State::zeros();
        y[2] = self.vehicle.cg_height_m;
        y[3] = 1.0;
        y[7] = speed;
        y
    }

    /// Gravity at time `t`, m/s².
    pub fn gravity(&self, t: f64) -> Vector3<f64> {
        self.loading.gravity + self.loading.gravity_rate * t
    }

    /// Unclamped force and compression of corner `i` (N, m).
    pub fn corner(&self, y: &State, i: usize) -> (f64, f64) {
        self.corners(y)[i]
    }

    /// Unclamped force and compression of every corner (N, m).
    pub fn corners(&self, y: &State) -> [(f64, f64); 3] {
        let rot = orientation(y).to_rotation_matrix();
        let omega = Vector3::new(y[10], y[11], y[12]);
        let x = Vector3::new(y[0], y[1], y[2]);
        self.vehicle.corners.each_ref().map(|c| {
            let p = x + rot * c.position;
            let vz = y[9] + (rot * omega.cross(&c.position)).z;
            let compression = c.static_load_n / c.rate_n_m - (p.z - self.loading.road.under(&p).z);
            (c.rate_n_m * compression - c.damping_n_s_m * vz, compression)
        })
    }

    /// The derivative of `y` at time `t` with front-wheel steer `steer` (rad),
    /// every body contact fresh.
    pub fn rates(&self, t: f64, y: &State, steer: f64) -> Rates {
        self.rates_after(t, y, steer, &[])
    }

    /// [`Self::rates`] with the body contacts' `history` (one per contact).
    pub fn rates_after(&self, t: f64, y: &State, steer: f64, history: &[History]) -> Rates {
        let v = self.vehicle;
        let rot = orientation(y).to_rotation_matrix();
        let x = Vector3::new(y[0], y[1], y[2]);
        let vel = Vector3::new(y[7], y[8], y[9]);
        let omega = Vector3::new(y[10], y[11], y[12]);
        let torques = match self.target_speed {
            Some(target) => rear_torques(
                v.controller_gain,
                target,
                (rot.transpose() * vel).x,
                omega.z,
                arm_length(v.controller_arm, v.cg_to_rear_m, v.track_m),
            ),
            None => [0.0, 0.0],
        };
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut wheels = [WheelForces::default(); 3];
        let mut wheel_power_w = 0.0;
        for (i, c) in v.corners.iter().enumerate() {
            let r = rot * c.position;
            let point_velocity = vel + rot * omega.cross(&c.position);
            let ground = self.loading.road.under(&(x + r));
            if let Some((n, depth)) = ground.face {
                // The kerb's face pushes the point back, horizontally, at the point.
                let push = KERB_FACE_STIFFNESS_N_M * depth
                    + KERB_FACE_DAMPING_N_S_M * n.dot(&point_velocity);
                let f = -n * push.max(0.0);
                force += f;
                moment += r.cross(&f);
                wheel_power_w += f.dot(&point_velocity);
            }
            let road_z = ground.z;
            let compression = c.static_load_n / c.rate_n_m - (x.z + r.z - road_z);
            let unclamped = c.rate_n_m * compression - c.damping_n_s_m * point_velocity.z;
            let normal = unclamped.max(0.0);
            let w = &mut wheels[i];
            w.unclamped_n = unclamped;
            w.normal_n = normal;
            w.compression_m = compression;
            if normal == 0.0 {
                continue;
            }
            let heading = if i == 0 {
                rot * Vector3::new(steer.cos(), steer.sin(), 0.0)
            } else {
                rot * Vector3::x()
            };
            let xt = Vector3::new(heading.x, heading.y, 0.0).normalize();
            let yt = Vector3::new(-xt.y, xt.x, 0.0);
            let vx = point_velocity.dot(&xt);
            let vy = point_velocity.dot(&yt);
            let slip = (-vy).atan2(vx.abs().max(v.low_speed_m_s));
            let drive = if i == 0 {
                0.0
            } else {
                let limit = v.mu_x * normal;
                (torques[i - 1] / v.rolling_radius_m).clamp(-limit, limit)
            };
            let fy0 = v.tyre.lateral_force(slip, normal, c.cornering_scale);
            let lateral = combined_lateral(fy0, drive, v.mu_x, normal);
            let resisting = rolling_resistance(
                v.rolling_resistance + self.loading.brake,
                normal,
                vx,
                v.smoothing_m_s,
            );
            let longitudinal = drive + resisting;
            w.lateral_n = lateral;
            w.longitudinal_n = longitudinal;
            w.slip_rad = slip;
            let f = Vector3::new(0.0, 0.0, normal) + xt * longitudinal + yt * lateral;
            let lever = Vector3::new(r.x, r.y, road_z - x.z);
            force += f;
            moment += lever.cross(&f);
            // At the road point where the moment takes the force.
            wheel_power_w += f.dot(&(vel + (rot * omega).cross(&lever)));
        }
        let body = match self.body {
            Some(b) => b.loads(x.z, rot.matrix(), &vel, &(rot * omega), history),
            None => BodyLoads::default(),
        };
        force += body.force;
        moment += body.moment;
        if let Some(p) = &self.loading.impact {
            // Horizontal, perpendicular to the heading, at the body point
            // `height_m` above the road under the CG at static ride.
            let heading = rot * Vector3::x();
            let h = Vector3::new(heading.x, heading.y, 0.0).normalize();
            let f = Vector3::new(-h.y, h.x, 0.0) * p.force_n(t, v.mass_kg);
            force += f;
            moment += (rot * Vector3::new(0.0, 0.0, p.height_m - v.cg_height_m)).cross(&f);
        }
        let acceleration = force / v.mass_kg + self.gravity(t);
        let inertia = v.inertia;
        let body_moment = rot.transpose() * moment;
        let gyro = omega.cross(&inertia.component_mul(&omega));
        let alpha = (body_moment - gyro).component_div(&inertia);
        let q = Quaternion::new(y[3], y[4], y[5], y[6]);
        let qdot = q * Quaternion::from_imag(omega) * 0.5;
        let mut dy = State::zeros();
        dy.fixed_rows_mut::<3>(0).copy_from(&vel);
        dy[3] = qdot.w;
        dy[4] = qdot.i;
        dy[5] = qdot.j;
        dy[6] = qdot.k;
        dy.fixed_rows_mut::<3>(7).copy_from(&acceleration);
        dy.fixed_rows_mut::<3>(10).copy_from(&alpha);
        Rates {
            dy,
            wheels,
            acceleration,
            torques,
            body,
            wheel_power_w,
        }
    }

    /// Total mechanical energy at time `t` (kinetic, gravitational against
    /// the current gravity vector, and spring energy of compressed corners), J.
    pub fn energy(&self, t: f64, y: &State) -> f64 {
        let v = self.vehicle;
        let vel = Vector3::new(y[7], y[8], y[9]);
        let omega = Vector3::new(y[10], y[11], y[12]);
        let kinetic = 0.5 * v.mass_kg * vel.norm_squared()
            + 0.5 * omega.dot(&v.inertia.component_mul(&omega));
        let potential = -v.mass_kg * self.gravity(t).dot(&Vector3::new(y[0], y[1], y[2]));
        let springs: f64 = (0..3)
            .map(|i| {
                let d = self.corner(y, i).1.max(0.0);
                0.5 * v.corners[i].rate_n_m * d * d
            })
            .sum();
        kinetic + potential + springs
    }
}
