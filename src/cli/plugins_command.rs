//! `swarmsim plugins`: what a scenario's `[plugins]` table may name.

use crate::plugin_registry::available_plugins;

/// Prints each plugin's name, summary and example configuration.
pub fn plugins_command() -> Result<(), String> {
    let plugins = available_plugins();
    let mut text = String::new();
    if plugins.is_empty() {
        text += "no plugins are linked into this build\n";
    }
    for p in plugins {
        text += &format!(
            "{}: {}\n\n{}\n\n",
            p.name(),
            p.summary(),
            p.example_config().trim_end()
        );
    }
    super::write_stdout(&text)
}
