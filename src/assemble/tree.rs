//! The body tree: joints resolved, bodies in topological order, joint
//! frames from the reference configuration, initial state.

use crate::curve::Curve;
use crate::dynamics::{BodyModel, JointModel, JointType, Model, ResistanceModel, State};
use crate::model::{Body, CaseFile, Joint, JointKind, ModelError, Resistance};
use crate::motion::rotation;
use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use std::collections::BTreeMap;

/// Builds the multibody model and its initial state.
pub fn build(case: &CaseFile) -> Result<(Model, State), ModelError> {
    let mut by_name: BTreeMap<&str, usize> = BTreeMap::new();
    for (i, b) in case.bodies.iter().enumerate() {
        if by_name.insert(&b.name, i).is_some() {
            return Err(ModelError::invalid(
                &b.file,
                "body.name",
                &b.name,
                "two bodies have this name",
            ));
        }
    }
    // The joint that carries each body.
    let mut carrier: Vec<Option<&Joint>> = vec![None; case.bodies.len()];
    for j in &case.joints {
        let child = *by_name.get(j.child.as_str()).ok_or_else(|| {
            ModelError::invalid(
                &j.file,
                format!("joint '{}' child", j.name),
                &j.child,
                "no body of that name",
            )
        })?;
        if j.parent != "world" && !by_name.contains_key(j.parent.as_str()) {
            return Err(ModelError::invalid(
                &j.file,
                format!("joint '{}' parent", j.name),
                &j.parent,
                "no body of that name (or \"world\")",
            ));
        }
        if carrier[child].replace(j).is_some() {
            return Err(ModelError::invalid(
                &j.file,
                format!("joint '{}' child", j.name),
                &j.child,
                "body already has a joint to its parent",
            ));
        }
    }
    for (b, c) in case.bodies.iter().zip(&carrier) {
        if c.is_none() {
            return Err(ModelError::invalid(
                &b.file,
                format!("body '{}'", b.name),
                &b.name,
                "no joint names this body as child",
            ));
        }
    }
    // Topological order: repeatedly place bodies whose parent is placed.
    let mut index: Vec<Option<usize>> = vec![None; case.bodies.len()];
    let mut model = Model::default();
    let mut state = State {
        q: Vec::new(),
        v: Vec::new(),
        t: 0.0,
    };
    let mut placed = 0;
    while placed < case.bodies.len() {
        let before = placed;
        for (i, body) in case.bodies.iter().enumerate() {
            let joint = carrier[i].expect("checked above");
            if index[i].is_some() {
                continue;
            }
            let parent = match joint.parent.as_str() {
                "world" => None,
                p => match index[by_name[p]] {
                    Some(k) => Some(k),
                    None => continue,
                },
            };
            let parent_ref =
                parent.map(|_| reference_pose(&case.bodies[by_name[joint.parent.as_str()]]));
            let (b, j) = body_and_joint(body, joint, parent, parent_ref)?;
            initial_coordinates(joint, &j.kind, &mut state)?;
            index[i] = Some(model.push(b, j));
            placed += 1;
        }
        if placed == before {
            let stuck = case
                .bodies
                .iter()
                .zip(&index)
                .find(|(_, k)| k.is_none())
                .map(|(b, _)| b)
                .expect("some body unplaced");
            return Err(ModelError::invalid(
                &stuck.file,
                format!("body '{}'", stuck.name),
                &stuck.name,
                "joints form a loop; the bodies must form a tree rooted at \"world\"",
            ));
        }
    }
    Ok((model, state))
}

/// Pose of a body frame at the reference configuration.
pub fn reference_pose(b: &Body) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(Vector3::from(b.position)),
        rotation(&b.rpy),
    )
}

fn body_and_joint(
    body: &Body,
    joint: &Joint,
    parent: Option<usize>,
    parent_ref: Option<Isometry3<f64>>,
) -> Result<(BodyModel, JointModel), ModelError> {
    let i = &body.inertia;
    let inertia = if i.len() == 3 {
        Matrix3::from_diagonal(&Vector3::new(i[0], i[1], i[2]))
    } else {
        Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2])
    };
    let child_ref = reference_pose(body);
    let location = Vector3::from(joint.location.unwrap_or(body.position));
    // At the reference configuration the joint frames are world-aligned at the joint centre.
    let at = Isometry3::from_parts(Translation3::from(location), UnitQuaternion::identity());
    let parent_frame = parent_ref.map_or(at, |p| p.inverse() * at);
    let child_frame = child_ref.inverse() * at;
    let kind = joint_type(joint)?;
    let field = |n: &str| format!("joint '{}' {n}", joint.name);
    let dof_resisted = match kind {
        JointType::Spherical => 1,
        k => k.nv(),
    };
    if joint.resistance.len() > dof_resisted
        || (kind == JointType::Free && !joint.resistance.is_empty())
    {
        return Err(ModelError::invalid(
            &joint.file,
            field("resistance"),
            joint.resistance.len(),
            format!(
                "a {:?} joint takes at most {dof_resisted} resistance entries",
                joint.kind
            ),
        ));
    }
    let b = BodyModel {
        name: body.name.clone(),
        mass: body.mass,
        cg: Vector3::from(body.cg),
        inertia,
        parent,
    };
    let j = JointModel {
        name: joint.name.clone(),
        kind,
        q_start: 0,
        v_start: 0,
        parent_frame,
        child_frame,
        resistance: joint.resistance.iter().map(resistance).collect(),
    };
    Ok((b, j))
}

fn joint_type(j: &Joint) -> Result<JointType, ModelError> {
    let need_axis = || {
        j.axis
            .map(|a| Unit::new_normalize(Vector3::from(a)))
            .ok_or_else(|| {
                ModelError::invalid(
                    &j.file,
                    format!("joint '{}' axis", j.name),
                    "(missing)",
                    format!("a {:?} joint needs `axis`", j.kind),
                )
            })
    };
    Ok(match j.kind {
        JointKind::Free => JointType::Free,
        JointKind::Spherical => JointType::Spherical,
        JointKind::Fixed => JointType::Fixed,
        JointKind::Revolute => JointType::Revolute { axis: need_axis()? },
        JointKind::Prismatic => JointType::Prismatic { axis: need_axis()? },
        JointKind::Universal => {
            let [a, b] = j.axes.ok_or_else(|| {
                ModelError::invalid(
                    &j.file,
                    format!("joint '{}' axes", j.name),
                    "(missing)",
                    "a universal joint needs `axes` = [[..], [..]]",
                )
            })?;
            let (a1, a2) = (
                Unit::new_normalize(Vector3::from(a)),
                Unit::new_normalize(Vector3::from(b)),
            );
            if a1.cross(&a2).norm() < 1e-6 {
                return Err(ModelError::invalid(
                    &j.file,
                    format!("joint '{}' axes", j.name),
                    [a, b],
                    "the two axes must not be parallel",
                ));
            }
            JointType::Universal { a1, a2 }
        }
    })
}

fn resistance(r: &Resistance) -> ResistanceModel {
    ResistanceModel {
        elastic: r
            .table
            .as_deref()
            .map(Curve::new)
            .or(r.stiffness.map(Curve::linear)),
        damping: r.damping,
        friction: r.friction,
        range: r.range,
        stop_stiffness: r.stop_stiffness,
        stop_damping: r.stop_damping,
    }
}

/// Appends the joint's initial coordinates and rates to the state.
fn initial_coordinates(j: &Joint, kind: &JointType, state: &mut State) -> Result<(), ModelError> {
    let field = |n: &str| format!("joint '{}' {n}", j.name);
    let (nq_in, nv_in) = match kind {
        JointType::Free => (3, 0),
        JointType::Spherical => (3, 3),
        k => (k.nv(), k.nv()),
    };
    // A free joint may add an initial rotation vector to its displacement.
    let with_rotation = *kind == JointType::Free && j.initial.len() == 6;
    if !j.initial.is_empty() && j.initial.len() != nq_in && !with_rotation {
        return Err(ModelError::invalid(
            &j.file,
            field("initial"),
            &j.initial,
            match kind {
                JointType::Free => {
                    "expected 3 values (displacement) or 6 (displacement, rotation vector)"
                        .to_string()
                }
                _ => format!("expected {nq_in} values"),
            },
        ));
    }
    if !j.rate.is_empty() && j.rate.len() != nv_in {
        return Err(ModelError::invalid(
            &j.file,
            field("rate"),
            &j.rate,
            format!("expected {nv_in} values (free joints use velocity and angular_velocity)"),
        ));
    }
    let value = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(0.0);
    match kind {
        JointType::Free => {
            state.q.extend((0..3).map(|k| value(&j.initial, k)));
            let r = UnitQuaternion::from_scaled_axis(Vector3::new(
                value(&j.initial, 3),
                value(&j.initial, 4),
                value(&j.initial, 5),
            ));
            state.q.extend([r.w, r.i, r.j, r.k]);
            state.v.extend(j.angular_velocity);
            state.v.extend(j.velocity);
        }
        JointType::Spherical => {
            let r = UnitQuaternion::from_scaled_axis(Vector3::new(
                value(&j.initial, 0),
                value(&j.initial, 1),
                value(&j.initial, 2),
            ));
            state.q.extend([r.w, r.i, r.j, r.k]);
            state.v.extend((0..3).map(|k| value(&j.rate, k)));
        }
        k => {
            state.q.extend((0..k.nq()).map(|i| value(&j.initial, i)));
            state.v.extend((0..k.nv()).map(|i| value(&j.rate, i)));
        }
    }
    Ok(())
}
