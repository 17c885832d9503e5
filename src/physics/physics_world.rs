//! The rapier world: robot bodies, obstacle colliders, and the pipeline that steps them.

use std::sync::Mutex;

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use rapier2d_f64::prelude::*;

use swarmsim_api::{JointKind, NeighborGrid, Payload, PayloadShape, PayloadState};

use super::engine_membership::{EngineMembership, ProximityCoverage, RobotState};
use crate::geometry::{CircumscribedPolygon, Ellipse, Obstacle, ObstacleIndex, Shape};
use swarmsim_api::map_chunks;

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
    /// The largest distance of any obstacle's contact polygon from its true shape, as
    /// validated (m).
    pub collider_deviation: f64,
    /// What sensing measures each step, which decides the robots the engine must step.
    pub coverage: ProximityCoverage,
    /// Keep every robot in the engine all the time instead of only those near a contact
    /// (the same trajectories, slower; for checks and comparisons).
    pub every_robot_in_engine: bool,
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
    robots: Vec<RobotState>,
    robot_bodies: Vec<RigidBodyHandle>,
    /// Robots whose engine body is enabled, in id order.
    engine_robots: Vec<u32>,
    /// Robots whose engine body was disabled at the start of the last step.
    released: Vec<u32>,
    membership: EngineMembership,
    every_robot_in_engine: bool,
    robot_radius: f64,
    robot_mass: f64,
    robot_filter: Group,
    payload_bodies: Vec<RigidBodyHandle>,
    obstacles: std::sync::Arc<ObstacleIndex>,
    /// Each obstacle's collider, and whether it has its true contact shape yet.
    obstacle_colliders: Vec<(ColliderHandle, bool)>,
    collider_tolerance: f64,
    max_collider_deviation: f64,
}

/// What one chunk of the membership pass found: robots to move into the engine and
/// robots to take out, by id.
#[derive(Default)]
struct MembershipChanges {
    enter: Vec<u32>,
    leave: Vec<u32>,
}

impl PhysicsWorld {
    /// Builds fixed colliders for `obstacles` (the scenario's shared index) and the state
    /// of `robots`, ids following the slice order.
    pub fn new(
        params: PhysicsParams,
        obstacles: std::sync::Arc<ObstacleIndex>,
        robots: &[RobotBody],
    ) -> Self {
        let mut integration = IntegrationParameters {
            dt: params.dt,
            num_solver_iterations: params.substeps.max(1),
            // Fresh manifolds every step: recycled ones can report stale distances, and
            // collisions are judged from the distances.
            contact_recycling: false,
            ..IntegrationParameters::default()
        };
        integration.normalized_max_linear_velocity = Real::MAX;
        // Robots meet obstacles and payloads and, when robot contacts are on, each other.
        let robot_filter = if params.robot_contacts {
            ROBOTS | OBSTACLES | PAYLOADS
        } else {
            OBSTACLES | PAYLOADS
        };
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
            robots: robots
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
                })
                .collect(),
            robot_bodies: Vec::with_capacity(robots.len()),
            engine_robots: Vec::new(),
            released: Vec::new(),
            membership: EngineMembership {
                prediction: Self::contact_prediction(),
                collider_deviation: params.collider_deviation,
                robot_radius: params.robot_radius,
                robot_contacts: params.robot_contacts,
                coverage: params.coverage,
                dt: params.dt,
                substeps: params.substeps.max(1),
                inverse_mass: robot_inverse_mass(params.robot_radius, params.robot_mass),
            },
            every_robot_in_engine: false,
            robot_radius: params.robot_radius,
            robot_mass: params.robot_mass,
            robot_filter,
            payload_bodies: Vec::new(),
            obstacle_colliders: Vec::with_capacity(obstacles.len()),
            obstacles: obstacles.clone(),
            collider_tolerance: params.collider_tolerance,
            max_collider_deviation: params.collider_deviation,
        };
        for (i, obstacle) in obstacles.iter().enumerate() {
            // Curved obstacles get their contact polygon when a robot first comes near
            // (until then a disabled stand-in keeps their place in the collider order); the
            // polygons of a large field would otherwise dominate memory.
            let (builder, ready) = match exact_collider(obstacle) {
                Some(builder) => (builder, true),
                None => (
                    ColliderBuilder::ball(obstacle.shape.bounding_radius()).enabled(false),
                    false,
                ),
            };
            let handle = world.colliders.insert(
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
            world.obstacle_colliders.push((handle, ready));
        }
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

    /// The engine's contact prediction distance (m): contacts exist only between colliders
    /// closer than this at the start of a step.
    pub fn contact_prediction() -> f64 {
        IntegrationParameters::default().prediction_distance()
    }

    /// The rim-to-rim distance within which another robot's gap must be measured for the
    /// engine membership rule (m).
    pub fn robot_contact_reach() -> f64 {
        EngineMembership::robot_reach(Self::contact_prediction())
    }

    /// From now on every robot has an engine body, all the time.
    pub fn keep_every_robot_in_engine(&mut self) {
        if self.every_robot_in_engine {
            return;
        }
        self.every_robot_in_engine = true;
        for i in 0..self.obstacle_colliders.len() {
            self.give_contact_shape(i);
        }
        for id in 0..self.robots.len() as u32 {
            if !self.robots[id as usize].in_engine {
                self.engage(id);
            }
        }
        self.engine_robots = (0..self.robots.len() as u32).collect();
    }

    /// Gives obstacle `i` its contact polygon, once.
    fn give_contact_shape(&mut self, i: usize) {
        let (handle, ready) = &mut self.obstacle_colliders[i];
        if *ready {
            return;
        }
        *ready = true;
        let polygon =
            CircumscribedPolygon::around(&self.obstacles.obstacles()[i], self.collider_tolerance);
        let collider = &mut self.colliders[*handle];
        collider.set_shape(convex_shape(polygon.vertices));
        collider.set_enabled(true);
    }

    /// Gives every obstacle a robot in the engine could touch this step its contact shape.
    fn prepare_obstacles_near_engine_robots(&mut self) {
        let mut wanted = Vec::new();
        for &id in &self.engine_robots {
            let state = &self.robots[id as usize];
            let (velocity, _) = self.membership.free_step(state);
            let motion = velocity.length().max(state.velocity.length()) * self.membership.dt;
            // The obstacles' boxes hold their true shapes; polygons stand up to the
            // deviation outside.
            let reach = self.robot_radius
                + self.membership.prediction
                + self.max_collider_deviation
                + motion
                + EngineMembership::SAFETY_MARGIN;
            self.obstacles.for_each_near(state.position, reach, |i, _| {
                if !self.obstacle_colliders[i as usize].1 {
                    wanted.push(i as usize);
                }
            });
        }
        for i in wanted {
            self.give_contact_shape(i);
        }
    }

    /// Enables the engine body of robot `id` at its current state.
    fn engage(&mut self, id: u32) {
        let state = self.robots[id as usize];
        let body = &mut self.bodies[self.robot_bodies[id as usize]];
        body.set_translation(state.position, false);
        body.set_linvel(state.velocity, false);
        body.set_enabled(true);
        self.robots[id as usize].in_engine = true;
        self.robots[id as usize].idle_steps = 0;
    }

    /// Creates the engine body of robot `id` (the next id) at its current state, enabled.
    fn insert_robot_body(&mut self, id: u32) {
        let state = self.robots[id as usize];
        let mut builder = RigidBodyBuilder::dynamic()
            .translation(state.position)
            .linvel(state.velocity);
        if state.rotation_locked {
            builder = builder.lock_rotations();
        }
        let body = self.bodies.insert(
            builder
                .can_sleep(false)
                .gravity_scale(0.0)
                .linear_damping(0.0)
                .angular_damping(0.0)
                .user_data(id as u128),
        );
        self.colliders.insert_with_parent(
            ColliderBuilder::ball(self.robot_radius)
                .mass(self.robot_mass)
                .friction(0.0)
                .restitution(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution_combine_rule(CoefficientCombineRule::Min)
                .collision_groups(InteractionGroups::new(
                    ROBOTS,
                    self.robot_filter,
                    InteractionTestMode::And,
                ))
                .active_events(ActiveEvents::COLLISION_EVENTS)
                .user_data(ColliderOwner::Robot(id).encode()),
            body,
            &mut self.bodies,
        );
        debug_assert_eq!(
            self.robot_bodies.len(),
            id as usize,
            "robot bodies are created in id order"
        );
        self.robot_bodies.push(body);
        self.robots[id as usize].in_engine = true;
        self.robots[id as usize].idle_steps = 0;
    }

    /// Disables the engine body of robot `id`; its state stays as the engine left it.
    fn disengage(&mut self, id: u32) {
        let body = &mut self.bodies[self.robot_bodies[id as usize]];
        body.set_enabled(false);
        self.robots[id as usize].in_engine = false;
    }

    /// Creates the engine body of `payload` at `state`, and its joints to robots.
    ///
    /// Payload ids must arrive in order 0, 1, 2, ...; jointed pairs do not collide.
    pub fn add_payload(&mut self, payload: &Payload, state: &PayloadState) {
        assert_eq!(
            payload.id as usize,
            self.payload_bodies.len(),
            "payload ids must be dense"
        );
        // Payloads touch and carry robots anywhere: every robot stays in the engine.
        self.keep_every_robot_in_engine();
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
            PayloadShape::Rectangle { half_extents } => {
                ColliderBuilder::cuboid(half_extents.x, half_extents.y)
            }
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

    /// The signed distance (negative inside) from world point `q` to the engine's
    /// collider of obstacle `i`, and the collider's closest boundary point: what the
    /// contact engine believes, for comparison with the exact geometry. Builds the
    /// obstacle's contact shape if it has none yet.
    pub fn obstacle_collider_projection(&mut self, i: usize, q: DVec2) -> (f64, DVec2) {
        self.give_contact_shape(i);
        let collider = &self.colliders[self.obstacle_colliders[i].0];
        let projection = collider
            .shape()
            .project_point(collider.position(), q, false);
        let distance = q.distance(projection.point);
        (
            if projection.is_inside {
                -distance
            } else {
                distance
            },
            projection.point,
        )
    }

    /// The largest distance between a curved obstacle and its contact polygon (m).
    pub fn max_collider_deviation(&self) -> f64 {
        self.max_collider_deviation
    }

    /// Sets the force on robot `id` (N) for the next step, and the smallest gaps sensing
    /// found around it at the start of the step.
    pub fn set_robot_input(
        &mut self,
        id: u32,
        force: DVec2,
        nearest_obstacle: f64,
        nearest_robot: f64,
    ) {
        let state = &mut self.robots[id as usize];
        state.force = force;
        state.nearest_obstacle = nearest_obstacle;
        state.nearest_robot = nearest_robot;
    }

    /// Position and velocity of robot `id`.
    pub fn robot_state(&self, id: u32) -> (DVec2, DVec2) {
        let state = &self.robots[id as usize];
        (state.position, state.velocity)
    }

    /// Number of robots the engine held bodies for during the last step.
    pub fn robots_in_engine(&self) -> usize {
        self.engine_robots.len()
    }

    /// Robots whose engine body was disabled at the start of the last step, in id order.
    pub fn released_robots(&self) -> &[u32] {
        &self.released
    }

    /// Advances one step and returns the collision events it raised. `grid` holds the
    /// robots at the start of the step (for robots that are not sensed).
    pub fn step(&mut self, grid: &NeighborGrid) -> Vec<CollisionEvent> {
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
            return Vec::new();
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
        std::mem::take(&mut *self.events.0.lock().expect("event lock"))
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
            Self::contact_prediction(),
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

    /// Whether the bodies of two colliders are jointed with contacts disabled.
    fn jointed_without_contacts(&self, a: ColliderHandle, b: ColliderHandle) -> bool {
        let parent = |h: ColliderHandle| self.colliders.get(h).and_then(|c| c.parent());
        let (Some(p), Some(q)) = (parent(a), parent(b)) else {
            return false;
        };
        self.impulse_joints
            .joints_between(p, q)
            .chain(self.impulse_joints.joints_between(q, p))
            .any(|(_, joint)| !joint.data.contacts_enabled())
    }

    /// Decides which robots the engine steps, moves free robots by one step, and moves
    /// robots into and out of the engine.
    fn update_membership(&mut self, grid: &NeighborGrid) {
        let membership = self.membership;
        let changes = map_chunks(&mut self.robots, |first, chunk| {
            let mut changes = MembershipChanges::default();
            for (offset, state) in chunk.iter_mut().enumerate() {
                let id = (first + offset) as u32;
                let needed = membership.needs_engine(id, state, grid);
                match (state.in_engine, needed) {
                    (false, false) => {
                        (state.velocity, state.position) = membership.free_step(state);
                    }
                    (false, true) => changes.enter.push(id),
                    (true, true) => state.idle_steps = 0,
                    (true, false) => {
                        state.idle_steps += 1;
                        if state.idle_steps >= EngineMembership::RELEASE_AFTER_STEPS {
                            changes.leave.push(id);
                        }
                    }
                }
            }
            changes
        });
        let (mut entered, mut left) = (Vec::new(), Vec::new());
        for c in changes {
            entered.extend(c.enter);
            left.extend(c.leave);
        }
        for &id in &left {
            self.disengage(id);
            let state = &mut self.robots[id as usize];
            (state.velocity, state.position) = membership.free_step(state);
        }
        for &id in &entered {
            self.engage(id);
        }
        if !left.is_empty() || !entered.is_empty() {
            let kept = self
                .engine_robots
                .iter()
                .copied()
                .filter(|id| self.robots[*id as usize].in_engine);
            let mut engine: Vec<u32> = kept.chain(entered).collect();
            engine.sort_unstable();
            self.engine_robots = engine;
        }
        self.released = left;
    }

    /// Who owns collider `handle`.
    pub fn owner(&self, handle: ColliderHandle) -> Option<ColliderOwner> {
        self.colliders
            .get(handle)
            .map(|c| ColliderOwner::decode(c.user_data))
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

/// The inverse mass, per axis, the engine gives a robot body: measured on a probe body
/// rather than computed, so free motion uses the engine's value to the last bit.
fn robot_inverse_mass(radius: f64, mass: f64) -> DVec2 {
    let mut bodies = RigidBodySet::new();
    let mut colliders = ColliderSet::new();
    let body = bodies.insert(RigidBodyBuilder::dynamic().lock_rotations());
    colliders.insert_with_parent(ColliderBuilder::ball(radius).mass(mass), body, &mut bodies);
    let body = &mut bodies[body];
    body.recompute_mass_properties_from_colliders(&colliders);
    body.mass_properties().effective_inv_mass
}

/// The shape of a convex polygon. For exponents near 1 a superellipse's tangent polygon has
/// nearly coincident vertices, which the ordered-polyline constructor rejects; the hull of
/// the same points is the same polygon.
fn convex_shape(vertices: Vec<DVec2>) -> SharedShape {
    SharedShape::convex_hull(&vertices)
        .or_else(|| SharedShape::convex_polyline(vertices))
        .expect("the tangent polygon of a strictly convex shape has a non-degenerate hull")
}

/// The engine's own shape for an obstacle it can represent exactly: a ball, a cuboid, a
/// capsule or the obstacle's own convex polygon, placed at the obstacle's pose. `None`
/// for curved shapes, which get a containing polygon instead.
fn exact_collider(obstacle: &Obstacle) -> Option<ColliderBuilder> {
    let angle = obstacle.rotation.to_angle();
    let placed = |builder: ColliderBuilder| builder.translation(obstacle.center).rotation(angle);
    match &obstacle.shape {
        Shape::Circle(c) => Some(ColliderBuilder::ball(c.radius).translation(obstacle.center)),
        Shape::Rectangle(r) => Some(placed(ColliderBuilder::cuboid(
            r.half_extents.x,
            r.half_extents.y,
        ))),
        Shape::Capsule(c) => Some(placed(ColliderBuilder::capsule_x(c.half_length, c.radius))),
        Shape::Polygon(p) => {
            // The validated vertices as they are: no hull, no point removed.
            let shape = SharedShape::convex_polyline_unmodified(p.vertices().to_vec())
                .expect("a validated polygon has at least 3 vertices");
            Some(placed(ColliderBuilder::new(shape)))
        }
        Shape::Ellipse(_) | Shape::Superellipse(_) => None,
    }
}

/// A collider for a convex polygon (see [`convex_shape`]).
fn convex_collider(vertices: Vec<DVec2>) -> ColliderBuilder {
    ColliderBuilder::new(convex_shape(vertices))
}
