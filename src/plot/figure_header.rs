//! The title block every figure starts with: a bold-sized title and a line of detail.

use plotters::coord::Shift;
use plotters::prelude::{BLACK, DrawingArea, DrawingBackend, IntoFont, RGBColor, WHITE};
use plotters::style::Color;

use super::figure_font::FONT_FAMILY;
use super::figure_output::DrawFailure;

/// Height of the title block (px).
const HEADER_HEIGHT: u32 = 62;

/// Clears `root`, writes `title` and `detail` at its top, and returns the area below.
pub fn draw_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    detail: &str,
) -> Result<DrawingArea<DB, Shift>, DrawFailure> {
    root.fill(&WHITE)?;
    let (header, body) = root.split_vertically(HEADER_HEIGHT);
    header.draw_text(title, &(FONT_FAMILY, 24).into_font().color(&BLACK), (16, 8))?;
    header.draw_text(
        detail,
        &(FONT_FAMILY, 16).into_font().color(&RGBColor(70, 70, 70)),
        (16, 38),
    )?;
    Ok(body)
}

/// The text style of axis descriptions, tick labels and legends.
pub fn label_font() -> plotters::style::TextStyle<'static> {
    (FONT_FAMILY, 16).into_font().color(&BLACK.mix(0.9))
}
