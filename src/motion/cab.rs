//! A recorded 6-DOF vehicle motion (`motion.csv`, written by `injury-sim
//! manoeuvre`) that drives the cab of an occupant case: read, checked and
//! interpolated to any instant of the run.
//!
//! The file describes the motion of frame V (origin on the ground below the
//! rear axle, x forward, y left, z up, fixed to the vehicle body) in a world
//! frame with z up: orientation as a unit quaternion (body → world) and the
//! origin's velocity and (kinematic, gravity excluded) acceleration, the
//! angular velocity and angular acceleration, all in body axes.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::path::{Path, PathBuf};

/// Columns the occupant case reads, in the order [`Row`] holds them.
pub const READ_COLUMNS: [&str; 17] = [
    "time (s)",
    "qw",
    "qx",
    "qy",
    "qz",
    "ax (m/s2)",
    "ay (m/s2)",
    "az (m/s2)",
    "p (rad/s)",
    "q (rad/s)",
    "r (rad/s)",
    "p_dot (rad/s2)",
    "q_dot (rad/s2)",
    "r_dot (rad/s2)",
    "vx (m/s)",
    "vy (m/s)",
    "vz (m/s)",
];

/// A unit quaternion may be off unit length by this much (the file's
/// decimals), before it is normalised.
const UNIT_TOLERANCE: f64 = 1e-6;

/// Why a motion file cannot drive a run; one line naming file, column, row and value.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MotionError {
    #[error("{file}: cannot read the vehicle motion: {reason}")]
    Io { file: PathBuf, reason: String },
    #[error("{file}: column '{column}' is missing (a vehicle motion needs {needs})")]
    MissingColumn {
        file: PathBuf,
        column: String,
        needs: String,
    },
    #[error("{file}: row {row}, column '{column}' = {value}: {reason}")]
    Value {
        file: PathBuf,
        row: usize,
        column: String,
        value: String,
        reason: String,
    },
    #[error(
        "{file}: the motion covers {first} to {last} s but the occupant run needs {from} to {to} s"
    )]
    Coverage {
        file: PathBuf,
        first: f64,
        last: f64,
        from: f64,
        to: f64,
    },
}

/// The cab's motion at one instant, in cab (body) axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CabSample {
    /// Body → world rotation.
    pub rotation: UnitQuaternion<f64>,
    /// Kinematic acceleration of frame V's origin, m/s².
    pub acceleration: Vector3<f64>,
    /// Angular velocity Ω, rad/s.
    pub omega: Vector3<f64>,
    /// Angular acceleration Ω̇, rad/s².
    pub omega_dot: Vector3<f64>,
    /// Velocity of frame V's origin, m/s.
    pub velocity: Vector3<f64>,
}

impl CabSample {
    /// Gravity `g_world` (world axes) seen in cab axes.
    pub fn gravity(&self, g_world: &Vector3<f64>) -> Vector3<f64> {
        self.rotation.inverse_transform_vector(g_world)
    }

    /// Acceleration relative to the cab (Ω̇×p + Ω×(Ω×p) + 2Ω×u) that turns
    /// the acceleration of a point at `p` moving at `u` relative to the
    /// cab into its acceleration relative to a frame translating with V.
    pub fn transport(&self, p: &Vector3<f64>, u: &Vector3<f64>) -> Vector3<f64> {
        let w = &self.omega;
        self.omega_dot.cross(p) + w.cross(&w.cross(p)) + 2.0 * w.cross(u)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Row {
    t: f64,
    rotation: UnitQuaternion<f64>,
    acceleration: Vector3<f64>,
    omega: Vector3<f64>,
    omega_dot: Vector3<f64>,
    velocity: Vector3<f64>,
}

/// A recorded vehicle motion, with the motion time at the run's t = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct CabMotion {
    pub source: PathBuf,
    /// Motion time at the occupant run's t = 0, s.
    pub start: f64,
    /// Gravity in world axes, m/s² (the case's gravity: the run sees it rotated into the cab).
    pub gravity: Vector3<f64>,
    rows: Vec<Row>,
}

impl CabMotion {
    /// Reads `path`; `start` is the motion time at the run's t = 0 (None:
    /// the file's first time).
    pub fn read(
        path: &Path,
        start: Option<f64>,
        gravity: Vector3<f64>,
    ) -> Result<Self, MotionError> {
        let file = || path.to_path_buf();
        let io = |e: &dyn std::fmt::Display| MotionError::Io {
            file: file(),
            reason: e.to_string(),
        };
        let mut reader = csv::Reader::from_path(path).map_err(|e| io(&e))?;
        let headers = reader.headers().map_err(|e| io(&e))?.clone();
        let index: Vec<usize> = READ_COLUMNS
            .iter()
            .map(|c| {
                headers.iter().position(|h| h.trim() == *c).ok_or_else(|| {
                    MotionError::MissingColumn {
                        file: file(),
                        column: c.to_string(),
                        needs: READ_COLUMNS.join(", "),
                    }
                })
            })
            .collect::<Result<_, _>>()?;
        let mut rows: Vec<Row> = Vec::new();
        for (k, record) in reader.records().enumerate() {
            // Row numbers as a person counts lines: the header is line 1.
            let line = k + 2;
            let record = record.map_err(|e| io(&e))?;
            let bad = |c: usize, value: &str, reason: &str| MotionError::Value {
                file: file(),
                row: line,
                column: READ_COLUMNS[c].into(),
                value: value.into(),
                reason: reason.into(),
            };
            let mut v = [0.0; READ_COLUMNS.len()];
            for (c, &i) in index.iter().enumerate() {
                let text = record.get(i).unwrap_or("").trim();
                v[c] = text
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| bad(c, text, "not a finite number"))?;
            }
            if let Some(prev) = rows.last() {
                if v[0] <= prev.t {
                    return Err(bad(0, &v[0].to_string(), "time must increase row by row"));
                }
            }
            let q = Quaternion::new(v[1], v[2], v[3], v[4]);
            if (q.norm() - 1.0).abs() > UNIT_TOLERANCE {
                return Err(bad(
                    1,
                    &format!("[{}, {}, {}, {}]", v[1], v[2], v[3], v[4]),
                    &format!(
                        "the quaternion (qw, qx, qy, qz) has length {}, not 1",
                        q.norm()
                    ),
                ));
            }
            let vec = |a: usize| Vector3::new(v[a], v[a + 1], v[a + 2]);
            rows.push(Row {
                t: v[0],
                rotation: UnitQuaternion::new_normalize(q),
                acceleration: vec(5),
                omega: vec(8),
                omega_dot: vec(11),
                velocity: vec(14),
            });
        }
        if rows.len() < 2 {
            return Err(io(&"it needs at least two rows"));
        }
        Ok(CabMotion {
            source: file(),
            start: start.unwrap_or(rows[0].t),
            gravity,
            rows,
        })
    }

    /// Checks that the motion covers the run from t = 0 to `end_time`.
    pub fn covers(&self, end_time: f64) -> Result<(), MotionError> {
        let (first, last) = (self.rows[0].t, self.rows[self.rows.len() - 1].t);
        let (from, to) = (self.start, self.start + end_time);
        // Times are written to the nanosecond.
        if from < first - 1e-9 || to > last + 1e-9 {
            return Err(MotionError::Coverage {
                file: self.source.clone(),
                first,
                last,
                from,
                to,
            });
        }
        Ok(())
    }

    /// The cab's motion at run time `t`: linear between the rows (the
    /// rotation by normalised linear interpolation of the quaternions).
    pub fn at(&self, t: f64) -> CabSample {
        let tm = self.start + t;
        let i = self.rows.partition_point(|r| r.t <= tm);
        let (a, b) = match i {
            0 => (self.rows[0], self.rows[0]),
            i if i == self.rows.len() => (self.rows[i - 1], self.rows[i - 1]),
            i => (self.rows[i - 1], self.rows[i]),
        };
        let s = if b.t > a.t {
            (tm - a.t) / (b.t - a.t)
        } else {
            0.0
        };
        let lerp = |x: Vector3<f64>, y: Vector3<f64>| x + (y - x) * s;
        CabSample {
            rotation: a.rotation.nlerp(&b.rotation, s),
            acceleration: lerp(a.acceleration, b.acceleration),
            omega: lerp(a.omega, b.omega),
            omega_dot: lerp(a.omega_dot, b.omega_dot),
            velocity: lerp(a.velocity, b.velocity),
        }
    }

    /// The uniform part of the frame's inertial field, expressed as a
    /// vehicle acceleration (field = case gravity − this): the origin's
    /// acceleration plus the change of gravity as the cab turns.
    pub fn pulse(&self, s: &CabSample) -> Vector3<f64> {
        s.acceleration + self.gravity - s.gravity(&self.gravity)
    }

    /// The roll angle (ZYX, rad) at run time `t`.
    pub fn roll(&self, t: f64) -> f64 {
        self.at(t).rotation.euler_angles().0
    }
}
