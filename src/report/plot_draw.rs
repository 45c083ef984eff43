//! Drawing one [`Plot`] into a drawing area: axis ranges, grid, content
//! layers (shades, corridors, limits, series) and a legend placed where the
//! curves leave room.

use super::canvas::{colour, FONT};
use super::plot::{Corridor, Plot, Series};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// Fills of shaded x-intervals, in order (amber, sky blue, green): the
/// HIC15, HIC36 and 3 ms windows are told apart.
const SHADES: [RGBColor; 3] = [
    RGBColor(255, 200, 90),
    RGBColor(120, 180, 240),
    RGBColor(120, 210, 120),
];

/// How a limit line is drawn: colour and dash (on, off) in pixels.
struct LimitStyle {
    colour: RGBColor,
    dash: (u32, u32),
}

/// The style of a limit, by the protocol its label names: FMVSS (US
/// regulation) dark red long dashes, Euro NCAP amber-brown short dashes,
/// UN / GTR / EEVC (European regulation and legform) purple dash-dots, and
/// failure values from papers (anything else) grey dots.
fn limit_style(label: &str) -> LimitStyle {
    let has = |k: &str| label.contains(k);
    if has("FMVSS") || has("CFR") {
        LimitStyle {
            colour: RGBColor(170, 0, 0),
            dash: (14, 6),
        }
    } else if has("Euro NCAP") {
        LimitStyle {
            colour: RGBColor(190, 110, 0),
            dash: (7, 5),
        }
    } else if has("UN R") || has("GTR") || has("EEVC") || has("ECE") {
        LimitStyle {
            colour: RGBColor(120, 40, 160),
            dash: (10, 4),
        }
    } else {
        LimitStyle {
            colour: RGBColor(80, 80, 80),
            dash: (3, 4),
        }
    }
}

/// Colour of series `i` of `plot`: series naming a side keep one colour in
/// every plot (left blue, right orange); the others take the palette after them.
fn series_colour(plot: &Plot, i: usize) -> RGBColor {
    let side = |l: &str| {
        let l = l.to_lowercase();
        if l.starts_with("left") {
            Some(0)
        } else if l.starts_with("right") {
            Some(1)
        } else {
            None
        }
    };
    let sided = plot.series.iter().any(|s| side(&s.label).is_some());
    match side(&plot.series[i].label) {
        // A second series of the same side (e.g. lower after upper) is lighter.
        Some(c) => {
            let before = plot.series[..i]
                .iter()
                .filter(|s| side(&s.label) == Some(c))
                .count();
            let base = colour(c);
            let f = (0.45 * before as f64).min(0.7);
            let mix = |v: u8| (v as f64 + f * (255.0 - v as f64)).round() as u8;
            RGBColor(mix(base.0), mix(base.1), mix(base.2))
        }
        None if sided => {
            let k = plot.series[..i]
                .iter()
                .filter(|s| side(&s.label).is_none())
                .count();
            colour(2 + k)
        }
        None => colour(i),
    }
}

/// A closed interval grown to cover values.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Span {
    pub lo: f64,
    pub hi: f64,
}

impl Span {
    /// The smallest span covering the finite `values`, `None` if there are none.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Option<Span> {
        values
            .into_iter()
            .filter(|v| v.is_finite())
            .fold(None, |s: Option<Span>, v| {
                Some(s.map_or(Span { lo: v, hi: v }, |s| Span {
                    lo: s.lo.min(v),
                    hi: s.hi.max(v),
                }))
            })
    }

    /// Widened by `fraction` of its length on each side (a zero-length span
    /// by 10 % of its magnitude, or by 1).
    pub fn padded(self, fraction: f64) -> Span {
        let len = self.hi - self.lo;
        let pad = if len > 0.0 {
            fraction * len
        } else if self.lo != 0.0 {
            0.1 * self.lo.abs()
        } else {
            1.0
        };
        Span {
            lo: self.lo - pad,
            hi: self.hi + pad,
        }
    }
}

/// A tick label with as many decimals as ticks about a tenth of `span` apart need.
pub(crate) fn tick(v: f64, span: Span) -> String {
    let step = (span.hi - span.lo) / 10.0;
    let decimals = (-step.log10().floor()).clamp(0.0, 9.0) as usize;
    let s = format!("{v:.decimals$}");
    match s
        .trim_start_matches('-')
        .trim_matches(|c| c == '0' || c == '.')
    {
        "" => "0".into(),
        _ => s,
    }
}

/// Why `plot` cannot be drawn, if it cannot.
pub fn check(plot: &Plot) -> Result<(), String> {
    for s in &plot.series {
        if s.x.len() != s.y.len() {
            return Err(format!(
                "series '{}' has {} x values but {} y values",
                s.label,
                s.x.len(),
                s.y.len()
            ));
        }
    }
    for c in &plot.corridors {
        if c.x.len() != c.lower.len() || c.x.len() != c.upper.len() {
            return Err(format!(
                "corridor '{}' has {} x values, {} lower and {} upper",
                c.label,
                c.x.len(),
                c.lower.len(),
                c.upper.len()
            ));
        }
    }
    let any_series = plot.series.iter().any(|s| !curve_runs(s).is_empty());
    let any_corridor = plot.corridors.iter().any(|c| !bands(c).is_empty());
    match any_series || any_corridor {
        true => Ok(()),
        false => Err("no finite data point in its series or corridors".into()),
    }
}

/// Maximal index ranges of `0..n` on which `ok` holds throughout.
fn runs(n: usize, ok: impl Fn(usize) -> bool) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start = None;
    for i in 0..=n {
        match (start, i < n && ok(i)) {
            (None, true) => start = Some(i),
            (Some(s), false) => {
                out.push(s..i);
                start = None;
            }
            _ => {}
        }
    }
    out
}

/// The curve's runs of consecutive points with finite x and y.
fn curve_runs(s: &Series) -> Vec<Vec<(f64, f64)>> {
    let n = s.x.len().min(s.y.len());
    runs(n, |i| s.x[i].is_finite() && s.y[i].is_finite())
        .into_iter()
        .map(|r| r.map(|i| (s.x[i], s.y[i])).collect())
        .collect()
}

/// The corridor as polygons (upper edge forward, lower edge back), one per
/// run of at least two points where x, lower and upper are all finite.
fn bands(c: &Corridor) -> Vec<Vec<(f64, f64)>> {
    let n = c.x.len().min(c.lower.len()).min(c.upper.len());
    let finite = |i: usize| c.x[i].is_finite() && c.lower[i].is_finite() && c.upper[i].is_finite();
    runs(n, finite)
        .into_iter()
        .filter(|r| r.len() > 1)
        .map(|r| {
            let upper = r.clone().map(|i| (c.x[i], c.upper[i]));
            upper.chain(r.rev().map(|i| (c.x[i], c.lower[i]))).collect()
        })
        .collect()
}

/// Axis ranges covering every finite value of the plot, with margins.
fn ranges(plot: &Plot) -> (Span, Span) {
    let series = plot.series.iter().flat_map(curve_runs).flatten();
    let bands = plot.corridors.iter().flat_map(bands).flatten();
    let points: Vec<(f64, f64)> = series.chain(bands).collect();
    let unit = Span { lo: 0.0, hi: 1.0 };
    let x = match plot.x_range {
        Some((lo, hi)) => Span { lo, hi },
        None => {
            let shades = plot.shades.iter().flat_map(|s| [s.x0, s.x1]);
            Span::of(points.iter().map(|p| p.0).chain(shades)).unwrap_or(unit)
        }
    };
    let inside = |p: &&(f64, f64)| p.0 >= x.lo && p.0 <= x.hi;
    let data = Span::of(points.iter().filter(inside).map(|p| p.1)).unwrap_or(unit);
    let limits = plot
        .limits
        .iter()
        .map(|l| l.y)
        .filter(|y| on_scale(*y, data));
    let y = Span::of(limits.chain([data.lo, data.hi])).unwrap_or(unit);
    let x = if plot.x_range.is_some() {
        x
    } else {
        x.padded(0.02)
    };
    // Room at the top for the shaded intervals' lanes.
    let y = y.padded(0.08);
    let lanes = 0.03 * plot.shades.len() as f64 * (y.hi - y.lo);
    (
        x,
        Span {
            lo: y.lo,
            hi: y.hi + lanes,
        },
    )
}

/// Whether a limit at `y` is drawn on the axis of data spanning `data`:
/// within two data spans of it (farther, it would flatten the curves and
/// is noted as off scale instead).
fn on_scale(y: f64, data: Span) -> bool {
    let span = (data.hi - data.lo).max(1e-9 * data.hi.abs().max(data.lo.abs()).max(1.0));
    y >= data.lo - 2.0 * span && y <= data.hi + 2.0 * span
}

/// The legend corner whose quarter of the chart holds the fewest curve points.
fn legend_corner(plot: &Plot, x: Span, y: Span) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let corners = [
        (UpperRight, 1.0, 1.0),
        (UpperLeft, 0.0, 1.0),
        (LowerRight, 1.0, 0.0),
        (LowerLeft, 0.0, 0.0),
    ];
    let points: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(curve_runs)
        .flatten()
        .map(|(px, py)| ((px - x.lo) / (x.hi - x.lo), (py - y.lo) / (y.hi - y.lo)))
        .collect();
    let crowd = |cx: f64, cy: f64| {
        points
            .iter()
            .filter(|(u, v)| (u - cx).abs() < 0.4 && (v - cy).abs() < 0.35)
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|&(_, cx, cy)| crowd(cx, cy))
        .map_or(UpperRight, |c| c.0)
}

/// Draws `plot` (already [`check`]ed) filling `area`.
pub fn draw_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &Plot,
) -> Result<(), String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let (x, y) = ranges(plot);
    // A long title gets a smaller font so that it fits the panel (about 0.55 em a character).
    let width = area.dim_in_pixel().0 as f64;
    let size = (0.92 * width / (0.55 * plot.title.chars().count().max(1) as f64)).clamp(14.0, 26.0);
    let mut chart = ChartBuilder::on(area)
        .caption(&plot.title, (FONT, size).into_font().style(FontStyle::Bold))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(90)
        .build_cartesian_2d(x.lo..x.hi, y.lo..y.hi)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&plot.x_label)
        .y_desc(&plot.y_label)
        .axis_desc_style((FONT, 20))
        .label_style((FONT, 16))
        .bold_line_style(RGBColor(205, 205, 205))
        .light_line_style(RGBColor(244, 244, 244))
        .x_labels(12)
        .y_labels(10)
        .x_label_formatter(&|v| tick(*v, x))
        .y_label_formatter(&|v| tick(*v, y))
        .draw()
        .map_err(e)?;
    // Each interval: a pale full-height band and, so that coinciding
    // intervals stay apart, a solid bar of its colour in its own lane at the top.
    for (i, s) in plot.shades.iter().enumerate() {
        let c = SHADES[i % SHADES.len()];
        let (x0, x1) = (s.x0.clamp(x.lo, x.hi), s.x1.clamp(x.lo, x.hi));
        let band = Rectangle::new([(x0, y.lo), (x1, y.hi)], c.mix(0.22).filled());
        chart.draw_series(std::iter::once(band)).map_err(e)?;
        let lane = |k: f64| y.hi - (0.012 + 0.022 * (i as f64 + k)) * (y.hi - y.lo);
        let bar = Rectangle::new([(x0, lane(0.0)), (x1, lane(0.8))], c.filled());
        let drawn = chart.draw_series(std::iter::once(bar)).map_err(e)?;
        if !s.label.is_empty() {
            drawn.label(&s.label).legend(move |(px, py)| {
                Rectangle::new([(px, py - 7), (px + 22, py + 7)], c.filled())
            });
        }
    }
    for (i, c) in plot.corridors.iter().enumerate() {
        let fill = colour(7 + i).mix(0.3);
        for (k, band) in bands(c).into_iter().enumerate() {
            let edge = colour(7 + i).mix(0.8).stroke_width(1);
            let outline = band.iter().copied().chain(band.first().copied());
            chart
                .draw_series(LineSeries::new(outline, edge))
                .map_err(e)?;
            let drawn = chart
                .draw_series(std::iter::once(Polygon::new(band, fill.filled())))
                .map_err(e)?;
            if k == 0 && !c.label.is_empty() {
                drawn.label(&c.label).legend(move |(px, py)| {
                    Rectangle::new([(px, py - 7), (px + 22, py + 7)], fill.filled())
                });
            }
        }
    }
    let mut off_scale = Vec::new();
    // An unlabelled limit (e.g. the −15° mirror of +15°) keeps the style of
    // the labelled one before it.
    let mut protocol = "";
    for l in plot.limits.iter().filter(|l| l.y.is_finite()) {
        if !l.label.is_empty() {
            protocol = &l.label;
        }
        let style = limit_style(protocol);
        if l.y < y.lo || l.y > y.hi {
            let arrow = if l.y > y.hi { "↑" } else { "↓" };
            off_scale.push((format!("{arrow} {} (off scale)", l.label), style.colour));
            continue;
        }
        let line = DashedLineSeries::new(
            [(x.lo, l.y), (x.hi, l.y)],
            style.dash.0,
            style.dash.1,
            style.colour.stroke_width(2),
        );
        let drawn = chart.draw_series(line).map_err(e)?;
        if !l.label.is_empty() {
            let c = style.colour;
            drawn.label(&l.label).legend(move |(px, py)| {
                PathElement::new([(px, py), (px + 22, py)], c.stroke_width(2))
            });
            let font = (FONT, 16)
                .into_font()
                .color(&style.colour)
                .pos(Pos::new(HPos::Left, VPos::Bottom));
            let at = (x.lo + 0.01 * (x.hi - x.lo), l.y);
            chart
                .draw_series(std::iter::once(Text::new(l.label.clone(), at, font)))
                .map_err(e)?;
        }
    }
    // Off-scale limits are named in the legend, with the arrow showing where they lie.
    for (text, c) in off_scale {
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
            .map_err(e)?
            .label(text)
            .legend(move |(px, py)| {
                PathElement::new([(px + 11, py - 7), (px + 11, py + 7)], c.stroke_width(2))
            });
    }
    for (i, s) in plot.series.iter().enumerate() {
        let style = series_colour(plot, i).stroke_width(2);
        let runs = curve_runs(s).into_iter().map(|run| match plot.x_range {
            Some(_) => run
                .into_iter()
                .filter(|p| p.0 >= x.lo && p.0 <= x.hi)
                .collect(),
            None => run,
        });
        for (k, run) in runs.enumerate() {
            let drawn = match s.points {
                true => chart
                    .draw_series(run.into_iter().map(|p| Circle::new(p, 5, style.filled())))
                    .map_err(e)?,
                false => chart.draw_series(LineSeries::new(run, style)).map_err(e)?,
            };
            if k == 0 && !s.label.is_empty() {
                let dot = s.points;
                drawn
                    .label(&s.label)
                    .legend(move |(px, py)| -> DynElement<_, _> {
                        match dot {
                            true => Circle::new((px + 11, py), 5, style.filled()).into_dyn(),
                            false => PathElement::new([(px, py), (px + 22, py)], style).into_dyn(),
                        }
                    });
            }
        }
    }
    chart
        .configure_series_labels()
        .position(legend_corner(plot, x, y))
        .background_style(WHITE)
        .border_style(RGBColor(120, 120, 120))
        .label_font((FONT, 16))
        .margin(12)
        .draw()
        .map_err(e)
}
