//! Floating-point precision of the engine's integration far from the origin.
//!
//! A robot with no obstacles, started anywhere within 10 km of the origin at v_des, must
//! be at `x0 + v_des t` to 1e-6 of the distance travelled after 10^4 steps. A robot
//! starting from rest must match the closed-form solution of the discrete scheme the
//! engine uses (semi-implicit Euler with `substeps` equal substeps per step) to the same
//! relative tolerance.

use crate::common;

use glam::DVec2;
use swarmsim_api::Kinematics;

const STEPS: u64 = 10_000;

fn free_robot(x0: DVec2, v0: DVec2, dt: f64, substeps: usize) -> String {
    format!(
        r#"
name = "precision"
[simulation]
dt = {dt}
duration = {duration}
record_every = 1000
substeps = {substeps}
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.05]
[[robots]]
position = [{x}, {y}]
velocity = [{vx}, {vy}]
"#,
        duration = dt * STEPS as f64,
        x = x0.x,
        y = x0.y,
        vx = v0.x,
        vy = v0.y,
    )
}

fn final_state(text: &str) -> (DVec2, DVec2, u64) {
    let scenario = common::parse(text);
    let (mut sim, summary) = common::run(&scenario);
    let world = sim.world_mut();
    let k = *world
        .query::<&Kinematics>()
        .single(world)
        .expect("one robot");
    (k.position, k.velocity, summary.steps)
}

/// Exact solution of the scheme for `a = -k (v - v_des)`: per substep of `h = dt/n`,
/// `v += h a(v_start)` with the force frozen over the step, then `x += h v`.
fn discrete_solution(
    x0: DVec2,
    v0: DVec2,
    v_des: DVec2,
    k: f64,
    dt: f64,
    n: usize,
    steps: u64,
) -> (DVec2, DVec2) {
    // Velocity error e_m = v_m - v_des obeys e_{m+1} = (1 - k dt) e_m. Within a step the
    // position gains dt v_m + dt^2 a_m (n + 1) / (2 n) (the substeps see the same force).
    let c = 1.0 - k * dt;
    let e0 = v0 - v_des;
    let n = n as f64;
    // sum_{m<steps} e_m = e0 (1 - c^steps) / (1 - c)
    let geometric = (1.0 - c.powi(steps as i32)) / (1.0 - c);
    let sum_e = e0 * geometric;
    let sum_v = v_des * steps as f64 + sum_e;
    let sum_a = -k * sum_e;
    let x = x0 + dt * sum_v + dt * dt * (n + 1.0) / (2.0 * n) * sum_a;
    (x, v_des + e0 * c.powi(steps as i32))
}

#[test]
fn robot_at_v_des_far_from_origin_follows_the_straight_line() {
    let v_des = DVec2::new(0.1, 0.05);
    let dt = 0.01;
    for x0 in [
        DVec2::new(9_999.3, -9_876.5),
        DVec2::new(-10_000.0, 10_000.0),
        DVec2::new(1234.5, -77.0),
        DVec2::new(0.0, 0.0),
    ] {
        let (x, v, steps) = final_state(&free_robot(x0, v_des, dt, 1));
        assert_eq!(steps, STEPS);
        let travelled = v_des * dt * STEPS as f64;
        let error = (x - (x0 + travelled)).length();
        assert!(
            error <= 1e-6 * travelled.length(),
            "start {x0}: error {error} m over {} m",
            travelled.length()
        );
        assert!((v - v_des).length() < 1e-12);
    }
}

#[test]
fn robot_from_rest_matches_the_discrete_scheme_exactly() {
    let v_des = DVec2::new(0.1, 0.05);
    let dt = 0.01;
    for substeps in [1usize, 4] {
        for x0 in [DVec2::new(-9_500.25, 8_000.125), DVec2::new(3.0, -2.0)] {
            let (x, v, _) = final_state(&free_robot(x0, DVec2::ZERO, dt, substeps));
            let (x_exact, v_exact) =
                discrete_solution(x0, DVec2::ZERO, v_des, 1.0, dt, substeps, STEPS);
            let travelled = (x_exact - x0).length();
            let error = (x - x_exact).length();
            assert!(
                error <= 1e-6 * travelled,
                "substeps {substeps}, start {x0}: error {error} m over {travelled} m"
            );
            assert!((v - v_exact).length() <= 1e-9, "velocity {v} vs {v_exact}");
        }
    }
}
