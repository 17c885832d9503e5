//! The flocking terms of Olfati-Saber's Algorithm 3 as a pure function of a robot's
//! neighbour measurements: lattice attraction/repulsion plus velocity consensus.

use glam::DVec2;

use crate::action::ActionFunction;
use crate::config::FlockingConfig;
use crate::range_bearing_sensor::SensedNeighbor;
use crate::sigma_norm::{sigma_gradient, sigma_norm, sigma_norm_of_distance};

/// `u_alpha = c1 sum_j phi_alpha(||q_j - q_i||_sigma) n_ij + c2 sum_j a_ij (p_j - p_i)`.
///
/// Velocity regulation toward `v_des` and the obstacle term (which take the place of
/// Olfati-Saber's γ- and β-agents) are the core's, added to the same accumulator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlockingLaw {
    /// σ-norm parameter `eps`.
    pub epsilon: f64,
    /// The action function, in σ-distances.
    pub action: ActionFunction,
    /// Lattice gain `c1`.
    pub c1: f64,
    /// Consensus gain `c2`.
    pub c2: f64,
}

impl FlockingLaw {
    /// The law for a validated configuration: spacing and range are converted to
    /// σ-distances here, once.
    pub fn new(config: &FlockingConfig) -> Self {
        let d_alpha = sigma_norm_of_distance(config.spacing, config.epsilon);
        let r_alpha = sigma_norm_of_distance(config.range, config.epsilon);
        Self {
            epsilon: config.epsilon,
            action: ActionFunction::new(config.a, config.b, config.h, d_alpha, r_alpha),
            c1: config.c1,
            c2: config.c2,
        }
    }

    /// The lattice term of one neighbour at `offset = q_j - q_i`.
    pub fn lattice(&self, offset: DVec2) -> DVec2 {
        let z = sigma_norm(offset, self.epsilon);
        self.c1 * self.action.phi_alpha(z) * sigma_gradient(offset, self.epsilon)
    }

    /// The consensus term of one neighbour at `offset` moving at `relative_velocity`.
    pub fn consensus(&self, offset: DVec2, relative_velocity: DVec2) -> DVec2 {
        let z = sigma_norm(offset, self.epsilon);
        self.c2 * self.action.adjacency(z) * relative_velocity
    }

    /// The commanded acceleration from every sensed neighbour.
    pub fn acceleration(&self, neighbors: &[SensedNeighbor]) -> DVec2 {
        neighbors.iter().fold(DVec2::ZERO, |u, n| {
            let z = sigma_norm(n.offset, self.epsilon);
            u + self.c1 * self.action.phi_alpha(z) * sigma_gradient(n.offset, self.epsilon)
                + self.c2 * self.action.adjacency(z) * n.relative_velocity
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> FlockingLaw {
        let config =
            FlockingConfig::from_toml(toml::from_str("spacing = 0.4\nc1 = 2.0\nc2 = 3.0").unwrap())
                .unwrap();
        FlockingLaw::new(&config)
    }

    fn neighbor(offset: DVec2, relative_velocity: DVec2) -> SensedNeighbor {
        SensedNeighbor {
            id: 1,
            offset,
            relative_velocity,
        }
    }

    #[test]
    fn a_neighbour_at_the_spacing_exerts_no_lattice_force() {
        let l = law();
        assert!(l.lattice(DVec2::new(0.0, 0.4)).length() < 1e-15);
        assert!(
            l.lattice(DVec2::new(0.3, 0.0)).x < 0.0,
            "closer than d: pushed away"
        );
        assert!(
            l.lattice(DVec2::new(0.45, 0.0)).x > 0.0,
            "between d and r: pulled in"
        );
        assert_eq!(
            l.lattice(DVec2::new(0.49, 0.0)),
            DVec2::ZERO,
            "beyond r: nothing"
        );
    }

    #[test]
    fn terms_match_hand_computed_values() {
        let l = law();
        // A neighbour 0.3 m away along x: ||z||_sigma = 0.09 / (sqrt(1.009) + 1) = 0.044899,
        // z / r_alpha = 0.39198 is in the cosine part of the bump (h = 0.2):
        // bump = (1 + cos(pi 0.19198 / 0.8)) / 2 = 0.86451; phi = 5 sigma1(z - d_alpha);
        // n_ij = 0.3 / sqrt(1.009).
        let z = 0.09 / (1.009f64.sqrt() + 1.0);
        let r_alpha = 0.114_543_983_788_888_41;
        let bump = 0.5 * (1.0 + (std::f64::consts::PI * (z / r_alpha - 0.2) / 0.8).cos());
        let s = z - 0.079_682_534_683_322_98;
        let phi = 5.0 * s / (1.0 + s * s).sqrt();
        let expected_lattice = 2.0 * bump * phi * 0.3 / 1.009f64.sqrt();
        let u = l.acceleration(&[neighbor(DVec2::new(0.3, 0.0), DVec2::new(0.0, 0.1))]);
        assert!(
            (u.x - expected_lattice).abs() < 1e-14,
            "{} vs {expected_lattice}",
            u.x
        );
        assert!((u.x + 0.089_753_918_772_97).abs() < 1e-12, "{}", u.x);
        assert!((u.y - 3.0 * bump * 0.1).abs() < 1e-14, "{}", u.y);
    }

    #[test]
    fn symmetric_neighbours_cancel_and_terms_add_up() {
        let l = law();
        let a = neighbor(DVec2::new(0.3, 0.1), DVec2::new(0.02, -0.01));
        let b = neighbor(-a.offset, -a.relative_velocity);
        assert!(l.acceleration(&[a, b]).length() < 1e-15);
        let sum = l.lattice(a.offset) + l.consensus(a.offset, a.relative_velocity);
        assert!((l.acceleration(&[a]) - sum).length() < 1e-15);
        assert_eq!(l.acceleration(&[]), DVec2::ZERO);
    }
}
