//! The Record-stage system that measures the flock, keeps the history and writes
//! `metrics.csv`.

use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
use swarmsim_api::{NeighborGrid, Robot, RunFailure, SimClock};

use crate::metrics::FlockMetrics;
use crate::metrics_writer::MetricsWriter;
use crate::neighbor_graph::near_rim_gap;
use crate::range_bearing_sensor::NeighborPercept;

/// What the metrics need besides the state: fixed for the run.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct MetricsSetup {
    /// Robot radii by id (m).
    pub radii: Vec<f64>,
    /// Desired spacing `d` (m).
    pub spacing: f64,
    /// Interaction range `r` (m).
    pub range: f64,
}

/// Every recorded row, plus extremes over every step.
#[derive(Resource, Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FlockMetricsHistory {
    /// `(t, metrics)` for each recorded step, in time order; the last is the final state.
    pub rows: Vec<(f64, FlockMetrics)>,
    /// Smallest rim-to-rim gap over every step (m), not only recorded ones. Exact for
    /// gaps below `range - 2r`; larger gaps are taken at recorded steps.
    pub min_inter_robot_gap: Option<f64>,
}

impl FlockMetricsHistory {
    /// The final state's metrics.
    pub fn last(&self) -> Option<&FlockMetrics> {
        self.rows.last().map(|(_, m)| m)
    }

    /// The largest component count of any recorded step.
    pub fn max_components(&self) -> Option<usize> {
        self.rows.iter().map(|(_, m)| m.components).max()
    }
}

fn keep_min(slot: &mut Option<f64>, value: Option<f64>) {
    if let Some(v) = value {
        *slot = Some(slot.map_or(v, |s| s.min(v)));
    }
}

/// Measures the state this step started from (the neighbour grid still holds it; the
/// robots' `Kinematics` already hold the next one), so rows carry the same `t` as the
/// core's `trajectory.csv`.
pub fn record_flock_metrics(
    clock: Res<SimClock>,
    grid: Res<NeighborGrid>,
    setup: Res<MetricsSetup>,
    mut history: ResMut<FlockMetricsHistory>,
    writer: Option<ResMut<MetricsWriter>>,
    mut failure: ResMut<RunFailure>,
    percepts: Query<(&Robot, &NeighborPercept)>,
) {
    if !clock.is_record_step() {
        // Between recorded steps only near pairs matter, for the running minimum.
        let gap = if percepts.is_empty() {
            near_rim_gap(&grid, &setup.radii, setup.range)
        } else {
            sensed_rim_gap(&grid, &setup.radii, &percepts)
        };
        keep_min(&mut history.min_inter_robot_gap, gap);
        return;
    }
    let Some(metrics) = FlockMetrics::measure(&grid, &setup.radii, setup.spacing, setup.range)
    else {
        return;
    };
    keep_min(
        &mut history.min_inter_robot_gap,
        metrics.min_inter_robot_gap,
    );
    // Times print as `0.3`, not `0.30000000000000004`, as in trajectory.csv.
    let t = clock.output_time();
    history.rows.push((t, metrics));
    if let Some(mut writer) = writer {
        writer.write(t, &metrics, &mut failure);
    }
}

/// The smallest true rim-to-rim gap among the pairs the sensors detected this step
/// (every pair within range): the same answer as [`near_rim_gap`] without searching the
/// grid again.
fn sensed_rim_gap(
    grid: &NeighborGrid,
    radii: &[f64],
    percepts: &Query<(&Robot, &NeighborPercept)>,
) -> Option<f64> {
    let mut best = f64::INFINITY;
    for (robot, percept) in percepts {
        let (i, q) = (robot.id, grid.position(robot.id));
        for n in percept.neighbors.iter().filter(|n| n.id > i) {
            let gap = (grid.position(n.id) - q).length() - radii[i as usize] - radii[n.id as usize];
            best = best.min(gap);
        }
    }
    best.is_finite().then_some(best)
}
