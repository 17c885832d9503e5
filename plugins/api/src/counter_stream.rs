//! Stateless random draws: each value a pure function of the scenario seed, a stream
//! name, a robot, a step and a draw index.

use crate::seeded_rng::stream_key;

/// A named stream of stateless draws (a counter-based generator).
///
/// `uniform(robot, step, index)` hashes its four inputs with the stream's key through
/// SplitMix64's finaliser; nothing is carried from one draw to the next. So a draw does
/// not depend on how many draws came before it, on the order robots are visited in, or
/// on the thread count, and a run resumed at step `n` draws what an uninterrupted run
/// would: there is no generator state to checkpoint. Sequential consumers (placing
/// robots, generating obstacle fields) use [`seeded_rng`](crate::seeded_rng) instead;
/// both derive their keys from the stream name the same way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CounterStream {
    key: u64,
}

/// SplitMix64's output function: a bijection of `u64` whose output bits each depend on
/// every input bit (Steele, Lea and Flood 2014).
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The golden-ratio increment of SplitMix64, added between chained words so that equal
/// words in different positions hash differently.
const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

impl CounterStream {
    /// The stream `name` of scenario `seed`.
    pub fn new(seed: u64, name: &str) -> Self {
        Self {
            key: mix(stream_key(seed, name)),
        }
    }

    /// 64 random bits for draw `index` of `robot` at `step`.
    pub fn bits(&self, robot: u32, step: u64, index: u64) -> u64 {
        let h = mix(self.key ^ u64::from(robot).wrapping_add(GAMMA));
        let h = mix(h ^ step.wrapping_add(GAMMA.wrapping_mul(2)));
        mix(h ^ index.wrapping_add(GAMMA.wrapping_mul(3)))
    }

    /// A uniform draw in `[0, 1)` (53 random bits).
    pub fn uniform(&self, robot: u32, step: u64, index: u64) -> f64 {
        unit_interval(self.bits(robot, step, index))
    }

    /// A standard normal draw (mean 0, standard deviation 1): the inverse normal
    /// distribution function at the uniform of the same draw.
    ///
    /// One uniform per normal, no rejection and no state, so a draw stays a pure
    /// function of its inputs; see [`inverse_normal_cdf`] for the accuracy.
    pub fn normal(&self, robot: u32, step: u64, index: u64) -> f64 {
        // The midpoint of one of 2^53 equal cells: in (0, 1), never 0 or 1.
        let u = ((self.bits(robot, step, index) >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
        inverse_normal_cdf(u)
    }
}

/// The standard normal quantile `Phi^-1(u)` for `u` in `(0, 1)`, by P. J. Acklam's
/// rational approximations (relative error below 1.15e-9 over the whole range).
///
/// The central region (`0.02425 <= u <= 0.97575`, 95% of draws) costs one rational
/// function; the tails add a logarithm and a square root. That is several times cheaper
/// than Box-Muller's logarithm, square root and cosine per draw, and the error is far
/// below anything a sample of noise could show.
pub fn inverse_normal_cdf(u: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    const LOW: f64 = 0.02425;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if u < LOW {
        tail((-2.0 * u.ln()).sqrt())
    } else if u > 1.0 - LOW {
        -tail((-2.0 * (1.0 - u).ln()).sqrt())
    } else {
        let q = u - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

/// The top 53 bits of `bits` as a float in `[0, 1)`.
fn unit_interval(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_pure_functions_of_their_inputs() {
        let s = CounterStream::new(7, "a");
        assert_eq!(s.bits(1, 2, 3), CounterStream::new(7, "a").bits(1, 2, 3));
        let others = [
            CounterStream::new(8, "a").bits(1, 2, 3),
            CounterStream::new(7, "b").bits(1, 2, 3),
            s.bits(2, 2, 3),
            s.bits(1, 3, 3),
            s.bits(1, 2, 4),
            // The same words in other positions.
            s.bits(3, 2, 1),
            s.bits(2, 1, 3),
        ];
        for other in others {
            assert_ne!(s.bits(1, 2, 3), other);
        }
    }

    #[test]
    fn the_inverse_normal_cdf_matches_known_quantiles() {
        for (u, z) in [
            (0.5, 0.0),
            (0.975, 1.959_963_984_540_054),
            (0.841_344_746_068_542_9, 1.0),
            (0.001, -3.090_232_306_167_813_5),
            (1e-10, -6.361_340_902_404_056),
        ] {
            let got = inverse_normal_cdf(u);
            assert!(
                (got - z).abs() <= 1.2e-9 * z.abs().max(1.0),
                "{u}: {got} vs {z}"
            );
            // The mirrored probability: 1 - u rounds to the nearest f64, so its tail is
            // 1 - (1 - u), not u (for u = 1e-10 they differ by 8.3e-8 of u); the quantile
            // of that tail is the one the upper quantile must mirror.
            let upper = 1.0 - u;
            let z_tail = inverse_normal_cdf(1.0 - upper);
            assert!(
                (inverse_normal_cdf(upper) + z_tail).abs() <= 1.2e-9 * z.abs().max(1.0),
                "{u}: {} vs {}",
                inverse_normal_cdf(upper),
                -z_tail
            );
        }
    }

    #[test]
    fn uniform_draws_stay_in_the_unit_interval() {
        let s = CounterStream::new(1, "u");
        assert_eq!(unit_interval(u64::MAX), 1.0 - f64::EPSILON / 2.0);
        assert_eq!(unit_interval(0), 0.0);
        for i in 0..1000 {
            let u = s.uniform(0, 0, i);
            assert!((0.0..1.0).contains(&u));
            assert!(s.normal(0, 0, i).is_finite());
        }
    }
}
