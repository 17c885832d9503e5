//! `[[obstacle_field]]`: the count, region, minimum gap and shape ranges it promises,
//! seeded reproducibility, its place after the listed obstacles, and clear errors for
//! fields that cannot be placed or are mis-specified.

use std::path::Path;

use glam::DVec2;
use swarmsim::geometry::Shape;
use swarmsim::scenario::{Scenario, ScenarioError, ScenarioOverrides, parse_scenario};
use swarmsim::theory::closest_pair;

const HEAD: &str = r#"name = "field-test"

[simulation]
dt = 0.01
duration = 1.0
seed = 3

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]

[[robots]]
position = [10.0, 10.0]

[[obstacles]]
shape = "circle"
center = [-5.0, -5.0]
radius = 1.5
"#;

const FIELD: &str = r#"
[[obstacle_field]]
min = [-10.0, -10.0]
max = [10.0, 10.0]
count = 60
min_gap = 0.45
size = [0.3, 0.8]
aspect = [0.4, 0.9]
exponent = [2.5, 4.0]
"#;

fn try_parse(text: &str, seed: Option<u64>) -> Result<Scenario, ScenarioError> {
    parse_scenario(
        Path::new("field_test.toml"),
        text.to_string(),
        ScenarioOverrides {
            seed,
            ..ScenarioOverrides::default()
        },
    )
}

fn parse(text: &str) -> Scenario {
    try_parse(text, None).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn field_places_the_count_inside_the_region_with_the_promised_gaps_and_sizes() {
    let scenario = parse(&format!("{HEAD}{FIELD}"));
    assert_eq!(
        scenario.obstacles.len(),
        61,
        "the listed obstacle, then 60 generated"
    );
    // The listed obstacle keeps index 0.
    assert_eq!(scenario.obstacles[0].center, DVec2::new(-5.0, -5.0));
    let mut kinds = [0usize; 3];
    for o in &scenario.obstacles[1..] {
        assert!(
            o.center.x >= -10.0 && o.center.x <= 10.0 && o.center.y >= -10.0 && o.center.y <= 10.0
        );
        let h = o.shape.half_extents();
        let (major, minor) = (h.max_element(), h.min_element());
        assert!((0.3..=0.8).contains(&major), "size {major}");
        match &o.shape {
            Shape::Circle(_) => kinds[0] += 1,
            Shape::Ellipse(_) => kinds[1] += 1,
            Shape::Superellipse(s) => {
                kinds[2] += 1;
                assert!((2.5..=4.0).contains(&s.exponent), "exponent {}", s.exponent);
            }
            other => panic!("the field lists no {}", other.kind()),
        }
        if !matches!(o.shape, Shape::Circle(_)) {
            let aspect = minor / major;
            assert!(
                (0.4 - 1e-12..=0.9 + 1e-12).contains(&aspect),
                "aspect {aspect}"
            );
        }
        // The listed robot's rim keeps the gap to the generated obstacles too.
        let robot_gap = o.project(DVec2::new(10.0, 10.0)).signed_distance - 0.1;
        assert!(robot_gap >= 0.45, "robot gap {robot_gap}");
    }
    assert!(
        kinds.iter().all(|&k| k > 5),
        "all three shapes drawn: {kinds:?}"
    );
    // The smallest exact boundary gap over every pair, listed obstacle included.
    let closest = closest_pair(&scenario.obstacles, 0.45).expect("pairs");
    assert!(
        closest.gap >= 0.45,
        "obstacles {} and {} are {} m apart",
        closest.a,
        closest.b,
        closest.gap
    );
}

#[test]
fn density_sets_the_count_from_the_region_area() {
    let text = format!("{HEAD}{FIELD}").replace("count = 60", "density = 0.1");
    // 20 m x 20 m at 0.1 per square metre.
    assert_eq!(parse(&text).obstacles.len(), 1 + 40);
}

#[test]
fn the_seed_decides_the_field() {
    let text = format!("{HEAD}{FIELD}");
    let a = try_parse(&text, None).unwrap();
    let again = try_parse(&text, None).unwrap();
    let other = try_parse(&text, Some(4)).unwrap();
    assert_eq!(a.obstacles.obstacles(), again.obstacles.obstacles());
    assert_ne!(a.obstacles.obstacles(), other.obstacles.obstacles());
    // Spawn streams are separate: a field leaves the spawn draws alone.
    let spawn = "\n[[spawn]]\nkind = \"random\"\ncount = 20\nmin = [20.0, 20.0]\nmax = [30.0, 30.0]\nmin_spacing = 0.5\n";
    let with_field = parse(&format!("{HEAD}{FIELD}{spawn}"));
    let without = parse(&format!("{HEAD}{spawn}"));
    assert_eq!(with_field.robots, without.robots);
}

#[test]
fn spawned_robots_keep_clear_of_the_generated_obstacles() {
    let spawn = "\n[[spawn]]\nkind = \"grid\"\ncount = 200\nmin = [-10.0, -10.0]\nmax = [10.0, 10.0]\nmin_spacing = 0.5\njitter = 0.05\n";
    let scenario = parse(&format!("{HEAD}{FIELD}{spawn}"));
    for r in &scenario.robots {
        for o in scenario.obstacles.iter() {
            assert!(
                o.project(r.position).signed_distance - 0.1 > 0.0,
                "robot at {} inside {o:?}",
                r.position
            );
        }
    }
}

#[test]
fn a_field_that_cannot_fit_names_its_count() {
    let text = format!("{HEAD}{FIELD}").replace("count = 60", "count = 5000");
    let e = try_parse(&text, None).unwrap_err();
    assert_eq!(e.key, "obstacle_field[0].count", "{e}");
    assert!(e.to_string().contains("cannot place 5000 obstacles"), "{e}");
}

#[test]
fn mis_specified_fields_name_the_key() {
    let field = format!("{HEAD}{FIELD}");
    for (from, to, key) in [
        (
            "count = 60",
            "count = 60\ndensity = 0.1",
            "obstacle_field[0].density",
        ),
        ("count = 60", "", "obstacle_field[0].count"),
        ("count = 60", "count = 0", "obstacle_field[0].count"),
        (
            "min_gap = 0.45",
            "min_gap = -1.0",
            "obstacle_field[0].min_gap",
        ),
        (
            "aspect = [0.4, 0.9]",
            "aspect = [0.4, 1.5]",
            "obstacle_field[0].aspect",
        ),
        (
            "size = [0.3, 0.8]",
            "size = [0.8, 0.3]",
            "obstacle_field[0].size",
        ),
        (
            "exponent = [2.5, 4.0]",
            "exponent = [1.0, 4.0]",
            "obstacle_field[0].exponent",
        ),
        (
            "max = [10.0, 10.0]",
            "max = [-20.0, 10.0]",
            "obstacle_field[0].max",
        ),
        (
            "size = [0.3, 0.8]",
            "size = [0.3, 0.8]\nshapes = []",
            "obstacle_field[0].shapes",
        ),
        (
            "size = [0.3, 0.8]",
            "size = [0.3, 0.8]\nheight = 2.0",
            "obstacle_field[0].height",
        ),
    ] {
        let text = field.replace(from, to);
        let e = try_parse(&text, None).unwrap_err();
        assert_eq!(e.key, key, "{from:?} -> {to:?}: {e}");
    }
}
