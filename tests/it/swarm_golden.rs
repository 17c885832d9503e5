//! Collision-count regression for the shipped swarm scenario: the counts are pinned in
//! tests/golden/swarm_600_mixed_field.json. A change in dynamics, sensing or contact
//! detection that changes them fails here; if the change is intended, re-bless with
//! `SWARMSIM_BLESS=1 cargo test --release --test it swarm_golden` and commit the file.

use crate::common;

use serde_json::{Value, json};

#[test]
fn swarm_collision_counts_match_the_golden_file() {
    let scenario = common::load("swarm/swarm_600_mixed_field.toml");
    let (_, summary) = common::run(&scenario);
    let actual = json!({
        "robots": summary.robots,
        "steps": summary.steps,
        "collisions": summary.collisions,
        "analytic_collisions": summary.analytic_collisions,
        "trapped": summary.trapped.count,
        "converged": summary.converged,
        "switches": summary.switches,
        // Rounded to 1 um: the golden file pins behaviour, not the last bits.
        "min_gap_um": summary.min_gap.map(|g| (g * 1e6).round() as i64),
        "min_robot_gap_um": summary.min_robot_gap.map(|g| (g * 1e6).round() as i64),
    });
    // Engine and exact geometry must agree whatever the golden numbers are.
    assert_eq!(
        summary.collisions, summary.analytic_collisions,
        "engine vs analytic counts"
    );
    let path = common::repo_root().join("tests/golden/swarm_600_mixed_field.json");
    if std::env::var_os("SWARMSIM_BLESS").is_some() {
        std::fs::write(&path, serde_json::to_string_pretty(&actual).unwrap() + "\n").unwrap();
        return;
    }
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; create it with SWARMSIM_BLESS=1 cargo test --release --test it swarm_golden",
                path.display()
            )
        }))
        .unwrap();
    assert_eq!(
        actual, expected,
        "swarm counts changed; if intended, re-bless with SWARMSIM_BLESS=1 cargo test --release --test it swarm_golden"
    );
}
