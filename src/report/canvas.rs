//! Shared drawing set-up: the embedded font, rendering into a memory buffer,
//! PNG encoding and the atomic write, and the colours of all figures.

use super::atomic::write_atomically;
use super::error::ReportError;
use image::ImageEncoder;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::register_font;
use std::path::Path;
use std::sync::OnceLock;

/// Font family name under which the embedded DejaVu Sans is registered.
pub const FONT: &str = "sans-serif";

/// A drawing area over an in-memory RGB bitmap.
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Line colours for successive series: Tableau 10, readable on white and
/// distinguishable in print.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The `i`-th palette colour (cycling).
pub fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Registers DejaVu Sans (regular and bold) with plotters once per process;
/// plotters' `ab_glyph` backend knows no system fonts.
fn register_fonts() -> Result<(), String> {
    static DONE: OnceLock<bool> = OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        let regular = register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let bold = register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
        regular.is_ok() && bold.is_ok()
    });
    ok.then_some(())
        .ok_or_else(|| "the embedded DejaVu font could not be loaded".to_string())
}

/// Renders a `width × height` vector image with `draw` on a white
/// background and writes it to `path` as SVG, atomically.
pub fn render_svg(
    path: &Path,
    (width, height): (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), String>,
) -> Result<(), ReportError> {
    let render = |message: String| ReportError::Render {
        path: path.to_path_buf(),
        message,
    };
    // Text is measured with the embedded font even though SVG names it.
    register_fonts().map_err(render)?;
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, (width, height)).into_drawing_area();
        area.fill(&WHITE).map_err(|e| render(e.to_string()))?;
        draw(&area).map_err(render)?;
        area.present().map_err(|e| render(e.to_string()))?;
    }
    write_atomically(path, text.as_bytes()).map_err(|e| ReportError::io(path, e))
}

/// Renders a `width × height` image with `draw` on a white background, then
/// writes it to `path` as PNG, atomically; returns the PNG bytes.
pub fn render_png(
    path: &Path,
    (width, height): (u32, u32),
    draw: impl FnOnce(&Area) -> Result<(), String>,
) -> Result<Vec<u8>, ReportError> {
    let render = |message: String| ReportError::Render {
        path: path.to_path_buf(),
        message,
    };
    register_fonts().map_err(render)?;
    let mut pixels = vec![255u8; width as usize * height as usize * 3];
    {
        let area = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
        draw(&area).map_err(render)?;
        area.present().map_err(|e| render(e.to_string()))?;
    }
    let mut png = Vec::new();
    // Fast deflate with the Sub filter: plots are mostly flat colour, so the
    // files stay small while encoding takes a fraction of the default's time.
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    PngEncoder::new_with_quality(&mut png, CompressionType::Fast, FilterType::Sub)
        .write_image(&pixels, width, height, image::ColorType::Rgb8)
        .map_err(|e| render(format!("PNG encoding: {e}")))?;
    write_atomically(path, &png).map_err(|e| ReportError::io(path, e))?;
    Ok(png)
}
