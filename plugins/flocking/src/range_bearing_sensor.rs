//! A range-and-bearing sensor with velocity: the relative position and relative velocity
//! of every neighbour within the interaction range, with optional Gaussian noise.

use bevy_ecs::prelude::{Component, Query, Res, Resource};
use glam::DVec2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use swarmsim_api::{NeighborGrid, Robot};

use crate::config::NoiseConfig;
use swarmsim_api::for_each_robot;

/// One neighbour as robot `i` measures it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensedNeighbor {
    /// The neighbour's id (a range-and-bearing message identifies its sender).
    pub id: u32,
    /// Measured `q_j - q_i` (m), world frame.
    pub offset: DVec2,
    /// Measured `p_j - p_i` (m/s), world frame.
    pub relative_velocity: DVec2,
}

/// What a robot's range-and-bearing sensor reported this step.
#[derive(Component, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NeighborPercept {
    /// Every neighbour whose true centre distance is at most the range, in the neighbour
    /// grid's (deterministic) order.
    pub neighbors: Vec<SensedNeighbor>,
}

/// The random stream of one robot's sensor noise.
#[derive(Component, Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SensorNoiseStream(pub ChaCha8Rng);

/// The sensor model, shared by every robot.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct RangeBearingSensor {
    /// Interaction range `r`, centre to centre (m).
    pub range: f64,
    /// Measurement noise.
    pub noise: NoiseConfig,
}

impl RangeBearingSensor {
    /// The name of the random stream the noise is drawn from.
    pub const NOISE_STREAM: &'static str = "flocking.range_bearing_noise";

    /// Fills `out` with robot `id`'s measurements of its neighbours in `grid`.
    ///
    /// Detection follows the true distance; noise then perturbs what is measured. In
    /// this order per neighbour: range (clamped at zero), bearing, then the two components
    /// of the relative velocity. Bearings are world-frame, like the paper's collision
    /// vectors: the robots carry no heading.
    pub fn measure(
        &self,
        id: u32,
        grid: &NeighborGrid,
        mut rng: Option<&mut ChaCha8Rng>,
        out: &mut Vec<SensedNeighbor>,
    ) {
        out.clear();
        let q = grid.position(id);
        let p = grid.velocity(id);
        grid.for_each_within(q, self.range, |other| {
            if other == id {
                return;
            }
            let mut offset = grid.position(other) - q;
            let mut relative_velocity = grid.velocity(other) - p;
            if let Some(rng) = rng.as_deref_mut() {
                let mut gauss = |sd: f64| sd * rng.sample::<f64, _>(StandardNormal);
                let range = (offset.length() + gauss(self.noise.range_sd)).max(0.0);
                let bearing = offset.y.atan2(offset.x) + gauss(self.noise.bearing_sd);
                offset = range * DVec2::from_angle(bearing);
                relative_velocity +=
                    DVec2::new(gauss(self.noise.velocity_sd), gauss(self.noise.velocity_sd));
            }
            out.push(SensedNeighbor {
                id: other,
                offset,
                relative_velocity,
            });
        });
    }
}

/// Fills every robot's [`NeighborPercept`] from the neighbour grid of this step.
///
/// Runs in `SenseSystems::Measure`, after the core has rebuilt the grid in
/// `SenseSystems::Index`.
pub fn sense_neighbors(
    sensor: Res<RangeBearingSensor>,
    grid: Res<NeighborGrid>,
    mut robots: Query<(&Robot, &mut NeighborPercept, Option<&mut SensorNoiseStream>)>,
) {
    let sensor = *sensor;
    let grid = &*grid;
    for_each_robot!(robots, |(robot, mut percept, noise)| {
        let rng = noise.map(|n| &mut n.into_inner().0);
        sensor.measure(robot.id, grid, rng, &mut percept.neighbors);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::noise_stream::noise_stream;

    fn grid(points: &[(DVec2, DVec2)]) -> NeighborGrid {
        let mut grid = NeighborGrid::default();
        grid.rebuild(0.5, points.iter().copied());
        grid
    }

    #[test]
    fn noiseless_measurements_are_exact_relative_states_within_range() {
        let g = grid(&[
            (DVec2::new(0.0, 0.0), DVec2::new(0.1, 0.0)),
            (DVec2::new(0.24, 0.32), DVec2::new(0.0, 0.2)),
            (DVec2::new(-0.48, 0.0), DVec2::ZERO),
            (DVec2::new(0.0, -0.481), DVec2::ZERO),
        ]);
        let sensor = RangeBearingSensor {
            range: 0.48,
            noise: NoiseConfig::default(),
        };
        let mut out = Vec::new();
        sensor.measure(0, &g, None, &mut out);
        out.sort_by_key(|n| n.id);
        assert_eq!(out.len(), 2, "{out:?}");
        assert_eq!(out[0].id, 1);
        assert_eq!(out[0].offset, DVec2::new(0.24, 0.32));
        assert_eq!(out[0].relative_velocity, DVec2::new(-0.1, 0.2));
        assert_eq!((out[1].id, out[1].offset), (2, DVec2::new(-0.48, 0.0)));
    }

    #[test]
    fn noise_has_the_configured_spread_and_is_reproducible() {
        let g = grid(&[
            (DVec2::ZERO, DVec2::ZERO),
            (DVec2::new(0.4, 0.0), DVec2::ZERO),
        ]);
        let sensor = RangeBearingSensor {
            range: 0.48,
            noise: NoiseConfig {
                range_sd: 0.01,
                bearing_sd: 0.05,
                velocity_sd: 0.002,
            },
        };
        let mut rng = noise_stream(3, RangeBearingSensor::NOISE_STREAM, 0);
        let mut again = noise_stream(3, RangeBearingSensor::NOISE_STREAM, 0);
        let (mut out, mut out_again) = (Vec::new(), Vec::new());
        let n = 20_000;
        let (mut range_sq, mut bearing_sq, mut velocity_sq) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            sensor.measure(0, &g, Some(&mut rng), &mut out);
            sensor.measure(0, &g, Some(&mut again), &mut out_again);
            assert_eq!(out, out_again);
            let m = out[0];
            range_sq += (m.offset.length() - 0.4).powi(2);
            bearing_sq += m.offset.y.atan2(m.offset.x).powi(2);
            velocity_sq += m.relative_velocity.length_squared() / 2.0;
        }
        let sd = |sum: f64| (sum / n as f64).sqrt();
        // 20 000 samples: the sample standard deviation is within 2% with near certainty.
        assert!((sd(range_sq) / 0.01 - 1.0).abs() < 0.02, "{}", sd(range_sq));
        assert!(
            (sd(bearing_sq) / 0.05 - 1.0).abs() < 0.02,
            "{}",
            sd(bearing_sq)
        );
        assert!(
            (sd(velocity_sq) / 0.002 - 1.0).abs() < 0.02,
            "{}",
            sd(velocity_sq)
        );
    }
}
