//! Flock metrics of one state: alignment, connectivity, cohesion, spacing and agreement.

use glam::DVec2;
use serde::Serialize;
use swarmsim_api::NeighborGrid;

use crate::neighbor_graph::{NeighborGraph, min_rim_gap};

/// The metrics of one state, from true positions and velocities (not from the possibly
/// noisy sensor). "Neighbours" are pairs whose centres are within the interaction range.
#[derive(Serialize, Clone, Copy, Debug, Default, PartialEq, serde::Deserialize)]
pub struct FlockMetrics {
    /// Polarisation `||sum_i p_i|| / sum_i ||p_i||`, 1 when all move the same way; 0 when
    /// no robot moves.
    pub order: f64,
    /// Connected components of the neighbour graph.
    pub components: usize,
    /// `(N - components) / (N - 1)`: 1 for one component, 0 when all are isolated (1 for
    /// a single robot).
    pub connectivity: f64,
    /// `max_i ||q_i - q_mean||` (m).
    pub cohesion_radius: f64,
    /// Smallest rim-to-rim gap over all pairs (m); `None` for fewer than two robots.
    pub min_inter_robot_gap: Option<f64>,
    /// Mean centre distance over the edges of the neighbour graph (m); `None` without
    /// edges.
    pub mean_neighbor_distance: Option<f64>,
    /// Olfati-Saber's normalised deviation energy
    /// `sum_edges (||q_j - q_i|| - d)^2 / ((|E| + 1) d^2)`, each edge once: 0 for a
    /// perfect α-lattice.
    pub deviation_energy: f64,
    /// `1/(2N) sum_i ||p_i - p_mean||^2` (m²/s²).
    pub velocity_mismatch: f64,
    /// Mean number of neighbours per robot, `2|E| / N`: what the sensor must resolve.
    pub mean_degree: f64,
}

impl FlockMetrics {
    /// The metrics of the state held by `grid` (robot ids `0..N`, radii by id), for
    /// interaction `range` and desired `spacing`; `None` when there are no robots.
    pub fn measure(grid: &NeighborGrid, radii: &[f64], spacing: f64, range: f64) -> Option<Self> {
        // Robots that left the world are not part of the flock.
        let present: Vec<u32> = (0..grid.len() as u32)
            .filter(|&i| grid.is_present(i))
            .collect();
        let n = present.len();
        if n == 0 {
            return None;
        }
        let ids = present.iter().copied();
        let inv_n = 1.0 / n as f64;
        let q_mean = ids.clone().map(|i| grid.position(i)).sum::<DVec2>() * inv_n;
        let p_sum = ids.clone().map(|i| grid.velocity(i)).sum::<DVec2>();
        let p_mean = p_sum * inv_n;
        let speed_sum: f64 = ids.clone().map(|i| grid.velocity(i).length()).sum();
        let cohesion_radius = ids
            .clone()
            .map(|i| (grid.position(i) - q_mean).length())
            .fold(0.0, f64::max);
        let velocity_mismatch = 0.5
            * inv_n
            * ids
                .clone()
                .map(|i| (grid.velocity(i) - p_mean).length_squared())
                .sum::<f64>();
        let graph = NeighborGraph::build(grid, range);
        let components = graph.components();
        let edges = graph.edges.len();
        let distance_sum: f64 = graph.edges.iter().map(|e| e.2).sum();
        let deviation_sum: f64 = graph.edges.iter().map(|e| (e.2 - spacing).powi(2)).sum();
        Some(Self {
            order: if speed_sum > 0.0 {
                p_sum.length() / speed_sum
            } else {
                0.0
            },
            components,
            connectivity: if n > 1 {
                (n - components) as f64 / (n - 1) as f64
            } else {
                1.0
            },
            cohesion_radius,
            min_inter_robot_gap: min_rim_gap(grid, radii, range),
            mean_neighbor_distance: (edges > 0).then(|| distance_sum / edges as f64),
            deviation_energy: deviation_sum / ((edges as f64 + 1.0) * spacing * spacing),
            velocity_mismatch,
            mean_degree: 2.0 * edges as f64 * inv_n,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(states: &[(DVec2, DVec2)]) -> NeighborGrid {
        let mut grid = NeighborGrid::default();
        grid.rebuild(0.5, states.iter().copied());
        grid
    }

    #[test]
    fn a_moving_square_matches_hand_computed_values() {
        // Unit-spaced square of side 0.4 (diagonals 0.566 > r = 0.48): four edges at d.
        let v = DVec2::new(0.1, 0.0);
        let square = grid(&[
            (DVec2::new(0.0, 0.0), v),
            (DVec2::new(0.4, 0.0), v),
            (DVec2::new(0.0, 0.4), v),
            (DVec2::new(0.4, 0.4), DVec2::new(0.0, 0.1)),
        ]);
        let m = FlockMetrics::measure(&square, &[0.1; 4], 0.4, 0.48).unwrap();
        // Sum of velocities (0.3, 0.1), sum of speeds 0.4: order = sqrt(0.1) / 0.4.
        assert!((m.order - 0.1f64.sqrt() / 0.4).abs() < 1e-15);
        assert_eq!((m.components, m.connectivity), (1, 1.0));
        assert!((m.cohesion_radius - 0.2 * 2f64.sqrt()).abs() < 1e-15);
        assert!((m.min_inter_robot_gap.unwrap() - 0.2).abs() < 1e-15);
        assert!((m.mean_neighbor_distance.unwrap() - 0.4).abs() < 1e-15);
        assert!(m.deviation_energy.abs() < 1e-30);
        // p_mean = (0.075, 0.025): deviations (0.025, -0.025) x3 and (-0.075, 0.075):
        // sum of squares 3 * 0.00125 + 0.01125 = 0.015; / (2 * 4) = 0.001875.
        assert!((m.velocity_mismatch - 0.001_875).abs() < 1e-15);
        assert_eq!(m.mean_degree, 2.0);
    }

    #[test]
    fn stretched_pairs_and_isolated_robots() {
        // Pair at 0.44 (edge, deviation 0.04), a loner far away, all at rest.
        let state = grid(&[
            (DVec2::new(0.0, 0.0), DVec2::ZERO),
            (DVec2::new(0.44, 0.0), DVec2::ZERO),
            (DVec2::new(10.0, 0.0), DVec2::ZERO),
        ]);
        let m = FlockMetrics::measure(&state, &[0.1; 3], 0.4, 0.48).unwrap();
        assert_eq!(m.order, 0.0);
        assert_eq!(m.components, 2);
        assert!((m.connectivity - 0.5).abs() < 1e-15);
        // (0.04)^2 / ((1 + 1) 0.16) = 0.005.
        assert!((m.deviation_energy - 0.005).abs() < 1e-15);
        assert!((m.min_inter_robot_gap.unwrap() - 0.24).abs() < 1e-15);
        assert!(FlockMetrics::measure(&grid(&[]), &[], 0.4, 0.48).is_none());
    }
}
