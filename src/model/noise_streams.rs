//! The named random streams of sensing, odometry and actuation noise.

use bevy_ecs::prelude::Resource;
use swarmsim_api::CounterStream;

/// One stateless stream per random quantity, so that turning one noise source on never
/// changes the values another draws.
///
/// Draws are indexed by robot id and step; the index within a step is the sensed
/// thing's [`contact_key`](super::range_error::contact_key), the beam number, or the vector
/// component.
#[derive(Resource, Clone, Copy, Debug)]
pub struct NoiseStreams {
    /// `noise.range`: the range error of an exact-sensor contact.
    pub range: CounterStream,
    /// `noise.bearing`: the bearing error of an exact-sensor contact.
    pub bearing: CounterStream,
    /// `noise.detection`: whether an obstacle in range is sensed.
    pub detection: CounterStream,
    /// `noise.range_bias`: each robot's constant range bias (step 0).
    pub range_bias: CounterStream,
    /// `noise.velocity`: the per-step velocity error.
    pub velocity: CounterStream,
    /// `noise.velocity_bias`: each robot's initial velocity bias (step 0).
    pub velocity_bias: CounterStream,
    /// `noise.velocity_walk`: the per-step increment of the velocity bias.
    pub velocity_walk: CounterStream,
    /// `noise.force_factor`: the per-step force factor.
    pub force_factor: CounterStream,
    /// `noise.force_bias`: each robot's constant force bias (step 0).
    pub force_bias: CounterStream,
    /// `rays.range`: the range error of a beam.
    pub beam_range: CounterStream,
    /// `rays.bearing`: the bearing error of a beam.
    pub beam_bearing: CounterStream,
    /// `rays.phase`: each robot's beam phase (step 0).
    pub ray_phase: CounterStream,
}

impl NoiseStreams {
    /// The streams of scenario `seed`.
    pub fn new(seed: u64) -> Self {
        let s = |name| CounterStream::new(seed, name);
        Self {
            range: s("noise.range"),
            bearing: s("noise.bearing"),
            detection: s("noise.detection"),
            range_bias: s("noise.range_bias"),
            velocity: s("noise.velocity"),
            velocity_bias: s("noise.velocity_bias"),
            velocity_walk: s("noise.velocity_walk"),
            force_factor: s("noise.force_factor"),
            force_bias: s("noise.force_bias"),
            beam_range: s("rays.range"),
            beam_bearing: s("rays.bearing"),
            ray_phase: s("rays.phase"),
        }
    }
}
