//! The Sense stage's set-up: the obstacle grid, the robot neighbour grid, the paper's
//! contact sensor.

use bevy_ecs::prelude::IntoScheduleConfigs;
use swarmsim_api::{
    NeighborGrid, Obstacles, Plugin, PluginContext, PluginError, Robot, RobotDisk, SenseSystems,
    for_every_robot_entity,
};

use crate::model::{NearestGaps, SensorModel, core_stage_identity, refuse_stage_keys};

use super::gap_monitor::GapMonitor;
use super::obstacle_grid::ObstacleGrid;
use super::ray_sensor::RaySensor;
use super::sensing_systems::{
    MixedRadii, RobotGroups, SensingConfig, rebuild_neighbor_grid, sense,
};
use crate::physics::{PhysicsWorld, scenario_length_unit};
use crate::scenario::Scenario;

/// The paper's sensor: every robot's collision vectors to the obstacles (and, with
/// `avoid_robots`, the robots) within its sensing range, from exact geometry.
///
/// Installs [`Obstacles`] (the scenario's shared obstacle index), [`ObstacleGrid`],
/// [`NeighborGrid`] and [`SensingConfig`] (and [`RaySensor`] for `sensor = "rays"`); gives every robot [`NearestGaps`] and
/// [`GapMonitor`]; runs [`rebuild_neighbor_grid`] in [`SenseSystems::Index`] and
/// [`sense`] in [`SenseSystems::Measure`].
#[derive(Debug, Default, Clone, Copy)]
pub struct SensingPlugin;

impl Plugin for SensingPlugin {
    core_stage_identity!(
        "sensing",
        "the paper's sensor: collision vectors within the sensing range, the neighbour grid (core stage, always built)",
    );

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        refuse_stage_keys(&config)?;
        let world = &mut *ctx.world;
        let scenario = world.resource::<Scenario>();
        let index = scenario.obstacles.clone();
        let sensing = SensingConfig {
            radius: scenario.robot_radius,
            sensing_range: scenario.sensing_range,
            max_radius: scenario.max_robot_radius(),
            max_sensing_range: scenario
                .groups
                .iter()
                .map(|g| g.body.sensing_range)
                .fold(scenario.sensing_range, f64::max),
            avoid_robots: scenario.controller.avoid_robots,
            thresholds: scenario.contact_thresholds(),
            // Sensing measures every robot gap the engine membership rule needs.
            contact_reach: PhysicsWorld::robot_contact_reach(scenario_length_unit(scenario)),
        };
        let heterogeneous = scenario.heterogeneous();
        let groups: Vec<u32> = if heterogeneous {
            scenario.robots.iter().map(|r| r.group).collect()
        } else {
            Vec::new()
        };
        let rays = match scenario.sensor {
            SensorModel::Exact => None,
            SensorModel::Rays {
                beams,
                random_phase,
            } => Some(RaySensor::new(beams, random_phase, scenario.seed)),
        };
        if let Some(rays) = rays {
            world.insert_resource(rays);
        }
        if heterogeneous {
            // Every robot entity's own radius, by id (plugins' extra robots included).
            let mut radii = Vec::new();
            for (robot, disk) in world.query::<(&Robot, &RobotDisk)>().iter(world) {
                let id = robot.id as usize;
                if radii.len() <= id {
                    radii.resize(id + 1, 0.0);
                }
                radii[id] = disk.radius;
            }
            world.insert_resource(MixedRadii(radii));
            world.insert_resource(RobotGroups(groups));
        }
        world.insert_resource(ObstacleGrid::new(
            index.clone(),
            sensing.max_radius + sensing.max_sensing_range,
        ));
        world.insert_resource(Obstacles(index));
        world.insert_resource(sensing);
        world.init_resource::<NeighborGrid>();
        for_every_robot_entity(world, |_, mut robot| {
            robot.insert((NearestGaps::default(), GapMonitor::default()));
        });
        // The neighbour grid is rebuilt at the start of every step; only what a robot
        // carries over is saved.
        let mut snapshot = ctx.snapshot();
        snapshot.component::<NearestGaps>("sensing.nearest_gaps");
        snapshot.component::<GapMonitor>("sensing.gap_monitor");
        ctx.step
            .add_systems(rebuild_neighbor_grid.in_set(SenseSystems::Index));
        ctx.step.add_systems(sense.in_set(SenseSystems::Measure));
        Ok(())
    }
}
