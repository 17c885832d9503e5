//! Which robots the engine must step: those a contact could reach this step.

use glam::DVec2;
use swarmsim_api::NeighborGrid;

/// The per-robot state the physics stage keeps for every robot, in the engine or not.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RobotState {
    /// Position (m).
    pub position: DVec2,
    /// Velocity (m/s).
    pub velocity: DVec2,
    /// The force for the coming step (N).
    pub force: DVec2,
    /// Smallest exact gap to an obstacle sensed at the start of the step (m).
    pub nearest_obstacle: f64,
    /// Smallest rim-to-rim gap to a sensed robot at the start of the step (m).
    pub nearest_robot: f64,
    /// Steps in a row the robot has been in the engine without needing it.
    pub idle_steps: u32,
    /// Whether the engine holds a body for the robot.
    pub in_engine: bool,
    /// Robots that may turn (welded to a payload) always stay in the engine.
    pub rotation_locked: bool,
    /// The robot has left the world (`[goals] on_arrival = "remove"`): its body stays
    /// disabled and its state frozen, and no pass moves it again.
    pub removed: bool,
    /// The robot's body: its index among the distinct [`BodyParams`] of the world. Kept
    /// out of this state, which every pass over the robots streams through.
    pub body: u32,
}

/// A robot body as the physics stage needs it: one per distinct radius and mass, shared
/// by every robot of that body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyParams {
    /// Radius (m).
    pub radius: f64,
    /// Mass (kg).
    pub mass: f64,
    /// The engine's inverse mass of the body, per axis (1/kg).
    pub inverse_mass: DVec2,
}

/// How far the proximity gaps of [`RobotState`] are complete: every obstacle, and every
/// other robot, whose gap is at most the range counts in them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProximityCoverage {
    /// For obstacles (m).
    pub obstacles: f64,
    /// For other robots (m); 0 when robot gaps are not measured.
    pub robots: f64,
}

/// The rule that sends a robot to the engine.
///
/// The engine changes a robot's motion only through a contact constraint or a CCD sweep,
/// and it builds both from the state at the start of the step: a contact needs a manifold
/// point, which exists only within the prediction distance, and a sweep stops only on an
/// obstacle the robot's step would reach. A robot farther than that from every collider
/// moves exactly as a free body, `v += (F / m) dt; x += v dt`, so it needs no engine body.
/// The distances below add a safety margin to both bounds; staying longer in the engine is
/// never wrong, only slower.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineMembership {
    /// The engine's contact prediction distance (m).
    pub prediction: f64,
    /// The largest distance of a contact polygon outside its true shape (m).
    pub collider_deviation: f64,
    /// The largest robot radius (m).
    pub robot_radius: f64,
    /// Whether robots collide with each other.
    pub robot_contacts: bool,
    /// What sensing measured.
    pub coverage: ProximityCoverage,
    /// Step (s).
    pub dt: f64,
    /// Engine substeps per step.
    pub substeps: usize,
}

impl EngineMembership {
    /// Added to every bound: far above rounding, far below the sensing range (m).
    pub const SAFETY_MARGIN: f64 = 0.01;

    /// The rim-to-rim distance within which another robot sends a robot to the engine
    /// (m), for an engine with contact prediction distance `prediction`.
    pub fn robot_reach(prediction: f64) -> f64 {
        prediction + Self::SAFETY_MARGIN
    }

    /// A robot leaves the engine after this many steps in a row without needing it, so one
    /// that hovers at the bound is not moved in and out every step.
    pub const RELEASE_AFTER_STEPS: u32 = 16;

    /// The velocity and position after one free step: exactly the engine's arithmetic for
    /// a body without contacts. Each of the `substeps` substeps of `h = dt / substeps` adds
    /// the same increment, force times inverse mass times `h`, to the velocity, then velocity
    /// times `h` to the position.
    pub fn free_step(&self, state: &RobotState, body: &BodyParams) -> (DVec2, DVec2) {
        let h = self.dt / self.substeps as f64;
        let increment = state.force * body.inverse_mass * h;
        let (mut velocity, mut position) = (state.velocity, state.position);
        for _ in 0..self.substeps {
            velocity += increment;
            position += velocity * h;
        }
        (velocity, position)
    }

    /// Whether the engine must step robot `id` (of body `body`) this step.
    // Called once per robot per step from another module; inlined there whichever code
    // unit the compiler puts each in.
    #[inline]
    pub fn needs_engine(
        &self,
        id: u32,
        state: &RobotState,
        body: &BodyParams,
        grid: &NeighborGrid,
    ) -> bool {
        if !state.rotation_locked {
            return true;
        }
        // The velocity changes linearly over the substeps, so the larger end bounds it.
        let (velocity, _) = self.free_step(state, body);
        let motion = velocity.length().max(state.velocity.length()) * self.dt;
        let obstacle_bound =
            self.prediction + self.collider_deviation + motion + Self::SAFETY_MARGIN;
        // Written as "is clearly beyond", so that a NaN anywhere sends the robot to the
        // engine too.
        let beyond = |gap: f64, bound: f64| gap > bound;
        if !beyond(self.coverage.obstacles, obstacle_bound)
            || !beyond(state.nearest_obstacle, obstacle_bound)
        {
            return true;
        }
        if !self.robot_contacts {
            return false;
        }
        let robot_bound = Self::robot_reach(self.prediction);
        // Gaps up to the coverage count in `nearest_robot`, so a coverage that reaches the
        // bound (robots that do not avoid each other are measured exactly to the contact
        // reach) answers without a second grid query.
        if self.coverage.robots >= robot_bound {
            return !beyond(state.nearest_robot, robot_bound);
        }
        let mut near = false;
        grid.for_each_within(
            state.position,
            // Its own rim to the largest other robot's (`2r` when all are alike).
            body.radius + self.robot_radius + robot_bound,
            |other| {
                near |= other != id;
            },
        );
        near
    }
}
