//! Olfati-Saber's action function `phi_alpha`: the pairwise attraction/repulsion of the
//! lattice, as a function of σ-distance.

use crate::bump::bump;

/// `sigma1(z) = z / sqrt(1 + z^2)`: a smooth sign, bounded by 1 in magnitude.
pub fn sigma1(z: f64) -> f64 {
    z / (1.0 + z * z).sqrt()
}

/// `phi_alpha(z) = rho_h(z / r_alpha) phi(z - d_alpha)` with
/// `phi(z) = ((a + b) sigma1(z + c) + (a - b)) / 2` and `c = |a - b| / sqrt(4ab)`.
///
/// Every argument is a σ-distance: `r_alpha` and `d_alpha` are the σ-norms of the
/// range and the spacing, never the raw lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActionFunction {
    /// `a`, with `0 < a <= b`: `phi` tends to `a` (the strongest attraction) far out.
    pub a: f64,
    /// `b`: `phi` tends to `-b` (the strongest repulsion) as the σ-distance shrinks.
    pub b: f64,
    /// `c = |a - b| / sqrt(4ab)`, which puts the zero of `phi` at 0.
    pub c: f64,
    /// Bump plateau `h`.
    pub h: f64,
    /// `d_alpha = ||d||_sigma`: the σ-distance where `phi_alpha` is zero.
    pub d_alpha: f64,
    /// `r_alpha = ||r||_sigma`: the σ-distance beyond which `phi_alpha` is zero.
    pub r_alpha: f64,
}

impl ActionFunction {
    /// The action function for σ-spacing `d_alpha` and σ-range `r_alpha`.
    pub fn new(a: f64, b: f64, h: f64, d_alpha: f64, r_alpha: f64) -> Self {
        Self {
            a,
            b,
            c: (a - b).abs() / (4.0 * a * b).sqrt(),
            h,
            d_alpha,
            r_alpha,
        }
    }

    /// The uneven sigmoid `phi(z)`, zero at `z = 0` (when `a <= b`).
    pub fn phi(&self, z: f64) -> f64 {
        0.5 * ((self.a + self.b) * sigma1(z + self.c) + (self.a - self.b))
    }

    /// `rho_h(z / r_alpha)`: the adjacency weight `a_ij` of a neighbour at σ-distance `z`.
    pub fn adjacency(&self, z: f64) -> f64 {
        bump(z / self.r_alpha, self.h)
    }

    /// `phi_alpha(z)`: negative (repulsion) below `d_alpha`, positive (attraction)
    /// between `d_alpha` and `r_alpha`, zero beyond.
    pub fn phi_alpha(&self, z: f64) -> f64 {
        self.adjacency(z) * self.phi(z - self.d_alpha)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sigma_norm::sigma_norm_of_distance;

    #[test]
    fn sigmoids_match_hand_computed_values() {
        assert_eq!(sigma1(0.0), 0.0);
        // 1 / sqrt(2), and 3 / sqrt(10).
        assert!((sigma1(1.0) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert!((sigma1(-3.0) + 0.948_683_298_050_513_8).abs() < 1e-15);
        // a = b = 5: c = 0 and phi(z) = 5 sigma1(z).
        let even = ActionFunction::new(5.0, 5.0, 0.2, 1.0, 2.0);
        assert_eq!(even.c, 0.0);
        assert!((even.phi(1.0) - 5.0 * std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-14);
        // a = 1, b = 3: c = 2 / sqrt(12) = 1/sqrt(3); phi(0) = (4 (1/2) - 2) / 2 = 0,
        // and phi tends to -b (repulsion) and +a (attraction) at the two ends.
        let uneven = ActionFunction::new(1.0, 3.0, 0.2, 1.0, 2.0);
        assert!((uneven.c - 1.0 / 3f64.sqrt()).abs() < 1e-15);
        assert!(uneven.phi(0.0).abs() < 1e-15);
        assert!((uneven.phi(-1e9) + 3.0).abs() < 1e-6 && (uneven.phi(1e9) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn phi_alpha_at_the_paper_scale_matches_hand_computed_values() {
        // d = 0.4 m, r = 0.48 m, eps = 0.1, a = b = 5, h = 0.2.
        let d_alpha = sigma_norm_of_distance(0.4, 0.1);
        let r_alpha = sigma_norm_of_distance(0.48, 0.1);
        let f = ActionFunction::new(5.0, 5.0, 0.2, d_alpha, r_alpha);
        // Zero exactly at the spacing, and beyond the range.
        assert!(f.phi_alpha(d_alpha).abs() < 1e-15);
        assert_eq!(f.phi_alpha(r_alpha * 1.0001), 0.0);
        // At zero distance the bump is 1: 5 sigma1(-d_alpha) = -0.397153...
        assert!(
            (f.phi_alpha(0.0) + 0.397_153_842_725_799).abs() < 1e-12,
            "{}",
            f.phi_alpha(0.0)
        );
        // Halfway between d_alpha and r_alpha: z = 0.0971132..., z / r_alpha = 0.847825...,
        // bump = (1 + cos(pi 0.647825 / 0.8)) / 2 = 0.0866529..., times 5 sigma1(0.0174307...).
        let z = 0.5 * (d_alpha + r_alpha);
        assert!(
            (f.phi_alpha(z) - 0.007_550_966_208_243).abs() < 1e-12,
            "{}",
            f.phi_alpha(z)
        );
        assert!(f.phi_alpha(0.5 * d_alpha) < 0.0 && f.phi_alpha(z) > 0.0);
    }
}
