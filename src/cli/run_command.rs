//! `swarmsim run`: one scenario, start to finish, into a run directory.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use swarmsim_api::Plugin;

use super::RunArgs;
use crate::goals::NavigationSummary;
use crate::record::{RecordFormat, RunStatus, RunSummary, find_resumable};
use crate::run::{
    FinishedRun, InterruptSignal, OpenDirectory, OutputTarget, RunOptions, run_scenario,
};
use crate::scenario::{
    Scenario, ScenarioOverrides, check_scenario_expectations, parse_with_sets, read_scenario_source,
};
use crate::sim::{CHECKPOINT_FILE, Checkpoint, CheckpointPlan, RunOrigin, capped_threads};

/// The hidden test hook: the process kills itself (SIGKILL) right after writing this many
/// checkpoints, so tests can kill a run at a known point.
const KILL_AFTER_CHECKPOINT_VAR: &str = "SWARMSIM_TEST_KILL_AFTER_CHECKPOINT";

/// Runs the scenario with `plugins`, or continues a run (`--resume`); errors are returned
/// as text for `main` to print.
///
/// Warnings (those of `swarmsim check` that need no pair search, a capped thread count,
/// stale staging directories) go to stderr as they are found.
pub fn run_command(args: &RunArgs, plugins: &[Box<dyn Plugin>]) -> Result<FinishedRun, String> {
    let signal = InterruptSignal::install()
        .map_err(|e| format!("cannot install the SIGINT/SIGTERM handlers: {e}"))?;
    let kill_after = std::env::var(KILL_AFTER_CHECKPOINT_VAR)
        .ok()
        .and_then(|v| v.parse().ok());
    let progress = !args.quiet && std::io::stderr().is_terminal();
    let overrides = ScenarioOverrides {
        duration: args.duration,
        seed: args.seed,
    };
    let Some(resume) = &args.resume else {
        let path = args
            .scenario
            .as_ref()
            .ok_or("a scenario file is required (or --resume RUN_DIR)")?;
        let mut scenario = load_with_sets(path, overrides, &args.set)?;
        if let Some(format) = args.format {
            if let Some(why) = format.unavailable() {
                return Err(format!("--format {format}: {why}"));
            }
            scenario.record_format = format;
        }
        refuse_parquet_checkpoints(&scenario)?;
        // Before the run directory exists, so a mistyped key leaves nothing behind.
        check_scenario_expectations(&scenario, plugins).map_err(|e| e.to_string())?;
        let target = args
            .out
            .clone()
            .unwrap_or_else(|| default_target(&scenario));
        let threads = threads_warned(args.threads);
        // A Parquet file is written once, footer last: it cannot be continued, so such a
        // run writes no checkpoint, not even when interrupted.
        let plan = (scenario.record_format == RecordFormat::Csv).then(|| CheckpointPlan {
            origin: RunOrigin {
                scenario_path: path.clone(),
                source: scenario.source.clone(),
                overrides,
                threads: args.threads,
                force: args.force,
            },
            kill_after,
        });
        let options = RunOptions {
            threads,
            progress,
            announce: true,
            records: true,
            checkpoints: plan.as_ref(),
            resume_from: None,
            signals: Some(&signal),
        };
        let open = OpenDirectory::Create {
            target,
            force: args.force,
            inputs: vec![path.clone()],
        };
        let target = OutputTarget::Directory { open, finish: None };
        return run_scenario(&scenario, plugins, options, target).map_err(|e| e.to_string());
    };
    // The scenario given on the command line, if any, is checked against the checkpoint.
    let given = match &args.scenario {
        Some(path) => Some(load_with_sets(path, overrides, &args.set)?),
        None => None,
    };
    let run_dir = match (resume, &args.out, &given) {
        (Some(_), Some(_), _) => {
            return Err(
                "--out and --resume RUN_DIR both name the run directory; give only one".into(),
            );
        }
        (Some(dir), None, _) => dir.clone(),
        (None, Some(out), _) => out.clone(),
        (None, None, Some(scenario)) => default_target(scenario),
        (None, None, None) => {
            return Err("--resume needs RUN_DIR, or the SCENARIO of the run to resume".into());
        }
    };
    if args.format.is_some() {
        return Err("--format cannot change the format of a run being resumed".into());
    }
    let resumable = find_resumable(&run_dir).map_err(|e| e.to_string())?;
    let checkpoint = Checkpoint::read(&resumable.dir).map_err(|e| e.to_string())?;
    let file = resumable.dir.join(CHECKPOINT_FILE);
    let version = env!("CARGO_PKG_VERSION");
    if checkpoint.swarmsim_version != version {
        return Err(format!(
            "{} was written by swarmsim {}; this is swarmsim {version}, which may compute different numbers: resume it with the version that started it",
            file.display(),
            checkpoint.swarmsim_version
        ));
    }
    let origin = checkpoint.origin.clone();
    let mut scenario = match given {
        Some(scenario) => scenario,
        None => parse_with_sets(
            &origin.scenario_path,
            origin.source.clone(),
            &args.set,
            ScenarioOverrides {
                duration: args.duration.or(origin.overrides.duration),
                seed: args.seed.or(origin.overrides.seed),
            },
        )
        .map_err(|e| e.to_string())?,
    };
    if scenario.resolved_hash() != checkpoint.scenario_hash {
        return Err(format!(
            "the scenario differs from the one {} was written for ({}{}): a changed file, --set, --duration or --seed would not continue the same run; resume with the scenario as it was, or start a new run",
            file.display(),
            origin.scenario_path.display(),
            override_text(&origin.overrides)
        ));
    }
    // The same resolved scenario: the run keeps the text it was started from (its
    // scenario.toml), whatever comments or layout the file has now.
    scenario.source = origin.source.clone();
    check_scenario_expectations(&scenario, plugins).map_err(|e| e.to_string())?;
    let threads = threads_warned(args.threads.or(origin.threads));
    let force = args.force || origin.force;
    eprintln!(
        "resuming {} at t = {} s of {} s, from {}",
        resumable.target.display(),
        checkpoint.sim_time,
        crate::record::step_time(scenario.steps, scenario.dt),
        file.display()
    );
    let plan = CheckpointPlan { origin, kill_after };
    let options = RunOptions {
        threads,
        progress,
        announce: true,
        records: true,
        checkpoints: Some(&plan),
        resume_from: Some(&checkpoint),
        signals: Some(&signal),
    };
    let open = OpenDirectory::Adopt {
        resumable,
        force,
        inputs: args.scenario.iter().cloned().collect(),
    };
    let target = OutputTarget::Directory { open, finish: None };
    run_scenario(&scenario, plugins, options, target).map_err(|e| e.to_string())
}

/// The scenario at `path` with the `--set` overrides applied to its text (so the
/// checkpoint's copy of the text holds them), then `--duration`/`--seed`.
fn load_with_sets(
    path: &Path,
    overrides: ScenarioOverrides,
    sets: &[(String, toml::Value)],
) -> Result<Scenario, String> {
    let source = read_scenario_source(path).map_err(|e| e.to_string())?;
    parse_with_sets(path, source, sets, overrides).map_err(|e| e.to_string())
}

/// Checkpoints continue CSV files only: a Parquet file gets its footer once, at the end.
fn refuse_parquet_checkpoints(scenario: &Scenario) -> Result<(), String> {
    match scenario.checkpoint_every {
        Some(every) if scenario.record_format == RecordFormat::Parquet => Err(format!(
            "{}: `output.checkpoint_every` = {every} needs CSV records, but the run writes Parquet (`output.format` or --format): a Parquet file is closed once, at the end, and cannot be continued after a resume",
            scenario.path.display()
        )),
        _ => Ok(()),
    }
}

/// `runs/<scenario name>`.
fn default_target(scenario: &Scenario) -> PathBuf {
    PathBuf::from("runs").join(&scenario.name)
}

/// The thread count to use, with a warning on stderr when it was capped.
fn threads_warned(requested: Option<usize>) -> Option<usize> {
    let (threads, capped) = capped_threads(requested);
    if let Some(warning) = capped {
        eprintln!("warning: {warning}");
    }
    threads
}

/// `, --duration 5 --seed 3` for the overrides a run was started with.
fn override_text(overrides: &ScenarioOverrides) -> String {
    let mut text = String::new();
    if let Some(d) = overrides.duration {
        text += &format!(" --duration {d}");
    }
    if let Some(s) = overrides.seed {
        text += &format!(" --seed {s}");
    }
    text
}

/// The short human summary printed on stdout.
pub fn human_summary(summary: &RunSummary, out: Option<&std::path::Path>) -> String {
    let gap = summary
        .min_gap
        .map_or("none sensed".to_string(), |g| format!("{g:.4} m"));
    let mut text = format!(
        "{}: {} robots, {} obstacles, {} steps ({} s) in {:.2} s wall, {:.3e} robot-steps/s on {} threads\n\
         collisions: robot-obstacle {}, robot-robot {} (analytic: {}, {})\n\
         min gap {gap}, converged {}/{}, trapped {}, final |v - v_des| max {:.2e} m/s, switches {}\n",
        summary.scenario,
        summary.robots,
        summary.obstacles,
        summary.steps,
        summary.sim_time,
        summary.wall_time_s,
        summary.robot_steps_per_s,
        summary.threads,
        summary.collisions.robot_obstacle,
        summary.collisions.robot_robot,
        summary.analytic_collisions.robot_obstacle,
        summary.analytic_collisions.robot_robot,
        summary.converged,
        summary.robots,
        summary.trapped.count,
        summary.final_velocity_error_max,
        summary.switches,
    );
    let navigation = summary.extras.get("navigation").cloned();
    if let Some(nav) = navigation.and_then(|v| serde_json::from_value::<NavigationSummary>(v).ok())
    {
        text += &nav.human_line();
    }
    for t in summary.trapped.robots.iter().take(10) {
        text += &format!(
            "  trapped: robot {} at ({:.3}, {:.3}), moved {:.4} m in the last {} s\n",
            t.robot, t.x, t.y, t.displacement, summary.trapped.window_s
        );
    }
    if summary.trapped.robots.len() > 10 {
        text += &format!(
            "  ... {} more in summary.json\n",
            summary.trapped.robots.len() - 10
        );
    }
    if summary.status == RunStatus::Interrupted {
        text += &format!(
            "status: interrupted by {} at t = {} s\n",
            summary.interrupted_by.as_deref().unwrap_or("a signal"),
            summary.sim_time
        );
    }
    if !summary.expectations.is_empty() {
        let failed: Vec<&str> = summary
            .expectations
            .iter()
            .filter(|e| !e.pass)
            .map(|e| e.key.as_str())
            .collect();
        text += &format!(
            "expectations: {} of {} hold{}\n",
            summary.expectations.len() - failed.len(),
            summary.expectations.len(),
            if failed.is_empty() {
                String::new()
            } else {
                format!(" (failed: {})", failed.join(", "))
            }
        );
    }
    if let Some(out) = out {
        text += &format!("output: {}\n", out.display());
    }
    text
}
