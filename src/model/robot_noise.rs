//! A robot's noise settings and the constant biases drawn for it once.

use bevy_ecs::prelude::Component;
use glam::DVec2;

use super::noise_params::NoiseParams;
use super::noise_streams::NoiseStreams;

/// A robot's noise: its settings, and the biases drawn once, at step 0, from the
/// scenario's streams (so the same robot gets the same biases on every run).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct RobotNoise {
    /// The settings of the robot (its spawn group's, or `[robot.noise]`).
    pub params: NoiseParams,
    /// Added to every range the exact sensor measures (m).
    pub range_bias: f64,
    /// Added to every force the robot applies, before saturation (N).
    pub force_bias: DVec2,
}

impl RobotNoise {
    /// Robot `id`'s noise with settings `params`.
    pub fn draw(id: u32, params: NoiseParams, streams: &NoiseStreams) -> Self {
        Self {
            params,
            range_bias: params.range_bias_sigma * streams.range_bias.normal(id, 0, 0),
            force_bias: params.force_bias_sigma * normal_vector(&streams.force_bias, id, 0),
        }
    }
}

/// A vector of two independent standard normal draws (indices 0 and 1) of `robot` at
/// `step`.
pub fn normal_vector(stream: &swarmsim_api::CounterStream, robot: u32, step: u64) -> DVec2 {
    DVec2::new(stream.normal(robot, step, 0), stream.normal(robot, step, 1))
}
