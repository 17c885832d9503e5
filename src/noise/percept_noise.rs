//! Noise on what a robot senses: obstacle ranges and bearings, missed detections, and
//! odometry.

use bevy_ecs::prelude::{Query, Res, Resource};
use swarmsim_api::{ContactSource, Percept, Robot, SimClock, for_each_robot};

use super::velocity_bias::VelocityBias;
use crate::model::{NoiseStreams, RangeError, RobotNoise, contact_key, normal_vector};

/// Which contacts the percept noise acts on.
#[derive(Resource, Clone, Copy, Debug, PartialEq, Eq)]
pub struct PerceptNoiseScope {
    /// Obstacle contacts get range, bearing and detection noise here; `false` when the
    /// ray sensor has already put noise on each of its beams.
    pub obstacles: bool,
}

/// Perturbs every robot's percept after the sensors measured it: each contact's range
/// and bearing, each obstacle's detection, the measured velocity. Ground truth (the
/// exact-gap record, the nearest gaps the engine uses) was taken before.
pub fn perturb_percepts(
    streams: Res<NoiseStreams>,
    scope: Res<PerceptNoiseScope>,
    clock: Res<SimClock>,
    mut robots: Query<(&Robot, &RobotNoise, &mut Percept, &mut VelocityBias)>,
) {
    let streams = &*streams;
    let step = clock.step;
    let dt = clock.dt;
    let obstacles = scope.obstacles;
    for_each_robot!(robots, |(robot, noise, mut percept, mut bias)| {
        let id = robot.id;
        let p = &noise.params;
        let percept = &mut *percept;
        if p.detection_probability < 1.0 && obstacles {
            percept.contacts.retain(|c| {
                !matches!(c.source, ContactSource::Obstacle(_))
                    || streams.detection.uniform(id, step, contact_key(c.source))
                        < p.detection_probability
            });
        }
        if !p.exact_range_and_bearing() {
            let error = RangeError {
                params: p,
                bias: noise.range_bias,
                range: &streams.range,
                bearing: &streams.bearing,
            };
            for c in &mut percept.contacts {
                if obstacles || matches!(c.source, ContactSource::Robot(_)) {
                    error.perturb(id, step, c);
                }
            }
        }
        if !p.exact_odometry() {
            percept.velocity += bias.0;
            if p.velocity_sigma != 0.0 {
                percept.velocity += p.velocity_sigma * normal_vector(&streams.velocity, id, step);
            }
            bias.walk(id, step, p, streams, dt);
        }
    });
}
