//! `sweep plan --slurm` and `--commands`: the exact commands that run a campaign's
//! shards, as an sbatch array script or one command line per shard.

use std::path::Path;

use super::campaign_file::SlurmSection;

/// What every shard command runs.
#[derive(Debug, Clone)]
pub struct ShardCommand<'a> {
    /// The swarmsim binary every node runs: a path all nodes have, or a name looked up
    /// on each node's `PATH`.
    pub executable: &'a Path,
    /// The campaign file (absolute).
    pub campaign: &'a Path,
    /// The campaign directory (absolute).
    pub out: &'a Path,
}

impl ShardCommand<'_> {
    /// The command line; `shard` of `None` leaves the shard to Slurm's variables.
    fn line(&self, shard: Option<(u64, u64)>, jobs: &str) -> String {
        let mut line = format!(
            "{} sweep {} --out {} --jobs {jobs}",
            quote(&self.executable.display().to_string()),
            quote(&self.campaign.display().to_string()),
            quote(&self.out.display().to_string()),
        );
        if let Some((i, n)) = shard {
            line += &format!(" --shard {i}/{n}");
        }
        line
    }
}

/// An sbatch script running `tasks` array tasks, each one shard (taken from
/// `SLURM_ARRAY_TASK_ID`), with as many runs at once as it has CPUs.
pub fn slurm_script(
    command: &ShardCommand<'_>,
    slurm: &SlurmSection,
    tasks: u64,
    name: &str,
) -> String {
    let mut script = String::from("#!/bin/bash\n");
    script += &format!("#SBATCH --job-name={name}\n");
    script += &format!("#SBATCH --array=0-{}\n", tasks.saturating_sub(1));
    script += "#SBATCH --ntasks=1\n";
    script += &format!("#SBATCH --cpus-per-task={}\n", slurm.cpus_per_task);
    script += &format!("#SBATCH --mem={}\n", slurm.mem);
    script += &format!("#SBATCH --time={}\n", slurm.time);
    if let Some(partition) = &slurm.partition {
        script += &format!("#SBATCH --partition={partition}\n");
    }
    for line in &slurm.extra {
        script += &format!("#SBATCH {}\n", line.trim());
    }
    script += &format!(
        "#SBATCH --output={}\n",
        command.out.join("slurm").join("%A_%a.out").display()
    );
    script += "set -euo pipefail\n";
    let binary = quote(&command.executable.display().to_string());
    script += &format!(
        "command -v {binary} >/dev/null || {{ echo \"swarmsim not found on $(hostname): {binary} (plan with --binary PATH, a path every node has)\" >&2; exit 127; }}\n"
    );
    script += "# Each task runs the runs whose index is SLURM_ARRAY_TASK_ID mod SLURM_ARRAY_TASK_COUNT.\n";
    script += &format!("{}\n", command.line(None, "\"${SLURM_CPUS_PER_TASK:-1}\""));
    script
}

/// One command per shard, a line each, for GNU parallel or any other runner.
pub fn commands_file(command: &ShardCommand<'_>, shards: u64) -> String {
    (0..shards)
        .map(|i| command.line(Some((i, shards)), "1") + "\n")
        .collect()
}

/// `text` as one shell word.
fn quote(text: &str) -> String {
    if !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "/._-+:=@".contains(c))
    {
        return text.to_string();
    }
    format!("'{}'", text.replace('\'', "'\\''"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_line_per_shard_with_quoted_paths() {
        let command = ShardCommand {
            executable: Path::new("/bin/swarmsim"),
            campaign: Path::new("/c/my campaign.toml"),
            out: Path::new("/out"),
        };
        let text = commands_file(&command, 2);
        assert_eq!(
            text,
            "/bin/swarmsim sweep '/c/my campaign.toml' --out /out --jobs 1 --shard 0/2\n\
             /bin/swarmsim sweep '/c/my campaign.toml' --out /out --jobs 1 --shard 1/2\n"
        );
        let script = slurm_script(&command, &SlurmSection::default(), 3, "x");
        assert!(script.contains("#SBATCH --array=0-2\n"), "{script}");
        assert!(
            script.contains("command -v /bin/swarmsim >/dev/null ||"),
            "{script}"
        );
    }

    #[test]
    fn partition_and_extra_lines_come_before_the_commands() {
        let command = ShardCommand {
            executable: Path::new("swarmsim"),
            campaign: Path::new("/c.toml"),
            out: Path::new("/out"),
        };
        let slurm = SlurmSection {
            partition: Some("short".into()),
            extra: vec!["--account=proj42".into(), " --qos=low ".into()],
            ..SlurmSection::default()
        };
        let script = slurm_script(&command, &slurm, 2, "x");
        let sbatch_end = script.find("set -euo").expect("body");
        for line in [
            "#SBATCH --partition=short\n",
            "#SBATCH --account=proj42\n",
            "#SBATCH --qos=low\n",
        ] {
            let at = script
                .find(line)
                .unwrap_or_else(|| panic!("{line}: {script}"));
            assert!(at < sbatch_end, "{script}");
        }
        assert!(
            script.contains("\nswarmsim sweep /c.toml --out /out"),
            "{script}"
        );
    }
}
