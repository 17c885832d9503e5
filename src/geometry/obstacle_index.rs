//! An obstacle-only bounding-volume hierarchy, built once, for range queries.

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};

use super::obstacle::Obstacle;

/// The obstacles of a scenario and a BVH over their bounding boxes.
///
/// Robots are not in it: a query costs `O(log M)` in the obstacle count `M`, whatever the
/// number of robots.
#[derive(Resource)]
pub struct ObstacleIndex {
    obstacles: Vec<Obstacle>,
    bvh: Bvh,
}

impl std::fmt::Debug for ObstacleIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ObstacleIndex")
            .field("obstacles", &self.obstacles)
            .finish_non_exhaustive()
    }
}

/// The indexed obstacles read as a slice, in scenario order.
impl std::ops::Deref for ObstacleIndex {
    type Target = [Obstacle];

    fn deref(&self) -> &[Obstacle] {
        &self.obstacles
    }
}

impl swarmsim_api::ObstacleField for ObstacleIndex {
    fn for_each_near(&self, point: DVec2, reach: f64, visit: &mut dyn FnMut(u32, DVec2, f64)) {
        ObstacleIndex::for_each_near(self, point, reach, |i, o| {
            let projection = o.project(point);
            visit(i, projection.point, projection.signed_distance);
        });
    }
}

impl ObstacleIndex {
    /// Builds the index over `obstacles` (indices follow the slice order).
    pub fn new(obstacles: Vec<Obstacle>) -> Self {
        let boxes: Vec<Aabb> = obstacles
            .iter()
            .map(|o| {
                let h = o.aabb_half_extents();
                Aabb::new(o.center - h, o.center + h)
            })
            .collect();
        let bvh = Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes);
        Self { obstacles, bvh }
    }

    /// The obstacles, in scenario order.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// Calls `visit(index, obstacle)` for every obstacle whose bounding box meets the
    /// square of half-width `reach` around `q`, in increasing index order.
    pub fn for_each_near(&self, q: DVec2, reach: f64, mut visit: impl FnMut(u32, &Obstacle)) {
        if self.obstacles.is_empty() {
            return;
        }
        let query = Aabb::new(q - DVec2::splat(reach), q + DVec2::splat(reach));
        // The BVH yields leaves in tree order; sorting keeps every consumer's order
        // independent of how the tree was built. A handful of candidates is typical.
        let mut found: [u32; 16] = [0; 16];
        let mut count = 0;
        let mut overflow: Vec<u32> = Vec::new();
        for leaf in self.bvh.intersect_aabb(&query) {
            if count < found.len() {
                found[count] = leaf;
                count += 1;
            } else {
                overflow.push(leaf);
            }
        }
        if overflow.is_empty() {
            let found = &mut found[..count];
            found.sort_unstable();
            for &i in found.iter() {
                visit(i, &self.obstacles[i as usize]);
            }
        } else {
            overflow.extend_from_slice(&found);
            overflow.sort_unstable();
            for i in overflow {
                visit(i, &self.obstacles[i as usize]);
            }
        }
    }
}
