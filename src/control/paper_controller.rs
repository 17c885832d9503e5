//! The paper's control law, Eqs. (2) and (40), as a pure function of a percept.

use glam::DVec2;
use swarmsim_api::{Percept, PotentialField};

/// `u = -k (v - v_des) - k_R phi'(delta*) e_d*`, with `delta*` the smallest sensed gap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperController {
    /// Velocity gain `k`.
    pub k: f64,
    /// Repulsion gain `k_R`.
    pub k_r: f64,
    /// The potential field and its force law.
    pub field: PotentialField,
}

impl PaperController {
    /// The velocity-regulation term `-k (v - v_des)`.
    pub fn regulation(&self, velocity: DVec2, v_des: DVec2) -> DVec2 {
        -self.k * (velocity - v_des)
    }

    /// The repulsive term `-k_R phi'(delta*) e_d*` for the closest sensed contact (the
    /// switching rule of Eq. 40), zero when nothing is sensed.
    pub fn repulsion(&self, percept: &Percept) -> DVec2 {
        percept.closest().map_or(DVec2::ZERO, |c| {
            -self.k_r * self.field.slope(c.gap) * c.direction()
        })
    }

    /// The commanded acceleration `u`.
    pub fn acceleration(&self, percept: &Percept, v_des: DVec2) -> DVec2 {
        self.regulation(percept.velocity, v_des) + self.repulsion(percept)
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_contact::contact;
    use super::*;
    use swarmsim_api::{ContactSource, ForceLaw};

    fn controller() -> PaperController {
        PaperController {
            k: 1.0,
            k_r: 0.05,
            field: PotentialField::new(0.4, 0.5, ForceLaw::Gradient),
        }
    }

    #[test]
    fn with_nothing_sensed_it_only_regulates_velocity() {
        let percept = Percept {
            velocity: DVec2::new(0.3, -0.2),
            contacts: vec![],
        };
        let u = controller().acceleration(&percept, DVec2::new(0.1, 0.0));
        assert!((u - DVec2::new(-0.2, 0.2)).length() < 1e-15, "{u}");
    }

    #[test]
    fn switching_rule_uses_only_the_closest_contact() {
        let c = controller();
        let near = contact(0.15, DVec2::Y, ContactSource::Obstacle(3));
        let far = contact(0.3, DVec2::X, ContactSource::Obstacle(1));
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![far, near],
        };
        let repulsion = c.repulsion(&percept);
        assert_eq!(repulsion.x, 0.0, "the farther contact must not act");
        let expected = -0.05 * c.field.slope(0.15);
        assert!((repulsion.y - expected).abs() < 1e-15 && repulsion.y > 0.0);
    }

    #[test]
    fn ties_go_to_the_earlier_source() {
        let c = controller();
        let a = contact(0.2, DVec2::Y, ContactSource::Obstacle(2));
        let b = contact(0.2, DVec2::X, ContactSource::Obstacle(0));
        let r = contact(0.2, -DVec2::X, ContactSource::Robot(0));
        for contacts in [vec![a, b, r], vec![r, b, a], vec![a, r, b]] {
            let percept = Percept {
                velocity: DVec2::ZERO,
                contacts,
            };
            let u = c.repulsion(&percept);
            assert!(u.x > 0.0 && u.y == 0.0, "{u:?}");
        }
    }

    #[test]
    fn head_on_equilibrium_balances_at_delta_e() {
        let c = controller();
        let v_des = DVec2::new(0.1, 0.0);
        let delta_e = c.field.equilibrium_gap(c.k, c.k_r, 0.1);
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![contact(delta_e, -DVec2::X, ContactSource::Obstacle(0))],
        };
        assert!(c.acceleration(&percept, v_des).length() < 1e-12);
    }
}
