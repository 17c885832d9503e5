//! The Slurm path on a real one-node cluster (scripts/slurm_local.sh): plan with
//! `--slurm` and `--binary` (a copy outside the build tree), submit as a job array of 3 tasks, wait, merge, and compare with a local
//! sweep. Skipped, with a visible line, where Slurm is not installed or not root. Also,
//! without a cluster, what a plan writes for the nodes with and without `--binary`.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::campaign_fixture::{CampaignFolder, table_without_wall_time, trap_channel_campaign};
use crate::common::{repo_root, swarmsim};

fn skip(why: &str) {
    println!("SKIPPED campaign_slurm: {why}");
    eprintln!("SKIPPED campaign_slurm: {why}");
}

/// Stops the cluster when the test ends, passing or not.
struct Cluster {
    dir: std::path::PathBuf,
    conf: String,
}

impl Cluster {
    fn start(dir: &std::path::Path) -> Result<Self, String> {
        let out = Command::new(repo_root().join("scripts/slurm_local.sh"))
            .arg("start")
            .env("SWARMSIM_SLURM_DIR", dir)
            .output()
            .map_err(|e| e.to_string())?;
        let stdout = String::from_utf8_lossy(&out.stdout);
        let conf = stdout
            .lines()
            .find_map(|l| l.strip_prefix("export SLURM_CONF="))
            .filter(|_| out.status.success())
            .ok_or_else(|| format!("{stdout}{}", String::from_utf8_lossy(&out.stderr)))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            conf: conf.to_string(),
        })
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new(repo_root().join("scripts/slurm_local.sh"))
            .arg("stop")
            .env("SWARMSIM_SLURM_DIR", &self.dir)
            .status();
    }
}

#[test]
fn a_slurm_job_array_merges_to_the_local_table() {
    if Command::new("sbatch").arg("--version").output().is_err() {
        return skip("sbatch not found (install slurm-wlm and munge; .ci/run does)");
    }
    let uid = Command::new("id")
        .arg("-u")
        .output()
        .map(|o| o.stdout)
        .unwrap_or_default();
    if String::from_utf8_lossy(&uid).trim() != "0" {
        return skip("the local cluster needs root");
    }
    let campaign = trap_channel_campaign(
        21,
        2,
        r#"
[[axis]]
key = "controller.p"
values = [0.015, 0.05, 0.15]
[set]
simulation.duration = 3.0
[slurm]
time = "00:05:00"
mem = "200M"
extra = ["--comment=swarmsim-campaign-test"]
"#,
    );
    let folder = CampaignFolder::new(&campaign, None);
    let cluster_dir = folder.out("cluster");
    let cluster = Cluster::start(&cluster_dir).unwrap_or_else(|e| panic!("cluster: {e}"));
    let out = folder.out("slurm");
    let script = folder.out("array.sh");
    // The binary the nodes call, somewhere other than the build tree that plans.
    let binary = folder.out("node-bin").join("swarmsim");
    std::fs::create_dir_all(binary.parent().expect("parent")).expect("bin dir");
    std::fs::copy(env!("CARGO_BIN_EXE_swarmsim"), &binary).expect("copy the binary");
    let (ok, stdout, stderr) = swarmsim(&[
        "sweep",
        "plan",
        folder.campaign().to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
        "--tasks",
        "3",
        "--slurm",
        script.to_str().expect("utf-8"),
        "--binary",
        binary.to_str().expect("utf-8"),
    ]);
    assert!(ok, "{stdout}{stderr}");
    assert!(
        stdout.contains("3 design points x 2 replicates = 6 runs"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&script).expect("script");
    assert!(text.contains("#SBATCH --array=0-2"), "{text}");
    for line in [
        "#SBATCH --time=00:05:00\n",
        "#SBATCH --mem=200M\n",
        "#SBATCH --comment=swarmsim-campaign-test\n",
    ] {
        assert!(text.contains(line), "{line}: {text}");
    }
    assert!(
        text.contains(&format!("{} sweep ", binary.display())),
        "{text}"
    );
    assert!(!text.contains(env!("CARGO_BIN_EXE_swarmsim")), "{text}");
    let mut sbatch = Command::new("sbatch")
        .arg("--wait")
        .arg(&script)
        .env("SLURM_CONF", &cluster.conf)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sbatch");
    let started = Instant::now();
    let status = loop {
        if let Some(status) = sbatch.try_wait().expect("wait") {
            break status;
        }
        if started.elapsed() > Duration::from_secs(180) {
            let _ = sbatch.kill();
            let _ = Command::new("scancel")
                .arg("--user=root")
                .env("SLURM_CONF", &cluster.conf)
                .status();
            panic!(
                "the array job did not finish in 180 s; see {}",
                cluster_dir.display()
            );
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let output = sbatch.wait_with_output().expect("sbatch output");
    assert!(
        status.success(),
        "sbatch: {}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    let logs: Vec<String> = std::fs::read_dir(out.join("slurm"))
        .expect("task logs")
        .flatten()
        .map(|e| std::fs::read_to_string(e.path()).unwrap_or_default())
        .collect();
    assert_eq!(logs.len(), 3, "one log per array task: {logs:?}");
    for shard in 0..3 {
        assert!(
            logs.iter()
                .any(|l| l.contains(&format!("(shard {shard}/3): 2 runs"))),
            "{logs:?}"
        );
    }
    let (ok, stdout, stderr) = swarmsim(&["sweep", "status", out.to_str().expect("utf-8")]);
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains(": 6 runs: 6 done, 0 failed, 0 running, 0 missing"),
        "{stdout}"
    );
    for shard in 0..3 {
        assert!(
            stdout.contains(&format!("  shard {shard}/3: 2 runs: 2 done")),
            "{stdout}"
        );
    }
    let (ok, stdout, stderr) = swarmsim(&["sweep", "merge", out.to_str().expect("utf-8")]);
    assert!(ok, "{stdout}{stderr}");
    let (ok, stdout, stderr) = folder.sweep("local", &["--jobs", "2"]);
    assert!(ok, "{stdout}{stderr}");
    let slurm = table_without_wall_time(&out);
    assert_eq!(slurm.len(), 7);
    assert_eq!(slurm, table_without_wall_time(&folder.out("local")));
    drop(cluster);
}

/// No cluster needed: what `sweep plan` writes for the nodes, with and without
/// `--binary`, and what the script does on a node that lacks the binary.
#[test]
fn plans_name_the_binary_they_call_and_a_missing_one_stops_the_script() {
    let campaign = trap_channel_campaign(
        4,
        1,
        r#"
[[axis]]
key = "controller.p"
values = [0.015, 0.15]
[slurm]
partition = "short"
cpus_per_task = 2
mem = "300M"
time = "00:10:00"
"#,
    );
    let folder = CampaignFolder::new(&campaign, None);
    let plan = |name: &str, binary: Option<&str>| {
        let script = folder.out(&format!("{name}.sh"));
        let commands = folder.out(&format!("{name}.txt"));
        let out = folder.out(name);
        let campaign = folder.campaign();
        let mut args = vec![
            "sweep",
            "plan",
            campaign.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
            "--tasks",
            "2",
        ];
        let (script_arg, commands_arg) = (
            script.to_str().expect("utf-8").to_string(),
            commands.to_str().expect("utf-8").to_string(),
        );
        args.extend_from_slice(&["--slurm", &script_arg, "--commands", &commands_arg]);
        if let Some(binary) = binary {
            args.extend_from_slice(&["--binary", binary]);
        }
        let (ok, stdout, stderr) = swarmsim(&args);
        assert!(ok, "{stdout}{stderr}");
        let script_text = std::fs::read_to_string(&script).expect("script");
        let commands_text = std::fs::read_to_string(&commands).expect("commands");
        (script, script_text, commands_text, stderr)
    };

    // Without --binary: the running binary, and a note that says so.
    let running = env!("CARGO_BIN_EXE_swarmsim");
    let (_, script, commands, stderr) = plan("default", None);
    assert!(
        stderr.contains(&format!(
            "note: the commands call {running} (this binary); give --binary PATH"
        )),
        "{stderr}"
    );
    assert!(script.contains(&format!("\n{running} sweep ")), "{script}");
    assert_eq!(commands.lines().count(), 2, "{commands}");
    assert!(
        commands
            .lines()
            .all(|l| l.starts_with(&format!("{running} sweep "))),
        "{commands}"
    );

    // A bare name: looked up on each node's PATH, no note.
    let (_, script, commands, stderr) = plan("bare", Some("swarmsim"));
    assert!(!stderr.contains("note:"), "{stderr}");
    assert!(script.contains("\nswarmsim sweep "), "{script}");
    assert!(!script.contains(running), "{script}");
    assert!(
        commands.lines().all(|l| l.starts_with("swarmsim sweep ")),
        "{commands}"
    );
    for line in [
        "#SBATCH --array=0-1\n",
        "#SBATCH --partition=short\n",
        "#SBATCH --cpus-per-task=2\n",
        "#SBATCH --mem=300M\n",
        "#SBATCH --time=00:10:00\n",
    ] {
        assert!(script.contains(line), "{line}: {script}");
    }

    // A node without the binary: the script stops before running anything, saying
    // which node and which path.
    let (path, _, _, _) = plan("missing", Some("/nonexistent/bin/swarmsim"));
    let ran = Command::new("bash")
        .arg(&path)
        .output()
        .expect("bash runs the script");
    let stderr = String::from_utf8_lossy(&ran.stderr);
    assert_eq!(ran.status.code(), Some(127), "{stderr}");
    assert!(
        stderr.contains("swarmsim not found on ")
            && stderr.contains(": /nonexistent/bin/swarmsim (plan with --binary PATH"),
        "{stderr}"
    );
    assert!(!folder.out("missing").join("runs").exists());
}
