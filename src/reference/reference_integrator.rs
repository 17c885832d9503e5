//! Structure-of-arrays state stepped by semi-implicit Euler, sensing and control per robot
//! in parallel.

use bevy_tasks::ComputeTaskPool;
use glam::DVec2;
use swarmsim_api::{NeighborGrid, Percept};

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
        let c = scenario.controller;
        Self {
            positions: scenario.robots.iter().map(|r| r.position).collect(),
            velocities: scenario.robots.iter().map(|r| r.velocity).collect(),
            v_des: c.v_des,
            mass: scenario.robot_mass,
            dt: scenario.dt,
            sensor: SensorParams {
                radius: scenario.robot_radius,
                sensing_range: scenario.sensing_range,
            },
            avoid_robots: c.avoid_robots,
            controller: PaperController {
                k: c.k,
                k_r: c.k_r,
                field: scenario.potential_field(),
            },
            limits: ActuatorLimits {
                max_force: c.max_force,
                max_speed: c.max_speed,
            },
            obstacles: ObstacleGrid::new(
                scenario.obstacles.clone(),
                scenario.robot_radius + scenario.sensing_range,
            ),
            grid: NeighborGrid::default(),
            steps: 0,
        }
    }

    /// Advances every robot by one step: all sense the state after the previous step, then
    /// all move.
    pub fn step(&mut self) {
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
