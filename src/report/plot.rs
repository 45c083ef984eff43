//! Line plots of time histories to PNG: series, corridors (filled bands),
//! limits (dashed horizontal lines) and shaded x-intervals (e.g. the HIC
//! window).

use super::canvas::{render_png, render_svg};
use super::error::ReportError;
use super::plot_draw::{check, draw_plot};
use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend};
use std::path::Path;

/// Size of one plot (one panel of a grid), pixels.
pub const PLOT_SIZE: (u32, u32) = (1000, 600);

/// A curve `y(x)`; points where either value is not finite are skipped
/// (the line breaks there).
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Drawn as separate points (a scatter), not joined.
    pub points: bool,
}

/// A band between `lower(x)` and `upper(x)`, drawn filled (a test corridor).
#[derive(Debug, Clone, PartialEq)]
pub struct Corridor {
    pub label: String,
    pub x: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

/// A horizontal dashed line at `y` with its label (an injury limit).
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    pub label: String,
    pub y: f64,
}

/// A shaded interval `x0..x1` over the whole height (e.g. the HIC window).
#[derive(Debug, Clone, PartialEq)]
pub struct Shade {
    pub label: String,
    pub x0: f64,
    pub x1: f64,
}

/// One chart: title, axis labels (with units, as given) and its content.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub corridors: Vec<Corridor>,
    pub limits: Vec<Limit>,
    pub shades: Vec<Shade>,
    /// A fixed x range (a zoom), or `None` to fit the data.
    pub x_range: Option<(f64, f64)>,
}

impl Plot {
    /// An empty plot; axis labels should carry units, e.g. `time (ms)`.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Plot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..Plot::default()
        }
    }

    /// Adds a curve.
    pub fn series(mut self, label: &str, x: &[f64], y: &[f64]) -> Self {
        self.series.push(Series {
            label: label.into(),
            x: x.to_vec(),
            y: y.to_vec(),
            points: false,
        });
        self
    }

    /// Adds a scatter of separate points (e.g. runs whose other factors differ).
    pub fn points(mut self, label: &str, x: &[f64], y: &[f64]) -> Self {
        self.series.push(Series {
            label: label.into(),
            x: x.to_vec(),
            y: y.to_vec(),
            points: true,
        });
        self
    }

    /// Adds a filled band between `lower` and `upper`.
    pub fn corridor(mut self, label: &str, x: &[f64], lower: &[f64], upper: &[f64]) -> Self {
        self.corridors.push(Corridor {
            label: label.into(),
            x: x.to_vec(),
            lower: lower.to_vec(),
            upper: upper.to_vec(),
        });
        self
    }

    /// Adds a dashed horizontal limit line.
    pub fn limit(mut self, label: &str, y: f64) -> Self {
        self.limits.push(Limit {
            label: label.into(),
            y,
        });
        self
    }

    /// Shows only `lo..hi` of x (a zoom); y fits the data inside it.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Adds a shaded x-interval.
    pub fn shade(mut self, label: &str, x0: f64, x1: f64) -> Self {
        self.shades.push(Shade {
            label: label.into(),
            x0,
            x1,
        });
        self
    }
}

/// Writes `plot` as a 1000×600 PNG and an SVG beside it (atomically). A plot without any finite
/// point in its series or corridors, or with x and y of different lengths,
/// is an error. Returns the PNG bytes.
pub fn write_png(path: &Path, plot: &Plot) -> Result<Vec<u8>, ReportError> {
    write_grid_png(path, std::slice::from_ref(plot), 1)
}

/// Writes `plots` as one PNG of panels of 1000×600, `columns` wide (rows
/// fill up as needed), and the same as SVG beside it (`.svg`), atomically.
/// Returns the PNG bytes.
pub fn write_grid_png(path: &Path, plots: &[Plot], columns: usize) -> Result<Vec<u8>, ReportError> {
    let invalid = |title: &str, reason: String| ReportError::Data {
        path: path.to_path_buf(),
        title: title.into(),
        reason,
    };
    if plots.is_empty() {
        return Err(invalid("", "no plots given".into()));
    }
    for p in plots {
        check(p).map_err(|reason| invalid(&p.title, reason))?;
    }
    let columns = columns.clamp(1, plots.len());
    let rows = plots.len().div_ceil(columns);
    let size = (PLOT_SIZE.0 * columns as u32, PLOT_SIZE.1 * rows as u32);
    render_svg(&path.with_extension("svg"), size, |area| {
        draw_grid(area, plots, (rows, columns))
    })?;
    render_png(path, size, |area| draw_grid(area, plots, (rows, columns)))
}

/// Draws `plots` into `area` split into `rows × columns` panels.
fn draw_grid<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plots: &[Plot],
    grid: (usize, usize),
) -> Result<(), String> {
    let panels = area.split_evenly(grid);
    plots
        .iter()
        .zip(&panels)
        .try_for_each(|(plot, panel)| draw_plot(panel, plot))
}
