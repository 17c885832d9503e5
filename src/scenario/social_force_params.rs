//! `[controller.social_force]`: the social-force law's parameters and their defaults.

/// Parameters of the social force (per unit mass, so they do not depend on `[robot] mass`).
///
/// Robot `i` accelerates by `(v_des - v)/tau + sum_j a exp(-gap_j / b) n_j` over the
/// robots it senses plus `sum_o a_obstacle exp(-gap_o / b_obstacle) n_o` over the
/// obstacles it senses, `gap` being the rim-to-boundary gap (`d - 2r` between two robots)
/// and `n` the unit vector from the contact to the robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SocialForceParams {
    /// Relaxation time `tau` (s) of the driving term.
    pub tau: f64,
    /// Robot-robot interaction strength `A` (m/s^2).
    pub a: f64,
    /// Robot-robot interaction range `B` (m).
    pub b: f64,
    /// Robot-obstacle interaction strength (m/s^2).
    pub a_obstacle: f64,
    /// Robot-obstacle interaction range (m).
    pub b_obstacle: f64,
}

impl Default for SocialForceParams {
    /// The published values, not tuned to any scenario: `tau = 0.5 s` (Helbing & Molnár,
    /// Phys. Rev. E 51, 4282, 1995), and `A = 2000 N` over the 80 kg pedestrian, i.e.
    /// 25 m/s^2, with `B = 0.08 m` for robots and walls alike (Helbing, Farkas & Vicsek,
    /// Nature 407, 487, 2000, whose circular exponential form the law uses).
    fn default() -> Self {
        Self {
            tau: 0.5,
            a: 25.0,
            b: 0.08,
            a_obstacle: 25.0,
            b_obstacle: 0.08,
        }
    }
}
