//! A learning environment's reward: a weighted sum of documented terms, per agent and
//! environment step.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use swarmsim_api::DVec2;

/// The terms, each with its default weight, in the order the sum adds them:
///
/// - `progress`: the decrease of the distance to the goal in the step (m);
/// - `arrival`: 1 in the step the robot arrives;
/// - `robot_collision`: robot-robot contacts that started in the step (rapier's, each
///   counted for both robots);
/// - `obstacle_collision`: robot-obstacle contacts that started in the step;
/// - `time`: 1 per step;
/// - `effort`: the squared norm of the (clipped) action.
pub const DEFAULT_WEIGHTS: [(&str, f64); 6] = [
    ("progress", 1.0),
    ("arrival", 10.0),
    ("robot_collision", -5.0),
    ("obstacle_collision", -5.0),
    ("time", -0.01),
    ("effort", 0.0),
];

/// The weights of the terms, in [`DEFAULT_WEIGHTS`] order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RewardWeights([f64; 6]);

/// One agent's values of the terms in a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RewardInputs {
    /// Distance to the goal before the step (m; 0 without a goal).
    pub distance_before: f64,
    /// Distance to the goal after it.
    pub distance_after: f64,
    /// Whether the robot arrived in this step.
    pub arrived_now: bool,
    /// Robot-robot contacts that started.
    pub robot_hits: f64,
    /// Robot-obstacle contacts that started.
    pub obstacle_hits: f64,
    /// The action applied.
    pub action: DVec2,
}

impl Default for RewardWeights {
    fn default() -> Self {
        Self(DEFAULT_WEIGHTS.map(|(_, w)| w))
    }
}

impl RewardWeights {
    /// The defaults with the weights in `given` (term name to number) replaced; an
    /// unknown name or a non-finite weight is an error naming it.
    pub fn from_dict(given: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut weights = Self::default();
        let Some(given) = given else {
            return Ok(weights);
        };
        let mut unknown = Vec::new();
        for (key, value) in given.iter() {
            let name: String = key.extract().map_err(|_| {
                PyValueError::new_err(format!("reward term names must be strings, got {key}"))
            })?;
            let Some(at) = DEFAULT_WEIGHTS.iter().position(|(n, _)| *n == name) else {
                unknown.push(name);
                continue;
            };
            let w: f64 = value.extract().map_err(|_| {
                PyValueError::new_err(format!(
                    "reward weight {name:?} must be a number, got {value}"
                ))
            })?;
            if !w.is_finite() {
                return Err(PyValueError::new_err(format!(
                    "reward weight {name:?} must be finite, got {w}"
                )));
            }
            weights.0[at] = w;
        }
        if !unknown.is_empty() {
            unknown.sort();
            let mut names: Vec<&str> = DEFAULT_WEIGHTS.iter().map(|(n, _)| *n).collect();
            names.sort_unstable();
            return Err(PyValueError::new_err(format!(
                "unknown reward terms {}; the terms are {}",
                python_list(&unknown),
                python_list(&names)
            )));
        }
        Ok(weights)
    }

    /// Term name and weight pairs, in summing order.
    pub fn named(&self) -> impl Iterator<Item = (&'static str, f64)> + '_ {
        DEFAULT_WEIGHTS
            .iter()
            .zip(self.0)
            .map(|(&(n, _), w)| (n, w))
    }

    /// The reward: the weighted terms added in [`DEFAULT_WEIGHTS`] order.
    pub fn reward(&self, r: &RewardInputs) -> f64 {
        let [progress, arrival, robot, obstacle, time, effort] = self.0;
        progress * (r.distance_before - r.distance_after)
            + arrival * f64::from(u8::from(r.arrived_now))
            + robot * r.robot_hits
            + obstacle * r.obstacle_hits
            + time
            + effort * (r.action.x * r.action.x + r.action.y * r.action.y)
    }
}

/// Names as Python prints a list of strings: `['a', 'b']`.
fn python_list<S: AsRef<str>>(names: &[S]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("'{}'", n.as_ref())).collect();
    format!("[{}]", quoted.join(", "))
}

/// The distance (m) from `position` to `goal`, 0 without a goal; `sqrt(x² + y²)` in this
/// order, as numpy's norm computes it.
pub fn goal_distance(position: DVec2, goal: Option<DVec2>) -> f64 {
    goal.map_or(0.0, |g| {
        let d = g - position;
        (d.x * d.x + d.y * d.y).sqrt()
    })
}
