//! The example plugins through the real simulator, with the default plugins, as the
//! `swarmsim-examples` binary builds them.

use std::path::PathBuf;
use std::process::Command;

use swarmsim::record::RunSummary;
use swarmsim::scenario::{Scenario, ScenarioOverrides, load_scenario};
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::{DVec2, Kinematics, Robot};
use swarmsim_examples::{ProximityReadings, example_plugins};

fn load(name: &str) -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(name);
    load_scenario(&path, ScenarioOverrides::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn simulation(scenario: &Scenario) -> Simulation {
    let mut plugins = swarmsim::default_plugins();
    plugins.extend(example_plugins());
    Simulation::new(scenario, &plugins, SimulationOptions::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Robot positions by id.
fn positions(sim: &mut Simulation) -> Vec<DVec2> {
    let world = sim.world_mut();
    let mut rows: Vec<(u32, DVec2)> = world
        .query::<(&Robot, &Kinematics)>()
        .iter(world)
        .map(|(r, k)| (r.id, k.position))
        .collect();
    rows.sort_by_key(|r| r.0);
    rows.into_iter().map(|r| r.1).collect()
}

/// Each robot's nearest-neighbour centre distance.
fn nearest_distances(p: &[DVec2]) -> Vec<f64> {
    (0..p.len())
        .map(|i| {
            (0..p.len())
                .filter(|&j| j != i)
                .map(|j| (p[j] - p[i]).length())
                .fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// Area of the axis-aligned box around the robots (m^2).
fn box_area(p: &[DVec2]) -> f64 {
    let lo = p.iter().fold(DVec2::splat(f64::INFINITY), |a, q| a.min(*q));
    let hi = p
        .iter()
        .fold(DVec2::splat(f64::NEG_INFINITY), |a, q| a.max(*q));
    (hi - lo).x * (hi - lo).y
}

/// No engine collision of either kind, and every robot kept a positive gap.
fn assert_collision_free(summary: &RunSummary) {
    assert_eq!(summary.collisions.robot_robot, 0);
    assert_eq!(summary.collisions.robot_obstacle, 0);
    assert!(
        summary.min_gap.is_some_and(|g| g > 0.0),
        "{:?}",
        summary.min_gap
    );
}

#[test]
fn dispersion_spreads_the_clump_until_no_robot_detects_another() {
    let scenario = load("dispersion.toml");
    let mut sim = simulation(&scenario);
    let start = positions(&mut sim);
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    let end = positions(&mut sim);
    let (before, after) = (nearest_distances(&start), nearest_distances(&end));
    let mean = |d: &[f64]| d.iter().sum::<f64>() / d.len() as f64;
    let min_after = after.iter().copied().fold(f64::INFINITY, f64::min);
    let (area_before, area_after) = (box_area(&start), box_area(&end));
    println!(
        "nearest-neighbour distance: mean {:.3} -> {:.3} m, min {min_after:.3} m; box area {area_before:.2} -> {area_after:.2} m^2; min obstacle gap {:?}",
        mean(&before),
        mean(&after),
        summary.min_gap
    );
    // Rim to rim, robots end beyond most of the ring's 0.5 m range: centres 2 r + 0.5 apart
    // when nothing is detected; noise and the damped approach leave them slightly short.
    assert!(min_after > 0.2 + 0.4, "closest pair {min_after} m apart");
    assert!(
        area_after > 4.0 * area_before,
        "{area_before} -> {area_after}"
    );
    assert_collision_free(&summary);
    assert_dispersion_section(&mut sim, &summary);
}

/// The `dispersion` summary section counts the robots whose ring detects something in
/// the final state, as the readings left in the world say.
fn assert_dispersion_section(sim: &mut Simulation, summary: &RunSummary) {
    let section = &summary.extras["dispersion"];
    let world = sim.world_mut();
    let readings: Vec<Vec<f64>> = world
        .query::<&ProximityReadings>()
        .iter(world)
        .map(|r| r.0.clone())
        .collect();
    let range = world.resource::<swarmsim_examples::ProximityRing>().range;
    let detecting = readings
        .iter()
        .filter(|r| r.iter().any(|g| *g < range))
        .count();
    assert_eq!(section["robots"], readings.len(), "{section}");
    assert_eq!(section["detecting_robots"], detecting, "{section}");
}

#[test]
fn dispersion_in_a_box_arena_fills_the_box_and_keeps_off_its_walls() {
    let scenario = load("dispersion_arena.toml");
    let mut sim = simulation(&scenario);
    let start = positions(&mut sim);
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    let end = positions(&mut sim);
    // The free space is [-3, 3]^2; count the 1 m cells of it that hold a robot's centre.
    let occupied = |p: &[DVec2]| {
        let mut cells: Vec<(i64, i64)> = p
            .iter()
            .map(|q| ((q.x + 3.0).floor() as i64, (q.y + 3.0).floor() as i64))
            .collect();
        cells.sort_unstable();
        cells.dedup();
        cells.len()
    };
    let (before, after) = (nearest_distances(&start), nearest_distances(&end));
    let mean = |d: &[f64]| d.iter().sum::<f64>() / d.len() as f64;
    let wall_clearance = end
        .iter()
        .map(|q| 3.0 - q.x.abs().max(q.y.abs()) - 0.1)
        .fold(f64::INFINITY, f64::min);
    println!(
        "occupied 1 m cells {} -> {} of 36; nearest-neighbour distance: mean {:.3} -> {:.3} m; closest robot to a wall {wall_clearance:.3} m; min gap {:?}",
        occupied(&start),
        occupied(&end),
        mean(&before),
        mean(&after),
        summary.min_gap
    );
    // 64 robots start in 9 cells of one corner; spread evenly they would hold all 36.
    assert_eq!(occupied(&start), 9);
    assert!(occupied(&end) >= 30, "{} cells", occupied(&end));
    assert!(
        mean(&after) > 2.0 * mean(&before),
        "{before:?} -> {after:?}"
    );
    assert!(
        wall_clearance > 0.0,
        "a robot ends {wall_clearance} m past a wall"
    );
    assert_collision_free(&summary);
}

#[test]
fn proximity_ring_reads_the_true_gaps_with_the_configured_noise() {
    let scenario = load("proximity_ring.toml");
    let mut sim = simulation(&scenario);
    let mut samples: [Vec<f64>; 8] = Default::default();
    for _ in 0..sim.steps() {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        let world = sim.world_mut();
        for (robot, readings) in world.query::<(&Robot, &ProximityReadings)>().iter(world) {
            if robot.id == 0 {
                for (s, g) in readings.0.iter().enumerate() {
                    samples[s].push(*g);
                }
            }
        }
    }
    let n = samples[0].len() as f64;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| {
        let m = mean(v);
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() as f64 - 1.0)).sqrt()
    };
    let (noise_sd, range) = (0.02, 0.8);
    println!(
        "obstacle sector: mean {:.4} m, sd {:.4} m; robot sector: mean {:.4} m, sd {:.4} m ({n} readings)",
        mean(&samples[0]),
        sd(&samples[0]),
        mean(&samples[4]),
        sd(&samples[4])
    );
    // Means within 4 standard errors of the true gaps, spreads within 15% of the noise.
    for (sector, truth) in [(0, 0.4), (4, 0.5)] {
        let v = &samples[sector];
        assert!(
            (mean(v) - truth).abs() < 4.0 * noise_sd / n.sqrt(),
            "sector {sector}: {}",
            mean(v)
        );
        assert!(
            (sd(v) / noise_sd - 1.0).abs() < 0.15,
            "sector {sector}: sd {}",
            sd(v)
        );
    }
    for (sector, v) in samples
        .iter()
        .enumerate()
        .filter(|(s, _)| *s != 0 && *s != 4)
    {
        assert!(
            v.iter().all(|g| *g == range),
            "sector {sector} detected something"
        );
    }
}

#[test]
fn the_examples_binary_lists_and_runs_its_plugins() {
    let bin = env!("CARGO_BIN_EXE_swarmsim-examples");
    let out = Command::new(bin).arg("plugins").output().expect("runs");
    let listing = String::from_utf8_lossy(&out.stdout);
    for name in ["sensing", "flocking", "proximity_ring", "dispersion"] {
        assert!(listing.contains(&format!("{name}:")), "{listing}");
    }
    // Each plugin's line is `name: summary`; a summary that repeats the name reads
    // `dispersion: dispersion: ...`.
    for line in listing.lines() {
        if let Some((name, summary)) = line.split_once(": ") {
            assert!(
                !summary.starts_with(&format!("{name}:")),
                "the summary repeats the name: {line}"
            );
        }
    }
    let dir = std::env::temp_dir().join(format!("swarmsim-examples-{}", std::process::id()));
    let scenario = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/proximity_ring.toml");
    let status = Command::new(bin)
        .args([
            "run",
            scenario.to_str().expect("utf-8"),
            "--quiet",
            "--force",
            "--out",
        ])
        .arg(&dir)
        .status()
        .expect("runs");
    assert!(status.success());
    assert!(dir.join("trajectory.csv").is_file());
    std::fs::remove_dir_all(&dir).expect("cleans up");
}

#[test]
fn the_examples_binary_tests_the_expect_tables_of_its_scenarios() {
    let bin = env!("CARGO_BIN_EXE_swarmsim-examples");
    let scenarios = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let out = Command::new(bin)
        .arg("test")
        .arg(&scenarios)
        .args(["--jobs", "1"])
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("pass  examples-dispersion"), "{stdout}");
    assert!(
        stdout.contains("3 passed, 0 failed, of 3 scenarios"),
        "{stdout}"
    );
}
