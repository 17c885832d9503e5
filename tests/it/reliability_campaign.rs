//! Campaigns: designs are counted before anything is allocated (a documented limit and
//! a clear error), campaign and scenario paths that are devices are refused, `merge`
//! flags runs made from another spec than the design's, and a run whose summary.json
//! does not parse is unfinished: missing from a merge and redone by the next sweep.

use crate::campaign_fixture::{CampaignFolder, SPAWN_SCENARIO, column, table_without_wall_time};
use crate::common::swarmsim;

/// Sweeps `campaign` and returns stderr; the sweep must fail and write nothing.
fn refused(campaign: &str) -> String {
    let folder = CampaignFolder::new(campaign, Some(SPAWN_SCENARIO));
    let (ok, stdout, stderr) = folder.sweep("out", &[]);
    assert!(!ok, "accepted: {campaign}\n{stdout}");
    assert!(
        !folder.out("out").exists(),
        "a refused campaign wrote output"
    );
    stderr
}

#[test]
fn huge_designs_are_refused_before_allocation() {
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nstart = 0.01\nstop = 0.1\nnum = 1000000000\n",
    );
    assert!(e.contains("`axis[0].num` = 1000000000"), "{e}");
    assert!(e.contains("a campaign has at most 1000000 runs"), "{e}");
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nstart = 0.01\nstop = 0.1\nnum = 100000\n[[axis]]\nkey = \"controller.k\"\nstart = 1.0\nstop = 2.0\nnum = 100000\n",
    );
    assert!(
        e.contains("10000000000 design points x 1 replicates: a campaign has at most 1000000 runs"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\nreplicates = 1000000000000\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.01]\n",
    );
    // Placed at the value, like every value error.
    assert!(
        e.contains("campaign.toml:2:14: `replicates` = 1000000000000"),
        "{e}"
    );
    assert!(
        e.contains("1 design points x 1000000000000 replicates"),
        "{e}"
    );
    let e = refused(
        "scenario = \"base.toml\"\ndesign = \"lhs\"\n[[axis]]\nkey = \"controller.p\"\nmin = 0.01\nmax = 0.1\nsamples = 5000000\n",
    );
    assert!(e.contains("`axis[0].samples` = 5000000"), "{e}");
}

#[test]
fn device_files_are_refused_as_campaign_and_scenario() {
    let (ok, _, e) = swarmsim(&["sweep", "/dev/zero", "--out", "/nonexistent/x"]);
    assert!(!ok);
    assert!(
        e.contains("/dev/zero: the campaign file is a device, not a regular file"),
        "{e}"
    );
    let e =
        refused("scenario = \"/dev/zero\"\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.01]\n");
    assert!(
        e.contains("`scenario` = \"/dev/zero\"") && e.contains("not a regular file"),
        "{e}"
    );
    let (ok, _, e) = swarmsim(&["check", "/dev/zero"]);
    assert!(!ok);
    assert!(
        e.contains("the scenario file is a device, not a regular file"),
        "{e}"
    );
}

const TWO_RUNS: &str = "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.01, 0.02]\n[[axis]]\nkey = \"simulation.duration\"\nvalues = [0.1]\n";

#[test]
fn merge_flags_runs_made_by_an_edited_campaign() {
    let folder = CampaignFolder::new(TWO_RUNS, Some(SPAWN_SCENARIO));
    let (ok, stdout, stderr) = folder.sweep("c", &["--shard", "0/2"]);
    assert!(ok, "{stdout}{stderr}");
    // Shard 1 after editing the campaign: run 0 was made with p = 0.01, the design now
    // says 0.03.
    std::fs::write(
        folder.campaign(),
        TWO_RUNS.replace("0.01, 0.02", "0.03, 0.02"),
    )
    .unwrap();
    let (ok, stdout, stderr) = folder.sweep("c", &["--shard", "1/2"]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("c");
    let (ok, stdout, stderr) = swarmsim(&["sweep", "merge", dir.to_str().unwrap()]);
    assert!(!ok, "{stdout}{stderr}");
    assert!(
        stdout.contains("stale (made from another spec than the design's): r00000"),
        "{stdout}"
    );
    assert!(stderr.contains("1 made from another spec"), "{stderr}");
    let table = table_without_wall_time(&dir);
    assert_eq!(column(&table, "status"), ["stale", "completed"]);
    assert_eq!(column(&table, "controller.p"), ["0.03", "0.02"]);
    // A whole sweep redoes it, and the merge is whole.
    let (ok, stdout, stderr) = folder.sweep("c", &[]);
    assert!(ok, "{stdout}{stderr}");
    let (ok, stdout, stderr) = swarmsim(&["sweep", "merge", dir.to_str().unwrap()]);
    assert!(ok, "{stdout}{stderr}");
    let table = table_without_wall_time(&dir);
    assert_eq!(column(&table, "status"), ["completed", "completed"]);
}

#[test]
fn a_run_whose_summary_does_not_parse_is_unfinished() {
    let folder = CampaignFolder::new(TWO_RUNS, Some(SPAWN_SCENARIO));
    let (ok, stdout, stderr) = folder.sweep("c", &[]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("c");
    let summary = dir.join("runs/r00001/summary.json");
    std::fs::write(&summary, "{\"steps\": 1").unwrap();
    let (ok, stdout, _) = swarmsim(&["sweep", "merge", dir.to_str().unwrap()]);
    assert!(!ok, "{stdout}");
    assert!(
        stdout.contains("missing: r00001 (its summary.json is missing or does not parse"),
        "{stdout}"
    );
    assert_eq!(
        column(&table_without_wall_time(&dir), "status"),
        ["completed", "missing"]
    );
    let (ok, stdout, stderr) = folder.sweep("c", &[]);
    assert!(ok, "{stdout}{stderr}");
    let (ok, stdout, stderr) = swarmsim(&["sweep", "merge", dir.to_str().unwrap()]);
    assert!(ok, "{stdout}{stderr}");
    let text = std::fs::read_to_string(&summary).unwrap();
    assert!(
        serde_json::from_str::<serde_json::Value>(&text).is_ok(),
        "redone: {text}"
    );
    assert_eq!(
        column(&table_without_wall_time(&dir), "status"),
        ["completed", "completed"]
    );
}

#[test]
fn an_integer_range_that_rounds_to_repeated_values_is_refused() {
    let e = refused(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"spawn.0.count\"\nstart = 1\nstop = 3\nnum = 5\n",
    );
    assert!(e.contains("`axis[0].num` = 5"), "{e}");
    assert!(e.contains("use at most 3 values"), "{e}");
}

#[test]
fn sweep_plot_check_warns_when_the_base_scenario_changed_since_the_sweep() {
    let base = std::fs::read_to_string(crate::common::scenario_path(
        "theory/trap_channel_theorem_p.toml",
    ))
    .unwrap();
    let folder = CampaignFolder::new(
        "scenario = \"base.toml\"\n[set]\nsimulation.duration = 20.0\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.015, 0.15]\n",
        Some(&base),
    );
    let (ok, stdout, stderr) = folder.sweep("c", &[]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("c");
    let plot = || {
        swarmsim(&[
            "sweep",
            "plot",
            dir.to_str().unwrap(),
            "--x",
            "controller.p",
            "--metric",
            "min_gap",
            "--check",
            "delta_e",
            "--format",
            "svg",
        ])
    };
    let (ok, _, stderr) = plot();
    assert!(ok, "{stderr}");
    assert!(!stderr.contains("warning"), "unchanged: {stderr}");
    // The channel widened after the sweep: delta_e of today's file is not the runs'.
    let edited = base.replacen("center = [0.0, 0.41]", "center = [0.0, 0.45]", 1);
    assert_ne!(edited, base);
    std::fs::write(folder.dir.path().join("base.toml"), edited).unwrap();
    let (ok, _, stderr) = plot();
    assert!(ok, "{stderr}");
    assert!(
        stderr.contains("warning: --check: 2 of 2 runs were made from another scenario than")
            && stderr.contains("base.toml give now (edited since the sweep)"),
        "{stderr}"
    );
}

#[test]
fn planning_a_large_design_reports_its_progress() {
    let folder = CampaignFolder::new(
        "scenario = \"base.toml\"\n[[axis]]\nkey = \"controller.p\"\nstart = 0.01\nstop = 0.02\nnum = 100\n[[axis]]\nkey = \"controller.k\"\nstart = 1.0\nstop = 2.0\nnum = 100\n",
        Some(SPAWN_SCENARIO),
    );
    let (ok, stdout, stderr) = swarmsim(&["sweep", "plan", folder.campaign().to_str().unwrap()]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("10000 design points"), "{stdout}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines[0], "checking 10000 design points", "{stderr}");
    for phase in ["resolved", "checked"] {
        for tenth in 1..10 {
            let line = format!(
                "{phase} {} of 10000 design points ({}%)",
                tenth * 1000,
                tenth * 10
            );
            assert!(lines.contains(&line.as_str()), "{line}: {stderr}");
        }
    }
    assert_eq!(lines.len(), 19, "{stderr}");
    // A small design says nothing.
    let small = CampaignFolder::new(TWO_RUNS, Some(SPAWN_SCENARIO));
    let (ok, _, stderr) = swarmsim(&["sweep", "plan", small.campaign().to_str().unwrap()]);
    assert!(ok && stderr.is_empty(), "{stderr}");
}
