//! Sensor noise of the flocking plugin's range-and-bearing sensor: drawn from a stream
//! named after the sensor and seeded from the scenario, so a noisy run repeats exactly,
//! the noise changes the run, and another seed changes it again.

use crate::common;

use swarmsim_flocking::{FlockMetrics, FlockMetricsHistory};

/// The open arena for 10 s with `noise` added to the plugin table, the robots placed as
/// the file's seed places them, and the plugin told `noise_seed`: the robots are placed
/// while the file is parsed, so only the noise stream sees the replaced seed.
fn run_open_arena(noise: &str, noise_seed: u64) -> Vec<(f64, FlockMetrics)> {
    let text = std::fs::read_to_string(common::scenario_path("flocking/open_arena.toml")).unwrap();
    let text = text.replace(
        "[plugins.flocking]\n",
        &format!("[plugins.flocking]\n{noise}\n"),
    );
    let mut scenario = common::parse(&text);
    scenario.steps = (10.0 / scenario.dt).round() as u64;
    scenario.seed = noise_seed;
    let (sim, _) = common::run(&scenario);
    sim.world().resource::<FlockMetricsHistory>().rows.clone()
}

#[test]
fn noisy_runs_repeat_exactly_and_depend_on_noise_and_seed() {
    let noise = "noise = { range_sd = 0.005, bearing_sd_deg = 2.0, velocity_sd = 0.002 }";
    let seed = common::load("flocking/open_arena.toml").seed;
    let noisy = run_open_arena(noise, seed);
    assert_eq!(
        noisy,
        run_open_arena(noise, seed),
        "same seed, same noise: same run"
    );
    let clean = run_open_arena("", seed);
    assert_ne!(noisy, clean, "noise must change the run");
    assert_eq!(
        noisy[0], clean[0],
        "the initial state does not depend on sensor noise"
    );
    let other_seed = run_open_arena(noise, seed + 1);
    assert_eq!(noisy[0], other_seed[0], "same placement");
    assert_ne!(noisy, other_seed, "another seed, other noise");
    // Modest noise still aligns the flock and keeps it together.
    let last = noisy.last().unwrap().1;
    assert!(last.order > 0.99 && last.components == 1, "{last:?}");
}
