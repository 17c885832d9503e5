//! The robots' decentralized velocity law as a pure function: P or PI with anti-windup.

use glam::DVec2;

use crate::config::{ControllerKind, TransportConfig};

/// `u = -kp e - ki I` with `e = v - v_des` and `I` the integral of `e`, clamped in norm
/// at `integral_limit`. The output is a force (N).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PiController {
    /// Proportional gain (N s/m).
    pub kp: f64,
    /// Integral gain (N/m); zero for a P controller.
    pub ki: f64,
    /// Largest norm of the integral state (m).
    pub integral_limit: f64,
}

impl PiController {
    /// The controller a configuration describes.
    pub fn from_config(config: &TransportConfig) -> Self {
        match config.controller {
            ControllerKind::P => Self {
                kp: config.kp,
                ki: 0.0,
                integral_limit: 0.0,
            },
            ControllerKind::Pi => Self {
                kp: config.kp,
                ki: config.ki.expect("validated: pi has ki"),
                integral_limit: config
                    .integral_limit
                    .expect("validated: pi has integral_limit"),
            },
        }
    }

    /// Advances the integral state by `error * dt` and clamps it (anti-windup); a P
    /// controller keeps it at zero.
    pub fn integrate(&self, integral: DVec2, error: DVec2, dt: f64) -> DVec2 {
        if self.ki == 0.0 {
            return DVec2::ZERO;
        }
        (integral + error * dt).clamp_length_max(self.integral_limit)
    }

    /// The force for velocity error `error` and integral state `integral` (N).
    pub fn force(&self, error: DVec2, integral: DVec2) -> DVec2 {
        -self.kp * error - self.ki * integral
    }
}

/// Scales `force` down to a norm of at most `max_force`; returns it and whether it was cut.
pub fn saturate(force: DVec2, max_force: Option<f64>) -> (DVec2, bool) {
    match max_force {
        Some(limit) if force.length() > limit => (force.clamp_length_max(limit), true),
        _ => (force, false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integral_is_clamped_and_force_opposes_error() {
        let pi = PiController {
            kp: 0.5,
            ki: 0.2,
            integral_limit: 1.0,
        };
        let mut integral = DVec2::ZERO;
        for _ in 0..1000 {
            integral = pi.integrate(integral, DVec2::new(-0.1, 0.0), 0.1);
        }
        assert!((integral.length() - 1.0).abs() < 1e-12);
        let f = pi.force(DVec2::new(-0.1, 0.0), integral);
        assert!((f - DVec2::new(0.05 + 0.2, 0.0)).length() < 1e-12);
    }

    #[test]
    fn p_controller_has_no_integral_and_saturation_keeps_direction() {
        let p = PiController {
            kp: 2.0,
            ki: 0.0,
            integral_limit: 0.0,
        };
        assert_eq!(p.integrate(DVec2::ZERO, DVec2::ONE, 1.0), DVec2::ZERO);
        let (f, cut) = saturate(DVec2::new(3.0, 4.0), Some(1.0));
        assert!(cut && (f - DVec2::new(0.6, 0.8)).length() < 1e-12);
        assert_eq!(
            saturate(DVec2::new(3.0, 4.0), Some(5.0)),
            (DVec2::new(3.0, 4.0), false)
        );
        assert_eq!(
            saturate(DVec2::new(3.0, 4.0), None),
            (DVec2::new(3.0, 4.0), false)
        );
    }
}
