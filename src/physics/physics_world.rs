//! The rapier world: robot bodies, obstacle colliders, and the pipeline that steps them.

use std::sync::Mutex;

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use rapier2d_f64::prelude::*;

use swarmsim_api::{JointKind, Payload, PayloadShape, PayloadState};

use crate::geometry::{CircumscribedPolygon, Ellipse, Obstacle, Shape};

/// What a collider's `user_data` says it belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum ColliderOwner {
    /// A robot, by id.
    Robot(u32),
    /// A payload, by id.
    Payload(u32),
    /// An obstacle, by index.
    Obstacle(u32),
}

impl ColliderOwner {
    const OBSTACLE_TAG: u128 = 1 << 64;
    const PAYLOAD_TAG: u128 = 2 << 64;

    fn encode(self) -> u128 {
        match self {
            ColliderOwner::Robot(id) => id as u128,
            ColliderOwner::Payload(id) => Self::PAYLOAD_TAG | id as u128,
            ColliderOwner::Obstacle(i) => Self::OBSTACLE_TAG | i as u128,
        }
    }

    fn decode(data: u128) -> Self {
        match data >> 64 {
            1 => ColliderOwner::Obstacle(data as u32),
            2 => ColliderOwner::Payload(data as u32),
            _ => ColliderOwner::Robot(data as u32),
        }
    }
}

/// A robot body to create: initial state, and whether its rotation is locked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotBody {
    /// Initial position (m).
    pub position: DVec2,
    /// Initial velocity (m/s).
    pub velocity: DVec2,
    /// Robots are rotation-locked unless welded to a payload that turns.
    pub rotation_locked: bool,
}

/// Collision groups: robots, obstacles, payloads.
const ROBOTS: Group = Group::GROUP_1;
const OBSTACLES: Group = Group::GROUP_2;
const PAYLOADS: Group = Group::GROUP_3;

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

/// A contact found in a manifold: the world point, the penetration depth, and whether
/// the solver pushed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSample {
    /// World contact point on the first collider (m).
    pub point: DVec2,
    /// Penetration depth, `-dist` of the deepest manifold point (m); `>= 0` is contact.
    pub depth: f64,
    /// Largest normal impulse the solver applied at any manifold point this step (N s).
    pub impulse: f64,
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
    payload_bodies: Vec<RigidBodyHandle>,
    collider_tolerance: f64,
    max_collider_deviation: f64,
}

impl PhysicsWorld {
    /// Builds fixed colliders for `obstacles` and dynamic bodies for `robots`, ids
    /// following the slice order.
    pub fn new(params: PhysicsParams, obstacles: &[Obstacle], robots: &[RobotBody]) -> Self {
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
            payload_bodies: Vec::new(),
            collider_tolerance: params.collider_tolerance,
            max_collider_deviation: 0.0,
        };
        for (i, obstacle) in obstacles.iter().enumerate() {
            let builder = match obstacle.shape {
                Shape::Circle(c) => ColliderBuilder::ball(c.radius).translation(obstacle.center),
                _ => {
                    let polygon = CircumscribedPolygon::around(obstacle, params.collider_tolerance);
                    world.max_collider_deviation = world.max_collider_deviation.max(polygon.deviation);
                    convex_collider(polygon.vertices)
                }
            };
            world.colliders.insert(
                builder
                    .friction(0.0)
                    .restitution(0.0)
                    .friction_combine_rule(CoefficientCombineRule::Min)
                    .restitution_combine_rule(CoefficientCombineRule::Min)
                    .collision_groups(InteractionGroups::new(
                        OBSTACLES,
                        ROBOTS | PAYLOADS,
                        InteractionTestMode::And,
                    ))
                    .user_data(ColliderOwner::Obstacle(i as u32).encode()),
            );
        }
        // Robots meet obstacles and payloads and, when robot contacts are on, each other.
        let robot_filter = if params.robot_contacts {
            ROBOTS | OBSTACLES | PAYLOADS
        } else {
            OBSTACLES | PAYLOADS
        };
        for (id, robot) in robots.iter().enumerate() {
            let mut builder = RigidBodyBuilder::dynamic()
                .translation(robot.position)
                .linvel(robot.velocity);
            if robot.rotation_locked {
                builder = builder.lock_rotations();
            }
            let body = world.bodies.insert(
                builder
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
                    .collision_groups(InteractionGroups::new(ROBOTS, robot_filter, InteractionTestMode::And))
                    .active_events(ActiveEvents::COLLISION_EVENTS)
                    .user_data(ColliderOwner::Robot(id as u32).encode()),
                body,
                &mut world.bodies,
            );
            world.robot_bodies.push(body);
        }
        world
    }

    /// Creates the engine body of `payload` at `state`, and its joints to robots.
    ///
    /// Payload ids must arrive in order 0, 1, 2, ...; jointed pairs do not collide.
    pub fn add_payload(&mut self, payload: &Payload, state: &PayloadState) {
        assert_eq!(payload.id as usize, self.payload_bodies.len(), "payload ids must be dense");
        let body = self.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(state.position)
                .rotation(state.angle)
                .linvel(state.velocity)
                .angvel(state.angular_velocity)
                .can_sleep(false)
                .gravity_scale(0.0)
                .linear_damping(0.0)
                .angular_damping(0.0),
        );
        let builder = match payload.shape {
            PayloadShape::Disk { radius } => ColliderBuilder::ball(radius),
            PayloadShape::Rectangle { half_extents } => ColliderBuilder::cuboid(half_extents.x, half_extents.y),
            PayloadShape::Ellipse { semi_axes } => {
                let local = Obstacle::new(Shape::Ellipse(Ellipse { semi_axes }), DVec2::ZERO, 0.0);
                let polygon = CircumscribedPolygon::around(&local, self.collider_tolerance);
                self.max_collider_deviation = self.max_collider_deviation.max(polygon.deviation);
                convex_collider(polygon.vertices)
            }
        };
        self.colliders.insert_with_parent(
            builder
                .mass(payload.mass)
                .friction(0.0)
                .restitution(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution_combine_rule(CoefficientCombineRule::Min)
                .collision_groups(InteractionGroups::new(
                    PAYLOADS,
                    ROBOTS | OBSTACLES | PAYLOADS,
                    InteractionTestMode::And,
                ))
                .active_events(ActiveEvents::COLLISION_EVENTS)
                .user_data(ColliderOwner::Payload(payload.id).encode()),
            body,
            &mut self.bodies,
        );
        for joint in &payload.joints {
            let robot = self.robot_bodies[joint.robot as usize];
            let robot_angle = self.bodies[robot].rotation().angle();
            match joint.kind {
                JointKind::Fixed => {
                    // Keep the relative rotation the two bodies start with.
                    let fixed = FixedJointBuilder::new()
                        .local_frame1(Pose::new(joint.anchor, 0.0))
                        .local_frame2(Pose::new(DVec2::ZERO, state.angle - robot_angle))
                        .contacts_enabled(false);
                    self.impulse_joints.insert(body, robot, fixed, true);
                }
                JointKind::Revolute => {
                    let revolute = RevoluteJointBuilder::new()
                        .local_anchor1(joint.anchor)
                        .local_anchor2(DVec2::ZERO)
                        .contacts_enabled(false);
                    self.impulse_joints.insert(body, robot, revolute, true);
                }
            }
        }
        self.payload_bodies.push(body);
    }

    /// Replaces the external force and torque on payload `id` for the next step.
    pub fn set_payload_force(&mut self, id: u32, force: DVec2, torque: f64) {
        let body = &mut self.bodies[self.payload_bodies[id as usize]];
        body.reset_forces(false);
        body.reset_torques(false);
        body.add_force(force, false);
        body.add_torque(torque, false);
    }

    /// Pose and velocity of payload `id`.
    pub fn payload_state(&self, id: u32) -> PayloadState {
        let body = &self.bodies[self.payload_bodies[id as usize]];
        PayloadState {
            position: body.translation(),
            angle: body.rotation().angle(),
            velocity: body.linvel(),
            angular_velocity: body.angvel(),
        }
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
        let mut impulse: f64 = 0.0;
        for manifold in pair.manifolds() {
            for point in &manifold.points {
                impulse = impulse.max(point.data.impulse);
                let depth = -point.dist;
                if best.is_none_or(|b| depth > b.depth) {
                    best = Some(ContactSample {
                        point: first.position() * point.local_p1,
                        depth,
                        impulse: 0.0,
                    });
                }
            }
        }
        best.map(|b| ContactSample { impulse, ..b })
    }
}

/// A collider for a convex polygon. For exponents near 1 a superellipse's tangent
/// polygon has nearly coincident vertices, which the ordered-polyline constructor
/// rejects; the hull of the same points is the same polygon.
fn convex_collider(vertices: Vec<DVec2>) -> ColliderBuilder {
    ColliderBuilder::convex_hull(&vertices)
        .or_else(|| ColliderBuilder::convex_polyline(vertices))
        .expect("the tangent polygon of a strictly convex shape has a non-degenerate hull")
}
