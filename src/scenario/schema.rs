//! The scenario file format, as serde reads it. Every key is documented in
//! `scenarios/README.md`; unknown keys are errors.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::value::MapAccessDeserializer;
use serde::de::{Error as _, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use swarmsim_api::ForceLaw;

use super::controller_law::ControllerLaw;
use super::pair_field::{optional_pair, pair};

/// A whole scenario file.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Short identifier, used in output.
    pub name: String,
    /// Free text: what the scenario shows and how its geometry was chosen.
    #[serde(default)]
    pub description: String,
    /// Time stepping and run length.
    pub simulation: SimulationSection,
    /// Defaults for every robot.
    #[serde(default)]
    pub robot: RobotDefaults,
    /// The paper's controller.
    pub controller: ControllerSection,
    /// Robots listed one by one.
    #[serde(default)]
    pub robots: Vec<RobotEntry>,
    /// Generated groups of robots.
    #[serde(default)]
    pub spawn: Vec<SpawnEntry>,
    /// Obstacles listed one by one; indices in output follow this order from 0.
    #[serde(default)]
    pub obstacles: Vec<ObstacleEntry>,
    /// Generated obstacle fields; their obstacles follow the listed ones in index order.
    #[serde(default)]
    pub obstacle_field: Vec<ObstacleFieldEntry>,
    /// Walls around the world; they follow every other obstacle in index order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arena: Option<ArenaSection>,
    /// What the run writes.
    #[serde(default)]
    pub output: OutputSection,
    /// Plugin tables, `[plugins.<name>]`; each plugin checks its own keys.
    #[serde(default)]
    pub plugins: BTreeMap<String, toml::Value>,
    /// `[expect]`: conditions on the run's summary, read with their positions by the
    /// loader into [`crate::scenario::Scenario::expectations`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expect: Option<toml::Table>,
    /// `[goals]`: how robots with a goal seek it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goals: Option<super::goal_schema::GoalsSection>,
}

/// `[simulation]`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SimulationSection {
    /// Time step (s).
    pub dt: f64,
    /// Simulated time (s).
    pub duration: f64,
    /// Seed of every random stream.
    #[serde(default)]
    pub seed: u64,
    /// Steps between trajectory rows.
    #[serde(default = "default_record_every")]
    pub record_every: u64,
    /// Largest allowed distance between a curved obstacle and its contact polygon (m).
    #[serde(default = "default_collider_tolerance")]
    pub collider_tolerance: f64,
    /// Engine substeps per step; 1 (default) makes free motion exactly semi-implicit Euler.
    #[serde(default = "default_substeps")]
    pub substeps: usize,
    /// Which robots hold an engine body: `near-contacts` (default) or `all-robots`.
    #[serde(default)]
    pub engine_bodies: EngineBodies,
    /// Whether robots collide physically with each other (contacts are always counted).
    #[serde(default = "default_true")]
    pub robot_contacts: bool,
    /// Window for the trapped test (s).
    #[serde(default = "default_trap_time")]
    pub trap_time: f64,
    /// Speed below which a robot's net displacement over `trap_time` counts as trapped
    /// (m/s); default 1% of `|v_des|`.
    #[serde(default)]
    pub trap_speed: Option<f64>,
}

/// Which robots the physics engine steps as bodies.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum EngineBodies {
    /// Robots a contact could reach this step; the others move by the engine's own
    /// free-motion arithmetic, bit for bit, without its per-body cost.
    #[default]
    NearContacts,
    /// Every robot, every step (slower; the same trajectories).
    AllRobots,
}

/// `[robot]`: defaults for every robot (the paper's values when absent).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RobotDefaults {
    /// A robot whose published figures fill `radius`, `mass`, `kinematics` and the wheel
    /// keys this table leaves out (`e-puck`, `foot-bot`, `kilobot`, `turtlebot3-burger`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Radius `r` (m); 0.1, or the preset's, when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Mass (kg); 1, or the preset's, when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Sensing range `delta_c` (m).
    #[serde(default = "default_sensing_range")]
    pub sensing_range: f64,
    /// `double-integrator` (default), `single-integrator` or `differential-drive`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<String>,
    /// Distance between the wheels of a differential drive (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_base: Option<f64>,
    /// Largest wheel ground speed of a differential drive (m/s); unbounded when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_speed: Option<f64>,
    /// Largest wheel acceleration of a differential drive (m/s^2); unbounded when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_acceleration: Option<f64>,
    /// Hand-point look-ahead `l` of a differential drive (m); half the radius when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub look_ahead: Option<f64>,
    /// How obstacles are sensed: `exact` (default, the paper's projection) or `rays`.
    #[serde(default, skip_serializing_if = "SensorKind::is_exact")]
    pub sensor: SensorKind,
    /// Number of beams of the `rays` sensor (read as a signed integer so that zero and
    /// negative counts get their own message).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rays: Option<i64>,
    /// Beam phase of the `rays` sensor: `fixed` (default) or `random` per robot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ray_phase: Option<RayPhase>,
    /// `[robot.noise]`: sensing, odometry and actuation noise and latency; all off when
    /// absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<NoiseSection>,
}

impl RobotDefaults {
    /// `[robot]`'s preset and kinematics keys.
    pub fn drive_keys(&self) -> DriveKeys<'_> {
        DriveKeys {
            preset: self.preset.as_deref(),
            kinematics: self.kinematics.as_deref(),
            wheel_base: self.wheel_base,
            max_wheel_speed: self.max_wheel_speed,
            max_wheel_acceleration: self.max_wheel_acceleration,
            look_ahead: self.look_ahead,
        }
    }
}

impl Default for RobotDefaults {
    fn default() -> Self {
        Self {
            preset: None,
            radius: None,
            mass: None,
            sensing_range: default_sensing_range(),
            kinematics: None,
            wheel_base: None,
            max_wheel_speed: None,
            max_wheel_acceleration: None,
            look_ahead: None,
            sensor: SensorKind::Exact,
            rays: None,
            ray_phase: None,
            noise: None,
        }
    }
}

/// The choices of `[robot] sensor`.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum SensorKind {
    /// The paper's sensor: the exact closest point of every obstacle in range.
    #[default]
    Exact,
    /// A ring of evenly spaced range beams; the shortest beam to each obstacle.
    Rays,
}

impl SensorKind {
    /// `true` for the default, exact sensor.
    pub fn is_exact(&self) -> bool {
        *self == SensorKind::Exact
    }
}

/// The choices of `[robot] ray_phase`.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum RayPhase {
    /// Beam `j` points at angle `2 pi j / N` for every robot.
    #[default]
    Fixed,
    /// Every robot's ring is turned by its own uniform angle in `[0, 2 pi / N)`, drawn
    /// once.
    Random,
}

/// `[robot.noise]`, or a spawn group's `noise` table, which overrides it key by key.
/// Every key is optional; an absent key is off (or, in a spawn group, inherited).
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct NoiseSection {
    /// Standard deviation of the Gaussian range error (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_sigma: Option<f64>,
    /// Standard deviation of the range error per metre of range.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_sigma_rel: Option<f64>,
    /// Standard deviation of the Gaussian bearing error (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bearing_sigma_deg: Option<f64>,
    /// Probability that an obstacle in range is sensed at a step (exact sensor).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub detection_probability: Option<f64>,
    /// Standard deviation of each robot's constant range bias (m) (exact sensor).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub range_bias_sigma: Option<f64>,
    /// Standard deviation of the Gaussian error of each measured velocity component (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_sigma: Option<f64>,
    /// Standard deviation of each robot's initial velocity bias, per component (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_bias_sigma: Option<f64>,
    /// Diffusion rate of the velocity bias's random walk (m/s per square root of s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_bias_walk: Option<f64>,
    /// Standard deviation of the per-step force factor around 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_factor_sigma: Option<f64>,
    /// Standard deviation of each robot's constant force bias, per component (N).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_bias_sigma: Option<f64>,
    /// Steps by which percepts reach the controller late (read as a signed integer so
    /// that a negative count gets its own message).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latency_steps: Option<i64>,
}

/// `[controller]`: Eqs. (1), (2), (40).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ControllerSection {
    /// Velocity gain `k` (1/s).
    pub k: f64,
    /// Repulsion gain `k_R`.
    pub k_r: f64,
    /// Potential shape parameter `p`.
    pub p: f64,
    /// Desired velocity (m/s).
    #[serde(deserialize_with = "pair")]
    pub v_des: [f64; 2],
    /// `gradient` (default, the derivative of Eq. 1) or `as-printed` (Eq. 3 as typeset).
    #[serde(default)]
    pub force_law: ForceLaw,
    /// Also sense other robots as disk obstacles.
    #[serde(default)]
    pub avoid_robots: bool,
    /// Saturation of `|m u|` (N); off when absent.
    #[serde(default)]
    pub max_force: Option<f64>,
    /// Speed limit (m/s) enforced through the force; off when absent.
    #[serde(default)]
    pub max_speed: Option<f64>,
    /// The control law: `paper` (default), `social_force`, `orca` or `cbf`.
    #[serde(default, skip_serializing_if = "ControllerLaw::is_paper")]
    pub law: ControllerLaw,
    /// `[controller.social_force]`: the social force's parameters (read under any law, so
    /// a campaign can sweep `law` over one file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub social_force: Option<SocialForceSection>,
    /// `[controller.orca]`: ORCA's parameters (read under any law).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orca: Option<OrcaSection>,
    /// `[controller.cbf]`: the safety-barrier law's parameters (read under any law).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cbf: Option<CbfSection>,
}

/// `[controller.cbf]`; every key optional, defaults in [`super::CbfParams`].
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CbfSection {
    /// Acceleration bound (m/s^2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_acceleration: Option<f64>,
    /// Gap the barrier keeps (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub safety_distance: Option<f64>,
    /// Class-K gain.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
}

/// `[controller.orca]`; every key optional, defaults in [`super::OrcaParams`].
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OrcaSection {
    /// Neighbour distance, centre to centre (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub neighbor_dist: Option<f64>,
    /// Neighbours considered.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_neighbors: Option<i64>,
    /// Robot time horizon (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_horizon: Option<f64>,
    /// Obstacle time horizon (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_horizon_obst: Option<f64>,
    /// Largest speed ORCA chooses (m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<f64>,
    /// Time constant of the force that tracks ORCA's velocity (s); the time step when
    /// absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking_time: Option<f64>,
    /// How circles constrain the velocity: `cone` (default) or `half_plane`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circle_obstacles: Option<String>,
    /// How the other shapes constrain the velocity: `edges` (default) or `half_plane`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon_obstacles: Option<String>,
}

/// `[controller.social_force]`; every key optional, defaults in
/// [`super::SocialForceParams`].
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SocialForceSection {
    /// Relaxation time (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau: Option<f64>,
    /// Robot-robot strength (m/s^2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a: Option<f64>,
    /// Robot-robot range (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b: Option<f64>,
    /// Robot-obstacle strength (m/s^2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub a_obstacle: Option<f64>,
    /// Robot-obstacle range (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub b_obstacle: Option<f64>,
}

/// One `[[robots]]` entry.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RobotEntry {
    /// Initial position (m).
    #[serde(deserialize_with = "pair")]
    pub position: [f64; 2],
    /// Initial velocity (m/s), default zero.
    #[serde(default, deserialize_with = "pair")]
    pub velocity: [f64; 2],
    /// The robot's goal (m); the last of its waypoints when it has `waypoints` too.
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub goal: Option<[f64; 2]>,
    /// Goals visited in order before `goal` (m), each `[x, y]`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub waypoints: Vec<Vec<f64>>,
    /// Start the waypoints over after the last one, for ever (a patrol).
    #[serde(default, rename = "loop", skip_serializing_if = "std::ops::Not::not")]
    pub looping: bool,
    /// This robot's constant desired velocity (m/s), replacing `[controller] v_des`.
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub v_des: Option<[f64; 2]>,
    /// Initial heading of a differential-drive robot (rad); the direction of `velocity`
    /// (or 0 at rest) when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<f64>,
    /// This robot's radius (m), replacing `[robot] radius`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// Mass (kg), replacing `[robot] mass` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Sensing range (m), replacing `[robot] sensing_range` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensing_range: Option<f64>,
    /// Velocity gain, replacing `[controller] k` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// Repulsion gain, replacing `[controller] k_r` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_r: Option<f64>,
    /// Potential shape, replacing `[controller] p` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p: Option<f64>,
    /// Speed limit (m/s), replacing `[controller] max_speed` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<f64>,
    /// Force limit (N), replacing `[controller] max_force` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_force: Option<f64>,
    /// The group these robots belong to; entries naming the same group must resolve to
    /// the same values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// A robot preset for these robots (`[robot] preset`'s names), filling their radius,
    /// mass, kinematics and wheel keys where the entry leaves them out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Kinematics of these robots, replacing `[robot] kinematics`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<String>,
    /// Wheel base (m), replacing `[robot] wheel_base` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_base: Option<f64>,
    /// Largest wheel speed (m/s), replacing `[robot] max_wheel_speed` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_speed: Option<f64>,
    /// Largest wheel acceleration (m/s^2), replacing `[robot] max_wheel_acceleration`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_acceleration: Option<f64>,
    /// Hand-point look-ahead (m), replacing `[robot] look_ahead` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub look_ahead: Option<f64>,
}

/// One `[[spawn]]` group.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SpawnEntry {
    /// `grid`, `random`, `disk` or `ring`.
    pub kind: SpawnKind,
    /// Number of robots.
    pub count: usize,
    /// Smallest centre-to-centre distance between spawned robots (m).
    pub min_spacing: f64,
    /// Region corner with the smallest coordinates (`grid`, `random`).
    #[serde(default, deserialize_with = "optional_pair")]
    pub min: Option<[f64; 2]>,
    /// Region corner with the largest coordinates (`grid`, `random`).
    #[serde(default, deserialize_with = "optional_pair")]
    pub max: Option<[f64; 2]>,
    /// Disk or circle centre (`disk`, `ring`).
    #[serde(default, deserialize_with = "optional_pair")]
    pub center: Option<[f64; 2]>,
    /// Disk or circle radius (`disk`, `ring`).
    #[serde(default)]
    pub radius: Option<f64>,
    /// Initial velocity of every robot in the group (m/s), default zero.
    #[serde(default, deserialize_with = "pair")]
    pub velocity: [f64; 2],
    /// Adds a random velocity of uniform direction and speed in `[0, random_speed]`.
    #[serde(default)]
    pub random_speed: f64,
    /// Uniform random offset of each grid point, at most this in x and y (m) (`grid`).
    #[serde(default)]
    pub jitter: f64,
    /// This group's noise: keys given here replace `[robot.noise]`'s for its robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise: Option<NoiseSection>,
    /// The rule that gives each robot of the group a goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<super::goal_schema::GoalRuleEntry>,
    /// The group's constant desired velocity (m/s), replacing `[controller] v_des`.
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub v_des: Option<[f64; 2]>,
    /// The radius (m) of this group's robots, replacing `[robot] radius` (`radius` is
    /// the disk spawn's region).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot_radius: Option<f64>,
    /// Mass (kg), replacing `[robot] mass` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Sensing range (m), replacing `[robot] sensing_range` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensing_range: Option<f64>,
    /// Velocity gain, replacing `[controller] k` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k: Option<f64>,
    /// Repulsion gain, replacing `[controller] k_r` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub k_r: Option<f64>,
    /// Potential shape, replacing `[controller] p` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p: Option<f64>,
    /// Speed limit (m/s), replacing `[controller] max_speed` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<f64>,
    /// Force limit (N), replacing `[controller] max_force` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_force: Option<f64>,
    /// The group these robots belong to; entries naming the same group must resolve to
    /// the same values.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// A robot preset for these robots (`[robot] preset`'s names), filling their radius,
    /// mass, kinematics and wheel keys where the entry leaves them out.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Kinematics of these robots, replacing `[robot] kinematics`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<String>,
    /// Wheel base (m), replacing `[robot] wheel_base` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_base: Option<f64>,
    /// Largest wheel speed (m/s), replacing `[robot] max_wheel_speed` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_speed: Option<f64>,
    /// Largest wheel acceleration (m/s^2), replacing `[robot] max_wheel_acceleration`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wheel_acceleration: Option<f64>,
    /// Hand-point look-ahead (m), replacing `[robot] look_ahead` for these robots.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub look_ahead: Option<f64>,
}

/// How a spawn group places its robots.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum SpawnKind {
    /// A regular grid filling the region.
    Grid,
    /// Uniform random in the rectangle, rejecting points closer than `min_spacing`.
    Random,
    /// Uniform random in a disk, rejecting points closer than `min_spacing`.
    Disk,
    /// Evenly on a circle, the first robot on its +x side, counter-clockwise.
    Ring,
}

/// One `[[obstacles]]` entry.
///
/// Read through [`ObstacleFields`] rather than as an internally tagged enum: serde
/// buffers a tagged enum's table before picking the variant, which loses the position of
/// a wrong-typed or unknown key, so errors could only point at the `[[obstacles]]` line.
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(tag = "shape", rename_all = "lowercase")]
pub enum ObstacleEntry {
    /// A circle.
    Circle {
        /// Centre (m).
        center: [f64; 2],
        /// Radius (m).
        radius: f64,
    },
    /// An ellipse.
    Ellipse {
        /// Centre (m).
        center: [f64; 2],
        /// Semi-axes `[a, b]` along the rotated x and y axes (m).
        semi_axes: [f64; 2],
        /// Counter-clockwise rotation (degrees), default 0.
        rotation_deg: f64,
    },
    /// A superellipse `|x/a|^n + |y/b|^n = 1`.
    Superellipse {
        /// Centre (m).
        center: [f64; 2],
        /// Semi-axes `[a, b]` (m).
        semi_axes: [f64; 2],
        /// Exponent `n > 1`.
        exponent: f64,
        /// Counter-clockwise rotation (degrees), default 0.
        rotation_deg: f64,
    },
    /// A rectangle.
    Box {
        /// Centre (m).
        center: [f64; 2],
        /// Side lengths `[w, h]` along the rotated x and y axes (m).
        size: [f64; 2],
        /// Counter-clockwise rotation (degrees), default 0.
        rotation_deg: f64,
    },
    /// A segment of a thickness: a capsule (round ends).
    Segment {
        /// One end of the core segment (m).
        from: [f64; 2],
        /// The other end (m).
        to: [f64; 2],
        /// Full thickness (m): the shape is every point within `thickness / 2` of the
        /// segment.
        thickness: f64,
    },
    /// A convex polygon.
    Polygon {
        /// Vertices `[x, y]` in order, either winding (m); each checked for length 2
        /// when the scenario is validated.
        vertices: Vec<Vec<f64>>,
    },
}

/// The shape names of `[[obstacles]] shape`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ShapeKind {
    /// `circle`: `center`, `radius`.
    Circle,
    /// `ellipse`: `center`, `semi_axes`, optional `rotation_deg`.
    Ellipse,
    /// `superellipse`: `center`, `semi_axes`, `exponent`, optional `rotation_deg`.
    Superellipse,
    /// `box`: `center`, `size`, optional `rotation_deg`.
    Box,
    /// `segment`: `from`, `to`, `thickness`.
    Segment,
    /// `polygon`: `vertices`.
    Polygon,
}

/// Every key any obstacle shape takes; [`ObstacleEntry`] checks which belong to the
/// chosen shape.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFields {
    /// `circle`, `ellipse` or `superellipse`.
    pub shape: ShapeKind,
    /// Centre (m).
    #[serde(default, deserialize_with = "optional_pair")]
    pub center: Option<[f64; 2]>,
    /// Circle radius (m).
    #[serde(default)]
    pub radius: Option<f64>,
    /// Ellipse and superellipse semi-axes (m).
    #[serde(default, deserialize_with = "optional_pair")]
    pub semi_axes: Option<[f64; 2]>,
    /// Superellipse exponent.
    #[serde(default)]
    pub exponent: Option<f64>,
    /// Ellipse, superellipse and box rotation (degrees).
    #[serde(default)]
    pub rotation_deg: Option<f64>,
    /// Box side lengths (m).
    #[serde(default, deserialize_with = "optional_pair")]
    pub size: Option<[f64; 2]>,
    /// Segment start (m).
    #[serde(default, deserialize_with = "optional_pair")]
    pub from: Option<[f64; 2]>,
    /// Segment end (m).
    #[serde(default, deserialize_with = "optional_pair")]
    pub to: Option<[f64; 2]>,
    /// Segment thickness (m).
    #[serde(default)]
    pub thickness: Option<f64>,
    /// Polygon vertices (m).
    #[serde(default)]
    pub vertices: Option<Vec<Vec<f64>>>,
}

impl TryFrom<ObstacleFields> for ObstacleEntry {
    type Error = String;

    fn try_from(fields: ObstacleFields) -> Result<Self, String> {
        let (name, takes): (&str, &[&str]) = match fields.shape {
            ShapeKind::Circle => ("circle", &["center", "radius"]),
            ShapeKind::Ellipse => ("ellipse", &["center", "semi_axes", "rotation_deg"]),
            ShapeKind::Superellipse => (
                "superellipse",
                &["center", "semi_axes", "exponent", "rotation_deg"],
            ),
            ShapeKind::Box => ("box", &["center", "size", "rotation_deg"]),
            ShapeKind::Segment => ("segment", &["from", "to", "thickness"]),
            ShapeKind::Polygon => ("polygon", &["vertices"]),
        };
        let present = [
            ("center", fields.center.is_some()),
            ("size", fields.size.is_some()),
            ("from", fields.from.is_some()),
            ("to", fields.to.is_some()),
            ("thickness", fields.thickness.is_some()),
            ("vertices", fields.vertices.is_some()),
            ("radius", fields.radius.is_some()),
            ("semi_axes", fields.semi_axes.is_some()),
            ("exponent", fields.exponent.is_some()),
            ("rotation_deg", fields.rotation_deg.is_some()),
        ];
        let expected = || {
            takes
                .iter()
                .map(|k| format!("`{k}`"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        if let Some((key, _)) = present
            .iter()
            .find(|(key, set)| *set && !takes.contains(key))
        {
            return Err(format!(
                "unknown field `{key}` for shape `{name}`, expected {}",
                expected()
            ));
        }
        let missing = |key: &str| {
            format!(
                "missing field `{key}` (shape `{name}` takes {})",
                expected()
            )
        };
        let center = || fields.center.ok_or_else(|| missing("center"));
        let rotation_deg = fields.rotation_deg.unwrap_or(0.0);
        Ok(match fields.shape {
            ShapeKind::Box => ObstacleEntry::Box {
                center: center()?,
                size: fields.size.ok_or_else(|| missing("size"))?,
                rotation_deg,
            },
            ShapeKind::Segment => ObstacleEntry::Segment {
                from: fields.from.ok_or_else(|| missing("from"))?,
                to: fields.to.ok_or_else(|| missing("to"))?,
                thickness: fields.thickness.ok_or_else(|| missing("thickness"))?,
            },
            ShapeKind::Polygon => ObstacleEntry::Polygon {
                vertices: fields.vertices.clone().ok_or_else(|| missing("vertices"))?,
            },
            ShapeKind::Circle => ObstacleEntry::Circle {
                center: center()?,
                radius: fields.radius.ok_or_else(|| missing("radius"))?,
            },
            ShapeKind::Ellipse => ObstacleEntry::Ellipse {
                center: center()?,
                semi_axes: fields.semi_axes.ok_or_else(|| missing("semi_axes"))?,
                rotation_deg,
            },
            ShapeKind::Superellipse => ObstacleEntry::Superellipse {
                center: center()?,
                semi_axes: fields.semi_axes.ok_or_else(|| missing("semi_axes"))?,
                exponent: fields.exponent.ok_or_else(|| missing("exponent"))?,
                rotation_deg,
            },
        })
    }
}

impl<'de> Deserialize<'de> for ObstacleEntry {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        // The shape check runs inside the table's visitor, not after it (as
        // `#[serde(try_from)]` would), so toml attributes its errors to this table rather
        // than to the first `[[obstacles]]`.
        struct EntryVisitor;
        impl<'de> Visitor<'de> for EntryVisitor {
            type Value = ObstacleEntry;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an obstacle table with a `shape` key")
            }

            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<ObstacleEntry, A::Error> {
                let fields = ObstacleFields::deserialize(MapAccessDeserializer::new(map))?;
                ObstacleEntry::try_from(fields).map_err(A::Error::custom)
            }
        }
        deserializer.deserialize_map(EntryVisitor)
    }
}

/// One `[[obstacle_field]]`: a Poisson-disk field of random circles, ellipses and
/// superellipses, with a guaranteed smallest gap between obstacle boundaries.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFieldEntry {
    /// Corner of the region of obstacle centres with the smallest coordinates (m).
    #[serde(deserialize_with = "pair")]
    pub min: [f64; 2],
    /// Corner of the region with the largest coordinates (m).
    #[serde(deserialize_with = "pair")]
    pub max: [f64; 2],
    /// Number of obstacles; give this or `density`.
    #[serde(default)]
    pub count: Option<usize>,
    /// Obstacles per square metre of the region; give this or `count`.
    #[serde(default)]
    pub density: Option<f64>,
    /// Smallest boundary-to-boundary gap to every obstacle placed before (m).
    pub min_gap: f64,
    /// The shapes drawn from, each equally likely; list one twice to weight it.
    #[serde(default = "default_field_shapes")]
    pub shapes: Vec<ShapeKind>,
    /// Range of the circle radius and of the larger semi-axis of the other shapes (m).
    #[serde(deserialize_with = "pair")]
    pub size: [f64; 2],
    /// Range of the ratio of the smaller to the larger semi-axis.
    #[serde(default = "default_field_aspect", deserialize_with = "pair")]
    pub aspect: [f64; 2],
    /// Range of the superellipse exponent.
    #[serde(default = "default_field_exponent", deserialize_with = "pair")]
    pub exponent: [f64; 2],
    /// Range of the number of polygon sides.
    #[serde(default = "default_field_sides")]
    pub sides: [usize; 2],
}

/// `[arena]`: walls that enclose the world.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ArenaSection {
    /// The arena's form; only `box` so far.
    pub kind: ArenaKind,
    /// Corner of the free space with the smallest coordinates: where the inner faces of
    /// the left and bottom walls meet (m).
    #[serde(deserialize_with = "pair")]
    pub min: [f64; 2],
    /// Corner of the free space with the largest coordinates (m).
    #[serde(deserialize_with = "pair")]
    pub max: [f64; 2],
    /// Thickness of every wall (m).
    #[serde(default = "default_wall_thickness")]
    pub wall_thickness: f64,
}

/// The forms of `[arena] kind`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ArenaKind {
    /// Four straight walls around an axis-aligned rectangle.
    Box,
}

/// `[output]`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OutputSection {
    /// Write the trajectory record; `false` keeps only the summary and events.
    #[serde(default = "default_true")]
    pub trajectory: bool,
    /// Simulated seconds between checkpoints (`checkpoint.bin`, for `run --resume`);
    /// none without the key.
    #[serde(default)]
    pub checkpoint_every: Option<f64>,
    /// File format of the trajectory and event records; `--format` replaces it.
    #[serde(default)]
    pub format: crate::model::RecordFormat,
}

impl Default for OutputSection {
    fn default() -> Self {
        Self {
            trajectory: true,
            checkpoint_every: None,
            format: crate::model::RecordFormat::default(),
        }
    }
}

fn default_field_shapes() -> Vec<ShapeKind> {
    vec![
        ShapeKind::Circle,
        ShapeKind::Ellipse,
        ShapeKind::Superellipse,
    ]
}
fn default_field_aspect() -> [f64; 2] {
    [0.5, 1.0]
}
fn default_field_sides() -> [usize; 2] {
    [3, 8]
}
fn default_field_exponent() -> [f64; 2] {
    [2.5, 5.0]
}
fn default_wall_thickness() -> f64 {
    0.2
}
fn default_record_every() -> u64 {
    10
}
fn default_collider_tolerance() -> f64 {
    5e-4
}
fn default_substeps() -> usize {
    1
}
fn default_true() -> bool {
    true
}
fn default_trap_time() -> f64 {
    20.0
}
fn default_sensing_range() -> f64 {
    0.5
}

/// The per-group keys of one `[[robots]]` or `[[spawn]]` entry, read the same way for
/// both. The two entries list the keys themselves rather than `#[serde(flatten)]` one
/// shared struct: serde does not support `flatten` with `deny_unknown_fields`, and a
/// flattened field loses the span that file:line:column errors point at.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GroupKeys<'a> {
    /// The key of the radius: `radius` on `[[robots]]`, `robot_radius` on `[[spawn]]`.
    pub radius_key: &'static str,
    /// Robot radius (m).
    pub radius: Option<f64>,
    /// Mass (kg).
    pub mass: Option<f64>,
    /// Sensing range (m).
    pub sensing_range: Option<f64>,
    /// Velocity gain.
    pub k: Option<f64>,
    /// Repulsion gain.
    pub k_r: Option<f64>,
    /// Potential shape.
    pub p: Option<f64>,
    /// Speed limit (m/s).
    pub max_speed: Option<f64>,
    /// Force limit (N).
    pub max_force: Option<f64>,
    /// The group's name.
    pub group: Option<&'a str>,
    /// The preset and kinematics keys.
    pub drive: DriveKeys<'a>,
}

/// The keys that choose how robots move: a preset, `kinematics` and the wheel keys, as
/// `[robot]` or one group gives them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DriveKeys<'a> {
    /// `preset`.
    pub preset: Option<&'a str>,
    /// `kinematics`.
    pub kinematics: Option<&'a str>,
    /// `wheel_base` (m).
    pub wheel_base: Option<f64>,
    /// `max_wheel_speed` (m/s).
    pub max_wheel_speed: Option<f64>,
    /// `max_wheel_acceleration` (m/s^2).
    pub max_wheel_acceleration: Option<f64>,
    /// `look_ahead` (m).
    pub look_ahead: Option<f64>,
}

impl DriveKeys<'_> {
    /// Whether any of the keys is given.
    pub fn any(&self) -> bool {
        self.preset.is_some()
            || self.kinematics.is_some()
            || self.wheel_keys().any(|(_, v)| v.is_some())
    }

    /// The wheel keys by name, given or not.
    pub fn wheel_keys(&self) -> impl Iterator<Item = (&'static str, Option<f64>)> {
        [
            ("wheel_base", self.wheel_base),
            ("max_wheel_speed", self.max_wheel_speed),
            ("max_wheel_acceleration", self.max_wheel_acceleration),
            ("look_ahead", self.look_ahead),
        ]
        .into_iter()
    }
}

impl GroupKeys<'_> {
    /// Whether the entry sets any body or gain of its own.
    pub fn overrides_any(&self) -> bool {
        [
            self.radius,
            self.mass,
            self.sensing_range,
            self.k,
            self.k_r,
            self.p,
            self.max_speed,
            self.max_force,
        ]
        .iter()
        .any(Option::is_some)
            || self.drive.any()
    }
}

impl RobotEntry {
    /// This entry's per-group keys.
    pub fn group_keys(&self) -> GroupKeys<'_> {
        GroupKeys {
            radius_key: "radius",
            radius: self.radius,
            mass: self.mass,
            sensing_range: self.sensing_range,
            k: self.k,
            k_r: self.k_r,
            p: self.p,
            max_speed: self.max_speed,
            max_force: self.max_force,
            group: self.group.as_deref(),
            drive: DriveKeys {
                preset: self.preset.as_deref(),
                kinematics: self.kinematics.as_deref(),
                wheel_base: self.wheel_base,
                max_wheel_speed: self.max_wheel_speed,
                max_wheel_acceleration: self.max_wheel_acceleration,
                look_ahead: self.look_ahead,
            },
        }
    }
}

impl SpawnEntry {
    /// This group's per-group keys.
    pub fn group_keys(&self) -> GroupKeys<'_> {
        GroupKeys {
            radius_key: "robot_radius",
            radius: self.robot_radius,
            mass: self.mass,
            sensing_range: self.sensing_range,
            k: self.k,
            k_r: self.k_r,
            p: self.p,
            max_speed: self.max_speed,
            max_force: self.max_force,
            group: self.group.as_deref(),
            drive: DriveKeys {
                preset: self.preset.as_deref(),
                kinematics: self.kinematics.as_deref(),
                wheel_base: self.wheel_base,
                max_wheel_speed: self.max_wheel_speed,
                max_wheel_acceleration: self.max_wheel_acceleration,
                look_ahead: self.look_ahead,
            },
        }
    }
}
