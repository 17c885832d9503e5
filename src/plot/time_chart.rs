//! A chart of a quantity against time, with the marked times drawn as labelled lines.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{
    Cartesian2d, ChartBuilder, ChartContext, DashedLineSeries, DrawingArea, DrawingBackend,
    PathElement, RGBColor, SeriesLabelPosition, Text, WHITE,
};
use plotters::style::{Color, IntoFont};

use super::figure_font::FONT_FAMILY;
use super::figure_header::label_font;
use super::figure_output::DrawFailure;
use super::marked_times::MarkedTime;
use super::palette::MARKED_TIME;

/// A chart whose x axis is time (s).
pub type TimeChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// What the vertical axis counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YValues {
    /// Measured quantities: any tick spacing.
    Continuous,
    /// Counts: whole-number ticks only.
    Counts,
}

/// Builds a time chart on `area` over `t` and `y`, with `y_desc` on the vertical axis.
pub fn build_time_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    t: (f64, f64),
    y: (f64, f64),
    y_desc: &str,
    values: YValues,
) -> Result<TimeChart<'a, DB>, DrawFailure> {
    let t_end = if t.1 > t.0 { t.1 } else { t.0 + 1.0 };
    let y_top = if y.1 > y.0 { y.1 } else { y.0 + 1e-3 };
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .margin_right(32)
        .x_label_area_size(44)
        .y_label_area_size(80)
        .build_cartesian_2d(t.0..t_end, y.0..y_top)?;
    let count_format = |v: &f64| format!("{v:.0}");
    let mut mesh = chart.configure_mesh();
    if values == YValues::Counts {
        // At most one label per whole number, so that no two labels round alike.
        mesh.y_labels(((y_top - y.0).floor() as usize + 1).clamp(2, 11))
            .y_label_formatter(&count_format);
    }
    mesh.x_desc("t (s)")
        .y_desc(y_desc)
        .label_style(label_font())
        .axis_desc_style(label_font())
        .max_light_lines(4)
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    Ok(chart)
}

/// Draws each marked time as a dashed vertical line labelled at the top.
pub fn draw_marked_times<DB: DrawingBackend>(
    chart: &mut TimeChart<'_, DB>,
    marks: &[MarkedTime],
) -> Result<(), DrawFailure> {
    let y = chart.y_range();
    for mark in marks {
        chart.draw_series(DashedLineSeries::new(
            [(mark.t, y.start), (mark.t, y.end)],
            5,
            5,
            MARKED_TIME.stroke_width(1),
        ))?;
        chart.draw_series(std::iter::once(Text::new(
            mark.label.to_string(),
            (mark.t, y.end),
            (FONT_FAMILY, 18).into_font().color(&MARKED_TIME),
        )))?;
    }
    Ok(())
}

/// Draws the legend of the labelled series in the upper-right corner.
pub fn draw_legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut TimeChart<'a, DB>,
) -> Result<(), DrawFailure> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(label_font())
        .draw()?;
    Ok(())
}

/// A legend swatch: a short horizontal line in `style`.
pub fn legend_line(
    style: plotters::style::ShapeStyle,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style)
}

/// The range of `values` (finite ones), padded by 8% so that lines clear the frame.
pub fn padded_range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = 0.08 * (hi - lo).max(1e-3);
    (lo - pad, hi + pad)
}
