//! Drawing the kinematics filmstrip: which instants to show (a fixed
//! interval plus the key events), one window per view fitted to the bodies,
//! and each panel — vehicle surfaces filled grey, bodies in one colour,
//! touching surfaces highlighted, belts, ground — at one common scale.

use super::canvas::{Area, FONT};
use super::kinematics::{Event, Snapshot, WorldShape};
use super::projection::{clip_line, ellipsoid_silhouette, View};
use crate::contact::set::Frame;
use nalgebra::{Point2, Point3, Vector2};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Points on each ellipse outline.
const ELLIPSE_POINTS: usize = 48;
/// Fill of vehicle and world surfaces.
pub const SURFACE_FILL: RGBColor = RGBColor(190, 190, 190);
const SURFACE_EDGE: RGBColor = RGBColor(120, 120, 120);
/// Fill of bodies.
pub const BODY_FILL: RGBColor = RGBColor(92, 130, 180);
const BODY_EDGE: RGBColor = RGBColor(30, 50, 90);
/// Fill of a body while it touches another surface, and of the surface it touches.
pub const TOUCH_FILL: RGBColor = RGBColor(235, 110, 20);
const TOUCHED_SURFACE: RGBColor = RGBColor(245, 190, 140);
const BELT: RGBColor = RGBColor(20, 20, 20);
/// Height of a panel's drawing, pixels; its width follows the view's aspect.
const PANEL_H: f64 = 300.0;
/// Panels per row before the strip wraps.
const COLUMNS: usize = 7;
/// Title, caption and row-label heights, pixels.
const TITLE_H: u32 = 50;
const CAPTION_H: u32 = 26;
const LEGEND_H: u32 = 40;
/// Intervals the fixed instants may use, s (the smallest giving ≤ 8 panels).
const INTERVALS: [f64; 7] = [0.005, 0.01, 0.02, 0.025, 0.05, 0.1, 0.2];
/// A fixed instant this close to an event is dropped in its favour, s.
const NEAR_EVENT: f64 = 0.004;
/// Margin of the view windows around the bodies, m.
const WINDOW_MARGIN: f64 = 0.12;

/// One view's window: its screen axes and world bounds on screen.
#[derive(Debug, Clone, Copy)]
struct Window {
    view: View,
    lo: Point2<f64>,
    hi: Point2<f64>,
}

/// The chosen panels and the windows they share.
pub struct Filmstrip<'a> {
    /// (snapshot, caption) per panel, in time order.
    panels: Vec<(&'a Snapshot, String)>,
    windows: [Window; 2],
    scale: f64,
}

/// The times to show: a fixed interval over the run and the events, the
/// fixed ones near an event left out.
fn instants(end: f64, events: &[Event]) -> Vec<(f64, String)> {
    let interval = INTERVALS
        .into_iter()
        .find(|i| end / i <= 8.0)
        .unwrap_or(INTERVALS[INTERVALS.len() - 1]);
    let fixed = (0..)
        .map(|k| k as f64 * interval)
        .take_while(|t| *t <= end + 1e-9)
        .filter(|t| events.iter().all(|e| (e.1 - t).abs() > NEAR_EVENT))
        .map(|t| (t, String::new()));
    let mut all: Vec<(f64, String)> = fixed
        .chain(
            events
                .iter()
                .filter(|e| e.1 >= 0.0 && e.1 <= end)
                .map(|(label, t)| (*t, label.clone())),
        )
        .collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all
}

/// Screen bounds of the bodies' silhouettes in `view` over `snaps`.
fn body_bounds<'a>(
    snaps: impl Iterator<Item = &'a Snapshot>,
    view: &View,
) -> Option<(Point2<f64>, Point2<f64>)> {
    let mut lo = Point2::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for s in snaps.flat_map(|s| &s.surfaces) {
        if let (Frame::Body(_), WorldShape::Ellipsoid(e)) = (s.frame, &s.shape) {
            for p in ellipsoid_silhouette(e, view).outline(16) {
                lo = lo.inf(&p);
                hi = hi.sup(&p);
            }
        }
    }
    (lo.x <= hi.x && lo.y <= hi.y).then_some((lo, hi))
}

impl<'a> Filmstrip<'a> {
    /// The panels for `snapshots` (nearest snapshot to each instant) and
    /// windows fitted to the bodies; an error if there is nothing to draw.
    pub fn choose(snapshots: &'a [Snapshot], events: &[Event]) -> Result<Self, String> {
        let end = snapshots
            .last()
            .map(|s| s.time)
            .ok_or("no snapshots were recorded")?;
        let nearest = |t: f64| {
            snapshots
                .iter()
                .min_by(|a, b| (a.time - t).abs().total_cmp(&(b.time - t).abs()))
                .expect("not empty")
        };
        let panels: Vec<(&Snapshot, String)> = instants(end, events)
            .into_iter()
            .map(|(t, label)| (nearest(t), label))
            .collect();
        let windows = [View::SIDE, View::FRONT].map(|view| {
            body_bounds(panels.iter().map(|p| p.0), &view).map(|(lo, hi)| Window {
                view,
                lo: lo - Vector2::repeat(WINDOW_MARGIN),
                hi: hi + Vector2::repeat(WINDOW_MARGIN),
            })
        });
        let [Some(side), Some(front)] = windows else {
            return Err("the snapshots show no body ellipsoid".into());
        };
        // One scale for both views: the taller window fills PANEL_H.
        let height = (side.hi.y - side.lo.y).max(front.hi.y - front.lo.y);
        Ok(Filmstrip {
            panels,
            windows: [side, front],
            scale: PANEL_H / height,
        })
    }

    /// Panel width of window `w`, pixels.
    fn width(&self, w: &Window) -> u32 {
        ((w.hi.x - w.lo.x) * self.scale).ceil() as u32
    }

    /// Image size: rows of up to [`COLUMNS`] panels, a side and a front row each.
    pub fn size(&self) -> (u32, u32) {
        let columns = self.panels.len().clamp(1, COLUMNS) as u32;
        let chunks = self.panels.len().div_ceil(COLUMNS).max(1) as u32;
        let widest = self
            .windows
            .iter()
            .map(|w| self.width(w))
            .max()
            .unwrap_or(1);
        let panel_h = PANEL_H as u32 + CAPTION_H;
        (
            columns * (widest + 8) + 8,
            TITLE_H + chunks * 2 * (panel_h + 8) + LEGEND_H,
        )
    }
}

/// Sutherland–Hodgman: `poly` clipped to the box `lo..hi`.
fn clip(poly: &[Point2<f64>], lo: Point2<f64>, hi: Point2<f64>) -> Vec<Point2<f64>> {
    let mut out = poly.to_vec();
    for (axis, bound, keep_below) in [
        (0, lo.x, false),
        (0, hi.x, true),
        (1, lo.y, false),
        (1, hi.y, true),
    ] {
        let inside = |p: &Point2<f64>| (p[axis] <= bound) == keep_below;
        let input = std::mem::take(&mut out);
        for (k, p) in input.iter().enumerate() {
            let q = &input[(k + 1) % input.len()];
            if inside(p) {
                out.push(*p);
            }
            if inside(p) != inside(q) {
                let f = (bound - p[axis]) / (q[axis] - p[axis]);
                out.push(p + (q - p) * f);
            }
        }
    }
    out
}

/// Draws the titled filmstrip.
pub fn draw_filmstrip(area: &Area, title: &str, film: &Filmstrip) -> Result<(), String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let centre = Pos::new(HPos::Center, VPos::Center);
    let (width, height) = area.dim_in_pixel();
    area.draw(&Text::new(
        title.to_string(),
        (width as i32 / 2, TITLE_H as i32 / 2),
        (FONT, 26)
            .into_font()
            .style(FontStyle::Bold)
            .color(&BLACK)
            .pos(centre),
    ))
    .map_err(e)?;
    let widest = film
        .windows
        .iter()
        .map(|w| film.width(w))
        .max()
        .unwrap_or(1) as i32;
    let panel_h = PANEL_H as i32 + CAPTION_H as i32;
    for (k, (snap, label)) in film.panels.iter().enumerate() {
        let (chunk, column) = ((k / COLUMNS) as i32, (k % COLUMNS) as i32);
        for (row, w) in film.windows.iter().enumerate() {
            let top = TITLE_H as i32 + (chunk * 2 + row as i32) * (panel_h + 8);
            let pw = film.width(w) as i32;
            let left = 8 + column * (widest + 8) + (widest - pw) / 2;
            // The side row carries the time and event; the front row its view name.
            let caption = match (row, label.is_empty()) {
                (1, _) => format!("front {:.1} ms", snap.time * 1e3),
                (_, true) => format!("side {:.1} ms", snap.time * 1e3),
                (_, false) => format!("side {:.1} ms: {label}", snap.time * 1e3),
            };
            let ink = if label.is_empty() { BLACK } else { TOUCH_FILL };
            // About 8 px a character: cut what would run into the next panel.
            let fit = (widest as usize / 8).max(8);
            let caption = match caption.chars().count() > fit {
                true => caption.chars().take(fit - 1).chain(['…']).collect(),
                false => caption,
            };
            area.draw(&Text::new(
                caption,
                (left + 2, top + CAPTION_H as i32 / 2),
                (FONT, 15)
                    .into_font()
                    .color(&ink)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(e)?;
            let origin = (left, top + CAPTION_H as i32);
            draw_panel(area, snap, w, film.scale, origin, pw).map_err(e)?;
        }
    }
    draw_legend(area, (width, height)).map_err(e)
}

type DrawResult = Result<
    (),
    plotters::drawing::DrawingAreaErrorKind<<BitMapBackend<'static> as DrawingBackend>::ErrorType>,
>;

/// One view of one snapshot with its top-left corner at `origin` (pixels).
fn draw_panel(
    area: &Area,
    snap: &Snapshot,
    w: &Window,
    scale: f64,
    origin: (i32, i32),
    pw: i32,
) -> DrawResult {
    let px = |p: &Point2<f64>| {
        (
            origin.0 + ((p.x - w.lo.x) * scale).round() as i32,
            origin.1 + ((w.hi.y - p.y) * scale).round() as i32,
        )
    };
    let ph = PANEL_H as i32;
    area.draw(&Rectangle::new(
        [origin, (origin.0 + pw, origin.1 + ph)],
        RGBColor(250, 250, 250).filled(),
    ))?;
    let fill = |poly: Vec<Point2<f64>>, colour: RGBColor, edge: RGBColor| -> Result<(), _> {
        let clipped = clip(&poly, w.lo, w.hi);
        if clipped.len() >= 3 {
            let pts: Vec<(i32, i32)> = clipped.iter().map(px).collect();
            area.draw(&Polygon::new(pts.clone(), colour.filled()))?;
            let closed: Vec<(i32, i32)> = pts.iter().copied().chain(pts.first().copied()).collect();
            area.draw(&PathElement::new(closed, edge.stroke_width(1)))?;
        }
        Ok(())
    };
    // Surfaces that are not bodies: meshes triangle by triangle, rectangles,
    // infinite planes seen edge-on as a line.
    for s in &snap.surfaces {
        let colour = if s.touching {
            TOUCHED_SURFACE
        } else {
            SURFACE_FILL
        };
        match (&s.shape, s.frame) {
            (WorldShape::Mesh { mesh, pose }, _) => {
                let v: Vec<Point2<f64>> = mesh
                    .vertices()
                    .iter()
                    .map(|v| w.view.project(&(pose * Point3::from(*v)).coords))
                    .collect();
                for t in mesh.triangles() {
                    let tri = t.iter().map(|&i| v[i as usize]).collect();
                    fill(tri, colour, colour)?;
                }
            }
            (WorldShape::Plane(p), _) => match p.rectangle {
                Some(r) => {
                    let (u, v) = (r.u.into_inner() * r.half_u, p.normal.cross(&r.u) * r.half_v);
                    let corners = [u + v, v - u, -u - v, u - v]
                        .iter()
                        .map(|c| w.view.project(&(p.point.coords + c)))
                        .collect();
                    fill(corners, colour, SURFACE_EDGE)?;
                }
                None if p.normal.dot(&w.view.depth()).abs() < 1e-9 => {
                    let n = Vector2::new(p.normal.dot(&w.view.u), p.normal.dot(&w.view.v));
                    let k = p.normal.dot(&p.point.coords);
                    if let Some([a, b]) = clip_line(n, k, w.lo, w.hi) {
                        area.draw(&PathElement::new(
                            [px(&a), px(&b)],
                            SURFACE_EDGE.stroke_width(3),
                        ))?;
                    }
                }
                None => {}
            },
            (WorldShape::Ellipsoid(el), frame) if !matches!(frame, Frame::Body(_)) => {
                fill(
                    ellipsoid_silhouette(el, &w.view).outline(ELLIPSE_POINTS),
                    colour,
                    SURFACE_EDGE,
                )?;
            }
            _ => {}
        }
    }
    // Bodies, far ones first.
    let mut bodies: Vec<(f64, &super::kinematics::PlacedSurface)> = snap
        .surfaces
        .iter()
        .filter(|s| matches!(s.frame, Frame::Body(_)))
        .filter_map(|s| match &s.shape {
            WorldShape::Ellipsoid(el) => Some((-w.view.depth().dot(&el.centre().coords), s)),
            _ => None,
        })
        .collect();
    bodies.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (_, s) in bodies {
        if let WorldShape::Ellipsoid(el) = &s.shape {
            let colour = if s.touching { TOUCH_FILL } else { BODY_FILL };
            fill(
                ellipsoid_silhouette(el, &w.view).outline(ELLIPSE_POINTS),
                colour,
                BODY_EDGE,
            )?;
        }
    }
    for belt in &snap.belts {
        for seg in belt.windows(2) {
            let ends: Vec<Point2<f64>> = seg.iter().map(|p| w.view.project(&p.coords)).collect();
            let inside: Vec<(i32, i32)> = clip(&ends, w.lo, w.hi).iter().map(px).collect();
            if inside.len() >= 2 {
                area.draw(&PathElement::new(inside, BELT.stroke_width(3)))?;
            }
        }
    }
    area.draw(&Rectangle::new(
        [origin, (origin.0 + pw, origin.1 + ph)],
        RGBColor(160, 160, 160).stroke_width(1),
    ))?;
    // A 0.5 m scale bar in the upper right.
    let bar = (0.5 * scale).round() as i32;
    let y = origin.1 + 24;
    let x1 = origin.0 + pw - 10;
    area.draw(&PathElement::new(
        [(x1 - bar, y), (x1, y)],
        BLACK.stroke_width(2),
    ))?;
    area.draw(&Text::new(
        "0.5 m",
        (x1 - bar / 2, y - 10),
        (FONT, 13)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Center)),
    ))?;
    Ok(())
}

/// The key to the fills along the bottom.
fn draw_legend(area: &Area, (width, height): (u32, u32)) -> DrawResult {
    let y = height as i32 - LEGEND_H as i32 / 2;
    let entries = [
        (BODY_FILL, "body"),
        (SURFACE_FILL, "vehicle / world surface"),
        (TOUCH_FILL, "body in contact"),
        (TOUCHED_SURFACE, "surface it touches"),
        (BELT, "belt webbing"),
    ];
    let mut x = (width as i32 - entries.len() as i32 * 230) / 2;
    for (colour, label) in entries {
        area.draw(&Rectangle::new(
            [(x, y - 8), (x + 26, y + 8)],
            colour.filled(),
        ))?;
        area.draw(&Text::new(
            label,
            (x + 34, y),
            (FONT, 16)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
        x += 230;
    }
    Ok(())
}
