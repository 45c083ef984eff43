//! The vehicle's 6-DOF motion handed to an occupant case: `motion.csv` (and
//! its `motion.json` column sidecar) at the run's output rate, and the state
//! at one instant (`--state-at`) as a TOML table an occupant case includes.
//!
//! The reference point is frame V's origin (on the ground below the rear
//! axle at rest, fixed to the body; x forward, y left, z up), the frame the
//! cab interior is drawn in, so the occupant case needs no transform: the
//! body's CG lies at `cg_in_v` in frame V.

use super::body::{orientation, State};
use super::run::{Run, Sample};
use crate::report::{exact_time, write_atomically, write_channels, ReportError};
use crate::simulate::Channels;
use nalgebra::{UnitQuaternion, Vector3};
use std::fmt::Write;
use std::path::Path;

/// motion.csv's columns with their meaning.
const COLUMNS: [(&str, &str); 23] = [
    ("time (s)", "manoeuvre time"),
    ("x (m)", "frame V origin, world axes (z up, road at z = 0)"),
    ("y (m)", "frame V origin, world axes"),
    ("z (m)", "frame V origin, world axes"),
    ("roll (rad)", "ZYX Euler angles of body axes in world: R = Rz(yaw) Ry(pitch) Rx(roll)"),
    ("pitch (rad)", "ZYX Euler angle"),
    ("yaw (rad)", "ZYX Euler angle"),
    ("qw", "unit quaternion body -> world (scalar first); the same rotation as roll, pitch, yaw"),
    ("qx", "unit quaternion"),
    ("qy", "unit quaternion"),
    ("qz", "unit quaternion"),
    ("vx (m/s)", "velocity of frame V's origin, body axes"),
    ("vy (m/s)", "velocity of frame V's origin, body axes"),
    ("vz (m/s)", "velocity of frame V's origin, body axes"),
    ("p (rad/s)", "angular velocity, body axes"),
    ("q (rad/s)", "angular velocity, body axes"),
    ("r (rad/s)", "angular velocity, body axes"),
    ("ax (m/s2)", "kinematic acceleration of frame V's origin (second derivative of its position, gravity not included), body axes"),
    ("ay (m/s2)", "as ax"),
    ("az (m/s2)", "as ax"),
    ("p_dot (rad/s2)", "angular acceleration, body axes"),
    ("q_dot (rad/s2)", "angular acceleration, body axes"),
    ("r_dot (rad/s2)", "angular acceleration, body axes"),
];

/// Frame V's origin motion at one state: position (world), rotation,
/// velocity, angular velocity (body axes).
fn origin(
    y: &State,
    cg_in_v: &Vector3<f64>,
) -> (
    Vector3<f64>,
    UnitQuaternion<f64>,
    Vector3<f64>,
    Vector3<f64>,
) {
    let rot = orientation(y);
    let d = -cg_in_v;
    let w = Vector3::new(y[10], y[11], y[12]);
    let position = Vector3::new(y[0], y[1], y[2]) + rot * d;
    let velocity = rot.inverse_transform_vector(&Vector3::new(y[7], y[8], y[9])) + w.cross(&d);
    (position, rot, velocity, w)
}

fn row(s: &Sample, cg_in_v: &Vector3<f64>) -> Vec<f64> {
    let (x, rot, v, w) = origin(&s.state, cg_in_v);
    let d = -cg_in_v;
    let wd = Vector3::new(s.rates.dy[10], s.rates.dy[11], s.rates.dy[12]);
    let a_cg = Vector3::new(s.rates.dy[7], s.rates.dy[8], s.rates.dy[9]);
    let a = rot.inverse_transform_vector(&a_cg) + wd.cross(&d) + w.cross(&w.cross(&d));
    let (roll, pitch, yaw) = rot.euler_angles();
    let q = rot.quaternion();
    let mut r = vec![s.t, x.x, x.y, x.z, roll, pitch, yaw, q.w, q.i, q.j, q.k];
    r.extend(v.iter().chain(w.iter()).chain(a.iter()).chain(wd.iter()));
    r
}

/// Writes `motion.csv` and `motion.json` of `run` into `dir`; the CG lies
/// at `cg_in_v` in frame V.
pub fn write_motion(dir: &Path, run: &Run, cg_in_v: &Vector3<f64>) -> Result<(), ReportError> {
    let channels = Channels {
        names: COLUMNS.iter().map(|(n, _)| n.to_string()).collect(),
        rows: run.samples.iter().map(|s| row(s, cg_in_v)).collect(),
        settled: None,
        peaks: Default::default(),
    };
    let path = dir.join("motion.csv");
    write_channels(&path, &channels).map_err(|e| ReportError::io(&path, e))?;
    let json = serde_json::json!({
        "file": "motion.csv",
        "reference_point": "origin of frame V: on the ground below the rear axle with the vehicle at rest and level, fixed to the body; x forward, y left, z up (the frame of vehicle_geometry/three_wheeler/interior.toml)",
        "cg_in_frame_v_m": [cg_in_v.x, cg_in_v.y, cg_in_v.z],
        "world": "x, y on the road (x the entrance heading), z up, gravity along -z",
        "rows": "one per recorded sample of the run (integration.record_interval_s) plus the last instant; times exact",
        "columns": COLUMNS.iter().map(|(n, m)| serde_json::json!({"name": n, "meaning": m})).collect::<Vec<_>>(),
    });
    let path = dir.join("motion.json");
    let text = serde_json::to_string_pretty(&json).unwrap_or_default() + "\n";
    write_atomically(&path, text.as_bytes()).map_err(|e| ReportError::io(&path, e))
}

/// Writes the vehicle state at `time_s` (`what` names the instant) as a TOML
/// file at `path`: a `[vehicle_motion]` table starting an occupant case
/// there on `motion.csv` beside it, with the pose and rates as comments.
pub fn write_state(
    path: &Path,
    what: &str,
    time_s: f64,
    y: &State,
    cg_in_v: &Vector3<f64>,
) -> Result<(), ReportError> {
    let (x, rot, v, w) = origin(y, cg_in_v);
    let (roll, pitch, yaw) = rot.euler_angles();
    let q = rot.quaternion();
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Vehicle state at {what} (t = {} s), written by `injury-sim manoeuvre --state-at`.\n\
         # Frame V's origin (see motion.json): include this file in an occupant case to start\n\
         # its run at this instant of motion.csv.\n\
         # position (m, world)            = [{}, {}, {}]\n\
         # roll, pitch, yaw (deg)         = [{}, {}, {}]\n\
         # quaternion w, x, y, z          = [{}, {}, {}, {}]\n\
         # velocity (m/s, body axes)      = [{}, {}, {}]\n\
         # angular velocity (rad/s, body) = [{}, {}, {}]\n",
        exact_time(time_s),
        x.x,
        x.y,
        x.z,
        roll.to_degrees(),
        pitch.to_degrees(),
        yaw.to_degrees(),
        q.w,
        q.i,
        q.j,
        q.k,
        v.x,
        v.y,
        v.z,
        w.x,
        w.y,
        w.z
    );
    let _ = writeln!(
        t,
        "[vehicle_motion]\nfile = \"motion.csv\"\nstart = {:?}",
        exact_time(time_s)
    );
    write_atomically(path, t.as_bytes()).map_err(|e| ReportError::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::cab::READ_COLUMNS;

    /// Every column an occupant case reads is one motion.csv writes.
    #[test]
    fn the_reader_s_columns_are_written() {
        for c in READ_COLUMNS {
            assert!(COLUMNS.iter().any(|(n, _)| *n == c), "{c}");
        }
    }
}
