//! Pixel sizes of the figures; PNG and SVG outputs have exactly these dimensions.

/// `trajectory.png`: paths over the obstacles.
pub const TRAJECTORY_SIZE: (u32, u32) = (1200, 900);
/// `velocity.png`: vx and vy against time, one panel each.
pub const VELOCITY_SIZE: (u32, u32) = (1200, 800);
/// `gap.png`: gap to the closest obstacle against time.
pub const GAP_SIZE: (u32, u32) = (1200, 600);
/// `density.png`: four density snapshots of a swarm.
pub const DENSITY_SIZE: (u32, u32) = (1400, 1200);
/// `collisions.png`: cumulative collision count against time.
pub const COLLISIONS_SIZE: (u32, u32) = (1200, 600);
/// `arrivals.png`.
pub const ARRIVALS_SIZE: (u32, u32) = (1200, 600);
