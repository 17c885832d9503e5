//! The engine's length unit: the scale rapier's tolerances are set for.
//!
//! rapier states its contact prediction distance, allowed penetration and corrective
//! velocities for objects of about its length unit, 1 m by default: 2 cm of prediction,
//! 1 mm of penetration. Those figures suit the simulator's 0.1 m robots, and every robot at
//! least that large keeps them. For smaller robots they are far too coarse: a Kilobot
//! (radius 0.0165 m) in a dense aggregation is nearly always within 2 cm of a neighbour,
//! so the engine steps nearly every robot although none ever touches. Such a swarm gets a
//! length unit in proportion to its smallest robot, so that every tolerance keeps the
//! proportion it has for a 0.1 m robot, as long as the prediction distance still covers
//! how far two robots can close in on each other in a step.

use rapier2d_f64::prelude::IntegrationParameters;

use crate::scenario::Scenario;

/// The robot radius rapier's default tolerances (length unit 1 m) are kept for, and above
/// (m).
pub const STANDARD_ROBOT_RADIUS: f64 = 0.1;

/// How many times the distance two robots at their speed bound close in a step (twice
/// the bound times `dt`) the contact prediction distance must be: rapier sees a contact
/// only within that distance, and contacts can push a robot past its own bound.
pub const CLOSING_MARGIN: f64 = 2.0;

/// The engine's length unit (m) for robots whose smallest radius is `min_radius` and who
/// are never commanded faster than `speed_bound` (m/s), stepped by `dt` (s): 1 for robots
/// of [`STANDARD_ROBOT_RADIUS`] or more and whenever some robot's speed is unbounded;
/// else `min_radius / STANDARD_ROBOT_RADIUS`, raised as far as the prediction distance
/// needs to cover [`CLOSING_MARGIN`] times the closing distance of a step.
pub fn engine_length_unit(min_radius: Option<f64>, speed_bound: Option<f64>, dt: f64) -> f64 {
    let (Some(radius), Some(speed)) = (min_radius, speed_bound) else {
        return 1.0;
    };
    // Written so that a NaN keeps the default.
    if !(radius > 0.0 && speed >= 0.0) {
        return 1.0;
    }
    let unit_prediction = IntegrationParameters::default().prediction_distance();
    let by_size = radius / STANDARD_ROBOT_RADIUS;
    let by_speed = CLOSING_MARGIN * 2.0 * speed * dt / unit_prediction;
    by_size.max(by_speed).min(1.0)
}

/// The engine's length unit for `scenario` (see [`engine_length_unit`]).
pub fn scenario_length_unit(scenario: &Scenario) -> f64 {
    engine_length_unit(
        scenario.min_robot_radius(),
        scenario.speed_bound(),
        scenario.dt,
    )
}

/// rapier's contact prediction distance (m) at length unit `length_unit`: contacts exist
/// only between colliders closer than this at the start of a step.
pub fn contact_prediction(length_unit: f64) -> f64 {
    IntegrationParameters {
        length_unit,
        ..IntegrationParameters::default()
    }
    .prediction_distance()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_and_unbounded_robots_keep_the_default_unit() {
        assert_eq!(engine_length_unit(Some(0.1), Some(0.2), 0.01), 1.0);
        assert_eq!(engine_length_unit(Some(0.5), Some(0.2), 0.01), 1.0);
        assert_eq!(engine_length_unit(Some(0.0165), None, 0.01), 1.0);
        assert_eq!(engine_length_unit(None, Some(0.01), 0.01), 1.0);
        assert_eq!(engine_length_unit(Some(f64::NAN), Some(0.01), 0.01), 1.0);
        assert_eq!(contact_prediction(1.0), 0.02);
    }

    #[test]
    fn small_robots_scale_the_unit_unless_their_speed_needs_more() {
        // A Kilobot at 1 cm/s: the size decides.
        let kilobot = engine_length_unit(Some(0.0165), Some(0.01), 0.01);
        assert!((kilobot - 0.165).abs() < 1e-12);
        // At 1 m/s two robots close 2 cm a step; the prediction must cover twice that.
        let fast = engine_length_unit(Some(0.0165), Some(1.0), 0.01);
        assert!(fast == 1.0);
        let brisk = engine_length_unit(Some(0.0165), Some(0.2), 0.01);
        assert!((contact_prediction(brisk) - CLOSING_MARGIN * 2.0 * 0.2 * 0.01).abs() < 1e-15);
    }
}
