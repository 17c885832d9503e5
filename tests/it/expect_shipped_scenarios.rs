//! The project's regression tests are the users': `swarmsim test scenarios/` runs every
//! shipped scenario's `[expect]` table, and this test runs exactly that command. A
//! change that moves a pinned value fails here; if it is intended, run
//! `swarmsim test scenarios/ --bless`, read the diff, and commit the scenarios.

use crate::common;
use crate::expect_junit::{JunitReport, parse_junit};

#[test]
fn every_shipped_scenario_meets_its_expect_table() {
    let dir = tempfile::tempdir().expect("temp dir");
    let junit = dir.path().join("junit.xml");
    let junit_arg = junit.to_str().expect("utf-8 path");
    let (ok, stdout, stderr) =
        common::swarmsim(&["test", "scenarios/", "--jobs", "2", "--junit", junit_arg]);
    println!("{stdout}");
    assert!(ok, "swarmsim test scenarios/ failed:\n{stdout}\n{stderr}");
    let report: JunitReport = parse_junit(&std::fs::read_to_string(&junit).expect("report"));
    let mut shipped = Vec::new();
    collect(&common::repo_root().join("scenarios"), &mut shipped);
    // Campaign files name a scenario rather than being one; `test` skips them as files
    // without an [expect] table. The base scenarios beside them are scenarios.
    let campaigns = common::repo_root().join("scenarios/campaigns");
    shipped.retain(|path| {
        !path.starts_with(&campaigns)
            || std::fs::read_to_string(path)
                .expect("scenario")
                .contains("\n[simulation]\n")
    });
    assert!(shipped.len() >= 16, "{shipped:?}");
    for path in &shipped {
        let text = std::fs::read_to_string(path).expect("scenario");
        assert!(
            text.contains("\n[expect]\n"),
            "{} has no [expect] table",
            path.display()
        );
    }
    assert_eq!(
        report.tests,
        shipped.len(),
        "one testcase per shipped scenario"
    );
    assert_eq!((report.failures, report.errors), (0, 0));
    assert!(
        report
            .cases
            .iter()
            .all(|c| c.failures.is_empty() && !c.error)
    );
}

fn collect(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("scenario dir") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            collect(&path, out);
        } else if path.extension().is_some_and(|e| e == "toml") {
            out.push(path);
        }
    }
}
