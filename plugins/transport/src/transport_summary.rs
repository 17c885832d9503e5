//! The finish-schedule system that puts a `transport` object into `summary.json`.

use bevy_ecs::prelude::{Query, Res, ResMut, Resource, With};
use glam::DVec2;
use serde_json::{Value, json};
use swarmsim_api::{
    JointKind, PayloadShape, PayloadState, RunFailure, SummaryExtras, flatten_summary,
};

use crate::config::{ControllerKind, TransportConfig};
use crate::measure_transport::MeasuredPayload;
use crate::payload_writer::PayloadWriter;
use crate::transport_control::TransportPayload;
use crate::transport_metrics::{SETTLING_BAND, TransportMetrics};

/// The section name in `summary.json`.
pub const SUMMARY_SECTION: &str = "transport";

/// The configuration the run used, and the target it resolved to, echoed into the summary.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct TransportSetup {
    /// The validated table.
    pub config: TransportConfig,
    /// The target velocity in force (m/s).
    pub v_des: DVec2,
}

fn pair(v: DVec2) -> Value {
    json!([v.x, v.y])
}

fn config_json(setup: &TransportSetup) -> Value {
    let c = &setup.config;
    let p = &c.payload;
    let shape = match p.shape {
        PayloadShape::Disk { radius } => json!({ "shape": "disk", "radius": radius }),
        PayloadShape::Rectangle { half_extents } => {
            json!({ "shape": "rectangle", "size": pair(2.0 * half_extents) })
        }
        PayloadShape::Ellipse { semi_axes } => {
            json!({ "shape": "ellipse", "semi_axes": pair(semi_axes) })
        }
    };
    let integral = c.controller == ControllerKind::Pi;
    json!({
        "controller": c.controller.name(),
        "kp": c.kp,
        "ki": if integral { c.ki } else { None },
        "integral_limit": if integral { c.integral_limit } else { None },
        "v_des": pair(setup.v_des),
        "max_force": c.max_force,
        "payload": {
            "shape": shape,
            "mass": p.mass,
            "drag": p.drag,
            "angular_drag": p.angular_drag,
            "attach_angles_deg": p.attach_angles.iter().map(|a| a.to_degrees()).collect::<Vec<_>>(),
            "joint": match p.joint { JointKind::Fixed => "fixed", JointKind::Revolute => "revolute" },
        },
    })
}

/// The `transport` section for a payload in `state` measured by `metrics`, held by
/// `robots`.
pub fn transport_section(
    setup: &TransportSetup,
    metrics: &TransportMetrics,
    state: &PayloadState,
    payload_id: u32,
    robots: &[u32],
) -> Value {
    let m = metrics;
    json!({
        "payload_velocity_error": m.speed_error(state),
        "payload_angular_speed": state.angular_velocity.abs(),
        "settling_time": m.settled_since,
        "settling_band": m.band,
        "settling_band_fraction": SETTLING_BAND,
        "peak_robot_force": m.peak_robot_force,
        "payload_collisions": m.payload_obstacle_collisions,
        "robot_obstacle_collisions": m.robot_obstacle_collisions,
        "robot_robot_collisions": m.robot_robot_collisions,
        "robot_payload_collisions": m.robot_payload_collisions,
        "min_clearance": m.min_clearance(),
        "min_payload_clearance": m.min_payload_clearance,
        "min_robot_clearance": m.min_robot_clearance,
        "peak_integral": m.peak_integral,
        "peak_joint_error": m.peak_joint_error,
        "rim_sensed_robot_steps": m.rim_sensed_robot_steps,
        "disk_sensed_robot_steps": m.disk_sensed_robot_steps,
        "saturated_robot_steps": m.saturated_robot_steps,
        "last_saturation_time": m.last_saturation_time,
        "final_position": pair(state.position),
        "final_angle": m.unwrapped_angle,
        "final_velocity": pair(state.velocity),
        "final_angular_velocity": state.angular_velocity,
        "payload_id": payload_id,
        "robots": robots,
        "config": config_json(setup),
    })
}

/// Flushes `payload.csv` and writes the `transport` summary section: the final errors,
/// the settling time into a band of 5% of `|v_des|`, the peak robot force, collisions,
/// clearances, the integral's peak and the configuration.
pub fn write_transport_summary(
    setup: Res<TransportSetup>,
    measured: Res<MeasuredPayload>,
    metrics: Res<TransportMetrics>,
    writer: Option<ResMut<PayloadWriter>>,
    mut failure: ResMut<RunFailure>,
    payload: Query<&PayloadState, With<TransportPayload>>,
    mut extras: ResMut<SummaryExtras>,
) {
    let Ok(state) = payload.single() else {
        return;
    };
    let section = transport_section(&setup, &metrics, state, measured.id, &measured.robots);
    if let Some(mut writer) = writer {
        writer.flush(&mut failure);
    }
    extras.0.insert(SUMMARY_SECTION.to_string(), section);
}

/// Every dotted key with a number, boolean or optional number that the `transport` section has, read off a section built from
/// `example_config` (a `[plugins.transport]` table), plus the core's payload collision
/// counts, which exist only when a payload does.
pub fn transport_summary_keys(example_config: &str) -> Vec<String> {
    let document: toml::Table = example_config
        .parse()
        .expect("the example configuration is TOML");
    let table = document["plugins"][SUMMARY_SECTION].clone();
    let config = TransportConfig::from_toml(&table).expect("the example configuration is valid");
    let v_des = config.desired_velocity(DVec2::ZERO);
    let setup = TransportSetup { config, v_des };
    let metrics = TransportMetrics::new(v_des);
    let section = transport_section(&setup, &metrics, &PayloadState::default(), 0, &[]);
    let summary = json!({ SUMMARY_SECTION: section });
    let mut keys: Vec<String> = flatten_summary(&summary)
        .into_iter()
        .filter(|(_, leaf)| leaf.is_number() || leaf.is_boolean() || leaf.is_null())
        .map(|(key, _)| key)
        .collect();
    keys.extend(["collisions.payload_obstacle", "collisions.robot_payload"].map(String::from));
    keys
}
