//! Prescribed motion: kinematic bodies on a velocity profile (the vehicle in
//! pedestrian cases), the crash pulse of vehicle-frame cases and a recorded
//! 6-DOF vehicle motion driving the cab (`cab`, `frame`).

pub mod cab;
pub mod frame;

use cab::CabMotion;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::sync::Arc;

/// Velocity of a kinematic body over time.
#[derive(Debug, Clone, PartialEq)]
pub enum VelocityProfile {
    /// v(t) = v0 − a·t·v̂0 until the body stops.
    Braking { v0: Vector3<f64>, deceleration: f64 },
    /// Table rows [t, vx, vy, vz], linear in between, held beyond the ends.
    Table(Vec<[f64; 4]>),
}

/// A rigid body moving on a prescribed path; its rotation is constant.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicBody {
    pub name: String,
    pub start: Isometry3<f64>,
    pub profile: VelocityProfile,
}

impl KinematicBody {
    /// Velocity at time t, m/s.
    pub fn velocity(&self, t: f64) -> Vector3<f64> {
        match &self.profile {
            VelocityProfile::Braking { v0, deceleration } => {
                let speed = v0.norm();
                if speed == 0.0 {
                    return Vector3::zeros();
                }
                v0 * ((speed - deceleration * t).max(0.0) / speed)
            }
            VelocityProfile::Table(rows) => {
                let v = interpolate(rows, t);
                Vector3::new(v[0], v[1], v[2])
            }
        }
    }

    /// Acceleration at time t, m/s²: the derivative of the profile (the
    /// braking deceleration until the body stops; a table's slope, zero
    /// beyond its ends).
    pub fn acceleration(&self, t: f64) -> Vector3<f64> {
        match &self.profile {
            VelocityProfile::Braking { v0, deceleration } => {
                let speed = v0.norm();
                if speed == 0.0 || *deceleration * t >= speed {
                    return Vector3::zeros();
                }
                v0 * (-deceleration / speed)
            }
            VelocityProfile::Table(rows) => {
                let i = rows.partition_point(|r| r[0] <= t);
                if i == 0 || i == rows.len() {
                    return Vector3::zeros();
                }
                let (a, b) = (rows[i - 1], rows[i]);
                Vector3::new(b[1] - a[1], b[2] - a[2], b[3] - a[3]) / (b[0] - a[0])
            }
        }
    }

    /// Displacement from the start at time t, m (exact integral of the profile).
    pub fn displacement(&self, t: f64) -> Vector3<f64> {
        match &self.profile {
            VelocityProfile::Braking { v0, deceleration } => {
                let speed = v0.norm();
                if speed == 0.0 {
                    return Vector3::zeros();
                }
                let ts = if *deceleration > 0.0 {
                    (speed / deceleration).min(t)
                } else {
                    t
                };
                v0 * ((speed * ts - 0.5 * deceleration * ts * ts) / speed)
            }
            VelocityProfile::Table(rows) => {
                let mut d = Vector3::zeros();
                let mut t_prev = 0.0;
                let mut v_prev = self.velocity(0.0);
                // Exact for a piecewise-linear table: trapezoids between breakpoints.
                for r in rows.iter().filter(|r| r[0] > 0.0 && r[0] < t) {
                    let v = Vector3::new(r[1], r[2], r[3]);
                    d += 0.5 * (v + v_prev) * (r[0] - t_prev);
                    (t_prev, v_prev) = (r[0], v);
                }
                d + 0.5 * (self.velocity(t) + v_prev) * (t - t_prev)
            }
        }
    }

    /// World pose at time t.
    pub fn pose(&self, t: f64) -> Isometry3<f64> {
        Translation3::from(self.displacement(t)) * self.start
    }
}

/// Vehicle acceleration a(t) in a vehicle-frame case.
#[derive(Debug, Clone, PartialEq)]
pub enum Pulse {
    /// a = (π Δv / 2T) sin(π t / T).
    HalfSine {
        delta_v: Vector3<f64>,
        duration: f64,
    },
    /// a = (Δv / T)(1 − cos(2π t / T)).
    Haversine {
        delta_v: Vector3<f64>,
        duration: f64,
    },
    /// Rows [t, ax, ay, az], zero outside.
    Table(Vec<[f64; 4]>),
    /// A recorded vehicle motion: the uniform part of the cab's field (the
    /// rotation's own loads are [`frame::apply`]).
    Cab(Arc<CabMotion>),
}

impl Pulse {
    /// Vehicle acceleration at t, m/s².
    pub fn acceleration(&self, t: f64) -> Vector3<f64> {
        use std::f64::consts::PI;
        match self {
            Pulse::HalfSine { delta_v, duration } if (0.0..=*duration).contains(&t) => {
                delta_v * (PI / (2.0 * duration) * (PI * t / duration).sin())
            }
            Pulse::Haversine { delta_v, duration } if (0.0..=*duration).contains(&t) => {
                delta_v * ((1.0 - (2.0 * PI * t / duration).cos()) / duration)
            }
            Pulse::Table(rows) if t >= rows[0][0] && t <= rows[rows.len() - 1][0] => {
                let a = interpolate(rows, t);
                Vector3::new(a[0], a[1], a[2])
            }
            Pulse::Cab(c) => c.pulse(&c.at(t)),
            _ => Vector3::zeros(),
        }
    }

    /// The acceleration while the vehicle is held still at its t = 0 pose
    /// (the settling phase): zero, except the change of gravity of a cab
    /// that starts tilted.
    pub fn held(&self) -> Vector3<f64> {
        match self {
            Pulse::Cab(c) => {
                let s = c.at(0.0);
                c.gravity - s.gravity(&c.gravity)
            }
            _ => Vector3::zeros(),
        }
    }
}

impl Pulse {
    /// Velocity change of the vehicle from t = 0 to t, m/s: the exact
    /// integral of [`Pulse::acceleration`].
    pub fn velocity_change(&self, t: f64) -> Vector3<f64> {
        use std::f64::consts::PI;
        match self {
            Pulse::HalfSine { delta_v, duration } => {
                let s = t.clamp(0.0, *duration) / duration;
                delta_v * (0.5 * (1.0 - (PI * s).cos()))
            }
            Pulse::Haversine { delta_v, duration } => {
                let s = t.clamp(0.0, *duration) / duration;
                delta_v * (s - (2.0 * PI * s).sin() / (2.0 * PI))
            }
            Pulse::Table(rows) => {
                let end = t.min(rows[rows.len() - 1][0]);
                let mut dv = Vector3::zeros();
                let mut prev = rows[0];
                let at = |r: [f64; 4]| Vector3::new(r[1], r[2], r[3]);
                for &r in rows.iter().skip(1) {
                    if prev[0] >= end {
                        break;
                    }
                    let upto = r[0].min(end);
                    let a_upto =
                        at(prev) + (at(r) - at(prev)) * ((upto - prev[0]) / (r[0] - prev[0]));
                    dv += 0.5 * (at(prev) + a_upto) * (upto - prev[0]);
                    prev = r;
                }
                dv
            }
            // The change of the body-axis velocity components (for a
            // translation, the velocity change).
            Pulse::Cab(c) => c.at(t).velocity - c.at(0.0).velocity,
        }
    }
}

/// Linear interpolation in rows [t, x, y, z], held constant beyond the ends.
fn interpolate(rows: &[[f64; 4]], t: f64) -> [f64; 3] {
    let i = rows.partition_point(|r| r[0] <= t);
    if i == 0 {
        return [rows[0][1], rows[0][2], rows[0][3]];
    }
    if i == rows.len() {
        let r = rows[i - 1];
        return [r[1], r[2], r[3]];
    }
    let (a, b) = (rows[i - 1], rows[i]);
    let s = (t - a[0]) / (b[0] - a[0]);
    [0, 1, 2].map(|k| a[k + 1] + s * (b[k + 1] - a[k + 1]))
}

/// Rotation from roll, pitch, yaw (rad): R = Rz(yaw)·Ry(pitch)·Rx(roll).
pub fn rotation(rpy: &[f64; 3]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn braking_stops_and_integrates_exactly() {
        let k = KinematicBody {
            name: "v".into(),
            start: Isometry3::identity(),
            profile: VelocityProfile::Braking {
                v0: Vector3::new(10.0, 0.0, 0.0),
                deceleration: 2.0,
            },
        };
        assert_eq!(k.velocity(1.0).x, 8.0);
        assert_eq!(k.velocity(6.0).x, 0.0);
        assert!((k.displacement(1.0).x - 9.0).abs() < 1e-12);
        assert!((k.displacement(9.0).x - 25.0).abs() < 1e-12);
    }

    /// ∫ a dt over the pulse equals Δv (trapezoid sum, 1e5 steps).
    #[test]
    fn pulses_deliver_delta_v() {
        let dv = Vector3::new(-8.0, 0.0, 0.0);
        for p in [
            Pulse::HalfSine {
                delta_v: dv,
                duration: 0.1,
            },
            Pulse::Haversine {
                delta_v: dv,
                duration: 0.1,
            },
        ] {
            let n = 100_000;
            let h = 0.1 / n as f64;
            let s: f64 = (0..n)
                .map(|i| {
                    0.5 * h
                        * (p.acceleration(i as f64 * h).x + p.acceleration((i + 1) as f64 * h).x)
                })
                .sum();
            assert!((s - dv.x).abs() < 1e-6, "{s}");
            assert!((p.velocity_change(0.1).x - dv.x).abs() < 1e-12);
            assert!((p.velocity_change(0.5).x - dv.x).abs() < 1e-12);
            assert_eq!(p.velocity_change(0.0).x, 0.0);
        }
    }

    /// The velocity change of a table pulse and the acceleration of a table
    /// profile against the hand-computed trapezoid and slopes.
    #[test]
    fn tables_integrate_and_differentiate_exactly() {
        let p = Pulse::Table(vec![
            [0.0, 0.0, 0.0, 0.0],
            [0.01, -100.0, 0.0, 0.0],
            [0.03, 0.0, 0.0, 0.0],
        ]);
        // ½·0.01·(−100) + ½·0.01·(−100 − 50) at t = 0.02.
        assert!((p.velocity_change(0.02).x - (-0.5 - 0.75)).abs() < 1e-12);
        assert!((p.velocity_change(1.0).x - (-0.5 - 1.0)).abs() < 1e-12);
        let k = KinematicBody {
            name: "v".into(),
            start: Isometry3::identity(),
            profile: VelocityProfile::Table(vec![[0.0, 10.0, 0.0, 0.0], [2.0, 6.0, 0.0, 0.0]]),
        };
        assert_eq!(k.acceleration(1.0).x, -2.0);
        assert_eq!(k.acceleration(3.0).x, 0.0);
        let b = KinematicBody {
            profile: VelocityProfile::Braking {
                v0: Vector3::new(10.0, 0.0, 0.0),
                deceleration: 2.0,
            },
            ..k
        };
        assert_eq!(b.acceleration(1.0).x, -2.0);
        assert_eq!(b.acceleration(5.0).x, 0.0);
    }
}
