//! Robots that go somewhere: the desired velocity from a goal, arrival, waypoints,
//! the stop condition, and the navigation metrics of the summary.

mod goal_assignment;
mod goal_plugin;
mod goal_progress;
mod goal_removal;
mod goal_results_table;
mod goal_systems;
mod goal_velocity;
mod navigation_metrics;
mod stuck_detector;

pub use goal_assignment::{assign_goals, goal_of, has_arrived};
pub use goal_plugin::{GoalsPlugin, finish_navigation};
pub use goal_progress::GoalProgress;
pub use goal_removal::remove_arrived;
pub use goal_results_table::{GoalResultRow, GoalResults};
pub use goal_systems::{ALL_ARRIVED, GoalTable, advance, seek_goals, track_goals};
pub use goal_velocity::goal_velocity;
pub use navigation_metrics::{NavigationSummary, RobotOutcome, StuckRobot, navigation_summary};
pub use stuck_detector::StuckDetector;
