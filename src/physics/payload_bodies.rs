//! Payload bodies: their colliders, their joints to robots, and the forces on them.

use glam::DVec2;
use rapier2d_f64::prelude::*;
use swarmsim_api::{JointKind, Payload, PayloadShape, PayloadState};

use super::collider_owner::{ColliderOwner, OBSTACLES, PAYLOADS, ROBOTS, owned_collider};
use super::obstacle_colliders::convex_collider;
use super::physics_world::PhysicsWorld;
use crate::geometry::{CircumscribedPolygon, Ellipse, Obstacle, Shape};

impl PhysicsWorld {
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
            owned_collider(
                builder.mass(payload.mass),
                ColliderOwner::Payload(payload.id),
                PAYLOADS,
                ROBOTS | OBSTACLES | PAYLOADS,
            )
            .active_events(ActiveEvents::COLLISION_EVENTS),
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

    /// Whether the bodies of two colliders are jointed with contacts disabled.
    pub(super) fn jointed_without_contacts(&self, a: ColliderHandle, b: ColliderHandle) -> bool {
        let parent = |h: ColliderHandle| self.colliders.get(h).and_then(|c| c.parent());
        let (Some(p), Some(q)) = (parent(a), parent(b)) else {
            return false;
        };
        self.impulse_joints
            .joints_between(p, q)
            .chain(self.impulse_joints.joints_between(q, p))
            .any(|(_, joint)| !joint.data.contacts_enabled())
    }
}
