//! The systems of the `Sense` stage.

use crate::sim::for_each_robot;
use bevy_ecs::prelude::{Local, Query, Res, ResMut, Resource};
use glam::DVec2;
use swarmsim_api::{ForceAccumulator, Kinematics, NeighborGrid, Percept, Robot};

use super::contact_sensor::{SensorParams, sense_contacts};
use super::nearest_gaps::NearestGaps;
use super::obstacle_grid::ObstacleGrid;
use crate::record::GapMonitor;

/// How robots sense.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct SensingConfig {
    /// Robot radius (m).
    pub radius: f64,
    /// Sensing range (m).
    pub sensing_range: f64,
    /// Other robots are sensed as disk obstacles.
    pub avoid_robots: bool,
    /// When exact gaps count as touching, and when a touch is over.
    pub thresholds: swarmsim_api::ContactThresholds,
}

/// Rebuilds the robot neighbour grid from the current state.
///
/// It is always built: even when robots do not sense each other, exact robot-robot
/// overlaps are counted from it as ground truth.
pub fn rebuild_neighbor_grid(
    config: Res<SensingConfig>,
    mut grid: ResMut<NeighborGrid>,
    mut states: Local<Vec<(DVec2, DVec2)>>,
    robots: Query<(&Robot, &Kinematics)>,
) {
    let own_reach = if config.avoid_robots {
        2.0 * config.radius + config.sensing_range
    } else {
        2.0 * config.radius
    };
    let reach = own_reach.max(grid.requested_reach());
    // Robots are listed by id; the query's order follows the ECS tables instead.
    states.clear();
    states.resize(robots.iter().len(), (DVec2::ZERO, DVec2::ZERO));
    for (robot, k) in &robots {
        states[robot.id as usize] = (k.position, k.velocity);
    }
    grid.rebuild(reach, states.iter().copied());
}

/// Fills every robot's percept from exact geometry, notes its nearest gaps, updates its
/// exact-gap record, and clears its force accumulator (a new step begins).
///
/// The record is updated in the same pass as the percept it reads: one walk over the
/// robots instead of two.
pub fn sense(
    config: Res<SensingConfig>,
    obstacles: Res<ObstacleGrid>,
    grid: Res<NeighborGrid>,
    mut robots: Query<(
        &Robot,
        &Kinematics,
        &mut Percept,
        &mut ForceAccumulator,
        &mut NearestGaps,
        &mut GapMonitor,
    )>,
) {
    let params = SensorParams {
        radius: config.radius,
        sensing_range: config.sensing_range,
    };
    let neighbors = config.avoid_robots.then_some(&*grid);
    let obstacles = &*obstacles;
    let grid = &*grid;
    let config = *config;
    for_each_robot!(robots, |(
        robot,
        k,
        mut percept,
        mut force,
        mut nearest,
        mut monitor,
    )| {
        let percept = &mut *percept;
        percept.velocity = k.velocity;
        sense_contacts(
            robot.id,
            k.position,
            params,
            obstacles,
            neighbors,
            &mut percept.contacts,
        );
        *nearest = NearestGaps::of(&percept.contacts);
        force.force = DVec2::ZERO;
        monitor_gaps(&config, grid, robot.id, k.position, percept, &mut monitor);
    });
}

/// Updates a robot's exact-gap record from its percept (and, when robots do not sense each
/// other, from the neighbour grid).
fn monitor_gaps(
    config: &SensingConfig,
    grid: &NeighborGrid,
    id: u32,
    position: DVec2,
    percept: &Percept,
    monitor: &mut GapMonitor,
) {
    let radius = config.radius;
    let thresholds = config.thresholds;
    let mut overlaps = Vec::new();
    if !config.avoid_robots {
        grid.for_each_within(position, 2.0 * radius + thresholds.release, |other| {
            if other != id {
                overlaps.push((
                    other,
                    (grid.position(other) - position).length() - 2.0 * radius,
                ));
            }
        });
    }
    monitor.observe(id, percept, &overlaps, thresholds);
}
