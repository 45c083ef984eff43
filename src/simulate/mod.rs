//! The run loop: one step reads top to bottom like the physics —
//! kinematics, contact forces, belt forces, joint resistance,
//! accelerations, sensors, integration — and the energy account that checks it.

mod energy;
mod frames;
mod observer;

pub use energy::{Energy, StepForces};
pub use observer::Observer;

use crate::assemble::System;
use crate::contact::set::ContactState;
use crate::dynamics::{aba, integrate, kinematics, resistance, Data};
use crate::restraint;
use crate::sensors::Readout;
use frames::Frames;
use nalgebra::Vector3;

/// Sampled output of a run: one row per output time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Channels {
    /// Column names with units, starting with `time (s)`.
    pub names: Vec<String>,
    /// Rows of values, aligned with `names`.
    pub rows: Vec<Vec<f64>>,
}

/// Why a run stopped early. The channels computed so far are kept.
#[derive(Debug, Clone, PartialEq)]
pub struct RunFailure {
    pub time: f64,
    pub message: String,
    pub channels: Channels,
}

impl std::fmt::Display for RunFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "run stopped at t = {:.6} s: {}", self.time, self.message)
    }
}

/// Kinetic energy above which a run counts as diverged: this many times
/// the energy that entered the system, J.
const ENERGY_BLOW_UP_FACTOR: f64 = 100.0;

/// Runs `system` to its end time.
pub fn run(system: &System) -> Result<Channels, RunFailure> {
    run_with(system, &mut ())
}

/// Runs `system` like [`run`], showing `observer` every frame's pose at each
/// output sample.
pub fn run_with(system: &System, observer: &mut impl Observer) -> Result<Channels, RunFailure> {
    let model = &system.model;
    let settings = &system.run;
    let dt = settings.time_step;
    let steps = (settings.end_time / dt).round() as usize;
    let mut state = system.initial.clone();
    let mut data = Data::new(model);
    let mut contact_state = ContactState::new(&system.contact);
    let mut belt_states = restraint::new_states(&system.belts);
    let mut energy = Energy::default();
    let mut channels = Channels {
        names: column_names(system),
        rows: Vec::new(),
    };
    let mut last_touch: Option<f64> = None;
    for step in 0..=steps {
        let t = step as f64 * dt;
        state.t = t;
        kinematics::forward(model, &state, &mut data);
        data.f_ext.iter_mut().for_each(|f| f.fill(0.0));
        data.tau.fill(0.0);
        let frames = Frames::new(&data.pose, &data.vel, &system.kinematics, t);
        if step == 0 {
            if let Some(k) = system.contact.behind_a_plane(&frames) {
                let pair = &system.contact.pairs[k];
                let (a, b) = (
                    &system.contact.surfaces[pair.a].name,
                    &system.contact.surfaces[pair.b].name,
                );
                return Err(failure(t, format!("'{a}' starts wholly behind the plane '{b}' and would pass through it unseen: place it in front"), &channels));
            }
        }
        let contact = system.contact.apply(&frames, &mut contact_state, &mut data.f_ext).map_err(|e| {
            let pair = &system.contact.pairs[e.pair];
            let (a, b) = (&system.contact.surfaces[pair.a].name, &system.contact.surfaces[pair.b].name);
            let what = if step == 0 { "initial penetration" } else { "penetration" };
            failure(t, format!("{what} of '{a}' into '{b}' is {:.4} m, deeper than its characteristic allows ({:.4} m)", e.depth, e.limit), &channels)
        })?;
        let pulse = pulse_acceleration(system, t);
        let belts = restraint::apply(
            &system.belts,
            &mut belt_states,
            &frames,
            t,
            pulse.norm(),
            dt,
            &mut data.f_ext,
        );
        let joint_power = resistance::apply(model, &state, &mut data.tau);
        let field = settings.gravity - pulse;
        aba::accelerations(model, &mut data, &field);
        energy.account(
            system,
            &state,
            &data,
            &StepForces {
                contact: &contact,
                belts: &belts,
                joint_power,
            },
            &field,
        );
        if step % settings.output_every == 0 {
            let mut row = vec![t];
            let readout = Readout {
                model,
                state: &state,
                data: &data,
                pair_force: &contact_state.pair_force,
                belts: &belt_states,
                gravity: settings.gravity,
            };
            for s in &system.sensors {
                s.read(&readout, &mut row);
            }
            energy.write(&mut row);
            channels.rows.push(row);
            observer.sample(
                t,
                &Frames::new(&data.pose, &data.vel, &system.kinematics, t),
            );
            if let Some(message) = diverged(system, &state, &data, &energy) {
                return Err(failure(t, message, &channels));
            }
            if let Some((groups, clear_for)) = &settings.stop {
                let touching = system.contact.pairs.iter().enumerate().any(|(k, p)| {
                    groups.contains(&p.group) && contact_state.pair_force[k] != Vector3::zeros()
                });
                if touching {
                    last_touch = Some(t);
                }
                if last_touch.is_some_and(|t0| t - t0 >= clear_for - 0.5 * dt) {
                    break;
                }
            }
        }
        if step < steps {
            integrate::step(model, &mut state, &data.qdd, dt);
        }
    }
    Ok(channels)
}

/// The vehicle's acceleration in vehicle-frame cases (zero otherwise). The
/// uniform field on every body is gravity minus it.
fn pulse_acceleration(system: &System, t: f64) -> Vector3<f64> {
    system
        .pulse
        .as_ref()
        .map_or(Vector3::zeros(), |p| p.acceleration(t))
}

fn column_names(system: &System) -> Vec<String> {
    let mut names = vec!["time (s)".to_string()];
    for s in &system.sensors {
        names.extend(s.columns(&system.model));
    }
    names.extend(Energy::columns());
    names
}

fn failure(t: f64, message: String, channels: &Channels) -> RunFailure {
    RunFailure {
        time: t,
        message,
        channels: channels.clone(),
    }
}

/// A message naming the first body whose state is not finite, or the energy blow-up.
fn diverged(
    system: &System,
    state: &crate::dynamics::State,
    data: &Data,
    energy: &Energy,
) -> Option<String> {
    for (j, body) in system.model.joints.iter().zip(&system.model.bodies) {
        let q = &state.q[j.q_start..j.q_start + j.kind.nq()];
        let v = &state.v[j.v_start..j.v_start + j.kind.nv()];
        if q.iter().chain(v).any(|x| !x.is_finite()) {
            return Some(format!(
                "the state of body '{}' (joint '{}') is not finite: the run diverged (time step too large for a stiff contact?)",
                body.name, j.name
            ));
        }
    }
    let budget = energy.initial_total.abs() + energy.external.abs() + 1.0;
    if energy.kinetic <= ENERGY_BLOW_UP_FACTOR * budget {
        return None;
    }
    let fastest = (0..system.model.bodies.len())
        .max_by(|&a, &b| {
            let ke = |i: usize| data.vel[i].dot(&(data.inertia[i] * data.vel[i]));
            ke(a).total_cmp(&ke(b))
        })
        .map_or("?", |i| system.model.bodies[i].name.as_str());
    Some(format!(
        "kinetic energy {:.3e} J exceeds {ENERGY_BLOW_UP_FACTOR} × the energy put in ({budget:.3e} J), most of it in body '{fastest}': the run diverged (time step too large for a stiff contact?)",
        energy.kinetic
    ))
}
