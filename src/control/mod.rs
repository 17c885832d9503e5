//! Controllers: the paper's law as a pure function, actuator limits, and the systems that
//! run them.

mod actuator_limits;
mod control_systems;
mod paper_control_plugin;
mod paper_controller;

pub use actuator_limits::ActuatorLimits;
pub use control_systems::{PaperControl, accumulate_paper_control, saturate_forces};
pub use paper_control_plugin::PaperControlPlugin;
pub use paper_controller::PaperController;
