//! Theorem 4.5 through the simulator: a robot started on the head-on line of a circle
//! at `v_des` comes to rest at the gap `delta_e` that `swarmsim check` computes, for
//! both force laws and two gain sets; displaced 1 cm sideways it escapes the saddle,
//! passes the obstacle through its back area, and converges to `v_des`.
//!
//! The head-on line of a circle centred at `(cx, cy)` with `v_des` along +x is exactly
//! `y = cy`: there the collision vector is `(x - cx, 0)` to the last bit, every force is
//! along x, and the unstable equilibrium is reached although floating point is involved.

use crate::common;

use glam::DVec2;
use swarmsim::scenario::Scenario;
use swarmsim::theory::CheckReport;
use swarmsim_api::{Kinematics, Percept};

/// Circle centre and radius.
const CENTER: DVec2 = DVec2::new(1.5, 0.25);
const RADIUS: f64 = 0.5;

/// Gains `(k, k_r, p, |v_des|)`: the paper's, and a second, different set.
const GAIN_SETS: [(f64, f64, f64, f64); 2] = [(1.0, 0.05, 0.4, 0.1), (1.5, 0.08, 0.6, 0.12)];

fn head_on(gains: (f64, f64, f64, f64), law: &str, lateral_offset: f64, duration: f64) -> Scenario {
    let (k, k_r, p, v) = gains;
    // Start 0.5 m outside the sensing range, moving at v_des.
    let x0 = CENTER.x - RADIUS - 0.1 - 0.5 - 0.5;
    let y0 = CENTER.y + lateral_offset;
    common::parse(&format!(
        r#"
name = "saddle"
[simulation]
dt = 0.01
duration = {duration}
record_every = 100
[robot]
radius = 0.1
sensing_range = 0.5
[controller]
k = {k}
k_r = {k_r}
p = {p}
v_des = [{v}, 0.0]
force_law = "{law}"
[[robots]]
position = [{x0}, {y0}]
velocity = [{v}, 0.0]
[[obstacles]]
shape = "circle"
center = [{cx}, {cy}]
radius = {RADIUS}
"#,
        cx = CENTER.x,
        cy = CENTER.y,
    ))
}

fn final_state(sim: &mut swarmsim::sim::Simulation) -> (Kinematics, Percept) {
    let world = sim.world_mut();
    let mut q = world.query::<(&Kinematics, &Percept)>();
    let (k, p) = q.single(world).expect("one robot");
    (*k, p.clone())
}

#[test]
fn robot_on_the_head_on_line_rests_at_delta_e() {
    for gains in GAIN_SETS {
        for law in ["gradient", "as-printed"] {
            let scenario = head_on(gains, law, 0.0, 60.0);
            let report = CheckReport::for_scenario(&scenario, None);
            let (mut sim, summary) = common::run(&scenario);
            let (kinematics, percept) = final_state(&mut sim);
            let gap = percept.closest().expect("the obstacle is sensed").gap;
            let label = format!("{gains:?} {law}");
            assert_eq!(
                kinematics.position.y, CENTER.y,
                "{label}: left the head-on line"
            );
            assert!(
                kinematics.velocity.length() < 1e-6,
                "{label}: still moving at {:?}",
                kinematics.velocity
            );
            assert!(
                (gap - report.delta_e).abs() < 1e-3,
                "{label}: rests at gap {gap}, delta_e = {}",
                report.delta_e
            );
            assert_eq!(summary.collisions.robot_obstacle, 0, "{label}");
            // A robot held at the saddle has not converged and goes nowhere: trapped.
            assert_eq!(
                summary.trapped.count, 1,
                "{label}: the resting robot must be reported"
            );
        }
    }
}

#[test]
fn one_centimetre_sideways_escapes_the_saddle_and_converges() {
    for law in ["gradient", "as-printed"] {
        let scenario = head_on(GAIN_SETS[0], law, 0.01, 250.0);
        let mut sim = swarmsim::sim::Simulation::new(
            &scenario,
            &swarmsim::default_plugins(),
            swarmsim::sim::SimulationOptions::default(),
        )
        .expect("builds");
        let v_des = scenario.controller.v_des;
        let (mut was_in_front, mut reached_back) = (false, false);
        for _ in 0..sim.steps() {
            sim.step().expect("steps");
            let (_, percept) = final_state(&mut sim);
            if let Some(c) = percept.closest() {
                // Definitions 4.2 and 4.3 with phi' < 0: front when v_des . e_d <= 0.
                let front = v_des.dot(c.direction()) <= 0.0;
                was_in_front |= front;
                reached_back |= was_in_front && !front;
            }
        }
        let summary = sim.run(|_| {}).expect("finishes");
        let (kinematics, _) = final_state(&mut sim);
        assert!(
            was_in_front && reached_back,
            "{law}: must go from the front area to the back area"
        );
        assert!(
            kinematics.position.x > CENTER.x + RADIUS,
            "{law}: must pass the obstacle"
        );
        assert_eq!(summary.collisions.robot_obstacle, 0, "{law}");
        assert_eq!(summary.trapped.count, 0, "{law}");
        assert_eq!(
            summary.converged, 1,
            "{law}: |v - v_des| = {}",
            summary.final_velocity_error_max
        );
    }
}
