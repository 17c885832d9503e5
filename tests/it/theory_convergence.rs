//! Theorem 4.7 through the simulator: once the last obstacle leaves the sensing range
//! the velocity error decays as `exp(-k t)`, and while the robot is in an obstacle's
//! back area the Lyapunov function `V = |s|^2 / 2 + k_R phi(delta)` of Eq. (15) does not
//! increase, up to the integration error of the simulator's scheme.
//!
//! The engine integrates with semi-implicit Euler, `v' = v + dt u`, `q' = q + dt v'`.
//! Expanding `V` over one step gives exactly
//! `V' - V = dt Vdot + dt^2 (|u|^2/2 + k_R grad(phi).u + k_R v'^T H v'/2)`, with `Vdot` of
//! Eq. (17) (negative in the back area) and `H` the Hessian of `phi(q)` somewhere on the
//! step. The stated error per step is that `dt^2` term bounded with
//! `|H| <= phi''(delta) + |phi'(delta)| / (delta + r)` (the distance to a convex set has
//! tangential curvature at most `1/|d|`) at the smallest gap the step can reach.

use crate::common;

use glam::DVec2;
use swarmsim::default_plugins;
use swarmsim::geometry::Obstacle;
use swarmsim::scenario::Scenario;
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::{Kinematics, Percept};

/// A robot passing one obstacle at gains `(k, k_r, p)`, with the gradient law (the only
/// law that is the gradient of the `phi` in Eq. 15).
fn passing(
    obstacle: &str,
    start: [f64; 2],
    gains: (f64, f64, f64),
    dt: f64,
    duration: f64,
) -> Scenario {
    let (k, k_r, p) = gains;
    common::parse(&format!(
        r#"
name = "passing"
[simulation]
dt = {dt}
duration = {duration}
record_every = 1000
[controller]
k = {k}
k_r = {k_r}
p = {p}
v_des = [0.1, 0.0]
force_law = "gradient"
[[robots]]
position = [{}, {}]
velocity = [0.1, 0.0]
[[obstacles]]
{obstacle}
"#,
        start[0], start[1]
    ))
}

const ELLIPSE: &str =
    "shape = \"ellipse\"\ncenter = [0.0, 0.0]\nsemi_axes = [1.0, 0.5]\nrotation_deg = 30.0";
const CIRCLE: &str = "shape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.6";

/// One sample per step: the state after the step, and whether an obstacle was sensed
/// during it (the percept of the state before).
struct Sample {
    t: f64,
    position: DVec2,
    velocity: DVec2,
    sensed_before: bool,
}

fn trajectory(scenario: &Scenario) -> Vec<Sample> {
    let mut sim = Simulation::new(scenario, &default_plugins(), SimulationOptions::default())
        .expect("builds");
    let robot = &scenario.robots[0];
    let mut samples = vec![Sample {
        t: 0.0,
        position: robot.position,
        velocity: robot.velocity,
        sensed_before: false,
    }];
    for step in 1..=sim.steps() {
        sim.step().expect("steps");
        let world = sim.world_mut();
        let mut q = world.query::<(&Kinematics, &Percept)>();
        let (k, percept) = q.single(world).expect("one robot");
        samples.push(Sample {
            t: step as f64 * scenario.dt,
            position: k.position,
            velocity: k.velocity,
            sensed_before: percept.closest().is_some(),
        });
    }
    samples
}

#[test]
fn velocity_error_decays_at_rate_k_after_the_last_obstacle() {
    for (obstacle, start, gains) in [
        (ELLIPSE, [-3.0, 0.05], (1.0, 0.05, 0.4)),
        (CIRCLE, [-2.0, 0.2], (2.5, 0.08, 0.3)),
        (ELLIPSE, [-3.0, -0.3], (0.6, 0.05, 0.4)),
    ] {
        let scenario = passing(obstacle, start, gains, 0.01, 90.0);
        let samples = trajectory(&scenario);
        let v_des = scenario.controller.v_des;
        let last_sensed = samples
            .iter()
            .rposition(|s| s.sensed_before)
            .expect("the obstacle is sensed");
        // From the sample after the last sensed step on, only regulation acts. Samples
        // are used while the error is far above rounding of |v| ~ 0.1.
        let points: Vec<(f64, f64)> = samples[last_sensed..]
            .iter()
            .map(|s| (s.t, (s.velocity - v_des).length()))
            .take_while(|&(_, e)| e > 1e-11)
            .collect();
        assert!(
            points.len() > 200,
            "{gains:?}: too few samples to fit ({})",
            points.len()
        );
        let n = points.len() as f64;
        let (mt, ml) = points
            .iter()
            .fold((0.0, 0.0), |(a, b), &(t, e)| (a + t / n, b + e.ln() / n));
        let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), &(t, e)| {
            (a + (t - mt) * (e.ln() - ml), b + (t - mt) * (t - mt))
        });
        let rate = -sxy / sxx;
        let k = gains.0;
        assert!(
            (rate - k).abs() < 0.05 * k,
            "{gains:?}: fitted rate {rate}, k = {k}"
        );
    }
}

#[test]
fn lyapunov_function_does_not_increase_in_the_back_area() {
    for (obstacle, start, gains, dt) in [
        (ELLIPSE, [-3.0, 0.05], (1.0, 0.05, 0.4), 0.01),
        (CIRCLE, [-2.0, 0.2], (2.5, 0.08, 0.3), 0.01),
        (CIRCLE, [-2.0, -0.05], (1.0, 0.05, 0.4), 0.002),
    ] {
        let scenario = passing(obstacle, start, gains, dt, 80.0);
        let samples = trajectory(&scenario);
        let (k, k_r) = (gains.0, gains.1);
        let field = scenario.potential_field();
        let o: Obstacle = scenario.obstacles[0].clone();
        let r = scenario.robot_radius;
        let v_des = scenario.controller.v_des;
        let geometry = |q: DVec2| {
            let projection = o.project(q);
            (
                projection.signed_distance - r,
                (q - projection.point) / projection.signed_distance,
            )
        };
        let lyapunov = |s: &Sample| {
            let (gap, _) = geometry(s.position);
            0.5 * (s.velocity - v_des).length_squared() + k_r * field.value(gap)
        };
        let in_back_area = |s: &Sample| {
            let (gap, e_d) = geometry(s.position);
            gap < scenario.sensing_range && v_des.dot(e_d) > 0.0
        };
        let (mut steps_checked, mut largest_rise, mut entry) = (0, f64::NEG_INFINITY, None);
        for pair in samples.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            if !(in_back_area(a) && in_back_area(b)) {
                if let Some(v_entry) = entry.take() {
                    assert!(
                        lyapunov(a) <= v_entry,
                        "{gains:?}: V grew over a back-area stretch"
                    );
                }
                continue;
            }
            entry.get_or_insert(lyapunov(a));
            let (gap, e_d) = geometry(a.position);
            let s = a.velocity - v_des;
            let grad = field.slope(gap) * e_d;
            let u = -k * s - k_r * grad;
            let v_dot = -k * s.length_squared() + k_r * v_des.dot(grad);
            assert!(v_dot < 0.0, "Eq. (17) is negative in the back area");
            let lowest = gap.min(geometry(b.position).0) - dt * b.velocity.length();
            let hessian = field.curvature(lowest) + field.slope(lowest).abs() / (lowest + r);
            let error = dt
                * dt
                * (0.5 * u.length_squared()
                    + k_r * grad.length() * u.length()
                    + 0.5 * k_r * hessian * b.velocity.length_squared());
            let rise = lyapunov(b) - lyapunov(a);
            assert!(
                rise <= error,
                "{gains:?} t = {}: V rose by {rise:e}, error bound {error:e}",
                a.t
            );
            assert!(
                rise <= dt * v_dot + error,
                "{gains:?} t = {}: V changed by {rise:e}, dt Vdot = {:e}, error bound {error:e}",
                a.t,
                dt * v_dot
            );
            largest_rise = largest_rise.max(rise);
            steps_checked += 1;
        }
        assert!(
            steps_checked > 100,
            "{gains:?}: only {steps_checked} steps in the back area"
        );
        eprintln!(
            "{gains:?} dt {dt}: {steps_checked} back-area steps, largest change of V {largest_rise:e}"
        );
    }
}
