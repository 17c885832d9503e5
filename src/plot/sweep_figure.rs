//! The campaign figure: a metric over one axis as a line with error bars (mean ± one
//! standard deviation over replicates), or over two axes as a heat map, with optional
//! reference curves (for example bounds from `swarmsim check`).

use plotters::coord::Shift;
use plotters::prelude::{
    ChartBuilder, Circle, DashedLineSeries, DrawingArea, DrawingBackend, LineSeries, PathElement,
    Rectangle, SeriesLabelPosition, Text, WHITE,
};
use plotters::style::{Color, IntoFont, RGBColor};

use super::figure_font::FONT_FAMILY;
use super::figure_header::{draw_header, label_font};
use super::figure_output::{DrawFailure, Figure};
use super::palette::{REFERENCE, SECOND_REFERENCE, density_colour, robot_colour};
use super::sweep_series::SweepSeries;
use super::time_chart::draw_legend;

/// Pixel size of the campaign figure.
pub const SWEEP_SIZE: (u32, u32) = (1200, 850);

/// A reference curve: x as a function of y (a heat map), or a constant x.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepReference {
    /// Legend text.
    pub label: String,
    /// `(x, y)` points; one point with a line plot draws a vertical line at x.
    pub points: Vec<(f64, f64)>,
}

/// The figure.
#[derive(Debug, Clone)]
pub struct SweepFigure {
    /// Title.
    pub title: String,
    /// Detail line.
    pub detail: String,
    /// x axis title.
    pub x_label: String,
    /// y axis title (heat map) or the metric's name (line).
    pub y_label: String,
    /// The metric's name (colour bar of a heat map).
    pub metric: String,
    /// The data.
    pub series: SweepSeries,
    /// Reference curves.
    pub references: Vec<SweepReference>,
    /// Draw x on a log scale.
    pub log_x: bool,
}

impl Figure for SweepFigure {
    fn file_stem(&self) -> &'static str {
        "sweep"
    }

    fn size(&self) -> (u32, u32) {
        SWEEP_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure> {
        let body = draw_header(root, &self.title, &self.detail)?;
        if self.series.ys.is_empty() {
            self.draw_line(&body)
        } else {
            self.draw_heat_map(&body)
        }
    }
}

/// Cell edges around sorted centres: midpoints, and half a step beyond the ends.
fn edges(centres: &[f64]) -> Vec<f64> {
    if centres.len() == 1 {
        let half = (centres[0].abs() * 0.1).max(0.5);
        return vec![centres[0] - half, centres[0] + half];
    }
    let mut e = vec![centres[0] - (centres[1] - centres[0]) / 2.0];
    e.extend(centres.windows(2).map(|w| (w[0] + w[1]) / 2.0));
    let n = centres.len();
    e.push(centres[n - 1] + (centres[n - 1] - centres[n - 2]) / 2.0);
    e
}

fn reference_colour(i: usize) -> RGBColor {
    [REFERENCE, SECOND_REFERENCE, RGBColor(200, 80, 0)][i % 3]
}

impl SweepFigure {
    /// x in plot coordinates (its logarithm on a log scale).
    fn u(&self, x: f64) -> f64 {
        if self.log_x { x.log10() } else { x }
    }

    fn x_text(&self, u: f64) -> String {
        let x = if self.log_x { 10f64.powf(u) } else { u };
        let text = format!("{x:.3}");
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    }

    fn draw_line<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawFailure> {
        let s = &self.series;
        let points: Vec<(f64, f64, f64)> =
            s.xs.iter()
                .enumerate()
                .filter_map(|(i, &x)| s.cells.get(&(i, 0)).map(|c| (self.u(x), c.mean, c.sd)))
                .collect();
        let us: Vec<f64> = s.xs.iter().map(|&x| self.u(x)).collect();
        let e = edges(&us);
        let low = points
            .iter()
            .map(|p| p.1 - p.2)
            .fold(f64::INFINITY, f64::min)
            .min(0.0);
        let high = points
            .iter()
            .map(|p| p.1 + p.2)
            .fold(f64::NEG_INFINITY, f64::max);
        let high = if high > low {
            high + 0.08 * (high - low)
        } else {
            low + 1.0
        };
        let mut chart = ChartBuilder::on(area)
            .margin(16)
            .margin_right(32)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(e[0]..*e.last().expect("two edges"), low..high)?;
        let x_text = |u: &f64| self.x_text(*u);
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_text)
            .label_style(label_font())
            .axis_desc_style(label_font())
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        let colour = robot_colour(0);
        chart
            .draw_series(LineSeries::new(
                points.iter().map(|p| (p.0, p.1)),
                colour.stroke_width(2),
            ))?
            .label("mean ± sd over runs")
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2)));
        // Error bars: a vertical stroke from mean - sd to mean + sd with caps 2% of the
        // x range wide.
        let cap = 0.01 * (e[e.len() - 1] - e[0]);
        chart.draw_series(points.iter().flat_map(|&(u, mean, sd)| {
            [
                vec![(u, mean - sd), (u, mean + sd)],
                vec![(u - cap, mean - sd), (u + cap, mean - sd)],
                vec![(u - cap, mean + sd), (u + cap, mean + sd)],
            ]
            .into_iter()
            .map(move |line| PathElement::new(line, colour.stroke_width(2)))
        }))?;
        chart.draw_series(
            points
                .iter()
                .map(|p| Circle::new((p.0, p.1), 4, colour.filled())),
        )?;
        for (i, reference) in self.references.iter().enumerate() {
            let colour = reference_colour(i);
            for &(x, _) in &reference.points {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(self.u(x), low), (self.u(x), high)],
                        8,
                        5,
                        colour.stroke_width(2),
                    ))?
                    .label(&reference.label)
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2))
                    });
            }
        }
        draw_legend(&mut chart)
    }

    fn draw_heat_map<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawFailure> {
        let s = &self.series;
        let (plot, bar) = area.split_horizontally(area.dim_in_pixel().0 - 150);
        let us: Vec<f64> = s.xs.iter().map(|&x| self.u(x)).collect();
        let xe = edges(&us);
        let ye = edges(&s.ys);
        let (lo, hi) = s
            .cells
            .values()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
                (lo.min(c.mean), hi.max(c.mean))
            });
        let level = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        let mut chart = ChartBuilder::on(&plot)
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(
                xe[0]..*xe.last().expect("edges"),
                ye[0]..*ye.last().expect("edges"),
            )?;
        let x_text = |u: &f64| self.x_text(*u);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&x_text)
            .label_style(label_font())
            .axis_desc_style(label_font())
            .draw()?;
        chart.draw_series(s.cells.iter().map(|(&(ix, iy), c)| {
            Rectangle::new(
                [(xe[ix], ye[iy]), (xe[ix + 1], ye[iy + 1])],
                density_colour(level(c.mean)).filled(),
            )
        }))?;
        for (i, reference) in self.references.iter().enumerate() {
            let colour = reference_colour(i);
            let line: Vec<(f64, f64)> = reference
                .points
                .iter()
                .map(|&(x, y)| (self.u(x), y))
                .collect();
            chart
                .draw_series(DashedLineSeries::new(line, 10, 6, colour.stroke_width(3)))?
                .label(&reference.label)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(3))
                });
        }
        if !self.references.is_empty() {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(180, 180, 180))
                .label_font(label_font())
                .draw()?;
        }
        // The colour bar: the metric's mean from its smallest to its largest value.
        let (_, height) = bar.dim_in_pixel();
        let (top, bottom) = (30i32, height as i32 - 70);
        let steps = 100;
        for k in 0..steps {
            let f0 = k as f64 / steps as f64;
            let y0 = bottom - ((bottom - top) as f64 * (f0 + 1.0 / steps as f64)) as i32;
            let y1 = bottom - ((bottom - top) as f64 * f0) as i32;
            bar.draw(&Rectangle::new(
                [(20, y0), (50, y1)],
                density_colour(f0).filled(),
            ))?;
        }
        bar.draw(&Rectangle::new(
            [(20, top), (50, bottom)],
            RGBColor(120, 120, 120).stroke_width(1),
        ))?;
        let font = (FONT_FAMILY, 15).into_font();
        bar.draw(&Text::new(format!("{hi:.3}"), (56, top - 6), font.clone()))?;
        bar.draw(&Text::new(
            format!("{lo:.3}"),
            (56, bottom - 8),
            font.clone(),
        ))?;
        bar.draw(&Text::new(
            format!("mean {}", self.metric),
            (4, bottom + 14),
            font,
        ))?;
        Ok(())
    }
}
