//! The plugins one simulation builds: which of the list, the robots they add, and
//! installing them in list order.

use std::path::Path;

use bevy_ecs::prelude::{Schedule, World};
use swarmsim_api::{
    Plugin, PluginConfigError, PluginContext, PluginError, RobotSpawn, ScenarioInfo,
};

use super::sim_error::SimError;
use crate::scenario::{Scenario, ScenarioError, locate_key};

/// The plugins of the list that a scenario builds, each with its configuration table:
/// every [`Plugin::always_built`] one, and every one the scenario has a
/// `[plugins.<name>]` table for, in list order.
pub(super) struct PluginList<'p> {
    active: Vec<(&'p dyn Plugin, toml::Value)>,
}

impl<'p> PluginList<'p> {
    /// Selects from `plugins`; a `[plugins.<name>]` table no plugin of the list has is an
    /// error naming the key.
    pub fn select(scenario: &Scenario, plugins: &'p [Box<dyn Plugin>]) -> Result<Self, SimError> {
        if let Some(name) = scenario
            .plugins
            .keys()
            .find(|name| plugins.iter().all(|p| p.name() != name.as_str()))
        {
            let known: Vec<&str> = plugins.iter().map(|p| p.name()).collect();
            let key = format!("plugins.{name}");
            return Err(ScenarioError::new(
                &scenario.path,
                key.clone(),
                format!("unknown plugin; available: {}", known.join(", ")),
            )
            .with_value(name)
            .at(locate_key(&scenario.source, &key))
            .into());
        }
        let active = plugins
            .iter()
            .filter_map(|p| match scenario.plugins.get(p.name()) {
                Some(config) => Some((&**p, config.clone())),
                None if p.always_built() => Some((&**p, toml::Value::Table(Default::default()))),
                None => None,
            })
            .collect();
        Ok(Self { active })
    }

    /// Whether the plugin named `name` is among the selected ones.
    pub fn builds(&self, name: &str) -> bool {
        self.active.iter().any(|(plugin, _)| plugin.name() == name)
    }

    /// Every robot of the run: the scenario's, then each plugin's
    /// [`Plugin::extra_robots`] in list order; and the ids each plugin asked for. A robot
    /// a plugin places inside or touching an obstacle is an error.
    pub fn robots(
        &self,
        scenario: &Scenario,
        info: &ScenarioInfo,
    ) -> Result<(Vec<RobotSpawn>, Vec<Vec<u32>>), SimError> {
        let mut robots: Vec<RobotSpawn> = scenario
            .robots
            .iter()
            .map(|r| RobotSpawn {
                position: r.position,
                velocity: r.velocity,
                rotation_locked: true,
            })
            .collect();
        let mut own = Vec::with_capacity(self.active.len());
        for (plugin, config) in &self.active {
            let fail = |e| plugin_error(scenario, plugin.name(), PluginError::Config(e));
            let extra = plugin.extra_robots(config, info).map_err(fail)?;
            let mut ids = Vec::with_capacity(extra.len());
            for spawn in extra {
                let id = robots.len() as u32;
                let mut clash = None;
                let r = scenario.robot_radius;
                scenario.obstacles.for_each_near(spawn.position, r, |j, o| {
                    if clash.is_none() && o.project(spawn.position).signed_distance - r <= 0.0 {
                        clash = Some(j);
                    }
                });
                if let Some(j) = clash {
                    return Err(fail(PluginConfigError::new(
                        "",
                        format!(
                            "robot {id} it places at {:?} starts inside or touching obstacle {j}",
                            spawn.position
                        ),
                    )));
                }
                robots.push(spawn);
                ids.push(id);
            }
            own.push(ids);
        }
        Ok((robots, own))
    }

    /// Builds every selected plugin in list order; `own` is what [`PluginList::robots`]
    /// returned beside `robots`.
    #[expect(clippy::too_many_arguments, reason = "the parts of a plugin context")]
    pub fn build(
        self,
        scenario: &Scenario,
        own: Vec<Vec<u32>>,
        robots: &[RobotSpawn],
        info: &ScenarioInfo,
        world: &mut World,
        (step, finish): (&mut Schedule, &mut Schedule),
        output_dir: Option<&Path>,
    ) -> Result<(), SimError> {
        for ((plugin, config), own_robots) in self.active.into_iter().zip(own) {
            let mut ctx = PluginContext {
                own_robots,
                robots,
                world: &mut *world,
                step: &mut *step,
                finish: &mut *finish,
                scenario: info,
                output_dir,
            };
            plugin
                .build(config, &mut ctx)
                .map_err(|e| plugin_error(scenario, plugin.name(), e))?;
        }
        Ok(())
    }
}

/// A plugin's error: a configuration error as a scenario error at
/// `plugins.<name>.<key>`, an output error as it is.
fn plugin_error(scenario: &Scenario, name: &str, e: PluginError) -> SimError {
    match e {
        PluginError::Config(e) => {
            let key = if e.key.is_empty() {
                format!("plugins.{name}")
            } else {
                format!("plugins.{name}.{}", e.key)
            };
            ScenarioError::new(&scenario.path, key.clone(), e.message)
                .at(locate_key(&scenario.source, &key))
                .into()
        }
        PluginError::Output(message) => SimError::Output(message),
    }
}
