//! `swarmsim sweep` end to end: worker counts and shards give the same table, a killed
//! sweep resumes to the same table, and failed runs are recorded without stopping the
//! campaign.

use std::process::Command;
use std::time::{Duration, Instant};

use crate::campaign_fixture::{
    CampaignFolder, SPAWN_SCENARIO, column, table_without_wall_time, trap_channel_campaign,
};
use crate::common::swarmsim;

/// 2 x 2 points x 3 replicates of the paper's trap channel, short runs.
fn channel_campaign(duration: f64) -> String {
    trap_channel_campaign(
        5,
        3,
        &format!(
            r#"
[[axis]]
key = "controller.p"
values = [0.015, 0.15]
[[axis]]
key = "robots.0.position"
values = [[-1.5, 0.0], [-1.5, 0.004]]
[[axis]]
key = "simulation.duration"
values = [{duration:?}]
"#
        ),
    )
}

#[test]
fn workers_and_shards_give_the_table_of_one_worker() {
    let folder = CampaignFolder::new(&channel_campaign(4.0), None);
    let (ok, stdout, stderr) = folder.sweep("one", &["--jobs", "1"]);
    assert!(ok, "{stdout}{stderr}");
    let one = table_without_wall_time(&folder.out("one"));
    assert_eq!(one.len(), 1 + 12);
    let (ok, stdout, stderr) = folder.sweep("two", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    assert_eq!(table_without_wall_time(&folder.out("two")), one);
    for i in 0..3 {
        let shard = format!("{i}/3");
        let (ok, stdout, stderr) = folder.sweep("sharded", &["--jobs", "2", "--shard", &shard]);
        assert!(ok, "{stdout}{stderr}");
        assert!(stdout.contains("sweep (shard"), "{stdout}");
    }
    let sharded = folder.out("sharded");
    let (ok, stdout, stderr) = swarmsim(&["sweep", "merge", sharded.to_str().expect("utf-8")]);
    assert!(ok, "{stdout}{stderr}");
    assert_eq!(table_without_wall_time(&sharded), one);
    // Seeds are a function of the index: the 12 runs have 12 distinct seeds, equal in
    // every table above.
    let seeds = column(&one, "seed");
    let distinct: std::collections::BTreeSet<&str> = seeds.iter().copied().collect();
    assert_eq!(distinct.len(), 12);
    // The trapped p = 0.15 runs and the passing p = 0.015 runs are told apart.
    let trapped = column(&one, "trapped.count");
    let p = column(&one, "controller.p");
    assert!(
        p.iter()
            .zip(&trapped)
            .any(|(p, t)| *p == "0.015" && *t == "0"),
        "{one:?}"
    );
}

#[test]
fn a_partial_merge_reports_missing_runs_and_fails() {
    let folder = CampaignFolder::new(&channel_campaign(1.0), None);
    let (ok, stdout, stderr) = folder.sweep("part", &["--shard", "0/4"]);
    assert!(ok, "{stdout}{stderr}");
    let dir = folder.out("part");
    let (ok, stdout, _) = swarmsim(&["sweep", "merge", dir.to_str().expect("utf-8")]);
    assert!(!ok, "a merge with missing runs must fail");
    assert!(stdout.contains("missing: r00001"), "{stdout}");
    let table = table_without_wall_time(&dir);
    assert_eq!(column(&table, "status")[..2], ["completed", "missing"]);
    // A run directory copied under another name is a duplicate.
    copy_dir(&dir.join("runs/r00000"), &dir.join("runs/r00000-copy"));
    let (ok, stdout, _) = swarmsim(&["sweep", "merge", dir.to_str().expect("utf-8")]);
    assert!(!ok);
    assert!(stdout.contains("duplicate: r00000-copy"), "{stdout}");
}

fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).expect("create");
    for entry in std::fs::read_dir(from).expect("read") {
        let entry = entry.expect("entry");
        std::fs::copy(entry.path(), to.join(entry.file_name())).expect("copy");
    }
}

#[test]
fn a_killed_sweep_resumes_to_the_same_table() {
    // 12 runs of 30 s simulated time each, on one worker: long enough to kill mid-way.
    let folder = CampaignFolder::new(&channel_campaign(30.0), None);
    let out = folder.out("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(["sweep", folder.campaign().to_str().expect("utf-8"), "--out"])
        .arg(&out)
        .args(["--jobs", "1", "--quiet"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("start sweep");
    let runs = out.join("runs");
    let started = Instant::now();
    let complete = || {
        std::fs::read_dir(&runs).map_or(0, |d| {
            d.flatten()
                .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
                .count()
        })
    };
    while complete() < 3 && started.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("kill the sweep");
    child.wait().expect("reap");
    let done_before = complete();
    assert!(
        (3..12).contains(&done_before),
        "killed after {done_before} runs"
    );
    assert!(
        !out.join("results.csv").exists(),
        "a killed sweep has not merged"
    );
    let (ok, stdout, stderr) = folder.sweep("killed", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    let skipped: usize = stdout
        .split(" already complete")
        .next()
        .and_then(|s| s.rsplit(' ').next())
        .and_then(|n| n.parse().ok())
        .expect("count of complete runs");
    assert!(skipped >= 3 && skipped <= done_before, "{stdout}");
    let leftovers: Vec<_> = std::fs::read_dir(&runs)
        .expect("runs")
        .flatten()
        .filter(|e| e.path().is_dir() && e.file_name().to_string_lossy().starts_with('.'))
        .collect();
    assert!(
        leftovers.is_empty(),
        "staging directories left: {leftovers:?}"
    );
    let (ok, stdout, stderr) = folder.sweep("fresh", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    assert_eq!(
        table_without_wall_time(&out),
        table_without_wall_time(&folder.out("fresh"))
    );
}

#[test]
fn a_changed_spec_reruns_and_force_reruns_everything() {
    let folder = CampaignFolder::new(&channel_campaign(1.0), None);
    let (ok, stdout, _) = folder.sweep("dir", &[]);
    assert!(
        ok && stdout.contains("0 already complete, 12 completed"),
        "{stdout}"
    );
    let (ok, stdout, _) = folder.sweep("dir", &[]);
    assert!(
        ok && stdout.contains("12 already complete, 0 completed"),
        "{stdout}"
    );
    let (ok, stdout, _) = folder.sweep("dir", &["--force"]);
    assert!(
        ok && stdout.contains("0 already complete, 12 completed"),
        "{stdout}"
    );
    // A new duration changes every run's resolved scenario, so nothing is skipped.
    std::fs::write(folder.campaign(), channel_campaign(1.5)).expect("rewrite");
    let (ok, stdout, _) = folder.sweep("dir", &[]);
    assert!(
        ok && stdout.contains("0 already complete, 12 completed"),
        "{stdout}"
    );
}

#[test]
fn failed_runs_are_recorded_and_do_not_stop_the_campaign() {
    // Four robots 0.25 m apart rarely fit a 0.4 m square: placement fails for some seeds.
    let campaign = r#"
scenario = "base.toml"
seed = 3
replicates = 10
[[axis]]
key = "spawn.0.count"
values = [4]
"#;
    let folder = CampaignFolder::new(campaign, Some(SPAWN_SCENARIO));
    let (ok, stdout, stderr) = folder.sweep("fail", &["--jobs", "2"]);
    assert!(!ok, "a sweep with failed runs exits non-zero");
    assert!(stderr.contains("runs failed"), "{stderr}");
    let table = table_without_wall_time(&folder.out("fail"));
    let status = column(&table, "status");
    let failed = status.iter().filter(|s| **s == "failed").count();
    let completed = status.iter().filter(|s| **s == "completed").count();
    assert!(
        failed >= 1 && completed >= 1 && failed + completed == 10,
        "{status:?}\n{stdout}"
    );
    let errors = column(&table, "error");
    for (s, e) in status.iter().zip(&errors) {
        assert_eq!(
            *s == "failed",
            e.contains("4 robots 0.25 m apart"),
            "{s}: {e}"
        );
    }
    let first_failed = status
        .iter()
        .position(|s| *s == "failed")
        .expect("a failure");
    let run_json = std::fs::read_to_string(
        folder
            .out("fail")
            .join(format!("runs/r{first_failed:05}/run.json")),
    )
    .expect("run.json of the failed run");
    assert!(
        run_json.contains("\"status\": \"failed\"") && run_json.contains("4 robots 0.25 m apart"),
        "{run_json}"
    );
    // `sweep status` counts the failed runs apart from the done ones.
    let dir = folder.out("fail");
    let (ok, status_out, stderr) = swarmsim(&["sweep", "status", dir.to_str().expect("utf-8")]);
    assert!(ok, "{stderr}");
    assert!(
        status_out.contains(&format!(
            ": 10 runs: {completed} done, {failed} failed, 0 running, 0 missing"
        )),
        "{status_out}"
    );
    // A rerun retries only the failed runs (the same seeds fail again).
    let (ok, stdout, _) = folder.sweep("fail", &[]);
    assert!(!ok);
    assert!(
        stdout.contains(&format!(
            "{completed} already complete, 0 completed, {failed} failed"
        )),
        "{stdout}"
    );
}
