//! Wall time of the robot models against one group of double integrators, on the
//! 10k swarm of `scenarios/swarm/swarm_10k_poisson_field.toml` (docs/performance.md#robot-models).
//!
//! The swarms are stepped in the same process, in turns of a few steps each, so that the
//! machine's speed, which drifts by tens of percent over minutes on a shared machine,
//! moves under all of them alike. It prints each swarm's total time over 600 steps and
//! its ratio to the double integrators'. Run with
//! `cargo bench --features bench --bench robot_models [-- THREADS]` (default 1).

use std::path::PathBuf;
use std::time::Instant;

use swarmsim::default_plugins;
use swarmsim::scenario::{ScenarioOverrides, load_scenario};
use swarmsim::sim::{Simulation, SimulationOptions, init_thread_pool};

/// Steps each swarm takes, and steps per turn.
const STEPS: u64 = 600;
const TURN: u64 = 10;

/// The drives' keys: wheel base 0.2 m, wheels up to 0.3 m/s, the default look-ahead.
const DRIVE_KEYS: &str =
    "kinematics = \"differential-drive\"\nwheel_base = 0.2\nmax_wheel_speed = 0.3\n";

/// A `[[spawn]]` grid of 5,000 robots over the lower or the upper half of the field.
fn half_grid(upper: bool, extra: &str) -> String {
    let (y0, y1) = if upper { (56.18, 112.36) } else { (0.0, 56.18) };
    format!(
        "[[spawn]]\nkind = \"grid\"\ncount = 5000\nmin = [0.0, {y0}]\nmax = [112.36, {y1}]\n\
         min_spacing = 0.5\njitter = 0.05\n{extra}\n"
    )
}

/// The three swarms as scenario texts: the shipped file's header (its field, gains and
/// robot), without its trajectory rows and expectations, and two half grids.
fn swarms() -> Vec<(&'static str, String)> {
    let root = env!("CARGO_MANIFEST_DIR");
    let shipped = std::fs::read_to_string(format!(
        "{root}/scenarios/swarm/swarm_10k_poisson_field.toml"
    ))
    .expect("the 10k scenario is shipped");
    let header = shipped
        .split("[[spawn]]")
        .next()
        .expect("the scenario has a header")
        .replace("record_every = 500", "record_every = 1000000");
    let drive_header = header.replace(
        "sensing_range = 0.5\n",
        &format!("sensing_range = 0.5\n{DRIVE_KEYS}"),
    );
    let drive_group = format!("group = \"drives\"\nrobot_radius = 0.15\n{DRIVE_KEYS}");
    vec![
        (
            "one group of double integrators (r 0.1 m)",
            format!("{header}{}{}", half_grid(false, ""), half_grid(true, "")),
        ),
        (
            "half double integrators (r 0.1 m), half differential drives (r 0.15 m)",
            format!(
                "{header}{}{}",
                half_grid(false, ""),
                half_grid(true, &drive_group)
            ),
        ),
        (
            "all differential drives (r 0.1 m)",
            format!(
                "{drive_header}{}{}",
                half_grid(false, ""),
                half_grid(true, "")
            ),
        ),
    ]
}

fn main() {
    let threads = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(1);
    init_thread_pool(Some(threads));
    let dir: PathBuf =
        std::env::temp_dir().join(format!("swarmsim-robot-models-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let plugins = default_plugins();
    let swarms = swarms();
    let mut sims: Vec<Simulation> = swarms
        .iter()
        .enumerate()
        .map(|(i, (_, text))| {
            let path = dir.join(format!("swarm_{i}.toml"));
            std::fs::write(&path, text).expect("the scenario is written");
            let scenario = load_scenario(&path, ScenarioOverrides::default())
                .expect("the swarm is a valid scenario");
            Simulation::new(&scenario, &plugins, SimulationOptions::default())
                .expect("the swarm builds")
        })
        .collect();
    std::fs::remove_dir_all(&dir).ok();
    let mut seconds = vec![0.0; sims.len()];
    for turn in 0..STEPS / TURN {
        // Each turn starts with another swarm, so none always follows the same one.
        for k in 0..sims.len() {
            let i = (k + turn as usize) % sims.len();
            let start = Instant::now();
            for _ in 0..TURN {
                sims[i].step().expect("the swarm steps");
            }
            seconds[i] += start.elapsed().as_secs_f64();
        }
    }
    println!("{STEPS} steps, {threads} thread(s), turns of {TURN} steps:");
    for ((name, _), s) in swarms.iter().zip(&seconds) {
        println!(
            "  {name}: {s:.3} s, {:.3} of the double integrators",
            s / seconds[0]
        );
    }
}
