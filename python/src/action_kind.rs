//! What a learning environment's action is: a desired velocity the paper's law tracks,
//! or the force itself.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use swarmsim_api::DVec2;
use swarmsim_core::scenario::numeric_limits::{MAX_FORCE, MAX_SPEED, readable_number};

/// The table a scenario needs for forces set from Python.
pub const EXTERNAL_TABLE: &str = "[plugins.external]";

/// The meaning of an agent's two action numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActionKind {
    /// The velocity (m/s) the paper's law regulates to, keeping its obstacle term, so a
    /// policy learns on top of the safety filter.
    DesiredVelocity,
    /// The force (N), in place of the paper's law (the scenario gets
    /// `[plugins.external]`); actuator limits still apply.
    Force,
}

impl ActionKind {
    /// The names the `action` argument accepts, in the order messages list them.
    pub const NAMES: [&'static str; 2] = ["desired_velocity", "force"];

    /// The kind named `name`, or an error listing the names.
    pub fn parse(name: &str) -> PyResult<Self> {
        match name {
            "desired_velocity" => Ok(Self::DesiredVelocity),
            "force" => Ok(Self::Force),
            _ => Err(PyValueError::new_err(format!(
                "action must be one of {:?}; got {name:?}",
                Self::NAMES
            ))),
        }
    }

    /// The default bound of each component: twice the fastest desired speed (at least
    /// 0.1 m/s) for velocities, 1 N for forces.
    pub fn default_bound(self, speed: f64) -> f64 {
        match self {
            Self::DesiredVelocity => 2.0 * speed.max(0.1),
            Self::Force => 1.0,
        }
    }

    /// Checks a bound given for this kind: positive and within what the simulator
    /// accepts.
    pub fn check_bound(self, bound: f64) -> PyResult<f64> {
        let (limit, unit) = match self {
            Self::DesiredVelocity => (MAX_SPEED, "m/s"),
            Self::Force => (MAX_FORCE, "N"),
        };
        if bound > 0.0 && bound <= limit {
            Ok(bound)
        } else {
            Err(PyValueError::new_err(format!(
                "action_bound must be > 0 and at most {} {unit}; got {}",
                readable_number(limit),
                readable_number(bound)
            )))
        }
    }
}

/// An agent's action clipped to `[-bound, bound]` per component, as `np.clip` does;
/// `None` when a component is not finite.
pub fn clipped(action: [f64; 2], bound: f64) -> Option<DVec2> {
    if action.iter().all(|a| a.is_finite()) {
        Some(DVec2::new(
            action[0].clamp(-bound, bound),
            action[1].clamp(-bound, bound),
        ))
    } else {
        None
    }
}
