//! The social-force law (`[controller] law = "social_force"`) against cases with known
//! answers: two robots head-on, one robot driving at a wall, and byte-identical output
//! on one and two threads.

use crate::common;

/// `b ln(a tau / v0)` with the defaults `a = 25 m/s^2`, `b = 0.08 m`, `tau = 0.5 s` and
/// `v0 = 0.1 m/s`: where the driving term and one contact's repulsion balance.
fn balance_gap() -> f64 {
    0.08 * (25.0_f64 * 0.5 / 0.1).ln()
}

fn scenario(robots: &str, obstacles: &str, duration: f64) -> String {
    format!(
        r#"name = "social-force"
[simulation]
dt = 0.01
duration = {duration}

# [robot] defaults: radius 0.1 m, mass 1 kg, sensing range 0.5 m.
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.1, 0.0]
avoid_robots = true
law = "social_force"
{robots}
{obstacles}"#
    )
}

#[test]
fn two_robots_head_on_stop_facing_each_other_at_the_balance_gap() {
    // Symmetric on the x axis: nothing pushes sideways, so neither deflects. Each is
    // driven at 0.1 m/s into the other and held where (v0 - 0)/tau = a exp(-gap/b).
    let robots = "[[robots]]\nposition = [-1.0, 0.0]\nv_des = [0.1, 0.0]\n\
                  [[robots]]\nposition = [1.0, 0.0]\nv_des = [-0.1, 0.0]\n";
    let s = common::parse(&scenario(robots, "", 60.0));
    let (mut sim, summary) = common::run(&s);
    let robots = common::final_states(&mut sim);
    let [(left, lv), (right, rv)] = robots[..] else {
        panic!("two robots expected, got {robots:?}")
    };
    assert_eq!((left.y, right.y), (0.0, 0.0), "no sideways deflection");
    assert!(
        (left.x + right.x).abs() < 1e-12,
        "symmetric: {left} {right}"
    );
    let gap = right.x - left.x - 0.2;
    assert!(
        (gap - balance_gap()).abs() < 1e-9,
        "gap {gap} against the balance {}",
        balance_gap()
    );
    assert!(lv.length() < 1e-9 && rv.length() < 1e-9, "{lv} {rv}");
    assert_eq!(summary.collisions.robot_robot, 0);
    // At rest short of their desired velocity: the trap detector reports the deadlock.
    assert_eq!(summary.trapped.count, 2, "{:?}", summary.trapped);
}

#[test]
fn a_robot_driving_at_a_wall_stops_where_driving_and_repulsion_balance() {
    // A wall face at x = 1.0 (a 0.2 m thick box centred at x = 1.1); the robot starts at
    // rest 0.9 m from it, beyond sensing range, at 0.1 m/s desired.
    let wall = "[[obstacles]]\nshape = \"box\"\ncenter = [1.1, 0.0]\nsize = [0.2, 4.0]\n";
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n";
    let s = common::parse(&scenario(robots, wall, 60.0));
    let (mut sim, summary) = common::run(&s);
    let [(p, v)] = common::final_states(&mut sim)[..] else {
        panic!("one robot expected")
    };
    let gap = 1.0 - p.x - 0.1;
    assert!(
        (gap - balance_gap()).abs() < 1e-9,
        "gap {gap} against the balance {}",
        balance_gap()
    );
    assert_eq!(p.y, 0.0);
    assert!(v.length() < 1e-9, "{v}");
    assert_eq!(summary.collisions.robot_obstacle, 0);
    // Before it came to rest it overshot (the linearised motion is underdamped:
    // stiffness v0/(tau b) = 2.5 /s^2 against damping 1/tau = 2 /s), but never touched.
    let min_gap = summary.min_gap.expect("the wall was sensed");
    assert!(
        min_gap < balance_gap() - 1e-3 && min_gap > 0.0,
        "min gap {min_gap}"
    );
}

#[test]
fn social_force_output_is_byte_identical_across_runs_and_thread_counts() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, threads: &str| {
        let out = dir.path().join(name);
        let (ok, _, stderr) = common::swarmsim(&[
            "run",
            "scenarios/benchmarks/doorway.toml",
            "--set",
            "controller.law=social_force",
            "--out",
            out.to_str().unwrap(),
            "--threads",
            threads,
            "--duration",
            "40",
            "--quiet",
        ]);
        assert!(ok, "{stderr}");
        out
    };
    let (first, again, two) = (run("first", "1"), run("again", "1"), run("two", "2"));
    for file in ["trajectory.csv", "events.csv"] {
        let a = std::fs::read(first.join(file)).unwrap();
        assert!(file == "events.csv" || a.len() > 100, "{file} too short");
        assert!(
            a == std::fs::read(again.join(file)).unwrap(),
            "{file}: rerun"
        );
        assert!(
            a == std::fs::read(two.join(file)).unwrap(),
            "{file}: threads"
        );
    }
}

#[test]
fn the_law_key_changes_the_run() {
    // The same file under each law: the paper's law holds the robot at its own
    // equilibrium gap, not at the social force's.
    let wall = "[[obstacles]]\nshape = \"box\"\ncenter = [1.1, 0.0]\nsize = [0.2, 4.0]\n";
    let robots = "[[robots]]\nposition = [0.0, 0.0]\n";
    let text = scenario(robots, wall, 60.0).replace("law = \"social_force\"\n", "");
    let (mut sim, _) = common::run(&common::parse(&text));
    let [(p, _)] = common::final_states(&mut sim)[..] else {
        panic!("one robot expected")
    };
    let gap = 1.0 - p.x - 0.1;
    assert!((gap - balance_gap()).abs() > 0.05, "paper's gap {gap}");
}

#[test]
fn a_campaign_axis_sweeps_the_law() {
    use crate::campaign_fixture::{CampaignFolder, column, table_without_wall_time};
    let campaign = crate::campaign_fixture::trap_channel_campaign(
        3,
        1,
        "[set]\nsimulation.duration = 20.0\n[[axis]]\nkey = \"controller.law\"\nvalues = [\"paper\", \"social_force\"]\n",
    );
    let folder = CampaignFolder::new(&campaign, None);
    let (ok, stdout, stderr) = folder.sweep("dir", &[]);
    assert!(ok, "{stdout}{stderr}");
    let table = table_without_wall_time(&folder.out("dir"));
    assert_eq!(
        column(&table, "controller.law"),
        ["paper", "social_force"],
        "{:?}",
        table[0]
    );
    let gaps = column(&table, "min_gap");
    assert_ne!(gaps[0], gaps[1], "the two laws ran the same: {gaps:?}");
}

#[test]
fn check_says_its_theory_is_of_the_papers_law() {
    let dir = tempfile::tempdir().unwrap();
    let source = std::fs::read_to_string(common::scenario_path("benchmarks/doorway.toml")).unwrap();
    let social = source.replacen(
        "avoid_robots = true\n",
        "avoid_robots = true\nlaw = \"social_force\"\n",
        1,
    );
    assert_ne!(social, source);
    let path = dir.path().join("doorway_social_force.toml");
    std::fs::write(&path, social).unwrap();
    let note =
        "runs [controller] law = \"social_force\"; the quantities below are of the paper's law";
    let (_, stdout, stderr) = common::swarmsim(&["check", path.to_str().unwrap()]);
    assert!(stdout.contains(note), "{stdout}{stderr}");
    let (_, paper, _) = common::swarmsim(&["check", "scenarios/benchmarks/doorway.toml"]);
    assert!(!paper.contains(note), "{paper}");
}
