//! Sensors, evaluated after the dynamics of a step: accelerometers, load
//! cells, displacement gauges, position markers and belt forces. Dummy channels are given
//! in the part's SAE J211 axes (x forward, y right, z down), i.e. the body
//! frame's (x, −y, −z), since body frames here are x forward, y left, z up.

use crate::dynamics::joint::quat;
use crate::dynamics::model::BodyId;
use crate::dynamics::spatial::{bottom, point_acceleration, point_velocity, top};
use crate::dynamics::{Data, JointType, Model, State};
use crate::motion::cab::CabSample;
use crate::restraint::BeltState;
use nalgebra::{Isometry3, Point3, Vector3};

/// Which side of a load cell the reported load acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadSide {
    Parent,
    Child,
}

/// A point on a body, or fixed in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Marker {
    pub body: Option<BodyId>,
    /// Local coordinates (world when `body` is None).
    pub point: Point3<f64>,
}

/// What a sensor measures.
#[derive(Debug, Clone, PartialEq)]
pub enum SensorKind {
    Accelerometer {
        body: BodyId,
        point: Point3<f64>,
    },
    /// Load cell at the (fixed) joint of body `joint`; moments about `point` (child frame).
    LoadCell {
        joint: BodyId,
        on: LoadSide,
        point: Point3<f64>,
    },
    Displacement {
        a: Marker,
        b: Marker,
        initial_length: f64,
    },
    Position {
        marker: Marker,
    },
    /// Coordinates of the joint of body `joint` (rotation vector for spherical).
    JointAngle {
        joint: BodyId,
    },
    /// Sum of the side-A forces of these contact pairs.
    ContactForce {
        pairs: Vec<usize>,
    },
    /// Segment tensions and retractor payout of belt `belt` (index in the
    /// system's belts), which has `segments` segments.
    Belt {
        belt: usize,
        segments: usize,
    },
}

/// What sensors read from: the step's kinematics and forces.
pub struct Readout<'a> {
    pub model: &'a Model,
    pub state: &'a State,
    pub data: &'a Data,
    /// Force on side A of each contact pair, N.
    pub pair_force: &'a [Vector3<f64>],
    /// State of each belt.
    pub belts: &'a [BeltState],
    /// Gravity (accelerometers report acceleration relative to an inertial
    /// frame, excluding gravity).
    pub gravity: Vector3<f64>,
    /// The cab's motion when a recorded vehicle motion drives the case.
    pub cab: Option<CabSample>,
}

/// A named sensor.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensor {
    pub name: String,
    pub kind: SensorKind,
}

/// J211 axes from body axes: (x, −y, −z).
fn sae(v: Vector3<f64>) -> [f64; 3] {
    [v.x, -v.y, -v.z]
}

impl Marker {
    /// World position.
    pub fn world(&self, data: &Data) -> Point3<f64> {
        match self.body {
            Some(b) => data.pose[b] * self.point,
            None => self.point,
        }
    }
}

impl Sensor {
    /// Column names of sensors that need no model.
    fn unit_columns(&self) -> Vec<String> {
        let n = &self.name;
        let named = |parts: &[&str], unit: &str| {
            parts
                .iter()
                .map(|p| format!("{n}_{p} ({unit})"))
                .collect::<Vec<_>>()
        };
        match self.kind {
            SensorKind::Accelerometer { .. } => named(&["ax", "ay", "az"], "m/s2"),
            SensorKind::LoadCell { .. } => {
                let mut c = named(&["fx", "fy", "fz"], "N");
                c.extend(named(&["mx", "my", "mz"], "N.m"));
                c
            }
            SensorKind::Displacement { .. } => vec![format!("{n} (m)")],
            SensorKind::Position { .. } => named(&["x", "y", "z"], "m"),
            SensorKind::JointAngle { .. } => unreachable!("joint angle columns need the model"),
            SensorKind::ContactForce { .. } => {
                let mut c = named(&["fx", "fy", "fz"], "N");
                c.push(format!("{n}_f (N)"));
                c
            }
            SensorKind::Belt { segments, .. } => {
                let mut c: Vec<String> = (1..=segments)
                    .map(|k| format!("{n}_seg{k}_force (N)"))
                    .collect();
                c.push(format!("{n}_payout (m)"));
                c
            }
        }
    }

    /// Column names with units, e.g. `head_ax (m/s2)`.
    pub fn columns(&self, model: &Model) -> Vec<String> {
        let SensorKind::JointAngle { joint } = self.kind else {
            return self.unit_columns();
        };
        let kind = model.joints[joint].kind;
        let unit = if matches!(kind, JointType::Prismatic { .. }) {
            "m"
        } else {
            "rad"
        };
        let n = match kind {
            JointType::Spherical => 3,
            JointType::Free => 0,
            k => k.nv(),
        };
        (0..n)
            .map(|k| format!("{}_q{k} ({unit})", self.name))
            .collect()
    }

    /// Appends this sensor's readings to `out`.
    pub fn read(&self, r: &Readout, out: &mut Vec<f64>) {
        let (data, gravity) = (r.data, &r.gravity);
        match &self.kind {
            SensorKind::Accelerometer { body, point } => {
                let pose: &Isometry3<f64> = &data.pose[*body];
                let p = (pose * point).coords;
                // data.acc is proper acceleration (field removed); adding
                // gravity back gives the kinematic acceleration in the
                // inertial frame, also in vehicle-frame cases.
                let a = point_acceleration(&data.vel[*body], &data.acc[*body], &p);
                let a = match &r.cab {
                    // A turning cab: gravity as the cab sees it, and the
                    // point's transport acceleration.
                    Some(c) => {
                        let u = point_velocity(&data.vel[*body], &p);
                        a + c.gravity(gravity) + c.transport(&p, &u)
                    }
                    None => a + gravity,
                };
                out.extend(sae(pose.rotation.inverse() * a));
            }
            SensorKind::LoadCell { joint, on, point } => {
                let pose = &data.pose[*joint];
                let x = (pose * point).coords;
                let f = data.joint_force[*joint];
                let sign = if *on == LoadSide::Child { 1.0 } else { -1.0 };
                let force = bottom(&f) * sign;
                let moment = (top(&f) - x.cross(&bottom(&f))) * sign;
                let inv = pose.rotation.inverse();
                out.extend(sae(inv * force));
                out.extend(sae(inv * moment));
            }
            SensorKind::Displacement {
                a,
                b,
                initial_length,
            } => {
                out.push((a.world(data) - b.world(data)).norm() - initial_length);
            }
            SensorKind::Position { marker } => {
                let p = marker.world(data);
                out.extend([p.x, p.y, p.z]);
            }
            SensorKind::JointAngle { joint } => {
                let j = &r.model.joints[*joint];
                let q = &r.state.q[j.q_start..j.q_start + j.kind.nq()];
                match j.kind {
                    JointType::Spherical => out.extend(quat(q).scaled_axis().iter()),
                    JointType::Free => {}
                    _ => out.extend(q),
                }
            }
            SensorKind::ContactForce { pairs } => {
                let f: Vector3<f64> = pairs.iter().map(|&k| r.pair_force[k]).sum();
                out.extend([f.x, f.y, f.z, f.norm()]);
            }
            SensorKind::Belt { belt, segments } => {
                let b = &r.belts[*belt];
                out.extend((0..*segments).map(|k| b.tension(k)));
                out.push(b.payout());
            }
        }
    }
}
