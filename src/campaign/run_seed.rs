//! Each run's seed, from the campaign seed and the run's index alone.

/// SplitMix64's increment (the golden ratio in 64 bits).
const GOLDEN_GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// The seed of run `index`: output number `index` (from 0) of a SplitMix64 generator
/// seeded with `campaign_seed`, shifted right by one bit, so that it fits a TOML integer
/// (signed 64-bit).
///
/// It depends on nothing but the two numbers, so execution order, worker count and
/// sharding cannot change it, and neighbouring indices give unrelated seeds.
pub fn run_seed(campaign_seed: u64, index: u64) -> u64 {
    splitmix64_output(campaign_seed, index) >> 1
}

/// Output number `index` of SplitMix64 seeded with `seed`:
/// `mix(seed + (index + 1) * gamma)`.
fn splitmix64_output(seed: u64, index: u64) -> u64 {
    let mut z = seed.wrapping_add(index.wrapping_add(1).wrapping_mul(GOLDEN_GAMMA));
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_splitmix64_reference_sequence() {
        // The first outputs of SplitMix64 seeded with 0 (Vigna's reference code).
        assert_eq!(splitmix64_output(0, 0), 0xe220_a839_7b1d_cdaf);
        assert_eq!(splitmix64_output(0, 1), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(splitmix64_output(0, 2), 0x06c4_5d18_8009_454f);
        assert_eq!(run_seed(0, 0), 0xe220_a839_7b1d_cdaf >> 1);
    }
}
