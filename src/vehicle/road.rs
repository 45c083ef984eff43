//! The road as a height field: level, with one rectangular pothole placed
//! on a rear wheel's path, or with a kerb: a straight step up of height h
//! beside the path, whose vertical face stops a tyre sliding into it (a
//! tripped rollover). The tyres are point followers: a corner's
//! compression is measured from the road height under its contact point,
//! so a tyre drops into the hole the instant its contact point crosses the
//! edge — a real tyre envelops an edge over its contact patch (and bridges
//! a hole shorter than the patch), which this misses. A corner point past
//! the kerb's face is on the kerb's top if it lies closer to the top than
//! to the face, else against the face, which pushes it back horizontally
//! with a stiff, heavily damped spring. The body contacts
//! (src/vehicle/body_contact.rs) see the level road.

use super::body::orientation;
use super::error::VehicleError;
use super::run::Run;
use nalgebra::{Vector2, Vector3};

/// Which rear wheel's path the pothole lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The rear wheel on the inside of the first steer.
    Inner,
    Outer,
}

/// A pothole as asked for: relative to a wheel's path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PotholeSpec {
    pub depth_m: f64,
    /// Across the path, m.
    pub width_m: f64,
    /// Along the path, m.
    pub length_m: f64,
    pub side: Side,
    /// Distance the wheel travels before it reaches the near edge, m (None:
    /// where it is at the last steer knot, when the steer is at its hold).
    pub at_m: Option<f64>,
}

/// A pothole placed on the road: a rectangle (world frame) of depth `depth_m`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pothole {
    pub depth_m: f64,
    pub centre: Vector2<f64>,
    /// Unit vector along the path at the hole.
    pub along: Vector2<f64>,
    pub half_length_m: f64,
    pub half_width_m: f64,
    /// Distance the wheel travels to its near edge, m.
    pub at_m: f64,
}

/// Stiffness of a kerb's face against a tyre pressed sideways into it, N/m
/// [E, 1e5-4e5: the lateral stiffness of a small pneumatic tyre, its
/// sidewall and rim loaded against concrete, several times its
/// road-contact lateral stiffness].
pub const KERB_FACE_STIFFNESS_N_M: f64 = 2.0e5;
/// Damping of the kerb face, N·s/m [E: a tyre and rim striking a kerb
/// rebound little; ζ ≈ 5 on a 100-300 kg corner mass, so the contact is
/// over-damped and its restitution ≈ 1/(4ζ²) ≈ 1 %].
pub const KERB_FACE_DAMPING_N_S_M: f64 = 5.0e4;

/// A kerb: the road rises by `height_m` beyond the vertical face through
/// the horizontal line {p : normal·p = offset_m} (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kerb {
    pub height_m: f64,
    /// Horizontal unit normal of the face, pointing from the road into the kerb.
    pub normal: Vector2<f64>,
    pub offset_m: f64,
}

impl Kerb {
    /// The kerb of `--kerb HEIGHT@DISTANCE`: along the initial path (the
    /// world x axis, from the CG at y = 0), its face `distance_m` to the
    /// side `side` (+1 left, −1 right), checked: height above 0 and at most
    /// the wheel radius, the face outside the wheels (beyond `half_track_m`).
    pub fn beside_path(
        height_m: f64,
        distance_m: f64,
        side: f64,
        wheel_radius_m: f64,
        half_track_m: f64,
    ) -> Result<Self, VehicleError> {
        if !(height_m.is_finite() && height_m > 0.0 && height_m <= wheel_radius_m) {
            return Err(VehicleError::request(
                "kerb",
                height_m,
                format!(
                    "the height must be above 0 and at most the wheel radius {wheel_radius_m} m"
                ),
            ));
        }
        if !(distance_m.is_finite() && distance_m > half_track_m) {
            return Err(VehicleError::request(
                "kerb",
                distance_m,
                format!(
                    "the face must lie beyond the rear wheels, more than the half-track {half_track_m} m from the path"
                ),
            ));
        }
        Ok(Kerb {
            height_m,
            normal: Vector2::new(0.0, side.signum()),
            offset_m: distance_m,
        })
    }
}

/// The road under a corner point: its height there (m) and, if the point
/// is pressed into a kerb's face, the face's normal (world, horizontal,
/// into the kerb) and the point's depth past it (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ground {
    pub z: f64,
    pub face: Option<(Vector3<f64>, f64)>,
}

/// The road surface.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Road {
    #[default]
    Level,
    Pothole(Pothole),
    Kerb(Kerb),
}

impl Road {
    /// The road under the corner point `p` (world): past a kerb's face the
    /// point is on the top when nearer the top than the face, else against
    /// the face (the road under it still at 0).
    pub fn under(&self, p: &Vector3<f64>) -> Ground {
        match self {
            Road::Kerb(k) => {
                let past = k.normal.dot(&Vector2::new(p.x, p.y)) - k.offset_m;
                let below_top = k.height_m - p.z;
                if past <= 0.0 {
                    Ground { z: 0.0, face: None }
                } else if below_top <= past {
                    Ground {
                        z: k.height_m,
                        face: None,
                    }
                } else {
                    let n = Vector3::new(k.normal.x, k.normal.y, 0.0);
                    Ground {
                        z: 0.0,
                        face: Some((n, past)),
                    }
                }
            }
            _ => Ground {
                z: self.height(p.x, p.y),
                face: None,
            },
        }
    }

    /// Height of the road at world (x, y), m (a kerb's top beyond its face).
    pub fn height(&self, x: f64, y: f64) -> f64 {
        match self {
            Road::Level => 0.0,
            Road::Kerb(k) => {
                if k.normal.dot(&Vector2::new(x, y)) > k.offset_m {
                    k.height_m
                } else {
                    0.0
                }
            }
            Road::Pothole(p) => {
                let r = Vector2::new(x, y) - p.centre;
                let u = r.dot(&p.along);
                let v = r.perp(&p.along);
                if u.abs() <= p.half_length_m && v.abs() <= p.half_width_m {
                    -p.depth_m
                } else {
                    0.0
                }
            }
        }
    }
}

impl PotholeSpec {
    /// Checks the sizes: depth from 0 to the wheel radius, width and length
    /// above 0, position at or after 0 (each a one-line error).
    pub fn check(&self, wheel_radius_m: f64) -> Result<(), VehicleError> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !(ok(self.depth_m) && self.depth_m <= wheel_radius_m) {
            return Err(VehicleError::request(
                "pothole",
                self.depth_m,
                format!(
                    "the depth must be above 0 and at most the wheel radius {wheel_radius_m} m"
                ),
            ));
        }
        for (field, v) in [
            ("pothole-width", self.width_m),
            ("pothole-length", self.length_m),
        ] {
            if !ok(v) {
                return Err(VehicleError::request(field, v, "must be above 0 m"));
            }
        }
        match self.at_m {
            Some(a) if !(a.is_finite() && a >= 0.0) => Err(VehicleError::request(
                "pothole-at",
                a,
                "the distance along the wheel's path must be at or after 0 m",
            )),
            _ => Ok(()),
        }
    }

    /// The pothole on the path that wheel `corner` (body-fixed contact point)
    /// follows in `run` (on the level road), its near edge `at_m` along it
    /// or, by default, where the wheel is at `default_s`; the hole lies
    /// along the path's direction there.
    pub fn place(
        &self,
        run: &Run,
        corner: &Vector3<f64>,
        default_s: f64,
    ) -> Result<Pothole, VehicleError> {
        let path: Vec<(f64, Vector2<f64>)> = run
            .samples
            .iter()
            .map(|s| {
                let p = Vector3::new(s.state[0], s.state[1], s.state[2])
                    + orientation(&s.state) * corner;
                (s.t, Vector2::new(p.x, p.y))
            })
            .collect();
        let mut travelled = vec![0.0];
        for w in path.windows(2) {
            travelled.push(travelled[travelled.len() - 1] + (w[1].1 - w[0].1).norm());
        }
        let total = travelled[travelled.len() - 1];
        let at = match self.at_m {
            Some(a) => a,
            None => {
                let i = path
                    .iter()
                    .position(|&(t, _)| t >= default_s)
                    .unwrap_or(path.len() - 1);
                travelled[i]
            }
        };
        let i = travelled.iter().position(|&s| s > at + self.length_m);
        let Some(i) = i.filter(|&i| i > 0) else {
            return Err(VehicleError::request(
                "pothole-at",
                at,
                format!("off the road: the wheel's path is {total:.1} m long"),
            ));
        };
        let j = travelled.iter().position(|&s| s > at).unwrap_or(i).max(1);
        let f = (at - travelled[j - 1]) / (travelled[j] - travelled[j - 1]);
        let near = path[j - 1].1 + (path[j].1 - path[j - 1].1) * f;
        let along = (path[j].1 - path[j - 1].1).normalize();
        Ok(Pothole {
            depth_m: self.depth_m,
            centre: near + along * (self.length_m / 2.0),
            along,
            half_length_m: self.length_m / 2.0,
            half_width_m: self.width_m / 2.0,
            at_m: at,
        })
    }
}
