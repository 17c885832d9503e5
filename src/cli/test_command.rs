//! `swarmsim test`: runs every scenario with an `[expect]` table under the given paths
//! on a worker pool and reports pass or fail per scenario (and as JUnit XML).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::TestArgs;
use super::stdout_text::write_stdout;
use crate::expect::{
    BlessedFile, ScenarioTest, TestOutcome, bless_source, evaluate, file_stem, junit_xml,
    load_for_test,
};
use crate::parallel::WorkerPool;
use crate::run::run_loaded;
use swarmsim_api::Plugin;

use crate::scenario::{Scenario, expectations_for};
use crate::sim::init_thread_pool;

/// What `swarmsim test` found: every result, in path order.
#[derive(Clone, Debug, PartialEq)]
pub struct TestReport {
    /// One per scenario with an `[expect]` table.
    pub tests: Vec<ScenarioTest>,
    /// Files skipped because they have no `[expect]` table.
    pub skipped: usize,
}

impl TestReport {
    /// Whether every scenario ran and met every condition.
    pub fn all_passed(&self) -> bool {
        self.tests.iter().all(ScenarioTest::passed)
    }
}

/// Runs the tests with `plugins` (those `run` would build each scenario with); `Err` is a
/// usage problem (no such path, nothing to test, a report that cannot be written),
/// reported before or instead of results.
pub fn test_command(args: &TestArgs, plugins: &[Box<dyn Plugin>]) -> Result<TestReport, String> {
    let start = Instant::now();
    // Refused before anything runs, as `sweep --jobs 0` is.
    let jobs = match args.jobs {
        Some(jobs) => WorkerPool::new(jobs).map_err(|e| e.to_string())?,
        None => WorkerPool::per_core(),
    }
    .jobs();
    let files = scenario_files(&args.paths)?;
    if let Some(junit) = &args.junit {
        // Checked before anything runs.
        super::input_overwrite::refuse_input_as_output(
            "--junit",
            junit,
            files.iter().map(PathBuf::as_path),
        )?;
    }
    let mut selected = Vec::new();
    let mut skipped = 0;
    for path in files {
        match has_expect_table(&path) {
            Some(false) => skipped += 1,
            // Unreadable or unparsable files are tested, so their error is reported.
            Some(true) | None => {
                let name = file_stem(&path);
                let wanted = args.filter.as_deref().is_none_or(|text| {
                    path.display().to_string().contains(text) || name.contains(text)
                });
                if wanted {
                    selected.push(path);
                }
            }
        }
    }
    if selected.is_empty() {
        let filter = args
            .filter
            .as_deref()
            .map_or(String::new(), |f| format!(" matching `{f}`"));
        return Err(format!(
            "no scenario with an [expect] table{filter} under {}",
            args.paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    // Each run is single-threaded; scenarios run side by side instead.
    init_thread_pool(Some(1));
    let pool = WorkerPool::new(jobs.min(selected.len())).expect("a scenario is selected");
    let jobs = pool.jobs();
    let bar = ProgressBar::with_draw_target(
        Some(selected.len() as u64),
        if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} scenarios  {elapsed}  {msg}")
            .expect("valid template"),
    );
    let mut tests = run_all(&selected, plugins, pool, &bar);
    bar.finish_and_clear();
    tests.sort_by(|a, b| a.path.cmp(&b.path));

    if args.bless {
        for test in &mut tests {
            bless(test, plugins);
        }
    }
    let passed = tests.iter().filter(|t| t.passed()).count();
    say_line(&format!(
        "{passed} passed, {} failed, of {} scenarios ({skipped} without [expect] skipped) in {:.1} s on {jobs} jobs",
        tests.len() - passed,
        tests.len(),
        start.elapsed().as_secs_f64()
    ));
    for test in tests.iter().filter(|t| !t.passed()) {
        say_line(&format!("FAILED {}", test.path.display()));
    }
    if let Some(dir) = &args.summaries {
        write_summaries(dir, &tests)?;
    }
    if let Some(junit) = &args.junit {
        std::fs::write(junit, junit_xml("swarmsim test", &tests))
            .map_err(|e| format!("cannot write {}: {e}", junit.display()))?;
    }
    Ok(TestReport { tests, skipped })
}

/// Loads every scenario, then runs them largest first (robots times steps), so the
/// longest runs do not start last; both phases share the pool's workers.
fn run_all(
    paths: &[PathBuf],
    plugins: &[Box<dyn Plugin>],
    pool: WorkerPool,
    bar: &ProgressBar,
) -> Vec<ScenarioTest> {
    bar.set_message("loading");
    let loaded = pool.map(
        paths.to_vec(),
        |path| {
            let start = Instant::now();
            let scenario = load_for_test(&path);
            (scenario, start.elapsed().as_secs_f64())
        },
        |_| {},
    );
    let mut work: Vec<(PathBuf, Result<Scenario, String>, f64)> = paths
        .iter()
        .zip(loaded)
        .map(|(path, loaded)| match loaded {
            Ok((scenario, load_time)) => (path.clone(), scenario, load_time),
            Err(panic) => (
                path.clone(),
                Err(format!("loading panicked: {}", panic.message)),
                0.0,
            ),
        })
        .collect();
    work.sort_by_key(|(_, scenario, _)| {
        std::cmp::Reverse(
            scenario
                .as_ref()
                .map_or(0, |s| s.robots.len() as u64 * s.steps),
        )
    });
    let paths: Vec<PathBuf> = work.iter().map(|(path, ..)| path.clone()).collect();
    bar.set_message("running");
    let ran = pool.map(
        work,
        |(path, scenario, load_time)| {
            let start = Instant::now();
            let (name, outcome) = match scenario {
                Ok(scenario) => (scenario.name.clone(), run_loaded(&scenario, plugins)),
                Err(e) => (file_stem(&path), TestOutcome::Error(e)),
            };
            ScenarioTest {
                path,
                name,
                wall_time_s: load_time + start.elapsed().as_secs_f64(),
                outcome,
            }
        },
        |result| {
            if let Ok(test) = result {
                bar.suspend(|| say(&result_lines(test)));
            }
            bar.inc(1);
        },
    );
    paths
        .into_iter()
        .zip(ran)
        .map(|(path, ran)| {
            ran.unwrap_or_else(|panic| {
                let test = ScenarioTest {
                    name: file_stem(&path),
                    path,
                    wall_time_s: 0.0,
                    outcome: TestOutcome::Error(format!("the run panicked: {}", panic.message)),
                };
                bar.suspend(|| say(&result_lines(&test)));
                test
            })
        })
        .collect()
}

/// Writes the summary of every scenario that ran to `dir/<file stem>.summary.json`;
/// two scenarios of one file stem are refused, since one would hide the other.
fn write_summaries(dir: &Path, tests: &[ScenarioTest]) -> Result<(), String> {
    let mut stems = std::collections::BTreeMap::new();
    for test in tests {
        if let Some(other) = stems.insert(file_stem(&test.path), &test.path) {
            return Err(format!(
                "--summaries {}: {} and {} would both write {}.summary.json",
                dir.display(),
                other.display(),
                test.path.display(),
                file_stem(&test.path)
            ));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for test in tests {
        if let TestOutcome::Ran { summary, .. } = &test.outcome {
            let file = dir.join(format!("{}.summary.json", file_stem(&test.path)));
            let json = serde_json::to_string_pretty(summary).map_err(|e| e.to_string())?;
            std::fs::write(&file, json + "\n")
                .map_err(|e| format!("cannot write {}: {e}", file.display()))?;
        }
    }
    Ok(())
}

/// `pass  name (path)  1.23 s`, then one line per failed condition.
pub fn result_lines(test: &ScenarioTest) -> String {
    let verdict = if test.passed() { "pass" } else { "FAIL" };
    let mut text = format!(
        "{verdict}  {}  ({})  {:.2} s\n",
        test.name,
        test.path.display(),
        test.wall_time_s
    );
    match &test.outcome {
        TestOutcome::Error(message) => text += &format!("      error: {message}\n"),
        TestOutcome::Ran { .. } => {
            for o in test.failures() {
                text += &format!(
                    "      `{}`: expected {} (as written: {}), measured {}\n",
                    o.key,
                    o.condition,
                    o.expected,
                    o.measured_text()
                );
            }
        }
    }
    text
}

/// Rewrites the scenario's `[expect]` table to what it measured, prints a diff of the
/// file, and re-checks the new conditions against the same run.
fn bless(test: &mut ScenarioTest, plugins: &[Box<dyn Plugin>]) {
    let TestOutcome::Ran { summary, .. } = &test.outcome else {
        say_line(&format!(
            "not blessed: {} (it did not run)",
            test.path.display()
        ));
        return;
    };
    let path = test.path.clone();
    let result = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read: {e}"))
        .and_then(|source| {
            let blessed = bless_source(&source, summary).map_err(|e| e.to_string())?;
            Ok((source, blessed))
        });
    let (source, blessed) = match result {
        Ok(pair) => pair,
        Err(e) => {
            say_line(&format!("not blessed: {}: {e}", path.display()));
            return;
        }
    };
    let BlessedFile {
        text, not_blessed, ..
    } = &blessed;
    // The file is still rewritten for the other conditions: say so, not just "not blessed".
    let others = if *text != source {
        "; the file's other conditions are rewritten (diff below)"
    } else {
        ""
    };
    for key in not_blessed {
        say_line(&format!(
            "{}: `{key}` kept as written: the run measured no number to bless it to{others}",
            path.display()
        ));
    }
    if *text != source {
        if let Err(e) = std::fs::write(&path, text) {
            say_line(&format!(
                "not blessed: cannot write {}: {e}",
                path.display()
            ));
            return;
        }
        let name = path.display().to_string();
        say(&similar::TextDiff::from_lines(&source, text)
            .unified_diff()
            .context_radius(1)
            .header(&name, &name)
            .to_string());
    }
    // The file now says what the run measured; check it says so.
    let table = text.parse::<toml::Table>().ok();
    let mut enabled: Vec<String> = table
        .as_ref()
        .and_then(|t| {
            t.get("plugins")?
                .as_table()
                .map(|p| p.keys().cloned().collect())
        })
        .unwrap_or_default();
    if table.is_some_and(|t| t.contains_key(crate::scenario::GOALS_TABLE)) {
        enabled.push(crate::scenario::GOALS_TABLE.to_string());
    }
    let groups: Vec<&str> = summary
        .get(crate::model::GROUPS_SECTION)
        .and_then(serde_json::Value::as_array)
        .map(|entries| {
            entries
                .iter()
                .filter_map(|g| g.get("name")?.as_str())
                .collect()
        })
        .unwrap_or_default();
    // The groups whose navigation metrics the summary breaks down (those with goals).
    let navigation_groups: Vec<&str> = summary
        .get("navigation")
        .and_then(|n| n.get(crate::model::GROUPS_SECTION))
        .and_then(serde_json::Value::as_object)
        .map(|groups| groups.keys().map(String::as_str).collect())
        .unwrap_or_default();
    let recheck = expectations_for(
        &path,
        text,
        enabled.iter().map(String::as_str),
        &groups,
        &navigation_groups,
        plugins,
    )
    .map_err(|e| e.to_string());
    test.outcome = match recheck {
        Ok(expectations) => TestOutcome::Ran {
            outcomes: evaluate(&expectations, summary),
            summary: summary.clone(),
        },
        Err(e) => TestOutcome::Error(e),
    };
}

/// The files under `paths`: files as given, directories searched recursively for
/// `*.toml`, in path order.
fn scenario_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    for path in paths {
        if path.is_dir() {
            collect_toml(path, &mut files)
                .map_err(|e| format!("cannot read directory {}: {e}", path.display()))?;
        } else if path.is_file() {
            files.push(path.clone());
        } else {
            use std::os::unix::fs::FileTypeExt;
            match std::fs::metadata(path).map(|m| m.file_type()) {
                // A pipe (`<(generate)`) is read like a file, up to the size limit.
                Ok(kind) if kind.is_fifo() => files.push(path.clone()),
                Ok(_) => {
                    return Err(format!(
                        "{}: a device or other special file, not a scenario file or a directory of them",
                        path.display()
                    ));
                }
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    return Err(format!("{}: no such file or directory", path.display()));
                }
                Err(e) => return Err(format!("{}: {e}", path.display())),
            }
        }
    }
    files.sort();
    files.dedup();
    Ok(files)
}

fn collect_toml(dir: &Path, files: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            collect_toml(&path, files)?;
        } else if path.extension().is_some_and(|e| e == "toml") {
            files.push(path);
        }
    }
    Ok(())
}

/// Whether the file has a top-level `[expect]` table; `None` when it cannot be read as
/// TOML (the test then reports why).
fn has_expect_table(path: &Path) -> Option<bool> {
    let text = crate::scenario::read_bounded_text(path, "scenario file").ok()?;
    let table: toml::Table = text.parse().ok()?;
    Some(table.contains_key("expect"))
}

/// Prints a line to stdout; a reader that went away ends output quietly, other failures
/// are reported on stderr (the exit code still reflects the tests).
fn say_line(text: &str) {
    say(&format!("{text}\n"));
}

/// Prints to stdout; see [`say_line`].
fn say(text: &str) {
    if let Err(e) = write_stdout(text) {
        eprintln!("error: {e}");
    }
}
