//! The goal systems: the desired velocity in `Plan`, arrivals and waypoints in `Record`.

use std::sync::Arc;

use bevy_ecs::prelude::{Has, Query, Res, ResMut, Resource};
use glam::DVec2;
use swarmsim_api::{
    DesiredVelocity, Kinematics, Removed, Robot, RunStop, SimClock, for_each_robot,
};

use super::goal_progress::GoalProgress;
use super::goal_velocity::goal_velocity;
use super::stuck_detector::StuckDetector;
use crate::scenario::{GoalParams, RobotTask};

/// The reason [`RunStop`] gives when every robot with a final goal has arrived.
pub const ALL_ARRIVED: &str = "all_arrived";

/// Every robot's task (by id) and `[goals]`.
#[derive(Resource, Clone, Debug)]
pub struct GoalTable {
    /// Each robot's task, if it has one.
    pub tasks: Arc<Vec<Option<RobotTask>>>,
    /// `[goals]`.
    pub params: GoalParams,
}

impl GoalTable {
    /// Robot `id`'s task.
    pub fn task(&self, id: u32) -> Option<&RobotTask> {
        self.tasks.get(id as usize).and_then(Option::as_ref)
    }
}

/// Moves `progress` on after the robot was seen at `position` at `time`: the next
/// waypoint once it is within the arrival radius of the current one, the arrival once
/// it is within it of its last goal (or the first point again on a patrol).
pub fn advance(
    progress: &mut GoalProgress,
    task: &RobotTask,
    position: DVec2,
    time: f64,
    arrival_radius: f64,
) {
    if progress.arrived_at.is_some() {
        return;
    }
    // Several points may be within reach at once (waypoints closer together than the
    // arrival radius); each counts in turn, at the same time.
    for _ in 0..task.points.len() {
        if (position - task.points[progress.next]).length() > arrival_radius {
            return;
        }
        if progress.next + 1 < task.points.len() {
            progress.next += 1;
        } else if task.looping {
            progress.next = 0;
            return;
        } else {
            progress.arrived_at = Some(time);
            progress.arrival_point = Some(position);
            return;
        }
    }
}

/// The progress of a robot that starts `task` at `position` at `time`: already past
/// every point within the arrival radius.
pub fn start_task(
    task: &RobotTask,
    position: DVec2,
    time: f64,
    arrival_radius: f64,
) -> GoalProgress {
    let mut progress = GoalProgress::new(position);
    advance(&mut progress, task, position, time, arrival_radius);
    progress
}

/// `Plan`: each robot with a task regulates to [`goal_velocity`] towards the point it
/// heads for (after arrival, its last goal: it holds there).
pub fn seek_goals(
    table: Res<GoalTable>,
    mut robots: Query<(&Robot, &Kinematics, &GoalProgress, &mut DesiredVelocity)>,
) {
    let table = &*table;
    let (v0, slow) = (table.params.v0, table.params.slow_radius);
    for_each_robot!(robots, |(robot, k, progress, mut v_des)| {
        if let Some(task) = table.task(robot.id) {
            v_des.0 = goal_velocity(k.position, task.points[progress.next], v0, slow);
        }
    });
}

/// `Record`: path lengths, waypoints and arrivals from the state after the step, the
/// stuck snapshot at the start of its window, and the stop once all have arrived. Removed
/// robots are seen too (they arrived, and keep their slots in the snapshot).
pub fn track_goals(
    table: Res<GoalTable>,
    clock: Res<SimClock>,
    mut stuck: ResMut<StuckDetector>,
    mut stop: ResMut<RunStop>,
    mut robots: Query<(&Robot, &Kinematics, &mut GoalProgress, Has<Removed>)>,
) {
    // The final observation sees the state the last step already recorded.
    if clock.final_observation {
        return;
    }
    let table = &*table;
    let time = swarmsim_api::step_time(clock.step + 1, clock.dt);
    let radius = table.params.arrival_radius;
    for_each_robot!(robots, |(robot, k, mut progress, _)| {
        if let Some(task) = table.task(robot.id)
            && progress.arrived_at.is_none()
        {
            progress.path_length += (k.position - progress.last).length();
            progress.last = k.position;
            advance(&mut progress, task, k.position, time, radius);
        }
    });
    if clock.step + 1 == stuck.snapshot_step {
        stuck.take_snapshot(robots.iter().map(|(r, k, _, _)| (r.id, k.position)));
    }
    if table.params.stop_when_arrived {
        let mut finite_tasks = robots
            .iter()
            .filter(|(r, _, _, _)| table.task(r.id).is_some_and(|t| !t.looping))
            .peekable();
        if finite_tasks.peek().is_some() && finite_tasks.all(|(_, _, p, _)| p.arrived_at.is_some())
        {
            stop.request(ALL_ARRIVED);
        }
    }
}
