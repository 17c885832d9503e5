//! The engine's length unit follows the robots' size: small robots with a speed bound get
//! rapier's tolerances (prediction distance, allowed penetration) in proportion, and
//! contacts among them are still counted and stopped as for robots of 0.1 m.

use crate::common;

use crate::reference_integrator::assert_contacts_only_engine_matches_every_robot;
use swarmsim::physics::{PhysicsWorld, contact_prediction, scenario_length_unit};
use swarmsim_api::ContactThresholds;

/// Kilobot-size robots (radius 0.0165 m, bounded to `max_speed`) that do not sense each
/// other, start moving at random and crash into each other and into obstacles.
fn small_crashing(max_speed: f64) -> String {
    format!(
        r#"
name = "small-crashing"
[simulation]
dt = 0.01
duration = 6.0
seed = 5
record_every = 50
[robot]
radius = 0.0165
mass = 0.013
sensing_range = 0.05
[controller]
k = 1.0
k_r = 1e-6
p = 0.32
v_des = [0.05, 0.0]
avoid_robots = false
max_speed = {max_speed}
[[spawn]]
kind = "grid"
count = 240
min = [-0.6, -0.4]
max = [0.6, 0.4]
min_spacing = 0.04
jitter = 0.003
random_speed = {max_speed}
[[obstacle_field]]
min = [-0.6, -0.4]
max = [0.6, 0.4]
count = 12
min_gap = 0.05
size = [0.03, 0.06]
"#
    )
}

/// One small robot that ignores obstacles, at `speed` towards a circle of radius 0.1 m
/// from `y` off its centre line.
fn small_blind_robot(speed: f64, y: f64) -> String {
    format!(
        r#"
name = "small-impact"
[simulation]
dt = 0.01
duration = 4.0
record_every = 10
[robot]
radius = 0.0165
mass = 0.013
sensing_range = 0.05
[controller]
k = 1.0
k_r = 1e-12
p = 0.32
v_des = [{speed}, 0.0]
max_speed = {speed}
[[robots]]
position = [-0.3, {y}]
velocity = [{speed}, 0.0]
[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 0.1
"#
    )
}

#[test]
fn only_small_robots_with_a_speed_bound_get_a_smaller_unit() {
    let kilobots = common::load("robots/kilobot_aggregation.toml");
    assert!((scenario_length_unit(&kilobots) - 0.165).abs() < 1e-12);
    // The paper's 0.1 m robots keep rapier's defaults.
    let paper = common::load("paper/fig12_four_convex.toml");
    assert_eq!(scenario_length_unit(&paper), 1.0);
    // Without a speed bound nothing says how far a robot moves in a step.
    let unbounded = small_crashing(0.1).replace("max_speed = 0.1\n", "");
    assert_eq!(scenario_length_unit(&common::parse(&unbounded)), 1.0);
    // A bound fast enough for the prediction distance to need more than the size.
    let brisk = common::parse(&small_crashing(0.2));
    let unit = scenario_length_unit(&brisk);
    assert!(
        (contact_prediction(unit) - 4.0 * 0.2 * 0.01).abs() < 1e-15,
        "{unit}"
    );
}

#[test]
fn small_robots_crash_alike_with_the_engine_for_contacts_only_and_for_every_robot() {
    let scenario = common::parse(&small_crashing(0.1));
    let unit = scenario_length_unit(&scenario);
    assert!(unit < 0.25, "{unit}");
    assert_contacts_only_engine_matches_every_robot(&scenario);
}

#[test]
fn a_small_robot_at_its_bound_is_stopped_on_the_surface_and_counted_once() {
    let scenario = common::parse(&small_blind_robot(0.1, 0.0));
    assert!(contact_prediction(scenario_length_unit(&scenario)) < 0.005);
    let (_, summary) = common::run(&scenario);
    assert_eq!(
        summary.collisions.robot_obstacle, 1,
        "{:?}",
        summary.collisions
    );
    assert_eq!(summary.analytic_collisions.robot_obstacle, 1);
    assert!(summary.min_gap.unwrap() <= ContactThresholds::TOUCH);
    // Stopped on the surface, not inside it.
    assert!(summary.min_gap.unwrap() > -1e-6, "{:?}", summary.min_gap);
}

#[test]
fn a_near_miss_of_a_small_robot_is_no_collision() {
    // Passes the circle 2 mm from its rim: inside the small robots' 4 mm prediction.
    let scenario = common::parse(&small_blind_robot(0.1, 0.1 + 0.0165 + 0.002));
    let (_, summary) = common::run(&scenario);
    assert_eq!(summary.collisions.robot_obstacle, 0);
    assert_eq!(summary.analytic_collisions.robot_obstacle, 0);
    let gap = summary.min_gap.unwrap();
    assert!((gap - 0.002).abs() < 2e-4, "closest approach {gap}");
}

#[test]
fn a_kilobot_aggregation_steps_few_of_its_robots_in_the_engine() {
    // Every pair of Kilobots here stays more than 7 mm apart, beyond the 3.3 mm
    // prediction distance their size gives, so few need the engine at any step; with
    // rapier's default 2 cm nearly all would.
    let text =
        std::fs::read_to_string(common::scenario_path("robots/kilobot_aggregation.toml")).unwrap();
    let scenario = common::parse(&text.replace("duration = 150.0", "duration = 60.0"));
    let (sim, summary) = common::run(&scenario);
    assert_eq!(summary.collisions.robot_robot, 0);
    let in_engine = sim.world().resource::<PhysicsWorld>().robots_in_engine();
    assert!(in_engine < 40, "{in_engine} of 400 robots in the engine");
}
