//! `arrivals.png`: for runs with goals, the number of robots that have reached their
//! goal against time, with the number that have one to reach.

use plotters::coord::Shift;
use plotters::prelude::{DashedLineSeries, DrawingArea, DrawingBackend, LineSeries};
use plotters::style::Color;

use super::figure_header::draw_header;
use super::figure_output::{DrawFailure, Figure};
use super::figure_size::ARRIVALS_SIZE;
use super::palette::{GOAL_GREEN, REFERENCE};
use super::run_record::RunRecord;
use super::time_chart::{YValues, build_time_chart, draw_legend, legend_line};

/// The arrivals figure of one run with goals.
pub struct ArrivalsFigure<'a> {
    /// The run.
    pub record: &'a RunRecord,
}

impl ArrivalsFigure<'_> {
    /// The cumulative arrival count as a staircase from 0 to the end of the run.
    fn staircase(&self) -> Vec<(f64, f64)> {
        let mut times: Vec<f64> = self
            .record
            .goals
            .iter()
            .filter_map(|g| g.time_to_goal_s)
            .collect();
        times.sort_by(f64::total_cmp);
        let mut points = vec![(0.0, 0.0)];
        for (n, &t) in times.iter().enumerate() {
            points.push((t, n as f64));
            points.push((t, n as f64 + 1.0));
        }
        points.push((self.record.summary.sim_time, times.len() as f64));
        points
    }
}

impl Figure for ArrivalsFigure<'_> {
    fn file_stem(&self) -> &'static str {
        "arrivals"
    }

    fn size(&self) -> (u32, u32) {
        ARRIVALS_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure> {
        let goals = &self.record.goals;
        let finite = goals.iter().filter(|g| g.looping == 0).count();
        let stairs = self.staircase();
        let arrived = stairs.last().map_or(0.0, |p| p.1);
        let stuck = goals.iter().filter(|g| g.stuck == 1).count();
        let patrols = goals.len() - finite;
        let patrolling = if patrols > 0 {
            format!(" ({patrols} patrol and never arrive)")
        } else {
            String::new()
        };
        let detail = format!(
            "{} robots with a goal{patrolling}: arrived {arrived}, stuck {stuck}",
            goals.len()
        );
        let body = draw_header(
            root,
            &format!("{}: arrivals over time", self.record.summary.title()),
            &detail,
        )?;
        let end = self.record.summary.sim_time;
        let mut chart = build_time_chart(
            &body,
            (0.0, end),
            (0.0, (finite as f64 * 1.08).max(5.0)),
            "robots arrived",
            YValues::Counts,
        )?;
        let style = GOAL_GREEN.stroke_width(2);
        chart
            .draw_series(LineSeries::new(stairs, style))?
            .label("arrived so far")
            .legend(legend_line(style));
        let all = REFERENCE.stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, finite as f64), (end, finite as f64)],
                8,
                5,
                all,
            ))?
            .label(format!("robots with a last goal ({finite})"))
            .legend(legend_line(all));
        draw_legend(&mut chart)
    }
}
