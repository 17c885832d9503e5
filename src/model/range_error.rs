//! Range and bearing noise on one measured collision vector.

use glam::DVec2;
use swarmsim_api::{ContactSource, CounterStream, SensedContact};

use super::noise_params::NoiseParams;

/// The smallest range a noisy sensor reports (m): a range error never turns a collision
/// vector around or makes it zero, so the contact keeps a direction.
pub const MIN_MEASURED_RANGE: f64 = 1e-9;

/// The draw index of a sensed thing within a step: obstacles even, robots odd, so the
/// two never share a draw.
pub fn contact_key(source: ContactSource) -> u64 {
    match source {
        ContactSource::Obstacle(i) => 2 * u64::from(i),
        ContactSource::Robot(j) => 2 * u64::from(j) + 1,
    }
}

/// What a range-and-bearing error needs: the robot's settings, its constant bias and
/// the streams of the two errors.
#[derive(Clone, Copy, Debug)]
pub struct RangeError<'a> {
    /// The robot's noise settings.
    pub params: &'a NoiseParams,
    /// The robot's constant range bias (m).
    pub bias: f64,
    /// The stream of range errors.
    pub range: &'a CounterStream,
    /// The stream of bearing errors.
    pub bearing: &'a CounterStream,
}

impl RangeError<'_> {
    /// The measured range (distance from the robot's centre to the sensed boundary
    /// point) and unit direction for a true `range` and `direction`: range plus the bias
    /// plus a Gaussian of standard deviation `sqrt(range_sigma^2 + (range_sigma_rel
    /// range)^2)`, the direction turned by a Gaussian bearing error. Draw `index` of
    /// `robot` at `step`.
    pub fn measure(
        &self,
        robot: u32,
        step: u64,
        index: u64,
        range: f64,
        direction: DVec2,
    ) -> (f64, DVec2) {
        let p = self.params;
        let mut measured = range + self.bias;
        if p.range_sigma != 0.0 || p.range_sigma_rel != 0.0 {
            let sigma = if p.range_sigma_rel == 0.0 {
                p.range_sigma
            } else {
                p.range_sigma.hypot(p.range_sigma_rel * range)
            };
            measured += sigma * self.range.normal(robot, step, index);
        }
        let mut direction = direction;
        if p.bearing_sigma_deg != 0.0 {
            let angle = p.bearing_sigma() * self.bearing.normal(robot, step, index);
            direction = DVec2::from_angle(angle).rotate(direction);
        }
        (measured.max(MIN_MEASURED_RANGE), direction)
    }

    /// `contact` as the noisy sensor reports it: the range along the collision vector
    /// and its direction perturbed, the gap moved by the same range error.
    pub fn perturb(&self, robot: u32, step: u64, contact: &mut SensedContact) {
        let range = contact.collision_vector.length();
        if range == 0.0 {
            return; // no direction to perturb: the centre is on the boundary
        }
        let direction = contact.collision_vector / range;
        let key = contact_key(contact.source);
        let (measured, direction) = self.measure(robot, step, key, range, direction);
        contact.gap += measured - range;
        contact.collision_vector = direction * measured;
    }
}
