//! The desired velocity that leads a robot to its goal.

use glam::DVec2;

/// `v0` towards `goal`, shrinking linearly to zero inside `slow_radius` of it:
/// `v_des = v0 (g - x) / max(|g - x|, slow_radius)`.
///
/// Inside the slow-down disk the paper's regulation term `-k (v - v_des)` becomes a
/// critically damped pull to the goal when `k >= 4 v0 / slow_radius`, and an underdamped
/// one otherwise; it never points away from the goal. Its bound is `v0`, the bound the
/// obstacle guarantees of `swarmsim check` use.
pub fn goal_velocity(position: DVec2, goal: DVec2, v0: f64, slow_radius: f64) -> DVec2 {
    let to_goal = goal - position;
    let distance = to_goal.length();
    to_goal * (v0 / distance.max(slow_radius))
}
