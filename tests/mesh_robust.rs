//! Facet contact on meshes as CAD and FE tools write them: the same ball
//! dropped on one flat surface — an analytic plane, an exact mesh, the mesh
//! written with 6 decimals, as float32 binary STL, folded 0.3° (a valley),
//! and landing on a vertex shared by 8 triangles — gives the plane's peak
//! force within 1 % and never rebounds with more energy than it arrived
//! with. The surface is tilted (not axis-aligned) so rounding matters.

mod common;
use common::*;

use nalgebra::{Rotation3, Vector3};

const M: f64 = 4.54;
const V: f64 = 2.0;
const R: f64 = 0.1;

/// World pose of the test surface: rotated about (1, 2, 3) by 0.37 rad,
/// origin at (0.3, −0.2, 0.5).
fn place(p: Vector3<f64>) -> Vector3<f64> {
    rotation() * p + Vector3::new(0.3, -0.2, 0.5)
}

fn rotation() -> Rotation3<f64> {
    Rotation3::from_axis_angle(
        &nalgebra::Unit::new_normalize(Vector3::new(1.0, 2.0, 3.0)),
        0.37,
    )
}

/// A 2 m × 2 m grid of 10 × 10 squares in its own x–y plane; `union_jack`
/// flips the diagonal of every other square so that vertices with i + j
/// even carry 8 triangles; `fold` lifts both halves by |x|·tan(fold/2).
fn grid(union_jack: bool, fold_deg: f64) -> (Vec<Vector3<f64>>, Vec<[usize; 3]>) {
    let n = 10;
    let rise = (fold_deg.to_radians() / 2.0).tan();
    let mut v = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (-1.0 + 0.2 * i as f64, -1.0 + 0.2 * j as f64);
            v.push(Vector3::new(x, y, x.abs() * rise));
        }
    }
    let mut t = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            let (b, c, d) = (a + 1, a + n + 2, a + n + 1);
            if union_jack && (i + j) % 2 == 1 {
                t.extend([[a, b, d], [b, c, d]]);
            } else {
                t.extend([[a, b, c], [a, c, d]]);
            }
        }
    }
    (v, t)
}

/// The grid placed in the world, as OBJ text with `decimals` (None: exact).
fn obj(mesh: &(Vec<Vector3<f64>>, Vec<[usize; 3]>), decimals: Option<usize>) -> String {
    let mut s = String::new();
    for p in &mesh.0 {
        let w = place(*p);
        s += &match decimals {
            Some(d) => format!("v {:.d$} {:.d$} {:.d$}\n", w.x, w.y, w.z),
            None => format!("v {} {} {}\n", w.x, w.y, w.z),
        };
    }
    for f in &mesh.1 {
        s += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    s
}

/// The grid placed in the world as binary STL (float32, as every binary STL is).
fn stl(mesh: &(Vec<Vector3<f64>>, Vec<[usize; 3]>)) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend((mesh.1.len() as u32).to_le_bytes());
    let n = rotation() * Vector3::z();
    for f in &mesh.1 {
        for x in [n.x, n.y, n.z] {
            b.extend((x as f32).to_le_bytes());
        }
        for &i in f {
            let w = place(mesh.0[i]);
            for x in [w.x, w.y, w.z] {
                b.extend((x as f32).to_le_bytes());
            }
        }
        b.extend(0u16.to_le_bytes());
    }
    b
}

/// Drops the ball at grid point (x, y) onto `surface`; returns the peak
/// contact force and the kinetic energy after the rebound.
fn drop_on(surface: &str, x: f64, y: f64) -> (f64, f64) {
    let n = rotation() * Vector3::z();
    let start = place(Vector3::new(x, y, R + 0.0005));
    let v = -n * V;
    let case = format!(
        "[simulation]\nend_time = 0.03\ntime_step = 1e-5\noutput_rate = 100000\ngravity = [0.0, 0.0, 0.0]\n\
         [[characteristic]]\nname = \"skin\"\nstiffness = 2.5e5\nhunt_crossley = 0.2\nmax_deflection = 0.05\n{surface}\n{}\n\
         [[contact]]\nname = \"floor\"\na = [\"ball\"]\nb = [\"ground\"]\n\
         [[sensor]]\nname = \"floor\"\nkind = \"contact_force\"\ncontact = \"floor\"\n",
        free_body("ball", M, start.into(), v.into(), R, Some("skin"))
    );
    let c = run(&case);
    let f = col(&c, "floor_f (N)");
    let ke = col(&c, "energy_kinetic (J)");
    (f.iter().fold(0.0, |m: f64, x| m.max(*x)), ke[ke.len() - 1])
}

fn mesh_surface(path: &std::path::Path) -> String {
    format!(
        "[[surface]]\nname = \"ground\"\nshape = \"mesh\"\nfile = \"{}\"\n",
        path.display()
    )
}

#[test]
fn one_flat_surface_gives_one_plane_force_however_it_is_written() {
    let n = rotation() * Vector3::z();
    let o = place(Vector3::zeros());
    let plane = format!(
        "[[surface]]\nname = \"ground\"\nshape = \"plane\"\npoint = [{}, {}, {}]\nnormal = [{}, {}, {}]\n",
        o.x, o.y, o.z, n.x, n.y, n.z
    );
    let (plane_peak, plane_ke) = drop_on(&plane, 0.07, 0.03);
    let arrival = 0.5 * M * V * V;
    assert!(
        plane_ke < arrival,
        "plane rebound {plane_ke} J of {arrival} J"
    );

    let dir = tempfile::tempdir().unwrap();
    let flat = grid(false, 0.0);
    let jack = grid(true, 0.0);
    let fold = grid(false, 0.3);
    let files: Vec<(&str, std::path::PathBuf, f64, f64)> = vec![
        (
            "exact mesh, in a face",
            write(dir.path(), "exact.obj", &obj(&flat, None)),
            0.07,
            0.03,
        ),
        (
            "exact mesh, on a diagonal",
            write(dir.path(), "exact2.obj", &obj(&flat, None)),
            0.1,
            0.1,
        ),
        (
            "6 decimals, on a vertex",
            write(dir.path(), "six.obj", &obj(&flat, Some(6))),
            0.2,
            0.4,
        ),
        (
            "6 decimals, on an edge",
            write(dir.path(), "six2.obj", &obj(&flat, Some(6))),
            0.1,
            0.05,
        ),
        (
            "float32 STL, on a vertex",
            {
                let p = dir.path().join("f32.stl");
                std::fs::write(&p, stl(&flat)).unwrap();
                p
            },
            0.2,
            0.4,
        ),
        (
            "0.3° concave fold, on the fold",
            write(dir.path(), "fold.obj", &obj(&fold, Some(6))),
            0.0,
            0.05,
        ),
        (
            "0.3° concave fold, beside it",
            write(dir.path(), "fold2.obj", &obj(&fold, Some(6))),
            0.004,
            0.05,
        ),
        (
            "vertex of 8 triangles",
            write(dir.path(), "jack.obj", &obj(&jack, Some(6))),
            0.0,
            0.0,
        ),
    ];
    for (what, path, x, y) in files {
        let (peak, ke) = drop_on(&mesh_surface(&path), x, y);
        // On the fold the surface there is 0.15° off the plane: the same law
        // within cos(0.15°) — far inside 1 %.
        assert!(
            (peak / plane_peak - 1.0).abs() < 1e-2,
            "{what}: peak {peak} N vs plane {plane_peak} N"
        );
        assert!(
            ke <= arrival,
            "{what}: rebound {ke} J above arrival {arrival} J"
        );
        assert!(
            (ke / plane_ke - 1.0).abs() < 2e-2,
            "{what}: rebound {ke} J vs plane {plane_ke} J"
        );
    }
}

/// The (0, 0) vertex of the union-jack grid carries 8 triangles, so the
/// last case above lands where 8 faces meet.
#[test]
fn the_union_jack_centre_has_eight_triangles() {
    let (v, t) = grid(true, 0.0);
    let centre = v.iter().position(|p| p.norm() < 1e-12).unwrap();
    assert_eq!(t.iter().filter(|f| f.contains(&centre)).count(), 8);
}

/// A ball (R = 50 mm) pressed 5 mm into the shipped shield mesh and slid at
/// 3 m/s across each of its near-flat concave edges (folds under 5°, where
/// the quads of the nose bend along their diagonals), sampled every 10 µs:
/// the normal force of a linear characteristic (∝ the contacts' summed
/// depth vectors) never steps by more than 2 % between samples.
#[test]
fn sliding_across_the_shield_s_concave_edges_is_smooth() {
    use injury_sim::contact::geometry::{ellipsoid_mesh, read_mesh, Ellipsoid, TriMeshSurface};
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};
    use std::collections::BTreeMap;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("vehicle_geometry/three_wheeler/shield.obj");
    let (points, tris) = read_mesh(&path).unwrap();
    let mesh = TriMeshSurface::new(&points, &tris).unwrap();
    let v = mesh.vertices();
    let normal = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| v[i as usize]);
        (b - a).cross(&(c - a)).normalize()
    };
    let mut by_edge = BTreeMap::new();
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            by_edge.insert((t[k], t[(k + 1) % 3]), f);
        }
    }
    let (r, press, step) = (0.05, 0.005, 3.0 * 1e-5);
    let mut tested = 0;
    for (&(a, b), &f) in &by_edge {
        let Some(&g) = by_edge.get(&(b, a)) else {
            continue;
        };
        let (n1, n2) = (normal(&tris[f]), normal(&tris[g]));
        let opposite = tris[g].iter().find(|&&i| i != a && i != b).unwrap();
        let concave = n1.dot(&(v[*opposite as usize] - v[a as usize])) > 1e-9;
        let angle = n1.dot(&n2).clamp(-1.0, 1.0).acos().to_degrees();
        if a > b || !concave || angle > 5.0 || angle < 1e-3 {
            continue;
        }
        let (pa, pb) = (v[a as usize], v[b as usize]);
        let n = (n1 + n2).normalize();
        let along = (pb - pa).normalize();
        let across = n.cross(&along);
        let mid = 0.5 * (pa + pb);
        let mut last: Option<f64> = None;
        let mut smooth = true;
        let mut worst = 0.0_f64;
        let mut out = Vec::new();
        for i in -1000..=1000 {
            let c = mid + across * (i as f64 * step) + n * (r - press);
            let e = Ellipsoid::new(
                Vector3::repeat(r),
                Isometry3::from_parts(Translation3::from(c), UnitQuaternion::identity()),
            );
            out.clear();
            ellipsoid_mesh(&e, &mesh, &Isometry3::identity(), &mut out);
            let force = out
                .iter()
                .map(|p| p.normal * p.depth)
                .sum::<Vector3<f64>>()
                .norm();
            if force < 0.5 * press {
                smooth = false; // off the mesh or onto another part: not this edge's test
                break;
            }
            if let Some(l) = last {
                worst = worst.max((force - l).abs() / l);
            }
            last = Some(force);
        }
        if smooth {
            tested += 1;
            assert!(
                worst <= 0.02,
                "edge {a}-{b} ({angle:.2}°): force step {:.1} %",
                100.0 * worst
            );
        }
    }
    println!("{tested} concave edges crossed");
    assert!(tested >= 4, "only {tested} concave edges tested");
}

/// A ball sliding in over a mesh's free edge with its underside already
/// 5 mm below the face: the contact appears at full depth, as no real one
/// does, and starts unloaded (the characteristic begins at that depth), so
/// the ball gains no energy (starting it on the loading curve instead, it
/// left with 23.56 J of the 20.43 J it came with). it

#[test]
fn a_contact_appearing_penetrated_creates_no_energy() {
    let dir = tempfile::tempdir().unwrap();
    let flat: String = {
        let (v, t) = grid(false, 0.0);
        let mut s = String::new();
        for p in &v {
            s += &format!("v {} {} {}\n", p.x, p.y, p.z);
        }
        for f in &t {
            s += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
        }
        s
    };
    let path = write(dir.path(), "flat.obj", &flat);
    let case = format!(
        "[simulation]\nend_time = 0.2\ntime_step = 1e-5\noutput_rate = 10000\ngravity = [0.0, 0.0, 0.0]\n\
         [[characteristic]]\nname = \"skin\"\nstiffness = 2.5e5\nmax_deflection = 0.05\n{}\n{}\n\
         [[contact]]\nname = \"floor\"\na = [\"ball\"]\nb = [\"ground\"]\n",
        mesh_surface(&path),
        free_body("ball", M, [-1.2, 0.0, R - 0.005], [3.0, 0.0, 0.0], R, Some("skin"))
    );
    let c = run(&case);
    let ke = col(&c, "energy_kinetic (J)");
    let x = col(&c, "ball_x (m)");
    assert!(x[x.len() - 1] > -0.7, "the ball went onto the mesh");
    let (first, last) = (ke[0], ke[ke.len() - 1]);
    assert!(
        last <= first * (1.0 + 1e-9),
        "kinetic energy {first} → {last} J"
    );
}
