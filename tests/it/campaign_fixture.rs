//! Helpers of the campaign tests: campaign directories in temporary folders, merged
//! tables compared without their wall-clock columns.

use std::path::{Path, PathBuf};

use crate::common::{scenario_path, swarmsim};

/// A base scenario with a random spawn group whose placement fails for some seeds
/// (4 robots 0.25 m apart in a 0.4 m square), so some replicates fail at run time.
pub const SPAWN_SCENARIO: &str = r#"
name = "campaign-spawn"
[simulation]
dt = 0.01
duration = 1.0
seed = 1
[robot]
radius = 0.1
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.015
v_des = [0.1, 0.0]
[[spawn]]
kind = "random"
count = 2
min = [0.0, 0.0]
max = [0.4, 0.4]
min_spacing = 0.25
[[obstacles]]
shape = "circle"
center = [3.0, 0.25]
radius = 0.3
"#;

/// A temporary folder holding `campaign.toml` (with `campaign` as its text) and, when
/// given, `base.toml`.
pub struct CampaignFolder {
    /// The folder (removed on drop).
    pub dir: tempfile::TempDir,
}

impl CampaignFolder {
    /// Writes the files.
    pub fn new(campaign: &str, base: Option<&str>) -> Self {
        let dir = tempfile::tempdir().expect("temporary folder");
        std::fs::write(dir.path().join("campaign.toml"), campaign).expect("write campaign");
        if let Some(base) = base {
            std::fs::write(dir.path().join("base.toml"), base).expect("write base");
        }
        Self { dir }
    }

    /// The campaign file.
    pub fn campaign(&self) -> PathBuf {
        self.dir.path().join("campaign.toml")
    }

    /// A campaign directory inside the folder.
    pub fn out(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// Runs `swarmsim sweep campaign.toml --out <name>` with `extra` arguments.
    pub fn sweep(&self, name: &str, extra: &[&str]) -> (bool, String, String) {
        let campaign = self.campaign();
        let out = self.out(name);
        let mut args = vec![
            "sweep",
            campaign.to_str().expect("utf-8 path"),
            "--out",
            out.to_str().expect("utf-8 path"),
            "--quiet",
        ];
        args.extend_from_slice(extra);
        swarmsim(&args)
    }
}

/// The absolute path of a shipped scenario, as a campaign's `scenario`.
fn shipped(relative: &str) -> String {
    scenario_path(relative).display().to_string()
}

/// A campaign over the shipped trap channel (`theory/trap_channel_theorem_p.toml`):
/// `seed` and `replicates`, then `rest` (its `[set]`, `[[axis]]` and other tables).
pub fn trap_channel_campaign(seed: u64, replicates: u32, rest: &str) -> String {
    format!(
        "scenario = \"{}\"\nseed = {seed}\nreplicates = {replicates}\n{rest}",
        shipped("theory/trap_channel_theorem_p.toml")
    )
}

/// Columns that hold wall-clock measurements, which no two runs share.
pub const WALL_COLUMNS: [&str; 2] = ["wall_time_s", "robot_steps_per_s"];

/// `dir/results.csv` as rows of cells, wall-clock columns removed.
pub fn table_without_wall_time(dir: &Path) -> Vec<Vec<String>> {
    let mut reader = csv::Reader::from_path(dir.join("results.csv")).expect("results.csv");
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    let keep: Vec<usize> = (0..header.len())
        .filter(|&i| !WALL_COLUMNS.contains(&header[i].as_str()))
        .collect();
    let mut rows = vec![keep.iter().map(|&i| header[i].clone()).collect::<Vec<_>>()];
    for record in reader.records() {
        let record = record.expect("row");
        rows.push(keep.iter().map(|&i| record[i].to_string()).collect());
    }
    rows
}

/// The column `name` of a table from [`table_without_wall_time`].
pub fn column<'a>(table: &'a [Vec<String>], name: &str) -> Vec<&'a str> {
    let i = table[0]
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {:?}", table[0]));
    table[1..].iter().map(|row| row[i].as_str()).collect()
}
