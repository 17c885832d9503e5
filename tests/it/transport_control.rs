//! The transport robots' velocity law through the real simulator: the P law's
//! steady state matches the force balance, PI removes the error for symmetric and
//! one-sided attachments and for two payload masses, the robots are never told the
//! mass or the drag, and anti-windup keeps a saturated PI convergent.

use crate::common;

use glam::DVec2;
use serde_json::Value;
use swarmsim::default_plugins;
use swarmsim::scenario::Scenario;
use swarmsim::sim::{Simulation, SimulationOptions};
use swarmsim_api::Robot;
use swarmsim_transport::{PiIntegral, TransportControl, TransportForce, TransportRobot};

/// A shipped scenario with each `(from, to)` replacement applied once to its text.
fn variant(relative: &str, replacements: &[(&str, &str)]) -> Scenario {
    let mut text = std::fs::read_to_string(common::scenario_path(relative)).unwrap();
    for (from, to) in replacements {
        assert_eq!(
            text.matches(from).count(),
            1,
            "{relative}: `{from}` must occur once"
        );
        text = text.replace(from, to);
    }
    common::parse(&text)
}

/// The `transport` summary section of a run.
fn transport(scenario: &Scenario) -> Value {
    let (_, summary) = common::run(scenario);
    summary.extras["transport"].clone()
}

fn pair(value: &Value) -> DVec2 {
    DVec2::new(value[0].as_f64().unwrap(), value[1].as_f64().unwrap())
}

#[test]
fn p_only_steady_state_matches_the_force_balance() {
    let cases = [
        // The shipped file switched to P: N = 4, kp = 0.5, drag = 1.
        (
            variant(
                "transport/open_p_vs_pi.toml",
                &[("controller = \"pi\"", "controller = \"p\"")],
            ),
            4.0,
            0.5,
            1.0,
            DVec2::new(0.1, 0.0),
        ),
        // Three robots, other gains, a heavier payload and a diagonal target.
        (
            variant(
                "transport/open_p_vs_pi.toml",
                &[
                    (
                        "controller = \"pi\"",
                        "controller = \"p\"\nv_des = [0.05, 0.08]",
                    ),
                    ("\nkp = 0.5\n", "\nkp = 0.8\n"),
                    ("drag = 1.0", "drag = 2.5"),
                    ("mass = 2.0", "mass = 5.0"),
                    ("[0.0, 90.0, 180.0, 270.0]", "[0.0, 120.0, 240.0]"),
                ],
            ),
            3.0,
            0.8,
            2.5,
            DVec2::new(0.05, 0.08),
        ),
    ];
    for (scenario, n, kp, drag, v_des) in cases {
        let t = transport(&scenario);
        let expected = n * kp * v_des / (n * kp + drag);
        let v = pair(&t["final_velocity"]);
        let relative = (v - expected).length() / expected.length();
        assert!(
            relative < 0.01,
            "{}: v = {v}, force balance gives {expected} ({relative:e} off)",
            scenario.name
        );
        assert!(t["payload_angular_speed"].as_f64().unwrap() < 1e-6, "{t}");
        // The P law leaves the error the balance predicts: drag / (N kp + drag) of v_des.
        let error = t["payload_velocity_error"].as_f64().unwrap();
        assert!(error > 0.3 * v_des.length() * drag / (n * kp + drag), "{t}");
    }
}

#[test]
fn pi_reaches_v_des_for_symmetric_and_one_sided_attachments_and_two_masses() {
    let heavy = ("mass = 2.0", "mass = 8.0");
    let cases = [
        (
            "symmetric, 2 kg",
            variant("transport/open_p_vs_pi.toml", &[]),
        ),
        (
            "symmetric, 8 kg",
            variant("transport/open_p_vs_pi.toml", &[heavy]),
        ),
        (
            "three on one side, 3 kg",
            variant("transport/asymmetric.toml", &[]),
        ),
        (
            "three on one side, 8 kg",
            variant(
                "transport/asymmetric.toml",
                &[
                    ("mass = 3.0", "mass = 8.0"),
                    ("duration = 60.0", "duration = 120.0"),
                ],
            ),
        ),
        (
            "three on one side, revolute",
            variant(
                "transport/asymmetric.toml",
                &[("joint = \"fixed\"", "joint = \"revolute\"")],
            ),
        ),
    ];
    for (label, scenario) in cases {
        let t = transport(&scenario);
        let error = t["payload_velocity_error"].as_f64().unwrap();
        let omega = t["payload_angular_speed"].as_f64().unwrap();
        eprintln!(
            "{label}: |v - v_des| = {error:e}, |omega| = {omega:e}, settling {}",
            t["settling_time"]
        );
        assert!(error < 1e-3, "{label}: {t}");
        assert!(omega < 1e-3, "{label}: {t}");
        assert!(t["settling_time"].is_f64(), "{label}: {t}");
    }
}

#[test]
fn the_robots_are_never_told_the_mass_or_the_drag() {
    let build = |scenario: &Scenario| {
        Simulation::new(scenario, &default_plugins(), SimulationOptions::default())
            .unwrap_or_else(|e| panic!("{e}"))
    };
    let light = variant("transport/asymmetric.toml", &[]);
    let heavy = variant(
        "transport/asymmetric.toml",
        &[
            ("mass = 3.0", "mass = 30.0"),
            ("drag = 1.0", "drag = 7.0"),
            ("angular_drag = 0.2", "angular_drag = 2.0"),
        ],
    );
    let mut a = build(&light);
    let mut b = build(&heavy);
    assert_eq!(
        a.world().resource::<TransportControl>(),
        b.world().resource::<TransportControl>()
    );
    let robots = |sim: &mut Simulation| {
        let world = sim.world_mut();
        let mut rows: Vec<(Robot, TransportRobot)> = world
            .query::<(&Robot, &TransportRobot)>()
            .iter(world)
            .map(|(r, t)| (*r, t.clone()))
            .collect();
        rows.sort_by_key(|(r, _)| r.id);
        rows
    };
    let (ra, rb) = (robots(&mut a), robots(&mut b));
    assert_eq!(ra.len(), 3);
    assert_eq!(
        ra, rb,
        "what a robot knows must not depend on the payload's mass or drag"
    );
}

#[test]
fn anti_windup_keeps_a_saturated_pi_convergent_and_the_integral_within_its_limit() {
    // At rest the P term alone asks for kp |v_des| = 0.05 N per robot, above max_force;
    // the drag needs drag |v_des| / N = 0.025 N, below it. The integral's steady state is
    // drag |v_des| / (N ki) = 0.125 m, inside the 0.15 m limit.
    let limit = 0.15;
    let max_force = 0.04;
    let scenario = variant(
        "transport/open_p_vs_pi.toml",
        &[
            (
                "integral_limit = 1.0",
                &format!("integral_limit = {limit}\nmax_force = {max_force}"),
            ),
            ("duration = 60.0", "duration = 90.0"),
        ],
    );
    let mut sim = Simulation::new(&scenario, &default_plugins(), SimulationOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    let mut peak_integral: f64 = 0.0;
    let mut saturated_first_step = false;
    for step in 0..sim.steps() {
        sim.step().unwrap_or_else(|e| panic!("{e}"));
        let world = sim.world_mut();
        for (integral, force) in world.query::<(&PiIntegral, &TransportForce)>().iter(world) {
            peak_integral = peak_integral.max(integral.0.length());
            assert!(
                integral.0.length() <= limit * (1.0 + 1e-12),
                "step {step}: integral {}",
                integral.0
            );
            assert!(
                force.applied.length() <= max_force * (1.0 + 1e-12),
                "step {step}: force {}",
                force.applied
            );
            saturated_first_step |= step == 0 && force.saturated;
        }
    }
    let summary = sim.run(|_| {}).unwrap_or_else(|e| panic!("{e}"));
    let t = &summary.extras["transport"];
    assert!(
        saturated_first_step,
        "max_force must saturate at the start: {t}"
    );
    assert!(
        peak_integral > 0.99 * limit,
        "the clamp must be reached for the test to mean anything: {peak_integral}"
    );
    assert!(t["payload_velocity_error"].as_f64().unwrap() < 1e-3, "{t}");
    assert!(t["payload_angular_speed"].as_f64().unwrap() < 1e-3, "{t}");
    assert!(
        t["peak_integral"].as_f64().unwrap() <= limit * (1.0 + 1e-12),
        "{t}"
    );
    // Without the clamp the same saturated start winds the integral up past its steady
    // state, and the payload overshoots and settles later.
    let unclamped = transport(&variant(
        "transport/open_p_vs_pi.toml",
        &[
            (
                "integral_limit = 1.0",
                &format!("integral_limit = 100.0\nmax_force = {max_force}"),
            ),
            ("duration = 60.0", "duration = 90.0"),
        ],
    ));
    let settling = |t: &Value| t["settling_time"].as_f64().expect("settles");
    eprintln!(
        "settling with the clamp {} s, without {} s; peak integral with {peak_integral} m, without {} m",
        settling(t),
        settling(&unclamped),
        unclamped["peak_integral"]
    );
    assert!(
        unclamped["peak_integral"].as_f64().unwrap() > limit,
        "{unclamped}"
    );
    assert!(
        settling(t) < settling(&unclamped),
        "clamped {t}\nunclamped {unclamped}"
    );
}
