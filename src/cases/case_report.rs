//! The report folder of one case run, shared by every case kind: the
//! figures (PNG, rendered in parallel), the kinematics filmstrip and
//! `report.html` — the case in words, the rated criteria, every figure and
//! the animated view.

use crate::cases::padding::Padding;
use crate::cases::plausibility::PLAUSIBILITY;
use crate::cases::run::Recorded;
use crate::report::{self, Event, Figure, Page, Plot, Section, SummaryRow};
use std::path::Path;

/// One figure file: a grid of plots, `columns` wide.
pub struct Chart {
    pub file: &'static str,
    pub caption: String,
    pub plots: Vec<Plot>,
    pub columns: usize,
}

/// What a case report shows.
pub struct CaseReport<'a> {
    /// The page title, e.g. the case name.
    pub title: String,
    /// The case in words (speed, offset, seat, belt, padding, …); the time
    /// step, program version and date are added.
    pub facts: Vec<(String, String)>,
    pub rows: &'a [SummaryRow],
    pub charts: Vec<Chart>,
    pub recorded: &'a Recorded,
    /// Key instants for the filmstrip and the animation's jump buttons.
    pub events: Vec<Event>,
}

/// The padding layers in words: "windshield ×1 50 mm, …", or "none".
pub fn padding_text(padding: &[Padding]) -> String {
    match padding.is_empty() {
        true => "none".to_string(),
        false => padding
            .iter()
            .map(|p| format!("{} ×{} {:.0} mm", p.surface, p.scale, p.thickness_m * 1e3))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// Days since 1970-01-01 as (year, month, day), proleptic Gregorian
/// (H. Hinnant's civil-from-days algorithm).
fn civil(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

/// The report date, UTC: `SOURCE_DATE_EPOCH` (s) when set, so that a
/// rebuilt report can be byte-identical, else today.
pub fn report_date() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.parse::<i64>().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.as_secs() as i64)
        });
    let (y, m, d) = civil(secs.div_euclid(86_400));
    format!("{y:04}-{m:02}-{d:02}")
}

/// Writes `channels.csv`, `kinematics.glb`, the charts, `kinematics.png`
/// and `report.html` into `out` (summary.csv is already there), the files
/// on their own threads.
pub fn write_case_report(out: &Path, r: CaseReport) -> Result<(), String> {
    let e = |e: report::ReportError| e.to_string();
    let kinematics_title = format!("{}: kinematics", r.title);
    // Every figure on its own thread (plotters' text rendering is the slow part).
    let (charts, film, channels) = std::thread::scope(|s| {
        let channels = s.spawn(|| {
            let rec = r.recorded;
            crate::cases::run::write_channels(out, &rec.channels, &rec.channel_info)?;
            report::write_glb(&out.join("kinematics.glb"), &r.recorded.snapshots)
                .map_err(|e| e.to_string())
        });
        let film = s.spawn(|| {
            report::write_kinematics_png(
                &out.join("kinematics.png"),
                &r.recorded.snapshots,
                &kinematics_title,
                &r.events,
            )
        });
        let charts: Vec<_> = r
            .charts
            .iter()
            .map(|c| {
                s.spawn(move || {
                    let png = report::write_grid_png(&out.join(c.file), &c.plots, c.columns);
                    png.map(|png| Figure {
                        caption: c.caption.clone(),
                        file: c.file.into(),
                        png,
                    })
                })
            })
            .collect();
        let charts: Vec<_> = charts.into_iter().map(|h| h.join()).collect();
        (charts, film.join(), channels.join())
    });
    channels.map_err(|_| "writing channels.csv panicked".to_string())??;
    let film = film.map_err(|_| "drawing kinematics.png panicked".to_string())?;
    let mut figures = vec![Figure {
        caption: "Kinematics filmstrip: side views above, front views below; key events in orange"
            .into(),
        file: "kinematics.png".into(),
        png: film.map_err(e)?,
    }];
    for c in charts {
        let c = c.map_err(|_| "drawing a figure panicked".to_string())?;
        figures.push(c.map_err(e)?);
    }
    let mut facts = r.facts;
    let verdict = r.rows.iter().find(|x| x.criterion == PLAUSIBILITY);
    if let Some(v) = verdict {
        facts.push((PLAUSIBILITY.into(), format!("{}: {}", v.rating, v.note)));
    }
    facts.push((
        "time step".into(),
        format!("{} µs", r.recorded.time_step * 1e6),
    ));
    if let Some(s) = &r.recorded.channels.settled {
        facts.push(("before t = 0".into(), s.to_string()));
    }
    facts.push((
        "program".into(),
        format!("injury-sim {}", env!("CARGO_PKG_VERSION")),
    ));
    facts.push(("report date (UTC)".into(), report_date()));
    facts.push((
        "files".into(),
        "case.toml (the case file run), channels.csv (every channel, SI, raw), channels.json (each channel's unit, frame, sign and ISO code), summary.csv (this table), the PNG figures, kinematics.glb (the motion as glTF 2.0 for Blender and 3-D viewers)".into(),
    ));
    let mut sections = vec![Section::Facts {
        heading: "Case".into(),
        items: facts,
    }];
    if !r.rows.is_empty() {
        sections.push(Section::Criteria {
            heading: "Injury criteria".into(),
            rows: r.rows.to_vec(),
        });
    }
    if let Some(data) = report::animation_json(&r.recorded.snapshots, &r.events) {
        sections.push(Section::Animation {
            heading: "Kinematics (animated)".into(),
            data,
        });
    }
    sections.push(Section::Figures {
        heading: "Figures".into(),
        figures,
    });
    let page = Page {
        title: r.title,
        sections,
    };
    report::write_html(&out.join("report.html"), &page).map_err(e)
}
