//! `collisions.png`: for swarms, the cumulative number of collisions against time, by
//! kind.

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, LineSeries};
use plotters::style::{Color, RGBColor};

use super::collision_events::CollisionEventKind;
use super::figure_header::draw_header;
use super::figure_output::{DrawFailure, Figure};
use super::figure_size::COLLISIONS_SIZE;
use super::palette::COLLISION_RED;
use super::run_record::RunRecord;
use super::time_chart::{YValues, build_time_chart, draw_legend, legend_line};

/// Colour of the robot-robot count, kept apart from the robot-obstacle red.
const ROBOT_ROBOT: RGBColor = RGBColor(120, 30, 140);

/// The collision-count figure of one run.
pub struct CollisionCountFigure<'a> {
    /// The run.
    pub record: &'a RunRecord,
}

impl CollisionCountFigure<'_> {
    /// The cumulative count of `kind` as a staircase from 0 to the end of the run.
    fn staircase(&self, kind: CollisionEventKind) -> Vec<(f64, f64)> {
        let mut points = vec![(0.0, 0.0)];
        let mut count = 0.0;
        for c in self.record.collisions.iter().filter(|c| c.kind == kind) {
            points.push((c.t, count));
            count += 1.0;
            points.push((c.t, count));
        }
        points.push((self.record.summary.sim_time, count));
        points
    }
}

impl Figure for CollisionCountFigure<'_> {
    fn file_stem(&self) -> &'static str {
        "collisions"
    }

    fn size(&self) -> (u32, u32) {
        COLLISIONS_SIZE
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), DrawFailure> {
        let obstacle = self.staircase(CollisionEventKind::RobotObstacle);
        let robot = self.staircase(CollisionEventKind::RobotRobot);
        let (n_obstacle, n_robot) = (
            obstacle.last().map_or(0.0, |p| p.1),
            robot.last().map_or(0.0, |p| p.1),
        );
        let detail = format!(
            "{} robots; collisions as they start (engine contacts): robot-obstacle {n_obstacle}, robot-robot {n_robot}",
            self.record.robots()
        );
        let body = draw_header(
            root,
            &format!("{}: collisions over time", self.record.summary.title()),
            &detail,
        )?;
        let top = (n_obstacle.max(n_robot) * 1.08).max(5.0);
        let mut chart = build_time_chart(
            &body,
            (0.0, self.record.summary.sim_time),
            (0.0, top),
            "collisions so far",
            YValues::Counts,
        )?;
        for (points, colour, label) in [
            (obstacle, COLLISION_RED, "robot-obstacle"),
            (robot, ROBOT_ROBOT, "robot-robot"),
        ] {
            let style = colour.stroke_width(2);
            chart
                .draw_series(LineSeries::new(points, style))?
                .label(label)
                .legend(legend_line(style));
        }
        draw_legend(&mut chart)
    }
}
