//! The ray-cast range sensor: a ring of beams cast against the true obstacle shapes.

use std::f64::consts::TAU;

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use swarmsim_api::{ContactSource, CounterStream, SensedContact};

use super::contact_sensor::SensorParams;
use super::obstacle_grid::ObstacleGrid;
use crate::model::{NoiseStreams, RangeError, RobotNoise};

/// Beams per robot a percept keeps on the stack; more take one allocation per robot
/// that has an obstacle in range.
const STACK_BEAMS: usize = 64;

/// `N` beams evenly spaced around each robot; beam `j` of robot `i` points at angle
/// `phase_i + 2 pi j / N`, with `phase_i = 0` (`ray_phase = "fixed"`) or drawn once per
/// robot, uniform in `[0, 2 pi / N)` (`"random"`).
///
/// A beam reports the first obstacle it meets within `r + delta_c` of the robot's
/// centre (nearer obstacles hide farther ones), with range and bearing noise drawn per
/// beam. Each obstacle hit becomes one contact: its shortest noisy beam, the collision
/// vector pointing back along that beam. Only obstacles whose closest point is within
/// the reach (those the exact sensor found) are cast against, and of those only beams
/// within the angle their bounding disk subtends.
#[derive(Resource, Clone, Debug)]
pub struct RaySensor {
    beams: u32,
    random_phase: bool,
    /// Unit directions of the beams at phase 0.
    directions: Vec<DVec2>,
    beam_range: CounterStream,
    beam_bearing: CounterStream,
    phase: CounterStream,
}

impl RaySensor {
    /// A ring of `beams` beams (at least 1), streams from scenario `seed`.
    pub fn new(beams: u32, random_phase: bool, seed: u64) -> Self {
        let streams = NoiseStreams::new(seed);
        let spacing = TAU / f64::from(beams);
        Self {
            beams,
            random_phase,
            directions: (0..beams)
                .map(|j| DVec2::from_angle(f64::from(j) * spacing))
                .collect(),
            beam_range: streams.beam_range,
            beam_bearing: streams.beam_bearing,
            phase: streams.ray_phase,
        }
    }

    /// Number of beams.
    pub fn beams(&self) -> u32 {
        self.beams
    }

    /// Robot `id`'s beam phase (radians).
    pub fn phase(&self, id: u32) -> f64 {
        if self.random_phase {
            self.phase.uniform(id, 0, 0) * TAU / f64::from(self.beams)
        } else {
            0.0
        }
    }

    /// The range every beam of robot `id` at `q` measures at `step`, as a range finder
    /// reports it: the distance from the centre to the first obstacle boundary the beam
    /// meets, with the sensor's range noise (the draws [`Self::sense`] makes for the same
    /// beams), or the reach `r + delta_c` for a beam that meets none within it. `out` has
    /// one entry per beam, beam `j` at angle `phase + 2 pi j / N` in the world's axes.
    /// Obstacles that hold the centre are skipped, as in [`Self::sense`].
    #[expect(
        clippy::too_many_arguments,
        reason = "one robot's measurement: who, where, when, with what"
    )]
    pub fn beam_ranges(
        &self,
        id: u32,
        q: DVec2,
        step: u64,
        params: SensorParams,
        obstacles: &ObstacleGrid,
        noise: Option<&RobotNoise>,
        out: &mut [f64],
    ) {
        let reach = params.radius + params.sensing_range;
        let turn = DVec2::from_angle(self.phase(id));
        out.fill(f64::INFINITY);
        obstacles.for_each_near(q, reach, |_, obstacle| {
            if obstacle.contains(q) {
                return;
            }
            for (best, &beam) in out.iter_mut().zip(&self.directions) {
                if let Some(t) = obstacle.ray_distance(q, turn.rotate(beam), best.min(reach))
                    && t < *best
                {
                    *best = t;
                }
            }
        });
        for (j, range) in out.iter_mut().enumerate() {
            if !range.is_finite() {
                *range = reach;
                continue;
            }
            if let Some(noise) = noise.filter(|n| !n.params.exact_range_and_bearing()) {
                let error = RangeError {
                    params: &noise.params,
                    bias: 0.0,
                    range: &self.beam_range,
                    bearing: &self.beam_bearing,
                };
                let direction = turn.rotate(self.directions[j]);
                *range = error.measure(id, step, j as u64, *range, direction).0;
            }
        }
    }

    /// Replaces the obstacle contacts of `contacts` (as the exact sensor measured them,
    /// with [`sense_contacts`](super::sense_contacts)) by what the beams of robot `id` at
    /// `q` see at `step`.
    ///
    /// An obstacle that holds the robot's centre (a collision the controller could not
    /// prevent) keeps its exact contact: no beam leaves from inside it.
    #[expect(
        clippy::too_many_arguments,
        reason = "one robot's measurement: who, where, when, with what"
    )]
    pub fn sense(
        &self,
        id: u32,
        q: DVec2,
        step: u64,
        params: SensorParams,
        obstacles: &ObstacleGrid,
        noise: Option<&RobotNoise>,
        contacts: &mut Vec<SensedContact>,
    ) {
        let radius = params.radius;
        let reach = radius + params.sensing_range;
        let seen =
            |c: &SensedContact| matches!(c.source, ContactSource::Obstacle(_)) && c.gap >= -radius;
        if !contacts.iter().any(seen) {
            return; // nothing for a beam to meet: most robots, most steps
        }
        let n = self.beams as usize;
        let mut stack = [(f64::INFINITY, u32::MAX); STACK_BEAMS];
        let mut heap = Vec::new();
        let mut any_hit = false;
        let mut ring: Option<(f64, DVec2)> = None;
        let spacing = TAU / n as f64;
        let all = obstacles.obstacles();
        // A beam can meet an obstacle within the reach only if the obstacle's closest
        // point is within it: exactly the obstacles the exact sensor found. Those that
        // hold the centre (gap below -r) keep their exact contact.
        for c in contacts.iter() {
            let ContactSource::Obstacle(index) = c.source else {
                continue;
            };
            if c.gap < -radius {
                continue;
            }
            let obstacle = &all[index as usize];
            let (phase, turn) = *ring.get_or_insert_with(|| {
                let phase = self.phase(id);
                (phase, DVec2::from_angle(phase))
            });
            if n > STACK_BEAMS && heap.is_empty() {
                heap = vec![(f64::INFINITY, u32::MAX); n];
            }
            let best = if n <= STACK_BEAMS {
                &mut stack[..n]
            } else {
                &mut heap[..]
            };
            let to_center = obstacle.center - q;
            let distance = to_center.length();
            let bound = obstacle.shape.bounding_radius();
            // The beams within the bounding disk's angle, widened by a few rounding
            // units so that a beam grazing the disk is still cast.
            let (first, count) = if distance <= bound * (1.0 + 1e-9) {
                (0, n)
            } else {
                let half = (bound / distance).asin() + 1e-9;
                let centre = to_center.to_angle() - phase;
                let lo = ((centre - half) / spacing).ceil();
                let hi = ((centre + half) / spacing).floor();
                if hi < lo {
                    continue;
                }
                let count = ((hi - lo) as usize + 1).min(n);
                (lo.rem_euclid(n as f64) as usize, count)
            };
            for k in 0..count {
                let j = (first + k) % n;
                let direction = turn.rotate(self.directions[j]);
                let limit = best[j].0.min(reach);
                if let Some(t) = obstacle.ray_distance(q, direction, limit)
                    && t < best[j].0
                {
                    best[j] = (t, index);
                    any_hit = true;
                }
            }
        }
        contacts.retain(|c| matches!(c.source, ContactSource::Robot(_)) || c.gap < -radius);
        if !any_hit {
            return;
        }
        let best = if n <= STACK_BEAMS {
            &stack[..n]
        } else {
            &heap[..]
        };
        let first_contact = contacts.len();
        for (j, &(t, index)) in best.iter().enumerate() {
            if index == u32::MAX {
                continue;
            }
            let turn = ring.map_or(DVec2::X, |(_, turn)| turn);
            let direction = turn.rotate(self.directions[j]);
            let (range, direction) = match noise {
                Some(noise) if !noise.params.exact_range_and_bearing() => RangeError {
                    params: &noise.params,
                    bias: 0.0,
                    range: &self.beam_range,
                    bearing: &self.beam_bearing,
                }
                .measure(id, step, j as u64, t, direction),
                _ => (t, direction),
            };
            let contact = SensedContact {
                collision_vector: -direction * range,
                gap: range - radius,
                source: ContactSource::Obstacle(index),
            };
            match contacts[first_contact..]
                .iter_mut()
                .find(|c| c.source == contact.source)
            {
                Some(c) if c.gap <= contact.gap => {}
                Some(c) => *c = contact,
                None => contacts.push(contact),
            }
        }
    }
}
