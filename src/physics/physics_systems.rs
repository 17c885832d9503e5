//! The systems of the `Actuate`, `Physics`, `Writeback` and `Events` stages.

use std::sync::atomic::{AtomicBool, Ordering};

use bevy_ecs::prelude::{MessageWriter, Query, Res, ResMut, Resource};
use glam::DVec2;
use rapier2d_f64::prelude::CollisionEvent;
use swarmsim_api::{
    CollisionKind, CollisionStarted, ForceAccumulator, Kinematics, NeighborGrid, Payload,
    PayloadForce, PayloadState, Robot, SimClock,
};

use crate::model::NearestGaps;
use crate::scenario::numeric_limits::{MAX_COORDINATE, readable_number};
use swarmsim_api::for_each_robot;

use super::collider_owner::ColliderOwner;
use super::collision_detector::CollisionDetector;
use super::physics_world::PhysicsWorld;
use swarmsim_api::RunFailure;

/// The events of the last physics step, handed from `Physics` to `Events`.
#[derive(Resource, Default)]
pub struct StepEvents(pub(crate) Vec<CollisionEvent>);

/// Hands every robot's saturated force, and the gaps it sensed, to the physics stage; a
/// non-finite force stops the run.
pub fn apply_forces(
    mut physics: ResMut<PhysicsWorld>,
    clock: Res<SimClock>,
    mut failure: ResMut<RunFailure>,
    robots: Query<(&Robot, &ForceAccumulator, &NearestGaps)>,
) {
    let mut non_finite: Option<(u32, DVec2)> = None;
    for (robot, force, nearest) in &robots {
        physics.set_robot_input(robot.id, force.force, nearest.obstacle, nearest.robot);
        if !force.force.is_finite() && non_finite.is_none_or(|(id, _)| robot.id < id) {
            non_finite = Some((robot.id, force.force));
        }
    }
    if let Some((id, force)) = non_finite {
        failure.fail(format!(
            "robot {id} has a non-finite force {force:?} at t = {} s; the run is stopped",
            clock.time()
        ));
    }
}

/// Hands every payload's external force and torque to the engine.
pub fn apply_payload_forces(
    mut physics: ResMut<PhysicsWorld>,
    payloads: Query<(&Payload, &PayloadForce)>,
) {
    for (payload, f) in &payloads {
        physics.set_payload_force(payload.id, f.force, f.torque);
    }
}

/// Copies payload poses and velocities back into the ECS.
pub fn write_back_payloads(
    physics: Res<PhysicsWorld>,
    mut payloads: Query<(&Payload, &mut PayloadState)>,
) {
    for (payload, mut state) in &mut payloads {
        *state = physics.payload_state(payload.id);
    }
}

/// Steps the robots: the engine for those near a contact, free motion for the rest.
pub fn step_physics(
    mut physics: ResMut<PhysicsWorld>,
    grid: Res<NeighborGrid>,
    mut events: ResMut<StepEvents>,
) {
    physics.step(&grid, &mut events.0);
}

/// Copies positions and velocities back into the ECS; a non-finite state, or a position
/// beyond the coordinate bound of scenario values, stops the run.
pub fn write_back(
    physics: Res<PhysicsWorld>,
    clock: Res<SimClock>,
    mut failure: ResMut<RunFailure>,
    mut robots: Query<(&Robot, &mut Kinematics)>,
) {
    let physics = &*physics;
    // Checked in the parallel pass; only a failed check walks the robots again for the
    // message.
    let out_of_bounds = AtomicBool::new(false);
    for_each_robot!(robots, |(robot, mut k)| {
        let (position, velocity) = physics.robot_state(robot.id);
        k.position = position;
        k.velocity = velocity;
        if !within_bounds(position, velocity) {
            out_of_bounds.store(true, Ordering::Relaxed);
        }
    });
    if !out_of_bounds.into_inner() {
        return;
    }
    if let Some((robot, k)) = robots
        .iter()
        .find(|(_, k)| !within_bounds(k.position, k.velocity))
    {
        let what = if k.position.is_finite() && k.velocity.is_finite() {
            format!(
                "left the coordinate bound (|x| and |y| at most {} m)",
                readable_number(MAX_COORDINATE)
            )
        } else {
            "has a non-finite state".to_string()
        };
        let [x, y, vx, vy] =
            [k.position.x, k.position.y, k.velocity.x, k.velocity.y].map(readable_number);
        failure.fail(format!(
            "robot {} {what} after t = {} s (position [{x}, {y}], velocity [{vx}, {vy}]); the run is stopped",
            robot.id,
            clock.time() + clock.dt,
        ));
    }
}

/// A finite velocity and a position within the coordinate bound (NaN fails both).
fn within_bounds(position: DVec2, velocity: DVec2) -> bool {
    // Written as comparisons so that NaN fails them (`max_element` would skip a NaN).
    position.x.abs() <= MAX_COORDINATE && position.y.abs() <= MAX_COORDINATE && velocity.is_finite()
}

/// Turns contact manifolds that reached distance <= 0 into `CollisionStarted` messages.
pub fn detect_collisions(
    physics: Res<PhysicsWorld>,
    events: Res<StepEvents>,
    clock: Res<SimClock>,
    mut detector: ResMut<CollisionDetector>,
    mut out: MessageWriter<CollisionStarted>,
) {
    // Manifolds are computed at the start of the engine step, so they describe the state
    // at the time the step started.
    let time = swarmsim_api::step_time(clock.step, clock.dt);
    for start in detector.update(&physics, &events.0) {
        let (kind, robot, other) = match start.owners {
            (ColliderOwner::Robot(a), ColliderOwner::Robot(b)) => (CollisionKind::RobotRobot, a, b),
            (ColliderOwner::Robot(a), ColliderOwner::Obstacle(o)) => {
                (CollisionKind::RobotObstacle, a, o)
            }
            (ColliderOwner::Robot(a), ColliderOwner::Payload(p)) => {
                (CollisionKind::RobotPayload, a, p)
            }
            (ColliderOwner::Payload(p), ColliderOwner::Obstacle(o)) => {
                (CollisionKind::PayloadObstacle, p, o)
            }
            // Obstacles never move, and payload-payload contacts are not a category yet.
            _ => continue,
        };
        out.write(CollisionStarted {
            time,
            kind,
            robot,
            other,
            point: start.contact.point,
            depth: start.contact.depth,
        });
    }
}

/// In the final observation, brings the engine's contacts up to the end state, so that
/// `detect_collisions` sees a contact made during the last step.
pub fn refresh_final_contacts(mut physics: ResMut<PhysicsWorld>, mut events: ResMut<StepEvents>) {
    events.0 = physics.refresh_contacts();
}
