//! A spatial hash of robot positions, rebuilt every step, for neighbour queries.

use bevy_ecs::prelude::Resource;
use glam::DVec2;

/// Robot positions and velocities bucketed by a hashed uniform grid.
///
/// Rebuilt from scratch each step by a counting sort, so its memory is `O(N)` however
/// far robots spread, and its contents depend only on the input order (robot ids), never
/// on hash-map iteration. The core rebuilds it in `Sense` with a cell size that covers
/// the largest reach any consumer asked for ([`NeighborGrid::request_reach`]).
#[derive(Resource, Debug, Default)]
pub struct NeighborGrid {
    cell_size: f64,
    mask: usize,
    bucket_start: Vec<u32>,
    entries: Vec<u32>,
    positions: Vec<DVec2>,
    velocities: Vec<DVec2>,
    requested_reach: f64,
}

impl NeighborGrid {
    /// Asks the core to build the grid with cells at least `reach` wide, so queries of
    /// that radius touch only the 3x3 block of cells around the query point.
    pub fn request_reach(&mut self, reach: f64) {
        self.requested_reach = self.requested_reach.max(reach);
    }

    /// The largest reach requested so far (0 when nobody needs the grid).
    pub fn requested_reach(&self) -> f64 {
        self.requested_reach
    }

    /// Rebuilds from `(position, velocity)` pairs indexed by robot id.
    pub fn rebuild(&mut self, cell_size: f64, states: impl ExactSizeIterator<Item = (DVec2, DVec2)>) {
        assert!(cell_size > 0.0 && cell_size.is_finite(), "cell size {cell_size}");
        let n = states.len();
        self.cell_size = cell_size;
        self.positions.clear();
        self.velocities.clear();
        for (p, v) in states {
            self.positions.push(p);
            self.velocities.push(v);
        }
        let buckets = (2 * n).next_power_of_two().max(16);
        self.mask = buckets - 1;
        self.bucket_start.clear();
        self.bucket_start.resize(buckets + 1, 0);
        for p in &self.positions {
            let b = self.bucket_of(self.cell_of(*p));
            self.bucket_start[b + 1] += 1;
        }
        for b in 0..buckets {
            self.bucket_start[b + 1] += self.bucket_start[b];
        }
        self.entries.clear();
        self.entries.resize(n, 0);
        let mut cursor = self.bucket_start[..buckets].to_vec();
        for (id, p) in self.positions.iter().enumerate() {
            let b = self.bucket_of(self.cell_of(*p));
            self.entries[cursor[b] as usize] = id as u32;
            cursor[b] += 1;
        }
    }

    /// Number of robots indexed.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// `true` when no robot is indexed.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// Position of robot `id` when the grid was built.
    pub fn position(&self, id: u32) -> DVec2 {
        self.positions[id as usize]
    }

    /// Velocity of robot `id` when the grid was built.
    pub fn velocity(&self, id: u32) -> DVec2 {
        self.velocities[id as usize]
    }

    /// Calls `visit(id)` once for every robot whose centre is within `radius` of `q`,
    /// in increasing id order within each bucket (deterministic).
    pub fn for_each_within(&self, q: DVec2, radius: f64, mut visit: impl FnMut(u32)) {
        if self.positions.is_empty() {
            return;
        }
        let rings = (radius / self.cell_size).ceil().max(1.0) as i64;
        let (cx, cy) = self.cell_of(q);
        let r2 = radius * radius;
        // Distinct cells can hash to one bucket; visit each bucket once. Queries of up
        // to two rings (the common case) stay on the stack.
        let side = (2 * rings + 1) as usize;
        let mut on_stack = [0usize; 25];
        let mut on_heap = Vec::new();
        let buckets: &mut [usize] = if side * side <= on_stack.len() {
            &mut on_stack[..side * side]
        } else {
            on_heap.resize(side * side, 0);
            &mut on_heap
        };
        let mut i = 0;
        for dy in -rings..=rings {
            for dx in -rings..=rings {
                buckets[i] = self.bucket_of((cx + dx, cy + dy));
                i += 1;
            }
        }
        buckets.sort_unstable();
        let mut previous = usize::MAX;
        for &b in buckets.iter() {
            if b == previous {
                continue;
            }
            previous = b;
            let range = self.bucket_start[b] as usize..self.bucket_start[b + 1] as usize;
            for &id in &self.entries[range] {
                if (self.positions[id as usize] - q).length_squared() <= r2 {
                    visit(id);
                }
            }
        }
    }

    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        ((p.x / self.cell_size).floor() as i64, (p.y / self.cell_size).floor() as i64)
    }

    fn bucket_of(&self, (x, y): (i64, i64)) -> usize {
        let h = (x as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (y as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
        ((h ^ (h >> 29)) as usize) & self.mask
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_robots_within_radius() {
        let mut grid = NeighborGrid::default();
        let points: Vec<DVec2> = (0..400)
            .map(|i| DVec2::new((i % 20) as f64 * 0.37 - 3.0, (i / 20) as f64 * 0.29 + 1e3))
            .collect();
        grid.rebuild(0.7, points.iter().map(|&p| (p, DVec2::ZERO)));
        for (qi, &q) in points.iter().enumerate().step_by(7) {
            for radius in [0.3, 0.7, 1.9] {
                let mut found = Vec::new();
                grid.for_each_within(q, radius, |id| found.push(id));
                found.sort_unstable();
                let expected: Vec<u32> = (0..points.len() as u32)
                    .filter(|&j| (points[j as usize] - q).length() <= radius)
                    .collect();
                assert_eq!(found, expected, "query {qi} radius {radius}");
            }
        }
    }
}
