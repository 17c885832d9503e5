//! Reads `[x, y]` pairs strictly: serde's fixed-size arrays would silently drop a third
//! element, and a scenario key with a wrong length is a mistake worth reporting.

use serde::de::{Deserialize, Deserializer, Error};

/// Deserializes exactly two numbers.
pub fn pair<'de, D: Deserializer<'de>>(deserializer: D) -> Result<[f64; 2], D::Error> {
    let values = Vec::<f64>::deserialize(deserializer)?;
    <[f64; 2]>::try_from(values.as_slice())
        .map_err(|_| D::Error::invalid_length(values.len(), &"an array of two numbers [x, y]"))
}

/// Deserializes an optional pair; use with `#[serde(default)]`.
pub fn optional_pair<'de, D: Deserializer<'de>>(
    deserializer: D,
) -> Result<Option<[f64; 2]>, D::Error> {
    pair(deserializer).map(Some)
}
