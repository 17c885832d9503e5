//! A chart of the plane in metres with equal scaling on both axes, and the obstacles
//! drawn on it at their true shapes.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{
    Cartesian2d, ChartBuilder, ChartContext, DrawingArea, DrawingBackend, PathElement, Polygon,
    RGBColor, Text,
};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont};

use crate::geometry::Obstacle;

use super::equal_aspect::WorldBox;
use super::figure_font::FONT_FAMILY;
use super::figure_header::label_font;
use super::figure_output::DrawFailure;
use super::obstacle_outline::obstacle_outline;
use super::palette::{OBSTACLE_EDGE, OBSTACLE_FILL};

/// A chart whose coordinates are world metres.
pub type WorldChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Space for the axis tick labels and descriptions (px).
const X_LABEL_AREA: u32 = 48;
const Y_LABEL_AREA: u32 = 68;

/// Builds a chart on `area` that shows at least `world`, with equal metres per pixel on
/// both axes; returns it with that scale.
pub fn build_world_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    world: WorldBox,
    caption: Option<&str>,
) -> Result<(WorldChart<'a, DB>, f64), DrawFailure> {
    let builder = |x: std::ops::Range<f64>, y: std::ops::Range<f64>| {
        let mut builder = ChartBuilder::on(area);
        builder
            .margin(12)
            .margin_right(28)
            .x_label_area_size(X_LABEL_AREA)
            .y_label_area_size(Y_LABEL_AREA);
        if let Some(caption) = caption {
            builder.caption(caption, (FONT_FAMILY, 18).into_font());
        }
        builder.build_cartesian_2d(x, y)
    };
    // The plotting area's pixel size does not depend on the ranges: measure it on a
    // provisional chart, then build the real one with ranges of equal scale.
    let provisional = builder(0.0..1.0, 0.0..1.0)?;
    let pixels = provisional.plotting_area().dim_in_pixel();
    let (fitted, metres_per_pixel) = world.fitted_to(pixels);
    let mut chart = builder(fitted.min.x..fitted.max.x, fitted.min.y..fitted.max.y)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .label_style(label_font())
        .axis_desc_style(label_font())
        .max_light_lines(4)
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    Ok((chart, metres_per_pixel))
}

/// Most obstacles that get their index written on them; beyond that the numbers hide
/// the field.
const MAX_NUMBERED_OBSTACLES: usize = 12;

/// Draws every obstacle filled, outlined with chords of at most half a pixel, and (for
/// a few obstacles) numbered with its index in the output files.
pub fn draw_obstacles<DB: DrawingBackend>(
    chart: &mut WorldChart<'_, DB>,
    obstacles: &[Obstacle],
    metres_per_pixel: f64,
) -> Result<(), DrawFailure> {
    for (index, obstacle) in obstacles.iter().enumerate() {
        let outline: Vec<(f64, f64)> = obstacle_outline(obstacle, 0.5 * metres_per_pixel)
            .into_iter()
            .map(|p| (p.x, p.y))
            .collect();
        chart.draw_series(std::iter::once(Polygon::new(
            outline.clone(),
            OBSTACLE_FILL.filled(),
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            outline,
            OBSTACLE_EDGE.stroke_width(2),
        )))?;
        if obstacles.len() > MAX_NUMBERED_OBSTACLES {
            continue;
        }
        chart.draw_series(std::iter::once(Text::new(
            index.to_string(),
            (obstacle.center.x, obstacle.center.y),
            (FONT_FAMILY, 16)
                .into_font()
                .color(&OBSTACLE_EDGE)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    Ok(())
}

/// The world box of the obstacles.
pub fn obstacles_box(obstacles: &[Obstacle]) -> Option<WorldBox> {
    obstacles
        .iter()
        .map(|o| {
            let h = o.aabb_half_extents();
            WorldBox {
                min: o.center - h,
                max: o.center + h,
            }
        })
        .reduce(WorldBox::union)
}
