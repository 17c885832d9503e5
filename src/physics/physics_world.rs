//! The rapier world: robot bodies, obstacle colliders, and the pipeline that steps them.

use std::sync::Mutex;

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use rapier2d_f64::prelude::*;

use crate::geometry::{CircumscribedPolygon, Obstacle, Shape};

/// What a collider's `user_data` says it belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ColliderOwner {
    /// A robot, by id.
    Robot(u32),
    /// An obstacle, by index.
    Obstacle(u32),
}

impl ColliderOwner {
    const OBSTACLE_TAG: u128 = 1 << 64;

    fn encode(self) -> u128 {
        match self {
            ColliderOwner::Robot(id) => id as u128,
            ColliderOwner::Obstacle(i) => Self::OBSTACLE_TAG | i as u128,
        }
    }

    fn decode(data: u128) -> Self {
        if data & Self::OBSTACLE_TAG != 0 {
            ColliderOwner::Obstacle(data as u32)
        } else {
            ColliderOwner::Robot(data as u32)
        }
    }
}

/// How the engine is set up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsParams {
    /// Time step (s).
    pub dt: f64,
    /// Solver substeps per step; 1 makes free motion exactly semi-implicit Euler.
    pub substeps: usize,
    /// Robot radius (m).
    pub robot_radius: f64,
    /// Robot mass (kg).
    pub robot_mass: f64,
    /// Whether robots collide physically with each other.
    pub robot_contacts: bool,
    /// Largest allowed distance of a contact polygon from its curved obstacle (m).
    pub collider_tolerance: f64,
}

/// Collision events collected during a step (the handler must be `Sync`).
#[derive(Default)]
struct EventCollector(Mutex<Vec<CollisionEvent>>);

impl EventHandler for EventCollector {
    fn handle_collision_event(
        &self,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        event: CollisionEvent,
        _pair: Option<&ContactPair>,
    ) {
        self.0.lock().expect("event lock").push(event);
    }

    fn handle_contact_force_event(
        &self,
        _dt: Real,
        _bodies: &RigidBodySet,
        _colliders: &ColliderSet,
        _pair: &ContactPair,
        _magnitude: Real,
    ) {
    }

    fn handle_soft_body_tear_event(&self, _soft_bodies: &SoftBodySet, _event: &SoftBodyTearEvent) {}
}

/// A contact found in a manifold: the world point and the penetration depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSample {
    /// World contact point on the first collider (m).
    pub point: DVec2,
    /// Penetration depth, `-dist` of the deepest manifold point (m); `>= 0` is contact.
    pub depth: f64,
}

/// All rapier state of a simulation.
#[derive(Resource)]
pub struct PhysicsWorld {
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
    events: EventCollector,
    robot_bodies: Vec<RigidBodyHandle>,
    max_collider_deviation: f64,
}

impl PhysicsWorld {
    /// Builds fixed colliders for `obstacles` and dynamic bodies for robots at
    /// `(position, velocity)`, ids following the slice order.
    pub fn new(params: PhysicsParams, obstacles: &[Obstacle], robots: &[(DVec2, DVec2)]) -> Self {
        let mut integration = IntegrationParameters {
            dt: params.dt,
            num_solver_iterations: params.substeps.max(1),
            // Fresh manifolds every step: recycled ones can report stale distances, and
            // collisions are judged from the distances.
            contact_recycling: false,
            ..IntegrationParameters::default()
        };
        integration.normalized_max_linear_velocity = Real::MAX;
        let mut world = Self {
            bodies: RigidBodySet::new(),
            colliders: ColliderSet::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            pipeline: PhysicsPipeline::new(),
            integration,
            events: EventCollector::default(),
            robot_bodies: Vec::with_capacity(robots.len()),
            max_collider_deviation: 0.0,
        };
        for (i, obstacle) in obstacles.iter().enumerate() {
            let builder = match obstacle.shape {
                Shape::Circle(c) => ColliderBuilder::ball(c.radius).translation(obstacle.center),
                _ => {
                    let polygon = CircumscribedPolygon::around(obstacle, params.collider_tolerance);
                    world.max_collider_deviation = world.max_collider_deviation.max(polygon.deviation);
                    ColliderBuilder::convex_polyline(polygon.vertices)
                        .expect("a circumscribed polygon is convex")
                }
            };
            world.colliders.insert(
                builder
                    .friction(0.0)
                    .restitution(0.0)
                    .friction_combine_rule(CoefficientCombineRule::Min)
                    .restitution_combine_rule(CoefficientCombineRule::Min)
                    .collision_groups(InteractionGroups::new(
                        Group::GROUP_2,
                        Group::GROUP_1,
                        InteractionTestMode::And,
                    ))
                    .user_data(ColliderOwner::Obstacle(i as u32).encode()),
            );
        }
        // Robots are in group 1; they meet obstacles (group 2) and, when robot contacts
        // are on, each other.
        let robot_filter = if params.robot_contacts {
            Group::GROUP_1 | Group::GROUP_2
        } else {
            Group::GROUP_2
        };
        for (id, &(position, velocity)) in robots.iter().enumerate() {
            let body = world.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .translation(position)
                    .linvel(velocity)
                    .lock_rotations()
                    .can_sleep(false)
                    .gravity_scale(0.0)
                    .linear_damping(0.0)
                    .angular_damping(0.0)
                    .user_data(id as u128),
            );
            world.colliders.insert_with_parent(
                ColliderBuilder::ball(params.robot_radius)
                    .mass(params.robot_mass)
                    .friction(0.0)
                    .restitution(0.0)
                    .friction_combine_rule(CoefficientCombineRule::Min)
                    .restitution_combine_rule(CoefficientCombineRule::Min)
                    .collision_groups(InteractionGroups::new(
                        Group::GROUP_1,
                        robot_filter,
                        InteractionTestMode::And,
                    ))
                    .active_events(ActiveEvents::COLLISION_EVENTS)
                    .user_data(ColliderOwner::Robot(id as u32).encode()),
                body,
                &mut world.bodies,
            );
            world.robot_bodies.push(body);
        }
        world
    }

    /// The largest distance between a curved obstacle and its contact polygon (m).
    pub fn max_collider_deviation(&self) -> f64 {
        self.max_collider_deviation
    }

    /// Replaces the force on robot `id` by `force` (N) for the next step.
    pub fn set_robot_force(&mut self, id: u32, force: DVec2) {
        let body = &mut self.bodies[self.robot_bodies[id as usize]];
        body.reset_forces(false);
        body.add_force(force, false);
    }

    /// Position and velocity of robot `id`.
    pub fn robot_state(&self, id: u32) -> (DVec2, DVec2) {
        let body = &self.bodies[self.robot_bodies[id as usize]];
        (body.translation(), body.linvel())
    }

    /// Advances one step and returns the collision events it raised.
    pub fn step(&mut self) -> Vec<CollisionEvent> {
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
        std::mem::take(&mut *self.events.0.lock().expect("event lock"))
    }

    /// Who owns collider `handle`.
    pub fn owner(&self, handle: ColliderHandle) -> Option<ColliderOwner> {
        self.colliders.get(handle).map(|c| ColliderOwner::decode(c.user_data))
    }

    /// The deepest point of the current contact manifolds between two colliders, if the
    /// pair has any manifold point.
    pub fn deepest_contact(&self, a: ColliderHandle, b: ColliderHandle) -> Option<ContactSample> {
        let pair = self.narrow_phase.contact_pair(a, b)?;
        let first = &self.colliders[pair.collider1];
        let mut best: Option<ContactSample> = None;
        for manifold in pair.manifolds() {
            for point in &manifold.points {
                let depth = -point.dist;
                if best.is_none_or(|b| depth > b.depth) {
                    best = Some(ContactSample {
                        point: first.position() * point.local_p1,
                        depth,
                    });
                }
            }
        }
        best
    }
}
