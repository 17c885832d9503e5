//! The rim point closest to the obstacles, found by branch and bound over blocks of rim samples.
//!
//! The signed distance to a set of obstacles is 1-Lipschitz, so a block of samples whose
//! centre is at signed distance `d` has no sample closer than `d - radius`, the block's
//! radius around that centre. Blocks are refined in order of that bound until no block
//! can beat the best sample: the smallest gap is the one a check of every sample finds,
//! at a few percent of the projections.

use glam::DVec2;
use swarmsim_api::ObstacleField;

use crate::payload_frame::PayloadFrame;

/// Samples per block: about 8 cm of rim at the 5 mm sample spacing.
const BLOCK_LEN: usize = 16;

/// Consecutive samples, bounded by a disk around one of them.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Block {
    start: usize,
    end: usize,
    centre: DVec2,
    radius: f64,
}

/// A sampled piece of the payload rim, in the payload frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RimBlocks {
    samples: Vec<DVec2>,
    blocks: Vec<Block>,
}

/// The rim sample with the smallest signed distance to an obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RimHit {
    /// Signed distance from the sample to the obstacle (m), negative inside.
    pub gap: f64,
    /// The sample, in world coordinates.
    pub point: DVec2,
    /// The closest boundary point of the obstacle.
    pub closest: DVec2,
    /// Obstacle index.
    pub obstacle: u32,
}

/// The obstacle closest to `point` among those within `reach`, ties to the lower index.
fn nearest(field: &dyn ObstacleField, point: DVec2, reach: f64) -> Option<RimHit> {
    let mut best: Option<RimHit> = None;
    field.for_each_near(point, reach, &mut |obstacle, closest, gap| {
        let better = best.is_none_or(|b| {
            gap.total_cmp(&b.gap)
                .then(obstacle.cmp(&b.obstacle))
                .is_lt()
        });
        if gap <= reach && better {
            best = Some(RimHit {
                gap,
                point,
                closest,
                obstacle,
            });
        }
    });
    best
}

impl RimBlocks {
    /// Blocks over `samples`, taken in order (pass them along the rim).
    pub fn new(samples: Vec<DVec2>) -> Self {
        let blocks = (0..samples.len())
            .step_by(BLOCK_LEN)
            .map(|start| {
                let end = (start + BLOCK_LEN).min(samples.len());
                let centre = samples[(start + end) / 2];
                let radius = samples[start..end]
                    .iter()
                    .map(|s| (*s - centre).length())
                    .fold(0.0, f64::max);
                Block {
                    start,
                    end,
                    centre,
                    radius,
                }
            })
            .collect();
        Self { samples, blocks }
    }

    /// The samples, in the payload frame.
    pub fn samples(&self) -> &[DVec2] {
        &self.samples
    }

    /// The sample closest to an obstacle with the payload at `frame`, if its signed
    /// distance is at most `reach` (ties to the lower obstacle index, then the block
    /// refined first).
    pub fn closest(
        &self,
        field: &dyn ObstacleField,
        frame: &PayloadFrame,
        reach: f64,
    ) -> Option<RimHit> {
        let mut bounds: Vec<(f64, usize)> = self
            .blocks
            .iter()
            .enumerate()
            .filter_map(|(i, b)| {
                nearest(field, frame.to_world(b.centre), reach + b.radius)
                    .map(|hit| (hit.gap - b.radius, i))
            })
            .collect();
        bounds.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut best: Option<RimHit> = None;
        for (bound, i) in bounds {
            if bound > reach || best.is_some_and(|b| bound > b.gap) {
                break;
            }
            let block = self.blocks[i];
            for &local in &self.samples[block.start..block.end] {
                if let Some(hit) = nearest(field, frame.to_world(local), reach) {
                    let better = best.is_none_or(|b| {
                        hit.gap
                            .total_cmp(&b.gap)
                            .then(hit.obstacle.cmp(&b.obstacle))
                            .is_lt()
                    });
                    if better {
                        best = Some(hit);
                    }
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::payload_geometry::PayloadGeometry;
    use swarmsim_api::PayloadShape;

    /// Disk obstacles, for tests.
    struct Disks(Vec<(DVec2, f64)>);

    impl ObstacleField for Disks {
        fn for_each_near(&self, point: DVec2, _reach: f64, visit: &mut dyn FnMut(u32, DVec2, f64)) {
            for (i, &(c, r)) in self.0.iter().enumerate() {
                let d = point - c;
                visit(i as u32, c + r * d.normalize(), d.length() - r);
            }
        }
    }

    #[test]
    fn branch_and_bound_finds_the_smallest_gap_of_all_samples() {
        let field = Disks(vec![
            (DVec2::new(1.1, 0.3), 0.3),
            (DVec2::new(-0.2, -0.9), 0.25),
        ]);
        for shape in [
            PayloadShape::Rectangle {
                half_extents: DVec2::new(0.6, 0.3),
            },
            PayloadShape::Ellipse {
                semi_axes: DVec2::new(0.7, 0.4),
            },
        ] {
            let rim = RimBlocks::new(PayloadGeometry(shape).rim_samples(0.005));
            for k in 0..36 {
                let frame = PayloadFrame {
                    position: DVec2::new(0.01 * k as f64, -0.005 * k as f64),
                    angle: 0.17 * k as f64,
                };
                let brute = rim
                    .samples()
                    .iter()
                    .filter_map(|s| nearest(&field, frame.to_world(*s), 0.5))
                    .map(|h| h.gap)
                    .fold(f64::INFINITY, f64::min);
                let found = rim
                    .closest(&field, &frame, 0.5)
                    .map_or(f64::INFINITY, |h| h.gap);
                assert_eq!(found, brute, "{shape:?} at step {k}");
            }
        }
    }
}
