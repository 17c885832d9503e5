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

    /// A standard normal draw (mean 0, standard deviation 1), by Box-Muller from the
    /// uniforms of draws `2 index` and `2 index + 1`.
    pub fn normal(&self, robot: u32, step: u64, index: u64) -> f64 {
        let index = index.wrapping_mul(2);
        // `1 - u` lies in (0, 1], so the logarithm is finite.
        let u1 = 1.0 - self.uniform(robot, step, index);
        let u2 = self.uniform(robot, step, index.wrapping_add(1));
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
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
