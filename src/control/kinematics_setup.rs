//! The robot models' set-up: each robot's kinematics component (its group's model), a
//! differential drive's initial heading and wheels, and the drive systems that turn
//! forces into body forces.

use bevy_ecs::prelude::IntoScheduleConfigs;
use swarmsim_api::{
    ActuateSystems, DriveState, KinematicsModel, PluginContext, StepSystems,
    for_every_robot_entity, not_final_observation,
};

use super::control_systems::{saturate_forces, saturate_group_forces};
use super::drive_systems::{HeadingTrig, drive_robots, drive_wheeled_robots, turn_robots};
use crate::scenario::Scenario;

/// Gives every robot the scenario's kinematics and, for a differential drive, its initial
/// heading: the `[[robots]]` entry's `heading`, else the direction of its initial
/// velocity, else 0. The double integrator installs nothing, so its runs are unchanged.
pub(super) fn install_kinematics(ctx: &mut PluginContext<'_>) {
    let scenario = ctx.world.resource::<Scenario>();
    let models: Vec<KinematicsModel> = (0..ctx.robots.len())
        .map(|id| {
            if id < scenario.robots.len() {
                scenario.kinematics_of(id)
            } else {
                scenario.kinematics
            }
        })
        .collect();
    if models
        .iter()
        .all(|m| *m == KinematicsModel::DoubleIntegrator)
    {
        return;
    }
    let any_heading = models.iter().any(KinematicsModel::has_heading);
    let headings: Vec<f64> = ctx
        .robots
        .iter()
        .enumerate()
        .map(|(id, r)| {
            let given = scenario.robots.get(id).and_then(|init| init.heading);
            given.unwrap_or(if r.velocity == glam::DVec2::ZERO {
                0.0
            } else {
                r.velocity.y.atan2(r.velocity.x)
            })
        })
        .collect();
    let velocities: Vec<glam::DVec2> = ctx.robots.iter().map(|r| r.velocity).collect();
    for_every_robot_entity(ctx.world, |id, mut entity| {
        let kinematics = models[id as usize];
        // Double integrators of a mixed run keep no component, so that the limits
        // system (which skips robots with one) still saturates their force.
        if kinematics == KinematicsModel::DoubleIntegrator {
            return;
        }
        entity.insert(kinematics);
        if kinematics.has_heading() {
            let heading = super::robot_drive::wrap_angle(headings[id as usize]);
            // The wheels start at the forward part of the initial velocity.
            let (sin, cos) = super::robot_drive::heading_sin_cos(heading);
            let forward = velocities[id as usize].dot(glam::DVec2::new(cos, sin));
            entity.insert(DriveState {
                heading,
                turn_rate: 0.0,
                left_wheel: forward,
                right_wheel: forward,
            });
            entity.insert(HeadingTrig::EMPTY);
        }
    });
    ctx.step.add_systems(
        (drive_robots, drive_wheeled_robots)
            .after(saturate_forces)
            .after(saturate_group_forces)
            .in_set(ActuateSystems::Limit),
    );
    if any_heading {
        ctx.snapshot()
            .component::<DriveState>("control.drive_state");
        ctx.step.add_systems(
            turn_robots
                .run_if(not_final_observation)
                .in_set(StepSystems::Writeback),
        );
    }
}
