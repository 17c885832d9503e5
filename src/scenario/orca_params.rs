//! `[controller.orca]`: ORCA's parameters and their defaults.

/// Parameters of ORCA (van den Berg et al. 2011, the RVO2 library), with RVO2's names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrcaParams {
    /// Centre-to-centre distance (m) within which other robots are neighbours; the
    /// sensing range caps it (a robot is sensed within `2 r + delta_c`).
    pub neighbor_dist: f64,
    /// How many of the nearest neighbours shape the velocity.
    pub max_neighbors: usize,
    /// Horizon (s) over which the velocity is kept collision-free with other robots.
    pub time_horizon: f64,
    /// Horizon (s) over which the velocity is kept collision-free with obstacles.
    pub time_horizon_obst: f64,
    /// Largest speed (m/s) ORCA chooses (the radius of its velocity disk).
    pub max_speed: f64,
    /// Time constant `tau` (s) with which the force tracks ORCA's velocity,
    /// `F = m (v_new - v) / tau`; `None` for the time step, which reaches `v_new` in one
    /// step as RVO2 does.
    pub tracking_time: Option<f64>,
    /// Circles as static robots, by the truncated velocity obstacle of their disk
    /// (`circle_obstacles = "cone"`), or by the supporting half-plane at the closest
    /// point as every other shape (`"half_plane"`).
    pub circle_cones: bool,
    /// Boxes, convex polygons, segments, ellipses and superellipses (the last two by their
    /// contact polygons) by RVO2's half-plane per edge, built from the polygon's vertices
    /// (`polygon_obstacles = "edges"`), or by the supporting half-plane at the closest
    /// point (`"half_plane"`).
    pub polygon_edges: bool,
}

impl Default for OrcaParams {
    /// RVO2's `examples/Circle.cpp` agent defaults (`setAgentDefaults(15, 10, 10, 10,
    /// 1.5, 2)`), not tuned to any scenario.
    fn default() -> Self {
        Self {
            neighbor_dist: 15.0,
            max_neighbors: 10,
            time_horizon: 10.0,
            time_horizon_obst: 10.0,
            max_speed: 2.0,
            tracking_time: None,
            circle_cones: true,
            polygon_edges: true,
        }
    }
}
