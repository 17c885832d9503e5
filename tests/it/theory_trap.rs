//! Theorem 5.1 corrected (ERRATA item 3), through the simulator, on the shipped
//! `scenarios/theory/trap_channel_*.toml`: two circles 0.22 m apart meet Assumption 2.4,
//! yet a robot heading into their channel stops for good when p is too large, and the
//! summary reports it trapped. `p = 0.15` satisfies the paper's bound at `delta_s = r`
//! and still traps; `p` below the geometry-aware bound at `delta_s = g/2 - r` frees it.
//!
//! On the channel's centre line the switching rule's sideways pushes cancel, so the
//! robot stops where `k |v_des| = k_R |phi'(delta(x))| cos(theta(x))`; the trapped robot
//! must rest there.

use crate::common;

use swarmsim::theory::CheckReport;
use swarmsim_api::Kinematics;

/// The x where the net push back along the centre line first reaches `k |v_des|`,
/// coming from the left, or `None` if it never does.
fn sliding_equilibrium(scenario: &swarmsim::scenario::Scenario) -> Option<f64> {
    let field = scenario.potential_field();
    let c = scenario.controller;
    let circle = scenario.obstacles[0].clone();
    let radius = circle.shape.bounding_radius();
    let offset = circle.center.y;
    let r = scenario.robot_radius;
    let push = |x: f64| {
        let distance = x.hypot(offset);
        -c.k_r * field.slope(distance - radius - r) * (-x) / distance
    };
    let target = c.k * c.v_des.length();
    let entry = -((radius + r + scenario.sensing_range).powi(2) - offset * offset).sqrt();
    let step = 1e-5;
    let mut x = entry;
    while push(x) < target {
        x += step;
        if x >= 0.0 {
            return None;
        }
    }
    let (mut lo, mut hi) = (x - step, x);
    while hi - lo > 1e-12 {
        let mid = 0.5 * (lo + hi);
        if push(mid) < target {
            lo = mid
        } else {
            hi = mid
        }
    }
    Some(lo)
}

#[test]
fn the_channel_meets_assumption_2_4_and_has_a_tight_geometric_bound() {
    for (file, p_ok_theorem, p_ok) in [
        ("theory/trap_channel_large_p.toml", false, false),
        ("theory/trap_channel_theorem_p.toml", true, false),
        ("theory/trap_channel_small_p.toml", true, true),
    ] {
        let report = CheckReport::for_scenario(&common::load(file), None);
        assert!(report.assumption_2_4, "{file}");
        assert!(
            (report.min_obstacle_gap.unwrap() - 0.22).abs() < 1e-12,
            "{file}"
        );
        assert_eq!(
            report.p_ok_theorem, p_ok_theorem,
            "{file}: theorem bound {:?}",
            report.p_max_theorem
        );
        assert_eq!(
            report.p_ok, p_ok,
            "{file}: geometric bound {:?}",
            report.p_max_geometric
        );
    }
}

#[test]
fn large_p_traps_the_robot_where_the_sliding_motion_stops() {
    for file in [
        "theory/trap_channel_large_p.toml",
        "theory/trap_channel_theorem_p.toml",
    ] {
        let scenario = common::load(file);
        let predicted =
            sliding_equilibrium(&scenario).expect("p is large enough to stop the robot");
        let (mut sim, summary) = common::run(&scenario);
        assert_eq!(summary.trapped.count, 1, "{file}: {:?}", summary.trapped);
        assert_eq!(summary.converged, 0, "{file}");
        assert_eq!(summary.collisions.robot_obstacle, 0, "{file}");
        let world = sim.world_mut();
        let k = *world
            .query::<&Kinematics>()
            .single(world)
            .expect("one robot");
        assert!(
            (k.position.x - predicted).abs() < 1e-3,
            "{file}: rests at {}, predicted {predicted}",
            k.position.x
        );
        assert!(
            k.position.y.abs() < 1e-4,
            "{file}: off the switching surface at {}",
            k.position.y
        );
        assert!(
            summary.switches > 1000,
            "{file}: the robot chatters on the switching surface"
        );
    }
}

#[test]
fn p_below_the_geometric_bound_frees_the_robot() {
    let scenario = common::load("theory/trap_channel_small_p.toml");
    let report = CheckReport::for_scenario(&scenario, None);
    assert!(scenario.controller.p < report.p_max_geometric.unwrap());
    assert_eq!(sliding_equilibrium(&scenario), None);
    let (mut sim, summary) = common::run(&scenario);
    assert_eq!(summary.trapped.count, 0, "{:?}", summary.trapped);
    assert_eq!(summary.converged, 1);
    assert_eq!(summary.collisions.robot_obstacle, 0);
    let world = sim.world_mut();
    let k = *world
        .query::<&Kinematics>()
        .single(world)
        .expect("one robot");
    assert!(
        k.position.x > 0.3,
        "the robot must be through the channel, at {}",
        k.position.x
    );
}
