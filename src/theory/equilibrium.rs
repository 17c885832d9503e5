//! The saddle equilibrium of Eq. (4): the gap `delta_e` where repulsion balances
//! velocity regulation head-on, corrected and as printed in Eq. (5).

use super::theory_params::TheoryParams;

/// The equilibrium gap, from the corrected balance and from Eq. (5) as typeset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumGap {
    /// `delta_e` solving `k |v_des| = -k_R phi'(delta_e)` under the scenario's law (m).
    pub delta_e: f64,
    /// Eq. (5) exactly as printed, `dc (1 + k v / (p k_R))^(-1/(p+1))` (m).
    ///
    /// It drops `dc` from the ratio, so it agrees with the gradient law only when
    /// `dc = 1` (ERRATA item 2), and it ignores the force law altogether.
    pub delta_e_as_printed_eq5: f64,
}

impl EquilibriumGap {
    /// Both values for `params`.
    pub fn of(params: &TheoryParams) -> Self {
        let dc = params.sensing_range();
        let p = params.p();
        let ratio = params.k * params.speed / (p * params.k_r);
        Self {
            delta_e: params
                .field
                .equilibrium_gap(params.k, params.k_r, params.speed),
            delta_e_as_printed_eq5: dc * (1.0 + ratio).powf(-1.0 / (p + 1.0)),
        }
    }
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
    fn paper_gains_give_the_errata_values() {
        let g = EquilibriumGap::of(&paper(ForceLaw::Gradient));
        assert!((g.delta_e - 0.2043).abs() < 5e-5, "{g:?}");
        assert!((g.delta_e_as_printed_eq5 - 0.1390).abs() < 5e-5, "{g:?}");
        let a = EquilibriumGap::of(&paper(ForceLaw::AsPrinted));
        assert!((a.delta_e - 0.0218).abs() < 5e-5, "{a:?}");
        assert_eq!(a.delta_e_as_printed_eq5, g.delta_e_as_printed_eq5);
    }

    #[test]
    fn the_printed_formula_is_right_when_dc_is_one() {
        let mut params = paper(ForceLaw::Gradient);
        params.field.sensing_range = 1.0;
        let g = EquilibriumGap::of(&params);
        assert!(
            (g.delta_e - g.delta_e_as_printed_eq5).abs() < 1e-14,
            "{g:?}"
        );
    }

    #[test]
    fn delta_e_balances_the_forces() {
        for law in [ForceLaw::Gradient, ForceLaw::AsPrinted] {
            let params = paper(law);
            let g = EquilibriumGap::of(&params);
            assert!((params.repulsion(g.delta_e) - params.k * params.speed).abs() < 1e-12);
        }
    }
}
