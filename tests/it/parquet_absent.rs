//! A build without the `parquet` feature (the default): the Parquet tests are not built
//! (`.ci/run` runs them with `--features parquet`), and asking for Parquet records is a
//! clear error that names where the request came from and writes nothing.

use std::fs;

use crate::common::{run_into, swarmsim, try_run_into};

/// One robot for a second: a run with a record to convert.
const SMALL: &str = r#"
name = "parquet-absent"
[simulation]
dt = 0.01
duration = 1.0
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.2, 0.0]
[[robots]]
position = [0.0, 0.0]
"#;

#[test]
fn parquet_tests_need_the_parquet_feature() {
    let note = "SKIPPED the Parquet record tests: this build has no `parquet` feature \
                (cargo test --release --features parquet runs them)";
    println!("{note}");
    eprintln!("{note}");
}

#[test]
fn parquet_in_the_scenario_file_is_an_error_naming_the_file_key_and_value() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.toml");
    fs::write(
        &scenario,
        format!("{SMALL}[output]\nformat = \"parquet\"\n"),
    )
    .unwrap();
    let out = dir.path().join("run");
    let (ok, _, stderr) = try_run_into(&scenario, &out, &[]);
    assert!(!ok, "{stderr}");
    for part in [
        "s.toml",
        "output.format",
        "\"parquet\"",
        "without Parquet support",
        "--features parquet",
    ] {
        assert!(stderr.contains(part), "{part:?} in {stderr}");
    }
    assert!(!out.exists(), "nothing was written");
}

#[test]
fn parquet_on_the_command_line_is_an_error_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.toml");
    fs::write(&scenario, SMALL).unwrap();
    let out = dir.path().join("run");
    let (ok, _, stderr) = try_run_into(&scenario, &out, &["--format", "parquet"]);
    assert!(!ok, "{stderr}");
    assert!(
        stderr.contains("--format parquet") && stderr.contains("--features parquet"),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing was written");

    run_into(&scenario, &out, &[]);
    let before: Vec<_> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    let (ok, _, stderr) = swarmsim(&["convert", out.to_str().unwrap(), "--to", "parquet"]);
    assert!(!ok, "{stderr}");
    assert!(
        stderr.contains("--to parquet") && stderr.contains("--features parquet"),
        "{stderr}"
    );
    let after: Vec<_> = fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(before, after, "convert changed nothing");
}
