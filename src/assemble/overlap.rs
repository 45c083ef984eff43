//! Two dummies must not start inside each other: at the start pose, every
//! ellipsoid of a named dummy (`[[dummy]]`, its bodies `<name>.…`) is
//! checked against every ellipsoid of the other body trees. Free bodies of
//! a test rig that are not dummies may overlap (a belt's hanging masses).

use crate::contact::geometry::{ellipsoid_ellipsoid, Ellipsoid};
use crate::contact::set::{ContactModel, Frame, Shape};
use crate::dynamics::{Data, Model};
use crate::model::{CaseFile, ModelError};
use std::path::Path;

/// Largest overlap two separate body trees may start with, m: flesh
/// ellipsoids a few millimetres into each other are a touch; deeper, the
/// contact between them would start unloaded (DECISIONS 16) and the
/// placement is wrong.
pub const START_OVERLAP_TOLERANCE: f64 = 0.005;

/// Fails when an ellipsoid of a named dummy starts deeper than
/// [`START_OVERLAP_TOLERANCE`] in one of another body tree, or one of
/// another tree in it; the error names both bodies and ellipsoids.
pub fn check(
    case: &CaseFile,
    model: &Model,
    contact: &ContactModel,
    start: &Data,
) -> Result<(), ModelError> {
    let named = |b: usize| {
        let name = &model.bodies[b].name;
        case.dummies.iter().any(|d| {
            !d.name.is_empty()
                && name
                    .strip_prefix(d.name.as_str())
                    .is_some_and(|r| r.starts_with('.'))
        })
    };
    let root = |mut b: usize| {
        while let Some(p) = model.bodies[b].parent {
            b = p;
        }
        b
    };
    let ellipsoids: Vec<(usize, usize, Ellipsoid)> = contact
        .surfaces
        .iter()
        .enumerate()
        .filter_map(|(k, s)| match (&s.frame, &s.shape) {
            (Frame::Body(b), Shape::Ellipsoid { semi_axes, local }) => {
                Some((k, *b, Ellipsoid::new(*semi_axes, start.pose[*b] * local)))
            }
            _ => None,
        })
        .collect();
    for (i, (ka, a, ea)) in ellipsoids.iter().enumerate() {
        for (kb, b, eb) in &ellipsoids[i + 1..] {
            if root(*a) == root(*b) || !(named(*a) || named(*b)) {
                continue;
            }
            let Some(c) = ellipsoid_ellipsoid(ea, eb) else {
                continue;
            };
            if c.depth > START_OVERLAP_TOLERANCE {
                let (na, nb) = (&model.bodies[*a].name, &model.bodies[*b].name);
                let file = case
                    .bodies
                    .iter()
                    .find(|x| &x.name == na)
                    .map_or(Path::new("case"), |x| x.file.as_path());
                return Err(ModelError::invalid(
                    file,
                    format!("body '{na}'"),
                    format!("{} in {}", contact.surfaces[*ka].name, contact.surfaces[*kb].name),
                    format!(
                        "starts {:.1} mm inside body '{nb}' of another dummy (more than {} mm): place the dummies apart",
                        1000.0 * c.depth,
                        1000.0 * START_OVERLAP_TOLERANCE
                    ),
                ));
            }
        }
    }
    Ok(())
}
