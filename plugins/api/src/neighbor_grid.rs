//! A spatial hash of robot positions, rebuilt every step, for neighbour queries.

use bevy_ecs::prelude::Resource;
use glam::DVec2;

/// Robot positions and velocities bucketed by a uniform grid.
///
/// Rebuilt from scratch each step by a counting sort, so its contents depend only on the
/// input order (robot ids), never on hash-map iteration. While the robots' bounding box
/// spans at most a few cells per robot the grid is dense, and a query scans one
/// contiguous run of entries per row of cells; when robots spread far apart, cells are
/// hashed into `O(N)` buckets instead, so memory stays `O(N)` however far they go. The
/// core rebuilds it in `Sense` with a cell size that covers the largest reach any
/// consumer asked for ([`NeighborGrid::request_reach`]).
#[derive(Resource, Debug, Default)]
pub struct NeighborGrid {
    cell_size: f64,
    layout: Layout,
    bucket_start: Vec<u32>,
    entries: Vec<(DVec2, u32)>,
    positions: Vec<DVec2>,
    velocities: Vec<DVec2>,
    cursor: Vec<u32>,
    cells: Vec<(i64, i64)>,
    buckets: Vec<u32>,
    requested_reach: f64,
}

/// The cell of a robot that has left the world: no real position maps to it (a position
/// that far out is refused long before).
const ABSENT: (i64, i64) = (i64::MIN, i64::MIN);

#[derive(Debug, Default, Clone, Copy)]
enum Layout {
    #[default]
    Empty,
    Dense {
        min_x: i64,
        min_y: i64,
        nx: i64,
        ny: i64,
    },
    Hashed {
        mask: usize,
    },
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
    pub fn rebuild(
        &mut self,
        cell_size: f64,
        states: impl ExactSizeIterator<Item = (DVec2, DVec2)>,
    ) {
        self.rebuild_present(cell_size, states.map(Some));
    }

    /// Rebuilds from the states of robots indexed by id, `None` for a robot that has left
    /// the world ([`Removed`](crate::Removed)): its id keeps its slot, so every other id
    /// means what it did, but no query visits it and it is not
    /// [`present`](Self::is_present).
    pub fn rebuild_present(
        &mut self,
        cell_size: f64,
        states: impl ExactSizeIterator<Item = Option<(DVec2, DVec2)>>,
    ) {
        assert!(
            cell_size > 0.0 && cell_size.is_finite(),
            "cell size {cell_size}"
        );
        let n = states.len();
        self.cell_size = cell_size;
        self.positions.clear();
        self.velocities.clear();
        // Each robot's cell is computed once; the bucket pass and the placing pass reuse it.
        self.cells.clear();
        let (mut lo, mut hi) = ((i64::MAX, i64::MAX), (i64::MIN, i64::MIN));
        let mut present = 0usize;
        for state in states {
            let Some((p, v)) = state else {
                self.positions.push(DVec2::ZERO);
                self.velocities.push(DVec2::ZERO);
                self.cells.push(ABSENT);
                continue;
            };
            present += 1;
            self.positions.push(p);
            self.velocities.push(v);
            let c = self.cell_of(p);
            self.cells.push(c);
            lo = (lo.0.min(c.0), lo.1.min(c.1));
            hi = (hi.0.max(c.0), hi.1.max(c.1));
        }
        if present == 0 {
            self.layout = Layout::Empty;
            self.entries.clear();
            return;
        }
        let (nx, ny) = (hi.0 - lo.0 + 1, hi.1 - lo.1 + 1);
        let dense_cells = (nx as u128) * (ny as u128);
        let buckets = if dense_cells <= (4 * present + 1024) as u128 {
            self.layout = Layout::Dense {
                min_x: lo.0,
                min_y: lo.1,
                nx,
                ny,
            };
            dense_cells as usize
        } else {
            let buckets = (2 * present).next_power_of_two().max(16);
            self.layout = Layout::Hashed { mask: buckets - 1 };
            buckets
        };
        self.bucket_start.clear();
        self.bucket_start.resize(buckets + 1, 0);
        self.buckets.clear();
        for i in 0..n {
            if self.cells[i] == ABSENT {
                self.buckets.push(u32::MAX);
                continue;
            }
            let b = self.bucket_of_cell(self.cells[i]);
            self.buckets.push(b as u32);
            self.bucket_start[b + 1] += 1;
        }
        for b in 0..buckets {
            self.bucket_start[b + 1] += self.bucket_start[b];
        }
        self.entries.clear();
        self.entries.resize(present, (DVec2::ZERO, 0));
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.bucket_start[..buckets]);
        for id in 0..n {
            let b = self.buckets[id];
            if b == u32::MAX {
                continue;
            }
            let b = b as usize;
            self.entries[self.cursor[b] as usize] = (self.positions[id], id as u32);
            self.cursor[b] += 1;
        }
    }

    /// Whether robot `id` is in the world (not [`Removed`](crate::Removed)) and so visited
    /// by queries.
    pub fn is_present(&self, id: u32) -> bool {
        self.cells
            .get(id as usize)
            .is_some_and(|&cell| cell != ABSENT)
    }

    /// Number of robot ids indexed, removed robots' included.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// `true` when no robot is indexed.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// Position of robot `id` when the grid was built (zero for a removed robot).
    pub fn position(&self, id: u32) -> DVec2 {
        self.positions[id as usize]
    }

    /// Velocity of robot `id` when the grid was built.
    pub fn velocity(&self, id: u32) -> DVec2 {
        self.velocities[id as usize]
    }

    /// Calls `visit(id)` once for every robot whose centre is within `radius` of `q`.
    /// The order depends only on the positions, so it is the same on every run.
    pub fn for_each_within(&self, q: DVec2, radius: f64, mut visit: impl FnMut(u32)) {
        let rings = ceil_to_i64(radius / self.cell_size).max(1);
        let (cx, cy) = self.cell_of(q);
        let r2 = radius * radius;
        match self.layout {
            Layout::Empty => {}
            Layout::Dense {
                min_x,
                min_y,
                nx,
                ny,
            } => {
                // The cells of one row are consecutive buckets: one contiguous run each.
                let x0 = (cx - rings - min_x).max(0);
                let x1 = (cx + rings - min_x).min(nx - 1);
                if x0 > x1 {
                    return;
                }
                for y in (cy - rings - min_y).max(0)..=(cy + rings - min_y).min(ny - 1) {
                    let first = (y * nx + x0) as usize;
                    let last = (y * nx + x1) as usize;
                    let range =
                        self.bucket_start[first] as usize..self.bucket_start[last + 1] as usize;
                    self.scan_entries(range, q, r2, &mut visit);
                }
            }
            Layout::Hashed { mask } => {
                // Distinct cells can hash to one bucket; visit each bucket once.
                let mut seen: Vec<usize> = Vec::new();
                for dy in -rings..=rings {
                    for dx in -rings..=rings {
                        let b = hash_cell((cx + dx, cy + dy)) & mask;
                        if seen.contains(&b) {
                            continue;
                        }
                        seen.push(b);
                        let range =
                            self.bucket_start[b] as usize..self.bucket_start[b + 1] as usize;
                        self.scan_entries(range, q, r2, &mut visit);
                    }
                }
            }
        }
    }

    /// Calls `visit(id)` for the entries of `range` within `sqrt(r2)` of `q`. Always
    /// inlined: a caller's larger `visit` (the mixed-radius sensor's) otherwise leaves it a
    /// call per row of cells, about 50 instructions per query.
    #[inline(always)]
    fn scan_entries(
        &self,
        range: std::ops::Range<usize>,
        q: DVec2,
        r2: f64,
        visit: &mut impl FnMut(u32),
    ) {
        for &(p, id) in &self.entries[range] {
            if (p - q).length_squared() <= r2 {
                visit(id);
            }
        }
    }

    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        (
            floor_to_i64(p.x / self.cell_size),
            floor_to_i64(p.y / self.cell_size),
        )
    }

    fn bucket_of_cell(&self, (x, y): (i64, i64)) -> usize {
        match self.layout {
            Layout::Dense {
                min_x, min_y, nx, ..
            } => ((y - min_y) * nx + (x - min_x)) as usize,
            Layout::Hashed { mask } => hash_cell((x, y)) & mask,
            Layout::Empty => unreachable!("no robots are stored in an empty grid"),
        }
    }
}

/// `floor(x) as i64` without the library call `f64::floor` is on baseline x86-64; the same
/// value for every `x`, including NaN (0) and values beyond the `i64` range (saturated).
fn floor_to_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub(i64::from(x < t as f64))
}

/// `ceil(x) as i64`, the same way.
fn ceil_to_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_add(i64::from(x > t as f64))
}

fn hash_cell((x, y): (i64, i64)) -> usize {
    let h = (x as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (y as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    (h ^ (h >> 29)) as usize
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
        let mut far = points.clone();
        far.push(DVec2::new(1e7, -1e7));
        for (layout, points) in [("dense", &points), ("hashed", &far)] {
            grid.rebuild(0.7, points.iter().map(|&p| (p, DVec2::ZERO)));
            for (qi, &q) in points.iter().enumerate().step_by(7) {
                for radius in [0.3, 0.7, 1.9] {
                    let mut found = Vec::new();
                    grid.for_each_within(q, radius, |id| found.push(id));
                    found.sort_unstable();
                    let expected: Vec<u32> = (0..points.len() as u32)
                        .filter(|&j| (points[j as usize] - q).length() <= radius)
                        .collect();
                    assert_eq!(found, expected, "{layout}: query {qi} radius {radius}");
                }
            }
        }
    }

    #[test]
    fn absent_robots_keep_their_ids_and_are_never_visited() {
        let mut grid = NeighborGrid::default();
        let points: Vec<DVec2> = (0..50).map(|i| DVec2::new(i as f64 * 0.1, 0.0)).collect();
        for far in [false, true] {
            let absent = |id: usize| id % 3 == 1;
            let states = points.iter().enumerate().map(|(id, &p)| {
                let p = if far && id == 0 {
                    DVec2::new(1e7, 0.0)
                } else {
                    p
                };
                (!absent(id)).then_some((p, DVec2::X))
            });
            grid.rebuild_present(0.25, states);
            assert_eq!(grid.len(), points.len());
            let mut found = Vec::new();
            grid.for_each_within(DVec2::new(2.5, 0.0), 10.0, |id| found.push(id));
            found.sort_unstable();
            let expected: Vec<u32> = (0..points.len() as u32)
                .filter(|&id| !absent(id as usize) && !(far && id == 0))
                .collect();
            assert_eq!(found, expected, "far {far}");
            assert!(grid.is_present(3) && !grid.is_present(4));
            assert_eq!(grid.position(3), points[3]);
            assert_eq!(grid.velocity(3), DVec2::X);
        }
    }
}
