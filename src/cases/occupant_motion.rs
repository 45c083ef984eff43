//! What an occupant report adds when a recorded vehicle motion drives the
//! cab: the vehicle's roll beside the head's motion in the cab, and the
//! head's contacts with the interior (grab rail, roof frame and hoops,
//! rails at the sides: every head zone of the seat) as events.

use crate::cases::case_report::Chart;
use crate::motion::cab::CabMotion;
use crate::report::{Event, Plot, TOUCH_N};
use crate::simulate::Channels;
use nalgebra::Vector3;
use std::path::Path;

/// The channel of the head's contact with the seat's head zones.
const HEAD_CONTACT: &str = "head_interior_contact_f (N)";

fn column<'a>(c: &'a Channels, name: &str) -> Option<impl Iterator<Item = f64> + 'a> {
    let k = c.names.iter().position(|n| n == name)?;
    Some(c.rows.iter().map(move |r| r[k]))
}

/// The head CG's displacement in the cab from its start, m, per sample.
fn head_travel(c: &Channels) -> Option<Vec<Vector3<f64>>> {
    let axes: Vec<Vec<f64>> = ["x", "y", "z"]
        .iter()
        .map(|a| column(c, &format!("head_cg_{a} (m)")).map(|x| x.collect()))
        .collect::<Option<_>>()?;
    let p: Vec<Vector3<f64>> = (0..c.rows.len())
        .map(|i| Vector3::new(axes[0][i], axes[1][i], axes[2][i]))
        .collect();
    let p0 = *p.first()?;
    Some(p.iter().map(|x| x - p0).collect())
}

/// Largest head CG travel in the cab from its start, m (0 without the channels).
pub fn peak_head_excursion(c: &Channels) -> f64 {
    head_travel(c).map_or(0.0, |d| d.iter().map(|x| x.norm()).fold(0.0, f64::max))
}

/// Reads the motion `file` (named from the folder `dir`) that drove the run.
pub fn motion(dir: &Path, file: &Path, start: Option<f64>) -> Result<CabMotion, String> {
    CabMotion::read(&dir.join(file), start, Vector3::zeros()).map_err(|e| e.to_string())
}

/// Roll angle of the vehicle (deg) and the head CG's travel in the cab (mm), against time.
pub fn chart(c: &Channels, cab: &CabMotion) -> Chart {
    let t: Vec<f64> = c.rows.iter().map(|r| r[0]).collect();
    let roll: Vec<f64> = t.iter().map(|&t| cab.roll(t).to_degrees()).collect();
    let mut head = Plot::new(
        "head CG travel in the cab (frame V axes)",
        "time (s)",
        "travel from the start (mm)",
    );
    if let Some(d) = head_travel(c) {
        for (k, axis) in ["x forward", "y left", "z up"].iter().enumerate() {
            let v: Vec<f64> = d.iter().map(|x| x[k] * 1000.0).collect();
            head = head.series(axis, &t, &v);
        }
    }
    Chart {
        file: "vehicle_motion.png",
        caption: "The vehicle's roll angle beside the head's travel in the cab".into(),
        plots: vec![
            Plot::new(
                "vehicle roll angle (ZYX)",
                "time (s)",
                "roll (deg, left side down negative)",
            )
            .series("roll", &t, &roll),
            head,
        ],
        columns: 2,
    }
}

/// Each head contact with the interior: its start, with the roll then.
pub fn head_contacts(c: &Channels, cab: &CabMotion) -> Vec<Event> {
    let Some(f) = column(c, HEAD_CONTACT) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut touching = false;
    for (row, f) in c.rows.iter().zip(f) {
        let now = f > TOUCH_N;
        if now && !touching {
            let roll = cab.roll(row[0]).to_degrees();
            out.push((
                format!("head contact with the interior (roll {roll:.1} deg)"),
                row[0],
            ));
        }
        touching = now;
    }
    out
}
