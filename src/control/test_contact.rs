//! A sensed contact built from its gap and direction, for the laws' unit tests.

use glam::DVec2;
use swarmsim_api::{ContactSource, SensedContact};

/// A contact at `gap` whose unit direction (from the contact to the robot) is
/// `direction`, for a robot of radius 0.1 m.
pub(super) fn contact(gap: f64, direction: DVec2, source: ContactSource) -> SensedContact {
    SensedContact {
        collision_vector: direction * (gap + 0.1),
        gap,
        source,
    }
}
