//! `swarmsim plugins`: what a scenario's `[plugins]` table may name.

use crate::plugin_registry::available_plugins;

/// Prints each plugin's name, summary and example configuration.
pub fn plugins_command() {
    let plugins = available_plugins();
    if plugins.is_empty() {
        println!("no plugins are linked into this build");
    }
    for p in plugins {
        println!(
            "{}: {}\n\n{}\n",
            p.name(),
            p.summary(),
            p.example_config().trim_end()
        );
    }
}
