//! Where the run's output files end up, for stages that write a file when the run
//! finishes.

use std::path::PathBuf;

use bevy_ecs::prelude::Resource;

/// The run directory that holds the run's output files at the end of the run, or
/// `None` when the run writes no files.
///
/// [`PluginContext::output_dir`](crate::PluginContext::output_dir) is where a stage
/// opens the files it writes while the run goes on; when a run is resumed, the world is
/// built in a scratch directory and that path no longer exists by the time the run
/// finishes. A file written whole at the end (a per-robot results table) goes here.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct OutputDirectory(pub Option<PathBuf>);
