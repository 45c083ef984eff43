//! Sensors: body and joint names resolved, points placed.

use crate::contact::set::ContactModel;
use crate::dynamics::{JointType, Model};
use crate::model::{self, CaseFile, ModelError};
use crate::restraint::BeltModel;
use crate::sensors::{LoadSide, Marker, Sensor, SensorKind};
use nalgebra::Point3;

/// Builds the sensor list of a case, in file order.
pub fn build(
    case: &CaseFile,
    model: &Model,
    contact: &ContactModel,
    belts: &[BeltModel],
) -> Result<Vec<Sensor>, ModelError> {
    let mut out: Vec<Sensor> = Vec::new();
    for s in &case.sensors {
        let body = |field: &str, name: &str| {
            model.body_id(name).ok_or_else(|| {
                ModelError::invalid(
                    &s.file,
                    format!("sensor '{}' {field}", s.name),
                    name,
                    "no body of that name",
                )
            })
        };
        let joint_index = |name: &str| {
            model
                .joints
                .iter()
                .position(|j| j.name == name)
                .ok_or_else(|| {
                    ModelError::invalid(
                        &s.file,
                        format!("sensor '{}' joint", s.name),
                        name,
                        "no joint of that name",
                    )
                })
        };
        let marker = |field: &str, name: &str, p: &[f64; 3]| -> Result<Marker, ModelError> {
            Ok(Marker {
                body: if name == "world" {
                    None
                } else {
                    Some(body(field, name)?)
                },
                point: Point3::from(*p),
            })
        };
        let kind = match &s.kind {
            model::SensorKind::Accelerometer { body: b, point } => SensorKind::Accelerometer {
                body: body("body", b)?,
                point: Point3::from(*point),
            },
            model::SensorKind::Position { body: b, point } => SensorKind::Position {
                marker: marker("body", b, point)?,
            },
            model::SensorKind::LoadCell { joint, on, point } => {
                let j = joint_index(joint)?;
                if model.joints[j].kind != JointType::Fixed {
                    return Err(ModelError::invalid(
                        &s.file,
                        format!("sensor '{}' joint", s.name),
                        joint,
                        "a load cell must sit on a fixed joint",
                    ));
                }
                let at = point
                    .map(Point3::from)
                    .unwrap_or(Point3::from(model.joints[j].child_frame.translation.vector));
                let on = match on {
                    model::LoadSide::Parent => LoadSide::Parent,
                    model::LoadSide::Child => LoadSide::Child,
                };
                SensorKind::LoadCell {
                    joint: j,
                    on,
                    point: at,
                }
            }
            model::SensorKind::JointAngle { joint } => SensorKind::JointAngle {
                joint: joint_index(joint)?,
            },
            model::SensorKind::ContactForce { contact: name } => {
                let g = contact
                    .groups
                    .iter()
                    .position(|g| g == name)
                    .ok_or_else(|| {
                        ModelError::invalid(
                            &s.file,
                            format!("sensor '{}' contact", s.name),
                            name,
                            "no [[contact]] of that name",
                        )
                    })?;
                let pairs = (0..contact.pairs.len())
                    .filter(|&k| contact.pairs[k].group == g)
                    .collect();
                SensorKind::ContactForce { pairs }
            }
            model::SensorKind::Belt { belt } => {
                let i = belts.iter().position(|b| &b.name == belt).ok_or_else(|| {
                    ModelError::invalid(
                        &s.file,
                        format!("sensor '{}' belt", s.name),
                        belt,
                        "no [[belt]] of that name",
                    )
                })?;
                SensorKind::Belt {
                    belt: i,
                    segments: belts[i].initial_length.len(),
                }
            }
            model::SensorKind::Displacement {
                body_a,
                point_a,
                body_b,
                point_b,
            } => {
                let a = marker("body_a", body_a, point_a)?;
                let b = marker("body_b", body_b, point_b)?;
                SensorKind::Displacement {
                    a,
                    b,
                    initial_length: 0.0,
                }
            }
        };
        if out.iter().any(|o| o.name == s.name) {
            return Err(ModelError::invalid(
                &s.file,
                "sensor.name",
                &s.name,
                "two sensors have this name",
            ));
        }
        out.push(Sensor {
            name: s.name.clone(),
            kind,
        });
    }
    Ok(out)
}
