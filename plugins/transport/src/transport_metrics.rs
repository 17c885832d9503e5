//! What the plugin measures over a run: settling, forces, integral, clearance, collisions.

use std::f64::consts::{PI, TAU};

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use swarmsim_api::PayloadState;

use crate::transport_robot::TransportForce;

/// Running measurements of one transport run.
#[derive(Resource, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TransportMetrics {
    /// The target velocity (m/s).
    pub v_des: DVec2,
    /// Half-width of the settling band: `SETTLING_BAND * |v_des|` (m/s).
    pub band: f64,
    /// Start of the current unbroken stay inside the band (s), if inside now.
    pub settled_since: Option<f64>,
    /// The payload angle, unwrapped across the engine's `(-pi, pi]` range (rad).
    pub unwrapped_angle: f64,
    last_angle: Option<f64>,
    /// Largest force a robot applied (N).
    pub peak_robot_force: f64,
    /// Largest norm of any robot's integral state (m).
    pub peak_integral: f64,
    /// Largest distance between a robot's centre and its anchor on the payload (m): how
    /// far the engine's joints give.
    pub peak_joint_error: f64,
    /// Robot-steps in which the closest sensed obstacle was seen from the payload rim.
    pub rim_sensed_robot_steps: u64,
    /// Robot-steps in which the closest sensed obstacle was seen from the robot's disk.
    pub disk_sensed_robot_steps: u64,
    /// Robot-steps in which `max_force` cut the force.
    pub saturated_robot_steps: u64,
    /// Time of the last step in which some robot was saturated (s).
    pub last_saturation_time: Option<f64>,
    /// Smallest payload-obstacle gap seen within sensing range (m).
    pub min_payload_clearance: Option<f64>,
    /// Smallest gap of a transport robot's disk to an obstacle seen within range (m).
    pub min_robot_clearance: Option<f64>,
    /// Payload-obstacle collisions (engine contacts).
    pub payload_obstacle_collisions: u64,
    /// Collisions of transport robots with obstacles.
    pub robot_obstacle_collisions: u64,
    /// Collisions of transport robots with other robots.
    pub robot_robot_collisions: u64,
    /// Collisions of any robot with the payload, other than through its joints.
    pub robot_payload_collisions: u64,
}

/// The settling band as a fraction of `|v_des|`.
pub const SETTLING_BAND: f64 = 0.05;

fn lower(slot: &mut Option<f64>, value: Option<f64>) {
    if let Some(v) = value {
        *slot = Some(slot.map_or(v, |s| s.min(v)));
    }
}

impl TransportMetrics {
    /// Empty measurements for target velocity `v_des`.
    pub fn new(v_des: DVec2) -> Self {
        Self {
            v_des,
            band: SETTLING_BAND * v_des.length(),
            settled_since: None,
            unwrapped_angle: 0.0,
            last_angle: None,
            peak_robot_force: 0.0,
            peak_integral: 0.0,
            peak_joint_error: 0.0,
            rim_sensed_robot_steps: 0,
            disk_sensed_robot_steps: 0,
            saturated_robot_steps: 0,
            last_saturation_time: None,
            min_payload_clearance: None,
            min_robot_clearance: None,
            payload_obstacle_collisions: 0,
            robot_obstacle_collisions: 0,
            robot_robot_collisions: 0,
            robot_payload_collisions: 0,
        }
    }

    /// `||v - v_des||` of a payload state (m/s).
    pub fn speed_error(&self, state: &PayloadState) -> f64 {
        (state.velocity - self.v_des).length()
    }

    /// Observes the payload state at time `t`: settling and the unwrapped angle. Call it
    /// every step so that no turn of more than pi goes unseen.
    pub fn observe_payload(&mut self, t: f64, state: &PayloadState) {
        self.unwrapped_angle = match self.last_angle {
            None => state.angle,
            Some(last) => self.unwrapped_angle + ((state.angle - last + PI).rem_euclid(TAU) - PI),
        };
        self.last_angle = Some(state.angle);
        if self.speed_error(state) <= self.band {
            self.settled_since.get_or_insert(t);
        } else {
            self.settled_since = None;
        }
    }

    /// Observes what one robot applied at time `t` and the integral state (m) it used.
    pub fn observe_robot(&mut self, t: f64, force: &TransportForce, integral: DVec2) {
        self.peak_robot_force = self.peak_robot_force.max(force.applied.length());
        self.peak_integral = self.peak_integral.max(integral.length());
        match force.contact {
            Some(c) if c.on_rim => self.rim_sensed_robot_steps += 1,
            Some(_) => self.disk_sensed_robot_steps += 1,
            None => {}
        }
        if force.saturated {
            self.saturated_robot_steps += 1;
            self.last_saturation_time = Some(t);
        }
    }

    /// Observes how far a robot's centre is from its anchor (m).
    pub fn observe_joint(&mut self, error: f64) {
        self.peak_joint_error = self.peak_joint_error.max(error);
    }

    /// Lowers the clearances by this step's payload and robot gaps (m).
    pub fn observe_clearance(&mut self, payload: Option<f64>, robot: Option<f64>) {
        lower(&mut self.min_payload_clearance, payload);
        lower(&mut self.min_robot_clearance, robot);
    }

    /// The smallest of the payload and robot clearances (m).
    pub fn min_clearance(&self) -> Option<f64> {
        let mut m = self.min_payload_clearance;
        lower(&mut m, self.min_robot_clearance);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_is_the_start_of_the_last_stay_in_the_band() {
        let mut m = TransportMetrics::new(DVec2::new(0.1, 0.0));
        let state = |vx: f64| PayloadState {
            velocity: DVec2::new(vx, 0.0),
            ..Default::default()
        };
        for (t, vx) in [
            (0.0, 0.0),
            (1.0, 0.096),
            (2.0, 0.094),
            (3.0, 0.0951),
            (4.0, 0.1),
        ] {
            m.observe_payload(t, &state(vx));
        }
        assert_eq!(m.settled_since, Some(3.0));
    }

    #[test]
    fn angle_is_unwrapped() {
        let mut m = TransportMetrics::new(DVec2::ZERO);
        for k in 0..100 {
            let angle = (0.1 * k as f64 + PI).rem_euclid(TAU) - PI;
            m.observe_payload(
                k as f64,
                &PayloadState {
                    angle,
                    ..Default::default()
                },
            );
        }
        assert!(
            (m.unwrapped_angle - 9.9).abs() < 1e-9,
            "{}",
            m.unwrapped_angle
        );
    }
}
