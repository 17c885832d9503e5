//! The imperfect robot's set-up: sensing, odometry and actuation noise, and latency.

use bevy_ecs::prelude::IntoScheduleConfigs;
use swarmsim_api::{
    ActuateSystems, Plugin, PluginContext, PluginError, SenseSystems, SummaryExtras,
    for_every_robot_entity,
};

use super::actuation_noise::perturb_forces;
use super::percept_delay::{PerceptDelay, delay_percepts};
use super::percept_noise::{PerceptNoiseScope, perturb_percepts};
use super::velocity_bias::VelocityBias;
use crate::control::saturate_forces;
use crate::model::{NoiseStreams, RobotNoise, SensorModel, core_stage_identity, refuse_stage_keys};
use crate::scenario::Scenario;
use crate::sensing::sense;

/// `[robot.noise]` and the spawn groups' `noise` tables: range, bearing and detection
/// noise on the percept, odometry noise, actuation noise, latency.
///
/// With every source off it installs nothing, so the paper's robot runs exactly as
/// without it. Otherwise it gives every robot [`RobotNoise`] and [`VelocityBias`] (and
/// [`PerceptDelay`] when it has latency), installs [`NoiseStreams`], runs
/// [`perturb_percepts`] then [`delay_percepts`] in [`SenseSystems::Measure`] after the
/// paper's sensor, and [`perturb_forces`] in [`ActuateSystems::Limit`] before the
/// actuator limits. It records the settings under `noise` in `summary.json`.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoisePlugin;

impl Plugin for NoisePlugin {
    core_stage_identity!(
        "noise",
        "sensing, odometry and actuation noise and latency from [robot.noise] (core stage, always built)",
    );

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let world = &mut *ctx.world;
        let scenario = world.resource::<Scenario>();
        let table = scenario.noise.clone();
        let sensor = scenario.sensor;
        if table.is_off() && sensor == SensorModel::Exact {
            return Ok(());
        }
        let streams = NoiseStreams::new(scenario.seed);
        world
            .resource_mut::<SummaryExtras>()
            .0
            .insert("noise".to_string(), noise_summary(sensor, &table));
        for_every_robot_entity(world, |id, mut robot| {
            let params = *table.for_robot(id);
            robot.insert((
                RobotNoise::draw(id, params, &streams),
                VelocityBias::initial(id, &params, &streams),
            ));
            if params.latency_steps > 0 {
                robot.insert(PerceptDelay::new(params.latency_steps));
            }
        });
        world.insert_resource(streams);
        world.insert_resource(PerceptNoiseScope {
            obstacles: sensor == SensorModel::Exact,
        });
        // The per-step draws are stateless; the random-walk bias and the delay line are
        // the only noise state, and a resumed run must continue them. `RobotNoise` is
        // drawn again from step 0's streams, identically, when the world is rebuilt.
        let mut snapshot = ctx.snapshot();
        snapshot.component::<VelocityBias>("noise.velocity_bias");
        snapshot.component::<PerceptDelay>("noise.percept_delay");
        let percept_noise = table
            .all()
            .any(|p| !(p.exact_obstacle_sensing() && p.exact_odometry()));
        if percept_noise {
            ctx.step
                .add_systems(perturb_percepts.after(sense).in_set(SenseSystems::Measure));
        }
        if table.max_latency() > 0 {
            ctx.step.add_systems(
                delay_percepts
                    .after(sense)
                    .after(perturb_percepts)
                    .in_set(SenseSystems::Measure),
            );
        }
        if table.all().any(|p| !p.exact_actuation()) {
            ctx.step.add_systems(
                perturb_forces
                    .before(saturate_forces)
                    .in_set(ActuateSystems::Limit),
            );
        }
        Ok(())
    }
}

/// The `noise` section of `summary.json`: the sensor, `[robot.noise]`'s resolved values
/// and each overriding spawn group's.
fn noise_summary(sensor: SensorModel, table: &super::NoiseTable) -> serde_json::Value {
    let groups: Vec<serde_json::Value> = table
        .groups
        .iter()
        .map(|(range, params)| {
            serde_json::json!({
                "robots": [range.start, range.end],
                "noise": params,
            })
        })
        .collect();
    serde_json::json!({
        "sensor": sensor,
        "robot": table.default,
        "spawn_groups": groups,
    })
}
