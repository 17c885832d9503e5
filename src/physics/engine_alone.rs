//! The engine's limit for a swarm: the robots' bodies and colliders stepped by rapier
//! alone, with no sensing, no controller, no membership pass and no collision
//! bookkeeping, for `swarmsim bench` to measure how far the pipeline is from it.

use glam::DVec2;
use rapier2d_f64::prelude::*;

use super::collider_owner::robot_filter;
use super::engine_settings::integration_parameters;
use super::physics_plugin::physics_params;
use super::physics_world::{PhysicsParams, RobotBody};
use super::robot_bodies::{robot_body, robot_collider};
use crate::scenario::Scenario;

/// The robots of a swarm as bare rapier bodies: the simulator's bodies, colliders and
/// integration parameters, without obstacles or forces.
pub struct EngineAlone {
    bodies: RigidBodySet,
    colliders: ColliderSet,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    ccd: CCDSolver,
    pipeline: PhysicsPipeline,
    integration: IntegrationParameters,
    handles: Vec<RigidBodyHandle>,
}

impl EngineAlone {
    /// One body per robot, at its initial position and velocity, built as the simulator
    /// builds it for `params`.
    pub fn new(params: &PhysicsParams, robots: &[RobotBody]) -> Self {
        let mut bodies = RigidBodySet::with_capacity(robots.len());
        let mut colliders = ColliderSet::with_capacity(robots.len());
        let filter = robot_filter(params.robot_contacts);
        let handles = robots
            .iter()
            .zip(0u32..)
            .map(|(robot, id)| {
                let body = bodies.insert(robot_body(
                    robot.position,
                    robot.velocity,
                    robot.rotation_locked,
                    id,
                ));
                colliders.insert_with_parent(
                    robot_collider(SharedShape::ball(robot.radius), robot.mass, filter, id),
                    body,
                    &mut bodies,
                );
                body
            })
            .collect();
        Self {
            bodies,
            colliders,
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            pipeline: super::engine_pipeline::engine_pipeline(),
            integration: integration_parameters(params.dt, params.substeps, params.length_unit),
            handles,
        }
    }

    /// The robots of `scenario` at their initial state (rotation-locked, as the
    /// simulator builds them), with the scenario's engine set-up.
    pub fn for_scenario(scenario: &Scenario) -> Self {
        let robots: Vec<RobotBody> = scenario
            .robots
            .iter()
            .map(|r| {
                let body = scenario.groups[r.group as usize].body;
                RobotBody {
                    position: r.position,
                    velocity: r.velocity,
                    rotation_locked: true,
                    radius: body.radius,
                    mass: body.mass,
                }
            })
            .collect();
        Self::new(&physics_params(scenario), &robots)
    }

    /// Advances every body by one step.
    pub fn step(&mut self) {
        self.pipeline.step(
            DVec2::ZERO,
            &self.integration,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
    }

    /// Position and velocity of robot `id`.
    pub fn robot_state(&self, id: u32) -> (DVec2, DVec2) {
        let body = &self.bodies[self.handles[id as usize]];
        (body.translation(), body.linvel())
    }
}
