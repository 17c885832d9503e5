//! A validated scenario, resolved into robots, obstacles and parameters.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

use bevy_ecs::prelude::Resource;
use glam::DVec2;
use swarmsim_api::{ContactThresholds, ForceLaw, PotentialField, RobotModel, ScenarioInfo};

use crate::geometry::{BoxArena, ObstacleIndex};
use crate::model::{NoiseTable, SensorModel};

use super::schema::EngineBodies;

/// One robot's initial state and physical parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotInit {
    /// Initial position (m).
    pub position: DVec2,
    /// Initial velocity (m/s).
    pub velocity: DVec2,
    /// Initial heading of a differential-drive robot (rad), when the `[[robots]]` entry
    /// gives one; else the direction of `velocity` (0 at rest).
    pub heading: Option<f64>,
    /// Index of the robot's group in [`Scenario::groups`] (0: `[robot]` and
    /// `[controller]`).
    pub group: u32,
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
    /// The control law.
    pub law: super::ControllerLaw,
    /// The social force's parameters (used when `law` is `social_force`).
    pub social_force: super::SocialForceParams,
    /// ORCA's parameters (used when `law` is `orca`).
    pub orca: super::OrcaParams,
    /// The safety-barrier law's parameters (used when `law` is `cbf`).
    pub cbf: super::CbfParams,
}

/// The `[simulation]` values the stages use, checked and with defaults applied.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationParams {
    /// Steps between recorded trajectory rows.
    pub record_every: u64,
    /// Engine substeps per step.
    pub substeps: usize,
    /// Largest distance of a contact polygon from its true shape (m).
    pub collider_tolerance: f64,
    /// Which robots hold engine bodies while free.
    pub engine_bodies: EngineBodies,
    /// Robots collide with each other in the engine.
    pub robot_contacts: bool,
    /// The trap window (s).
    pub trap_time: f64,
    /// The trap speed threshold (m/s): 1% of `|v_des|` unless the file sets it.
    pub trap_speed: f64,
    /// Whether the file set `trap_speed`; without it each robot's threshold is 1% of its
    /// own desired speed.
    pub trap_speed_given: bool,
}

/// A scenario ready to run: every value checked, every generator expanded, every default
/// applied. Nothing reads the file's text or its parsed form after loading.
///
/// The simulation inserts it into the world as a resource, so every plugin (core stage
/// or not) can read it while it installs itself.
#[derive(Resource, Clone, Debug)]
pub struct Scenario {
    /// The file it came from.
    pub path: PathBuf,
    /// The file's text, copied into the run directory for provenance and used to locate
    /// keys in error messages.
    pub source: String,
    /// Scenario name.
    pub name: String,
    /// Robots, spawn groups expanded, listed robots first; ids follow this order.
    pub robots: Vec<RobotInit>,
    /// The robot groups: group 0 is `[robot]` and `[controller]` (every robot's group
    /// when no entry sets a per-group key), then each group an entry names or makes.
    pub groups: Vec<super::RobotGroup>,
    /// `[robot] radius` (m): group 0's; [`Scenario::max_robot_radius`] bounds every
    /// robot's.
    pub robot_radius: f64,
    /// Robot mass (kg).
    pub robot_mass: f64,
    /// Sensing range `delta_c` (m).
    pub sensing_range: f64,
    /// `[robot] kinematics`: how the robots of the default group move
    /// (docs/robot_models.md); each group has its own in [`Scenario::groups`].
    pub kinematics: swarmsim_api::KinematicsModel,
    /// How robots sense obstacles.
    pub sensor: SensorModel,
    /// Every robot's noise and latency.
    pub noise: NoiseTable,
    /// Obstacles: the listed ones in file order, then every `[[obstacle_field]]`'s, then
    /// the arena's four walls (bottom, right, top, left), indexed once and shared by
    /// every stage.
    pub obstacles: Arc<ObstacleIndex>,
    /// The arena, if the scenario has one.
    pub arena: Option<BoxArena>,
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
    /// `[simulation]` parameters of the stages.
    pub simulation: SimulationParams,
    /// `[output] trajectory`: write the trajectory record.
    pub write_trajectory: bool,
    /// `[output] checkpoint_every`: simulated seconds between checkpoints.
    pub checkpoint_every: Option<f64>,
    /// The command-line values that replaced the file's (`--duration`, `--seed`).
    pub overrides: super::ScenarioOverrides,
    /// `[output] format` (or `run --format`): the file format of the trajectory and
    /// event records.
    pub record_format: crate::model::RecordFormat,
    /// Each `[plugins.<name>]` table, by name, for its plugin to parse.
    pub plugins: BTreeMap<String, toml::Value>,
    /// The `[expect]` conditions, in file order; empty without the table.
    pub expectations: Vec<crate::model::Expectation>,
    /// Goals, waypoints and per-robot desired velocities.
    pub navigation: super::NavigationPlan,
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

    /// The index of the arena's first wall: the walls are the last four obstacles.
    pub fn first_wall(&self) -> Option<usize> {
        self.arena.map(|_| self.obstacles.obstacles().len() - 4)
    }

    /// The trap window (s).
    pub fn trap_time(&self) -> f64 {
        self.simulation.trap_time
    }

    /// The trap speed threshold (m/s).
    pub fn trap_speed(&self) -> f64 {
        self.simulation.trap_speed
    }

    /// When exact gaps count as touching, and when a touch is over: sliding along a
    /// contact polygon changes the exact gap by up to the polygon's deviation, so a
    /// collision ends only beyond it.
    pub fn contact_thresholds(&self) -> ContactThresholds {
        ContactThresholds::new(self.simulation.collider_tolerance)
    }

    /// How robot `id` moves: its group's kinematics.
    pub fn kinematics_of(&self, id: usize) -> swarmsim_api::KinematicsModel {
        self.groups[self.robots[id].group as usize].kinematics
    }

    /// Whether some robot has a heading (is a differential drive): the trajectory then
    /// records `theta`, empty for the robots without one.
    pub fn any_robot_has_heading(&self) -> bool {
        self.robots
            .iter()
            .any(|r| self.groups[r.group as usize].kinematics.has_heading())
    }

    /// Whether the robots differ: more than one group.
    pub fn heterogeneous(&self) -> bool {
        self.groups.len() > 1
    }

    /// The largest radius of any robot (m): the reach of robot-robot queries.
    pub fn max_robot_radius(&self) -> f64 {
        self.groups
            .iter()
            .map(|g| g.body.radius)
            .fold(self.robot_radius, f64::max)
    }

    /// The groups some robot belongs to.
    fn populated_groups(&self) -> impl Iterator<Item = &super::RobotGroup> {
        let mut populated = vec![false; self.groups.len()];
        for robot in &self.robots {
            populated[robot.group as usize] = true;
        }
        self.groups
            .iter()
            .zip(populated)
            .filter_map(|(group, populated)| populated.then_some(group))
    }

    /// The smallest radius of any robot (m); `None` without robots.
    pub fn min_robot_radius(&self) -> Option<f64> {
        self.populated_groups()
            .map(|g| g.body.radius)
            .reduce(f64::min)
    }

    /// The fastest any robot is commanded to move (m/s), when every robot's group bounds
    /// it: by `max_speed`, or a differential drive's `max_wheel_speed` (its forward speed
    /// is the mean of its wheels'). `None` when some robot's speed is unbounded, or there
    /// are no robots. Contacts can push a robot past its own bound; users of this allow
    /// for that.
    pub fn speed_bound(&self) -> Option<f64> {
        self.populated_groups()
            .map(|g| {
                let wheels = match g.kinematics {
                    swarmsim_api::KinematicsModel::DifferentialDrive(drive) => {
                        drive.max_wheel_speed
                    }
                    swarmsim_api::KinematicsModel::DoubleIntegrator
                    | swarmsim_api::KinematicsModel::SingleIntegrator => None,
                };
                match (g.gains.max_speed, wheels) {
                    (Some(a), Some(b)) => Some(a.min(b)),
                    (a, b) => a.or(b),
                }
            })
            .try_fold(None, |fastest: Option<f64>, bound| {
                bound.map(|b| Some(fastest.map_or(b, |f| f.max(b))))
            })
            .flatten()
    }

    /// The shortest sensing range of any robot (m).
    pub fn min_sensing_range(&self) -> f64 {
        self.groups
            .iter()
            .map(|g| g.body.sensing_range)
            .fold(self.sensing_range, f64::min)
    }

    /// The group of robot `id`.
    pub fn group_of(&self, id: usize) -> &super::RobotGroup {
        &self.groups[self.robots[id].group as usize]
    }

    /// The `[robot]` values: group 0's body, the default of every robot.
    pub fn robot_model(&self) -> RobotModel {
        RobotModel {
            radius: self.robot_radius,
            mass: self.robot_mass,
            sensing_range: self.sensing_range,
        }
    }

    /// Steps between checkpoints: `checkpoint_every / dt`, rounded, at least one.
    pub fn checkpoint_steps(&self) -> Option<u64> {
        self.checkpoint_every
            .map(|s| ((s / self.dt).round() as u64).max(1))
    }

    /// A hash of every resolved value the run is built from (generated robots and
    /// obstacles included), but not of the path it was read from, the file's text, the
    /// lines its `[expect]` entries stand on or which values came from `--duration` / `--seed`: a file differing only in comments
    /// or layout, or an override equal to the file's value, hashes the same. A checkpoint
    /// records it, so that a run is resumed only with the scenario it was written for.
    pub fn resolved_hash(&self) -> u64 {
        let mut resolved = self.clone();
        resolved.path = std::path::PathBuf::new();
        resolved.source = String::new();
        resolved.overrides = super::ScenarioOverrides::default();
        // Where an `[expect]` entry stands in the file is layout: a comment above it
        // moves it without changing the run.
        for expectation in &mut resolved.expectations {
            expectation.location = (0, 0);
        }
        twox_hash::XxHash64::oneshot(0, format!("{resolved:?}").as_bytes())
    }

    /// What plugins are told about the scenario.
    pub fn plugin_info(&self) -> ScenarioInfo {
        let c = self.controller;
        ScenarioInfo {
            name: self.name.clone(),
            dt: self.dt,
            seed: self.seed,
            robots: self.robots.len(),
            desired_velocity: c.v_des,
            k: c.k,
            k_r: c.k_r,
            robot_radius: self.robot_radius,
            sensing_range: self.sensing_range,
            robot_mass: self.robot_mass,
            potential: self.potential_field(),
            contact_thresholds: self.contact_thresholds(),
        }
    }
}
