//! The measuring systems: payload state, robot forces and clearance each step; collisions; `payload.csv`.

use bevy_ecs::prelude::{MessageReader, Query, Res, ResMut, Resource, With};
use swarmsim_api::{
    CollisionKind, CollisionStarted, Kinematics, Obstacles, PayloadState, RunFailure, SimClock,
};

use crate::clearance::{payload_clearance, robot_clearance};
use crate::payload_frame::PayloadFrame;
use crate::payload_geometry::PayloadGeometry;
use crate::payload_writer::{PayloadRow, PayloadWriter};
use crate::rim_search::RimBlocks;
use crate::transport_control::TransportPayload;
use crate::transport_metrics::TransportMetrics;
use crate::transport_robot::{PiIntegral, TransportForce, TransportRobot};

/// The payload's geometry and identity, for measuring.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct MeasuredPayload {
    /// Payload id (as in `events.csv`).
    pub id: u32,
    /// Shape.
    pub geometry: PayloadGeometry,
    /// The whole rim, sampled, in the payload frame.
    pub rim: RimBlocks,
    /// Ids of the robots holding it.
    pub robots: Vec<u32>,
    /// Range within which clearances are recorded (m): the sensing range.
    pub reach: f64,
    /// Robot radius (m).
    pub robot_radius: f64,
}

/// Observes the state each step starts from (time `step * dt`, as `trajectory.csv`
/// does): settling, unwrapped angle, clearances, joint give and, except on the final observation
/// pass, the forces the robots apply. Writes a `payload.csv` row on recorded steps.
pub fn measure_transport(
    clock: Res<SimClock>,
    setup: Res<MeasuredPayload>,
    obstacles: Res<Obstacles>,
    mut metrics: ResMut<TransportMetrics>,
    (writer, mut failure): (Option<ResMut<PayloadWriter>>, ResMut<RunFailure>),
    payload: Query<&PayloadState, With<TransportPayload>>,
    robots: Query<(&Kinematics, &TransportRobot, &PiIntegral, &TransportForce)>,
) {
    let Ok(state) = payload.single() else {
        return;
    };
    // Rounded as trajectory.csv rounds it, so rows of the two files match.
    let t = clock.output_time();
    metrics.observe_payload(t, state);
    let field = &*obstacles.0;
    let frame = PayloadFrame::of(state);
    let payload_gap = payload_clearance(field, &setup.geometry, &setup.rim, &frame, setup.reach);
    let mut robot_gap: Option<f64> = None;
    for (kinematics, own, integral, force) in &robots {
        metrics.observe_joint((kinematics.position - frame.to_world(own.anchor)).length());
        if let Some(gap) =
            robot_clearance(field, kinematics.position, setup.robot_radius, setup.reach)
        {
            robot_gap = Some(robot_gap.map_or(gap, |g| g.min(gap)));
        }
        if !clock.final_observation {
            metrics.observe_robot(t, force, integral.0);
        }
    }
    metrics.observe_clearance(payload_gap, robot_gap);
    if let Some(mut writer) = writer
        && clock.is_record_step()
    {
        writer.write(
            PayloadRow {
                t,
                x: state.position.x,
                y: state.position.y,
                theta: metrics.unwrapped_angle,
                vx: state.velocity.x,
                vy: state.velocity.y,
                omega: state.angular_velocity,
                speed_error: metrics.speed_error(state),
            },
            &mut failure,
        );
    }
}

/// Counts the engine collisions that involve the payload or its robots.
pub fn count_transport_collisions(
    setup: Res<MeasuredPayload>,
    mut metrics: ResMut<TransportMetrics>,
    mut collisions: MessageReader<CollisionStarted>,
) {
    let own = |id: u32| setup.robots.contains(&id);
    for c in collisions.read() {
        match c.kind {
            CollisionKind::PayloadObstacle if c.robot == setup.id => {
                metrics.payload_obstacle_collisions += 1
            }
            CollisionKind::RobotObstacle if own(c.robot) => metrics.robot_obstacle_collisions += 1,
            CollisionKind::RobotRobot if own(c.robot) || own(c.other) => {
                metrics.robot_robot_collisions += 1
            }
            CollisionKind::RobotPayload if c.other == setup.id => {
                metrics.robot_payload_collisions += 1
            }
            _ => {}
        }
    }
}
