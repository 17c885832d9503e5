//! Watching a campaign: `sweep status DIR` counts done, failed, running and missing runs
//! per shard, and a sweep without a terminal prints one line per finished run.

use crate::campaign_fixture::{CampaignFolder, trap_channel_campaign};
use crate::common::swarmsim;

fn campaign() -> String {
    trap_channel_campaign(
        8,
        3,
        r#"
[set]
simulation.duration = 1.0
[[axis]]
key = "controller.p"
values = [0.015, 0.15]
"#,
    )
}

#[test]
fn status_counts_runs_per_shard_and_sweeps_print_a_line_per_run() {
    let folder = CampaignFolder::new(&campaign(), None);
    let campaign = folder.campaign();
    let dir = folder.out("dir");
    let (ok, stdout, stderr) = swarmsim(&[
        "sweep",
        campaign.to_str().expect("utf-8"),
        "--out",
        dir.to_str().expect("utf-8"),
        "--shard",
        "0/2",
        "--jobs",
        "1",
    ]);
    assert!(ok, "{stdout}{stderr}");
    // Shard 0 of 2 holds runs 0, 2 and 4; stderr is no terminal here, so lines.
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(lines.len(), 3, "{stderr}");
    assert!(lines[2].starts_with("[3/3] r0000"), "{stderr}");
    assert!(
        lines
            .iter()
            .all(|l| l.contains(" completed (") && l.contains(" runs/s, eta ")),
        "{stderr}"
    );
    // A staging directory stands for a run in progress.
    std::fs::create_dir_all(dir.join("runs").join(".r00001.partial-4242")).expect("staging");
    let (ok, stdout, stderr) = swarmsim(&["sweep", "status", dir.to_str().expect("utf-8")]);
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains(": 6 runs: 3 done, 0 failed, 1 running, 2 missing"),
        "{stdout}"
    );
    assert!(
        stdout.contains("  shard 0/2: 3 runs: 3 done, 0 failed, 0 running, 0 missing"),
        "{stdout}"
    );
    assert!(
        stdout.contains("  shard 1/2: 3 runs: 0 done, 0 failed, 1 running, 2 missing"),
        "{stdout}"
    );
    let (ok, stdout, _) = swarmsim(&[
        "sweep",
        "status",
        dir.to_str().expect("utf-8"),
        "--shards",
        "3",
    ]);
    assert!(ok);
    assert!(stdout.contains("  shard 2/3: 2 runs:"), "{stdout}");
    // --quiet prints no line per run.
    let (ok, _, stderr) = folder.sweep("quiet", &["--jobs", "1"]);
    assert!(ok, "{stderr}");
    assert!(!stderr.lines().any(|l| l.starts_with('[')), "{stderr}");
    let (ok, _, stderr) = swarmsim(&[
        "sweep",
        "status",
        folder.out("nothing").to_str().expect("utf-8"),
    ]);
    assert!(!ok);
    assert!(stderr.contains("campaign.json"), "{stderr}");
}

/// On a terminal (a pseudo-terminal from util-linux `script`) a sweep draws a bar with
/// runs done, failures, rate and ETA instead of one line per run.
#[test]
fn a_sweep_on_a_terminal_draws_a_progress_bar() {
    if std::process::Command::new("script")
        .arg("--version")
        .output()
        .is_err()
    {
        println!("SKIPPED a_sweep_on_a_terminal_draws_a_progress_bar: util-linux script not found");
        return;
    }
    let folder = CampaignFolder::new(&campaign(), None);
    let command = format!(
        "'{}' sweep '{}' --out '{}' --jobs 1",
        env!("CARGO_BIN_EXE_swarmsim"),
        folder.campaign().display(),
        folder.out("dir").display()
    );
    let out = std::process::Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .output()
        .expect("script runs");
    let terminal = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{terminal}");
    // The bar redraws at most 20 times a second, so its last state may not be drawn.
    assert!(terminal.contains("/6 runs  0 failed"), "{terminal}");
    assert!(terminal.contains(" eta "), "{terminal}");
    assert!(terminal.contains("/s "), "{terminal}");
    assert!(
        !terminal.contains("[1/6] r0000"),
        "no per-run lines on a terminal: {terminal}"
    );
    assert!(terminal.contains("6 completed, 0 failed"), "{terminal}");
}
