//! Output of manoeuvre runs with the project's report helpers: channels.csv
//! (SI, units in the headers), summary.csv, search.csv, table.csv, and the
//! figures path.png, wheel_forces.png and steer_roll.png (lift instant and
//! shield contact shaded, body-contact forces).

use super::body::{forward_speed, horizontal_lateral, orientation};
use super::body_contact::Group;
use super::data::{DynamicsFile, Wheel};
use super::outcome::CAPSIZE_ROLL_RAD;
use super::run::{Run, Sample};
use super::search::Search;
use super::table::TableRow;
use crate::report::{
    write_atomically, write_channels, write_grid_png, write_html, Figure, Page, Plot, ReportError,
    Section, SummaryRow,
};
use crate::simulate::Channels;
use std::path::Path;

/// Channel names with SI units, in row order.
fn channel_names() -> Vec<String> {
    let mut names: Vec<String> = [
        "time (s)",
        "x (m)",
        "y (m)",
        "z (m)",
        "roll (rad)",
        "pitch (rad)",
        "yaw (rad)",
        "forward speed (m/s)",
        "roll rate p (rad/s)",
        "pitch rate q (rad/s)",
        "yaw rate r (rad/s)",
        "steer (rad)",
        "lateral acceleration (m/s^2)",
        "longitudinal acceleration (m/s^2)",
        "torque rear left (N m)",
        "torque rear right (N m)",
    ]
    .map(String::from)
    .to_vec();
    for w in Wheel::ALL {
        for q in [
            "normal force (N)",
            "lateral force (N)",
            "longitudinal force (N)",
            "slip angle (rad)",
            "compression (m)",
        ] {
            names.push(format!("{} {q}", w.name()));
        }
    }
    for g in Group::ALL {
        names.push(format!("{} contact normal force (N)", g.name()));
    }
    names
}

fn row(s: &Sample) -> Vec<f64> {
    let y = &s.state;
    let rot = orientation(y);
    let (roll, pitch, yaw) = rot.euler_angles();
    let a = s.rates.acceleration;
    let heading = rot * nalgebra::Vector3::x();
    let h = nalgebra::Vector3::new(heading.x, heading.y, 0.0).normalize();
    let mut r = vec![
        s.t,
        y[0],
        y[1],
        y[2],
        roll,
        pitch,
        yaw,
        forward_speed(y),
        y[10],
        y[11],
        y[12],
        s.steer,
        horizontal_lateral(y, &a),
        a.dot(&h),
        s.rates.torques[0],
        s.rates.torques[1],
    ];
    for w in &s.rates.wheels {
        r.extend([
            w.normal_n,
            w.lateral_n,
            w.longitudinal_n,
            w.slip_rad,
            w.compression_m,
        ]);
    }
    r.extend(s.rates.body.normal_n);
    r
}

/// The intervals (s) during which the shield touches the road.
fn shield_intervals(run: &Run) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut start = None;
    for s in &run.samples {
        match (s.rates.body.normal_n[0] > 0.0, start) {
            (true, None) => start = Some(s.t),
            (false, Some(t0)) => {
                out.push((t0, s.t));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(t0) = start {
        out.push((t0, run.end_s));
    }
    out
}

/// The samples of a run as channels.
pub fn channels(run: &Run) -> Channels {
    Channels {
        names: channel_names(),
        rows: run.samples.iter().map(row).collect(),
        settled: None,
        peaks: Default::default(),
    }
}

fn column(run: &Run, f: impl Fn(&Sample) -> f64) -> Vec<f64> {
    run.samples.iter().map(f).collect()
}

/// Writes channels.csv, summary.csv, the three figures of `run` and
/// report.html (the summary and the figures on one page) into `dir`.
pub fn write_run(
    dir: &Path,
    title: &str,
    run: &Run,
    summary: &[SummaryRow],
) -> Result<(), ReportError> {
    let io = |p: &Path, e| ReportError::Io {
        path: p.to_path_buf(),
        source: e,
    };
    let path = dir.join("channels.csv");
    write_channels(&path, &channels(run)).map_err(|e| io(&path, e))?;
    crate::report::write_summary_csv(&dir.join("summary.csv"), summary)?;
    let t = column(run, |s| s.t);
    let mark = |p: Plot| match &run.lift {
        Some(l) => p.shade(
            &format!("{} lift at {:.3} s", l.wheel.name(), l.time_s),
            l.time_s,
            l.time_s + run.end_s / 200.0,
        ),
        None => p,
    };
    let lift_time = run.lift.map_or(f64::INFINITY, |l| l.time_s);
    let part = |after: bool, k: usize| -> Vec<f64> {
        run.samples
            .iter()
            .filter(|s| (s.t >= lift_time) == after)
            .map(|s| s.state[k])
            .collect()
    };
    let mut path_plot = Plot::new(
        &format!("{title}: path of the CG"),
        "x (m)",
        "y (m, left positive)",
    )
    .series("CG path", &part(false, 0), &part(false, 1));
    if let Some(l) = &run.lift {
        path_plot = path_plot.series(
            &format!("after the {} wheel lifts", l.wheel.name()),
            &part(true, 0),
            &part(true, 1),
        );
    }
    let path_png = write_grid_png(&dir.join("path.png"), &[path_plot], 1)?;
    let per_wheel = |name: &str, unit: &str, f: &dyn Fn(&super::body::WheelForces) -> f64| {
        let mut p = Plot::new(
            &format!("{title}: {name}"),
            "time (s)",
            &format!("{name} ({unit})"),
        );
        for (i, w) in Wheel::ALL.iter().enumerate() {
            p = p.series(w.name(), &t, &column(run, |s| f(&s.rates.wheels[i])));
        }
        mark(p)
    };
    let forces = [
        per_wheel("normal force", "N", &|w| w.normal_n).limit("lift (N = 0)", 0.0),
        per_wheel("lateral force", "N", &|w| w.lateral_n),
        per_wheel("longitudinal force", "N", &|w| w.longitudinal_n),
        per_wheel("slip angle (gaps: wheel in the air)", "deg", &|w| {
            if w.normal_n > 0.0 {
                w.slip_rad.to_degrees()
            } else {
                f64::NAN
            }
        }),
    ];
    let forces_png = write_grid_png(&dir.join("wheel_forces.png"), &forces, 2)?;
    let deg = |f: &dyn Fn(&Sample) -> f64| column(run, |s| f(s).to_degrees());
    let rolls = deg(&|s| orientation(&s.state).euler_angles().0);
    let steer_roll = [
        mark(
            Plot::new(
                &format!("{title}: handlebar angle"),
                "time (s)",
                "handlebar angle (deg, left positive)",
            )
            .series("handlebar", &t, &deg(&|s| s.steer)),
        ),
        mark(
            Plot::new(
                &format!("{title}: roll angle"),
                "time (s)",
                "roll angle (deg)",
            )
            .series("roll", &t, &rolls),
        ),
        mark(
            Plot::new(
                &format!("{title}: roll rate"),
                "time (s)",
                "roll rate p (deg/s)",
            )
            .series("roll rate", &t, &deg(&|s| s.state[10])),
        ),
        mark(
            Plot::new(
                &format!("{title}: lateral acceleration"),
                "time (s)",
                "lateral acceleration (m/s^2, left positive)",
            )
            .series(
                "road-plane lateral acceleration",
                &t,
                &column(run, |s| horizontal_lateral(&s.state, &s.rates.acceleration)),
            ),
        ),
    ];
    let side = if rolls.iter().fold(0.0, |m: f64, r| m.min(*r)) < 0.0 {
        -1.0
    } else {
        1.0
    };
    let mut roll_plot = steer_roll[1].clone().limit(
        "capsize (|roll| 90 deg)",
        side * CAPSIZE_ROLL_RAD.to_degrees(),
    );
    for (i, (t0, t1)) in shield_intervals(run).into_iter().enumerate() {
        let label = if i == 0 {
            format!("shield on the road from {t0:.3} s")
        } else {
            String::new()
        };
        roll_plot = roll_plot.shade(&label, t0, t1);
    }
    let mut contact_plot = Plot::new(
        &format!("{title}: body-road contact forces"),
        "time (s)",
        "normal force (kN)",
    );
    for (i, g) in Group::ALL.iter().enumerate() {
        contact_plot = contact_plot.series(
            g.name(),
            &t,
            &column(run, |s| s.rates.body.normal_n[i] / 1000.0),
        );
    }
    let mut steer_roll = steer_roll.to_vec();
    steer_roll[1] = roll_plot;
    steer_roll.push(mark(contact_plot));
    let steer_png = write_grid_png(&dir.join("steer_roll.png"), &steer_roll, 2)?;
    let figure = |caption: &str, file: &str, png: Vec<u8>| Figure {
        caption: caption.into(),
        file: file.into(),
        png,
    };
    let page = Page {
        title: title.into(),
        sections: vec![
            Section::Criteria {
                heading: "Result".into(),
                rows: summary.to_vec(),
            },
            Section::Figures {
                heading: "Figures".into(),
                figures: vec![
                    figure("Path of the CG (x–y)", "path.png", path_png),
                    figure(
                        "Normal, lateral and longitudinal force and slip angle per wheel",
                        "wheel_forces.png",
                        forces_png,
                    ),
                    figure(
                        "Handlebar angle, roll angle (shield contact shaded) and rate, lateral acceleration, body–road contact forces",
                        "steer_roll.png",
                        steer_png,
                    ),
                ],
            },
        ],
    };
    write_html(&dir.join("report.html"), &page)
}

fn write_csv(path: &Path, header: &[&str], rows: Vec<Vec<String>>) -> Result<(), ReportError> {
    let io = |e: std::io::Error| ReportError::Io {
        path: path.to_path_buf(),
        source: e,
    };
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header).map_err(|e| io(e.into()))?;
    for r in rows {
        w.write_record(r).map_err(|e| io(e.into()))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| io(std::io::Error::other(e.to_string())))?;
    write_atomically(path, &bytes).map_err(io)
}

/// Writes search.csv: every trial speed, its stage and outcome.
pub fn write_search(path: &Path, search: &Search) -> Result<(), ReportError> {
    let rows = search
        .trials
        .iter()
        .map(|t| {
            let (lifted, wheel, time) = match &t.lift {
                Some(l) => (
                    "yes".to_string(),
                    l.wheel.name().to_string(),
                    l.time_s.to_string(),
                ),
                None => ("no".to_string(), String::new(), String::new()),
            };
            vec![
                t.speed.to_string(),
                t.phase.name().to_string(),
                lifted,
                wheel,
                time,
            ]
        })
        .collect();
    write_csv(
        path,
        &[
            "entrance speed (m/s)",
            "stage",
            "lifted",
            "wheel",
            "lift time (s)",
        ],
        rows,
    )
}

/// The lowest lifting speed of a search, if any, m/s.
pub fn refined(search: &Search) -> Option<f64> {
    search.found.map(|f| f.refined)
}

/// Writes table.csv: the model's Table 3 beside the paper's.
pub fn write_table(path: &Path, file: &DynamicsFile, rows: &[TableRow]) -> Result<(), ReportError> {
    let opt = |x: Option<f64>| x.map_or("no lift".to_string(), |v| format!("{v:.3}"));
    let lines = rows
        .iter()
        .map(|r| {
            let paper = file.configuration(r.passengers).ok();
            let p = |f: fn(&super::data::Configuration) -> f64| {
                paper.map_or(String::new(), |c| f(c).to_string())
            };
            vec![
                r.passengers.to_string(),
                format!("{:.3}", r.range.low),
                format!("{:.3}", r.range.high),
                format!("{:.3}", r.range.mid),
                format!("{:.4}", r.range.a_deg),
                format!("{:.4}", r.a_deg),
                opt(refined(&r.sis)),
                p(|c| c.paper_sis_m_s),
                opt(refined(&r.j_turn)),
                p(|c| c.paper_j_turn_m_s),
                opt(refined(&r.rer)),
                p(|c| c.paper_rer_m_s),
            ]
        })
        .collect();
    write_csv(
        path,
        &[
            "passengers",
            "SIS linear low (m/s^2)",
            "SIS linear high (m/s^2)",
            "SIS linear mid (m/s^2)",
            "model A (deg)",
            "A used (deg)",
            "SIS lift (m/s)",
            "paper SIS lift (m/s)",
            "J-turn lift (m/s)",
            "paper J-turn lift (m/s)",
            "RER lift (m/s)",
            "paper RER lift (m/s)",
        ],
        lines,
    )
}
