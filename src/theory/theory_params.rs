//! The parameters every theoretical quantity depends on, taken from a scenario.

use swarmsim_api::{KinematicsModel, PotentialField};

use crate::scenario::Scenario;

/// The controller gains, the field and the robot's size: all that Sections 4 and 5 use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TheoryParams {
    /// Velocity gain `k` (1/s).
    pub k: f64,
    /// Repulsion gain `k_R`.
    pub k_r: f64,
    /// The potential field, with the scenario's force law.
    pub field: PotentialField,
    /// Desired speed `|v_des|` (m/s).
    pub speed: f64,
    /// The safety radius (m): the robot radius `r`, or `r + l` for a differential drive
    /// steered through its hand point `l` ahead (docs/robot_models.md: the theory's
    /// statements hold for the disk of radius `r + l` around the hand point, which
    /// contains the body).
    pub radius: f64,
}

/// The look-ahead `l` of `scenario`'s `[robot]` kinematics, when it is a differential
/// drive; `None` for holonomic robots.
pub fn look_ahead(scenario: &Scenario) -> Option<f64> {
    match scenario.kinematics {
        KinematicsModel::DifferentialDrive(d) => Some(d.look_ahead),
        _ => None,
    }
}

impl TheoryParams {
    /// The parameters of `scenario`.
    pub fn of(scenario: &Scenario) -> Self {
        let c = scenario.controller;
        Self {
            k: c.k,
            k_r: c.k_r,
            field: scenario.potential_field(),
            // Goals and per-robot velocities bound `|v_des|` by their largest speed.
            speed: c.v_des.length().max(scenario.navigation.speed_bound()),
            radius: scenario.robot_radius + look_ahead(scenario).unwrap_or(0.0),
        }
    }

    /// Sensing range `delta_c` (m).
    pub fn sensing_range(&self) -> f64 {
        self.field.sensing_range
    }

    /// Shape parameter `p`.
    pub fn p(&self) -> f64 {
        self.field.p
    }

    /// The same parameters with shape parameter `p` in place of the scenario's.
    pub fn with_p(&self, p: f64) -> Self {
        Self {
            field: PotentialField::new(p, self.field.sensing_range, self.field.law),
            ..*self
        }
    }

    /// The magnitude of the repulsive acceleration at gap `delta`: `-k_R phi'(delta)`.
    pub fn repulsion(&self, delta: f64) -> f64 {
        -self.k_r * self.field.slope(delta)
    }
}
