//! Named random streams for sensor noise, seeded from the scenario seed.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random stream `name`, sub-stream `index` (one per robot), for scenario `seed`.
///
/// The name is hashed (FNV-1a) and mixed with the seed the way the core mixes its own
/// streams, so this plugin's draws never shift the numbers any other consumer sees. Each
/// robot draws from its own ChaCha sub-stream, so the values a robot gets do not depend
/// on the order (or the thread) in which robots are processed.
pub fn noise_stream(seed: u64, name: &str, index: u64) -> ChaCha8Rng {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in name.bytes() {
        hash ^= byte as u64;
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ hash.rotate_left(17));
    rng.set_stream(index);
    rng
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
