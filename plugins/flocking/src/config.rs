//! The `[plugins.flocking]` table: keys, defaults and validation.

use serde::Deserialize;
use swarmsim_api::PluginConfigError;
use swarmsim_api::config_checks::{Expected, check_keys, length, non_negative, positive, table};

/// Olfati-Saber's ratio of interaction range to spacing, `r = 1.2 d`.
pub const RANGE_PER_SPACING: f64 = 1.2;

/// A validated `[plugins.flocking]` table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlockingConfig {
    /// Desired inter-robot spacing `d`, centre to centre (m).
    pub spacing: f64,
    /// Interaction range `r`, centre to centre (m): neighbours farther away are not sensed.
    pub range: f64,
    /// The σ-norm parameter `eps` (1/m).
    pub epsilon: f64,
    /// Action-function parameter `a` (`0 < a <= b`).
    pub a: f64,
    /// Action-function parameter `b`.
    pub b: f64,
    /// Bump-function plateau `h`, in `(0, 1)`.
    pub h: f64,
    /// Lattice (attraction/repulsion) gain `c1`.
    pub c1: f64,
    /// Velocity-consensus gain `c2` (1/s).
    pub c2: f64,
    /// `false` measures the flock (metrics only) without sensing neighbours or adding the
    /// flocking terms: the same metrics for runs of another group controller.
    pub control: bool,
    /// Noise of the range-and-bearing sensor.
    pub noise: NoiseConfig,
}

/// Standard deviations of the Gaussian noise on each neighbour measurement; zero is
/// noiseless.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NoiseConfig {
    /// On the measured range (m).
    pub range_sd: f64,
    /// On the measured bearing (rad; the file gives degrees).
    pub bearing_sd: f64,
    /// On each component of the measured relative velocity (m/s).
    pub velocity_sd: f64,
}

impl NoiseConfig {
    /// `true` when every standard deviation is zero.
    pub fn is_noiseless(&self) -> bool {
        self.range_sd == 0.0 && self.bearing_sd == 0.0 && self.velocity_sd == 0.0
    }
}

impl FlockingConfig {
    /// Default `eps` (Olfati-Saber's value).
    pub const DEFAULT_EPSILON: f64 = 0.1;
    /// Default `a` (Olfati-Saber's value).
    pub const DEFAULT_A: f64 = 5.0;
    /// Default `b` (Olfati-Saber's value).
    pub const DEFAULT_B: f64 = 5.0;
    /// Default `h` (Olfati-Saber's value for the lattice bump).
    pub const DEFAULT_H: f64 = 0.2;
    /// Default `c1`; `plugins/flocking/README.md` derives it.
    pub const DEFAULT_C1: f64 = 20.0;
    /// Default `c2`; `plugins/flocking/README.md` derives it.
    pub const DEFAULT_C2: f64 = 4.0;

    /// Reads and checks a `[plugins.flocking]` table. Errors name the offending key
    /// (relative to the table, e.g. `noise.range_sd`) and value.
    pub fn from_toml(value: toml::Value) -> Result<Self, PluginConfigError> {
        let top = table("", &value)?;
        check_keys("", top, TOP_KEYS)?;
        if let Some(noise) = top.get("noise") {
            check_keys("noise.", table("noise", noise)?, NOISE_KEYS)?;
        }
        let raw: RawConfig = value
            .try_into()
            .map_err(|e: toml::de::Error| PluginConfigError::new("", e.message().to_string()))?;
        raw.validate()
    }
}

const TOP_KEYS: &[(&str, Expected)] = &[
    ("spacing", Expected::Number),
    ("range", Expected::Number),
    ("epsilon", Expected::Number),
    ("a", Expected::Number),
    ("b", Expected::Number),
    ("h", Expected::Number),
    ("c1", Expected::Number),
    ("c2", Expected::Number),
    ("control", Expected::Bool),
    ("noise", Expected::Table),
];

const NOISE_KEYS: &[(&str, Expected)] = &[
    ("range_sd", Expected::Number),
    ("bearing_sd_deg", Expected::Number),
    ("velocity_sd", Expected::Number),
];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    spacing: Option<f64>,
    range: Option<f64>,
    #[serde(default = "default_epsilon")]
    epsilon: f64,
    #[serde(default = "default_a")]
    a: f64,
    #[serde(default = "default_b")]
    b: f64,
    #[serde(default = "default_h")]
    h: f64,
    #[serde(default = "default_c1")]
    c1: f64,
    #[serde(default = "default_c2")]
    c2: f64,
    #[serde(default = "default_control")]
    control: bool,
    #[serde(default)]
    noise: RawNoise,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawNoise {
    #[serde(default)]
    range_sd: f64,
    #[serde(default)]
    bearing_sd_deg: f64,
    #[serde(default)]
    velocity_sd: f64,
}

fn default_epsilon() -> f64 {
    FlockingConfig::DEFAULT_EPSILON
}
fn default_a() -> f64 {
    FlockingConfig::DEFAULT_A
}
fn default_b() -> f64 {
    FlockingConfig::DEFAULT_B
}
fn default_h() -> f64 {
    FlockingConfig::DEFAULT_H
}
fn default_c1() -> f64 {
    FlockingConfig::DEFAULT_C1
}
fn default_c2() -> f64 {
    FlockingConfig::DEFAULT_C2
}
fn default_control() -> bool {
    true
}

impl RawConfig {
    fn validate(self) -> Result<FlockingConfig, PluginConfigError> {
        let spacing = self.spacing.ok_or_else(|| {
            PluginConfigError::new(
                "spacing",
                "missing: the desired inter-robot spacing d (m, centre to centre) is required",
            )
        })?;
        let spacing = length("spacing", spacing)?;
        let range = length("range", self.range.unwrap_or(RANGE_PER_SPACING * spacing))?;
        if range <= spacing {
            return Err(PluginConfigError::new(
                "range",
                format!(
                    "{range} is not allowed: must be greater than `spacing` ({spacing}), or \
                     neighbours at the desired spacing would not be sensed (default {RANGE_PER_SPACING} x spacing)"
                ),
            ));
        }
        let epsilon = positive("epsilon", self.epsilon)?;
        let a = positive("a", self.a)?;
        let b = positive("b", self.b)?;
        if a > b {
            return Err(PluginConfigError::new(
                "a",
                format!(
                    "{a} is not allowed: must be at most `b` ({b}), or the action function is \
                     not zero at the desired spacing"
                ),
            ));
        }
        let h = self.h;
        if !(h.is_finite() && h > 0.0 && h < 1.0) {
            return Err(PluginConfigError::new(
                "h",
                format!("{h} is not allowed: must be strictly between 0 and 1"),
            ));
        }
        let c1 = non_negative("c1", self.c1)?;
        let c2 = non_negative("c2", self.c2)?;
        let noise = NoiseConfig {
            range_sd: non_negative("noise.range_sd", self.noise.range_sd)?,
            bearing_sd: non_negative("noise.bearing_sd_deg", self.noise.bearing_sd_deg)?
                .to_radians(),
            velocity_sd: non_negative("noise.velocity_sd", self.noise.velocity_sd)?,
        };
        Ok(FlockingConfig {
            spacing,
            range,
            epsilon,
            a,
            b,
            h,
            c1,
            c2,
            control: self.control,
            noise,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<FlockingConfig, PluginConfigError> {
        FlockingConfig::from_toml(toml::from_str::<toml::Value>(text).expect("valid TOML"))
    }

    #[test]
    fn defaults_follow_olfati_saber_ratios() {
        let c = parse("spacing = 0.4").unwrap();
        assert_eq!(c.range, 1.2 * 0.4);
        assert_eq!((c.epsilon, c.a, c.b, c.h), (0.1, 5.0, 5.0, 0.2));
        assert!(c.control && c.noise.is_noiseless());
    }

    #[test]
    fn integers_are_accepted_as_numbers() {
        let c = parse("spacing = 1\nrange = 2\nnoise = { bearing_sd_deg = 180 }").unwrap();
        assert_eq!((c.spacing, c.range), (1.0, 2.0));
        assert!((c.noise.bearing_sd - std::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn errors_name_the_key_and_the_value() {
        let cases = [
            ("spacing = 0.4\nspeed = 1", "speed", "unknown key"),
            (
                "spacing = 0.4\nnoise = { range = 0.1 }",
                "noise.range",
                "unknown key",
            ),
            (
                "spacing = 0.4\nc1 = \"big\"",
                "c1",
                "must be a number, got \"big\"",
            ),
            (
                "spacing = 0.4\ncontrol = 1",
                "control",
                "must be true or false",
            ),
            ("spacing = 0.4\nnoise = 3", "noise", "must be a table"),
            ("range = 1.0", "spacing", "missing"),
            ("spacing = -0.4", "spacing", "-0.4 is not allowed"),
            (
                "spacing = 0.4\nrange = 0.3",
                "range",
                "0.3 is not allowed: must be greater than `spacing` (0.4)",
            ),
            ("spacing = 0.4\na = 6", "a", "must be at most `b` (5)"),
            ("spacing = 0.4\nh = 1.0", "h", "strictly between 0 and 1"),
            ("spacing = 0.4\nc2 = -1", "c2", "-1 is not allowed"),
            (
                "spacing = 0.4\nnoise = { velocity_sd = -0.1 }",
                "noise.velocity_sd",
                "-0.1",
            ),
        ];
        for (text, key, message) in cases {
            let e = parse(text).expect_err(text);
            assert_eq!(e.key, key, "{text}: {e}");
            assert!(e.message.contains(message), "{text}: {e}");
        }
    }
}
