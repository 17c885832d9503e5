//! One warning of `swarmsim check`: a stable kind and a sentence for people.

use serde::Serialize;

/// What a warning is about; the JSON names are stable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum WarningKind {
    /// A shape is flat (not strictly convex) at the simulator's resolution.
    NotStrictlyConvex,
    /// A boundary's curvature is zero or infinite somewhere, outside the paper's
    /// assumption of a twice differentiable boundary with finite positive radius of
    /// curvature.
    DegenerateCurvature,
    /// The sensing range does not cover the robot's stopping distance.
    StoppingDistance,
    /// The time step is too large for the stiffness near the head-on clearance.
    StiffTimeStep,
    /// Force saturation clips the repulsion that the clearance relies on.
    ForceSaturation,
    /// Assumption 2.4 fails.
    #[serde(rename = "assumption-2-4")]
    Assumption24,
    /// The scenario's `p` violates a no-trap bound.
    NoTrapBound,
    /// Robots sense each other: moving obstacles, outside the theory.
    RobotsAsObstacles,
    /// The gaps a robot reaches lie below the force law's gap floor (huge sensing range).
    FlooredRepulsion,
    /// Robots start where f64 resolves positions coarsely relative to one step.
    PositionRounding,
    /// Walls meet at a concave corner of the free space, outside the theory.
    ConcaveCorner,
    /// Range noise, range bias or beam spacing can hide the stopping distance.
    NoisyRange,
    /// Latency times speed is comparable to the head-on clearance.
    Latency,
    /// Obstacles in range go unsensed at some steps.
    MissedDetection,
    /// A goal or waypoint lies within sensing range of an obstacle.
    GoalNearObstacle,
    /// Robots seek goals: `v_des` is not constant, outside the convergence results.
    GoalsOutsideTheory,
}

/// A warning.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CheckWarning {
    /// Its kind.
    pub kind: WarningKind,
    /// What is wrong, with the numbers.
    pub message: String,
}

impl CheckWarning {
    /// A warning of `kind`.
    pub fn new(kind: WarningKind, message: impl Into<String>) -> Self {
        Self {
            kind,
            message: message.into(),
        }
    }
}
