//! Read-only access to the obstacles' exact geometry, for plugins that sense on their own.

use std::sync::Arc;

use bevy_ecs::prelude::Resource;
use glam::DVec2;

/// Exact projections onto obstacle boundaries.
pub trait ObstacleField: Send + Sync {
    /// Calls `visit(index, closest boundary point, signed distance)` for every obstacle
    /// whose boundary may be within `reach` of `point` (a superset: check the distance).
    /// The signed distance is negative inside.
    fn for_each_near(&self, point: DVec2, reach: f64, visit: &mut dyn FnMut(u32, DVec2, f64));
}

/// The scenario's obstacles, shared with plugins.
#[derive(Resource, Clone)]
pub struct Obstacles(pub Arc<dyn ObstacleField>);
