//! Theorem 5.1's no-trap condition `k v > -k_R phi'(delta_s)`, Eq. (49), and the
//! largest `p` that satisfies it for a given equidistant gap `delta_s`.

use crate::geometry::bracketed_root;

use super::theory_params::TheoryParams;

/// Relative width of the bracket on `p` at which the root search stops.
const P_TOLERANCE: f64 = 1e-13;

/// The equidistant gap the paper's proof assumes: `delta_s = r` (Eqs. 48 to 50).
pub fn theorem_delta_s(params: &TheoryParams) -> f64 {
    params.radius
}

/// The smallest gap a point equidistant from two obstacles `g` apart can have:
/// `delta_s = g/2 - r` (ERRATA item 3). It is not positive when the robot cannot fit.
pub fn geometric_delta_s(params: &TheoryParams, obstacle_gap: f64) -> f64 {
    0.5 * obstacle_gap - params.radius
}

/// Whether Eq. (49) holds at `delta_s` for the parameters' own `p`.
pub fn no_trap_condition_holds(params: &TheoryParams, delta_s: f64) -> bool {
    delta_s > 0.0 && params.k * params.speed > params.repulsion(delta_s)
}

/// The largest `p` for which Eq. (49) holds at `delta_s` under the parameters' force
/// law: the root in `p` of `k v = -k_R phi'(delta_s)`.
///
/// `-k_R phi'(delta_s)` grows strictly with `p` when `0 < delta_s < dc` (both factors of
/// `(p/dc)((dc/delta_s)^e - 1)` grow with `p`), so the root is unique and the condition
/// holds exactly for `p` below it. `None` means no bound: beyond the sensing range the
/// field exerts no force. `Some(0.0)` means no `p` works: the robot cannot fit
/// (`delta_s <= 0`) or it is not asked to move (`v = 0`).
pub fn largest_admissible_p(params: &TheoryParams, delta_s: f64) -> Option<f64> {
    if delta_s >= params.sensing_range() {
        return None;
    }
    let target = params.k * params.speed;
    if delta_s <= 0.0 || target <= 0.0 {
        return Some(0.0);
    }
    let excess = |p: f64| params.with_p(p).repulsion(delta_s) - target;
    let mut hi = 1.0;
    while excess(hi) <= 0.0 {
        hi *= 2.0;
        if hi > 1e6 {
            return None;
        }
    }
    let lo = 0.0;
    Some(bracketed_root(
        excess,
        lo,
        hi,
        -target,
        excess(hi),
        P_TOLERANCE * hi,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmsim_api::{ForceLaw, PotentialField};

    fn paper(law: ForceLaw) -> TheoryParams {
        TheoryParams {
            k: 1.0,
            k_r: 0.05,
            field: PotentialField::new(0.4, 0.5, law),
            speed: 0.1,
            radius: 0.1,
        }
    }

    #[test]
    fn errata_table_of_largest_p() {
        let cases = [
            (0.1, ForceLaw::AsPrinted, 0.606),
            (0.1, ForceLaw::Gradient, 0.177),
            (0.05, ForceLaw::AsPrinted, 0.486),
            (0.05, ForceLaw::Gradient, 0.089),
        ];
        for (delta_s, law, expected) in cases {
            let p = largest_admissible_p(&paper(law), delta_s).expect("bounded");
            assert!(
                (p - expected).abs() < 5e-4,
                "{delta_s} {law:?}: {p} vs {expected}"
            );
            assert!(no_trap_condition_holds(
                &paper(law).with_p(p * 0.999),
                delta_s
            ));
            assert!(!no_trap_condition_holds(
                &paper(law).with_p(p * 1.001),
                delta_s
            ));
        }
    }

    #[test]
    fn printed_eq50_agrees_with_the_as_printed_law() {
        // Eq. (50): p ((dc/r)^p - 1) < k v dc / k_R, the as-printed law at delta_s = r.
        let params = paper(ForceLaw::AsPrinted);
        let p = largest_admissible_p(&params, theorem_delta_s(&params)).unwrap();
        let mu = p * ((0.5f64 / 0.1).powf(p) - 1.0);
        assert!((mu - 1.0 * 0.1 * 0.5 / 0.05).abs() < 1e-10, "{mu}");
    }

    #[test]
    fn degenerate_gaps() {
        let params = paper(ForceLaw::Gradient);
        assert_eq!(largest_admissible_p(&params, 0.6), None);
        assert_eq!(largest_admissible_p(&params, 0.0), Some(0.0));
        assert_eq!(
            largest_admissible_p(&params, geometric_delta_s(&params, 0.15)),
            Some(0.0)
        );
        assert!((geometric_delta_s(&params, 0.3) - 0.05).abs() < 1e-15);
    }
}
