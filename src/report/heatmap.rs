//! Heat maps to PNG: a value over a grid of two factors' levels (one
//! cell per pair of levels, labelled with its value), with a colour bar —
//! e.g. HIC15 over padding scale × thickness, one panel per speed. Cells are
//! equal-sized whatever the spacing of the levels; the axes name the levels.

use super::canvas::{render_png, Area, FONT};
use super::error::ReportError;
use super::plot::PLOT_SIZE;
use super::plot_draw::{tick, Span};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Width of the colour bar beside each map, pixels.
const BAR_WIDTH: u32 = 150;
/// Fill of cells without a value (a failed or missing run).
const MISSING: RGBColor = RGBColor(215, 215, 215);
/// Viridis at 0, ¼, ½, ¾ and 1 (perceptually uniform, readable in grey).
const RAMP: [(u8, u8, u8); 5] = [
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (94, 201, 98),
    (253, 231, 37),
];

/// One heat map: `values[j][i]` at (`x[i]`, `y[j]`); NaN where there is none.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    pub title: String,
    /// Axis labels with units.
    pub x_label: String,
    pub y_label: String,
    /// Name of the mapped quantity (the colour bar's label).
    pub value_label: String,
    /// Levels, increasing.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub values: Vec<Vec<f64>>,
    /// A limit (value, label): cells at or below it are marked ✓, above ✗,
    /// and the boundary between the two is drawn as the limit contour.
    pub limit: Option<(f64, String)>,
}

/// The ramp colour at `u` in [0, 1].
fn ramp(u: f64) -> RGBColor {
    let s = u.clamp(0.0, 1.0) * (RAMP.len() - 1) as f64;
    let k = (s.floor() as usize).min(RAMP.len() - 2);
    let f = s - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (RAMP[k], RAMP[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Why `map` cannot be drawn, if it cannot.
fn check(map: &HeatMap) -> Result<(), String> {
    let increasing =
        |v: &[f64]| v.iter().all(|x| x.is_finite()) && v.windows(2).all(|w| w[0] < w[1]);
    if map.x.is_empty() || map.y.is_empty() || !increasing(&map.x) || !increasing(&map.y) {
        return Err("the x and y levels must be finite, increasing and not empty".into());
    }
    if map.values.len() != map.y.len() || map.values.iter().any(|r| r.len() != map.x.len()) {
        return Err(format!(
            "values must be {} rows of {}",
            map.y.len(),
            map.x.len()
        ));
    }
    Ok(())
}

/// Colour of the limit contour.
const CONTOUR: RGBColor = RGBColor(220, 0, 0);

type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<
        plotters::coord::ranged1d::SegmentedCoord<plotters::coord::types::RangedCoordi32>,
        plotters::coord::ranged1d::SegmentedCoord<plotters::coord::types::RangedCoordi32>,
    >,
>;

/// The limit contour: every cell edge between a cell that meets `limit`
/// and a neighbour that exceeds it (a stepped line on the grid), labelled
/// in the legend.
fn draw_contour<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    map: &HeatMap,
    limit: f64,
    label: &str,
) -> Result<
    (),
    plotters::drawing::DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>,
> {
    let pass = |i: usize, j: usize| -> Option<bool> {
        let v = *map.values.get(j)?.get(i)?;
        v.is_finite().then_some(v <= limit)
    };
    let (nx, ny) = (map.x.len(), map.y.len());
    let mut edges: Vec<[(i32, i32); 2]> = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let here = pass(i, j);
            if i + 1 < nx && here.is_some() && pass(i + 1, j).is_some() && here != pass(i + 1, j) {
                let x = i as i32 + 1;
                edges.push([(x, j as i32), (x, j as i32 + 1)]);
            }
            if j + 1 < ny && here.is_some() && pass(i, j + 1).is_some() && here != pass(i, j + 1) {
                let y = j as i32 + 1;
                edges.push([(i as i32, y), (i as i32 + 1, y)]);
            }
        }
    }
    let style = CONTOUR.stroke_width(4);
    let lines = edges.into_iter().map(|[a, b]| {
        PathElement::new(
            [
                (SegmentValue::Exact(a.0), SegmentValue::Exact(a.1)),
                (SegmentValue::Exact(b.0), SegmentValue::Exact(b.1)),
            ],
            style,
        )
    });
    chart
        .draw_series(lines)?
        .label(format!("{label}: ✓ meets, ✗ exceeds"))
        .legend(move |(px, py)| PathElement::new([(px, py), (px + 22, py)], style));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(120, 120, 120))
        .label_font((FONT, 15))
        .draw()
}

/// Draws one map and its colour bar filling `area`.
fn draw(area: &Area, map: &HeatMap) -> Result<(), String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let width = area.dim_in_pixel().0;
    let (main, bar) = area.split_horizontally(width.saturating_sub(BAR_WIDTH));
    let finite = map
        .values
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite());
    let vs = Span::of(finite).unwrap_or(Span { lo: 0.0, hi: 1.0 });
    let vs = if vs.hi > vs.lo { vs } else { vs.padded(0.05) };
    // A segmented range a..b has b − a + 1 segments.
    let (nx, ny) = (map.x.len() as i32, map.y.len() as i32);
    let mut chart = ChartBuilder::on(&main)
        .caption(&map.title, (FONT, 26).into_font().style(FontStyle::Bold))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(90)
        .build_cartesian_2d((0..nx - 1).into_segmented(), (0..ny - 1).into_segmented())
        .map_err(e)?;
    let level = |levels: &[f64], v: &SegmentValue<i32>| match v {
        SegmentValue::CenterOf(i) => levels
            .get(*i as usize)
            .map_or(String::new(), |x| x.to_string()),
        _ => String::new(),
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .axis_desc_style((FONT, 20))
        .label_style((FONT, 16))
        .x_labels(map.x.len() + 1)
        .y_labels(map.y.len() + 1)
        .x_label_formatter(&|v| level(&map.x, v))
        .y_label_formatter(&|v| level(&map.y, v))
        .draw()
        .map_err(e)?;
    let centre = Pos::new(HPos::Center, VPos::Center);
    for (j, row) in map.values.iter().enumerate() {
        for (i, &v) in row.iter().enumerate() {
            let u = (v - vs.lo) / (vs.hi - vs.lo);
            let fill = if v.is_finite() { ramp(u) } else { MISSING };
            let (i, j) = (i as i32, j as i32);
            let cell = [
                (SegmentValue::Exact(i), SegmentValue::Exact(j)),
                (SegmentValue::Exact(i + 1), SegmentValue::Exact(j + 1)),
            ];
            chart
                .draw_series([
                    Rectangle::new(cell.clone(), fill.filled()),
                    Rectangle::new(cell, WHITE.stroke_width(2)),
                ])
                .map_err(e)?;
            let mark = match &map.limit {
                Some((l, _)) if v.is_finite() => {
                    if v <= *l {
                        " ✓"
                    } else {
                        " ✗"
                    }
                }
                _ => "",
            };
            let text = if v.is_finite() {
                format!("{}{mark}", Significant(v))
            } else {
                "no value".into()
            };
            let ink = if v.is_finite() && u <= 0.55 {
                WHITE
            } else {
                BLACK
            };
            let at = (SegmentValue::CenterOf(i), SegmentValue::CenterOf(j));
            chart
                .draw_series(std::iter::once(Text::new(
                    text,
                    at,
                    (FONT, 17).into_font().color(&ink).pos(centre),
                )))
                .map_err(e)?;
        }
    }
    if let Some((limit, label)) = &map.limit {
        draw_contour(&mut chart, map, *limit, label).map_err(e)?;
    }
    let mut scale = ChartBuilder::on(&bar)
        .caption(&map.value_label, (FONT, 18))
        .margin_top(60)
        .margin_bottom(72)
        .margin_right(8)
        .set_label_area_size(LabelAreaPosition::Right, 70)
        .build_cartesian_2d(0.0..1.0, vs.lo..vs.hi)
        .map_err(e)?;
    scale
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .label_style((FONT, 16))
        .y_labels(8)
        .y_label_formatter(&|v| tick(*v, vs))
        .draw()
        .map_err(e)?;
    let steps = 100;
    let strips = (0..steps).map(|k| {
        let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        let (lo, hi) = (vs.lo + a * (vs.hi - vs.lo), vs.lo + b * (vs.hi - vs.lo));
        Rectangle::new([(0.0, lo), (1.0, hi)], ramp(0.5 * (a + b)).filled())
    });
    scale.draw_series(strips).map_err(e)?;
    Ok(())
}

/// A number to three significant figures, without trailing exponent noise.
struct Significant(f64);

impl std::fmt::Display for Significant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        let digits = if v == 0.0 {
            0
        } else {
            (2 - v.abs().log10().floor() as i32).max(0) as usize
        };
        write!(f, "{v:.digits$}")
    }
}

/// Writes `maps` as one PNG of 1000×600 panels, `columns` wide, atomically;
/// returns the PNG bytes.
pub fn write_heatmap_png(
    path: &Path,
    maps: &[HeatMap],
    columns: usize,
) -> Result<Vec<u8>, ReportError> {
    let invalid = |title: &str, reason: String| ReportError::Data {
        path: path.to_path_buf(),
        title: title.into(),
        reason,
    };
    if maps.is_empty() {
        return Err(invalid("", "no heat maps given".into()));
    }
    for m in maps {
        check(m).map_err(|reason| invalid(&m.title, reason))?;
    }
    let columns = columns.clamp(1, maps.len());
    let rows = maps.len().div_ceil(columns);
    let size = (PLOT_SIZE.0 * columns as u32, PLOT_SIZE.1 * rows as u32);
    render_png(path, size, |area| {
        let panels = area.split_evenly((rows, columns));
        maps.iter().zip(&panels).try_for_each(|(m, p)| draw(p, m))
    })
}
