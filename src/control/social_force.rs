//! The social force (Helbing & Molnár 1995) as a pure function of a percept.

use glam::DVec2;
use swarmsim_api::{ContactSource, Percept};

use crate::scenario::SocialForceParams;

/// `u = (v_des - v)/tau + sum_j A exp(-gap_j/B) n_j + sum_o A_o exp(-gap_o/B_o) n_o`.
///
/// The sums run over the contacts the sensing stage reports: robots (`gap = d - 2r`,
/// so `A exp((2r - d)/B)`) and the closest point of each obstacle. What lies beyond the
/// sensing range exerts nothing, so the law is cut off at `delta_c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SocialForce {
    /// The parameters.
    pub params: SocialForceParams,
}

impl SocialForce {
    /// The driving term `(v_des - v)/tau`.
    pub fn driving(&self, velocity: DVec2, v_des: DVec2) -> DVec2 {
        (v_des - velocity) / self.params.tau
    }

    /// The repulsion of one sensed contact: `A exp(-gap/B)` along the unit vector from
    /// the contact's closest point to the robot's centre.
    pub fn contact_repulsion(&self, gap: f64, direction: DVec2, source: ContactSource) -> DVec2 {
        let p = self.params;
        let (a, b) = match source {
            ContactSource::Robot(_) => (p.a, p.b),
            ContactSource::Obstacle(_) => (p.a_obstacle, p.b_obstacle),
        };
        a * (-gap / b).exp() * direction
    }

    /// The sum of every sensed contact's repulsion, in the percept's (source) order so
    /// that the floating-point sum is the same on every run.
    pub fn repulsion(&self, percept: &Percept) -> DVec2 {
        percept.contacts.iter().fold(DVec2::ZERO, |sum, c| {
            sum + self.contact_repulsion(c.gap, c.direction(), c.source)
        })
    }

    /// The commanded acceleration `u`.
    pub fn acceleration(&self, percept: &Percept, v_des: DVec2) -> DVec2 {
        self.driving(percept.velocity, v_des) + self.repulsion(percept)
    }

    /// The gap at which a robot at rest, driven at `speed` straight into one contact of
    /// strength `a` and range `b`, is held: `speed/tau = a exp(-gap/b)`, so
    /// `gap = b ln(a tau / speed)`.
    pub fn balance_gap(&self, speed: f64, a: f64, b: f64) -> f64 {
        b * (a * self.params.tau / speed).ln()
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_contact::contact;
    use super::*;

    fn law() -> SocialForce {
        SocialForce {
            params: SocialForceParams::default(),
        }
    }

    #[test]
    fn with_nothing_sensed_it_relaxes_to_v_des_over_tau() {
        let percept = Percept {
            velocity: DVec2::new(0.3, -0.2),
            contacts: vec![],
        };
        let u = law().acceleration(&percept, DVec2::new(0.1, 0.0));
        // (0.1 - 0.3, 0 + 0.2) / 0.5
        assert!((u - DVec2::new(-0.4, 0.4)).length() < 1e-15, "{u}");
    }

    #[test]
    fn robot_repulsion_is_a_exp_of_2r_minus_d_over_b() {
        // Centres d = 0.28 m apart, r = 0.1: gap 0.08 = B, so the push is A / e.
        let d = 0.28;
        let r = 0.1;
        let c = contact(d - 2.0 * r, -DVec2::X, ContactSource::Robot(4));
        let u = law().contact_repulsion(c.gap, c.direction(), c.source);
        let expected = 25.0 * ((2.0 * r - d) / 0.08_f64).exp();
        assert!((expected - 25.0 / std::f64::consts::E).abs() < 1e-12);
        assert!((u.x + expected).abs() < 1e-12 && u.y == 0.0, "{u}");
    }

    #[test]
    fn every_sensed_contact_pushes_not_only_the_closest() {
        let sf = law();
        let near = contact(0.1, DVec2::Y, ContactSource::Obstacle(0));
        let far = contact(0.3, DVec2::X, ContactSource::Robot(1));
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![near, far],
        };
        let u = sf.repulsion(&percept);
        assert!((u.x - 25.0 * (-0.3 / 0.08_f64).exp()).abs() < 1e-12, "{u}");
        assert!((u.y - 25.0 * (-0.1 / 0.08_f64).exp()).abs() < 1e-12, "{u}");
    }

    #[test]
    fn obstacles_use_their_own_strength_and_range() {
        let sf = SocialForce {
            params: SocialForceParams {
                a_obstacle: 10.0,
                b_obstacle: 0.2,
                ..SocialForceParams::default()
            },
        };
        let u = sf.contact_repulsion(0.2, DVec2::X, ContactSource::Obstacle(2));
        assert!((u.x - 10.0 / std::f64::consts::E).abs() < 1e-12, "{u}");
    }

    #[test]
    fn at_the_balance_gap_driving_and_repulsion_cancel() {
        let sf = law();
        let v_des = DVec2::new(0.1, 0.0);
        let gap = sf.balance_gap(0.1, 25.0, 0.08);
        assert!((gap - 0.08 * 125.0_f64.ln()).abs() < 1e-15);
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![contact(gap, -DVec2::X, ContactSource::Obstacle(0))],
        };
        assert!(sf.acceleration(&percept, v_des).length() < 1e-12);
    }
}
