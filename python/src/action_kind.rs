//! What a learning environment's action is: a desired velocity the paper's law tracks,
//! the force itself, or a differential-drive robot's wheel speeds.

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
    /// The left and right wheel ground speeds (m/s) of a differential-drive robot, in
    /// place of its hand-point command; the wheel limits still apply.
    WheelSpeeds,
}

impl ActionKind {
    /// The names the `action` argument accepts, in the order messages list them.
    pub const NAMES: [&'static str; 3] = ["desired_velocity", "force", "wheel_speeds"];

    /// The kind named `name`, or an error listing the names.
    pub fn parse(name: &str) -> PyResult<Self> {
        match name {
            "desired_velocity" => Ok(Self::DesiredVelocity),
            "force" => Ok(Self::Force),
            "wheel_speeds" => Ok(Self::WheelSpeeds),
            _ => Err(PyValueError::new_err(format!(
                "action must be one of {:?}; got {name:?}",
                Self::NAMES
            ))),
        }
    }

    /// This kind's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::DesiredVelocity => Self::NAMES[0],
            Self::Force => Self::NAMES[1],
            Self::WheelSpeeds => Self::NAMES[2],
        }
    }

    /// Whether the two numbers are a vector (turned with the observation's frame).
    pub fn is_vector(self) -> bool {
        self != Self::WheelSpeeds
    }

    /// Checks a bound given for this kind: positive and within what the simulator
    /// accepts.
    pub fn check_bound(self, bound: f64) -> PyResult<f64> {
        let (limit, unit) = match self {
            Self::DesiredVelocity | Self::WheelSpeeds => (MAX_SPEED, "m/s"),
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
