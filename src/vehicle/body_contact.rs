//! Body–road contacts of the manoeuvre model (`body_contact.toml`): the
//! shield's lower edge, the side sills, the floor and the roof frame as
//! ellipsoids fixed to the body, each pressing its lowest point into the road
//! (z = 0) with a force–deflection characteristic of the engine's kind
//! ([`ContactLaw`]: loading table, unloading path along a hysteresis slope,
//! Hunt–Crossley damping) and Coulomb friction against the sliding velocity.
//!
//! The characteristic's history is held fixed during a step (every RK4
//! stage sees the same one) and advanced at the step's end, so within a step
//! the normal force is a function of the deflection alone: it can only store
//! energy it gives back or dissipate it. Friction is regularised below
//! [`SLIP_REGULARISATION_M_S`] (no stick spring: no state inside the step),
//! so it never does positive work.

use super::error::VehicleError;
use crate::contact::characteristic::{constant, ContactLaw, History};
use crate::contact::geometry::Ellipsoid;
use crate::curve::Curve;
use crate::model::{read_toml, ModelError};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Slip speed below which friction falls linearly to zero, m/s: a numerical
/// regularisation [E], kept well inside RK4's stability at 0.5 ms for
/// normal forces up to about 150 kN on the ~100 kg effective mass of a body
/// point (stiffness μN/v against 2.8/h).
pub const SLIP_REGULARISATION_M_S: f64 = 0.05;

/// Which part of the body a contact belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Group {
    /// The front shield's lower edge (the outrigger).
    Shield,
    Sill,
    Floor,
    Roof,
}

impl Group {
    /// The groups in report order.
    pub const ALL: [Group; 4] = [Group::Shield, Group::Sill, Group::Floor, Group::Roof];

    /// A short name for tables and channel headers.
    pub fn name(self) -> &'static str {
        match self {
            Group::Shield => "shield",
            Group::Sill => "sill",
            Group::Floor => "floor",
            Group::Roof => "roof frame",
        }
    }
}

/// One characteristic as written in the file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct CharacteristicEntry {
    name: String,
    loading: Vec<[f64; 2]>,
    unloading_factor: f64,
    hysteresis_slope: f64,
    hunt_crossley: f64,
    friction: f64,
}

/// One ellipsoid as written (frame V); `on` and `shape` are the engine's
/// keys in the shared shield file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SurfaceEntry {
    name: String,
    group: Option<Group>,
    semi_axes: [f64; 3],
    center: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    characteristic: String,
    #[serde(default)]
    on: Option<String>,
    #[serde(default)]
    shape: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileEntry {
    shield: String,
    characteristic: Vec<CharacteristicEntry>,
    #[serde(default)]
    surface: Vec<SurfaceEntry>,
}

#[derive(Debug, Deserialize)]
struct ShieldFile {
    surface: Vec<SurfaceEntry>,
}

/// One contact surface in frame V.
#[derive(Debug, Clone)]
pub struct Surface {
    pub name: String,
    pub group: Group,
    pub semi_axes: Vector3<f64>,
    pub center: Vector3<f64>,
    pub rotation: UnitQuaternion<f64>,
    /// Index into [`BodyContactData::laws`].
    pub law: usize,
}

/// The checked contents of a body-contact file.
#[derive(Debug, Clone)]
pub struct BodyContactData {
    pub surfaces: Vec<Surface>,
    pub laws: Vec<ContactLaw>,
    pub path: PathBuf,
}

fn law(path: &Path, i: usize, c: &CharacteristicEntry) -> Result<ContactLaw, ModelError> {
    let field = |name: &str| format!("characteristic[{i}] ({}).{name}", c.name);
    let bad = |name: &str, v: &dyn std::fmt::Debug, why: &str| {
        ModelError::invalid(path, field(name), v, why)
    };
    let rows = &c.loading;
    if rows.len() < 2 || rows[0] != [0.0, 0.0] {
        return Err(bad(
            "loading",
            rows,
            "needs at least two rows, starting at [0, 0]",
        ));
    }
    for w in rows.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(b[0].is_finite() && b[1].is_finite() && b[0] > a[0]) {
            return Err(bad(
                "loading",
                &b,
                "deflections must be finite and increasing",
            ));
        }
        if b[1] < a[1] {
            return Err(bad(
                "loading",
                &b,
                "force falls (negative stiffness): the loading table must not fall",
            ));
        }
    }
    let check = |name: &str, v: f64, ok: bool, why: &str| {
        if v.is_finite() && ok {
            Ok(())
        } else {
            Err(bad(name, &v, why))
        }
    };
    let u = c.unloading_factor;
    check(
        "unloading_factor",
        u,
        (0.0..=1.0).contains(&u),
        "must lie in [0, 1]",
    )?;
    let k = c.hysteresis_slope;
    check("hysteresis_slope", k, k > 0.0, "must be positive (N/m)")?;
    let a = c.hunt_crossley;
    check(
        "hunt_crossley",
        a,
        a >= 0.0,
        "must be zero or positive (s/m)",
    )?;
    let mu = c.friction;
    check("friction", mu, mu >= 0.0, "must be zero or positive")?;
    let loading = Curve::new(rows);
    Ok(ContactLaw {
        unloading: Some(loading.scaled(u)),
        max_deflection: loading.x_max(),
        sourced: loading.x_max(),
        loading,
        hysteresis_slope: k,
        hunt_crossley: constant(a),
        friction: mu,
        fracture: None,
    })
}

impl BodyContactData {
    /// Reads and checks a body-contact file and the shield file it names
    /// (relative to it).
    pub fn load(path: &Path) -> Result<Self, VehicleError> {
        let file: FileEntry = read_toml(path)?;
        let shield_path = path.parent().unwrap_or(Path::new(".")).join(&file.shield);
        let shield: ShieldFile = read_toml(&shield_path)?;
        let mut laws = Vec::new();
        let mut names: Vec<&str> = Vec::new();
        for (i, c) in file.characteristic.iter().enumerate() {
            if names.contains(&c.name.as_str()) {
                return Err(ModelError::invalid(
                    path,
                    format!("characteristic[{i}].name"),
                    &c.name,
                    "defined twice",
                )
                .into());
            }
            names.push(&c.name);
            laws.push(law(path, i, c)?);
        }
        let own = path.to_path_buf();
        let entries = shield
            .surface
            .iter()
            .map(|s| (&shield_path, s, true))
            .chain(file.surface.iter().map(|s| (&own, s, false)));
        let mut surfaces: Vec<Surface> = Vec::new();
        for (p, s, on_shield) in entries {
            let field = |name: &str| format!("surface {}.{name}", s.name);
            let bad = |name: &str, v: &dyn std::fmt::Debug, why: &str| -> VehicleError {
                ModelError::invalid(p, field(name), v, why).into()
            };
            if surfaces.iter().any(|o| o.name == s.name) {
                return Err(bad("name", &s.name, "defined twice"));
            }
            if !s.semi_axes.iter().all(|a| a.is_finite() && *a > 0.0) {
                return Err(bad("semi_axes", &s.semi_axes, "must be positive"));
            }
            if !s.center.iter().chain(&s.rpy).all(|v| v.is_finite()) {
                return Err(bad("center", &s.center, "center and rpy must be finite"));
            }
            let law = names
                .iter()
                .position(|n| *n == s.characteristic)
                .ok_or_else(|| {
                    bad(
                        "characteristic",
                        &s.characteristic,
                        &format!("no such characteristic in {}", path.display()),
                    )
                })?;
            if s.shape.as_deref().is_some_and(|k| k != "ellipsoid") {
                return Err(bad("shape", &s.shape, "body contacts are ellipsoids"));
            }
            if s.on.as_deref().is_some_and(|k| k != "vehicle") {
                return Err(bad("on", &s.on, "body contacts are on the vehicle"));
            }
            let group = match (on_shield, s.group) {
                (true, _) => Group::Shield,
                (false, Some(g)) => g,
                (false, None) => return Err(bad("group", &"", "missing: sill, floor or roof")),
            };
            surfaces.push(Surface {
                name: s.name.clone(),
                group,
                semi_axes: Vector3::from(s.semi_axes),
                center: Vector3::from(s.center),
                rotation: UnitQuaternion::from_euler_angles(s.rpy[0], s.rpy[1], s.rpy[2]),
                law,
            });
        }
        Ok(BodyContactData {
            surfaces,
            laws,
            path: path.to_path_buf(),
        })
    }

    /// The same data without the surfaces of `group`.
    pub fn without(&self, group: Group) -> Self {
        BodyContactData {
            surfaces: self
                .surfaces
                .iter()
                .filter(|s| s.group != group)
                .cloned()
                .collect(),
            ..self.clone()
        }
    }
}

/// The contacts of one vehicle configuration: ellipsoids in body axes
/// relative to the CG.
#[derive(Debug, Clone)]
pub struct BodyContacts {
    pub ellipsoids: Vec<Ellipsoid>,
    pub groups: Vec<Group>,
    pub laws: Vec<ContactLaw>,
    law_of: Vec<usize>,
}

/// The lowest point of one contact surface at an instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lowest {
    /// From the CG to the point, world axes, m.
    pub lever: Vector3<f64>,
    /// Depth below the road, m (negative: above it).
    pub depth: f64,
}

/// Forces of the body contacts at an instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyLoads {
    /// Resultant force, world axes, N.
    pub force: Vector3<f64>,
    /// Moment about the CG, world axes, N·m.
    pub moment: Vector3<f64>,
    /// Normal force carried by each [`Group`] (in [`Group::ALL`] order), N.
    pub normal_n: [f64; 4],
}

impl BodyContacts {
    /// The contacts of a vehicle whose CG is `cg_to_rear` ahead of the rear
    /// axle and `cg_height` above the road (frame V → body axes at the CG).
    pub fn new(data: &BodyContactData, cg_to_rear: f64, cg_height: f64) -> Self {
        let cg = Vector3::new(cg_to_rear, 0.0, cg_height);
        let pose =
            |s: &Surface| Isometry3::from_parts(Translation3::from(s.center - cg), s.rotation);
        BodyContacts {
            ellipsoids: data
                .surfaces
                .iter()
                .map(|s| Ellipsoid::new(s.semi_axes, pose(s)))
                .collect(),
            groups: data.surfaces.iter().map(|s| s.group).collect(),
            laws: data.laws.clone(),
            law_of: data.surfaces.iter().map(|s| s.law).collect(),
        }
    }

    /// The law of contact `i`.
    pub fn law(&self, i: usize) -> &ContactLaw {
        &self.laws[self.law_of[i]]
    }

    /// The lowest point of every surface with the CG at height `z` and the
    /// body at `rot` (world ← body).
    pub fn lowest(&self, z: f64, rot: &Matrix3<f64>) -> impl Iterator<Item = Lowest> + '_ {
        let down = rot.transpose() * Vector3::new(0.0, 0.0, -1.0);
        let rot = *rot;
        self.ellipsoids.iter().map(move |e| {
            let lever = rot * e.support_point(&down).coords;
            Lowest {
                lever,
                depth: -(z + lever.z),
            }
        })
    }

    /// Forces at CG height `z`, orientation `rot`, CG velocity `vel` (world)
    /// and angular velocity `omega` (world), after `history` (one per
    /// contact, or empty: every contact fresh).
    pub fn loads(
        &self,
        z: f64,
        rot: &Matrix3<f64>,
        vel: &Vector3<f64>,
        omega: &Vector3<f64>,
        history: &[History],
    ) -> BodyLoads {
        let mut out = BodyLoads::default();
        for (i, p) in self.lowest(z, rot).enumerate() {
            if p.depth <= 0.0 {
                continue;
            }
            let law = self.law(i);
            let h = history.get(i).copied().unwrap_or_default();
            let v = vel + omega.cross(&p.lever);
            let elastic = law.elastic(p.depth, &h);
            let normal = law.normal_force(elastic, p.depth, -v.z);
            if normal <= 0.0 {
                continue;
            }
            let slip = Vector3::new(v.x, v.y, 0.0);
            let friction =
                -slip * (law.friction * normal / slip.norm().max(SLIP_REGULARISATION_M_S));
            let f = friction + Vector3::new(0.0, 0.0, normal);
            out.force += f;
            out.moment += p.lever.cross(&f);
            let g = Group::ALL
                .iter()
                .position(|g| *g == self.groups[i])
                .unwrap_or(0);
            out.normal_n[g] += normal;
        }
        out
    }

    /// The history after a step ending at CG height `z` and orientation
    /// `rot`: a contact off the road starts afresh; one on it moves to its
    /// deflection and the elastic force there.
    pub fn advance(&self, z: f64, rot: &Matrix3<f64>, history: &mut Vec<History>) {
        history.resize(self.ellipsoids.len(), History::default());
        for (i, p) in self.lowest(z, rot).enumerate() {
            history[i] = if p.depth > 0.0 {
                let force = self.law(i).elastic(p.depth, &history[i]);
                History {
                    deflection: p.depth,
                    force,
                    ..History::default()
                }
            } else {
                History::default()
            };
        }
    }

    /// Energy the contacts would give back if unloaded now, J.
    pub fn stored_energy(&self, z: f64, rot: &Matrix3<f64>, history: &[History]) -> f64 {
        self.lowest(z, rot)
            .enumerate()
            .filter(|(_, p)| p.depth > 0.0)
            .map(|(i, p)| {
                let law = self.law(i);
                let h = history.get(i).copied().unwrap_or_default();
                law.stored_energy(p.depth, law.elastic(p.depth, &h))
            })
            .sum()
    }
}
