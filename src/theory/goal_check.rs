//! What `swarmsim check` says about goals: which of the paper's guarantees still hold
//! when `v_des` comes from a goal, and goals placed too close to an obstacle.

use serde::Serialize;

use crate::model::{CheckWarning, WarningKind};
use crate::scenario::Scenario;

/// The goal part of the check report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GoalCheck {
    /// Robots with a goal.
    pub robots_with_goals: usize,
    /// The bound on `|v_des(x)|` the goal field keeps: `v0` (m/s).
    pub v_des_bound: f64,
    /// Obstacle avoidance still holds: the head-on clearance and the force bound are
    /// evaluated at `v_des_bound`, and nothing in their proofs needs `v_des` constant.
    pub obstacle_avoidance_holds: bool,
    /// The paper proves convergence to a constant `v_des` and the absence of traps under
    /// Eq. (49); it says nothing about reaching a goal: this is always `false`.
    pub goal_reaching_guaranteed: bool,
    /// The same in words.
    pub statement: String,
}

/// A goal closer than this many robot radii plus the sensing range to an obstacle is
/// warned about: the robot must settle where repulsion is active.
const NEAR_OBSTACLE_RADII: f64 = 1.0;

/// The goal check and its warnings; `None` without goals.
pub fn goal_check(scenario: &Scenario) -> Option<(GoalCheck, Vec<CheckWarning>)> {
    let plan = &scenario.navigation;
    let params = plan.params.filter(|_| plan.has_goals())?;
    let r = scenario.robot_radius;
    let reach = NEAR_OBSTACLE_RADII * r + scenario.sensing_range;
    let mut warnings = Vec::new();
    for (id, task) in plan.tasks.iter().enumerate() {
        let Some(task) = task else { continue };
        for (j, &point) in task.points.iter().enumerate() {
            let mut nearest: Option<(u32, f64)> = None;
            scenario.obstacles.for_each_near(point, r + reach, |i, o| {
                let gap = o.project(point).signed_distance - r;
                if gap < reach && nearest.is_none_or(|(_, g)| gap < g) {
                    nearest = Some((i, gap));
                }
            });
            if let Some((i, gap)) = nearest {
                let what = if j + 1 == task.points.len() {
                    "goal".to_string()
                } else {
                    format!("waypoint {j}")
                };
                warnings.push(CheckWarning::new(
                    WarningKind::GoalNearObstacle,
                    format!(
                        "robot {id}'s {what} ({:.4}, {:.4}) leaves a gap of {gap:.4} m to obstacle {i}, within the sensing range {} m: the robot settles where repulsion pushes it off the goal, and may never come within the arrival radius {} m",
                        point.x, point.y, scenario.sensing_range, params.arrival_radius
                    ),
                ));
            }
        }
    }
    warnings.push(CheckWarning::new(
        WarningKind::GoalsOutsideTheory,
        "robots seek goals: the paper's results are for a constant v_des. Obstacle avoidance still holds for any v_des field bounded by v0 (the head-on clearance above is evaluated at that bound), but neither convergence nor reaching the goal is guaranteed; deadlocks between robots and saddles behind obstacles can stop robots short of their goals",
    ));
    Some((
        GoalCheck {
            robots_with_goals: plan.tasks.iter().flatten().count(),
            v_des_bound: params.v0,
            obstacle_avoidance_holds: true,
            goal_reaching_guaranteed: false,
            statement: format!(
                "|v_des(x)| <= v0 = {} m/s everywhere: the obstacle guarantees hold at that speed; reaching the goals is not guaranteed",
                params.v0
            ),
        },
        warnings,
    ))
}
