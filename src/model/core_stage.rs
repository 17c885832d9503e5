//! What every core stage plugin (sensing, control, noise, physics, recording) shares:
//! the identity methods of a stage that is always built and takes no
//! `[plugins.<name>]` keys, and the refusal of such keys. Components for every robot
//! come from `swarmsim_api::for_every_robot_entity`.

use swarmsim_api::PluginError;
use swarmsim_api::config_checks::{check_keys, table};

/// The `name`, `summary`, `example_config` (none) and `always_built` (yes) methods of a
/// core stage's `Plugin` impl.
macro_rules! core_stage_identity {
    ($name:expr, $summary:expr $(,)?) => {
        fn name(&self) -> &'static str {
            $name
        }

        fn summary(&self) -> &'static str {
            $summary
        }

        fn example_config(&self) -> &'static str {
            ""
        }

        fn always_built(&self) -> bool {
            true
        }
    };
}
pub(crate) use core_stage_identity;

/// Refuses every key of a core stage's `[plugins.<name>]` table: the stages read the
/// scenario's own sections instead.
pub fn refuse_stage_keys(config: &toml::Value) -> Result<(), PluginError> {
    check_keys("", table("", config)?, &[])?;
    Ok(())
}
