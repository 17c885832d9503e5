//! Noise on the force a robot applies.

use bevy_ecs::prelude::{Query, Res};
use swarmsim_api::{ForceAccumulator, Robot, SimClock, for_each_robot};

use crate::model::{NoiseStreams, RobotNoise};

/// `F = f F_cmd + b`: the commanded force scaled by a per-step Gaussian factor `f`
/// around 1 and shifted by the robot's constant bias `b`. Runs in
/// `ActuateSystems::Limit` before the actuator limits, so saturation still bounds what
/// the engine receives.
pub fn perturb_forces(
    streams: Res<NoiseStreams>,
    clock: Res<SimClock>,
    mut robots: Query<(&Robot, &RobotNoise, &mut ForceAccumulator)>,
) {
    let streams = &*streams;
    let step = clock.step;
    for_each_robot!(robots, |(robot, noise, mut force)| {
        let p = &noise.params;
        if p.exact_actuation() {
            return;
        }
        let mut f = force.force;
        if p.force_factor_sigma != 0.0 {
            f *= 1.0 + p.force_factor_sigma * streams.force_factor.normal(robot.id, step, 0);
        }
        force.force = f + noise.force_bias;
    });
}
