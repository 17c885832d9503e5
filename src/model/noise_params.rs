//! The resolved noise settings of a robot, and of every robot of a scenario.

use std::ops::Range;

use serde::Serialize;

/// One robot's noise, every value checked; each source is off at its default.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NoiseParams {
    /// Standard deviation of the absolute range error (m).
    pub range_sigma: f64,
    /// Standard deviation of the range error per metre of range.
    pub range_sigma_rel: f64,
    /// Standard deviation of the bearing error (degrees).
    pub bearing_sigma_deg: f64,
    /// Probability that an obstacle in range is sensed at a step.
    pub detection_probability: f64,
    /// Standard deviation of the robot's constant range bias (m).
    pub range_bias_sigma: f64,
    /// Standard deviation of each measured velocity component's error (m/s).
    pub velocity_sigma: f64,
    /// Standard deviation of each component of the initial velocity bias (m/s).
    pub velocity_bias_sigma: f64,
    /// Diffusion rate of the velocity bias (m/s per square root of s): each step adds a
    /// Gaussian of standard deviation `velocity_bias_walk sqrt(dt)` to each component.
    pub velocity_bias_walk: f64,
    /// Standard deviation of the per-step force factor around 1.
    pub force_factor_sigma: f64,
    /// Standard deviation of each component of the constant force bias (N).
    pub force_bias_sigma: f64,
    /// Steps by which percepts reach the controller late.
    pub latency_steps: usize,
}

impl Default for NoiseParams {
    fn default() -> Self {
        Self {
            range_sigma: 0.0,
            range_sigma_rel: 0.0,
            bearing_sigma_deg: 0.0,
            detection_probability: 1.0,
            range_bias_sigma: 0.0,
            velocity_sigma: 0.0,
            velocity_bias_sigma: 0.0,
            velocity_bias_walk: 0.0,
            force_factor_sigma: 0.0,
            force_bias_sigma: 0.0,
            latency_steps: 0,
        }
    }
}

impl NoiseParams {
    /// Range and bearing are measured exactly (no Gaussian error and no bias).
    pub fn exact_range_and_bearing(&self) -> bool {
        self.range_sigma == 0.0
            && self.range_sigma_rel == 0.0
            && self.bearing_sigma_deg == 0.0
            && self.range_bias_sigma == 0.0
    }

    /// Every obstacle in range is sensed, exactly.
    pub fn exact_obstacle_sensing(&self) -> bool {
        self.exact_range_and_bearing() && self.detection_probability == 1.0
    }

    /// The measured velocity is the true one.
    pub fn exact_odometry(&self) -> bool {
        self.velocity_sigma == 0.0
            && self.velocity_bias_sigma == 0.0
            && self.velocity_bias_walk == 0.0
    }

    /// The applied force is the commanded one.
    pub fn exact_actuation(&self) -> bool {
        self.force_factor_sigma == 0.0 && self.force_bias_sigma == 0.0
    }

    /// No noise and no latency: the paper's robot.
    pub fn is_off(&self) -> bool {
        self.exact_obstacle_sensing()
            && self.exact_odometry()
            && self.exact_actuation()
            && self.latency_steps == 0
    }

    /// The bearing error's standard deviation in radians.
    pub fn bearing_sigma(&self) -> f64 {
        self.bearing_sigma_deg.to_radians()
    }
}

/// How robots sense obstacles: `[robot] sensor`, `rays`, `ray_phase`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(tag = "sensor", rename_all = "lowercase")]
pub enum SensorModel {
    /// The paper's exact projection onto every obstacle in range.
    #[default]
    Exact,
    /// `beams` evenly spaced range beams cast against the true shapes.
    Rays {
        /// Number of beams.
        beams: u32,
        /// Each robot's ring is turned by its own random angle.
        random_phase: bool,
    },
}

/// Every robot's noise: the `[robot.noise]` values, and the spawn groups that override
/// them.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct NoiseTable {
    /// `[robot.noise]`, for robots of no overriding group.
    pub default: NoiseParams,
    /// Robot id ranges of spawn groups with a `noise` table, and their merged values.
    pub groups: Vec<(Range<usize>, NoiseParams)>,
}

impl NoiseTable {
    /// Robot `id`'s noise.
    pub fn for_robot(&self, id: u32) -> &NoiseParams {
        let id = id as usize;
        self.groups
            .iter()
            .find(|(range, _)| range.contains(&id))
            .map_or(&self.default, |(_, params)| params)
    }

    /// Every distinct setting in the table.
    pub fn all(&self) -> impl Iterator<Item = &NoiseParams> {
        std::iter::once(&self.default).chain(self.groups.iter().map(|(_, p)| p))
    }

    /// No robot has noise or latency.
    pub fn is_off(&self) -> bool {
        self.all().all(NoiseParams::is_off)
    }

    /// The largest latency of any robot (steps).
    pub fn max_latency(&self) -> usize {
        self.all().map(|p| p.latency_steps).max().unwrap_or(0)
    }
}
