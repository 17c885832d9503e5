//! The navigation metrics reach campaigns: `sweep` merges them into `results.csv` like
//! any summary value, and `sweep plot` draws them over an axis.

use crate::campaign_fixture::{CampaignFolder, column, table_without_wall_time};
use crate::common::swarmsim;

/// One robot 2 m from its goal in free space, at two preferred speeds.
const BASE: &str = r#"name = "goals-campaign"

[simulation]
dt = 0.01
duration = 60.0
seed = 1
record_every = 100

[robot]
radius = 0.1
sensing_range = 0.5

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]

[goals]
v0 = 0.1

[[robots]]
position = [0.0, 0.0]
goal = [2.0, 0.0]
"#;

const CAMPAIGN: &str = r#"scenario = "base.toml"
seed = 5
replicates = 1

[[axis]]
key = "goals.v0"
values = [0.1, 0.2]
"#;

#[test]
fn navigation_metrics_are_merged_and_plotted_over_an_axis() {
    let folder = CampaignFolder::new(CAMPAIGN, Some(BASE));
    let (ok, stdout, stderr) = folder.sweep("dir", &["--jobs", "1"]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("dir");
    let table = table_without_wall_time(&dir);
    let numbers = |key: &str| -> Vec<f64> {
        column(&table, key)
            .iter()
            .map(|t| t.parse().unwrap_or_else(|_| panic!("{key}: {t:?}")))
            .collect()
    };
    assert_eq!(numbers("navigation.arrived"), [1.0, 1.0]);
    assert_eq!(numbers("navigation.success_rate"), [1.0, 1.0]);
    let times = numbers("navigation.time_to_goal.mean");
    // Twice the speed: the 1.55 m at v0 take half the time, and so does the tail inside
    // the slow-down radius, whose rate is v0 / slow_radius.
    assert!(
        times[1] < 0.6 * times[0] && times[1] > 0.4 * times[0],
        "time to goal at v0 = 0.1 and 0.2: {times:?}"
    );
    let (ok, stdout, stderr) = swarmsim(&[
        "sweep",
        "plot",
        dir.to_str().expect("utf-8"),
        "--x",
        "goals.v0",
        "--metric",
        "navigation.time_to_goal.mean",
        "--format",
        "svg",
        "--name",
        "time_to_goal",
    ]);
    assert!(ok, "{stdout}{stderr}");
    let svg = std::fs::read_to_string(dir.join("plots").join("time_to_goal.svg"))
        .expect("the plot was written");
    assert!(
        svg.contains("navigation.time_to_goal.mean"),
        "the axis is labelled"
    );
}
