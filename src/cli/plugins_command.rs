//! `swarmsim plugins`: the plugins of this build, and what a scenario's `[plugins]` table
//! may name.

use swarmsim_api::Plugin;

/// Prints each plugin's name, summary and example configuration.
pub fn plugins_command(plugins: &[Box<dyn Plugin>]) {
    if plugins.is_empty() {
        println!("no plugins are linked into this build");
    }
    for p in plugins {
        let example = p.example_config().trim_end();
        if example.is_empty() {
            println!(
                "{}: {}
",
                p.name(),
                p.summary()
            );
        } else {
            println!(
                "{}: {}
\n{example}\n",
                p.name(),
                p.summary()
            );
        }
    }
}
