//! map.png: a rollover map as a grid of cells, entrance speed across and
//! configuration down, each cell coloured by its outcome (legend at the
//! right) and dotted where the shield touched the road.

use super::map::{class, Cell, Configuration};
use crate::report::{render_png, Area, ReportError, FONT};
use plotters::prelude::*;
use std::path::Path;

/// The outcome classes in legend order and their colours (Okabe–Ito,
/// distinguishable with the common colour-vision deficiencies).
const CLASSES: [(&str, RGBColor); 6] = [
    ("no lift", RGBColor(225, 225, 225)),
    ("recovered", RGBColor(0, 158, 115)),
    ("at rest", RGBColor(240, 228, 66)),
    ("capsized", RGBColor(213, 94, 0)),
    ("undecided", RGBColor(86, 180, 233)),
    ("failed", RGBColor(90, 90, 90)),
];

/// Legend texts of the classes.
fn legend_text(class: &str) -> &str {
    match class {
        "at rest" => "at rest on the shield (or sill)",
        "recovered" => "lifted, recovered on three wheels",
        "capsized" => "capsized",
        "undecided" => "undecided when the run ended",
        "failed" => "run failed (see map.csv)",
        _ => class,
    }
}

const WIDTH: u32 = 1400;
const LEGEND: u32 = 330;
const ROW: u32 = 34;

fn draw(
    area: &Area,
    title: &str,
    configs: &[Configuration],
    speeds: &[f64],
    map: &[Cell],
) -> Result<(), String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let (plot, legend) = area.split_horizontally(WIDTH - LEGEND);
    let step = speeds
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    let half = if step.is_finite() { step / 2.0 } else { 0.25 };
    let (x0, x1) = (speeds[0] - half, speeds[speeds.len() - 1] + half);
    let n = configs.len() as i32;
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, (FONT, 22).into_font().style(FontStyle::Bold))
        .margin(14)
        .x_label_area_size(56)
        .y_label_area_size(250)
        .build_cartesian_2d(x0..x1, (0..n - 1).into_segmented())
        .map_err(e)?;
    let label = |v: &SegmentValue<i32>| match v {
        SegmentValue::CenterOf(i) => configs
            .get(*i as usize)
            .map_or(String::new(), Configuration::label),
        _ => String::new(),
    };
    chart
        .configure_mesh()
        .disable_y_mesh()
        .x_desc("entrance speed (m/s)")
        .y_desc("configuration")
        .axis_desc_style((FONT, 19))
        .label_style((FONT, 15))
        .x_labels(12)
        .y_labels(configs.len() + 1)
        .x_label_formatter(&|v| format!("{v:.2}"))
        .y_label_formatter(&label)
        .light_line_style(WHITE)
        .draw()
        .map_err(e)?;
    for c in map {
        let colour = CLASSES
            .iter()
            .find(|(k, _)| *k == class(&c.result))
            .map_or(BLACK, |(_, rgb)| *rgb);
        let j = c.configuration as i32;
        let corners = [
            (c.speed_m_s - half, SegmentValue::Exact(j)),
            (c.speed_m_s + half, SegmentValue::Exact(j + 1)),
        ];
        chart
            .draw_series([
                Rectangle::new(corners.clone(), colour.filled()),
                Rectangle::new(corners, WHITE.stroke_width(1)),
            ])
            .map_err(e)?;
        if c.result.as_ref().is_ok_and(|s| s.shield_first.is_some()) {
            let at = (c.speed_m_s, SegmentValue::CenterOf(j));
            chart
                .draw_series(std::iter::once(Circle::new(at, 4, BLACK.filled())))
                .map_err(e)?;
        }
    }
    let mut key = ChartBuilder::on(&legend)
        .margin_top(70)
        .margin_right(10)
        .build_cartesian_2d(0.0..1.0, -12.0..1.0)
        .map_err(e)?;
    key.draw_series(std::iter::once(Text::new(
        "outcome",
        (0.0, 0.9),
        (FONT, 17).into_font().style(FontStyle::Bold),
    )))
    .map_err(e)?;
    for (k, (name, rgb)) in CLASSES.iter().enumerate() {
        let y = -(k as f64);
        let square = [(0.0, y - 0.3), (0.1, y + 0.3)];
        key.draw_series([
            Rectangle::new(square, rgb.filled()),
            Rectangle::new(square, BLACK.stroke_width(1)),
        ])
        .map_err(e)?;
        key.draw_series(std::iter::once(Text::new(
            legend_text(name).to_string(),
            (0.14, y + 0.2),
            (FONT, 15).into_font(),
        )))
        .map_err(e)?;
    }
    let y = -(CLASSES.len() as f64);
    key.draw_series(std::iter::once(Circle::new((0.05, y), 4, BLACK.filled())))
        .map_err(e)?;
    key.draw_series(std::iter::once(Text::new(
        "the shield touched the road",
        (0.14, y + 0.2),
        (FONT, 15).into_font(),
    )))
    .map_err(e)?;
    Ok(())
}

/// Writes map.png for `map` (cells of `configs` × `speeds`), atomically.
pub fn write_map_png(
    path: &Path,
    title: &str,
    configs: &[Configuration],
    speeds: &[f64],
    map: &[Cell],
) -> Result<(), ReportError> {
    if configs.is_empty() || speeds.is_empty() {
        return Err(ReportError::Data {
            path: path.to_path_buf(),
            title: title.into(),
            reason: "no configurations or no speeds to draw".into(),
        });
    }
    let height = (160 + ROW * configs.len() as u32).max(480);
    render_png(path, (WIDTH, height), |a| {
        draw(a, title, configs, speeds, map)
    })
    .map(|_| ())
}
