//! What noise, a ray sensor and latency do to the paper's head-on guarantee: a bound
//! on the range error, the head-on clearance under it, and the warnings of `check`.

use serde::Serialize;

use crate::model::{CheckWarning, NoiseParams, SensorModel, WarningKind};
use crate::scenario::Scenario;

use super::headon_clearance::{HeadOnClearance, headon_clearance_under_range_error};
use super::theory_params::TheoryParams;

/// The latency travel, as a fraction of the exact head-on clearance, from which latency
/// counts as comparable to the clearance.
pub const LATENCY_WARN_FRACTION: f64 = 0.5;

/// A bound on how much farther than it is a robot may believe an obstacle, term by
/// term, for the worst robot setting of the scenario (m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RangeErrorBound {
    /// Three standard deviations of the Gaussian range error at the sensing boundary,
    /// `3 sqrt(range_sigma^2 + (range_sigma_rel (r + dc))^2)`.
    pub noise_3_sigma: f64,
    /// Three standard deviations of the per-robot range bias.
    pub bias_3_sigma: f64,
    /// The ray sensor's largest overestimate of a flat face's distance at the sensing
    /// boundary, `(r + dc) (1 / cos(pi / N) - 1)` (infinite below 3 beams). A boundary of
    /// radius of curvature `R` is overestimated by about `(R + rho) / R` times more, a
    /// corner to first order in the spacing: this term is the flat-face part only.
    pub ray_spacing: f64,
    /// Distance covered at `v0` during the latency, `latency_steps dt v0`.
    pub latency_travel: f64,
}

impl RangeErrorBound {
    /// The sum of the terms.
    pub fn total(&self) -> f64 {
        self.noise_3_sigma + self.bias_3_sigma + self.ray_spacing + self.latency_travel
    }
}

/// The noise section of `swarmsim check`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct NoiseCheck {
    /// The sensor.
    pub sensor: SensorModel,
    /// The bound on the range error.
    pub range_error: RangeErrorBound,
    /// Eq. (26) with every gap reported `range_error.total()` too large: the true
    /// smallest gap (0 when the robot reaches the obstacle).
    pub headon_under_error: HeadOnClearance,
}

/// The bound for `params` (one robot setting) and sensor `sensor`.
fn bound_of(
    p: &NoiseParams,
    sensor: SensorModel,
    params: &TheoryParams,
    dt: f64,
    v0: f64,
) -> RangeErrorBound {
    let reach = params.radius + params.sensing_range();
    let ray_spacing = match sensor {
        SensorModel::Exact => 0.0,
        SensorModel::Rays { beams, .. } if beams < 3 => f64::INFINITY,
        SensorModel::Rays { beams, .. } => {
            reach * (1.0 / (std::f64::consts::PI / f64::from(beams)).cos() - 1.0)
        }
    };
    RangeErrorBound {
        noise_3_sigma: 3.0 * p.range_sigma.hypot(p.range_sigma_rel * reach),
        bias_3_sigma: 3.0 * p.range_bias_sigma,
        ray_spacing,
        latency_travel: p.latency_steps as f64 * dt * v0,
    }
}

/// The noise check of `scenario`, `None` when its robots are the paper's (exact sensor,
/// no noise, no latency), with the warnings it raises against the exact head-on
/// clearance `headon`.
pub fn noise_check(
    scenario: &Scenario,
    params: &TheoryParams,
    headon: &HeadOnClearance,
) -> Option<(NoiseCheck, Vec<CheckWarning>)> {
    let sensor = scenario.sensor;
    if scenario.noise.is_off() && sensor == SensorModel::Exact {
        return None;
    }
    let v0 = headon.v0;
    let dc = params.sensing_range();
    let dt = scenario.dt;
    let mut range_error = RangeErrorBound::default();
    let mut min_detection: f64 = 1.0;
    for p in scenario.noise.all() {
        let b = bound_of(p, sensor, params, dt, v0);
        range_error.noise_3_sigma = range_error.noise_3_sigma.max(b.noise_3_sigma);
        range_error.bias_3_sigma = range_error.bias_3_sigma.max(b.bias_3_sigma);
        range_error.ray_spacing = range_error.ray_spacing.max(b.ray_spacing);
        range_error.latency_travel = range_error.latency_travel.max(b.latency_travel);
        min_detection = min_detection.min(p.detection_probability);
    }
    let error = range_error.total();
    let headon_under_error = if error < dc {
        headon_clearance_under_range_error(params, v0, error)
    } else {
        HeadOnClearance {
            v0,
            min_gap: 0.0,
            time: 0.0,
            collides: true,
            impact_speed: Some(v0),
            approaches_saddle: false,
            error_estimate: 0.0,
        }
    };
    let mut warnings = Vec::new();
    let three_sigma = range_error.noise_3_sigma + range_error.bias_3_sigma;
    let stopping = dc - headon.min_gap;
    if three_sigma > 0.0 && (headon.collides || dc - three_sigma <= stopping) {
        warnings.push(CheckWarning::new(
            WarningKind::NoisyRange,
            format!(
                "the sensing range minus three sigma of range noise and bias (dc - {three_sigma:.4} = {:.4} m) does not exceed the stopping distance (dc - head-on clearance = {stopping:.4} m): a robot may meet an obstacle it believes farther than it is",
                dc - three_sigma
            ),
        ));
    }
    if range_error.latency_travel > 0.0
        && range_error.latency_travel >= LATENCY_WARN_FRACTION * headon.min_gap
    {
        warnings.push(CheckWarning::new(
            WarningKind::Latency,
            format!(
                "latency x speed = {:.4} m is comparable to the head-on clearance {:.4} m (at least {LATENCY_WARN_FRACTION} of it): the robot reacts to gaps it has already closed",
                range_error.latency_travel, headon.min_gap
            ),
        ));
    }
    if range_error.ray_spacing > 0.0 && range_error.ray_spacing >= headon.min_gap {
        warnings.push(CheckWarning::new(
            WarningKind::NoisyRange,
            format!(
                "the ray sensor may overestimate a gap by up to {:.4} m between beams, not less than the head-on clearance {:.4} m: use more beams",
                range_error.ray_spacing, headon.min_gap
            ),
        ));
    }
    if min_detection < 1.0 {
        warnings.push(CheckWarning::new(
            WarningKind::MissedDetection,
            format!(
                "detection_probability = {min_detection}: an obstacle in range goes unsensed in {:.1}% of steps, so the switching rule (Eq. 40) can act on a farther obstacle or none",
                100.0 * (1.0 - min_detection)
            ),
        ));
    }
    if headon_under_error.collides {
        warnings.push(CheckWarning::new(
            WarningKind::NoisyRange,
            format!(
                "under the worst-case range error {error:.4} m (noise and bias at three sigma, beam spacing, latency travel) the head-on robot reaches the obstacle"
            ),
        ));
    }
    Some((
        NoiseCheck {
            sensor,
            range_error,
            headon_under_error,
        },
        warnings,
    ))
}
