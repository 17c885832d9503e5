//! Robot bodies: their creation, and the pass that moves robots into and out of the engine
//! as contacts come within reach.

use glam::DVec2;
use rapier2d_f64::prelude::*;
use swarmsim_api::{NeighborGrid, map_chunks};

use super::collider_owner::{ColliderOwner, ROBOTS, owned_collider};
use super::engine_membership::EngineMembership;
use super::physics_world::PhysicsWorld;

/// What one chunk of the membership pass found: robots to move into the engine and
/// robots to take out, by id.
#[derive(Default)]
struct MembershipChanges {
    enter: Vec<u32>,
    leave: Vec<u32>,
}

impl PhysicsWorld {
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
            let state = &self.robots[id as usize];
            if !state.in_engine && !state.removed {
                self.engage(id);
            }
        }
        self.engine_robots = (0..self.robots.len() as u32)
            .filter(|&id| !self.robots[id as usize].removed)
            .collect();
    }

    /// Takes robot `id` out of the world for good: its engine body is disabled (rapier
    /// drops a disabled body's collider from the broad phase, so nothing touches it
    /// again), it leaves the engine's robot list, and the membership pass skips it, so
    /// its state stays where it was. The body is disabled rather than deleted so that the
    /// engine's sets, and with them every other robot's handles and contact order, stay
    /// as they were.
    pub fn remove_robot(&mut self, id: u32) {
        if self.robots[id as usize].removed {
            return;
        }
        self.disengage(id);
        self.robots[id as usize].removed = true;
        self.engine_robots.retain(|&other| other != id);
    }

    /// Creates the engine body of robot `id` (the next id) at its current state, enabled.
    pub(super) fn insert_robot_body(&mut self, id: u32) {
        let state = self.robots[id as usize];
        let body = self.bodies.insert(robot_body(
            state.position,
            state.velocity,
            state.rotation_locked,
            id,
        ));
        self.colliders.insert_with_parent(
            robot_collider(
                self.robot_shapes[state.body as usize].clone(),
                self.body_params[state.body as usize].mass,
                self.robot_filter,
                id,
            ),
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

    /// Enables the engine body of robot `id` at its current state.
    pub(super) fn engage(&mut self, id: u32) {
        let state = self.robots[id as usize];
        let body = &mut self.bodies[self.robot_bodies[id as usize]];
        body.set_translation(state.position, false);
        body.set_linvel(state.velocity, false);
        body.set_enabled(true);
        self.robots[id as usize].in_engine = true;
        self.robots[id as usize].idle_steps = 0;
    }

    /// Disables the engine body of robot `id`; its state stays as the engine left it.
    pub(super) fn disengage(&mut self, id: u32) {
        let body = &mut self.bodies[self.robot_bodies[id as usize]];
        body.set_enabled(false);
        self.robots[id as usize].in_engine = false;
    }

    /// Decides which robots the engine steps, moves free robots by one step, and moves
    /// robots into and out of the engine.
    pub(super) fn update_membership(&mut self, grid: &NeighborGrid) {
        let membership = self.membership;
        let bodies = &self.body_params;
        let changes = map_chunks(&mut self.robots, |first, chunk| {
            let mut changes = MembershipChanges::default();
            for (offset, state) in chunk.iter_mut().enumerate() {
                if state.removed {
                    continue;
                }
                let id = (first + offset) as u32;
                let body = &bodies[state.body as usize];
                let needed = membership.needs_engine(id, state, body, grid);
                match (state.in_engine, needed) {
                    (false, false) => {
                        (state.velocity, state.position) = membership.free_step(state, body);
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
            (state.velocity, state.position) =
                membership.free_step(state, &self.body_params[state.body as usize]);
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
}

/// The inverse mass, per axis, the engine gives a robot body: measured on a probe body
/// rather than computed, so free motion uses the engine's value to the last bit.
pub(super) fn robot_inverse_mass(radius: f64, mass: f64) -> DVec2 {
    let mut bodies = RigidBodySet::new();
    let mut colliders = ColliderSet::new();
    let body = bodies.insert(RigidBodyBuilder::dynamic().lock_rotations());
    colliders.insert_with_parent(ColliderBuilder::ball(radius).mass(mass), body, &mut bodies);
    let body = &mut bodies[body];
    body.recompute_mass_properties_from_colliders(&colliders);
    body.mass_properties().effective_inv_mass
}

/// The engine body of robot `id`: dynamic, never asleep, without gravity or damping.
pub(super) fn robot_body(
    position: DVec2,
    velocity: DVec2,
    rotation_locked: bool,
    id: u32,
) -> RigidBodyBuilder {
    let mut builder = RigidBodyBuilder::dynamic()
        .translation(position)
        .linvel(velocity);
    if rotation_locked {
        builder = builder.lock_rotations();
    }
    builder
        .can_sleep(false)
        .gravity_scale(0.0)
        .linear_damping(0.0)
        .angular_damping(0.0)
        .user_data(id as u128)
}

/// The collider of robot `id`: a frictionless, inelastic ball (`ball`, a shared
/// [`SharedShape::ball`]) meeting the groups of `filter`, raising collision events.
pub(super) fn robot_collider(
    ball: SharedShape,
    mass: f64,
    filter: Group,
    id: u32,
) -> ColliderBuilder {
    owned_collider(
        ColliderBuilder::new(ball).mass(mass),
        ColliderOwner::Robot(id),
        ROBOTS,
        filter,
    )
    .active_events(ActiveEvents::COLLISION_EVENTS)
}
