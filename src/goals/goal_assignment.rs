//! Goals read and set from outside the step (the Python bindings): each robot's goal,
//! whether it arrived, and new goals mid-run.

use std::sync::Arc;

use bevy_ecs::prelude::{Entity, Has, World};
use glam::DVec2;
use swarmsim_api::{Kinematics, Removed, Robot, SimClock};

use super::goal_progress::GoalProgress;
use super::goal_systems::{GoalTable, start_task};
use crate::scenario::RobotTask;

/// Robot `entity`'s last goal, if it has a task.
pub fn goal_of(world: &World, entity: Entity) -> Option<DVec2> {
    let table = world.get_resource::<GoalTable>()?;
    let robot = world.get::<Robot>(entity)?;
    table.task(robot.id).map(RobotTask::goal)
}

/// Whether robot `entity` has reached its last goal.
pub fn has_arrived(world: &World, entity: Entity) -> bool {
    world
        .get::<GoalProgress>(entity)
        .is_some_and(|p| p.arrived_at.is_some())
}

/// Gives every robot one new goal, `goals[id]`, from its current position: its
/// waypoints, arrival and path so far are dropped, and the new path is measured from
/// here. A robot that has left the world (`on_arrival = "remove"`) keeps its task and
/// arrival: its entry of `goals` is checked but not used. Needs the goal stage, which
/// `[goals]` in the scenario installs.
pub fn assign_goals(world: &mut World, goals: &[DVec2]) -> Result<(), String> {
    let Some(table) = world.get_resource::<GoalTable>() else {
        return Err(
            "setting goals needs a `[goals]` table in the scenario (it gives v0 and the radii)"
                .into(),
        );
    };
    let params = table.params;
    let robots: Vec<(Entity, u32, DVec2, bool)> = world
        .query::<(Entity, &Robot, &Kinematics, Has<Removed>)>()
        .iter(world)
        .map(|(e, r, k, removed)| (e, r.id, k.position, removed))
        .collect();
    if goals.len() != robots.len() {
        return Err(format!(
            "{} goals for {} robots: give one per robot",
            goals.len(),
            robots.len()
        ));
    }
    if let Some((id, g)) = goals.iter().enumerate().find(|(_, g)| !g.is_finite()) {
        return Err(format!(
            "goals must be finite; robot {id} has [{}, {}]",
            g.x, g.y
        ));
    }
    let clock = world.resource::<SimClock>();
    let time = swarmsim_api::step_time(clock.step, clock.dt);
    let mut tasks = vec![None; robots.len()];
    let old = world.resource::<GoalTable>().tasks.clone();
    for &(entity, id, position, removed) in &robots {
        if removed {
            tasks[id as usize] = old.get(id as usize).cloned().flatten();
            continue;
        }
        let task = RobotTask {
            points: vec![goals[id as usize]],
            looping: false,
        };
        let progress = start_task(&task, position, time, params.arrival_radius);
        world.entity_mut(entity).insert(progress);
        tasks[id as usize] = Some(task);
    }
    world.resource_mut::<GoalTable>().tasks = Arc::new(tasks);
    Ok(())
}
