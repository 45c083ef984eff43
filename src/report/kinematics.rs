//! Kinematics snapshots: the world geometry of every contact surface, the
//! belt webbing and the position markers at regular instants of a run, which
//! surfaces touch at each (from the run's contact-force channels and the
//! geometry), and the "kinematics.png" filmstrip drawn from them.

use super::canvas::render_png;
use super::error::ReportError;
use super::kinematics_draw::{draw_filmstrip, Filmstrip};
use crate::assemble::System;
use crate::contact::geometry::{self, Ellipsoid, Plane, Surface, TriMeshSurface};
use crate::contact::set::{ContactModel, Frame, FrameMotion, Shape};
use crate::restraint::BeltModel;
use crate::sensors::{Marker, SensorKind};
use crate::simulate::{Channels, Observer};
use nalgebra::{Isometry3, Point3};
use std::path::Path;
use std::sync::Arc;

/// Interval between the snapshots a report records (the animation's frame
/// interval), s.
pub const SNAPSHOT_INTERVAL: f64 = 0.001;

/// Contact force above which a contact group counts as touching, N.
pub const TOUCH_N: f64 = 10.0;

/// A surface's geometry in world coordinates.
#[derive(Debug, Clone)]
pub enum WorldShape {
    Ellipsoid(Ellipsoid),
    Plane(Plane),
    /// A mesh (shared, in its own frame) and its world ← mesh pose.
    Mesh {
        mesh: Arc<TriMeshSurface>,
        pose: Isometry3<f64>,
    },
}

/// One surface at one instant.
#[derive(Debug, Clone)]
pub struct PlacedSurface {
    pub name: String,
    /// What carries it: world surfaces are drawn once, in grey.
    pub frame: Frame,
    pub shape: WorldShape,
    /// Whether it touches another surface at this instant (see [`Snapshot::mark_contacts`]).
    pub touching: bool,
}

/// What a recording looks at: the contact surfaces, the belts, the position
/// markers and the contact-force groups of a model.
#[derive(Debug, Clone, Copy)]
pub struct Scene<'a> {
    pub contact: &'a ContactModel,
    pub belts: &'a [BeltModel],
    pub system: Option<&'a System>,
}

impl<'a> Scene<'a> {
    /// Everything `system` shows.
    pub fn of(system: &'a System) -> Self {
        Scene {
            contact: &system.contact,
            belts: &system.belts,
            system: Some(system),
        }
    }

    /// Only the surfaces of `contact` (no belts, markers or groups).
    pub fn surfaces(contact: &'a ContactModel) -> Self {
        Scene {
            contact,
            belts: &[],
            system: None,
        }
    }

    /// Position sensors: (name, marker).
    fn markers(&self) -> impl Iterator<Item = (&'a str, &'a Marker)> {
        self.system.into_iter().flat_map(|s| {
            s.sensors.iter().filter_map(|s| match &s.kind {
                SensorKind::Position { marker } => Some((s.name.as_str(), marker)),
                _ => None,
            })
        })
    }

    /// Contact-force sensors: (name, pair indices).
    fn groups(&self) -> impl Iterator<Item = (&'a str, &'a [usize])> {
        self.system.into_iter().flat_map(|s| {
            s.sensors.iter().filter_map(|s| match &s.kind {
                SensorKind::ContactForce { pairs } => Some((s.name.as_str(), pairs.as_slice())),
                _ => None,
            })
        })
    }
}

/// Every contact surface, belt and marker of a model at time `time` (s).
#[derive(Debug, Clone)]
pub struct Snapshot {
    pub time: f64,
    pub surfaces: Vec<PlacedSurface>,
    /// The pose of each surface's frame (world ← frame), in surface order.
    pub frame_poses: Vec<Isometry3<f64>>,
    /// Each belt's webbing path, world points in routing order.
    pub belts: Vec<Vec<Point3<f64>>>,
    /// Each position sensor's world point: (sensor name, point).
    pub markers: Vec<(String, Point3<f64>)>,
}

fn pose_of(motion: &impl FrameMotion, frame: Frame) -> Isometry3<f64> {
    motion.pose(frame)
}

impl Snapshot {
    /// Places everything `scene` shows by the frame poses of `motion`.
    pub fn capture(scene: &Scene, motion: &impl FrameMotion, time: f64) -> Self {
        let frame_poses: Vec<Isometry3<f64>> = scene
            .contact
            .surfaces
            .iter()
            .map(|s| pose_of(motion, s.frame))
            .collect();
        let surfaces = scene
            .contact
            .surfaces
            .iter()
            .zip(&frame_poses)
            .map(|(s, pose)| {
                let shape = match &s.shape {
                    Shape::Plane(p) => WorldShape::Plane(p.transformed(pose)),
                    Shape::Ellipsoid { semi_axes, local } => {
                        WorldShape::Ellipsoid(Ellipsoid::new(*semi_axes, pose * local))
                    }
                    Shape::Mesh { mesh, local } => WorldShape::Mesh {
                        mesh: Arc::clone(mesh),
                        pose: pose * local,
                    },
                };
                PlacedSurface {
                    name: s.name.clone(),
                    frame: s.frame,
                    shape,
                    touching: false,
                }
            })
            .collect();
        let belts = scene
            .belts
            .iter()
            .map(|b| {
                b.points
                    .iter()
                    .map(|p| pose_of(motion, p.frame) * p.local)
                    .collect()
            })
            .collect();
        let markers = scene
            .markers()
            .map(|(name, m)| {
                let frame = m.body.map_or(Frame::World, Frame::Body);
                (name.to_string(), pose_of(motion, frame) * m.point)
            })
            .collect();
        Snapshot {
            time,
            surfaces,
            frame_poses,
            belts,
            markers,
        }
    }

    /// Marks the surfaces that touch: for every contact group whose force
    /// channel `<group>_f` exceeds [`TOUCH_N`] at this instant, the two
    /// surfaces of each of its pairs that overlap geometrically, except the
    /// pairs in `resting`. Returns the pairs found touching.
    pub fn mark_contacts(
        &mut self,
        scene: &Scene,
        channels: &Channels,
        resting: &[usize],
    ) -> Vec<usize> {
        let mut found = Vec::new();
        let Some(row) = row_at(channels, self.time) else {
            return found;
        };
        for (name, pairs) in scene.groups() {
            let column = format!("{name}_f (N)");
            let Some(k) = channels.names.iter().position(|n| *n == column) else {
                continue;
            };
            if !(row[k] > TOUCH_N) {
                continue;
            }
            for &p in pairs.iter().filter(|p| !resting.contains(p)) {
                let pair = &scene.contact.pairs[p];
                if self.overlap(pair.a, pair.b) {
                    self.surfaces[pair.a].touching = true;
                    self.surfaces[pair.b].touching = true;
                    found.push(p);
                }
            }
        }
        found
    }

    /// Whether ellipsoid surface `a` overlaps surface `b`.
    fn overlap(&self, a: usize, b: usize) -> bool {
        let WorldShape::Ellipsoid(ea) = &self.surfaces[a].shape else {
            return false;
        };
        let mut found = Vec::new();
        match &self.surfaces[b].shape {
            WorldShape::Plane(p) => geometry::contact(ea, Surface::Plane(p), &mut found),
            WorldShape::Mesh { mesh, pose } => {
                geometry::contact(ea, Surface::Mesh(mesh, pose), &mut found)
            }
            WorldShape::Ellipsoid(eb) => found.extend(geometry::ellipsoid_ellipsoid(ea, eb)),
        }
        found.iter().any(|c| c.depth > 0.0)
    }
}

/// The channel row whose time is nearest `t`.
fn row_at(channels: &Channels, t: f64) -> Option<&Vec<f64>> {
    let k = channels.rows.partition_point(|r| r[0] < t);
    let candidates = [k.checked_sub(1), Some(k)];
    candidates
        .into_iter()
        .flatten()
        .filter_map(|k| channels.rows.get(k))
        .min_by(|a, b| (a[0] - t).abs().total_cmp(&(b[0] - t).abs()))
}

/// An [`Observer`] that takes a [`Snapshot`] at 0, `interval`, 2·`interval`, …
/// (the first output sample at or after each).
#[derive(Debug)]
pub struct SnapshotRecorder<'a> {
    scene: Scene<'a>,
    interval: f64,
    snapshots: Vec<Snapshot>,
}

impl<'a> SnapshotRecorder<'a> {
    /// A recorder of `scene`, one snapshot per `interval` (s, > 0).
    pub fn new(scene: Scene<'a>, interval: f64) -> Self {
        SnapshotRecorder {
            scene,
            interval,
            snapshots: Vec::new(),
        }
    }

    /// The snapshots taken so far, in time order.
    pub fn snapshots(&self) -> &[Snapshot] {
        &self.snapshots
    }

    /// The snapshots with their touching surfaces marked from `channels`.
    /// Contacts already touching in the first snapshot (standing on the
    /// ground, sitting on the seat) are resting contacts and not marked.
    pub fn finish(self, channels: &Channels) -> Vec<Snapshot> {
        let scene = self.scene;
        let mut snapshots = self.snapshots;
        let resting = match snapshots.first() {
            Some(first) => first.clone().mark_contacts(&scene, channels, &[]),
            None => Vec::new(),
        };
        for s in &mut snapshots {
            s.mark_contacts(&scene, channels, &resting);
        }
        snapshots
    }
}

impl Observer for SnapshotRecorder<'_> {
    fn sample(&mut self, t: f64, frames: &impl FrameMotion) {
        let next = self.snapshots.len() as f64 * self.interval;
        // Tolerance for output times that are sums of rounded steps.
        if t >= next - 1e-9 * self.interval.max(1.0) {
            self.snapshots
                .push(Snapshot::capture(&self.scene, frames, t));
        }
    }
}

/// A labelled instant for the filmstrip, e.g. ("head impact", 0.0876).
pub type Event = (String, f64);

/// Writes `snapshots` to `path` as a PNG filmstrip, atomically: one small
/// panel per chosen instant (a fixed interval plus the `events`), side views
/// in one row and front views below, vehicle surfaces filled grey, bodies in
/// one colour, touching surfaces highlighted, belts drawn, times printed.
/// Returns the PNG bytes.
pub fn write_kinematics_png(
    path: &Path,
    snapshots: &[Snapshot],
    title: &str,
    events: &[Event],
) -> Result<Vec<u8>, ReportError> {
    let film = Filmstrip::choose(snapshots, events).map_err(|reason| ReportError::Data {
        path: path.to_path_buf(),
        title: title.into(),
        reason,
    })?;
    render_png(path, film.size(), |area| draw_filmstrip(area, title, &film))
}
