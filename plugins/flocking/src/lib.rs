//! Flocking: Olfati-Saber's lattice and velocity-consensus terms on top of the paper's
//! velocity regulation and obstacle term.
//!
//! For robot `i` the applied acceleration is the core's
//! `-k (p_i - v_des) - k_R phi'(delta*) e_d*` plus this plugin's
//! `c1 sum_j phi_alpha(||q_j - q_i||_sigma) n_ij + c2 sum_j a_ij (p_j - p_i)`, summed over
//! the neighbours its range-and-bearing sensor reports. `README.md` beside this crate
//! documents the keys, the default gains and what the plugin measures.

mod action;
mod bump;
mod config;
mod flocking_control;
mod flocking_law;
mod flocking_summary;
mod metrics;
mod metrics_history;
mod metrics_writer;
mod neighbor_graph;
mod noise_stream;
mod range_bearing_sensor;
mod sigma_norm;

use bevy_ecs::prelude::{Entity, IntoScheduleConfigs};
use swarmsim_api::{
    NeighborGrid, Plugin, PluginConfigError, PluginContext, PluginError, Robot, RobotModel,
    SenseSystems, StepSystems,
};

pub use action::{ActionFunction, sigma1};
pub use bump::bump;
pub use config::{FlockingConfig, NoiseConfig, RANGE_PER_SPACING};
pub use flocking_control::{FlockingControl, accumulate_flocking};
pub use flocking_law::FlockingLaw;
pub use flocking_summary::{
    SUMMARY_SECTION, SummaryConfig, flocking_section, flocking_summary_keys, write_flocking_summary,
};
pub use metrics::FlockMetrics;
pub use metrics_history::{FlockMetricsHistory, MetricsSetup, record_flock_metrics};
pub use metrics_writer::MetricsWriter;
pub use neighbor_graph::{NeighborGraph, min_rim_gap, near_rim_gap};
pub use noise_stream::noise_stream;
pub use range_bearing_sensor::{
    NeighborPercept, RangeBearingSensor, SensedNeighbor, SensorNoiseStream, sense_neighbors,
};
pub use sigma_norm::{sigma_gradient, sigma_norm, sigma_norm_of_distance};

/// The `[plugins.flocking]` plugin.
#[derive(Debug, Default, Clone, Copy)]
pub struct FlockingPlugin;

impl FlockingPlugin {
    /// The plugin.
    pub fn new() -> Self {
        Self
    }
}

impl Plugin for FlockingPlugin {
    fn name(&self) -> &'static str {
        "flocking"
    }

    fn summary(&self) -> &'static str {
        "Olfati-Saber flocking (lattice + velocity consensus) over the paper's obstacle term; writes metrics.csv"
    }

    fn example_config(&self) -> &'static str {
        concat!(
            "[plugins.flocking]\n",
            "spacing = 0.4     # d: desired centre-to-centre spacing (m), required\n",
            "range = 0.48      # r: interaction range (m), default 1.2 x spacing\n",
            "epsilon = 0.1     # sigma-norm parameter\n",
            "a = 5.0           # action function, 0 < a <= b\n",
            "b = 5.0\n",
            "h = 0.2           # bump plateau, 0 < h < 1\n",
            "c1 = 20.0         # lattice gain\n",
            "c2 = 4.0          # velocity-consensus gain\n",
            "control = true    # false: metrics only, no flocking terms\n",
            "noise = { range_sd = 0.0, bearing_sd_deg = 0.0, velocity_sd = 0.0 }\n",
        )
    }

    fn summary_keys(&self) -> Vec<String> {
        flocking_summary_keys(self.example_config())
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        let config = FlockingConfig::from_toml(config)?;
        let diameter = 2.0 * ctx.scenario.robot_radius;
        if config.spacing <= diameter {
            return Err(PluginError::Config(PluginConfigError::new(
                "spacing",
                format!(
                    "{} is not allowed: must be greater than the robot diameter 2r = {diameter}, \
                     or the lattice would rest with robots overlapping",
                    config.spacing
                ),
            )));
        }
        let world = &mut *ctx.world;
        let radius = world.resource::<RobotModel>().radius;
        world
            .resource_mut::<NeighborGrid>()
            .request_reach(config.range);
        let mut robots: Vec<(Entity, Robot)> = world
            .query::<(Entity, &Robot)>()
            .iter(world)
            .map(|(e, r)| (e, *r))
            .collect();
        robots.sort_by_key(|(_, r)| r.id);
        world.insert_resource(MetricsSetup {
            radii: vec![radius; robots.len()],
            spacing: config.spacing,
            range: config.range,
        });
        world.init_resource::<FlockMetricsHistory>();
        world.insert_resource(SummaryConfig(config));
        if let Some(dir) = ctx.output_dir {
            let writer = MetricsWriter::create(dir)?;
            world.insert_resource(writer);
        }
        if config.control {
            world.insert_resource(RangeBearingSensor {
                range: config.range,
                noise: config.noise,
            });
            world.insert_resource(FlockingControl(FlockingLaw::new(&config)));
            let noisy = !config.noise.is_noiseless();
            for (entity, robot) in &robots {
                let mut e = world.entity_mut(*entity);
                e.insert(NeighborPercept::default());
                if noisy {
                    let stream = noise_stream(
                        ctx.scenario.seed,
                        RangeBearingSensor::NOISE_STREAM,
                        robot.id,
                    );
                    e.insert(SensorNoiseStream(stream));
                }
            }
            ctx.step
                .add_systems(sense_neighbors.in_set(SenseSystems::Measure));
            ctx.step
                .add_systems(accumulate_flocking.in_set(StepSystems::Control));
        }
        ctx.step
            .add_systems(record_flock_metrics.in_set(StepSystems::Record));
        ctx.finish.add_systems(write_flocking_summary);
        Ok(())
    }
}
