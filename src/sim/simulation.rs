//! A simulation: the world, the step schedule, and the run loop.

use std::path::PathBuf;
use std::time::Instant;

use bevy_ecs::message::{MessageRegistry, message_update_system};
use bevy_ecs::prelude::*;
use bevy_ecs::schedule::{ScheduleLabel, SingleThreadedExecutor};
use swarmsim_api::{
    CollisionStarted, ContactThresholds, DesiredVelocity, ForceAccumulator, Kinematics,
    NeighborGrid, Obstacles, Payload, PayloadForce, PayloadState, Percept, Plugin, PluginContext,
    Robot, ScenarioInfo, SimClock, StepSystems, SummaryExtras,
};

use crate::control::{
    ActuatorLimits, PaperControl, PaperController, accumulate_paper_control, saturate_forces,
};
use crate::geometry::ObstacleIndex;
use crate::physics::{
    CollisionDetector, PhysicsParams, PhysicsWorld, ProximityCoverage, RobotBody, StepEvents,
    apply_forces, apply_payload_forces, detect_collisions, refresh_final_contacts, step_physics,
    write_back, write_back_payloads,
};
use crate::record::{
    CollisionCounts, EventLog, GapMonitor, RunFailure, RunStatus, RunSummary, TrajectoryWriter,
    TrapDetector, TrappedReport, TrappedRobot, record_events, record_trajectory,
    snapshot_for_traps,
};
use crate::scenario::{Scenario, ScenarioError};
use crate::sensing::{NearestGaps, ObstacleGrid, SensingConfig, rebuild_neighbor_grid, sense};

use super::sim_error::SimError;
use super::stage_timer::{StageTimer, mark_stage_boundary};

/// The step schedule.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct StepSchedule;

/// The schedule run once after the last step.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct FinishSchedule;

/// How to run.
#[derive(Clone, Debug, Default)]
pub struct SimulationOptions {
    /// Where to write files (the staging directory of a run); `None` writes nothing.
    pub output_dir: Option<PathBuf>,
    /// Time every stage (adds two clock reads per stage per step).
    pub time_stages: bool,
}

/// A ready-to-run simulation of one scenario.
pub struct Simulation {
    world: World,
    step: Schedule,
    finish: Schedule,
    steps: u64,
    scenario_name: String,
    obstacle_count: usize,
    seed: u64,
    force_law: String,
    wall_time_s: f64,
    has_payloads: bool,
}

fn not_final(clock: Res<SimClock>) -> bool {
    !clock.final_observation
}

fn is_final(clock: Res<SimClock>) -> bool {
    clock.final_observation
}

/// The linked plugin called `name`, or an error naming the scenario key.
fn find_plugin<'p>(
    plugins: &'p [Box<dyn Plugin>],
    name: &str,
    scenario: &Scenario,
) -> Result<&'p dyn Plugin, SimError> {
    plugins
        .iter()
        .find(|p| p.name() == name)
        .map(|p| &**p)
        .ok_or_else(|| {
            let known: Vec<&str> = plugins.iter().map(|p| p.name()).collect();
            let key = format!("plugins.{name}");
            SimError::Scenario(Box::new(
                ScenarioError::new(
                    &scenario.path,
                    key.clone(),
                    format!("unknown plugin; available: {}", known.join(", ")),
                )
                .with_value(name)
                .at(crate::scenario::locate_key(&scenario.source, &key)),
            ))
        })
}

/// A plugin's configuration error as a scenario error at `plugins.<name>.<key>`.
fn plugin_error(scenario: &Scenario, name: &str, e: swarmsim_api::PluginConfigError) -> SimError {
    let key = if e.key.is_empty() {
        format!("plugins.{name}")
    } else {
        format!("plugins.{name}.{}", e.key)
    };
    SimError::Scenario(Box::new(
        ScenarioError::new(&scenario.path, key.clone(), e.message)
            .at(crate::scenario::locate_key(&scenario.source, &key)),
    ))
}

impl Simulation {
    /// Builds the world for `scenario`, with the plugins its `[plugins]` table names.
    pub fn new(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        options: SimulationOptions,
    ) -> Result<Self, SimError> {
        // Tools that did not size the pool get one thread per core.
        super::thread_pool::init_thread_pool(None);
        let mut world = World::new();
        let sim = &scenario.file.simulation;
        world.insert_resource(SimClock {
            step: 0,
            dt: scenario.dt,
            record_every: sim.record_every,
            final_observation: false,
        });
        let c = scenario.controller;
        // Sliding along a contact polygon changes the exact gap by up to the polygon's
        // deviation; a collision ends only beyond it.
        let thresholds = ContactThresholds::new(sim.collider_tolerance);
        let info = ScenarioInfo {
            name: scenario.file.name.clone(),
            dt: scenario.dt,
            seed: scenario.seed,
            robots: scenario.robots.len(),
            desired_velocity: c.v_des,
            k: c.k,
            k_r: c.k_r,
            robot_radius: scenario.robot_radius,
            sensing_range: scenario.sensing_range,
            robot_mass: scenario.robot_mass,
            potential: scenario.potential_field(),
            contact_thresholds: thresholds,
        };
        let index = ObstacleIndex::new(scenario.obstacles.clone());
        let mut robots: Vec<RobotBody> = scenario
            .robots
            .iter()
            .map(|r| RobotBody {
                position: r.position,
                velocity: r.velocity,
                rotation_locked: true,
            })
            .collect();
        let mut plugin_robots: Vec<(String, Vec<u32>)> = Vec::new();
        for (name, config) in &scenario.file.plugins {
            let plugin = find_plugin(plugins, name, scenario)?;
            let extra = plugin
                .extra_robots(config, &info)
                .map_err(|e| plugin_error(scenario, name, e))?;
            let mut ids = Vec::with_capacity(extra.len());
            for spawn in extra {
                let id = robots.len() as u32;
                let mut clash = None;
                index.for_each_near(spawn.position, scenario.robot_radius, |j, o| {
                    if clash.is_none()
                        && o.project(spawn.position).signed_distance - scenario.robot_radius <= 0.0
                    {
                        clash = Some(j);
                    }
                });
                if let Some(j) = clash {
                    return Err(plugin_error(
                        scenario,
                        name,
                        swarmsim_api::PluginConfigError::new(
                            "",
                            format!(
                                "robot {id} it places at {:?} starts inside or touching obstacle {j}",
                                spawn.position
                            ),
                        ),
                    ));
                }
                robots.push(RobotBody {
                    position: spawn.position,
                    velocity: spawn.velocity,
                    rotation_locked: spawn.rotation_locked,
                });
                ids.push(id);
            }
            plugin_robots.push((name.clone(), ids));
        }
        // Sensing measures every robot gap the engine membership rule needs.
        let contact_reach = PhysicsWorld::robot_contact_reach();
        let physics = PhysicsWorld::new(
            PhysicsParams {
                dt: scenario.dt,
                substeps: sim.substeps,
                robot_radius: scenario.robot_radius,
                robot_mass: scenario.robot_mass,
                robot_contacts: sim.robot_contacts,
                collider_tolerance: sim.collider_tolerance,
                collider_deviation: scenario.max_collider_deviation,
                coverage: ProximityCoverage {
                    obstacles: scenario.sensing_range,
                    robots: if scenario.controller.avoid_robots {
                        scenario.sensing_range
                    } else {
                        contact_reach.max(thresholds.release)
                    },
                },
                every_robot_in_engine: sim.engine_bodies
                    == crate::scenario::EngineBodies::AllRobots,
            },
            &scenario.obstacles,
            &robots,
        );
        world.insert_resource(physics);
        world.insert_resource(Obstacles(std::sync::Arc::new(ObstacleIndex::new(
            scenario.obstacles.clone(),
        ))));
        world.insert_resource(ObstacleGrid::new(
            &index,
            scenario.robot_radius + scenario.sensing_range,
        ));
        world.insert_resource(index);
        world.insert_resource(SensingConfig {
            radius: scenario.robot_radius,
            sensing_range: scenario.sensing_range,
            avoid_robots: scenario.controller.avoid_robots,
            thresholds,
            contact_reach,
        });
        world.insert_resource(PaperControl {
            controller: PaperController {
                k: c.k,
                k_r: c.k_r,
                field: scenario.potential_field(),
            },
            limits: ActuatorLimits {
                max_force: c.max_force,
                max_speed: c.max_speed,
            },
        });
        world.init_resource::<NeighborGrid>();
        world.init_resource::<RunFailure>();
        world.insert_resource(CollisionDetector::new(thresholds));
        world.init_resource::<StepEvents>();
        world.init_resource::<SummaryExtras>();
        world.init_resource::<StageTimer>();
        world.insert_resource(TrapDetector::new(
            scenario.steps,
            scenario.dt,
            scenario.trap_time(),
            scenario.trap_speed(),
        ));
        MessageRegistry::register_message::<CollisionStarted>(&mut world);
        for (id, r) in robots.iter().enumerate() {
            world.spawn((
                Robot {
                    id: id as u32,
                    radius: scenario.robot_radius,
                    mass: scenario.robot_mass,
                    sensing_range: scenario.sensing_range,
                },
                Kinematics {
                    position: r.position,
                    velocity: r.velocity,
                },
                DesiredVelocity(c.v_des),
                Percept::default(),
                NearestGaps::default(),
                ForceAccumulator::default(),
                GapMonitor::default(),
            ));
        }

        match &options.output_dir {
            Some(dir) => {
                let io = |e: std::io::Error| SimError::Output(format!("{}: {e}", dir.display()));
                std::fs::write(dir.join("scenario.toml"), &scenario.source).map_err(io)?;
                if scenario.file.output.trajectory {
                    world.insert_resource(TrajectoryWriter::create(dir).map_err(io)?);
                }
                world.insert_resource(EventLog::create(dir).map_err(io)?);
            }
            None => {
                world.init_resource::<EventLog>();
            }
        }

        let mut step = Schedule::new(StepSchedule);
        step.set_executor(SingleThreadedExecutor::new());
        for pair in StepSystems::IN_ORDER.windows(2) {
            step.configure_sets(pair[0].before(pair[1]));
        }
        step.configure_sets((StepSystems::Physics, StepSystems::Writeback).run_if(not_final));
        step.add_systems(
            (
                message_update_system,
                rebuild_neighbor_grid,
                sense,
                snapshot_for_traps,
            )
                .chain()
                .in_set(StepSystems::Sense),
        );
        step.add_systems(accumulate_paper_control.in_set(StepSystems::Control));
        step.add_systems(
            (
                saturate_forces,
                record_trajectory,
                (apply_forces, apply_payload_forces).run_if(not_final),
            )
                .chain()
                .in_set(StepSystems::Actuate),
        );
        step.add_systems(step_physics.in_set(StepSystems::Physics));
        step.add_systems((write_back, write_back_payloads).in_set(StepSystems::Writeback));
        // The final observation sees the contacts the last step made.
        step.add_systems(
            (refresh_final_contacts.run_if(is_final), detect_collisions)
                .chain()
                .in_set(StepSystems::Events),
        );
        step.add_systems(record_events.in_set(StepSystems::Record));
        if options.time_stages {
            let stages = StepSystems::IN_ORDER;
            step.add_systems((|w: &mut World| mark_stage_boundary(w, 0)).before(stages[0]));
            for i in 1..stages.len() {
                step.add_systems(
                    (move |w: &mut World| mark_stage_boundary(w, i))
                        .after(stages[i - 1])
                        .before(stages[i]),
                );
            }
            let last = stages.len();
            step.add_systems(
                (move |w: &mut World| mark_stage_boundary(w, last)).after(stages[last - 1]),
            );
        }
        let mut finish = Schedule::new(FinishSchedule);
        finish.set_executor(SingleThreadedExecutor::new());

        for ((name, config), (_, own_robots)) in scenario.file.plugins.iter().zip(plugin_robots) {
            let plugin = find_plugin(plugins, name, scenario)?;
            let mut ctx = PluginContext {
                own_robots,
                world: &mut world,
                step: &mut step,
                finish: &mut finish,
                scenario: &info,
                output_dir: options.output_dir.as_deref(),
            };
            plugin
                .build(config.clone(), &mut ctx)
                .map_err(|e| plugin_error(scenario, name, e))?;
        }
        // Payloads the plugins spawned become engine bodies, in id order.
        let mut payloads: Vec<(Entity, Payload, PayloadState)> = world
            .query::<(Entity, &Payload, &PayloadState)>()
            .iter(&world)
            .map(|(e, p, s)| (e, p.clone(), *s))
            .collect();
        payloads.sort_by_key(|(_, p, _)| p.id);
        let has_payloads = !payloads.is_empty();
        for (entity, payload, state) in &payloads {
            world
                .resource_mut::<PhysicsWorld>()
                .add_payload(payload, state);
            if world.get::<PayloadForce>(*entity).is_none() {
                world.entity_mut(*entity).insert(PayloadForce::default());
            }
        }

        Ok(Self {
            world,
            step,
            finish,
            steps: scenario.steps,
            scenario_name: scenario.file.name.clone(),
            obstacle_count: scenario.obstacles.len(),
            seed: scenario.seed,
            force_law: c.force_law.name().to_string(),
            wall_time_s: 0.0,
            has_payloads,
        })
    }

    /// Keeps every robot in the physics engine at every step, instead of only the robots a
    /// contact could reach. Trajectories are the same (free motion is the engine's own
    /// arithmetic); it is slower, and exists to check exactly that. Call before the first
    /// step.
    pub fn keep_every_robot_in_engine(&mut self) {
        self.world
            .resource_mut::<PhysicsWorld>()
            .keep_every_robot_in_engine();
    }

    /// The world, for inspection.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The world, for tests and tools that need to change it between steps.
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    /// Steps in the whole run.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Runs one step.
    pub fn step(&mut self) -> Result<(), SimError> {
        self.step.run(&mut self.world);
        if let Some(message) = self.world.resource::<RunFailure>().0.clone() {
            return Err(SimError::Run(message));
        }
        self.world.resource_mut::<SimClock>().step += 1;
        Ok(())
    }

    /// Runs every step, then observes the final state and finishes output.
    /// `progress` is called with the number of completed steps.
    pub fn run(&mut self, progress: impl FnMut(u64)) -> Result<RunSummary, SimError> {
        self.run_until(progress, || false)
    }

    /// [`Self::run`], stopping early at a step boundary once `stop` returns `true`; the
    /// final state is then observed and output finished as usual, and the summary says
    /// `interrupted` with the time reached.
    pub fn run_until(
        &mut self,
        mut progress: impl FnMut(u64),
        stop: impl Fn() -> bool,
    ) -> Result<RunSummary, SimError> {
        let start = Instant::now();
        let mut status = RunStatus::Completed;
        while self.world.resource::<SimClock>().step < self.steps {
            if stop() {
                status = RunStatus::Interrupted;
                break;
            }
            self.step()?;
            progress(self.world.resource::<SimClock>().step);
        }
        self.wall_time_s = start.elapsed().as_secs_f64();
        self.world.resource_mut::<SimClock>().final_observation = true;
        self.step.run(&mut self.world);
        if let Some(message) = self.world.resource::<RunFailure>().0.clone() {
            return Err(SimError::Run(message));
        }
        self.finish.run(&mut self.world);
        let io = |e: std::io::Error| SimError::Output(e.to_string());
        if let Some(mut w) = self.world.get_resource_mut::<TrajectoryWriter>() {
            w.flush().map_err(io)?;
        }
        self.world.resource_mut::<EventLog>().flush().map_err(io)?;
        Ok(RunSummary {
            status,
            ..self.summary()
        })
    }

    /// Per-stage timing, when the simulation was built with `time_stages`.
    pub fn stage_timer(&self) -> &StageTimer {
        self.world.resource::<StageTimer>()
    }

    /// The summary of the state reached so far.
    pub fn summary(&mut self) -> RunSummary {
        let v_tolerance = 1e-3;
        let traps = self.world.resource::<TrapDetector>().clone();
        let mut query = self
            .world
            .query::<(&Robot, &Kinematics, &Percept, &DesiredVelocity, &GapMonitor)>();
        let mut rows: Vec<_> = query.iter(&self.world).collect();
        rows.sort_by_key(|r| r.0.id);
        let mut analytic = CollisionCounts::default();
        let mut min_gap = f64::INFINITY;
        let mut min_robot_gap = f64::INFINITY;
        let mut switches = 0u64;
        let mut converged = 0usize;
        let mut error_max = 0.0f64;
        let mut trapped = Vec::new();
        for (robot, k, percept, v_des, monitor) in &rows {
            analytic.robot_obstacle += monitor.analytic_obstacle_collisions as u64;
            analytic.robot_robot += monitor.analytic_robot_collisions as u64;
            min_gap = min_gap.min(monitor.min_obstacle_gap);
            min_robot_gap = min_robot_gap.min(monitor.min_robot_gap);
            switches += monitor.switches as u64;
            let error = (k.velocity - v_des.0).length();
            error_max = error_max.max(error);
            let is_converged = error < v_tolerance && percept.closest_obstacle().is_none();
            if is_converged {
                converged += 1;
            }
            if let Some(displacement) = traps.displacement(robot.id, k.position)
                && displacement < traps.threshold
                && !is_converged
            {
                trapped.push(TrappedRobot {
                    robot: robot.id,
                    x: k.position.x,
                    y: k.position.y,
                    displacement,
                });
            }
        }
        let log = self.world.resource::<EventLog>();
        let robots = rows.len();
        let clock = *self.world.resource::<SimClock>();
        let steps = clock.step.min(self.steps);
        let threads = bevy_tasks::ComputeTaskPool::try_get().map_or(1, |p| p.thread_num().max(1));
        RunSummary {
            scenario: self.scenario_name.clone(),
            status: RunStatus::Completed,
            interrupted_by: None,
            warnings: Vec::new(),
            robots,
            obstacles: self.obstacle_count,
            steps,
            dt: clock.dt,
            sim_time: crate::record::step_time(steps, clock.dt),
            wall_time_s: self.wall_time_s,
            robot_steps_per_s: if self.wall_time_s > 0.0 {
                robots as f64 * steps as f64 / self.wall_time_s
            } else {
                0.0
            },
            threads,
            force_law: self.force_law.clone(),
            collisions: CollisionCounts {
                robot_obstacle: log.robot_obstacle,
                robot_robot: log.robot_robot,
                payload_obstacle: self.has_payloads.then_some(log.payload_obstacle),
                robot_payload: self.has_payloads.then_some(log.robot_payload),
            },
            analytic_collisions: analytic,
            min_gap: min_gap.is_finite().then_some(min_gap),
            min_robot_gap: min_robot_gap.is_finite().then_some(min_robot_gap),
            trapped: TrappedReport {
                count: trapped.len(),
                window_s: traps.window,
                threshold_m: traps.threshold,
                robots: trapped,
            },
            converged,
            final_velocity_error_max: error_max,
            switches,
            max_collider_deviation: self
                .world
                .resource::<PhysicsWorld>()
                .max_collider_deviation(),
            seed: self.seed,
            swarmsim_version: env!("CARGO_PKG_VERSION").to_string(),
            extras: self.world.resource::<SummaryExtras>().0.clone(),
        }
    }
}
