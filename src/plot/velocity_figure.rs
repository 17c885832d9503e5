//! `velocity.png`: the paper's Figs. 9, 11 and 13. vx and vy against time for the
//! selected robots, v_des dashed, closest-obstacle switches as thin vertical lines.

use plotters::coord::Shift;
use plotters::prelude::{DashedLineSeries, DrawingArea, DrawingBackend, LineSeries, PathElement};
use plotters::style::Color;

use super::closest_obstacle_switches::switch_times;
use super::figure_header::draw_header;
use super::figure_output::{DrawFailure, Figure};
use super::figure_size::VELOCITY_SIZE;
use super::marked_times::MarkedTime;
use super::palette::{REFERENCE, robot_colour};
use super::run_record::RunRecord;
use super::time_chart::{
    YValues, build_time_chart, draw_legend, draw_marked_times, legend_line, padded_range,
};
use super::trajectory_table::{RobotSample, TrajectoryTable};

/// The velocity figure of one run.
pub struct VelocityFigure<'a> {
    /// The run; it must have a trajectory.
    pub record: &'a RunRecord,
    /// The trajectory of the run.
    pub table: &'a TrajectoryTable,
    /// Robots drawn.
    pub robots: Vec<u32>,
    /// The marked times.
    pub marks: Vec<MarkedTime>,
}

/// One velocity component.
struct Component {
    name: &'static str,
    value: fn(&RobotSample) -> f32,
    desired: f64,
}

impl Figure for VelocityFigure<'_> {
    fn file_stem(&self) -> &'static str {
        "velocity"
    }

    fn size(&self) -> (u32, u32) {
        VELOCITY_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure> {
        let switches: Vec<Vec<f64>> = self
            .robots
            .iter()
            .map(|&r| switch_times(self.table, r as usize))
            .collect();
        let total: usize = switches.iter().map(Vec::len).sum();
        let v_des = self.record.scenario.controller.v_des;
        let detail = format!(
            "{}; v_des = ({}, {}) m/s dashed; thin vertical lines: {total} closest-obstacle switches",
            list(&self.robots),
            v_des.x,
            v_des.y
        );
        let body = draw_header(
            root,
            &format!("{}: velocity", self.record.summary.title()),
            &detail,
        )?;
        let panels = body.split_evenly((2, 1));
        let components = [
            Component {
                name: "vx",
                value: |s| s.vx,
                desired: v_des.x,
            },
            Component {
                name: "vy",
                value: |s| s.vy,
                desired: v_des.y,
            },
        ];
        for (panel, component) in panels.iter().zip(&components) {
            self.draw_component(panel, component, &switches)?;
        }
        Ok(())
    }
}

impl VelocityFigure<'_> {
    fn draw_component<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        component: &Component,
        switches: &[Vec<f64>],
    ) -> Result<(), DrawFailure> {
        let table = self.table;
        let t = (table.times[0], *table.times.last().expect("frames exist"));
        let values = self
            .robots
            .iter()
            .flat_map(|&r| {
                table
                    .robot_series(r as usize)
                    .map(|(_, s)| (component.value)(s) as f64)
            })
            .chain(std::iter::once(component.desired));
        let y = padded_range(values);
        let mut chart = build_time_chart(
            area,
            t,
            y,
            &format!("{} (m/s)", component.name),
            YValues::Continuous,
        )?;
        for (index, times) in switches.iter().enumerate() {
            let style = robot_colour(index).mix(0.35).stroke_width(1);
            chart.draw_series(
                times
                    .iter()
                    .map(|&ts| PathElement::new(vec![(ts, y.0), (ts, y.1)], style)),
            )?;
        }
        draw_marked_times(&mut chart, &self.marks)?;
        let dashed = REFERENCE.stroke_width(2);
        chart
            .draw_series(DashedLineSeries::new(
                [(t.0, component.desired), (t.1, component.desired)],
                10,
                6,
                dashed,
            ))?
            .label(format!(
                "v_des,{} = {} m/s",
                &component.name[1..],
                component.desired
            ))
            .legend(legend_line(dashed));
        for (index, &robot) in self.robots.iter().enumerate() {
            let style = robot_colour(index).stroke_width(2);
            chart
                .draw_series(LineSeries::new(
                    table
                        .robot_series(robot as usize)
                        .map(|(ts, s)| (ts, (component.value)(s) as f64)),
                    style,
                ))?
                .label(format!("robot {robot}"))
                .legend(legend_line(style));
        }
        draw_legend(&mut chart)
    }
}

/// `robot 0`, `robots 0, 1, 2` (shortened for long lists).
pub fn list(robots: &[u32]) -> String {
    let shown: Vec<String> = robots.iter().take(12).map(u32::to_string).collect();
    let more = robots.len().saturating_sub(12);
    let noun = if robots.len() == 1 { "robot" } else { "robots" };
    if more > 0 {
        format!("{noun} {} and {more} more", shown.join(", "))
    } else {
        format!("{noun} {}", shown.join(", "))
    }
}
