//! `swarmsim bench`: throughput of the full pipeline, of the reference integrator and, for
//! the crowd, of the engine alone.

use std::time::{Duration, Instant};

use serde::Serialize;

use swarmsim_api::Plugin;

use crate::physics::{EngineAlone, PhysicsWorld};
use crate::reference::ReferenceIntegrator;
use crate::scenario::{BenchDensity, BenchScenarioParams, Scenario};
use crate::sim::{Simulation, SimulationOptions, StageTimer, StageTimingPlugin, init_thread_pool};

/// Arguments of `swarmsim bench`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchArgs {
    /// Robots.
    #[arg(long, default_value_t = 10_000)]
    pub robots: usize,
    /// Obstacles [default: one per 11.56 m² of robot area, about 0.087 per robot when sparse].
    #[arg(long)]
    pub obstacles: Option<usize>,
    /// Robot packing: `sparse` (about 1 m apart), `dense` (about 0.5 m apart) or `crowd`
    /// (0.201 m apart, radius 0.1 m, moving at random without robot avoidance, no
    /// obstacles: every robot in contact reach; also measures the engine alone).
    #[arg(long, value_enum, default_value_t = BenchDensity::Sparse)]
    pub density: BenchDensity,
    /// Worker threads, at least 1; more than the core count is capped at it, with a
    /// warning [default: all cores].
    #[arg(long, value_parser = super::threads_arg)]
    pub threads: Option<usize>,
    /// Timed steps per run.
    #[arg(long, default_value_t = 200)]
    pub steps: u64,
    /// Untimed steps before the timed ones (the engine builds its contact pairs on the first).
    #[arg(long, default_value_t = 5)]
    pub warmup: u64,
    /// Runs of each integrator; the report gives medians.
    #[arg(long, default_value_t = 3)]
    pub runs: usize,
    /// Put the swarm and the field inside a box arena (four walls 0.4 m outside them).
    #[arg(long)]
    pub arena: bool,
    /// Sense obstacles with a ray sensor of this many beams (random phase per robot).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=36_000))]
    pub rays: Option<u32>,
    /// Turn every noise source on (range, bearing, odometry, actuation, 2 steps of
    /// latency; with the exact sensor also missed detections and range bias).
    #[arg(long)]
    pub noise: bool,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Wall time per robot-step of each stage (µs), keyed by stage name.
#[derive(Serialize, Clone, Copy, Debug, Default, PartialEq)]
pub struct StageSplit {
    /// Sensing, the neighbour grid and exact-gap monitoring.
    pub sense: f64,
    /// Planners writing desired velocities (goal seeking).
    pub plan: f64,
    /// The controller.
    pub control: f64,
    /// Saturation, trajectory rows and handing forces to the engine.
    pub actuate: f64,
    /// The engine step.
    pub physics: f64,
    /// Engine state back into the ECS.
    pub writeback: f64,
    /// Contact events into collisions.
    pub events: f64,
    /// Event rows and counts.
    pub record: f64,
}

impl StageSplit {
    fn from_totals(totals: &[Duration; 8], robot_steps: f64) -> Self {
        let us = |i: usize| totals[i].as_secs_f64() * 1e6 / robot_steps;
        Self {
            sense: us(0),
            plan: us(1),
            control: us(2),
            actuate: us(3),
            physics: us(4),
            writeback: us(5),
            events: us(6),
            record: us(7),
        }
    }

    fn values(&self) -> [f64; 8] {
        [
            self.sense,
            self.plan,
            self.control,
            self.actuate,
            self.physics,
            self.writeback,
            self.events,
            self.record,
        ]
    }

    fn from_values(v: [f64; 8]) -> Self {
        Self {
            sense: v[0],
            plan: v[1],
            control: v[2],
            actuate: v[3],
            physics: v[4],
            writeback: v[5],
            events: v[6],
            record: v[7],
        }
    }
}

/// The report of `swarmsim bench`; the field names are the stable JSON keys.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct BenchReport {
    /// Robots.
    pub robots: usize,
    /// Obstacles.
    pub obstacles: usize,
    /// Worker threads.
    pub threads: usize,
    /// Timed steps per run.
    pub steps: u64,
    /// Time step (s).
    pub dt: f64,
    /// Robot packing.
    pub density: BenchDensity,
    /// Whether a box arena encloses the world (its four walls count as obstacles).
    pub arena: bool,
    /// Beams of the ray sensor; null for the exact sensor.
    pub rays: Option<u32>,
    /// Whether every noise source was on.
    pub noise: bool,
    /// Runs of each integrator.
    pub runs: usize,
    /// Untimed steps before the timed ones, per run.
    pub warmup_steps: u64,
    /// Full pipeline: robots x steps / wall seconds, median over runs.
    pub robot_steps_per_s: f64,
    /// Reference integrator, median over runs.
    pub reference_robot_steps_per_s: f64,
    /// Full-pipeline wall time over reference wall time for the same work (the reference
    /// is the limit, so this is at least about 1).
    pub ratio_to_reference: f64,
    /// Simulated seconds per wall second of the full pipeline.
    pub real_time_factor: f64,
    /// Peak resident set size of the whole process (MiB, `VmHWM`).
    pub peak_rss_mb: f64,
    /// Full pipeline µs per robot-step by stage, median over runs per stage.
    pub stages_us_per_robot_step: StageSplit,
    /// Full pipeline robot-steps/s of every run.
    pub runs_robot_steps_per_s: Vec<f64>,
    /// Reference robot-steps/s of every run.
    pub runs_reference_robot_steps_per_s: Vec<f64>,
    /// The crowd only: the same robot bodies, colliders and initial velocities stepped by
    /// rapier alone (no sensing, controller or collision bookkeeping), median
    /// robot-steps/s; null for the other layouts.
    pub engine_alone_robot_steps_per_s: Option<f64>,
    /// Full-pipeline wall time over engine-alone wall time, of the medians (at least
    /// about 1); null without an engine-alone measure.
    pub ratio_to_engine_alone: Option<f64>,
    /// Engine-alone robot-steps/s of every run (empty for the other layouts).
    pub runs_engine_alone_robot_steps_per_s: Vec<f64>,
    /// Robots the physics engine held bodies for in the last timed step (the others were
    /// clear of every contact and moved freely).
    pub engine_robots: usize,
    /// Seconds spent generating and validating the scenario.
    pub scenario_setup_s: f64,
}

fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    match sorted.len() {
        0 => 0.0,
        n if n % 2 == 1 => sorted[n / 2],
        n => 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]),
    }
}

/// Peak resident set size of this process in MiB, from `/proc/self/status` (0 where the
/// file does not exist).
pub fn peak_rss_mb() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|line| line.strip_prefix("VmHWM:"))
        .and_then(|rest| {
            rest.trim()
                .trim_end_matches("kB")
                .trim()
                .parse::<f64>()
                .ok()
        })
        .map_or(0.0, |kib| kib / 1024.0)
}

/// One timed run of the full pipeline: robot-steps/s, the stage split, and how many robots
/// the engine held bodies for in the last step.
fn run_pipeline(
    scenario: &Scenario,
    plugins: &[Box<dyn Plugin>],
    warmup: u64,
    steps: u64,
) -> Result<(f64, StageSplit, usize), String> {
    let mut sim = Simulation::new(scenario, plugins, SimulationOptions::default())
        .map_err(|e| e.to_string())?;
    for _ in 0..warmup {
        sim.step().map_err(|e| e.to_string())?;
    }
    let timer = |sim: &Simulation| sim.stage_timer().expect("timed").clone();
    let before = timer(&sim).totals;
    let start = Instant::now();
    for _ in 0..steps {
        sim.step().map_err(|e| e.to_string())?;
    }
    let wall = start.elapsed().as_secs_f64();
    let after: StageTimer = timer(&sim);
    let mut totals = [Duration::ZERO; 8];
    for (i, total) in totals.iter_mut().enumerate() {
        *total = after.totals[i] - before[i];
    }
    let robot_steps = (scenario.robots.len() as u64 * steps) as f64;
    let in_engine = sim.world().resource::<PhysicsWorld>().robots_in_engine();
    Ok((
        robot_steps / wall,
        StageSplit::from_totals(&totals, robot_steps),
        in_engine,
    ))
}

/// Robot-steps/s of `steps` calls of `step` for `robots` robots, after `warmup` untimed
/// calls.
fn timed_rate(robots: usize, warmup: u64, steps: u64, mut step: impl FnMut()) -> f64 {
    for _ in 0..warmup {
        step();
    }
    let start = Instant::now();
    for _ in 0..steps {
        step();
    }
    let wall = start.elapsed().as_secs_f64();
    (robots as u64 * steps) as f64 / wall
}

/// One timed run of the reference integrator: robot-steps/s.
fn run_reference(scenario: &Scenario, warmup: u64, steps: u64) -> f64 {
    let mut reference = ReferenceIntegrator::new(scenario);
    timed_rate(scenario.robots.len(), warmup, steps, || reference.step())
}

/// One timed run of the engine alone on the scenario's robots: robot-steps/s.
fn run_engine_alone(scenario: &Scenario, warmup: u64, steps: u64) -> f64 {
    let mut engine = EngineAlone::for_scenario(scenario);
    timed_rate(scenario.robots.len(), warmup, steps, || engine.step())
}

/// Builds the scenario, runs the full pipeline with `plugins` (timed by stage), the
/// reference integrator and, for the crowd, the engine alone, interleaved, `args.runs`
/// times each, and returns the medians.
pub fn bench(args: &BenchArgs, mut plugins: Vec<Box<dyn Plugin>>) -> Result<BenchReport, String> {
    if args.robots == 0 || args.steps == 0 || args.runs == 0 {
        return Err("--robots, --steps and --runs must be at least 1".to_string());
    }
    if args.density == BenchDensity::Crowd && args.obstacles.is_some_and(|n| n > 0) {
        return Err(format!(
            "--obstacles {}: the crowd has no obstacles (they would take the robots' grid places); leave --obstacles out or use --density sparse or dense",
            args.obstacles.unwrap_or_default()
        ));
    }
    if !plugins.iter().any(|p| p.name() == StageTimingPlugin.name()) {
        plugins.push(Box::new(StageTimingPlugin));
    }
    let (requested, capped) = crate::sim::capped_threads(args.threads);
    if let Some(warning) = capped {
        eprintln!("warning: {warning}");
    }
    let threads = init_thread_pool(requested);
    let params = BenchScenarioParams {
        robots: args.robots,
        obstacles: args.obstacles,
        density: args.density,
        steps: args.warmup + args.steps,
        arena: args.arena,
        rays: args.rays,
        noise: args.noise,
    };
    let setup = Instant::now();
    let scenario = params
        .scenario()
        .map_err(|e| format!("cannot generate the bench scenario: {e}"))?;
    let scenario_setup_s = setup.elapsed().as_secs_f64();
    let mut full = Vec::with_capacity(args.runs);
    let mut reference = Vec::with_capacity(args.runs);
    let mut splits = Vec::with_capacity(args.runs);
    let mut engine_alone = Vec::new();
    let mut engine_robots = 0;
    for _ in 0..args.runs {
        let (rate, split, in_engine) = run_pipeline(&scenario, &plugins, args.warmup, args.steps)?;
        full.push(rate);
        engine_robots = in_engine;
        splits.push(split.values());
        reference.push(run_reference(&scenario, args.warmup, args.steps));
        if args.density == BenchDensity::Crowd {
            engine_alone.push(run_engine_alone(&scenario, args.warmup, args.steps));
        }
    }
    let engine_alone_robot_steps_per_s = (!engine_alone.is_empty()).then(|| median(&engine_alone));
    let stage = |i: usize| median(&splits.iter().map(|s| s[i]).collect::<Vec<_>>());
    let robot_steps_per_s = median(&full);
    let reference_robot_steps_per_s = median(&reference);
    Ok(BenchReport {
        robots: scenario.robots.len(),
        obstacles: scenario.obstacles.len(),
        threads,
        steps: args.steps,
        dt: scenario.dt,
        density: args.density,
        arena: args.arena,
        rays: args.rays,
        noise: args.noise,
        runs: args.runs,
        warmup_steps: args.warmup,
        robot_steps_per_s,
        reference_robot_steps_per_s,
        ratio_to_reference: reference_robot_steps_per_s / robot_steps_per_s,
        real_time_factor: robot_steps_per_s / scenario.robots.len() as f64 * scenario.dt,
        peak_rss_mb: peak_rss_mb(),
        stages_us_per_robot_step: StageSplit::from_values(std::array::from_fn(stage)),
        runs_robot_steps_per_s: full,
        runs_reference_robot_steps_per_s: reference,
        engine_alone_robot_steps_per_s,
        ratio_to_engine_alone: engine_alone_robot_steps_per_s
            .map(|alone| alone / robot_steps_per_s),
        runs_engine_alone_robot_steps_per_s: engine_alone,
        engine_robots,
        scenario_setup_s,
    })
}

/// The report as a human-readable table.
pub fn bench_table(report: &BenchReport) -> String {
    let mut text = format!(
        "swarmsim bench: {} robots, {} obstacles ({}{}{}{}), {} threads, dt = {} s, {} timed steps after {} warm-up, median of {} runs\n\n",
        report.robots,
        report.obstacles,
        report.density.name(),
        if report.arena { ", box arena" } else { "" },
        report
            .rays
            .map_or(String::new(), |n| format!(", {n}-beam ray sensor")),
        if report.noise {
            ", every noise source on"
        } else {
            ""
        },
        report.threads,
        report.dt,
        report.steps,
        report.warmup_steps,
        report.runs
    );
    text += &format!(
        "{:<22} {:>14}\n{:<22} {:>14}\n{:<22} {:>14}\n{:<22} {:>14}\n{:<22} {:>14}\n{:<22} {:>14}\n\n",
        "full pipeline",
        format!("{:.3e} robot-steps/s", report.robot_steps_per_s),
        "reference",
        format!("{:.3e} robot-steps/s", report.reference_robot_steps_per_s),
        "time ratio to ref.",
        format!("{:.2}x", report.ratio_to_reference),
        "real-time factor",
        format!("{:.2}x", report.real_time_factor),
        "peak RSS",
        format!("{:.0} MiB", report.peak_rss_mb),
        "robots in the engine",
        format!("{} of {}", report.engine_robots, report.robots),
    );
    if let (Some(alone), Some(ratio)) = (
        report.engine_alone_robot_steps_per_s,
        report.ratio_to_engine_alone,
    ) {
        text.truncate(text.trim_end().len());
        text += &format!(
            "\n{:<22} {:>14}\n{:<22} {:>14}\n\n",
            "engine alone",
            format!("{alone:.3e} robot-steps/s"),
            "time ratio to engine",
            format!("{ratio:.2}x"),
        );
    }
    text += "stage       µs per robot-step   share\n";
    let values = report.stages_us_per_robot_step.values();
    let total: f64 = values.iter().sum();
    for (name, value) in StageTimer::NAMES.iter().zip(values) {
        let share = if total > 0.0 {
            100.0 * value / total
        } else {
            0.0
        };
        text += &format!("{name:<11} {value:>18.4} {share:>6.1}%\n");
    }
    text + &format!("{:<11} {total:>18.4}\n", "total")
}

/// Runs `swarmsim bench` with `plugins` (the binary's plugin list).
pub fn bench_command(args: &BenchArgs, plugins: Vec<Box<dyn Plugin>>) -> Result<(), String> {
    let report = bench(args, plugins)?;
    if args.json {
        let json = serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?;
        super::write_stdout(&(json + "\n"))
    } else {
        super::write_stdout(&bench_table(&report))
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use swarmsim_api::{PluginContext, PluginError};

    use super::*;

    /// Builds of [`CountingPlugin`] so far.
    static BUILDS: AtomicUsize = AtomicUsize::new(0);

    /// A plugin built for every scenario that only counts its builds.
    struct CountingPlugin;

    impl Plugin for CountingPlugin {
        fn name(&self) -> &'static str {
            "counting"
        }
        fn summary(&self) -> &'static str {
            "counts its builds"
        }
        fn example_config(&self) -> &'static str {
            ""
        }
        fn always_built(&self) -> bool {
            true
        }
        fn build(&self, _: toml::Value, _: &mut PluginContext<'_>) -> Result<(), PluginError> {
            BUILDS.fetch_add(1, Ordering::SeqCst);
            Ok(())
        }
    }

    #[test]
    fn bench_builds_the_plugins_it_is_given() {
        let args = BenchArgs {
            robots: 50,
            obstacles: None,
            density: BenchDensity::Sparse,
            threads: Some(1),
            steps: 2,
            warmup: 1,
            runs: 3,
            arena: false,
            rays: None,
            noise: false,
            json: true,
        };
        let mut plugins = crate::default_plugins();
        plugins.push(Box::new(CountingPlugin));
        let report = bench(&args, plugins).expect("the bench runs");
        // One simulation per run of the full pipeline, each built from the given list.
        assert_eq!(BUILDS.load(Ordering::SeqCst), 3);
        assert_eq!(report.runs_robot_steps_per_s.len(), 3);
    }
}
