//! Structure-of-arrays state stepped by semi-implicit Euler, sensing and control per robot
//! in parallel.

use bevy_tasks::ComputeTaskPool;
use glam::DVec2;
use swarmsim_api::{NeighborGrid, Percept};

use super::reference_groups::{
    GroupParams, GroupStepContext, ReferenceGroupFigures, ReferenceGroups,
};
use crate::control::{ActuatorLimits, PaperController};
use crate::scenario::Scenario;
use crate::sensing::{ObstacleGrid, SensorParams, sense_contacts};
use swarmsim_api::MIN_PARALLEL_ROBOTS;

/// Robots stepped without contacts: exact sensing, the paper's law, actuator limits, then
/// `v += dt F / m; x += dt v`, the engine's scheme for free motion with one substep.
///
/// Robots pass through obstacles and each other, so it is a speed limit and an
/// integration check, not a simulator: where no contact acts, its trajectories are the
/// full pipeline's.
///
/// Robots of several groups, or of a kinematics other than the double integrator, take
/// the per-robot path (`reference_groups.rs`): each robot's own radius, mass, sensing
/// range, gains, limits and drive, as in the pipeline. One group of double integrators
/// keeps the shared-value loop, the speed reference, unchanged.
pub struct ReferenceIntegrator {
    positions: Vec<DVec2>,
    velocities: Vec<DVec2>,
    v_des: DVec2,
    mass: f64,
    dt: f64,
    sensor: SensorParams,
    avoid_robots: bool,
    controller: PaperController,
    limits: ActuatorLimits,
    obstacles: ObstacleGrid,
    grid: NeighborGrid,
    steps: u64,
    /// The per-robot path, for robots of several groups or kinematics (or on request).
    groups: Option<Box<ReferenceGroups>>,
}

/// What one robot's step reads and writes, shared by every worker.
#[derive(Clone, Copy)]
struct StepContext<'a> {
    integrator: &'a ReferenceIntegrator,
    neighbors: Option<&'a NeighborGrid>,
}

impl StepContext<'_> {
    /// Steps robots `first..first + positions.len()` in place.
    fn run(&self, first: usize, positions: &mut [DVec2], velocities: &mut [DVec2]) {
        let r = self.integrator;
        let mut percept = Percept::default();
        let dt_over_m = r.dt / r.mass;
        for (offset, (q, v)) in positions.iter_mut().zip(velocities.iter_mut()).enumerate() {
            let id = (first + offset) as u32;
            percept.velocity = *v;
            sense_contacts(
                id,
                *q,
                r.sensor,
                &r.obstacles,
                self.neighbors,
                &mut percept.contacts,
            );
            let u = r.controller.acceleration(&percept, r.v_des);
            let force = r.limits.apply(r.mass * u, *v, r.mass, r.dt);
            *v += force * dt_over_m;
            *q += *v * r.dt;
        }
    }
}

impl ReferenceIntegrator {
    /// The robots, obstacles and controller of `scenario` (plugins are not run).
    pub fn new(scenario: &Scenario) -> Self {
        let per_robot = scenario.heterogeneous()
            || scenario
                .groups
                .iter()
                .any(|g| g.kinematics != swarmsim_api::KinematicsModel::DoubleIntegrator)
            || scenario.kinematics != swarmsim_api::KinematicsModel::DoubleIntegrator;
        let mut reference = Self::shared(scenario);
        if per_robot {
            reference.groups = Some(Box::new(ReferenceGroups::new(scenario)));
        }
        reference
    }

    /// [`ReferenceIntegrator::new`], always on the per-robot path, which records the
    /// smallest gaps every robot senses for [`ReferenceIntegrator::group_figures`]. For
    /// one group of double integrators it gives the same bits as the shared-value loop.
    pub fn recording_gaps(scenario: &Scenario) -> Self {
        let mut reference = Self::shared(scenario);
        reference.groups = Some(Box::new(ReferenceGroups::new(scenario)));
        reference
    }

    /// The shared-value integrator: `[robot]` and `[controller]` for every robot.
    fn shared(scenario: &Scenario) -> Self {
        let c = scenario.controller;
        let shared = GroupParams::shared(scenario);
        Self {
            positions: scenario.robots.iter().map(|r| r.position).collect(),
            velocities: scenario.robots.iter().map(|r| r.velocity).collect(),
            v_des: c.v_des,
            mass: shared.mass,
            dt: scenario.dt,
            sensor: shared.sensor,
            avoid_robots: c.avoid_robots,
            controller: shared.controller,
            limits: shared.limits,
            // The widest obstacle query of any robot; for one group `[robot]`'s.
            obstacles: ObstacleGrid::new(
                scenario.obstacles.clone(),
                scenario.max_robot_radius()
                    + scenario
                        .groups
                        .iter()
                        .map(|g| g.body.sensing_range)
                        .fold(scenario.sensing_range, f64::max),
            ),
            grid: NeighborGrid::default(),
            steps: 0,
            groups: None,
        }
    }

    /// Advances every robot by one step: all sense the state after the previous step, then
    /// all move.
    pub fn step(&mut self) {
        if self.groups.is_some() {
            self.step_per_robot();
            return;
        }
        let mut positions = std::mem::take(&mut self.positions);
        let mut velocities = std::mem::take(&mut self.velocities);
        if self.avoid_robots {
            let reach = 2.0 * self.sensor.radius + self.sensor.sensing_range;
            self.grid.rebuild(
                reach,
                positions.iter().copied().zip(velocities.iter().copied()),
            );
        }
        let context = StepContext {
            integrator: self,
            neighbors: self.avoid_robots.then_some(&self.grid),
        };
        let n = positions.len();
        let pool = ComputeTaskPool::get_or_init(Default::default);
        let threads = pool.thread_num().max(1);
        if n < MIN_PARALLEL_ROBOTS || threads == 1 {
            context.run(0, &mut positions, &mut velocities);
        } else {
            // A few chunks per thread even out robots with many contacts.
            let chunk = n.div_ceil(4 * threads);
            pool.scope(|scope| {
                for (i, (p, v)) in positions
                    .chunks_mut(chunk)
                    .zip(velocities.chunks_mut(chunk))
                    .enumerate()
                {
                    scope.spawn(async move { context.run(i * chunk, p, v) });
                }
            });
        }
        self.positions = positions;
        self.velocities = velocities;
        self.steps += 1;
    }

    /// [`ReferenceIntegrator::step`] on the per-robot path.
    fn step_per_robot(&mut self) {
        let Some(mut groups) = self.groups.take() else {
            return;
        };
        let mut positions = std::mem::take(&mut self.positions);
        let mut velocities = std::mem::take(&mut self.velocities);
        let mut drives = std::mem::take(&mut groups.drives);
        let mut gaps = std::mem::take(&mut groups.gaps);
        if self.avoid_robots {
            self.grid.rebuild(
                groups.neighbor_reach(),
                positions.iter().copied().zip(velocities.iter().copied()),
            );
        }
        let context = GroupStepContext {
            groups: &groups,
            v_des: self.v_des,
            dt: self.dt,
            obstacles: &self.obstacles,
            neighbors: self.avoid_robots.then_some(&self.grid),
        };
        let n = positions.len();
        let pool = ComputeTaskPool::get_or_init(Default::default);
        let threads = pool.thread_num().max(1);
        if n < MIN_PARALLEL_ROBOTS || threads == 1 {
            context.run(0, &mut positions, &mut velocities, &mut drives, &mut gaps);
        } else {
            let chunk = n.div_ceil(4 * threads);
            pool.scope(|scope| {
                let chunks = positions
                    .chunks_mut(chunk)
                    .zip(velocities.chunks_mut(chunk))
                    .zip(drives.chunks_mut(chunk).zip(gaps.chunks_mut(chunk)));
                for (i, ((p, v), (d, g))) in chunks.enumerate() {
                    scope.spawn(async move { context.run(i * chunk, p, v, d, g) });
                }
            });
        }
        groups.drives = drives;
        groups.gaps = gaps;
        self.groups = Some(groups);
        self.positions = positions;
        self.velocities = velocities;
        self.steps += 1;
    }

    /// Each group's smallest sensed gaps over the steps so far (groups without robots
    /// left out), on the per-robot path; `None` for the shared-value loop, which records
    /// no gaps (use [`ReferenceIntegrator::recording_gaps`]).
    pub fn group_figures(&self) -> Option<Vec<ReferenceGroupFigures>> {
        self.groups.as_deref().map(ReferenceGroups::figures)
    }

    /// Differential-drive headings by id (rad), on the per-robot path; 0 for robots
    /// without a heading.
    pub fn headings(&self) -> Option<Vec<f64>> {
        self.groups
            .as_deref()
            .map(|g| g.drives.iter().map(|d| d.heading).collect())
    }

    /// Robot positions, by id (m).
    pub fn positions(&self) -> &[DVec2] {
        &self.positions
    }

    /// Robot velocities, by id (m/s).
    pub fn velocities(&self) -> &[DVec2] {
        &self.velocities
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Number of robots.
    pub fn robots(&self) -> usize {
        self.positions.len()
    }
}
