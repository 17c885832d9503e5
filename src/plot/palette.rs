//! Colours shared by the figures: one per robot, and fixed meanings for events.

use plotters::style::RGBColor;

/// Colour of collision markers. No robot colour is red, so collisions stand out.
pub const COLLISION_RED: RGBColor = RGBColor(220, 20, 20);
/// Colour of trapped-robot markers.
pub const TRAPPED_MARK: RGBColor = RGBColor(20, 20, 20);
/// Obstacle fill.
pub const OBSTACLE_FILL: RGBColor = RGBColor(205, 205, 210);
/// Obstacle outline.
pub const OBSTACLE_EDGE: RGBColor = RGBColor(70, 70, 80);
/// Reference lines (desired velocity, equilibrium gap).
pub const REFERENCE: RGBColor = RGBColor(40, 40, 40);
/// A second reference line (the head-on clearance), told apart from the first.
pub const SECOND_REFERENCE: RGBColor = RGBColor(0, 120, 70);
/// Marked-time lines and labels.
pub const MARKED_TIME: RGBColor = RGBColor(110, 110, 110);

/// Robot colours, chosen to stay distinct from each other and from [`COLLISION_RED`].
const ROBOT_COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
];

/// The colour of the `index`-th drawn robot.
pub fn robot_colour(index: usize) -> RGBColor {
    ROBOT_COLOURS[index % ROBOT_COLOURS.len()]
}

/// A white-to-dark-blue ramp for densities; `level` in `[0, 1]`.
pub fn density_colour(level: f64) -> RGBColor {
    let l = level.clamp(0.0, 1.0);
    let mix = |light: f64, dark: f64| (light + (dark - light) * l.sqrt()).round() as u8;
    RGBColor(mix(247.0, 8.0), mix(251.0, 48.0), mix(255.0, 107.0))
}
/// Goals (hollow squares) and arrival points (dots), and the arrivals curve.
pub const GOAL_GREEN: RGBColor = RGBColor(0, 140, 60);
