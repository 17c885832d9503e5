//! Controllers: the paper's law, the social force, ORCA and the safety-barrier QP as pure
//! functions, the half-plane programs ORCA and the QP solve, actuator limits, the robot
//! models' drive (docs/robot_models.md), and the systems that run them;
//! `[controller] law` chooses the law.

mod actuator_limits;
mod cbf;
mod cbf_systems;
mod control_systems;
mod drive_systems;
mod half_plane_program;
mod kinematics_setup;
mod neighbour_state;
mod orca;
mod orca_obstacle_edges;
mod orca_polygons;
mod orca_systems;
mod paper_control_plugin;
mod paper_controller;
mod program_counts;
mod robot_drive;
mod social_force;
mod social_force_systems;
#[cfg(test)]
mod test_contact;
mod velocity_gain;

pub use actuator_limits::ActuatorLimits;
pub use cbf::Cbf;
pub use cbf_systems::{CbfControl, accumulate_cbf};
pub use control_systems::{
    GroupControl, PaperControl, accumulate_group_control, accumulate_paper_control,
    saturate_forces, saturate_group_forces,
};
pub use drive_systems::{drive_robots, drive_wheeled_robots, turn_robots};
pub use half_plane_program::{HalfPlane, Solution, solve};
pub use orca::{ObstacleGeometry, Orca};
pub use orca_polygons::{OrcaPolygon, OrcaPolygons};
pub use orca_systems::{OrcaControl, accumulate_orca};
pub use paper_control_plugin::PaperControlPlugin;
pub use paper_controller::PaperController;
pub use program_counts::ProgramCounts;
pub use robot_drive::{
    WheelStep, WheelTurn, drive_wheels, hand_point_command, heading_sin_cos, limit_wheels,
    tracking_force, turn_wheels, unicycle, velocity_command, wheel_force, wheel_speeds, wrap_angle,
};
pub use social_force::SocialForce;
pub use social_force_systems::{SocialForceControl, accumulate_social_force};
pub use velocity_gain::VelocityGain;
