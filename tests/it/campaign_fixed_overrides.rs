//! Fixed overrides: a campaign's `[set]` table (applied to every run, recorded in the
//! manifest, not a column) and `swarmsim run --set KEY=VALUE`, with bad keys and values
//! rejected by name.

use crate::campaign_fixture::{
    CampaignFolder, column, table_without_wall_time, trap_channel_campaign,
};
use crate::common::{scenario_path, swarmsim};

fn campaign_with_set(set: &str) -> String {
    trap_channel_campaign(
        3,
        2,
        &format!(
            r#"
[set]
{set}
[[axis]]
key = "controller.p"
values = [0.015, 0.15]
"#
        ),
    )
}

#[test]
fn a_set_table_applies_to_every_run_and_is_no_column() {
    let folder = CampaignFolder::new(&campaign_with_set("simulation.duration = 1.5"), None);
    let campaign = folder.campaign();
    let (ok, stdout, stderr) = swarmsim(&["sweep", "plan", campaign.to_str().expect("utf-8")]);
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains("  set simulation.duration = 1.5 (every run)"),
        "{stdout}"
    );
    assert!(!stdout.contains("axis simulation.duration"), "{stdout}");
    let (ok, stdout, stderr) = folder.sweep("dir", &[]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("dir");
    let table = table_without_wall_time(&dir);
    assert!(
        !table[0].iter().any(|h| h == "simulation.duration"),
        "{:?}",
        table[0]
    );
    assert_eq!(column(&table, "sim_time"), ["1.5"; 4]);
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("campaign.json")).expect("manifest"),
    )
    .expect("json");
    assert_eq!(manifest["set"]["simulation.duration"], "1.5", "{manifest}");
    assert_eq!(manifest["axes"].as_array().map(Vec::len), Some(1));
}

#[test]
fn bad_set_keys_and_values_are_rejected_by_name() {
    let cases = [
        (
            "\"obstacles.9.radius\" = 1.0",
            "`set.obstacles.9.radius` = 1.0: unknown scenario key path",
            "index 9 is out of range",
        ),
        (
            "controller.p = \"abc\"",
            "`set.controller.p` = \"abc\"",
            "controller.p",
        ),
        (
            "controller.nonsense = 1.0",
            "`set.controller.nonsense` = 1.0",
            "nonsense",
        ),
        (
            "controller.p = 0.1",
            "`set.controller.p` = 0.1: axis[0] varies `controller.p`",
            "either fixed in `[set]` or an axis",
        ),
        (
            "simulation.seed = 4",
            "`set.simulation.seed` = 4",
            "derived from the campaign `seed`",
        ),
    ];
    for (set, named, why) in cases {
        let folder = CampaignFolder::new(&campaign_with_set(set), None);
        let campaign = folder.campaign();
        let (ok, stdout, stderr) = swarmsim(&["sweep", "plan", campaign.to_str().expect("utf-8")]);
        assert!(!ok, "{set}: {stdout}");
        assert!(
            stderr.contains(&format!("{}:", campaign.display())) && stderr.contains(named),
            "{set}: {stderr}"
        );
        assert!(stderr.contains(why), "{set}: {stderr}");
    }
}

#[test]
fn run_set_overrides_keys_by_dotted_path() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("run");
    let scenario = scenario_path("theory/trap_channel_theorem_p.toml");
    let (ok, stdout, stderr) = swarmsim(&[
        "run",
        scenario.to_str().expect("utf-8"),
        "--set",
        "simulation.duration=0.5",
        "--set",
        "controller.p=0.02",
        "--set",
        "robots[0].position=[-1.5, 0.001]",
        "--out",
        out.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert!(ok, "{stdout}{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
            .expect("json");
    assert_eq!(summary["sim_time"].as_f64(), Some(0.5), "{summary}");
    let kept: toml::Table = std::fs::read_to_string(out.join("scenario.toml"))
        .expect("scenario.toml")
        .parse()
        .expect("TOML");
    assert_eq!(kept["controller"]["p"].as_float(), Some(0.02));
    assert_eq!(kept["robots"][0]["position"][1].as_float(), Some(0.001));
}

#[test]
fn run_set_rejects_bad_keys_and_values_by_name_and_leaves_nothing() {
    let dir = tempfile::tempdir().expect("dir");
    let out = dir.path().join("run");
    let scenario = scenario_path("theory/trap_channel_theorem_p.toml");
    let cases = [
        ("controller.p", "--set controller.p: expected KEY=VALUE"),
        ("obstacles.99.radius=1.0", "`obstacles.99.radius`"),
        ("obstacles.99.radius=1.0", "index 99 is out of range"),
        ("controller.p=abc", "controller.p"),
        ("controller.nonsense=1.0", "nonsense"),
        ("simulation.duration=-1.0", "simulation.duration"),
    ];
    for (set, expected) in cases {
        let (ok, stdout, stderr) = swarmsim(&[
            "run",
            scenario.to_str().expect("utf-8"),
            "--set",
            set,
            "--out",
            out.to_str().expect("utf-8"),
            "--quiet",
        ]);
        assert!(!ok, "{set}: {stdout}");
        assert!(stderr.contains(expected), "{set}: {stderr}");
        assert!(
            !out.exists(),
            "{set}: a failed --set leaves no run directory"
        );
    }
}

#[test]
fn run_set_errors_point_into_the_file_as_written() {
    let dir = tempfile::tempdir().expect("dir");
    let scenario = dir.path().join("s.toml");
    // The bad value is on line 7 of the file; `--set robot.mass` adds a line above it.
    std::fs::write(
        &scenario,
        "name = \"s\"\n[simulation]\ndt = 0.01\nduration = 0.1\n[robot]\nradius = 0.1\n[controller]\nk = 1.0\nk_r = 0.05\np = -0.32\nv_des = [0.1, 0.0]\n[[robots]]\nposition = [0.0, 0.0]\n",
    )
    .expect("write");
    let run = |set: &str| {
        let (ok, _, stderr) = swarmsim(&[
            "run",
            scenario.to_str().expect("utf-8"),
            "--set",
            set,
            "--out",
            dir.path().join("run").to_str().expect("utf-8"),
            "--quiet",
        ]);
        assert!(!ok, "{set}: {stderr}");
        stderr
    };
    let stderr = run("robot.mass=2.0");
    assert!(
        stderr.contains("s.toml:10:5: `controller.p` = -0.32"),
        "{stderr}"
    );
    // A value `--set` gave is not the one on the key's line: the message says where it
    // is from, with the value as typed (not written out in 300 decimals).
    let stderr = run("robot.radius=-1e-300");
    assert!(
        stderr.contains("s.toml:6:10: `robot.radius` = -1e-300")
            && stderr.contains("(the value is the override robot.radius=-1e-300)"),
        "{stderr}"
    );
}
