//! The plugin list of the shipped `swarmsim` binary.

use swarmsim_api::Plugin;

use crate::control::PaperControlPlugin;
use crate::noise::NoisePlugin;
use crate::physics::PhysicsPlugin;
use crate::record::RecordingPlugin;
use crate::sensing::SensingPlugin;

/// The core stages, then every shipped plugin: sensing, the paper's controller, noise, physics,
/// recording (built for every scenario), then flocking and transport (built when the
/// scenario has their `[plugins.<name>]` table). A crate with plugins of its own appends
/// them and passes the list to [`crate::cli::main_with`].
pub fn default_plugins() -> Vec<Box<dyn Plugin>> {
    vec![
        Box::new(SensingPlugin),
        Box::new(crate::goals::GoalsPlugin),
        Box::new(PaperControlPlugin),
        Box::new(NoisePlugin),
        Box::new(PhysicsPlugin),
        Box::new(RecordingPlugin),
        Box::new(swarmsim_flocking::FlockingPlugin),
        Box::new(swarmsim_transport::TransportPlugin),
    ]
}
