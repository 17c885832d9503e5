//! A validated scenario, resolved into robots, obstacles and parameters.

use std::path::PathBuf;

use glam::DVec2;
use swarmsim_api::{ForceLaw, PotentialField};

use crate::geometry::Obstacle;

use super::schema::ScenarioFile;

/// One robot's initial state and physical parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotInit {
    /// Initial position (m).
    pub position: DVec2,
    /// Initial velocity (m/s).
    pub velocity: DVec2,
}

/// The paper's controller parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerParams {
    /// Velocity gain `k`.
    pub k: f64,
    /// Repulsion gain `k_R`.
    pub k_r: f64,
    /// Potential shape parameter `p`.
    pub p: f64,
    /// Desired velocity.
    pub v_des: DVec2,
    /// The repulsive law.
    pub force_law: ForceLaw,
    /// Also sense other robots.
    pub avoid_robots: bool,
    /// Saturation of `|m u|` (N).
    pub max_force: Option<f64>,
    /// Speed limit (m/s).
    pub max_speed: Option<f64>,
}

/// A scenario ready to run: every value checked, every generator expanded.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The file it came from.
    pub path: PathBuf,
    /// The file's text, copied into the run directory for provenance.
    pub source: String,
    /// The parsed file.
    pub file: ScenarioFile,
    /// Robots, spawn groups expanded, listed robots first; ids follow this order.
    pub robots: Vec<RobotInit>,
    /// Robot radius (m).
    pub robot_radius: f64,
    /// Robot mass (kg).
    pub robot_mass: f64,
    /// Sensing range `delta_c` (m).
    pub sensing_range: f64,
    /// Obstacles: the listed ones in file order, then every `[[obstacle_field]]`'s.
    pub obstacles: Vec<Obstacle>,
    /// The largest distance of any obstacle's contact polygon from its true shape (m).
    pub max_collider_deviation: f64,
    /// Controller parameters.
    pub controller: ControllerParams,
    /// Time step (s).
    pub dt: f64,
    /// Number of steps: `duration / dt`, rounded.
    pub steps: u64,
    /// Seed.
    pub seed: u64,
}

impl Scenario {
    /// The potential field every robot uses.
    pub fn potential_field(&self) -> PotentialField {
        PotentialField::new(
            self.controller.p,
            self.sensing_range,
            self.controller.force_law,
        )
    }

    /// The trap window (s).
    pub fn trap_time(&self) -> f64 {
        self.file.simulation.trap_time
    }

    /// The trap speed threshold (m/s).
    pub fn trap_speed(&self) -> f64 {
        self.file
            .simulation
            .trap_speed
            .unwrap_or(0.01 * self.controller.v_des.length())
    }
}
