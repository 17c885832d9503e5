//! The rapier world: every set the engine keeps, its set-up, and the step.

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use rapier2d_f64::prelude::*;

use swarmsim_api::NeighborGrid;

use super::collider_owner::robot_filter;
use super::contact_events::EventCollector;
use super::engine_membership::{BodyParams, EngineMembership, ProximityCoverage, RobotState};
use super::engine_settings::integration_parameters;
use super::robot_bodies::robot_inverse_mass;
use crate::geometry::ObstacleIndex;

/// A robot body to create: initial state, and whether its rotation is locked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotBody {
    /// Initial position (m).
    pub position: DVec2,
    /// Initial velocity (m/s).
    pub velocity: DVec2,
    /// Robots are rotation-locked unless welded to a payload that turns.
    pub rotation_locked: bool,
    /// The robot's own radius (m).
    pub radius: f64,
    /// The robot's own mass (kg).
    pub mass: f64,
}

/// How the engine is set up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsParams {
    /// Time step (s).
    pub dt: f64,
    /// Solver substeps per step; 1 makes free motion exactly semi-implicit Euler.
    pub substeps: usize,
    /// The largest robot radius (m): the reach of robot-robot queries.
    pub robot_radius: f64,
    /// Whether robots collide physically with each other.
    pub robot_contacts: bool,
    /// Largest allowed distance of a contact polygon from its curved obstacle (m).
    pub collider_tolerance: f64,
    /// The largest distance of any obstacle's contact polygon from its true shape, as
    /// validated (m).
    pub collider_deviation: f64,
    /// What sensing measures each step, which decides the robots the engine must step.
    pub coverage: ProximityCoverage,
    /// The engine's length unit (m), which its tolerances scale with
    /// ([`engine_length_unit`](super::engine_length_unit)).
    pub length_unit: f64,
    /// Keep every robot in the engine all the time instead of only those near a contact
    /// (the same trajectories, slower; for checks and comparisons).
    pub every_robot_in_engine: bool,
}

/// All rapier state of a simulation, and the state of every robot.
///
/// Every robot has an engine body, created in id order so that the engine orders contact
/// pairs as it would with every body live, but only the bodies of robots a contact could
/// reach this step are enabled (see [`EngineMembership`]); every other robot moves as the
/// free body it is, by the engine's own arithmetic, without the engine's per-body cost.
/// Curved obstacles get their contact polygons when a robot first comes near. With
/// payloads, or when asked, every robot stays in the engine.
#[derive(Resource)]
pub struct PhysicsWorld {
    pub(super) bodies: RigidBodySet,
    pub(super) colliders: ColliderSet,
    pub(super) islands: IslandManager,
    pub(super) broad_phase: BroadPhaseBvh,
    pub(super) narrow_phase: NarrowPhase,
    pub(super) impulse_joints: ImpulseJointSet,
    pub(super) multibody_joints: MultibodyJointSet,
    pub(super) soft_bodies: SoftBodySet,
    pub(super) ccd: CCDSolver,
    pub(super) pipeline: PhysicsPipeline,
    pub(super) integration: IntegrationParameters,
    pub(super) events: EventCollector,
    pub(super) robots: Vec<RobotState>,
    /// The distinct robot bodies, indexed by [`RobotState::body`].
    pub(super) body_params: Vec<BodyParams>,
    /// The ball of each distinct robot body, shared by the colliders of its robots (one
    /// allocation per body, not per robot).
    pub(super) robot_shapes: Vec<SharedShape>,
    pub(super) robot_bodies: Vec<RigidBodyHandle>,
    /// Robots whose engine body is enabled, in id order.
    pub(super) engine_robots: Vec<u32>,
    /// Robots whose engine body was disabled at the start of the last step.
    pub(super) released: Vec<u32>,
    pub(super) membership: EngineMembership,
    pub(super) every_robot_in_engine: bool,
    pub(super) robot_filter: Group,
    pub(super) payload_bodies: Vec<RigidBodyHandle>,
    pub(super) obstacles: std::sync::Arc<ObstacleIndex>,
    /// Each obstacle's collider, and whether it has its true contact shape yet.
    pub(super) obstacle_colliders: Vec<(ColliderHandle, bool)>,
    pub(super) collider_tolerance: f64,
    pub(super) max_collider_deviation: f64,
}

impl PhysicsWorld {
    /// Builds fixed colliders for `obstacles` (the scenario's shared index) and the state
    /// of `robots`, ids following the slice order.
    pub fn new(
        params: PhysicsParams,
        obstacles: std::sync::Arc<ObstacleIndex>,
        robots: &[RobotBody],
    ) -> Self {
        let integration = integration_parameters(params.dt, params.substeps, params.length_unit);
        // One probe body per distinct body, not per robot.
        let mut body_params: Vec<BodyParams> = Vec::new();
        let mut body_of = |radius: f64, mass: f64| {
            if let Some(i) = body_params
                .iter()
                .position(|b| (b.radius, b.mass) == (radius, mass))
            {
                return i as u32;
            }
            body_params.push(BodyParams {
                radius,
                mass,
                inverse_mass: robot_inverse_mass(radius, mass),
            });
            (body_params.len() - 1) as u32
        };
        let robot_states = robots
            .iter()
            .map(|r| RobotState {
                position: r.position,
                velocity: r.velocity,
                force: DVec2::ZERO,
                nearest_obstacle: f64::NEG_INFINITY,
                nearest_robot: f64::NEG_INFINITY,
                idle_steps: 0,
                in_engine: false,
                rotation_locked: r.rotation_locked,
                removed: false,
                body: body_of(r.radius, r.mass),
            })
            .collect();
        let robot_shapes = body_params
            .iter()
            .map(|b| SharedShape::ball(b.radius))
            .collect();
        let mut world = Self {
            // Sized once: the arenas grow by doubling and fill every slot they reserve, so
            // a million robots would otherwise hold up to twice the memory they need.
            bodies: RigidBodySet::with_capacity(robots.len()),
            colliders: ColliderSet::with_capacity(obstacles.len() + robots.len()),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            pipeline: super::engine_pipeline::engine_pipeline(),
            integration,
            events: EventCollector::default(),
            robots: robot_states,
            body_params,
            robot_shapes,
            robot_bodies: Vec::with_capacity(robots.len()),
            engine_robots: Vec::new(),
            released: Vec::new(),
            membership: EngineMembership {
                prediction: integration.prediction_distance(),
                collider_deviation: params.collider_deviation,
                robot_radius: params.robot_radius,
                robot_contacts: params.robot_contacts,
                coverage: params.coverage,
                dt: params.dt,
                substeps: params.substeps.max(1),
            },
            every_robot_in_engine: false,
            robot_filter: robot_filter(params.robot_contacts),
            payload_bodies: Vec::new(),
            obstacle_colliders: Vec::with_capacity(obstacles.len()),
            obstacles: obstacles.clone(),
            collider_tolerance: params.collider_tolerance,
            max_collider_deviation: params.collider_deviation,
        };
        world.insert_obstacle_colliders();
        for id in 0..robots.len() as u32 {
            world.insert_robot_body(id);
        }
        if params.every_robot_in_engine {
            world.every_robot_in_engine = true;
            world.engine_robots = (0..robots.len() as u32).collect();
        } else {
            for id in 0..robots.len() as u32 {
                world.disengage(id);
            }
        }
        world
    }

    /// The rim-to-rim distance within which another robot's gap must be measured for the
    /// engine membership rule (m), at length unit `length_unit`.
    pub fn robot_contact_reach(length_unit: f64) -> f64 {
        EngineMembership::robot_reach(super::contact_prediction(length_unit))
    }

    /// Advances one step and puts the collision events it raised in `events` (replacing
    /// what it held; its buffer is reused, so a step allocates nothing for them). `grid`
    /// holds the robots at the start of the step (for robots that are not sensed).
    pub fn step(&mut self, grid: &NeighborGrid, events: &mut Vec<CollisionEvent>) {
        events.clear();
        self.released.clear();
        if !self.every_robot_in_engine {
            self.update_membership(grid);
        }
        for &id in &self.engine_robots {
            let force = self.robots[id as usize].force;
            let body = self.robot_bodies[id as usize];
            let body = &mut self.bodies[body];
            body.reset_forces(false);
            body.add_force(force, false);
        }
        if !self.every_robot_in_engine {
            self.prepare_obstacles_near_engine_robots();
        }
        if self.engine_robots.is_empty() && self.payload_bodies.is_empty() {
            // Nothing can move in the engine: fixed obstacles alone raise no events.
            return;
        }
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
            &self.events,
        );
        for &id in &self.engine_robots {
            let body = &self.bodies[self.robot_bodies[id as usize]];
            let state = &mut self.robots[id as usize];
            state.position = body.translation();
            state.velocity = body.linvel();
        }
        // The collector keeps the last step's (cleared) buffer for the next step.
        std::mem::swap(&mut *self.events.0.lock().expect("event lock"), events);
    }

    /// Brings the contact manifolds up to the current poses without moving anything, and
    /// returns the collision events that raised.
    ///
    /// A step's manifolds describe the state at its start, so a contact made during the
    /// last step would otherwise never be seen; the final observation calls this once.
    pub fn refresh_contacts(&mut self) -> Vec<CollisionEvent> {
        if self.engine_robots.is_empty() && self.payload_bodies.is_empty() {
            return Vec::new();
        }
        // Bodies moved by the integrator are not marked as changed; moving each away and
        // back marks it, so its colliders' contacts are recomputed at the same pose.
        let handles = self
            .engine_robots
            .iter()
            .map(|&id| self.robot_bodies[id as usize])
            .chain(self.payload_bodies.iter().copied());
        for handle in handles {
            let body = &mut self.bodies[handle];
            let translation = body.translation();
            body.set_translation(translation + DVec2::X, false);
            body.set_translation(translation, false);
        }
        CollisionPipeline::new().step(
            self.integration.prediction_distance(),
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &(),
            &self.events,
        );
        let mut events = std::mem::take(&mut *self.events.0.lock().expect("event lock"));
        // The collision pipeline does not see joints: drop the pairs a joint keeps from
        // touching (a robot and the payload it holds), as the physics pipeline does.
        events.retain(|e| !self.jointed_without_contacts(e.collider1(), e.collider2()));
        events
    }
}
