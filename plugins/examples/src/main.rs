//! `swarmsim-examples`: the `swarmsim` command with this crate's plugins added.

fn main() -> std::process::ExitCode {
    let mut plugins = swarmsim::default_plugins();
    plugins.extend(swarmsim_examples::example_plugins());
    swarmsim::cli::main_with(plugins)
}
