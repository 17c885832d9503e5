//! Each noise source reproduces its distribution: the real systems run on 10^5 robots
//! (or 10^5 draws), and sample means and standard deviations must fall within five
//! standard errors of the configured values. A wrong formula (a variance for a standard
//! deviation, degrees for radians, a missing term) lands tens of standard errors away; a
//! correct one leaves the band with probability below 10^-6 per check.

use bevy_ecs::prelude::{Schedule, World};
use glam::DVec2;
use swarmsim::noise::{
    NoiseParams, NoiseStreams, PerceptNoiseScope, RobotNoise, VelocityBias, perturb_forces,
    perturb_percepts,
};
use swarmsim::sim::init_thread_pool;
use swarmsim_api::{
    ContactSource, CounterStream, ForceAccumulator, Percept, Robot, SensedContact, SimClock,
};

const N: usize = 100_000;

/// Mean and standard deviation of `xs`.
fn moments(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// Asserts that the sample of a normal distribution has mean `mean` and standard
/// deviation `sd` within five standard errors (`sd / sqrt(n)` for the mean,
/// `sd / sqrt(2 (n - 1))` for the standard deviation).
fn assert_normal(what: &str, xs: &[f64], mean: f64, sd: f64) {
    let (m, s) = moments(xs);
    let n = xs.len() as f64;
    let se_mean = sd / n.sqrt();
    let se_sd = sd / (2.0 * (n - 1.0)).sqrt();
    assert!(
        (m - mean).abs() < 5.0 * se_mean,
        "{what}: mean {m} vs {mean} (5 SE = {})",
        5.0 * se_mean
    );
    assert!(
        (s - sd).abs() < 5.0 * se_sd,
        "{what}: sd {s} vs {sd} (5 SE = {})",
        5.0 * se_sd
    );
}

/// A world of `N` robots with `params`, one obstacle contact each at `range` straight
/// below (collision vector +y), the true velocity `velocity`, force `force`.
fn world_of(params: NoiseParams, range: f64, velocity: DVec2, force: DVec2) -> World {
    init_thread_pool(None);
    let mut world = World::new();
    let streams = NoiseStreams::new(11);
    for id in 0..N as u32 {
        world.spawn((
            Robot { id },
            RobotNoise::draw(id, params, &streams),
            VelocityBias::initial(id, &params, &streams),
            Percept {
                velocity,
                contacts: vec![SensedContact {
                    collision_vector: DVec2::Y * range,
                    gap: range - 0.1,
                    source: ContactSource::Obstacle(0),
                }],
            },
            ForceAccumulator { force },
        ));
    }
    world.insert_resource(streams);
    world.insert_resource(PerceptNoiseScope { obstacles: true });
    world.insert_resource(SimClock {
        step: 5,
        dt: 0.01,
        record_every: 1,
        final_observation: false,
    });
    world
}

fn percepts(world: &mut World) -> Vec<Percept> {
    let mut q = world.query::<(&Robot, &Percept)>();
    let mut rows: Vec<(u32, Percept)> = q.iter(world).map(|(r, p)| (r.id, p.clone())).collect();
    rows.sort_by_key(|(id, _)| *id);
    rows.into_iter().map(|(_, p)| p).collect()
}

fn run<M>(
    world: &mut World,
    system: impl bevy_ecs::schedule::IntoScheduleConfigs<bevy_ecs::system::ScheduleSystem, M>,
) {
    let mut schedule = Schedule::default();
    schedule.add_systems(system);
    schedule.run(world);
}

#[test]
fn the_counter_stream_draws_standard_normals_and_uniforms() {
    let s = CounterStream::new(3, "test");
    let normals: Vec<f64> = (0..N as u64).map(|i| s.normal(7, 9, i)).collect();
    assert_normal("normal", &normals, 0.0, 1.0);
    // Across robots and steps too, not only along the index.
    let across: Vec<f64> = (0..N as u32)
        .map(|r| s.normal(r, u64::from(r) * 3, 0))
        .collect();
    assert_normal("normal across robots", &across, 0.0, 1.0);
    // Uniform: mean 1/2 and sd sqrt(1/12); the mean's standard error is sqrt(1/12 / N).
    let u: Vec<f64> = (0..N as u64).map(|i| s.uniform(1, 2, i)).collect();
    let (m, sd) = moments(&u);
    let se = (1.0f64 / 12.0 / N as f64).sqrt();
    assert!((m - 0.5).abs() < 5.0 * se, "uniform mean {m}");
    assert!(
        (sd - (1.0f64 / 12.0).sqrt()).abs() < 0.003,
        "uniform sd {sd}"
    );
    // Tails: the share beyond 2 sd of a normal is 4.55%.
    let beyond = normals.iter().filter(|x| x.abs() > 2.0).count() as f64 / N as f64;
    let se = (0.0455f64 * 0.9545 / N as f64).sqrt();
    assert!((beyond - 0.0455).abs() < 5.0 * se, "tail share {beyond}");
}

#[test]
fn range_noise_is_gaussian_absolute_plus_relative_and_bias_is_drawn_once_per_robot() {
    let range = 0.4;
    let params = NoiseParams {
        range_sigma: 0.01,
        range_sigma_rel: 0.05,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, range, DVec2::ZERO, DVec2::ZERO);
    run(&mut world, perturb_percepts);
    let errors: Vec<f64> = percepts(&mut world)
        .iter()
        .map(|p| p.contacts[0].collision_vector.length() - range)
        .collect();
    let sd = 0.01f64.hypot(0.05 * range);
    assert_normal("range error", &errors, 0.0, sd);
    // The gap moves with the range.
    for p in percepts(&mut world).iter().take(100) {
        let c = p.contacts[0];
        assert!((c.gap - (c.collision_vector.length() - 0.1)).abs() < 1e-15);
    }

    let biased = NoiseParams {
        range_bias_sigma: 0.02,
        ..NoiseParams::default()
    };
    let streams = NoiseStreams::new(11);
    let biases: Vec<f64> = (0..N as u32)
        .map(|id| RobotNoise::draw(id, biased, &streams).range_bias)
        .collect();
    assert_normal("range bias over robots", &biases, 0.0, 0.02);
    // The bias is the whole error: the same at every step.
    let mut world = world_of(biased, range, DVec2::ZERO, DVec2::ZERO);
    run(&mut world, perturb_percepts);
    let first = percepts(&mut world);
    for (id, p) in first.iter().enumerate().take(1000) {
        let error = p.contacts[0].collision_vector.length() - range;
        assert!((error - biases[id]).abs() < 1e-12);
    }
}

#[test]
fn bearing_noise_turns_the_collision_vector_by_a_gaussian_angle_in_degrees() {
    let params = NoiseParams {
        bearing_sigma_deg: 3.0,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, 0.3, DVec2::ZERO, DVec2::ZERO);
    run(&mut world, perturb_percepts);
    let angles: Vec<f64> = percepts(&mut world)
        .iter()
        .map(|p| {
            let v = p.contacts[0].collision_vector;
            assert!(
                (v.length() - 0.3).abs() < 1e-12,
                "bearing noise keeps the range"
            );
            v.y.atan2(v.x) - std::f64::consts::FRAC_PI_2
        })
        .collect();
    assert_normal("bearing error (rad)", &angles, 0.0, 3f64.to_radians());
}

#[test]
fn detection_probability_is_honoured() {
    for p in [0.0, 0.3, 0.9, 1.0] {
        let params = NoiseParams {
            detection_probability: p,
            ..NoiseParams::default()
        };
        let mut world = world_of(params, 0.3, DVec2::ZERO, DVec2::ZERO);
        run(&mut world, perturb_percepts);
        let kept = percepts(&mut world)
            .iter()
            .filter(|q| !q.contacts.is_empty())
            .count() as f64
            / N as f64;
        let se = (p * (1.0 - p) / N as f64).sqrt();
        assert!(
            (kept - p).abs() <= 5.0 * se,
            "p = {p}: kept {kept} (5 SE = {})",
            5.0 * se
        );
    }
}

#[test]
fn odometry_noise_adds_a_per_step_gaussian_and_a_per_robot_bias() {
    let v = DVec2::new(0.1, -0.05);
    let params = NoiseParams {
        velocity_sigma: 0.004,
        velocity_bias_sigma: 0.003,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, 0.3, v, DVec2::ZERO);
    run(&mut world, perturb_percepts);
    let got = percepts(&mut world);
    let sd = 0.004f64.hypot(0.003);
    let ex: Vec<f64> = got.iter().map(|p| p.velocity.x - v.x).collect();
    let ey: Vec<f64> = got.iter().map(|p| p.velocity.y - v.y).collect();
    assert_normal("velocity error x", &ex, 0.0, sd);
    assert_normal("velocity error y", &ey, 0.0, sd);
    // Obstacle contacts are left alone by odometry noise.
    assert!(
        got.iter()
            .all(|p| p.contacts[0].collision_vector == DVec2::Y * 0.3)
    );
}

#[test]
fn the_velocity_bias_random_walk_diffuses_at_its_rate() {
    let params = NoiseParams {
        velocity_bias_walk: 0.02,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, 0.3, DVec2::ZERO, DVec2::ZERO);
    let steps = 16u64;
    let mut schedule = Schedule::default();
    schedule.add_systems(perturb_percepts);
    for step in 0..steps {
        world.resource_mut::<SimClock>().step = step;
        schedule.run(&mut world);
    }
    // After `steps` walks the bias has variance walk^2 dt steps per component; the
    // percept of the last step saw the bias of `steps - 1` walks.
    let mut q = world.query::<&VelocityBias>();
    let bx: Vec<f64> = q.iter(&world).map(|b| b.0.x).collect();
    let sd = 0.02 * (0.01 * steps as f64).sqrt();
    assert_normal("bias after the walk", &bx, 0.0, sd);
}

#[test]
fn actuation_noise_scales_by_a_gaussian_factor_and_adds_a_constant_bias() {
    let f = DVec2::new(0.8, 0.0);
    let params = NoiseParams {
        force_factor_sigma: 0.1,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, 0.3, DVec2::ZERO, f);
    run(&mut world, perturb_forces);
    let mut q = world.query::<&ForceAccumulator>();
    let factors: Vec<f64> = q.iter(&world).map(|a| a.force.x / f.x).collect();
    assert!(
        q.iter(&world).all(|a| a.force.y == 0.0),
        "a factor keeps the direction"
    );
    assert_normal("force factor", &factors, 1.0, 0.1);

    let params = NoiseParams {
        force_bias_sigma: 0.05,
        ..NoiseParams::default()
    };
    let mut world = world_of(params, 0.3, DVec2::ZERO, f);
    run(&mut world, perturb_forces);
    let mut q = world.query::<(&RobotNoise, &ForceAccumulator)>();
    let by: Vec<f64> = q.iter(&world).map(|(_, a)| a.force.y).collect();
    assert_normal("force bias y", &by, 0.0, 0.05);
    assert!(q.iter(&world).all(|(n, a)| a.force == f + n.force_bias));
}
