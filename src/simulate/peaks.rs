//! The peaks of a run that its plausibility check needs and no channel
//! holds: how deep each contact pair went against the sourced range of its
//! characteristic, the force its tables can deliver, and each body's peak
//! acceleration and joint force.

use crate::assemble::System;
use crate::contact::characteristic::ContactLaw;
use crate::contact::set::{ContactState, Frame, PairPeak};
use crate::dynamics::spatial::{bottom, point_acceleration, point_velocity};
use crate::dynamics::Data;
use crate::motion::cab::CabSample;

/// One contact pair's peaks.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPeak {
    /// Side A (an ellipsoid) and side B surface names.
    pub a: String,
    pub b: String,
    /// The body side A is on (None for a world or kinematic frame).
    pub body: Option<usize>,
    pub peak: PairPeak,
    /// The largest normal force its characteristic can deliver within its
    /// tables at the pair's peak closing rate: f(sourced end)·(1 + α·δ̇max),
    /// the larger of the intact and broken states, N (∞ without a table end).
    pub cap: f64,
}

/// One body's peaks over the run (from t = 0, after any settling).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyPeak {
    pub name: String,
    pub mass: f64,
    /// Largest proper acceleration of its centre of gravity (what an
    /// accelerometer there reads: contact and joint forces over the mass), m/s².
    pub acceleration: f64,
    /// Largest force of its own joint (from its parent), N.
    pub joint_force: f64,
    /// Its child bodies (their joint forces also act on it).
    pub children: Vec<usize>,
}

/// The run's peaks.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunPeaks {
    pub contacts: Vec<ContactPeak>,
    pub bodies: Vec<BodyPeak>,
}

impl RunPeaks {
    /// Empty peaks for the bodies of `system`.
    pub fn new(system: &System) -> Self {
        let bodies = &system.model.bodies;
        RunPeaks {
            contacts: Vec::new(),
            bodies: bodies
                .iter()
                .enumerate()
                .map(|(i, b)| BodyPeak {
                    name: b.name.clone(),
                    mass: b.mass,
                    acceleration: 0.0,
                    joint_force: 0.0,
                    children: (0..bodies.len())
                        .filter(|&c| bodies[c].parent == Some(i))
                        .collect(),
                })
                .collect(),
        }
    }

    /// Takes in the bodies' accelerations and joint forces of one step; `cab`
    /// is the turning cab's motion then, whose frame loads are not forces a
    /// body feels (its transport acceleration is added back).
    pub fn step(&mut self, system: &System, data: &Data, cab: Option<&CabSample>) {
        for (i, (b, peak)) in system.model.bodies.iter().zip(&mut self.bodies).enumerate() {
            let cg = data.pose[i] * nalgebra::Point3::from(b.cg);
            let mut a = point_acceleration(&data.vel[i], &data.acc[i], &cg.coords);
            if let Some(c) = cab {
                a += c.transport(&cg.coords, &point_velocity(&data.vel[i], &cg.coords));
            }
            let a = a.norm();
            peak.acceleration = peak.acceleration.max(a);
            peak.joint_force = peak.joint_force.max(bottom(&data.joint_force[i]).norm());
        }
    }

    /// Adds every contact pair's peaks from `contact` at the end of the run.
    pub fn finish(&mut self, system: &System, contact: &ContactState) {
        let c = &system.contact;
        self.contacts = c
            .pairs
            .iter()
            .zip(&contact.peaks)
            .map(|(p, peak)| ContactPeak {
                a: c.surfaces[p.a].name.clone(),
                b: c.surfaces[p.b].name.clone(),
                body: match c.surfaces[p.a].frame {
                    Frame::Body(b) => Some(b),
                    _ => None,
                },
                peak: *peak,
                cap: cap(&p.law, peak.rate).max(match &p.law.fracture {
                    Some(f) => cap(&f.broken, peak.rate),
                    None => 0.0,
                }),
            })
            .collect();
    }
}

/// The normal force `law` delivers at the end of its sourced range closing
/// at `rate`, N.
fn cap(law: &ContactLaw, rate: f64) -> f64 {
    let f = law.sourced_force();
    match f.is_finite() {
        true => f * (1.0 + law.hunt_crossley.eval(law.sourced) * rate.max(0.0)),
        false => f64::INFINITY,
    }
}
