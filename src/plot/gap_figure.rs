//! `gap.png`: the gap to the closest sensed obstacle against time, with the reference
//! gaps of the controller and the sensing range as horizontal lines.

use plotters::coord::Shift;
use plotters::prelude::{Cross, DashedLineSeries, DrawingArea, DrawingBackend, LineSeries};
use plotters::style::Color;

use super::collision_events::CollisionEventKind;
use super::figure_header::draw_header;
use super::figure_output::{DrawFailure, Figure};
use super::figure_size::GAP_SIZE;
use super::marked_times::MarkedTime;
use super::palette::{COLLISION_RED, MARKED_TIME, REFERENCE, SECOND_REFERENCE, robot_colour};
use super::reference_gaps::ReferenceGap;
use super::run_record::RunRecord;
use super::time_chart::{YValues, build_time_chart, draw_legend, draw_marked_times, legend_line};
use super::trajectory_table::TrajectoryTable;
use super::velocity_figure::list;

/// The gap figure of one run.
pub struct GapFigure<'a> {
    /// The run.
    pub record: &'a RunRecord,
    /// Its trajectory.
    pub table: &'a TrajectoryTable,
    /// Robots drawn.
    pub robots: Vec<u32>,
    /// The marked times.
    pub marks: Vec<MarkedTime>,
    /// Horizontal reference lines.
    pub references: Vec<ReferenceGap>,
}

impl Figure for GapFigure<'_> {
    fn file_stem(&self) -> &'static str {
        "gap"
    }

    fn size(&self) -> (u32, u32) {
        GAP_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure> {
        let table = self.table;
        let dc = self.record.scenario.sensing_range;
        let min_gaps: Vec<f64> = self.robots.iter().map(|&r| self.min_gap(r)).collect();
        let smallest = min_gaps.iter().copied().fold(f64::INFINITY, f64::min);
        let detail = format!(
            "{}; gap from the robot's rim to the closest sensed obstacle, empty while none is within δc; smallest {}",
            list(&self.robots),
            if smallest.is_finite() {
                format!("{smallest:.4} m")
            } else {
                "none sensed".to_string()
            }
        );
        let body = draw_header(
            root,
            &format!(
                "{}: gap to the closest obstacle",
                self.record.summary.title()
            ),
            &detail,
        )?;
        let t = (table.times[0], *table.times.last().expect("frames exist"));
        let bottom = if smallest < 0.0 {
            1.1 * smallest
        } else {
            -0.03 * dc
        };
        let mut chart = build_time_chart(
            &body,
            t,
            (bottom, 1.08 * dc),
            "gap (m)",
            YValues::Continuous,
        )?;
        draw_marked_times(&mut chart, &self.marks)?;
        let contact = COLLISION_RED.mix(0.6).stroke_width(1);
        chart
            .draw_series(LineSeries::new([(t.0, 0.0), (t.1, 0.0)], contact))?
            .label("contact (gap 0)")
            .legend(legend_line(contact));
        let range = MARKED_TIME.stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new([(t.0, dc), (t.1, dc)], 3, 4, range))?
            .label(format!("δc = {dc} m (sensing range)"))
            .legend(legend_line(range));
        for (index, reference) in self.references.iter().enumerate() {
            // The first line is delta_e; later ones get their own colour and dash.
            let (colour, dash, space) = if index == 0 {
                (REFERENCE, 10, 6)
            } else {
                (SECOND_REFERENCE, 16, 4)
            };
            let style = colour.stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(
                    [(t.0, reference.gap), (t.1, reference.gap)],
                    dash,
                    space,
                    style,
                ))?
                .label(reference.label.clone())
                .legend(legend_line(style));
        }
        for (index, &robot) in self.robots.iter().enumerate() {
            let style = robot_colour(index).stroke_width(2);
            let mut labelled = false;
            for segment in self.sensed_segments(robot) {
                let series = chart.draw_series(LineSeries::new(segment, style))?;
                if !labelled {
                    series
                        .label(format!("robot {robot} (min {:.4} m)", min_gaps[index]))
                        .legend(legend_line(style));
                    labelled = true;
                }
            }
        }
        let hits: Vec<f64> = self
            .record
            .collisions
            .iter()
            .filter(|c| {
                c.kind == CollisionEventKind::RobotObstacle && self.robots.contains(&c.robot)
            })
            .map(|c| c.t)
            .collect();
        if !hits.is_empty() {
            chart
                .draw_series(
                    hits.iter()
                        .map(|&tc| Cross::new((tc, 0.0), 6, COLLISION_RED.stroke_width(2))),
                )?
                .label(format!("collision with an obstacle ({})", hits.len()))
                .legend(|(x, y)| Cross::new((x + 10, y), 6, COLLISION_RED.stroke_width(2)));
        }
        draw_legend(&mut chart)
    }
}

impl GapFigure<'_> {
    /// Runs of consecutive frames in which `robot` senses an obstacle.
    fn sensed_segments(&self, robot: u32) -> Vec<Vec<(f64, f64)>> {
        let mut segments: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut current: Vec<(f64, f64)> = Vec::new();
        for (t, s) in self.table.robot_series(robot as usize) {
            if s.gap.is_finite() {
                current.push((t, s.gap as f64));
            } else if !current.is_empty() {
                segments.push(std::mem::take(&mut current));
            }
        }
        if !current.is_empty() {
            segments.push(current);
        }
        segments
    }

    fn min_gap(&self, robot: u32) -> f64 {
        self.table
            .robot_series(robot as usize)
            .map(|(_, s)| s.gap as f64)
            .filter(|g| g.is_finite())
            .fold(f64::INFINITY, f64::min)
    }
}
