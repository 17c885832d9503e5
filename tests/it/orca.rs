//! ORCA (`[controller] law = "orca"`) against cases with known answers: two robots
//! head-on, one robot driving at a wall, one robot passing a circle, byte-identical
//! output on one and two threads, and the law named in the summary and by `check`.

use crate::common;

#[test]
fn two_robots_head_on_pass_each_on_its_right_grazing() {
    // On the x axis the relative velocity lies on the velocity obstacle's axis, where
    // RVO2's rule (det(p, w) > 0 for the left leg) sends each robot to its right leg:
    // the pass is point-symmetric. ORCA's least change puts the relative velocity on the
    // leg, whose line passes the other robot at exactly 2r: they graze, each ending r
    // off the axis, and rapier registers the one touch.
    let (states, summary) = common::run_law("orca", common::HEAD_ON_PAIR, "", 40.0);
    let [(left, lv), (right, rv)] = states[..] else {
        panic!("two robots expected")
    };
    assert!(
        left.x > 2.5 && right.x < -2.5,
        "they passed: {left} {right}"
    );
    assert!(
        (left + right).length() < 1e-12,
        "point-symmetric: {left} {right}"
    );
    assert!(
        left.y < 0.0,
        "the robot heading +x passed on its right: {left}"
    );
    assert!((left.y + 0.1).abs() < 1e-4, "offset r: {left}");
    assert!(
        (lv - glam::DVec2::new(0.1, 0.0)).length() < 1e-9 && (rv + lv).length() < 1e-12,
        "back at v_des: {lv} {rv}"
    );
    let gap = summary.min_robot_gap.expect("the robots sensed each other");
    assert!((0.0..1e-4).contains(&gap), "grazing: min gap {gap}");
    assert!(
        summary.collisions.robot_robot <= 1,
        "{:?}",
        summary.collisions
    );
}

#[test]
fn a_robot_driving_at_a_wall_slows_as_gap_over_the_obstacle_horizon() {
    // Wall face at x = 1.0. Once sensed, the half-plane v_x <= gap / tau_obst (tau_obst
    // = 10 s) binds and the tracking force reaches it in one step, so the gap shrinks
    // by the factor 1 - dt / tau_obst per step and never closes: at the end
    // v_x = gap_before / tau_obst = gap / (tau_obst - dt).
    let (states, summary) = common::run_law("orca", common::ONE_ROBOT, common::WALL_AHEAD, 60.0);
    let [(p, v)] = states[..] else {
        panic!("one robot expected")
    };
    let gap = 1.0 - p.x - 0.1;
    assert!(gap > 0.0 && gap < 0.01, "gap {gap}");
    assert!((v.x - gap / (10.0 - 0.01)).abs() < 1e-12, "v {v} gap {gap}");
    assert_eq!((p.y, v.y), (0.0, 0.0));
    assert_eq!(summary.collisions.robot_obstacle, 0);
    let min_gap = summary.min_gap.expect("the wall was sensed");
    assert!(
        (min_gap - gap).abs() < 1e-12,
        "monotone approach: {min_gap} {gap}"
    );
}

#[test]
fn a_robot_passes_a_circle_on_the_side_it_starts_on() {
    // A circle of radius 0.3 m at the origin, the robot 0.05 m above the axis heading
    // +x: under `circle_obstacles = "half_plane"` the tangent half-plane of the closest
    // point turns it upward around the circle; it never touches, and beyond it resumes
    // v_des.
    let circle = "[controller.orca]\ncircle_obstacles = \"half_plane\"\n\
                  [[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.3\n";
    let robots = "[[robots]]\nposition = [-2.0, 0.05]\n";
    let (states, summary) = common::run_law("orca", robots, circle, 60.0);
    let [(p, v)] = states[..] else {
        panic!("one robot expected")
    };
    assert!(p.x > 2.5 && p.y > 0.05, "passed above: {p}");
    assert!((v - glam::DVec2::new(0.1, 0.0)).length() < 1e-12, "{v}");
    assert_eq!(summary.collisions.robot_obstacle, 0);
    let min_gap = summary.min_gap.expect("the circle was sensed");
    assert!(min_gap > 0.01, "min gap {min_gap}");
}

#[test]
fn a_robot_passes_a_circle_along_the_tangent_of_its_cone() {
    // The same pass under the default `circle_obstacles = "cone"`: the circle is a static
    // robot of radius 0.3 m, so once sensed (centre 0.9 m away) the robot takes the
    // tangent from its position to the disk of radius r + R = 0.4 m, as RVO2 passes an
    // agent, and stays on it: each step's tangent from a point of that line is the same
    // line. It grazes the disk (gap near zero, where the half-plane kept more than
    // 0.01 m) above the axis, and, going straight along the tangent instead of being
    // held back to gap / horizon, is past the circle at 25 s where the half-plane's
    // robot is still climbing its side.
    let circle = "[[obstacles]]\nshape = \"circle\"\ncenter = [0.0, 0.0]\nradius = 0.3\n";
    let half_plane = "[controller.orca]\ncircle_obstacles = \"half_plane\"\n";
    let robots = "[[robots]]\nposition = [-2.0, 0.05]\n";
    let (cone, cone_summary) = common::run_law("orca", robots, circle, 25.0);
    let (plane, plane_summary) =
        common::run_law("orca", robots, &format!("{half_plane}{circle}"), 25.0);
    let ([(p_cone, _)], [(p_plane, _)]) = (&cone[..], &plane[..]) else {
        panic!("one robot expected")
    };
    let cone_gap = cone_summary.min_gap.expect("the circle was sensed");
    let plane_gap = plane_summary.min_gap.expect("the circle was sensed");
    assert!(cone_gap.abs() < 2e-3, "grazes: {cone_gap}");
    assert!(plane_gap > 0.01, "{plane_gap}");
    // It leaves the disk along the tangent parallel to v_des = (0.1, 0): at the height
    // r + R = 0.4 m above the centre (1.2e-6 m above it in this run).
    assert!(
        (p_cone.y - 0.4).abs() < 1e-5,
        "passed above at 0.4 m: {p_cone}"
    );
    assert!(
        p_cone.x > p_plane.x + 0.5,
        "cone {p_cone} half-plane {p_plane}"
    );
}

#[test]
fn orca_output_is_byte_identical_across_runs_and_thread_counts() {
    // 10,000 robots, so the control stage runs on the worker pool with two threads.
    let dir = tempfile::tempdir().unwrap();
    let first = common::assert_law_runs_identical(
        dir.path(),
        "scenarios/benchmarks/disk_swap_10k.toml",
        "orca",
        "0.5",
    );
    let summary = common::summary_json(&first);
    assert_eq!(summary["law"], "orca", "{summary}");
    assert_eq!(summary["controller"]["solved"], 10_000 * 50, "{summary}");
}

#[test]
fn the_summary_names_the_papers_law_and_has_null_program_counts() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paper");
    let (ok, _, stderr) = common::swarmsim(&[
        "run",
        "scenarios/benchmarks/doorway.toml",
        "--out",
        out.to_str().unwrap(),
        "--duration",
        "1",
        "--quiet",
    ]);
    assert!(ok, "{stderr}");
    let summary = common::summary_json(&out);
    assert_eq!(summary["law"], "paper");
    assert!(summary["controller"]["solved"].is_null(), "{summary}");
    assert!(summary["controller"]["infeasible"].is_null(), "{summary}");
}

#[test]
fn check_says_its_theory_is_of_the_papers_law_under_orca() {
    let dir = tempfile::tempdir().unwrap();
    let source = std::fs::read_to_string(common::scenario_path("benchmarks/doorway.toml")).unwrap();
    let orca = source.replacen(
        "avoid_robots = true\n",
        "avoid_robots = true\nlaw = \"orca\"\n",
        1,
    );
    assert_ne!(orca, source);
    let path = dir.path().join("doorway_orca.toml");
    std::fs::write(&path, orca).unwrap();
    let (_, stdout, stderr) = common::swarmsim(&["check", path.to_str().unwrap()]);
    assert!(
        stdout.contains(
            "runs [controller] law = \"orca\"; the quantities below are of the paper's law"
        ),
        "{stdout}{stderr}"
    );
}

#[test]
fn a_small_and_a_large_robot_head_on_pass_grazing_at_the_sum_of_their_radii() {
    // As for one radius, with the combined radius r_1 + r_2 = 0.3 m: the least change puts
    // the relative velocity on a leg of the velocity obstacle, whose line passes the other
    // robot at exactly r_1 + r_2, so the two end 0.3 m apart across the axis, each on its
    // right, and the pass grazes. (The one touch rapier registers moves the 1 kg robot
    // four times as far as the 4 kg one, so the pass is not exactly point-symmetric.)
    // With one radius (0.1 m) for both they would end 0.2 m apart, overlapping by 0.1 m.
    let (states, summary) = common::run_law("orca", common::MIXED_HEAD_ON_PAIR, "", 40.0);
    let [(left, lv), (right, rv)] = states[..] else {
        panic!("two robots expected")
    };
    assert!(
        left.x > 2.5 && right.x < -2.5,
        "they passed: {left} {right}"
    );
    assert!(
        left.y < 0.0 && right.y > 0.0,
        "each on its right: {left} {right}"
    );
    let across = right.y - left.y;
    assert!((across - 0.3).abs() < 1e-4, "r_1 + r_2 apart: {across}");
    assert!(
        (lv - glam::DVec2::new(0.1, 0.0)).length() < 1e-9
            && (rv + glam::DVec2::new(0.1, 0.0)).length() < 1e-9,
        "back at v_des: {lv} {rv}"
    );
    let gap = summary.min_robot_gap.expect("the robots sensed each other");
    assert!((0.0..1e-4).contains(&gap), "grazing: min gap {gap}");
    assert!(
        summary.collisions.robot_robot <= 1,
        "{:?}",
        summary.collisions
    );
}

#[test]
fn a_small_and_a_large_robot_turn_by_the_cone_of_the_sum_of_their_radii() {
    // The first step they sense each other, at centre distance d, the relative velocity
    // (0.2 m/s) lies on the axis of the velocity obstacle, whose half-angle is
    // asin((r_1 + r_2) / d): the least change to a leg is 0.2 s with s = 0.3 / d, the
    // small robot takes half of it along the leg's normal, so its sideways speed is
    // 0.1 s cos(asin s). One radius for both (0.2 / (d - 0.1)) would turn it a quarter less.
    let scenario = common::parse(&common::law_scenario(
        "orca",
        common::MIXED_HEAD_ON_PAIR,
        "",
        10.0,
    ));
    let mut sim = swarmsim::sim::Simulation::new(
        &scenario,
        &swarmsim::default_plugins(),
        swarmsim::sim::SimulationOptions::default(),
    )
    .unwrap();
    for _ in 0..1000 {
        let before = common::final_states(&mut sim);
        sim.step().unwrap();
        let after = common::final_states(&mut sim);
        let v = after[0].1;
        if v.y != 0.0 {
            let d = before[1].0.x - before[0].0.x;
            let s = 0.3 / d;
            let expected = -0.1 * s * s.asin().cos();
            assert!(
                (v.y - expected).abs() < 1e-12,
                "d {d}: v {v}, expected {expected}"
            );
            return;
        }
    }
    panic!("the robots never turned");
}

#[test]
fn a_robot_heading_at_a_box_face_turns_along_it_before_contact() {
    // A 1 m box whose left face is at x = 1, the robot heading +x at it 0.35 m below the
    // face's middle, v_des = (0.1, 0). Under the default `polygon_obstacles = "edges"`
    // the face's velocity obstacle (RVO2's, from its two corners) reaches the robot's
    // velocity once the box is sensed; the nearer boundary is the leg past the lower
    // corner, so the robot turns down along the leg before reaching the face, passes the
    // corner and is beyond the box at the end. Under `"half_plane"` the supporting
    // half-plane of the face only holds it to gap / horizon: it stops at the face.
    let block = "[[obstacles]]\nshape = \"box\"\ncenter = [1.5, 0.0]\nsize = [1.0, 1.0]\n";
    let robots = "[[robots]]\nposition = [0.0, -0.35]\n";
    let (edges, summary) = common::run_law("orca", robots, block, 60.0);
    let [(p, v)] = edges[..] else {
        panic!("one robot expected")
    };
    // It leaves along the bottom face, r below it (y = -0.6), at v_des.
    assert!(
        p.x > 2.5 && (-1e-4..0.0).contains(&(p.y + 0.6)),
        "passed below the box: {p}"
    );
    assert!((v - glam::DVec2::new(0.1, 0.0)).length() < 1e-9, "{v}");
    // The leg passes the corner at a gap of zero: the exact gap stays positive (4e-6 m
    // in this run), and rapier registers the graze, at depth 0, as one contact.
    let min_gap = summary.min_gap.expect("the box was sensed");
    assert!(
        min_gap > 0.0 && min_gap < 1e-4,
        "grazes the corner: {min_gap}"
    );
    assert_eq!(summary.collisions.robot_obstacle, 1);
    let half_plane = "[controller.orca]\npolygon_obstacles = \"half_plane\"\n";
    let (plane, _) = common::run_law("orca", robots, &format!("{half_plane}{block}"), 60.0);
    let [(q, _)] = plane[..] else {
        panic!("one robot expected")
    };
    assert!(
        q.x < 0.9 && (q.y + 0.35).abs() < 1e-9,
        "held at the face: {q}"
    );
}

#[test]
fn robots_passing_polygons_never_penetrate_them() {
    // Robots driven +x past a polygon, a segment, an ellipse and a superellipse (the last
    // two by their contact polygons), each in the way of some: RVO2's edge half-planes
    // keep every one out: none penetrates.
    let obstacles = "[[obstacles]]\nshape = \"polygon\"\n\
        vertices = [[1.0, -1.6], [1.8, -1.4], [1.5, -0.8]]\n\
        [[obstacles]]\nshape = \"segment\"\nfrom = [1.5, -0.4]\nto = [1.2, 0.3]\nthickness = 0.1\n\
        [[obstacles]]\nshape = \"ellipse\"\ncenter = [1.5, 1.0]\nsemi_axes = [0.4, 0.25]\nrotation_deg = 20.0\n\
        [[obstacles]]\nshape = \"superellipse\"\ncenter = [1.5, 1.8]\nsemi_axes = [0.3, 0.2]\nexponent = 4.0\n";
    let robots: String = (0..9)
        .map(|i| {
            format!(
                "[[robots]]\nposition = [0.0, {:.2}]\n",
                -1.6 + 0.45 * i as f64
            )
        })
        .collect();
    let (states, summary) = common::run_law("orca", &robots, obstacles, 60.0);
    assert!(
        states.iter().all(|(p, _)| p.x > 3.0),
        "all passed: {states:?}"
    );
    // Each robot in the way passes along a leg, at a gap of zero: the exact gap stays
    // positive (1.4e-6 m in this run) and rapier registers at most one graze per robot.
    let min_gap = summary.min_gap.expect("the obstacles were sensed");
    assert!(min_gap > 0.0, "min gap {min_gap}");
    assert!(
        summary.collisions.robot_obstacle <= 9,
        "{:?}",
        summary.collisions
    );
}

#[test]
fn orca_edges_are_byte_identical_across_runs_and_thread_counts() {
    // 1,200 robots, enough for the control stage to run on the worker pool with two
    // threads, driven into boxes (the arena walls), a polygon, a segment, an ellipse and a
    // superellipse, whose polygons are made when a robot first senses them.
    let dir = tempfile::tempdir().unwrap();
    let obstacles = "[arena]\nkind = \"box\"\nmin = [-10.0, -10.0]\nmax = [10.0, 10.0]\n\
        [[obstacles]]\nshape = \"polygon\"\nvertices = [[1.0, -6.0], [3.0, -5.0], [1.5, -3.0]]\n\
        [[obstacles]]\nshape = \"segment\"\nfrom = [1.0, -2.0]\nto = [1.5, 1.0]\nthickness = 0.1\n\
        [[obstacles]]\nshape = \"ellipse\"\ncenter = [2.0, 3.0]\nsemi_axes = [1.0, 0.5]\n\
        [[obstacles]]\nshape = \"superellipse\"\ncenter = [2.0, 6.0]\nsemi_axes = [0.8, 0.6]\nexponent = 4.0\n\
        [[spawn]]\nkind = \"grid\"\ncount = 1200\nmin = [-9.5, -9.5]\nmax = [0.5, 9.5]\nmin_spacing = 0.25\n";
    let path = dir.path().join("edges.toml");
    std::fs::write(&path, common::law_scenario("orca", "", obstacles, 30.0)).unwrap();
    let first = common::assert_law_runs_identical(dir.path(), path.to_str().unwrap(), "orca", "10");
    let summary = common::summary_json(&first);
    assert_eq!(summary["controller"]["solved"], 1200 * 1000, "{summary}");
}
