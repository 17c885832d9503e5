//! Olfati-Saber's σ-norm, `||z||_sigma = (sqrt(1 + eps ||z||^2) - 1) / eps`, and its gradient.

use glam::DVec2;

/// The σ-norm of a vector of length `distance`.
///
/// Evaluated as `||z||^2 / (sqrt(1 + eps ||z||^2) + 1)`, which is the same number without
/// the cancellation of `sqrt(1 + x) - 1` at small `x` (at the paper's scale `eps ||z||^2`
/// is about 0.02).
pub fn sigma_norm_of_distance(distance: f64, epsilon: f64) -> f64 {
    let squared = distance * distance;
    squared / ((1.0 + epsilon * squared).sqrt() + 1.0)
}

/// `||z||_sigma`: smooth everywhere, unlike `||z||`, and close to `||z||^2 / 2` when
/// `eps ||z||^2` is small.
pub fn sigma_norm(z: DVec2, epsilon: f64) -> f64 {
    sigma_norm_of_distance(z.length(), epsilon)
}

/// The gradient of the σ-norm, `z / sqrt(1 + eps ||z||^2)`: Olfati-Saber's `n_ij` when
/// `z = q_j - q_i`.
pub fn sigma_gradient(z: DVec2, epsilon: f64) -> DVec2 {
    z / (1.0 + epsilon * z.length_squared()).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_hand_computed_values() {
        // ||(3, 4)|| = 5, eps = 0.1: (sqrt(1 + 2.5) - 1) / 0.1 = 8.708286933869706.
        assert!((sigma_norm(DVec2::new(3.0, 4.0), 0.1) - 8.708_286_933_869_706).abs() < 1e-12);
        // d = 0.4: (sqrt(1.016) - 1) / 0.1 = 0.0796825...; r = 0.48: (sqrt(1.02304) - 1) / 0.1.
        assert!((sigma_norm_of_distance(0.4, 0.1) - 0.079_682_534_683_323).abs() < 1e-12);
        assert!((sigma_norm_of_distance(0.48, 0.1) - 0.114_543_983_788_888).abs() < 1e-12);
        assert_eq!(sigma_norm(DVec2::ZERO, 0.1), 0.0);
    }

    #[test]
    fn agrees_with_the_textbook_form_and_its_gradient() {
        for &(eps, s) in &[(0.1f64, 0.37f64), (0.1, 7.0), (1.0, 0.02), (0.01, 3.0)] {
            let textbook = ((1.0 + eps * s * s).sqrt() - 1.0) / eps;
            let ours = sigma_norm_of_distance(s, eps);
            assert!(
                (ours - textbook).abs() <= 1e-12 * textbook.max(1.0),
                "{eps} {s}"
            );
            let z = DVec2::new(0.6, 0.8) * s;
            let h = 1e-6;
            let fd = DVec2::new(
                (sigma_norm(z + DVec2::X * h, eps) - sigma_norm(z - DVec2::X * h, eps)) / (2.0 * h),
                (sigma_norm(z + DVec2::Y * h, eps) - sigma_norm(z - DVec2::Y * h, eps)) / (2.0 * h),
            );
            assert!((fd - sigma_gradient(z, eps)).length() < 1e-8, "{eps} {s}");
        }
    }
}
