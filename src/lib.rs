//! swarmsim: potential-field navigation of disk robots, on rapier physics in a bevy_ecs
//! world, run from scenario files.

pub mod geometry;
pub mod cli;
pub mod control;
pub mod physics;
pub mod plot;
pub mod plugin_registry;
pub mod record;
pub mod replay;
pub mod scenario;
pub mod sensing;
pub mod sim;
pub mod theory;

/// A random stream named `stream`, seeded from the scenario `seed`.
///
/// Each consumer draws from its own named stream, so adding randomness in one place never
/// shifts the numbers another place sees.
pub fn seeded_rng(seed: u64, stream: &str) -> rand_chacha::ChaCha8Rng {
    use rand::SeedableRng;
    // FNV-1a of the stream name, mixed with the seed.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in stream.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    rand_chacha::ChaCha8Rng::seed_from_u64(seed ^ h.rotate_left(17))
}
