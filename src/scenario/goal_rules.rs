//! Goals and per-robot desired velocities from the scenario keys: a spawn group's goal
//! rule applied to the positions it placed, a listed robot's `goal` and `waypoints`, and
//! the checks every goal passes (finite, in reach of the world, clear of obstacles).

use std::ops::Range;

use glam::DVec2;

use crate::geometry::{BoxArena, ObstacleIndex};

use super::goal_schema::GoalsSection;
use super::navigation_plan::{GoalParams, NavigationPlan, RobotTask};
use super::numeric_limits::{MAX_COORDINATE, MAX_LENGTH, MAX_SPEED};
use super::schema::ScenarioFile;
use super::spawn_goal_rule::group_goals;
use super::validated_scenario::RobotInit;
use swarmsim_api::physical_bounds::length_rule;

/// A bad goal key: the dotted key, the value to show, and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalError {
    /// Dotted key path, e.g. `spawn[1].goal.points`.
    pub key: String,
    /// The offending value.
    pub value: String,
    /// What is wrong.
    pub message: String,
}

pub(super) fn error(
    key: impl Into<String>,
    value: impl std::fmt::Display,
    message: impl Into<String>,
) -> GoalError {
    GoalError {
        key: key.into(),
        value: value.to_string(),
        message: message.into(),
    }
}

/// What the goal checks need of the resolved world.
pub struct GoalWorld<'a> {
    /// Every obstacle, walls included.
    pub obstacles: &'a ObstacleIndex,
    /// The arena, if any.
    pub arena: Option<&'a BoxArena>,
    /// Robot radius (m).
    pub radius: f64,
}

/// The navigation plan of `file`'s robots, placed as `robots` (listed robots first, then
/// each spawn group's `groups` range).
pub fn resolve_navigation(
    file: &ScenarioFile,
    robots: &[RobotInit],
    groups: &[Range<usize>],
    world: &GoalWorld<'_>,
) -> Result<NavigationPlan, GoalError> {
    let mut plan = NavigationPlan {
        tasks: vec![None; robots.len()],
        v_des: vec![None; robots.len()],
        params: None,
    };
    let mut first_goal_key = None;
    for (i, entry) in file.robots.iter().enumerate() {
        let key = |field: &str| format!("robots[{i}].{field}");
        if let Some(v) = entry.v_des {
            plan.v_des[i] = Some(velocity(&key("v_des"), v)?);
        }
        let Some(goal) = entry.goal else {
            if !entry.waypoints.is_empty() || entry.looping {
                let field = if entry.looping { "loop" } else { "waypoints" };
                return Err(error(
                    key(field),
                    "…",
                    "needs `goal`: the waypoints are visited on the way to it",
                ));
            }
            continue;
        };
        if entry.v_des.is_some() {
            return Err(error(
                key("v_des"),
                format!("{:?}", entry.v_des.unwrap_or_default()),
                "a robot with a `goal` takes its desired velocity from it; give `goal` or `v_des`, not both",
            ));
        }
        let mut points = Vec::with_capacity(entry.waypoints.len() + 1);
        for (j, w) in entry.waypoints.iter().enumerate() {
            let wkey = format!("robots[{i}].waypoints[{j}]");
            let pair: [f64; 2] = w
                .as_slice()
                .try_into()
                .map_err(|_| error(&wkey, format!("{w:?}"), "must be a pair [x, y]"))?;
            points.push(checked_goal(&wkey, pair, world, &format!("robot {i}"))?);
        }
        points.push(checked_goal(
            &key("goal"),
            goal,
            world,
            &format!("robot {i}"),
        )?);
        first_goal_key.get_or_insert_with(|| key("goal"));
        plan.tasks[i] = Some(RobotTask {
            points,
            looping: entry.looping,
        });
    }
    for (g, (group, range)) in file.spawn.iter().zip(groups).enumerate() {
        let starts: Vec<DVec2> = robots[range.clone()].iter().map(|r| r.position).collect();
        if let Some(v) = group.v_des {
            let v = velocity(&format!("spawn[{g}].v_des"), v)?;
            if group.goal.is_some() {
                return Err(error(
                    format!("spawn[{g}].v_des"),
                    format!("{v:?}"),
                    "a group with a `goal` rule takes its desired velocity from the goals; give `goal` or `v_des`, not both",
                ));
            }
            for id in range.clone() {
                plan.v_des[id] = Some(v);
            }
        }
        let Some(rule) = &group.goal else { continue };
        let goals = group_goals(g, group, rule, &starts)?;
        for (nth, (id, goal)) in range.clone().zip(goals).enumerate() {
            let key = format!("spawn[{g}].goal");
            let who = format!("robot {id} (spawn[{g}], number {nth} of the group)");
            let goal = checked_goal(&key, goal.to_array(), world, &who)?;
            plan.tasks[id] = Some(RobotTask {
                points: vec![goal],
                looping: false,
            });
        }
        first_goal_key.get_or_insert_with(|| format!("spawn[{g}].goal"));
    }
    // A plan with no goal or no own velocity keeps no per-robot list of `None`s: at a
    // million robots the two lists took 56 MB, twice over (the scenario and its copy in
    // the world).
    if !plan.tasks.iter().any(Option::is_some) {
        plan.tasks = Vec::new();
    }
    if !plan.v_des.iter().any(Option::is_some) {
        plan.v_des = Vec::new();
    }
    plan.params = match (&file.goals, first_goal_key) {
        (Some(section), _) => Some(goal_params(section, world.radius)?),
        (None, Some(key)) => {
            return Err(error(
                key,
                "…",
                "robots with goals need a `[goals]` table giving at least `v0`, the preferred speed",
            ));
        }
        (None, None) => None,
    };
    Ok(plan)
}

/// `[goals]`, checked.
fn goal_params(section: &GoalsSection, radius: f64) -> Result<GoalParams, GoalError> {
    let positive = |key: &str, value: f64, max: f64| {
        if value.is_finite() && value > 0.0 && value <= max {
            Ok(value)
        } else {
            Err(error(
                format!("goals.{key}"),
                value,
                format!("must be a finite number greater than zero and at most {max:e}"),
            ))
        }
    };
    // Radii and distances are lengths, with the one rule every size has.
    let length = |key: &str, value: f64| match length_rule(value) {
        None => Ok(value),
        Some(reason) => Err(error(format!("goals.{key}"), value, reason)),
    };
    Ok(GoalParams {
        v0: positive("v0", section.v0, MAX_SPEED)?,
        slow_radius: length("slow_radius", section.slow_radius)?,
        arrival_radius: length("arrival_radius", section.arrival_radius)?,
        on_arrival: section.on_arrival,
        stop_when_arrived: section.stop_when_arrived,
        stuck_window: positive("stuck_window", section.stuck_window, MAX_LENGTH)?,
        stuck_distance: length("stuck_distance", section.stuck_distance.unwrap_or(radius))?,
    })
}

fn velocity(key: &str, v: [f64; 2]) -> Result<DVec2, GoalError> {
    let v = DVec2::from(v);
    if v.is_finite() && v.length() <= MAX_SPEED {
        Ok(v)
    } else {
        Err(error(
            key,
            format!("{:?}", v.to_array()),
            format!("must hold two finite numbers, at most {MAX_SPEED:e} m/s in magnitude"),
        ))
    }
}

/// `p` if it is finite, in range, inside the arena and clear of every obstacle by the
/// robot's radius (a robot centred there would not overlap anything).
fn checked_goal(
    key: &str,
    p: [f64; 2],
    world: &GoalWorld<'_>,
    who: &str,
) -> Result<DVec2, GoalError> {
    let point = DVec2::from(p);
    if !(point.is_finite() && point.abs().max_element() <= MAX_COORDINATE) {
        return Err(error(
            key,
            format!("{p:?}"),
            format!(
                "the goal of {who} must hold two finite coordinates of magnitude at most {MAX_COORDINATE:e} m"
            ),
        ));
    }
    if let Some(arena) = world.arena {
        let lo = arena.min + DVec2::splat(world.radius);
        let hi = arena.max - DVec2::splat(world.radius);
        if point.cmplt(lo).any() || point.cmpgt(hi).any() {
            return Err(error(
                key,
                format!("{p:?}"),
                format!(
                    "the goal {p:?} of {who} is outside the arena [{}, {}] x [{}, {}] (less than a robot radius from a wall)",
                    arena.min.x, arena.max.x, arena.min.y, arena.max.y
                ),
            ));
        }
    }
    let mut blocking = None;
    world.obstacles.for_each_near(point, world.radius, |i, o| {
        if blocking.is_none() && o.project(point).signed_distance - world.radius <= 0.0 {
            blocking = Some(i);
        }
    });
    if let Some(i) = blocking {
        return Err(error(
            key,
            format!("{p:?}"),
            format!(
                "the goal {p:?} of {who} is inside obstacle {i} (or closer to it than the robot radius {} m): the robot could never reach it",
                world.radius
            ),
        ));
    }
    Ok(point)
}
