//! The checker every section validator shares: where an error points, and the checks
//! of single values (finite, positive, lengths, points, speeds) with their messages.

use std::path::Path;

use glam::DVec2;

use crate::scenario::key_locator::{locate, written_value};
use swarmsim_api::physical_bounds::{length_rule, mass_rule};

use crate::scenario::numeric_limits::{MAX_COORDINATE, MAX_SPEED, readable_number};
#[cfg(doc)]
use crate::scenario::numeric_limits::{MAX_LENGTH, MAX_MASS, MIN_LENGTH, MIN_MASS};
use crate::scenario::scenario_error::ScenarioError;

/// Checks one scenario file's values; each section's validator is an `impl` block of
/// its own file.
pub(super) struct Checker<'a> {
    pub(super) path: &'a Path,
    pub(super) source: &'a str,
    /// Keys whose values came from the command line, with the flag that set them.
    pub(super) overridden: &'a [(&'static str, &'static str)],
}

impl Checker<'_> {
    /// An error at `key`: the value is shown as written in the file when the key is there,
    /// else as `value` (a computed position, say, or a command-line value).
    pub(super) fn error(
        &self,
        key: &str,
        value: impl std::fmt::Display,
        message: &str,
    ) -> ScenarioError {
        if let Some((_, flag)) = self.overridden.iter().find(|(k, _)| *k == key) {
            return ScenarioError::new(
                self.path,
                key,
                format!("{message} (the value was given by {flag})"),
            )
            .with_value(value);
        }
        let written = written_value(self.source, key).unwrap_or_else(|| value.to_string());
        ScenarioError::new(self.path, key, message)
            .with_value(written)
            .at(locate(self.source, key))
    }

    /// The name becomes the default output directory `runs/<name>`, so it must be one
    /// plain path component.
    pub(super) fn name(&self, name: &str) -> Result<(), ScenarioError> {
        let plain = name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if name.is_empty() || !plain || name.starts_with('.') {
            return Err(self.error(
                "name",
                format!("{name:?}"),
                "must be non-empty, use only ASCII letters, digits, `-`, `_` and `.`, and not start with `.`",
            ));
        }
        Ok(())
    }

    /// `[output] format`, which this build must be able to write.
    pub(super) fn record_format(
        &self,
        format: crate::model::RecordFormat,
    ) -> Result<crate::model::RecordFormat, ScenarioError> {
        match format.unavailable() {
            Some(why) => Err(self.error("output.format", format!("{:?}", format.extension()), why)),
            None => Ok(format),
        }
    }

    pub(super) fn non_negative(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number, zero or greater"))
        }
    }

    pub(super) fn finite(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number"))
        }
    }

    pub(super) fn positive(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number greater than zero"))
        }
    }

    pub(super) fn vector(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        if value.iter().all(|v| v.is_finite()) {
            Ok(DVec2::from(value))
        } else {
            Err(self.error(key, format!("{value:?}"), "must hold two finite numbers"))
        }
    }

    /// `value` if it is at most `max`, else an error about `key` saying `rule`.
    pub(super) fn at_most(
        &self,
        key: &str,
        value: f64,
        max: f64,
        rule: &str,
    ) -> Result<f64, ScenarioError> {
        if value <= max {
            Ok(value)
        } else {
            Err(self.error(key, value, rule))
        }
    }

    /// A length: finite and in [[`MIN_LENGTH`], [`MAX_LENGTH`]] m, the rule
    /// [`length_rule`] every size of the scenario and its plugins shares.
    pub(super) fn length(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        match length_rule(value) {
            None => Ok(value),
            Some(rule) => Err(self.error(key, readable_number(value), &rule)),
        }
    }

    /// A mass: finite and in [[`MIN_MASS`], [`MAX_MASS`]] kg, by [`mass_rule`].
    pub(super) fn mass(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        match mass_rule(value) {
            None => Ok(value),
            Some(rule) => Err(self.error(key, readable_number(value), &rule)),
        }
    }

    /// A position: two finite coordinates of magnitude at most [`MAX_COORDINATE`].
    pub(super) fn point(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        let point = self.vector(key, value)?;
        if point.abs().max_element() <= MAX_COORDINATE {
            Ok(point)
        } else {
            Err(self.error(
                key,
                format!("{value:?}"),
                &format!(
                    "is too far from the origin: coordinates are limited to ±{MAX_COORDINATE:e} m"
                ),
            ))
        }
    }

    /// A velocity: finite components and a magnitude of at most [`MAX_SPEED`] (so its
    /// square never overflows).
    pub(super) fn velocity(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        let v = self.vector(key, value)?;
        if v.abs().max_element() <= MAX_SPEED && v.length() <= MAX_SPEED {
            Ok(v)
        } else {
            Err(self.error(
                key,
                format!("{value:?}"),
                &format!("is too fast: speeds are limited to {MAX_SPEED:e} m/s"),
            ))
        }
    }

    /// A speed: finite, zero or more, at most [`MAX_SPEED`].
    pub(super) fn speed(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        let value = self.non_negative(key, value)?;
        self.at_most(
            key,
            value,
            MAX_SPEED,
            &format!("is too fast: speeds are limited to {MAX_SPEED:e} m/s"),
        )
    }

    /// Two lengths (the semi-axes of an ellipse, the sides of a box), each a
    /// [`length`](Self::length); `what` names them in the message.
    pub(super) fn length_pair(
        &self,
        key: &str,
        value: [f64; 2],
        what: &str,
    ) -> Result<DVec2, ScenarioError> {
        match value.iter().find_map(|v| length_rule(*v)) {
            None => Ok(DVec2::from(value)),
            Some(rule) => Err(self.error(
                key,
                format!(
                    "[{}, {}]",
                    readable_number(value[0]),
                    readable_number(value[1])
                ),
                &format!("both {what}: each {rule}"),
            )),
        }
    }
}
