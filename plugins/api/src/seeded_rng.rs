//! Named random streams seeded from the scenario seed.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random stream `stream`, seeded from the scenario `seed`.
///
/// Each consumer draws from its own named stream, so adding randomness in one place never
/// shifts the numbers another place sees. The name is hashed (FNV-1a) and mixed with the
/// seed; `ChaCha8Rng::set_stream` on the result gives independent sub-streams (for
/// example one per robot, so draws do not depend on visiting order or thread).
pub fn seeded_rng(seed: u64, stream: &str) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(stream_key(seed, stream))
}

/// The key of stream `stream` of scenario `seed`: the name hashed (FNV-1a) and mixed
/// with the seed. Both [`seeded_rng`] and [`CounterStream`](crate::CounterStream) start
/// from it.
pub(crate) fn stream_key(seed: u64, stream: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in stream.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    seed ^ h.rotate_left(17)
}

/// Robot `robot`'s sub-stream of the named stream `stream`: what a robot's own sensor
/// noise draws from, so the values a robot gets do not depend on the order (or the
/// thread) in which robots are processed.
pub fn robot_rng(seed: u64, stream: &str, robot: u32) -> ChaCha8Rng {
    let mut rng = seeded_rng(seed, stream);
    rng.set_stream(u64::from(robot));
    rng
}
