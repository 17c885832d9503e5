//! A simulation: the world, the step schedule, and the run loop.

use std::path::{Path, PathBuf};
use std::time::Instant;

use bevy_ecs::message::MessageRegistry;
use bevy_ecs::prelude::*;
use swarmsim_api::{
    CollisionStarted, DesiredVelocity, ForceAccumulator, Kinematics, PaperTerms, Payload,
    PayloadForce, PayloadState, Percept, Plugin, Removed, RestoreContext, Robot, RobotDisk,
    RobotSpawn, RunFailure, RunStop, SimClock, SnapshotRegistry, SummaryExtras,
};

use crate::physics::PhysicsWorld;
use crate::record::{
    CollisionCounts, EventLog, GapMonitor, RunStatus, RunSummary, TrapDetector, TrappedReport,
    TrappedRobot,
};
use crate::scenario::Scenario;
use crate::sensing::{NearestGaps, SensingPlugin};

use super::checkpoint::{Checkpoint, RunOrigin};
use super::plugin_list::PluginList;
use super::sim_error::SimError;
use super::stage_timer::StageTimer;
use super::step_schedule::{StepPart, step_schedules};

/// How to run.
#[derive(Clone, Debug, Default)]
pub struct SimulationOptions {
    /// Where to write files (the staging directory of a run); `None` writes nothing.
    pub output_dir: Option<PathBuf>,
    /// Write checkpoints into `output_dir`: every `[output] checkpoint_every`, and when the
    /// run is interrupted. `None` writes none.
    pub checkpoints: Option<CheckpointPlan>,
}

/// What checkpoints record about the run besides its state.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckpointPlan {
    /// How the run was started.
    pub origin: RunOrigin,
    /// For tests: the process kills itself (SIGKILL) right after writing this many
    /// checkpoints, as an outside `kill -9` would.
    pub kill_after: Option<u64>,
}

/// Checkpoints written by this process.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CheckpointStats {
    /// How many.
    pub written: u64,
    /// Size of the last one (bytes).
    pub last_bytes: u64,
    /// Wall-clock time spent writing them, from flushing the outputs to the rename (s).
    pub total_time_s: f64,
}

/// A ready-to-run simulation of one scenario.
pub struct Simulation {
    world: World,
    step: Schedule,
    finish: Schedule,
    steps: u64,
    scenario_name: String,
    obstacle_count: usize,
    arena: Option<crate::record::ArenaRecord>,
    seed: u64,
    force_law: String,
    wall_time_s: f64,
    has_payloads: bool,
    output_dir: Option<PathBuf>,
    checkpoint_steps: Option<u64>,
    checkpoints: Option<CheckpointPlan>,
    scenario_hash: u64,
    checkpoint_stats: CheckpointStats,
    /// The next step's `Sense` stage has run ([`Self::sense_ahead`]).
    sensed_ahead: bool,
}

impl Simulation {
    /// Builds the world for `scenario` from `plugins`, in list order: every
    /// [`Plugin::always_built`] one (the core stages of
    /// [`default_plugins`](crate::default_plugins)) and those the scenario's `[plugins]`
    /// table names.
    pub fn new(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        options: SimulationOptions,
    ) -> Result<Self, SimError> {
        // Tools that did not size the pool get one thread per core.
        super::thread_pool::init_thread_pool(None);
        let selected = PluginList::select(scenario, plugins)?;
        crate::scenario::check_scenario_expectations(scenario, plugins)?;
        let plugins = selected;
        let info = scenario.plugin_info();
        let (robots, own) = plugins.robots(scenario, &info)?;
        let mut world = World::new();
        if plugins.builds(SensingPlugin.name()) {
            spawn_robots_with_sensing_state(&mut world);
        }
        spawn_world(&mut world, scenario, &robots);
        world.insert_resource(swarmsim_api::OutputDirectory(options.output_dir.clone()));
        let (mut step, mut finish) = step_schedules();
        let schedules = (&mut step, &mut finish);
        let output_dir = options.output_dir.as_deref();
        plugins.build(
            scenario, own, &robots, &info, &mut world, schedules, output_dir,
        )?;
        let has_payloads = register_payloads(&mut world);
        let checkpoints = options.checkpoints.filter(|_| options.output_dir.is_some());
        Ok(Self {
            world,
            step,
            finish,
            steps: scenario.steps,
            scenario_name: scenario.name.clone(),
            obstacle_count: scenario.obstacles.len(),
            arena: crate::record::ArenaRecord::of(scenario),
            seed: scenario.seed,
            force_law: scenario.controller.force_law.name().to_string(),
            wall_time_s: 0.0,
            has_payloads,
            scenario_hash: if checkpoints.is_some() {
                scenario.resolved_hash()
            } else {
                0
            },
            checkpoint_steps: scenario.checkpoint_steps(),
            checkpoints,
            output_dir: options.output_dir,
            checkpoint_stats: CheckpointStats::default(),
            sensed_ahead: false,
        })
    }

    /// Builds the simulation of `scenario` and puts it in the state `checkpoint` saved,
    /// continuing the output files in `options.output_dir` from where the checkpoint
    /// left them (rows written after it are dropped).
    ///
    /// The world is built as for a new run, with its fresh output files in a scratch
    /// directory that is removed afterwards; then every registered state is restored
    /// over it, the output files reopened at their recorded lengths.
    pub fn resume(
        scenario: &Scenario,
        plugins: &[Box<dyn Plugin>],
        options: SimulationOptions,
        checkpoint: &Checkpoint,
    ) -> Result<Self, SimError> {
        let dir = options.output_dir.clone();
        let scratch = dir.as_ref().map(|d| d.join(".rebuild"));
        if let Some(scratch) = &scratch {
            let fail = |e: std::io::Error| SimError::Output(format!("{}: {e}", scratch.display()));
            if scratch.exists() {
                std::fs::remove_dir_all(scratch).map_err(fail)?;
            }
            std::fs::create_dir(scratch).map_err(fail)?;
        }
        let built = Self::new(
            scenario,
            plugins,
            SimulationOptions {
                output_dir: scratch.clone(),
                ..options
            },
        );
        let restored = built.and_then(|mut sim| {
            if let Some(scratch) = &scratch {
                sim.check_outputs_resumable(scratch)?;
            }
            sim.output_dir = dir.clone();
            sim.world
                .insert_resource(swarmsim_api::OutputDirectory(dir.clone()));
            sim.restore(checkpoint, dir.as_deref())?;
            Ok(sim)
        });
        if let Some(scratch) = &scratch {
            let _ = std::fs::remove_dir_all(scratch);
        }
        restored
    }

    /// Every file the build wrote into `scratch` must be continued by a registered
    /// writer (or be `scenario.toml`, written whole at every build); a file no stage
    /// can continue would be lost.
    fn check_outputs_resumable(&self, scratch: &Path) -> Result<(), SimError> {
        let names = self.world.resource::<SnapshotRegistry>().names();
        let entries = std::fs::read_dir(scratch)
            .map_err(|e| SimError::Output(format!("{}: {e}", scratch.display())))?;
        let mut files: Vec<String> = entries
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|f| f != "scenario.toml")
            .collect();
        files.sort();
        match files
            .iter()
            .find(|f| !names.contains(&swarmsim_api::snapshot::output_entry(f)))
        {
            Some(file) => Err(SimError::Checkpoint(format!(
                "this run writes {file}, which the stage writing it cannot continue from a checkpoint; it cannot be resumed"
            ))),
            None => Ok(()),
        }
    }

    /// Restores every registered state from `checkpoint`, output files from `dir`.
    fn restore(&mut self, checkpoint: &Checkpoint, dir: Option<&Path>) -> Result<(), SimError> {
        self.world
            .resource_scope(|world, registry: Mut<SnapshotRegistry>| {
                registry.restore_all(
                    world,
                    &checkpoint.entries,
                    RestoreContext { output_dir: dir },
                )
            })
            .map_err(|e| SimError::Checkpoint(format!("cannot restore the checkpoint: {e}")))?;
        let step = self.world.resource::<SimClock>().step;
        if step != checkpoint.step || step >= self.steps {
            return Err(SimError::Checkpoint(format!(
                "the checkpoint's clock is at step {step} (recorded {}), outside this run's {} steps",
                checkpoint.step, self.steps
            )));
        }
        self.wall_time_s = checkpoint.wall_time_s;
        Ok(())
    }

    /// The state of the run as a checkpoint, the output files flushed.
    pub fn checkpoint(
        &mut self,
        origin: RunOrigin,
        wall_time_s: f64,
    ) -> Result<Checkpoint, SimError> {
        let entries = self
            .world
            .resource_scope(|world, registry: Mut<SnapshotRegistry>| registry.save_all(world))
            .map_err(|e| SimError::Checkpoint(format!("cannot save a checkpoint: {e}")))?;
        let clock = *self.world.resource::<SimClock>();
        Ok(Checkpoint {
            swarmsim_version: env!("CARGO_PKG_VERSION").to_string(),
            scenario_hash: self.scenario_hash,
            origin,
            step: clock.step,
            sim_time: crate::record::step_time(clock.step, clock.dt),
            wall_time_s,
            entries,
        })
    }

    /// Writes `checkpoint.bin` into the output directory, if this run writes
    /// checkpoints; `wall_time_s` is the stepping time so far.
    fn write_checkpoint(&mut self, wall_time_s: f64) -> Result<(), SimError> {
        let (Some(plan), Some(dir)) = (self.checkpoints.clone(), self.output_dir.clone()) else {
            return Ok(());
        };
        let start = Instant::now();
        let checkpoint = self.checkpoint(plan.origin, wall_time_s)?;
        let bytes = checkpoint.write(&dir).map_err(SimError::Checkpoint)?;
        let stats = &mut self.checkpoint_stats;
        stats.written += 1;
        stats.last_bytes = bytes;
        stats.total_time_s += start.elapsed().as_secs_f64();
        if plan.kill_after == Some(stats.written) {
            let _ = nix::sys::signal::raise(nix::sys::signal::Signal::SIGKILL);
        }
        Ok(())
    }

    /// Checkpoints this process wrote.
    pub fn checkpoint_stats(&self) -> CheckpointStats {
        self.checkpoint_stats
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

    /// Runs one step (without its `Sense` stage when [`Self::sense_ahead`] ran it).
    pub fn step(&mut self) -> Result<(), SimError> {
        self.run_rest_of_step()?;
        self.world.resource_mut::<SimClock>().step += 1;
        Ok(())
    }

    /// Runs the next step's `Sense` stage now, once: every robot's percept is then what
    /// that step's controllers will read (noise and delay included), and the step itself
    /// skips the stage. Between steps, this is how a caller observes the state; the
    /// output stays the same bytes as without it.
    pub fn sense_ahead(&mut self) -> Result<(), SimError> {
        if self.sensed_ahead {
            return Ok(());
        }
        self.run_part(StepPart::Sense)?;
        self.sensed_ahead = true;
        Ok(())
    }

    /// The step schedule, from `Sense` or, when it was sensed ahead, after it.
    fn run_rest_of_step(&mut self) -> Result<(), SimError> {
        let part = if std::mem::take(&mut self.sensed_ahead) {
            StepPart::AfterSense
        } else {
            StepPart::Whole
        };
        self.run_part(part)
    }

    fn run_part(&mut self, part: StepPart) -> Result<(), SimError> {
        *self.world.resource_mut::<StepPart>() = part;
        self.step.run(&mut self.world);
        *self.world.resource_mut::<StepPart>() = StepPart::Whole;
        match self.world.resource::<RunFailure>().0.clone() {
            Some(message) => Err(SimError::Run(message)),
            None => Ok(()),
        }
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
        let mut status = RunStatus::Completed;
        let start = Instant::now();
        let wall_before = self.wall_time_s;
        while self.world.resource::<SimClock>().step < self.steps {
            if stop() {
                status = RunStatus::Interrupted;
                break;
            }
            let go_on = self.advance(|| wall_before + start.elapsed().as_secs_f64())?;
            progress(self.world.resource::<SimClock>().step);
            if !go_on {
                break;
            }
        }
        self.wall_time_s = wall_before + start.elapsed().as_secs_f64();
        self.finish_run(status)
    }

    /// One step of a run as [`Self::run_until`] takes it: the step, then a checkpoint
    /// when one is due (`wall_time_s` gives the stepping time so far, for it). Returns
    /// `false` once the run should end early (a stage asked it to stop: every goal
    /// reached); a caller that drives the steps itself stops there too.
    pub fn advance(&mut self, wall_time_s: impl FnOnce() -> f64) -> Result<bool, SimError> {
        self.step()?;
        if self.world.resource::<RunStop>().requested() {
            return Ok(false);
        }
        let step = self.world.resource::<SimClock>().step;
        if let Some(every) = self.checkpoint_steps
            && step.is_multiple_of(every)
            && step < self.steps
        {
            self.write_checkpoint(wall_time_s())?;
        }
        Ok(true)
    }

    /// Whether the run has ended: every step ran, or a stage asked it to stop.
    pub fn ended(&self) -> bool {
        self.world.resource::<SimClock>().step >= self.steps
            || self.world.resource::<RunStop>().requested()
    }

    /// Adds `seconds` of stepping to the wall time the summary reports, for a caller that
    /// drives the steps itself (only [`Self::run_until`] times its own).
    pub fn add_wall_time(&mut self, seconds: f64) {
        self.wall_time_s += seconds;
    }

    /// Ends the run where it is, as [`Self::run_until`] does after its last step: an
    /// interrupted run writes its checkpoint (when it writes any), the final state is
    /// observed (its last trajectory rows), every stage finishes its output, and the
    /// summary says `status`.
    pub fn finish_run(&mut self, status: RunStatus) -> Result<RunSummary, SimError> {
        if status == RunStatus::Interrupted {
            // An interrupted run can always be resumed from where it stopped, before the
            // final observation below writes its last rows.
            self.write_checkpoint(self.wall_time_s)?;
        }
        self.world.resource_mut::<SimClock>().final_observation = true;
        self.run_rest_of_step()?;
        self.finish.run(&mut self.world);
        if let Some(message) = self.world.resource::<RunFailure>().0.clone() {
            return Err(SimError::Run(message));
        }
        Ok(RunSummary {
            status,
            ..self.summary()
        })
    }

    /// Writes what the trajectory and event records still buffer and closes them (a
    /// Parquet file gets its footer). A finished run has done it; after a run that
    /// stopped early, it makes the rows recorded so far readable.
    pub fn finish_records(&mut self) -> Result<(), SimError> {
        crate::record::finish_records(&mut self.world).map_err(|e| SimError::Output(e.to_string()))
    }

    /// Per-stage timing, when the plugin list had a
    /// [`StageTimingPlugin`](super::StageTimingPlugin).
    pub fn stage_timer(&self) -> Option<&StageTimer> {
        self.world.get_resource::<StageTimer>()
    }

    /// The summary of the state reached so far.
    pub fn summary(&mut self) -> RunSummary {
        let v_tolerance = 1e-3;
        let traps = self.world.resource::<TrapDetector>().clone();
        let own_trap_speed = !self
            .world
            .resource::<Scenario>()
            .simulation
            .trap_speed_given;
        // Removed robots count too: their gaps and collisions before they left are part
        // of the run, but they are neither converged nor trapped.
        let mut query = self.world.query::<(
            &Robot,
            &Kinematics,
            &Percept,
            &DesiredVelocity,
            &GapMonitor,
            Has<Removed>,
        )>();
        let mut rows: Vec<_> = query.iter(&self.world).collect();
        rows.sort_by_key(|r| r.0.id);
        let mut analytic = CollisionCounts::default();
        let mut min_gap = f64::INFINITY;
        let mut min_robot_gap = f64::INFINITY;
        let mut switches = 0u64;
        let mut converged = 0usize;
        let mut error_max = 0.0f64;
        let mut trapped = Vec::new();
        for (robot, k, percept, v_des, monitor, removed) in &rows {
            analytic.robot_obstacle += monitor.analytic_obstacle_collisions as u64;
            analytic.robot_robot += monitor.analytic_robot_collisions as u64;
            min_gap = min_gap.min(monitor.min_obstacle_gap);
            min_robot_gap = min_robot_gap.min(monitor.min_robot_gap);
            switches += monitor.switches as u64;
            if *removed {
                continue;
            }
            let error = (k.velocity - v_des.0).length();
            error_max = error_max.max(error);
            let is_converged = error < v_tolerance && percept.closest_obstacle().is_none();
            if is_converged {
                converged += 1;
            }
            // Without `trap_speed` in the file each robot is judged against 1% of its
            // own desired speed: robots regulating to different velocities (goals,
            // groups) have different notions of "no progress".
            let threshold = if own_trap_speed {
                0.01 * v_des.0.length() * traps.window
            } else {
                traps.threshold
            };
            if let Some(displacement) = traps.displacement(robot.id, k.position)
                && displacement < threshold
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
        let monitors: Vec<(u32, &GapMonitor)> = rows.iter().map(|r| (r.0.id, r.4)).collect();
        let mut extras = self.world.resource::<SummaryExtras>().0.clone();
        if let Some(section) = super::group_summary::group_section(
            self.world.resource::<Scenario>(),
            log,
            &monitors,
            &trapped,
        ) {
            extras.insert(super::GROUPS_SECTION.to_string(), section);
        }
        let robots = rows.len();
        let clock = *self.world.resource::<SimClock>();
        let steps = clock.step.min(self.steps);
        let threads = bevy_tasks::ComputeTaskPool::try_get().map_or(1, |p| p.thread_num().max(1));
        let status = if clock.step < self.steps {
            RunStatus::Running
        } else {
            RunStatus::Completed
        };
        RunSummary {
            scenario: self.scenario_name.clone(),
            status,
            interrupted_by: None,
            warnings: Vec::new(),
            robots,
            obstacles: self.obstacle_count,
            arena: self.arena.clone(),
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
            expectations: Vec::new(),
            extras,
        }
    }
}

/// The world every plugin builds on: the clock, the robot model, the resolved scenario,
/// the failure slot, the summary sections, the collision messages, and one entity per
/// robot (in id order) with the components every stage shares.
fn spawn_world(world: &mut World, scenario: &Scenario, robots: &[RobotSpawn]) {
    world.insert_resource(SimClock {
        step: 0,
        dt: scenario.dt,
        record_every: scenario.simulation.record_every,
        final_observation: false,
    });
    world.insert_resource(scenario.robot_model());
    world.insert_resource(scenario.clone());
    world.init_resource::<RunFailure>();
    world.init_resource::<StepPart>();
    world.init_resource::<RunStop>();
    world.init_resource::<SummaryExtras>();
    // Robots that left the world are invisible to every query that does not name them.
    world.register_disabling_component::<Removed>();
    // What every robot and payload carries; `Robot` and `Payload` themselves are fixed
    // and name the entities. `RunFailure` is empty between steps and `SummaryExtras`
    // is filled only when the run finishes.
    let mut snapshot = SnapshotRegistry::default();
    snapshot.resource::<SimClock>("core.clock");
    snapshot.component::<Kinematics>("core.kinematics");
    snapshot.component::<DesiredVelocity>("core.desired_velocity");
    snapshot.component::<Percept>("core.percept");
    snapshot.component::<ForceAccumulator>("core.force");
    snapshot.component::<PaperTerms>("core.paper_terms");
    snapshot.component::<PayloadState>("core.payload_state");
    snapshot.component::<PayloadForce>("core.payload_force");
    world.insert_resource(snapshot);
    MessageRegistry::register_message::<CollisionStarted>(world);
    let v_des = scenario.controller.v_des;
    let navigation = &scenario.navigation;
    world.spawn_batch(robots.iter().enumerate().map(|(id, r)| {
        let v_des = navigation.constant_v_des(id).unwrap_or(v_des);
        let disk = match scenario.robots.get(id) {
            Some(init) => RobotDisk::new(scenario.groups[init.group as usize].body, init.group),
            None => RobotDisk::new(scenario.robot_model(), 0),
        };
        (
            Robot { id: id as u32 },
            Kinematics {
                position: r.position,
                velocity: r.velocity,
            },
            DesiredVelocity(v_des),
            Percept::default(),
            ForceAccumulator::default(),
            disk,
        )
    }));
}

/// Robots spawn with the components the sensing plugin gives every robot (at their
/// defaults, which the plugin sets again), so that they are written once, into the table
/// they keep: bevy keeps a table's storage when its entities move to another, and the
/// empty spawn table of a million robots held 188 MiB.
fn spawn_robots_with_sensing_state(world: &mut World) {
    world.register_required_components::<Robot, NearestGaps>();
    world.register_required_components::<Robot, GapMonitor>();
}

/// Makes the payloads the plugins spawned engine bodies, in id order; `true` if there
/// are any.
fn register_payloads(world: &mut World) -> bool {
    let mut payloads: Vec<(Entity, Payload, PayloadState)> = world
        .query::<(Entity, &Payload, &PayloadState)>()
        .iter(world)
        .map(|(e, p, s)| (e, p.clone(), *s))
        .collect();
    payloads.sort_by_key(|(_, p, _)| p.id);
    for (entity, payload, state) in &payloads {
        world
            .resource_mut::<PhysicsWorld>()
            .add_payload(payload, state);
        if world.get::<PayloadForce>(*entity).is_none() {
            world.entity_mut(*entity).insert(PayloadForce::default());
        }
    }
    !payloads.is_empty()
}
