//! Flocking: velocity consensus and lattice cohesion on top of the paper's obstacle term.

use swarmsim_api::{Plugin, PluginConfigError, PluginContext};

/// The `[plugins.flocking]` plugin.
#[derive(Debug, Default, Clone, Copy)]
pub struct FlockingPlugin;

impl Plugin for FlockingPlugin {
    fn name(&self) -> &'static str {
        "flocking"
    }

    fn summary(&self) -> &'static str {
        "Olfati-Saber flocking (lattice + velocity consensus) over the paper's obstacle term"
    }

    fn example_config(&self) -> &'static str {
        "[plugins.flocking]\nspacing = 0.4\n"
    }

    fn build(&self, _config: toml::Value, _ctx: &mut PluginContext<'_>) -> Result<(), PluginConfigError> {
        Err(PluginConfigError::new("", "the flocking plugin is not implemented yet"))
    }
}
