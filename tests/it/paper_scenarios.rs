//! The paper's three scenarios (Figs. 8, 10, 12) run through the real simulator: no
//! collision of either kind, no trapped robot, and convergence to v_des by the end.

use crate::common;

use swarmsim_api::{DesiredVelocity, Kinematics};

fn check_paper_scenario(relative: &str) {
    let scenario = common::load(relative);
    let (mut sim, summary) = common::run(&scenario);
    assert_eq!(
        summary.collisions.robot_obstacle, 0,
        "{relative}: engine collisions"
    );
    assert_eq!(
        summary.collisions.robot_robot, 0,
        "{relative}: engine collisions"
    );
    assert_eq!(
        summary.analytic_collisions.robot_obstacle, 0,
        "{relative}: analytic collisions"
    );
    assert_eq!(
        summary.trapped.count, 0,
        "{relative}: trapped {:?}",
        summary.trapped.robots
    );
    assert!(summary.min_gap.expect("the robot senses an obstacle") > 0.0);
    let world = sim.world_mut();
    let mut robots = world.query::<(&Kinematics, &DesiredVelocity)>();
    for (k, v_des) in robots.iter(world) {
        let error = (k.velocity - v_des.0).length();
        assert!(error < 1e-3, "{relative}: final |v - v_des| = {error}");
    }
    assert_eq!(
        summary.converged, summary.robots,
        "{relative}: every robot converged"
    );
}

#[test]
fn fig08_single_ellipse_is_safe_and_converges() {
    check_paper_scenario("paper/fig08_single_ellipse.toml");
}

#[test]
fn fig10_six_circles_is_safe_and_converges() {
    check_paper_scenario("paper/fig10_six_circles.toml");
}

#[test]
fn fig12_four_convex_is_safe_and_converges() {
    check_paper_scenario("paper/fig12_four_convex.toml");
}

#[test]
fn fig12_chatters_in_the_narrow_channel() {
    // Fig. 13: the robot crosses the switching surface between obstacles 0 and 1 many
    // times while it passes the 0.3 m channel.
    let (_, summary) = common::run(&common::load("paper/fig12_four_convex.toml"));
    assert!(summary.switches >= 20, "switches {}", summary.switches);
    assert!(
        summary.min_gap.unwrap() < 0.06,
        "the channel leaves 5 cm per side: {:?}",
        summary.min_gap
    );
}
