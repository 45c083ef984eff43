//! Pair sleeping is exact: no contact starts later than a query of every
//! pair at every step would find it. Tumbling, accelerating ellipsoids
//! meet a ground plane, a rectangle and a mesh on a translating frame, the
//! same on a turning frame, and a spinning ellipsoid; each step the contact
//! set (with its broad phase) runs beside a brute-force query of every
//! pair on freshly placed geometry, and the first step of contact must
//! agree for every pair — while most pairs are not queried.

use injury_sim::contact::characteristic::{constant, ContactLaw, Side};
use injury_sim::contact::geometry::{self, Ellipsoid, Plane, Surface, TriMeshSurface};
use injury_sim::contact::set::{
    ContactModel, ContactState, Frame, FrameMotion, PairModel, Shape, SurfaceModel,
};
use injury_sim::curve::Curve;
use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3, Vector6};
use std::sync::Arc;

const DT: f64 = 1e-4;
const STEPS: usize = 6000;

/// A rigid motion: centre `c0 + v t + a t²/2`, turning about a fixed
/// axis by `w t + al t²/2`.
#[derive(Clone, Copy)]
struct Path {
    c0: [f64; 3],
    v: [f64; 3],
    a: [f64; 3],
    axis: [f64; 3],
    w: f64,
    al: f64,
}

impl Path {
    fn pose(&self, t: f64) -> Isometry3<f64> {
        let c = Vector3::from(self.c0)
            + Vector3::from(self.v) * t
            + Vector3::from(self.a) * t * t / 2.0;
        let axis = Unit::new_normalize(Vector3::from(self.axis));
        let angle = self.w * t + self.al * t * t / 2.0;
        Isometry3::from_parts(
            Translation3::from(c),
            UnitQuaternion::from_axis_angle(&axis, angle),
        )
    }

    /// Spatial velocity about the world origin (angular, linear).
    fn velocity(&self, t: f64) -> Vector6<f64> {
        let c = self.pose(t).translation.vector;
        let dc = Vector3::from(self.v) + Vector3::from(self.a) * t;
        let w = Vector3::from(self.axis).normalize() * (self.w + self.al * t);
        let o = dc - w.cross(&c);
        Vector6::new(w.x, w.y, w.z, o.x, o.y, o.z)
    }
}

struct Scripted<'a> {
    bodies: &'a [Path],
    kinematic: &'a [Path],
    t: f64,
}

impl FrameMotion for Scripted<'_> {
    fn pose(&self, frame: Frame) -> Isometry3<f64> {
        match frame {
            Frame::World => Isometry3::identity(),
            Frame::Body(b) => self.bodies[b].pose(self.t),
            Frame::Kinematic(k) => self.kinematic[k].pose(self.t),
        }
    }
    fn velocity(&self, frame: Frame) -> Vector6<f64> {
        match frame {
            Frame::World => Vector6::zeros(),
            Frame::Body(b) => self.bodies[b].velocity(self.t),
            Frame::Kinematic(k) => self.kinematic[k].velocity(self.t),
        }
    }
}

type Row = ([f64; 3], [f64; 3], [f64; 3], [f64; 3], f64, f64);

fn paths(rows: &[Row]) -> Vec<Path> {
    rows.iter()
        .map(|&(c0, v, a, axis, w, al)| Path {
            c0,
            v,
            a,
            axis,
            w,
            al,
        })
        .collect()
}

fn law() -> Arc<ContactLaw> {
    Arc::new(ContactLaw::from_side(&Side {
        loading: Curve::new(&[[0.0, 0.0], [1.0, 1e5]]),
        unloading: None,
        hunt_crossley: constant(0.0),
        friction: 0.3,
        max_deflection: 1.0,
        bottom_out: None,
        hysteresis_slope: None,
        fracture: None,
        table_end: 1.0,
    }))
}

/// A 0.4 m square of two triangles facing +z at height 0.3 m, y 0.6-1.0 m
/// (its frame's coordinates).
fn tile() -> Arc<TriMeshSurface> {
    let v = [
        [-0.2, 0.6, 0.3],
        [0.2, 0.6, 0.3],
        [0.2, 1.0, 0.3],
        [-0.2, 1.0, 0.3],
    ]
    .map(Point3::from);
    Arc::new(TriMeshSurface::new(&v, &[[0, 1, 2], [0, 2, 3]]).unwrap())
}

/// The scene: six tumbling ellipsoids (side A) on bodies 0-5, each
/// prescribed to meet a surface (side B) at changing speed — the ground,
/// the spinning ellipsoid on body 6, and a face and a tile on a braking
/// vehicle front (kinematic 0, translating) and on a frame that also turns
/// (kinematic 1).
fn scene() -> (ContactModel, Vec<Path>, Vec<Path>) {
    let g = -9.81;
    // Centre, velocity, acceleration, rotation axis, rate and its change.
    #[rustfmt::skip]
    let bodies = paths(&[
        ([0.0, 0.0, 0.6], [0.4, 0.0, -0.5], [0.0, 0.0, g], [1.0, 0.2, 0.0], 3.0, 4.0),
        ([0.3, 0.02, 0.9], [0.0, 0.0, 0.0], [0.0, 0.0, g], [0.0, 1.0, 0.3], -5.0, 2.0),
        ([-0.4, 0.0, 0.5], [-0.2, 0.0, 0.0], [0.3, 0.0, 0.0], [0.3, 0.3, 1.0], 8.0, -3.0),
        ([-0.4, 0.8, 1.2], [0.0, 0.0, -1.0], [0.0, 0.0, -6.0], [1.0, 0.0, 1.0], 1.0, 10.0),
        ([0.5, -0.2, 0.55], [0.1, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 1.0, 1.0], -4.0, 6.0),
        ([0.3, 0.8, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, g], [1.0, 1.0, 0.0], 2.0, 0.0),
        ([0.3, 0.0, 0.35], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 6.0, 0.0),
    ]);
    #[rustfmt::skip]
    let kinematic = paths(&[
        ([-1.2, 0.0, 0.0], [3.0, 0.0, 0.0], [-4.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.0, 0.0),
        ([0.9, 0.0, 0.1], [-2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.8, 0.0),
    ]);
    let ellipsoid = |name: &str, body: usize, semi: [f64; 3]| SurfaceModel {
        name: name.into(),
        frame: Frame::Body(body),
        shape: Shape::Ellipsoid {
            semi_axes: Vector3::from(semi),
            local: Isometry3::identity(),
        },
    };
    let mut surfaces = vec![
        ellipsoid("a0", 0, [0.05, 0.08, 0.15]),
        ellipsoid("a1", 1, [0.1, 0.1, 0.1]),
        ellipsoid("a2", 2, [0.04, 0.04, 0.2]),
        ellipsoid("a3", 3, [0.12, 0.07, 0.09]),
        ellipsoid("a4", 4, [0.06, 0.1, 0.08]),
        ellipsoid("a5", 5, [0.08, 0.07, 0.08]),
        SurfaceModel {
            name: "ground".into(),
            frame: Frame::World,
            shape: Shape::Plane(Plane::infinite(Point3::origin(), Vector3::z_axis())),
        },
        ellipsoid("spinner", 6, [0.15, 0.05, 0.05]),
    ];
    for (k, facing) in [(0, 1.0), (1, -1.0)] {
        let normal = Unit::new_normalize(Vector3::x() * facing);
        surfaces.push(SurfaceModel {
            name: format!("face{k}"),
            frame: Frame::Kinematic(k),
            shape: Shape::Plane(
                Plane::rectangle(Point3::new(0.0, 0.0, 0.5), normal, Vector3::y(), 0.5, 0.3)
                    .unwrap(),
            ),
        });
        surfaces.push(SurfaceModel {
            name: format!("tile{k}"),
            frame: Frame::Kinematic(k),
            shape: Shape::Mesh {
                mesh: tile(),
                local: Isometry3::identity(),
            },
        });
    }
    let law = law();
    let pairs = (0..6)
        .flat_map(|a| (6..surfaces.len()).map(move |b| (a, b)))
        .map(|(a, b)| PairModel {
            a,
            b,
            law: law.clone(),
            group: 0,
        })
        .collect();
    let model = ContactModel {
        time_step: DT,
        surfaces,
        pairs,
        groups: vec!["all".into()],
    };
    (model, bodies, kinematic)
}

/// Whether the narrow phase finds pair `k` in contact, on geometry placed
/// afresh (no broad phase, no history).
fn touching(model: &ContactModel, k: usize, motion: &Scripted) -> bool {
    let pair = &model.pairs[k];
    let ea = model.ellipsoid(pair.a, motion);
    let sb = &model.surfaces[pair.b];
    let pose = motion.pose(sb.frame);
    let mut found = Vec::new();
    match &sb.shape {
        Shape::Plane(p) => {
            geometry::contact(&ea, Surface::Plane(&p.transformed(&pose)), &mut found)
        }
        Shape::Ellipsoid { semi_axes, local } => {
            let eb = Ellipsoid::new(*semi_axes, pose * local);
            geometry::contact(&ea, Surface::Ellipsoid(&eb), &mut found)
        }
        Shape::Mesh { mesh, local } => {
            geometry::contact(&ea, Surface::Mesh(mesh, &(pose * local)), &mut found)
        }
    }
    !found.is_empty()
}

#[test]
fn no_contact_starts_late_and_most_pairs_sleep() {
    let (model, bodies, kinematic) = scene();
    let n = model.pairs.len();
    let mut state = ContactState::new(&model);
    let mut f = vec![Vector6::zeros(); bodies.len()];
    let (mut first_brute, mut first_set) = (vec![None; n], vec![None; n]);
    let mut queried = 0;
    for step in 0..STEPS {
        let motion = Scripted {
            bodies: &bodies,
            kinematic: &kinematic,
            t: step as f64 * DT,
        };
        f.iter_mut().for_each(|x| x.fill(0.0));
        model.apply(&motion, &mut state, &mut f).unwrap();
        queried += state.queried();
        for k in 0..n {
            if first_brute[k].is_none() && touching(&model, k, &motion) {
                first_brute[k] = Some(step);
            }
            if first_set[k].is_none() && state.pair_force[k] != Vector3::zeros() {
                first_set[k] = Some(step);
            }
        }
    }
    let names = |k: usize| {
        let p = &model.pairs[k];
        format!(
            "{} / {}",
            model.surfaces[p.a].name, model.surfaces[p.b].name
        )
    };
    for k in 0..n {
        assert_eq!(
            first_set[k],
            first_brute[k],
            "first contact step of {}",
            names(k)
        );
    }
    // The scene must test onsets of every kind of side B: the ground, the
    // spinner, and a face and a tile on each moving frame.
    for b in ["ground", "spinner", "face0", "tile0", "face1", "tile1"] {
        let met = (0..n)
            .filter(|&k| first_brute[k].is_some() && names(k).ends_with(b))
            .count();
        let onsets: Vec<_> = (0..n).map(|k| (names(k), first_brute[k])).collect();
        assert!(met >= 1, "no ellipsoid meets {b}: {onsets:?}");
    }
    // Sleeping must do its job: well under half the pair queries of a
    // brute-force step loop.
    let share = queried as f64 / (n * STEPS) as f64;
    assert!(share < 0.5, "{:.1} % of pair steps queried", share * 100.0);
}
