//! Components every robot carries, shared by the core stages and by plugins.

use bevy_ecs::prelude::Component;
use glam::DVec2;

/// A disk robot. `id` is dense (0..N) and follows scenario order; output uses it.
///
/// Its radius, mass and sensing range are the run's [`RobotModel`](crate::RobotModel),
/// the same for every robot.
#[derive(Component, Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Robot {
    /// Index of the robot in output files, from 0.
    pub id: u32,
}

/// Position and velocity of a robot's centre, written back from the physics engine
/// after every step.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct Kinematics {
    /// World position (m).
    pub position: DVec2,
    /// World velocity (m/s).
    pub velocity: DVec2,
}

/// The velocity a robot regulates to (`v_des`).
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct DesiredVelocity(pub DVec2);

/// What a sensed contact is: an obstacle (by file order) or another robot (by id).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum ContactSource {
    /// Obstacle index, from 0 in scenario file order.
    Obstacle(u32),
    /// Another robot's id.
    Robot(u32),
}

/// One thing within sensing range: the paper's collision vector `d` and gap `delta`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensedContact {
    /// `d = q - q_P`, from the closest boundary point to the robot's centre (m).
    pub collision_vector: DVec2,
    /// `delta = ||d|| - r`: rim-to-boundary gap (m), `<= 0` in contact.
    pub gap: f64,
    /// What was sensed.
    pub source: ContactSource,
}

impl SensedContact {
    /// Unit vector `e_d` along the collision vector (zero if the vector is zero).
    pub fn direction(&self) -> DVec2 {
        self.collision_vector.normalize_or_zero()
    }
}

/// Everything a robot's controller may know: its own velocity and the contacts within
/// sensing range. Controllers see only this, never the world or the engine.
#[derive(Component, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Percept {
    /// The robot's own measured velocity (m/s).
    pub velocity: DVec2,
    /// Every obstacle (and, where configured, robot) whose gap is within range, ordered
    /// by source so that ties resolve the same way on every run.
    pub contacts: Vec<SensedContact>,
}

impl Percept {
    /// The contact with the smallest gap (the paper's switching rule, Eq. 40). Ties go to
    /// the earlier source, so the choice is deterministic.
    pub fn closest(&self) -> Option<&SensedContact> {
        self.contacts.iter().min_by(|a, b| by_gap_then_source(a, b))
    }

    /// The closest sensed true obstacle, ignoring robots.
    pub fn closest_obstacle(&self) -> Option<&SensedContact> {
        self.contacts
            .iter()
            .filter(|c| matches!(c.source, ContactSource::Obstacle(_)))
            .min_by(|a, b| by_gap_then_source(a, b))
    }
}

fn by_gap_then_source(a: &SensedContact, b: &SensedContact) -> std::cmp::Ordering {
    a.gap.total_cmp(&b.gap).then(a.source.cmp(&b.source))
}

/// The force (N) a robot applies this step. Cleared before `Control`; every controller
/// term adds to it; `Actuate` saturates it and hands it to the engine.
#[derive(
    Component, Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize,
)]
pub struct ForceAccumulator {
    /// Sum of the terms so far (N).
    pub force: DVec2,
}

impl ForceAccumulator {
    /// Adds a force in newtons.
    pub fn add_force(&mut self, force: DVec2) {
        self.force += force;
    }

    /// Adds an acceleration term `u` of a robot of mass `mass`, applied as the force `m u`.
    pub fn add_acceleration(&mut self, mass: f64, acceleration: DVec2) {
        self.force += mass * acceleration;
    }
}

/// Which of the paper's terms the core applies to a robot. Robots without this component
/// get both; a plugin that replaces the law for its robots inserts it.
#[derive(Component, Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct PaperTerms {
    /// `-k (v - v_des)`.
    pub regulation: bool,
    /// `-k_R phi'(delta*) e_d*` for the closest sensed contact.
    pub repulsion: bool,
}

impl Default for PaperTerms {
    fn default() -> Self {
        Self {
            regulation: true,
            repulsion: true,
        }
    }
}
