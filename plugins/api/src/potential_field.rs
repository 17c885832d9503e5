//! The paper's virtual potential field, Eq. (1), and its two force laws.

use serde::{Deserialize, Serialize};

/// Which repulsive law the controller applies.
///
/// The paper's Eq. (3) is printed with the exponent `p` where the derivative of its own
/// potential, Eq. (1), has `p + 1` (see `ERRATA.md`, item 1). Both are offered; the true
/// gradient is the default because only it goes to infinity fast enough for the
/// collision-avoidance proofs (Corollary 4.8, Theorem 4.10) to hold.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ForceLaw {
    /// `phi'(delta) = (p/dc) (1 - (dc/delta)^(p+1))`: the derivative of Eq. (1). Default.
    #[default]
    Gradient,
    /// `(p/dc) (1 - (dc/delta)^p)`: Eq. (3) exactly as typeset.
    AsPrinted,
}

impl ForceLaw {
    /// The name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            ForceLaw::Gradient => "gradient",
            ForceLaw::AsPrinted => "as-printed",
        }
    }

    /// The exponent of `dc/delta` in the law: `p + 1` for the gradient, `p` as printed.
    pub fn exponent(self, p: f64) -> f64 {
        match self {
            ForceLaw::Gradient => p + 1.0,
            ForceLaw::AsPrinted => p,
        }
    }
}

/// The potential `phi(delta)` of Eq. (1) with sensing range `dc` and shape parameter `p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PotentialField {
    /// Shape parameter `p > 0`.
    pub p: f64,
    /// Sensing range `delta_c > 0` (m).
    pub sensing_range: f64,
    /// The law whose slope [`PotentialField::slope`] returns.
    pub law: ForceLaw,
}

impl PotentialField {
    /// Gaps below this fraction of the sensing range are evaluated at the fraction.
    ///
    /// A gap at or below zero is a collision the law cannot describe (the field is
    /// infinite there). Flooring keeps the force finite so that the contact solver, not a
    /// NaN, decides what happens next.
    pub const GAP_FLOOR_FRACTION: f64 = 1e-3;

    /// A field with the given parameters.
    pub fn new(p: f64, sensing_range: f64, law: ForceLaw) -> Self {
        Self {
            p,
            sensing_range,
            law,
        }
    }

    fn floored(&self, gap: f64) -> f64 {
        gap.max(self.sensing_range * Self::GAP_FLOOR_FRACTION)
    }

    /// Eq. (1): `phi(delta) = p delta/dc + (dc/delta)^p - (p + 1)` inside the range, else 0.
    pub fn value(&self, gap: f64) -> f64 {
        let dc = self.sensing_range;
        if gap >= dc {
            return 0.0;
        }
        let delta = self.floored(gap);
        self.p * delta / dc + (dc / delta).powf(self.p) - (self.p + 1.0)
    }

    /// The slope `d phi / d delta` under [`PotentialField::law`]; zero beyond the range.
    ///
    /// It is negative inside the range, so `-k_R * slope * e_d` pushes the robot away.
    pub fn slope(&self, gap: f64) -> f64 {
        let dc = self.sensing_range;
        if gap >= dc {
            return 0.0;
        }
        let delta = self.floored(gap);
        (self.p / dc) * (1.0 - (dc / delta).powf(self.law.exponent(self.p)))
    }

    /// `d^2 phi / d delta^2` of the applied law; zero beyond the range.
    pub fn curvature(&self, gap: f64) -> f64 {
        let dc = self.sensing_range;
        if gap >= dc {
            return 0.0;
        }
        let delta = self.floored(gap);
        let e = self.law.exponent(self.p);
        (self.p / dc) * e * (dc / delta).powf(e) / delta
    }

    /// The gap `delta_e` where the repulsion balances velocity regulation head-on:
    /// `k |v_des| = -k_R slope(delta_e)`, in closed form for either law.
    ///
    /// For the gradient law this is `dc (1 + k v dc / (p k_R))^(-1/(p+1))` (ERRATA item 2).
    pub fn equilibrium_gap(&self, k: f64, k_r: f64, speed: f64) -> f64 {
        let dc = self.sensing_range;
        let e = self.law.exponent(self.p);
        dc * (1.0 + k * speed * dc / (self.p * k_r)).powf(-1.0 / e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn finite_difference(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let h = 1e-6 * x.max(1e-3);
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    #[test]
    fn gradient_law_is_the_derivative_of_the_potential() {
        let field = PotentialField::new(0.4, 0.5, ForceLaw::Gradient);
        for &gap in &[0.01, 0.05, 0.1, 0.2043, 0.3, 0.45, 0.499] {
            let fd = finite_difference(|d| field.value(d), gap);
            let slope = field.slope(gap);
            assert!(
                (fd - slope).abs() <= 1e-6 * slope.abs().max(1.0),
                "gap {gap}: finite difference {fd} vs slope {slope}"
            );
        }
    }

    #[test]
    fn as_printed_law_is_not_the_derivative_of_the_potential() {
        let field = PotentialField::new(0.4, 0.5, ForceLaw::AsPrinted);
        let fd = finite_difference(|d| field.value(d), 0.05);
        let slope = field.slope(0.05);
        assert!(
            (fd - slope).abs() > 0.1 * fd.abs(),
            "printed law {slope} should differ from the derivative {fd}"
        );
        let expected = (0.4 / 0.5) * (1.0 - (0.5_f64 / 0.05).powf(0.4));
        assert!((slope - expected).abs() < 1e-12);
    }

    #[test]
    fn curvature_matches_finite_difference_of_slope_for_both_laws() {
        for law in [ForceLaw::Gradient, ForceLaw::AsPrinted] {
            let field = PotentialField::new(0.32, 0.5, law);
            for &gap in &[0.02, 0.1, 0.3, 0.49] {
                let fd = finite_difference(|d| field.slope(d), gap);
                let c = field.curvature(gap);
                assert!(
                    (fd - c).abs() <= 1e-5 * c.abs().max(1.0),
                    "{law:?} {gap}: {fd} vs {c}"
                );
            }
        }
    }

    #[test]
    fn field_and_slope_vanish_at_and_beyond_the_sensing_range() {
        for law in [ForceLaw::Gradient, ForceLaw::AsPrinted] {
            let field = PotentialField::new(0.4, 0.5, law);
            assert!(field.value(0.5).abs() < 1e-15);
            assert!(field.slope(0.5).abs() < 1e-15);
            assert_eq!(field.slope(0.7), 0.0);
            assert!(field.slope(0.2) < 0.0);
            assert!(field.slope(0.49999) > field.slope(0.2));
        }
    }

    #[test]
    fn equilibrium_gap_matches_errata_values() {
        let gradient = PotentialField::new(0.4, 0.5, ForceLaw::Gradient);
        let printed = PotentialField::new(0.4, 0.5, ForceLaw::AsPrinted);
        let de = gradient.equilibrium_gap(1.0, 0.05, 0.1);
        assert!((de - 0.2043).abs() < 5e-5, "{de}");
        assert!((1.0 * 0.1 + 0.05 * gradient.slope(de)).abs() < 1e-12);
        let dp = printed.equilibrium_gap(1.0, 0.05, 0.1);
        assert!((dp - 0.0218).abs() < 5e-5, "{dp}");
        assert!((1.0 * 0.1 + 0.05 * printed.slope(dp)).abs() < 1e-12);
    }

    #[test]
    fn gaps_at_or_below_zero_give_a_finite_push() {
        let field = PotentialField::new(0.4, 0.5, ForceLaw::Gradient);
        for gap in [0.0, -0.01, -1.0] {
            let s = field.slope(gap);
            assert!(s.is_finite() && s < 0.0);
            assert!(field.value(gap).is_finite());
        }
    }
}
