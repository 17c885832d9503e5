//! Actuator limits: force saturation and a speed limit, both applied to the force.

use glam::DVec2;

/// Optional limits on what a robot can apply.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ActuatorLimits {
    /// Largest `|F|` (N).
    pub max_force: Option<f64>,
    /// Largest speed (m/s) the force may drive the robot to.
    pub max_speed: Option<f64>,
}

impl ActuatorLimits {
    /// The force actually applied, given the requested `force`, the robot's `velocity`
    /// and `mass`, and the step `dt`.
    ///
    /// The speed limit acts through the force, so the robot stays a double integrator:
    /// the force is reduced so the velocity after one step of semi-implicit Euler is at
    /// most `max_speed`. Saturation comes last, so `|F| <= max_force` always holds.
    pub fn apply(&self, force: DVec2, velocity: DVec2, mass: f64, dt: f64) -> DVec2 {
        let mut f = force;
        if let Some(max_speed) = self.max_speed {
            let next = velocity + f * (dt / mass);
            if next.length() > max_speed {
                f = (next.clamp_length_max(max_speed) - velocity) * (mass / dt);
            }
        }
        if let Some(max_force) = self.max_force {
            f = f.clamp_length_max(max_force);
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_caps_the_force_magnitude_and_keeps_its_direction() {
        let limits = ActuatorLimits {
            max_force: Some(2.0),
            max_speed: None,
        };
        let f = limits.apply(DVec2::new(3.0, 4.0), DVec2::ZERO, 1.0, 0.01);
        assert!((f.length() - 2.0).abs() < 1e-12);
        assert!((f.normalize() - DVec2::new(0.6, 0.8)).length() < 1e-12);
        assert_eq!(
            limits.apply(DVec2::new(1.0, 0.0), DVec2::ZERO, 1.0, 0.01),
            DVec2::new(1.0, 0.0)
        );
    }

    #[test]
    fn speed_limit_caps_the_next_velocity() {
        let limits = ActuatorLimits {
            max_force: None,
            max_speed: Some(0.5),
        };
        let v = DVec2::new(0.45, 0.0);
        let f = limits.apply(DVec2::new(100.0, 0.0), v, 2.0, 0.01);
        let next = v + f * (0.01 / 2.0);
        assert!((next.length() - 0.5).abs() < 1e-12);
    }
}
