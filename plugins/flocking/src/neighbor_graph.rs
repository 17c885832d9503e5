//! The true neighbour graph (pairs within the interaction range) and its components.

use swarmsim_api::NeighborGrid;

/// Every pair of robots whose centres are at most `range` apart, each pair once.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NeighborGraph {
    /// Number of robot ids, removed robots' included.
    pub robots: usize,
    /// Robots that left the world: ids without a vertex.
    pub absent: usize,
    /// `(i, j, distance)` with `i < j`, in the grid's deterministic order.
    pub edges: Vec<(u32, u32, f64)>,
}

impl NeighborGraph {
    /// The graph of the robots in `grid` (ids `0..grid.len()`) for interaction `range`;
    /// robots that left the world are not in it.
    pub fn build(grid: &NeighborGrid, range: f64) -> Self {
        let robots = grid.len();
        let mut edges = Vec::new();
        let mut absent = 0;
        for i in 0..robots as u32 {
            if !grid.is_present(i) {
                absent += 1;
                continue;
            }
            let q = grid.position(i);
            grid.for_each_within(q, range, |j| {
                if j > i {
                    edges.push((i, j, (grid.position(j) - q).length()));
                }
            });
        }
        Self {
            robots,
            absent,
            edges,
        }
    }

    /// Number of connected components (isolated robots count as one each).
    pub fn components(&self) -> usize {
        let mut parent: Vec<u32> = (0..self.robots as u32).collect();
        fn root(parent: &mut [u32], mut x: u32) -> u32 {
            while parent[x as usize] != x {
                // Path halving keeps the trees shallow.
                parent[x as usize] = parent[parent[x as usize] as usize];
                x = parent[x as usize];
            }
            x
        }
        let mut components = self.robots - self.absent;
        for &(i, j, _) in &self.edges {
            let (a, b) = (root(&mut parent, i), root(&mut parent, j));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
                components -= 1;
            }
        }
        components
    }
}

/// The smallest rim-to-rim gap `||q_i - q_j|| - r_i - r_j` among pairs whose centres
/// are within `search`; `None` when no pair is that close.
pub fn near_rim_gap(grid: &NeighborGrid, radii: &[f64], search: f64) -> Option<f64> {
    let mut best = f64::INFINITY;
    for i in (0..grid.len() as u32).filter(|&i| grid.is_present(i)) {
        let q = grid.position(i);
        grid.for_each_within(q, search, |j| {
            if j > i {
                best = best.min(rim_gap(grid, radii, i, j));
            }
        });
    }
    best.is_finite().then_some(best)
}

/// The smallest rim-to-rim gap over all pairs, `None` for fewer than two robots.
///
/// Pairs within `search` are found through the grid; only when no pair is that close is
/// every pair compared, so the answer is always exact.
pub fn min_rim_gap(grid: &NeighborGrid, radii: &[f64], search: f64) -> Option<f64> {
    near_rim_gap(grid, radii, search).or_else(|| {
        let n = grid.len() as u32;
        (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| grid.is_present(i) && grid.is_present(j))
            .map(|(i, j)| rim_gap(grid, radii, i, j))
            .reduce(f64::min)
    })
}

fn rim_gap(grid: &NeighborGrid, radii: &[f64], i: u32, j: u32) -> f64 {
    (grid.position(j) - grid.position(i)).length() - radii[i as usize] - radii[j as usize]
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn grid(points: &[DVec2]) -> NeighborGrid {
        let mut grid = NeighborGrid::default();
        grid.rebuild(0.5, points.iter().map(|&p| (p, DVec2::ZERO)));
        grid
    }

    #[test]
    fn components_of_two_clusters_and_a_loner() {
        let points = [
            DVec2::new(0.0, 0.0),
            DVec2::new(0.4, 0.0),
            DVec2::new(0.8, 0.0),
            DVec2::new(5.0, 0.0),
            DVec2::new(5.0, 0.45),
            DVec2::new(-9.0, 3.0),
        ];
        let g = NeighborGraph::build(&grid(&points), 0.48);
        assert_eq!(g.edges.len(), 3, "{:?}", g.edges);
        assert_eq!(g.components(), 3);
        assert_eq!(NeighborGraph::build(&grid(&points), 0.3).components(), 6);
        assert_eq!(NeighborGraph::build(&grid(&points), 100.0).components(), 1);
    }

    #[test]
    fn min_gap_is_exact_near_and_far() {
        let radii = [0.1; 3];
        let near = grid(&[DVec2::ZERO, DVec2::new(0.25, 0.0), DVec2::new(0.0, 0.3)]);
        assert!((min_rim_gap(&near, &radii, 0.48).unwrap() - 0.05).abs() < 1e-15);
        let far = grid(&[DVec2::ZERO, DVec2::new(3.0, 4.0), DVec2::new(-7.0, 0.0)]);
        assert!((min_rim_gap(&far, &radii, 0.48).unwrap() - 4.8).abs() < 1e-12);
        assert_eq!(min_rim_gap(&grid(&[DVec2::ZERO]), &radii, 0.48), None);
    }
}
