//! `swarmsim plugins`: the plugins of this build, and what a scenario's `[plugins]` table
//! may name.

use swarmsim_api::Plugin;

/// Prints each plugin's name, summary and example configuration.
pub fn plugins_command(plugins: &[Box<dyn Plugin>]) -> Result<(), String> {
    let mut text = String::new();
    if plugins.is_empty() {
        text += "no plugins are linked into this build\n";
    }
    for p in plugins {
        let example = p.example_config().trim_end();
        if example.is_empty() {
            text += &format!("{}: {}\n\n", p.name(), p.summary());
        } else {
            text += &format!("{}: {}\n\n{example}\n\n", p.name(), p.summary());
        }
    }
    super::write_stdout(&text)
}
