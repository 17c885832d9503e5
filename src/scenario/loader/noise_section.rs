//! `[robot.noise]` and each spawn group's `noise` table.

use crate::model::{NoiseParams, SensorModel};
use crate::scenario::numeric_limits::{
    MAX_FORCE, MAX_LATENCY_STEPS, MAX_LENGTH, MAX_RELATIVE_SIGMA, MAX_SPEED, readable_number,
};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::NoiseSection;

use super::checker::Checker;

impl Checker<'_> {
    /// A `[robot.noise]` table (`prefix` = `robot.noise`) or a spawn group's (`prefix` =
    /// `spawn[i].noise`): every key checked, absent keys taken from `base`.
    pub(super) fn noise_section(
        &self,
        prefix: &str,
        section: &NoiseSection,
        base: &NoiseParams,
        sensor: SensorModel,
    ) -> Result<NoiseParams, ScenarioError> {
        let key = |name: &str| format!("{prefix}.{name}");
        // Each standard deviation is bounded like the values of its unit, so the noise
        // cannot carry a robot past the coordinate bound or make a percept infinite.
        let sigma = |name: &str, value: Option<f64>, inherited: f64| {
            let (limit, unit) = match name {
                "range_sigma" | "range_bias_sigma" => (MAX_LENGTH, " m"),
                "velocity_sigma" | "velocity_bias_sigma" => (MAX_SPEED, " m/s"),
                "velocity_bias_walk" => (MAX_SPEED, " m/s per square root of s"),
                "force_bias_sigma" => (MAX_FORCE, " N"),
                "bearing_sigma_deg" => (180.0, " degrees"),
                _ => (MAX_RELATIVE_SIGMA, ""),
            };
            match value {
                None => Ok(inherited),
                Some(v) if v.is_finite() && (0.0..=limit).contains(&v) => Ok(v),
                Some(v) => Err(self.error(
                    &key(name),
                    v,
                    &format!(
                        "must be a finite standard deviation, zero or greater and at most {}{unit}",
                        readable_number(limit)
                    ),
                )),
            }
        };
        self.exact_sensor_keys(prefix, section, sensor)?;
        let detection_probability = match section.detection_probability {
            None => base.detection_probability,
            Some(p) if (0.0..=1.0).contains(&p) => p,
            Some(p) => {
                return Err(self.error(
                    &key("detection_probability"),
                    p,
                    "must be a probability, from 0 to 1",
                ));
            }
        };
        let latency_steps = match section.latency_steps {
            None => base.latency_steps,
            Some(k) if (0..=MAX_LATENCY_STEPS as i64).contains(&k) => k as usize,
            Some(k) => {
                return Err(self.error(
                    &key("latency_steps"),
                    k,
                    &format!("must be a whole number of steps from 0 to {MAX_LATENCY_STEPS}"),
                ));
            }
        };
        let bearing_sigma_deg = sigma(
            "bearing_sigma_deg",
            section.bearing_sigma_deg,
            base.bearing_sigma_deg,
        )?;
        Ok(NoiseParams {
            range_sigma: sigma("range_sigma", section.range_sigma, base.range_sigma)?,
            range_sigma_rel: sigma(
                "range_sigma_rel",
                section.range_sigma_rel,
                base.range_sigma_rel,
            )?,
            bearing_sigma_deg,
            detection_probability,
            range_bias_sigma: sigma(
                "range_bias_sigma",
                section.range_bias_sigma,
                base.range_bias_sigma,
            )?,
            velocity_sigma: sigma(
                "velocity_sigma",
                section.velocity_sigma,
                base.velocity_sigma,
            )?,
            velocity_bias_sigma: sigma(
                "velocity_bias_sigma",
                section.velocity_bias_sigma,
                base.velocity_bias_sigma,
            )?,
            velocity_bias_walk: sigma(
                "velocity_bias_walk",
                section.velocity_bias_walk,
                base.velocity_bias_walk,
            )?,
            force_factor_sigma: sigma(
                "force_factor_sigma",
                section.force_factor_sigma,
                base.force_factor_sigma,
            )?,
            force_bias_sigma: sigma(
                "force_bias_sigma",
                section.force_bias_sigma,
                base.force_bias_sigma,
            )?,
            latency_steps,
        })
    }

    /// The keys of the exact sensor's contact model, refused with the ray sensor.
    fn exact_sensor_keys(
        &self,
        prefix: &str,
        section: &NoiseSection,
        sensor: SensorModel,
    ) -> Result<(), ScenarioError> {
        let key = |name: &str| format!("{prefix}.{name}");
        if matches!(sensor, SensorModel::Rays { .. }) {
            for (name, given) in [
                (
                    "detection_probability",
                    section.detection_probability.is_some(),
                ),
                ("range_bias_sigma", section.range_bias_sigma.is_some()),
            ] {
                if given {
                    return Err(self.error(
                        &key(name),
                        "…",
                        "applies only to the exact sensor (`robot.sensor = \"exact\"`); the ray sensor takes `range_sigma`, `range_sigma_rel` and `bearing_sigma_deg` on each beam",
                    ));
                }
            }
        }
        Ok(())
    }
}
