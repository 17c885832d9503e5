//! A uniform grid of obstacle candidates for range queries of one fixed reach.

use std::sync::Arc;

use bevy_ecs::prelude::Resource;
use glam::DVec2;

use crate::geometry::{Obstacle, ObstacleIndex};

/// What a query needs of an obstacle without touching the obstacle itself.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bounds {
    center: DVec2,
    /// Half extents of the axis-aligned box [`ObstacleIndex`] indexes.
    half_extents: DVec2,
    /// Radius of a disk around `center` that contains the obstacle.
    radius: f64,
}

/// For every cell of a uniform grid, the obstacles a query of reach up to `reach` from a
/// point in the cell may find, in increasing index order.
///
/// Built once per scenario. A query reads one cell, so it costs `O(1)` in the number of
/// obstacles (the BVH of [`ObstacleIndex`] costs a tree walk per query). It visits exactly
/// the obstacles [`ObstacleIndex::for_each_near`] visits for the same point and reach
/// (up to rounding at the box edge, where both keep the obstacle), in the same order,
/// except those whose bounding disk is beyond the reach: no boundary point of theirs can
/// be within it.
#[derive(Resource)]
pub struct ObstacleGrid {
    index: Arc<ObstacleIndex>,
    bounds: Vec<Bounds>,
    reach: f64,
    origin: DVec2,
    cell: f64,
    columns: i64,
    rows: i64,
    cell_start: Vec<u32>,
    entries: Vec<u32>,
}

/// `floor(x)` as an integer, without the library call `f64::floor` becomes on baseline
/// x86-64; the same value for every finite `x` in range.
fn floor_to_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub(i64::from(x < t as f64))
}

impl ObstacleGrid {
    /// Cells per obstacle entry aimed for: fewer cells per obstacle make larger cells and
    /// more candidates per query.
    const CELLS_PER_OBSTACLE: f64 = 64.0;

    /// A grid over the obstacles of `index` (shared, not copied) for queries of reach up
    /// to `reach`.
    pub fn new(index: Arc<ObstacleIndex>, reach: f64) -> Self {
        let bounds: Vec<Bounds> = index
            .iter()
            .map(|o| Bounds {
                center: o.center,
                half_extents: o.aabb_half_extents(),
                radius: o.shape.bounding_radius(),
            })
            .collect();
        let reach = reach.max(0.0);
        let mut grid = Self {
            index,
            bounds,
            reach,
            origin: DVec2::ZERO,
            cell: 1.0,
            columns: 0,
            rows: 0,
            cell_start: vec![0],
            entries: Vec::new(),
        };
        if grid.bounds.is_empty() {
            return grid;
        }
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for b in &grid.bounds {
            lo = lo.min(b.center - b.half_extents);
            hi = hi.max(b.center + b.half_extents);
        }
        lo -= DVec2::splat(reach);
        hi += DVec2::splat(reach);
        let size = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
        // Cells about as wide as the reach, but never more than a fixed number per obstacle
        // (a few obstacles far apart would otherwise ask for a huge empty grid), and
        // coarser while the lists would grow too long.
        let n = grid.bounds.len() as f64;
        let mut cell = reach
            .max((size.x * size.y / (Self::CELLS_PER_OBSTACLE * n + 4096.0)).sqrt())
            .max(size.max_element() / 65_536.0);
        let budget = 64.0 * n + 1e6;
        while grid
            .bounds
            .iter()
            .map(|b| {
                let span = 2.0 * (b.half_extents + DVec2::splat(reach)) / cell + 2.0;
                span.x * span.y
            })
            .sum::<f64>()
            > budget
        {
            cell *= 2.0;
        }
        grid.origin = lo;
        grid.cell = cell;
        grid.columns = (size.x / cell).ceil() as i64 + 1;
        grid.rows = (size.y / cell).ceil() as i64 + 1;
        let cells = (grid.columns * grid.rows) as usize;
        // Counting sort of (cell, obstacle) pairs, obstacles in index order within a cell.
        let mut counts = vec![0u32; cells + 1];
        grid.for_each_cell_pair(|c, _| counts[c + 1] += 1);
        for c in 0..cells {
            counts[c + 1] += counts[c];
        }
        let mut cursor = counts.clone();
        let mut entries = vec![0u32; counts[cells] as usize];
        grid.for_each_cell_pair(|c, i| {
            entries[cursor[c] as usize] = i;
            cursor[c] += 1;
        });
        grid.cell_start = counts;
        grid.entries = entries;
        grid
    }

    /// Calls `f(cell, obstacle)` for every cell whose square, grown by the reach, meets the
    /// obstacle's box; obstacles in index order.
    fn for_each_cell_pair(&self, mut f: impl FnMut(usize, u32)) {
        for (i, b) in self.bounds.iter().enumerate() {
            let lo = self.cell_of(b.center - b.half_extents - DVec2::splat(self.reach));
            let hi = self.cell_of(b.center + b.half_extents + DVec2::splat(self.reach));
            for y in lo.1.max(0)..=hi.1.min(self.rows - 1) {
                for x in lo.0.max(0)..=hi.0.min(self.columns - 1) {
                    f((y * self.columns + x) as usize, i as u32);
                }
            }
        }
    }

    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        let local = (p - self.origin) / self.cell;
        (floor_to_i64(local.x), floor_to_i64(local.y))
    }

    /// The reach the grid was built for (m).
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// The obstacles, in scenario order.
    pub fn obstacles(&self) -> &[Obstacle] {
        self.index.obstacles()
    }

    /// Calls `visit(index, obstacle)` for every obstacle whose bounding box meets the
    /// square of half-width `reach` around `q` and whose bounding disk comes within
    /// `reach` of `q`, in increasing index order. `reach` must not exceed
    /// [`ObstacleGrid::reach`].
    pub fn for_each_near(&self, q: DVec2, reach: f64, mut visit: impl FnMut(u32, &Obstacle)) {
        debug_assert!(
            reach <= self.reach,
            "query reach {reach} beyond the grid's {}",
            self.reach
        );
        let (x, y) = self.cell_of(q);
        if x < 0 || y < 0 || x >= self.columns || y >= self.rows {
            return;
        }
        let c = (y * self.columns + x) as usize;
        // Both tests keep everything within rounding of the reach: they only drop
        // obstacles that cannot have a boundary point within it.
        let reach = reach * (1.0 + 1e-9) + 1e-12;
        let obstacles = self.index.obstacles();
        for &i in &self.entries[self.cell_start[c] as usize..self.cell_start[c + 1] as usize] {
            let b = &self.bounds[i as usize];
            let d = (q - b.center).abs();
            if d.x > b.half_extents.x + reach || d.y > b.half_extents.y + reach {
                continue;
            }
            let r = b.radius + reach;
            if d.length_squared() > r * r {
                continue;
            }
            visit(i, &obstacles[i as usize]);
        }
    }
}
