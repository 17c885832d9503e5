//! `summary.json`: what a run did, in numbers.

use serde::Serialize;

/// Collisions by kind.
#[derive(Serialize, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CollisionCounts {
    /// Robot-obstacle collisions.
    pub robot_obstacle: u64,
    /// Robot-robot collisions (each pair once).
    pub robot_robot: u64,
    /// Payload-obstacle collisions (engine contacts only; absent without payloads).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub payload_obstacle: Option<u64>,
    /// Collisions of robots with payloads they are not jointed to (absent without payloads).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robot_payload: Option<u64>,
}

/// A robot that stopped making progress without converging.
#[derive(Serialize, Clone, Copy, Debug, PartialEq)]
pub struct TrappedRobot {
    /// Robot id.
    pub robot: u32,
    /// Final position x (m).
    pub x: f64,
    /// Final position y (m).
    pub y: f64,
    /// Net displacement over the trap window (m).
    pub displacement: f64,
}

/// The trapped robots.
#[derive(Serialize, Clone, Debug, Default, PartialEq)]
pub struct TrappedReport {
    /// How many.
    pub count: usize,
    /// Window used (s).
    pub window_s: f64,
    /// Displacement below which a non-converged robot counts as trapped (m): `trap_speed`
    /// times the window. Without `trap_speed` in the file, each robot is judged against 1%
    /// of its own final desired speed times the window; this value is that of
    /// `[controller] v_des`.
    pub threshold_m: f64,
    /// Each trapped robot, by id.
    pub robots: Vec<TrappedRobot>,
}

/// How a run ended.
#[derive(Serialize, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum RunStatus {
    /// Every step ran.
    #[default]
    Completed,
    /// A signal stopped the run at a step boundary; `sim_time` is the time reached.
    Interrupted,
    /// The run has not reached its duration yet (a simulation stepped from Python, asked
    /// for its summary between steps).
    Running,
}

/// The arena of a run, as `summary.json` records it.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct ArenaRecord {
    /// `box`.
    pub kind: &'static str,
    /// Corner of the free space with the smallest coordinates (m).
    pub min: [f64; 2],
    /// Corner of the free space with the largest coordinates (m).
    pub max: [f64; 2],
    /// Wall thickness (m).
    pub wall_thickness: f64,
    /// Obstacle indices of the walls: bottom, right, top, left.
    pub walls: [u32; 4],
}

/// Everything `summary.json` holds.
#[derive(Serialize, Clone, Debug, Default, PartialEq)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// `completed`, or `interrupted` when a signal stopped the run early.
    pub status: RunStatus,
    /// The signal that interrupted the run (`SIGINT`, `SIGTERM`); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interrupted_by: Option<String>,
    /// The scenario's warnings, as `swarmsim check` gives them (run-time subset).
    pub warnings: Vec<super::check_warning::CheckWarning>,
    /// Number of robots.
    pub robots: usize,
    /// Number of obstacles (arena walls included).
    pub obstacles: usize,
    /// The arena; absent when the world is open.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arena: Option<ArenaRecord>,
    /// Steps run.
    pub steps: u64,
    /// Time step (s).
    pub dt: f64,
    /// Simulated time (s).
    pub sim_time: f64,
    /// Wall-clock time of the step loop (s).
    pub wall_time_s: f64,
    /// `robots * steps / wall_time_s`.
    pub robot_steps_per_s: f64,
    /// Worker threads.
    pub threads: usize,
    /// The force law used.
    pub force_law: String,
    /// Collisions from engine contacts (manifold distance <= 0).
    pub collisions: CollisionCounts,
    /// Collisions from exact geometry (gap <= 0), counted when they start.
    pub analytic_collisions: CollisionCounts,
    /// Smallest exact robot-obstacle gap over the run (m); null if none was ever sensed.
    pub min_gap: Option<f64>,
    /// Smallest rim-to-rim robot gap seen (m); null if no two robots were ever in range.
    pub min_robot_gap: Option<f64>,
    /// Trapped robots.
    pub trapped: TrappedReport,
    /// Robots with `|v - v_des| < 1e-3` m/s and no obstacle sensed at the end.
    pub converged: usize,
    /// Largest final `|v - v_des|` (m/s).
    pub final_velocity_error_max: f64,
    /// Changes of the closest sensed obstacle, summed over robots.
    pub switches: u64,
    /// Largest distance between a curved obstacle and its contact polygon (m).
    pub max_collider_deviation: f64,
    /// Scenario seed.
    pub seed: u64,
    /// swarmsim version.
    pub swarmsim_version: String,
    /// The scenario's `[expect]` conditions checked against this summary (absent without
    /// an `[expect]` table).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub expectations: Vec<super::expectation::ExpectationOutcome>,
    /// Sections added by plugins.
    #[serde(flatten)]
    pub extras: std::collections::BTreeMap<String, serde_json::Value>,
}
