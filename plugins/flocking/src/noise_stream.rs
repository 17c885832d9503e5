//! Named random streams for sensor noise, seeded from the scenario seed.

use rand_chacha::ChaCha8Rng;

/// The random stream `name`, sub-stream `index` (one per robot), for scenario `seed`.
///
/// Each robot draws from its own ChaCha sub-stream of the named stream, so the values a
/// robot gets do not depend on the order (or the thread) in which robots are processed.
pub fn noise_stream(seed: u64, name: &str, index: u32) -> ChaCha8Rng {
    swarmsim_api::robot_rng(seed, name, index)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::Rng;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let draw = |seed, name, index| noise_stream(seed, name, index).random::<u64>();
        assert_eq!(draw(7, "a", 3), draw(7, "a", 3));
        assert_ne!(draw(7, "a", 3), draw(7, "a", 4));
        assert_ne!(draw(7, "a", 3), draw(7, "b", 3));
        assert_ne!(draw(7, "a", 3), draw(8, "a", 3));
    }
}
