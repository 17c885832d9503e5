//! A robot's odometry bias: constant, or a random walk.

use bevy_ecs::prelude::Component;
use glam::DVec2;

use crate::model::{NoiseParams, NoiseStreams, normal_vector};

/// The bias of a robot's measured velocity (m/s), per component.
///
/// State, not a draw: with `velocity_bias_walk > 0` it moves by a Gaussian step of
/// standard deviation `velocity_bias_walk sqrt(dt)` per component after every
/// measurement. It lives on the robot's entity so that a saved world carries it.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct VelocityBias(pub DVec2);

impl VelocityBias {
    /// Robot `id`'s initial bias.
    pub fn initial(id: u32, params: &NoiseParams, streams: &NoiseStreams) -> Self {
        Self(params.velocity_bias_sigma * normal_vector(&streams.velocity_bias, id, 0))
    }

    /// One step of the random walk, drawn for robot `id` at `step`.
    pub fn walk(
        &mut self,
        id: u32,
        step: u64,
        params: &NoiseParams,
        streams: &NoiseStreams,
        dt: f64,
    ) {
        if params.velocity_bias_walk != 0.0 {
            self.0 += params.velocity_bias_walk
                * dt.sqrt()
                * normal_vector(&streams.velocity_walk, id, step);
        }
    }
}
