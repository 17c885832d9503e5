//! The physics stages' set-up: the engine world, force hand-over, the step, write-back
//! and contact events.

use bevy_ecs::prelude::IntoScheduleConfigs;
use swarmsim_api::{
    ActuateSystems, Plugin, PluginContext, PluginError, StepSystems, not_final_observation,
};

use super::collision_detector::CollisionDetector;
use super::engine_membership::ProximityCoverage;
use super::engine_scale::scenario_length_unit;
use super::physics_systems::{
    StepEvents, apply_forces, apply_payload_forces, detect_collisions, refresh_final_contacts,
    step_physics, write_back, write_back_payloads,
};
use super::physics_world::{PhysicsParams, PhysicsWorld, RobotBody};
use crate::model::{core_stage_identity, refuse_stage_keys};
use crate::scenario::{EngineBodies, Scenario};

/// Whether this pass is the final observation after the last step.
fn is_final_observation(clock: bevy_ecs::prelude::Res<swarmsim_api::SimClock>) -> bool {
    clock.final_observation
}

/// rapier: one body per robot (every robot the run starts with, plugins' included),
/// fixed obstacle colliders, contacts as collisions.
///
/// Installs [`PhysicsWorld`], [`CollisionDetector`] and [`StepEvents`]; runs
/// [`apply_forces`] and [`apply_payload_forces`] in [`ActuateSystems::Apply`],
/// [`step_physics`] in [`StepSystems::Physics`], [`write_back`] and
/// [`write_back_payloads`] in [`StepSystems::Writeback`] and [`detect_collisions`] in
/// [`StepSystems::Events`]. Payloads plugins spawn become engine bodies once every plugin
/// is built.
#[derive(Debug, Default, Clone, Copy)]
pub struct PhysicsPlugin;

impl Plugin for PhysicsPlugin {
    core_stage_identity!(
        "physics",
        "rapier bodies, colliders and joints; the engine step; contacts as collision events (core stage, always built)",
    );

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let scenario = ctx.world.resource::<Scenario>();
        let thresholds = scenario.contact_thresholds();
        let robots: Vec<RobotBody> = ctx
            .robots
            .iter()
            .enumerate()
            .map(|(id, r)| {
                let body = scenario
                    .robots
                    .get(id)
                    .map_or(scenario.robot_model(), |_| scenario.group_of(id).body);
                RobotBody {
                    position: r.position,
                    velocity: r.velocity,
                    rotation_locked: r.rotation_locked,
                    radius: body.radius,
                    mass: body.mass,
                }
            })
            .collect();
        let physics = PhysicsWorld::new(
            physics_params(scenario),
            scenario.obstacles.clone(),
            &robots,
        );
        ctx.world.insert_resource(physics);
        ctx.world
            .insert_resource(CollisionDetector::new(thresholds));
        ctx.world.init_resource::<StepEvents>();
        // `StepEvents` is not saved: each step's Physics fills it before Events reads it.
        let mut snapshot = ctx.snapshot();
        snapshot.custom(
            "physics.engine",
            |world| world.resource::<PhysicsWorld>().save_state(),
            |world, bytes, _| world.resource_mut::<PhysicsWorld>().restore_state(bytes),
        );
        snapshot.resource::<CollisionDetector>("physics.collision_detector");
        ctx.step.add_systems(
            (apply_forces, apply_payload_forces)
                .run_if(not_final_observation)
                .in_set(ActuateSystems::Apply),
        );
        ctx.step
            .add_systems(step_physics.in_set(StepSystems::Physics));
        ctx.step
            .add_systems((write_back, write_back_payloads).in_set(StepSystems::Writeback));
        // The final observation sees the contacts the last step made.
        ctx.step.add_systems(
            (
                refresh_final_contacts.run_if(is_final_observation),
                detect_collisions,
            )
                .chain()
                .in_set(StepSystems::Events),
        );
        Ok(())
    }
}

/// The engine set-up a scenario asks for.
pub fn physics_params(scenario: &Scenario) -> PhysicsParams {
    let sim = scenario.simulation;
    let thresholds = scenario.contact_thresholds();
    let length_unit = scenario_length_unit(scenario);
    PhysicsParams {
        dt: scenario.dt,
        substeps: sim.substeps,
        robot_radius: scenario.max_robot_radius(),
        robot_contacts: sim.robot_contacts,
        collider_tolerance: sim.collider_tolerance,
        collider_deviation: scenario.max_collider_deviation,
        // Gaps are complete only as far as the shortest-sighted robot senses.
        coverage: ProximityCoverage {
            obstacles: scenario.min_sensing_range(),
            robots: if scenario.controller.avoid_robots {
                scenario.min_sensing_range()
            } else {
                PhysicsWorld::robot_contact_reach(length_unit).max(thresholds.release)
            },
        },
        length_unit,
        every_robot_in_engine: sim.engine_bodies == EngineBodies::AllRobots,
    }
}
