//! `swarmsim run`: one scenario, start to finish, into a run directory.

use std::io::IsTerminal;
use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressStyle};
use swarmsim_api::Plugin;

use super::RunArgs;
use crate::record::{RunDirectory, RunSummary};
use crate::scenario::{ScenarioOverrides, load_scenario};
use crate::sim::{Simulation, SimulationOptions, init_thread_pool};

/// Runs the scenario with `plugins`; errors are returned as text for `main` to print.
pub fn run_command(
    args: &RunArgs,
    plugins: &[Box<dyn Plugin>],
) -> Result<(RunSummary, PathBuf), String> {
    let overrides = ScenarioOverrides {
        duration: args.duration,
        seed: args.seed,
    };
    let scenario = load_scenario(&args.scenario, overrides).map_err(|e| e.to_string())?;
    let target = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("runs").join(&scenario.name));
    let directory = RunDirectory::create(&target, args.force).map_err(|e| e.to_string())?;
    init_thread_pool(args.threads);
    let mut sim = Simulation::new(
        &scenario,
        plugins,
        SimulationOptions {
            output_dir: Some(directory.path().to_path_buf()),
        },
    )
    .map_err(|e| e.to_string())?;
    let bar = (!args.quiet && std::io::stderr().is_terminal()).then(|| {
        let bar = ProgressBar::new(sim.steps());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}")
                .expect("valid template"),
        );
        bar
    });
    let result = sim.run(|step| {
        if let Some(bar) = &bar
            && step % 64 == 0
        {
            bar.set_position(step);
        }
    });
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let summary = result.map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(directory.path().join("summary.json"), json + "\n")
        .map_err(|e| format!("cannot write summary.json: {e}"))?;
    let out = directory
        .commit()
        .map_err(|e| format!("cannot move the run into {}: {e}", target.display()))?;
    Ok((summary, out))
}

/// The short human summary printed on stdout.
pub fn human_summary(summary: &RunSummary, out: &std::path::Path) -> String {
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
    text + &format!("output: {}\n", out.display())
}
