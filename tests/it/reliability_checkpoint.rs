//! What a run reads back is what it wrote: a damaged `checkpoint.bin` is refused naming
//! it, and `--resume` accepts what does not change the resolved scenario (`--seed` and
//! `--duration` equal to the checkpoint's, a file differing only in comments or layout).
//! And the seeded random kill / resume property: 20 trials, byte-identical results.

use std::fs;
use std::path::Path;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::checkpoint::{
    KILL_AFTER, Small, assert_error, assert_same_results, staging_dirs, stderr, swarmsim_in,
};

/// The checkpoint of the run killed into `s/<out>`.
fn killed_checkpoint(s: &Small, out: &str) -> std::path::PathBuf {
    s.killed(out);
    staging_dirs(&s.path().join(out))
        .remove(0)
        .join("checkpoint.bin")
}

#[test]
fn a_checkpoint_changed_anywhere_is_refused_naming_checkpoint_bin() {
    let s = Small::new();
    let checkpoint = killed_checkpoint(&s, "flip");
    let good = fs::read(&checkpoint).unwrap();
    // Fifteen positions spread over the whole file, header to last byte, plus the
    // positions the issue found resumed silently (byte 6000 where the file has it).
    let mut positions: Vec<usize> = (0..15).map(|i| i * (good.len() - 1) / 14).collect();
    positions.extend([6000, 12, 19].into_iter().filter(|&p| p < good.len()));
    for position in positions {
        let mut flipped = good.clone();
        flipped[position] ^= 0x10;
        fs::write(&checkpoint, &flipped).unwrap();
        let out = s.run(&["run", "--resume", "flip", "--quiet"]);
        assert_error(&out, &["checkpoint.bin is not a swarmsim checkpoint"]);
        let text = stderr(&out);
        assert!(!text.contains("s.toml"), "byte {position}: {text}");
        if position >= 20 {
            assert!(
                text.contains("do not match their checksum"),
                "byte {position}: {text}"
            );
        }
        assert!(!s.path().join("flip").exists(), "byte {position} resumed");
    }
    // The file as written still resumes.
    fs::write(&checkpoint, &good).unwrap();
    let out = s.run(&["run", "--resume", "flip", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
}

#[test]
fn resume_accepts_a_seed_and_duration_equal_to_the_checkpoints() {
    let s = Small::new();
    let through = s.run(&["run", "s.toml", "--out", "through", "--quiet"]);
    assert!(through.status.success(), "{}", stderr(&through));
    s.killed("k");
    // Small has `seed = 3` and `duration = 1.0`: the same run.
    let out = s.run(&[
        "run",
        "--resume",
        "k",
        "--seed",
        "3",
        "--duration",
        "1",
        "--quiet",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_same_results(&s.path().join("through"), &s.path().join("k"), "equal");
}

#[test]
fn resume_accepts_a_scenario_differing_only_in_comments_and_layout() {
    let s = Small::new();
    let through = s.run(&["run", "s.toml", "--out", "through", "--quiet"]);
    assert!(through.status.success(), "{}", stderr(&through));
    s.killed("k");
    let relaid = format!(
        "# the same run, written differently\n{}",
        Small::TEXT
            .replace("k_r = 0.05", "k_r   =   0.050   # repulsion gain")
            .replace("dt = 0.01", "dt = 1e-2")
    );
    fs::write(s.path().join("s.toml"), relaid).unwrap();
    let out = s.run(&["run", "s.toml", "--out", "k", "--resume", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert_same_results(&s.path().join("through"), &s.path().join("k"), "relaid");
    // The run keeps the text it was started from.
    assert_eq!(
        fs::read_to_string(s.path().join("k/scenario.toml")).unwrap(),
        Small::TEXT
    );
}

/// An `[expect]` table is part of the scenario, but the lines it stands on are not: a
/// comment added above it still resumes.
#[test]
fn resume_accepts_an_expect_table_moved_by_a_comment() {
    let s = Small::new();
    let text = format!(
        "{}\n[expect]\n\"collisions.robot_obstacle\" = 0\n",
        Small::TEXT
    );
    fs::write(s.path().join("s.toml"), &text).unwrap();
    s.killed("k");
    fs::write(
        s.path().join("s.toml"),
        format!("# moved down a line\n{text}"),
    )
    .unwrap();
    let out = s.run(&["run", "s.toml", "--out", "k", "--resume", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    // A changed condition is another scenario.
    s.killed("changed");
    fs::write(s.path().join("s.toml"), text.replace("= 0\n", "= 1\n")).unwrap();
    let out = s.run(&["run", "s.toml", "--out", "changed", "--resume", "--quiet"]);
    assert_error(&out, &["the scenario differs"]);
}

/// Runs `text` through into `dir/out` on `threads` threads.
fn run_through(dir: &Path, text: &str, out: &str, threads: &str) {
    fs::write(dir.join(format!("{out}.toml")), text).unwrap();
    let file = format!("{out}.toml");
    let run = swarmsim_in(
        dir,
        &[
            "run",
            file.as_str(),
            "--out",
            out,
            "--threads",
            threads,
            "--quiet",
        ],
        &[],
    );
    assert!(run.status.success(), "{out}: {}", stderr(&run));
}

/// Twenty trials with seeded random choices: the checkpoint interval, the checkpoint
/// after which the run is killed (SIGKILL), the thread count, whether a half-written
/// temporary checkpoint (a kill in the middle of a write) is left, and whether the
/// resume names the scenario file. Every resumed run matches the uninterrupted one byte
/// for byte.
#[test]
fn twenty_seeded_random_kills_resume_byte_identical() {
    let s = Small::new();
    let mut rng = ChaCha8Rng::seed_from_u64(27);
    // The same run with noise, so that the random streams are part of what is resumed.
    let noisy = Small::TEXT.replace(
        "[output]",
        "[robot]\nradius = 0.1\nmass = 1.0\nsensing_range = 0.5\n\n[robot.noise]\nforce_bias_sigma = 0.01\nrange_sigma = 0.005\n\n[output]",
    );
    assert_ne!(noisy, Small::TEXT, "the noise table was added");
    for (name, text) in [("plain", Small::TEXT), ("noisy", noisy.as_str())] {
        for threads in ["1", "2"] {
            run_through(
                s.path(),
                text,
                &format!("{name}-through-{threads}"),
                threads,
            );
        }
    }
    for trial in 0..20 {
        let (name, text) = if rng.random_bool(0.5) {
            ("plain", Small::TEXT.to_string())
        } else {
            ("noisy", noisy.clone())
        };
        let every = [0.05, 0.1, 0.2][rng.random_range(0..3)];
        let checkpoints = (1.0_f64 / every).round() as u32 - 1;
        let kill_after = rng.random_range(1..=checkpoints);
        let threads = ["1", "2"][rng.random_range(0..2)];
        let case = format!(
            "trial {trial}: {name}, every {every} s, killed after {kill_after}, {threads} threads"
        );
        let text = text.replace(
            "checkpoint_every = 0.1",
            &format!("checkpoint_every = {every:?}"),
        );
        let out = format!("t{trial}");
        let file = format!("{out}.toml");
        fs::write(s.path().join(&file), &text).unwrap();
        let k = kill_after.to_string();
        let killed = swarmsim_in(
            s.path(),
            &[
                "run",
                file.as_str(),
                "--out",
                out.as_str(),
                "--threads",
                threads,
                "--quiet",
            ],
            &[(KILL_AFTER, k.as_str())],
        );
        assert_eq!(killed.status.code(), None, "{case}: {}", stderr(&killed));
        let staging = staging_dirs(&s.path().join(&out));
        assert_eq!(staging.len(), 1, "{case}");
        if rng.random_bool(0.5) {
            let whole = fs::read(staging[0].join("checkpoint.bin")).unwrap();
            let cut = rng.random_range(1..whole.len());
            fs::write(staging[0].join(".checkpoint.bin.tmp"), &whole[..cut]).unwrap();
        }
        let resume: Vec<&str> = if rng.random_bool(0.5) {
            vec!["run", "--resume", out.as_str(), "--quiet"]
        } else {
            vec![
                "run",
                file.as_str(),
                "--out",
                out.as_str(),
                "--resume",
                "--quiet",
            ]
        };
        let resumed = swarmsim_in(s.path(), &resume, &[]);
        assert!(resumed.status.success(), "{case}: {}", stderr(&resumed));
        assert_same_results(
            &s.path().join(format!("{name}-through-{threads}")),
            &s.path().join(&out),
            &case,
        );
    }
}

/// An interrupted Parquet run (no checkpoint: Parquet files are closed once) is named as
/// such, not as a run that was not interrupted.
#[test]
fn resuming_a_parquet_run_says_parquet_runs_cannot_be_resumed() {
    let s = Small::new();
    let interrupted = s.path().join("p.interrupted");
    fs::create_dir(&interrupted).unwrap();
    fs::write(interrupted.join("events.parquet"), b"PAR1").unwrap();
    fs::write(interrupted.join("summary.json"), "{}").unwrap();
    for named in ["p", "p.interrupted"] {
        let out = s.run(&["run", "--resume", named]);
        assert_error(
            &out,
            &["p.interrupted holds Parquet records, and Parquet runs cannot be resumed"],
        );
    }
}
