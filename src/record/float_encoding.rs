//! Which Parquet encoding a float column gets, chosen by measurement on the file's first
//! batch: its values laid out plain (eight bytes a value, in row order) or byte-stream
//! split (the first bytes of every value, then the second bytes, ...), whichever Snappy,
//! the file's codec, compresses smaller.
//!
//! Neither layout wins everywhere. Byte-stream split suits values that change smoothly
//! from row to row (one robot's state over time: exponents and leading mantissa bytes
//! repeat). A swarm recorded frame by frame is different: robots that sense nothing
//! converge to the same velocity and force to the last bit, so consecutive rows repeat
//! whole values, which Snappy copies as long matches only when they stay eight bytes
//! whole. On the 10k-robot Poisson field, plain velocity and force columns made the file
//! 22% smaller and cost 40% less writer time than split ones; on a one-robot paper figure
//! the split layout is 13% smaller.

use parquet::basic::Encoding;

/// The encoding whose Snappy output of `values` is smaller: `PLAIN` or
/// `BYTE_STREAM_SPLIT` (also for no values, and on a tie).
pub(super) fn smaller_float_encoding(values: &[f64]) -> Encoding {
    let plain: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    let mut split = vec![0u8; plain.len()];
    for (row, bytes) in plain.chunks_exact(8).enumerate() {
        for (stream, &byte) in bytes.iter().enumerate() {
            split[stream * values.len() + row] = byte;
        }
    }
    let mut snappy = snap::raw::Encoder::new();
    let mut compressed_len =
        |bytes: &[u8]| snappy.compress_vec(bytes).map_or(usize::MAX, |c| c.len());
    if compressed_len(&plain) < compressed_len(&split) {
        Encoding::PLAIN
    } else {
        Encoding::BYTE_STREAM_SPLIT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_that_repeat_whole_stay_plain() {
        // Most robots of a frame share one velocity; a few differ in every bit.
        let values: Vec<f64> = (0..4096)
            .map(|i| {
                if i % 5 == 0 {
                    0.1 + 1e-3 * f64::from(i).sin()
                } else {
                    0.098_204_94
                }
            })
            .collect();
        assert_eq!(smaller_float_encoding(&values), Encoding::PLAIN);
    }

    #[test]
    fn values_that_change_smoothly_are_split() {
        let values: Vec<f64> = (0..4096).map(|i| 3.0 + 1e-3 * f64::from(i)).collect();
        assert_eq!(smaller_float_encoding(&values), Encoding::BYTE_STREAM_SPLIT);
    }

    #[test]
    fn no_values_are_split() {
        assert_eq!(smaller_float_encoding(&[]), Encoding::BYTE_STREAM_SPLIT);
    }
}
