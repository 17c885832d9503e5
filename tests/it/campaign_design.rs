//! Campaign designs: grids, zip groups, ranges, random and Latin hypercube samples, and
//! run seeds that depend only on the campaign seed and the run index.

use std::path::Path;

use swarmsim::campaign::{CampaignPlan, parse_campaign, plan_campaign, run_seed};

use crate::campaign_fixture::{CampaignFolder, SPAWN_SCENARIO};

fn plan(campaign: &str) -> CampaignPlan {
    let folder = CampaignFolder::new(campaign, Some(SPAWN_SCENARIO));
    let path = folder.campaign();
    let campaign = parse_campaign(&path, campaign.to_string()).unwrap_or_else(|e| panic!("{e}"));
    plan_campaign(campaign, &swarmsim::default_plugins(), false).unwrap_or_else(|e| panic!("{e}"))
}

fn floats(plan: &CampaignPlan, axis: usize) -> Vec<f64> {
    plan.points
        .iter()
        .map(|p| {
            p.values[axis]
                .as_float()
                .or(p.values[axis].as_integer().map(|i| i as f64))
                .expect("number")
        })
        .collect()
}

#[test]
fn grid_of_lists_and_ranges_with_replicates() {
    let plan = plan(
        r#"
scenario = "base.toml"
replicates = 3
[[axis]]
key = "controller.p"
values = [0.01, 0.02]
[[axis]]
key = "controller.k_r"
start = 0.01
stop = 1.0
num = 3
spacing = "log"
[[axis]]
key = "spawn.0.count"
start = 1
stop = 2
num = 2
"#,
    );
    assert_eq!(plan.points.len(), 2 * 3 * 2);
    assert_eq!(plan.runs.len(), 36);
    // The first axis varies slowest, the last fastest.
    assert_eq!(floats(&plan, 0)[..6], [0.01; 6]);
    let k_r = floats(&plan, 1);
    assert_eq!(k_r[0], 0.01);
    assert!((k_r[2] - 0.1).abs() < 1e-15, "{k_r:?}");
    assert_eq!(k_r[4], 1.0);
    // Integer ends give integers.
    assert_eq!(plan.points[1].values[2], toml::Value::Integer(2));
    // Replicates are innermost: runs 0..3 share point 0.
    assert_eq!(plan.runs[2].point, 0);
    assert_eq!(plan.runs[3].point, 1);
    // Runs 6..9 are point 2: p = 0.01, k_r = 0.1, one robot.
    let text = plan.scenario_text(&plan.runs[6]);
    assert!(
        text.contains("k_r = 0.1") && text.contains("count = 1"),
        "{text}"
    );
}

#[test]
fn zipped_axes_advance_together() {
    let plan = plan(
        r#"
scenario = "base.toml"
[[axis]]
key = "obstacles.0.center"
values = [[3.0, 0.25], [4.0, 0.25], [5.0, 0.25]]
zip = "place"
[[axis]]
key = "controller.p"
values = [0.01, 0.02]
[[axis]]
key = "obstacles.0.radius"
values = [0.3, 0.4, 0.5]
zip = "place"
"#,
    );
    assert_eq!(plan.points.len(), 6);
    for point in &plan.points {
        let x = point.values[0].as_array().expect("pair")[0]
            .as_float()
            .expect("x");
        let radius = point.values[2].as_float().expect("radius");
        assert!(
            (radius - (0.3 + 0.1 * (x - 3.0))).abs() < 1e-12,
            "{point:?}"
        );
    }
    let text = plan.scenario_text(&plan.runs[5]);
    assert!(
        text.contains("center = [5.0, 0.25]") && text.contains("radius = 0.5"),
        "{text}"
    );
}

#[test]
fn latin_hypercube_puts_one_sample_in_each_stratum() {
    let plan = plan(
        r#"
scenario = "base.toml"
design = "lhs"
seed = 11
[[axis]]
key = "controller.p"
min = 0.01
max = 0.05
samples = 8
[[axis]]
key = "controller.k_r"
min = 0.02
max = 0.1
samples = 8
[[axis]]
key = "controller.k"
values = [1.0, 2.0]
"#,
    );
    // The sampled block (8 points) times the listed axis (2 values).
    assert_eq!(plan.points.len(), 16);
    for (axis, (min, max)) in [(0, (0.01, 0.05)), (1, (0.02, 0.1))] {
        let values = floats(&plan, axis);
        let mut strata: Vec<usize> = values[..]
            .iter()
            .step_by(2)
            .map(|v| ((v - min) / (max - min) * 8.0).floor() as usize)
            .collect();
        strata.sort();
        assert_eq!(
            strata,
            (0..8).collect::<Vec<_>>(),
            "axis {axis}: {values:?}"
        );
    }
    // The two sampled axes are not drawn in lockstep.
    let p = floats(&plan, 0);
    let k_r = floats(&plan, 1);
    let rank = |v: &[f64]| {
        let mut order: Vec<usize> = (0..v.len()).step_by(2).collect();
        order.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
        order
    };
    assert_ne!(rank(&p), rank(&k_r));
}

#[test]
fn random_design_draws_the_requested_count_within_bounds() {
    let plan = plan(
        r#"
scenario = "base.toml"
design = "random"
[[axis]]
key = "controller.p"
min = 0.001
max = 0.1
samples = 25
spacing = "log"
"#,
    );
    assert_eq!(plan.points.len(), 25);
    let values = floats(&plan, 0);
    assert!(
        values.iter().all(|v| (0.001..=0.1).contains(v)),
        "{values:?}"
    );
    // Log-uniform: about half the samples below the geometric midpoint 0.01.
    let below = values.iter().filter(|&&v| v < 0.01).count();
    assert!((5..=20).contains(&below), "{below} of 25 below 0.01");
}

#[test]
fn run_seeds_depend_only_on_campaign_seed_and_index() {
    let campaign =
        |axes: &str| format!("scenario = \"base.toml\"\nseed = 99\nreplicates = 2\n{axes}");
    let a = plan(&campaign(
        "[[axis]]\nkey = \"controller.p\"\nvalues = [0.01, 0.02]\n",
    ));
    let b = plan(&campaign(
        "[[axis]]\nkey = \"controller.k\"\nvalues = [3.0, 2.0]\n",
    ));
    for (ra, rb) in a.runs.iter().zip(&b.runs) {
        assert_eq!(ra.seed, rb.seed);
        assert_eq!(ra.seed, run_seed(99, ra.index));
    }
    let seeds: std::collections::BTreeSet<u64> = a.runs.iter().map(|r| r.seed).collect();
    assert_eq!(seeds.len(), a.runs.len(), "replicates get distinct seeds");
    assert!(
        a.scenario_text(&a.runs[1])
            .contains(&format!("seed = {}", a.runs[1].seed))
    );
    assert!(Path::new(&a.campaign.scenario_path).ends_with("base.toml"));
}
