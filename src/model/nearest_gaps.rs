//! The smallest gaps a robot sensed this step, kept for the physics stage.

use bevy_ecs::prelude::Component;
use swarmsim_api::{ContactSource, SensedContact};

/// The smallest exact gap to an obstacle and to another robot among this step's contacts
/// (infinite when none was sensed).
///
/// The engine needs only robots near a contact; sensing has already measured every gap
/// within the sensing range, so the physics stage reads them here instead of measuring
/// again.
#[derive(Component, Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NearestGaps {
    /// Smallest gap to an obstacle (m).
    pub obstacle: f64,
    /// Smallest rim-to-rim gap to another robot (m): among the sensed ones, or, when
    /// robots are not sensed, among those within the contact reach.
    pub robot: f64,
}

impl Default for NearestGaps {
    fn default() -> Self {
        Self {
            obstacle: f64::INFINITY,
            robot: f64::INFINITY,
        }
    }
}

impl NearestGaps {
    /// The smallest gaps among `contacts`.
    pub fn of(contacts: &[SensedContact]) -> Self {
        let mut gaps = Self::default();
        for c in contacts {
            match c.source {
                ContactSource::Obstacle(_) => gaps.obstacle = gaps.obstacle.min(c.gap),
                ContactSource::Robot(_) => gaps.robot = gaps.robot.min(c.gap),
            }
        }
        gaps
    }
}
