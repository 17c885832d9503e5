//! The systems of the `Sense` stage.

use crate::sim::for_each_robot;
use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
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
    robots: Query<(&Robot, &Kinematics)>,
) {
    let own_reach = if config.avoid_robots {
        2.0 * config.radius + config.sensing_range
    } else {
        2.0 * config.radius
    };
    let reach = own_reach.max(grid.requested_reach());
    let mut states = vec![(DVec2::ZERO, DVec2::ZERO); robots.iter().len()];
    for (robot, k) in &robots {
        states[robot.id as usize] = (k.position, k.velocity);
    }
    grid.rebuild(reach, states.into_iter());
}

/// Fills every robot's percept from exact geometry, notes its nearest gaps, and clears its
/// force accumulator (a new step begins).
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
    )>,
) {
    let params = SensorParams {
        radius: config.radius,
        sensing_range: config.sensing_range,
    };
    let neighbors = config.avoid_robots.then_some(&*grid);
    let obstacles = &*obstacles;
    for_each_robot!(robots, |(robot, k, mut percept, mut force, mut nearest)| {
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
    });
}

/// Updates every robot's exact-gap record from its percept (and, when robots do not
/// sense each other, from the neighbour grid).
pub fn monitor_gaps(
    config: Res<SensingConfig>,
    grid: Res<NeighborGrid>,
    mut robots: Query<(&Robot, &Kinematics, &Percept, &mut GapMonitor)>,
) {
    let grid = &*grid;
    let radius = config.radius;
    let check_overlaps = !config.avoid_robots;
    let thresholds = config.thresholds;
    for_each_robot!(robots, |(robot, k, percept, mut monitor)| {
        let mut overlaps = Vec::new();
        if check_overlaps {
            grid.for_each_within(k.position, 2.0 * radius + thresholds.release, |other| {
                if other != robot.id {
                    overlaps.push((
                        other,
                        (grid.position(other) - k.position).length() - 2.0 * radius,
                    ));
                }
            });
        }
        monitor.observe(robot.id, percept, &overlaps, thresholds);
    });
}
