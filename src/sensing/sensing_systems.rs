//! The systems of the `Sense` stage.

use bevy_ecs::prelude::{Has, Local, Query, Res, ResMut, Resource};
use glam::DVec2;
use swarmsim_api::for_each_robot;
use swarmsim_api::{
    ForceAccumulator, Kinematics, NeighborGrid, Percept, Removed, Robot, RobotDisk, SimClock,
};

use super::contact_sensor::{NeighborRadii, SensorParams, sense_contacts_mixed};
use super::obstacle_grid::ObstacleGrid;
use super::ray_sensor::RaySensor;
use crate::model::{NearestGaps, RobotNoise};

use super::gap_monitor::GapMonitor;

/// How robots sense.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct SensingConfig {
    /// `[robot] radius` (m): every robot's when all are alike.
    pub radius: f64,
    /// `[robot] sensing_range` (m).
    pub sensing_range: f64,
    /// The largest robot radius (m).
    pub max_radius: f64,
    /// The largest sensing range (m).
    pub max_sensing_range: f64,
    /// Other robots are sensed as disk obstacles.
    pub avoid_robots: bool,
    /// When exact gaps count as touching, and when a touch is over.
    pub thresholds: swarmsim_api::ContactThresholds,
    /// Rim-to-rim distance within which other robots' gaps are always measured, sensed or
    /// not: the physics stage needs every robot a contact could reach (m).
    pub contact_reach: f64,
}

/// Every robot's radius by id, when robots differ (several groups); absent when all
/// share `[robot] radius`, so the homogeneous path reads no table.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct MixedRadii(pub Vec<f64>);

/// Every scenario robot's group by id, when there are several groups: the gap monitor
/// splits exact robot-robot touches by the other robot's group with it.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct RobotGroups(pub Vec<u32>);

/// Rebuilds the robot neighbour grid from the current state.
///
/// It is always built: even when robots do not sense each other, exact robot-robot
/// overlaps are counted from it as ground truth. Removed robots keep their ids' slots but
/// are left out of it, so nothing that finds neighbours through it sees them.
pub fn rebuild_neighbor_grid(
    config: Res<SensingConfig>,
    mut grid: ResMut<NeighborGrid>,
    mut states: Local<Vec<Option<(DVec2, DVec2)>>>,
    robots: Query<(&Robot, &Kinematics, Has<Removed>)>,
) {
    // Cells as wide as the widest query of this stage, so that each query reads the 3x3
    // block of cells around the robot.
    let own_reach = if config.avoid_robots {
        2.0 * config.max_radius + config.max_sensing_range
    } else {
        2.0 * config.max_radius + config.thresholds.release.max(config.contact_reach)
    };
    let reach = own_reach.max(grid.requested_reach());
    // Robots are listed by id. The query's order follows the ECS tables: id order unless
    // plugins added robots or components moved some (a removal does), and only then do
    // the states go through a buffer (a million robots' copy is 32 MB and a pass).
    if robots
        .iter()
        .enumerate()
        .all(|(i, (robot, _, removed))| robot.id as usize == i && !removed)
    {
        grid.rebuild(
            reach,
            robots.iter().map(|(_, k, _)| (k.position, k.velocity)),
        );
        return;
    }
    states.clear();
    states.resize(robots.iter().len(), None);
    for (robot, k, removed) in &robots {
        states[robot.id as usize] = (!removed).then_some((k.position, k.velocity));
    }
    grid.rebuild_present(reach, states.iter().copied());
}

/// Fills every robot's percept from exact geometry, notes its nearest gaps, updates its
/// exact-gap record, and clears its force accumulator (a new step begins). With the ray
/// sensor ([`RaySensor`] installed), the beams then replace the obstacle contacts.
///
/// The record is updated in the same pass as the percept it reads: one walk over the
/// robots instead of two. It and the nearest gaps are ground truth, so they are taken
/// from the exact contacts before the beams replace them.
#[expect(
    clippy::type_complexity,
    reason = "one pass over every component the measurement touches"
)]
pub fn sense(
    config: Res<SensingConfig>,
    obstacles: Res<ObstacleGrid>,
    grid: Res<NeighborGrid>,
    rays: Option<Res<RaySensor>>,
    clock: Res<SimClock>,
    // The tables of a run of several groups: radii, and groups for the gap monitor.
    (mixed, groups): (Option<Res<MixedRadii>>, Option<Res<RobotGroups>>),
    mut robots: Query<(
        &RobotDisk,
        &Robot,
        &Kinematics,
        &mut Percept,
        &mut ForceAccumulator,
        &mut NearestGaps,
        &mut GapMonitor,
        Option<&RobotNoise>,
    )>,
) {
    let rays = rays.as_deref();
    let step = clock.step;
    let shared = SensorParams {
        radius: config.radius,
        sensing_range: config.sensing_range,
    };
    let mixed = mixed.as_deref().map(|m| NeighborRadii {
        radii: &m.0,
        max: config.max_radius,
    });
    let groups = groups.as_deref().map(|g| g.0.as_slice());
    let neighbors = config.avoid_robots.then_some(&*grid);
    let obstacles = &*obstacles;
    let grid = &*grid;
    let config = *config;
    for_each_robot!(robots, |(
        disk,
        robot,
        k,
        mut percept,
        mut force,
        mut nearest,
        mut monitor,
        noise,
    )| {
        let percept = &mut *percept;
        percept.velocity = k.velocity;
        let params = match mixed {
            None => shared,
            Some(_) => SensorParams {
                radius: disk.radius,
                sensing_range: disk.sensing_range,
            },
        };
        sense_contacts_mixed(
            robot.id,
            k.position,
            params,
            obstacles,
            neighbors,
            mixed,
            &mut percept.contacts,
        );
        *nearest = NearestGaps::of(&percept.contacts);
        force.force = DVec2::ZERO;
        monitor_gaps(
            &config,
            (grid, mixed, groups),
            robot.id,
            k.position,
            percept,
            &mut nearest,
            &mut monitor,
        );
        if let Some(rays) = rays {
            rays.sense(
                robot.id,
                k.position,
                step,
                params,
                obstacles,
                noise,
                &mut percept.contacts,
            );
        }
    });
}

/// Updates a robot's exact-gap record from its percept. When robots do not sense each
/// other, the neighbour grid supplies the robot gaps instead: overlaps for the record, and
/// the nearest robot within the contact reach for the physics stage.
fn monitor_gaps(
    config: &SensingConfig,
    (grid, mixed, groups): (&NeighborGrid, Option<NeighborRadii<'_>>, Option<&[u32]>),
    id: u32,
    position: DVec2,
    percept: &Percept,
    nearest: &mut NearestGaps,
    monitor: &mut GapMonitor,
) {
    let radius = config.radius;
    let thresholds = config.thresholds;
    // Overlaps are rare and few: kept on the stack unless there are many.
    let mut few = [(0u32, 0.0f64); 8];
    let mut count = 0;
    let mut many = Vec::new();
    let mut note = |other: u32, gap: f64| {
        if count < few.len() {
            few[count] = (other, gap);
            count += 1;
        } else {
            if many.is_empty() {
                many.extend_from_slice(&few);
            }
            many.push((other, gap));
        }
    };
    if !config.avoid_robots
        && let Some(mixed) = mixed
    {
        // Each pair's own radii: the overlap and the gap of robots `i` and `j` are
        // measured at `r_i + r_j`.
        let own = mixed.radii[id as usize];
        let reach = own + mixed.max + thresholds.release.max(config.contact_reach);
        grid.for_each_within(position, reach, |other| {
            if other == id {
                return;
            }
            let sum = own + mixed.radii[other as usize];
            let distance = (grid.position(other) - position).length();
            let gap = distance - sum;
            nearest.robot = nearest.robot.min(gap);
            if distance <= sum + thresholds.release {
                note(other, gap);
            }
        });
    } else if !config.avoid_robots {
        let overlap = 2.0 * radius + thresholds.release;
        let overlap2 = overlap * overlap;
        let reach = overlap.max(2.0 * radius + config.contact_reach);
        grid.for_each_within(position, reach, |other| {
            if other == id {
                return;
            }
            let offset = grid.position(other) - position;
            let gap = offset.length() - 2.0 * radius;
            nearest.robot = nearest.robot.min(gap);
            if offset.length_squared() <= overlap2 {
                note(other, gap);
            }
        });
    }
    let overlaps = if many.is_empty() {
        &few[..count]
    } else {
        &many[..]
    };
    monitor.observe(id, percept, overlaps, thresholds, groups);
}
