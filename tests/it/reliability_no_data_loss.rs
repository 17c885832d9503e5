//! No command destroys what it did not make: `run --out DIR --force` replaces only an
//! earlier run's directory, never the current directory, one of its ancestors or a
//! directory holding the scenario being run; `convert` replaces a record only with the
//! same record, and refuses before removing anything.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};

use tempfile::TempDir;

/// The one-robot, five-step scenario of the other probes, named for these tests.
fn scenario() -> String {
    crate::reliability::BASE.replace("name = \"probe\"", "name = \"tiny\"")
}

/// Runs `swarmsim args` in `cwd`.
fn swarmsim_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swarmsim"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("the swarmsim binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Expects exit code 1 and every one of `parts` in stderr.
fn assert_refused(out: &Output, parts: &[&str]) {
    let text = stderr(out);
    assert_eq!(out.status.code(), Some(1), "{text}");
    for part in parts {
        assert!(text.contains(part), "expected {part:?} in:\n{text}");
    }
}

/// A temporary directory holding `s.toml`.
fn workspace() -> TempDir {
    let dir = TempDir::new().unwrap();
    fs::write(dir.path().join("s.toml"), scenario()).unwrap();
    dir
}

/// The entries of `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn force_refuses_a_directory_no_run_wrote() {
    let w = workspace();
    let unrelated = w.path().join("unrel");
    fs::create_dir_all(unrelated.join("sub")).unwrap();
    fs::write(unrelated.join("a.txt"), "keep me").unwrap();
    let out = swarmsim_in(
        w.path(),
        &["run", "s.toml", "--out", "unrel", "--force", "--quiet"],
    );
    assert_refused(
        &out,
        &[
            "output directory unrel holds files but is not a swarmsim run directory",
            "--force replaces only an earlier run's directory",
        ],
    );
    assert_eq!(listing(&unrelated), ["a.txt", "sub"]);
    assert_eq!(
        fs::read_to_string(unrelated.join("a.txt")).unwrap(),
        "keep me"
    );
    // A summary.json that swarmsim did not write does not make it a run.
    fs::write(unrelated.join("summary.json"), "{\"mine\": 1}").unwrap();
    let out = swarmsim_in(
        w.path(),
        &["run", "s.toml", "--out", "unrel", "--force", "--quiet"],
    );
    assert_refused(&out, &["is not a swarmsim run directory"]);
    assert!(unrelated.join("a.txt").is_file());
}

#[test]
fn force_replaces_an_earlier_run() {
    let w = workspace();
    let first = swarmsim_in(w.path(), &["run", "s.toml", "--out", "r", "--quiet"]);
    assert!(first.status.success(), "{}", stderr(&first));
    // Figures made from the run belong to it.
    fs::create_dir(w.path().join("r/plots")).unwrap();
    let again = swarmsim_in(
        w.path(),
        &["run", "s.toml", "--out", "r", "--force", "--quiet"],
    );
    assert!(again.status.success(), "{}", stderr(&again));
    assert!(
        !w.path().join("r/plots").exists(),
        "the old run was replaced"
    );
    assert!(w.path().join("r/summary.json").is_file());
}

#[test]
fn force_refuses_the_current_directory_and_its_ancestors_however_written() {
    let w = workspace();
    let inner = w.path().join("inner");
    // A real run directory, so only where the user stands protects it.
    let made = swarmsim_in(w.path(), &["run", "s.toml", "--out", "inner", "--quiet"]);
    assert!(made.status.success(), "{}", stderr(&made));
    fs::write(inner.join("s.toml"), scenario()).unwrap();
    std::os::unix::fs::symlink(&inner, w.path().join("link")).unwrap();
    let absolute = inner.to_str().unwrap().to_string();
    let absolute_parent = w.path().to_str().unwrap().to_string();
    let before = listing(&inner);
    for out_dir in [
        "../inner",
        absolute.as_str(),
        "../link",
        "../inner/../inner",
        absolute_parent.as_str(),
    ] {
        let out = swarmsim_in(
            &inner,
            &["run", "s.toml", "--out", out_dir, "--force", "--quiet"],
        );
        assert_refused(&out, &["is the current directory or one of its ancestors"]);
        assert_eq!(listing(&inner), before, "--out {out_dir}");
    }
}

#[test]
fn force_refuses_a_directory_holding_the_scenario_being_run() {
    let w = workspace();
    let made = swarmsim_in(w.path(), &["run", "s.toml", "--out", "d2", "--quiet"]);
    assert!(made.status.success(), "{}", stderr(&made));
    let d2 = w.path().join("d2");
    fs::write(d2.join("base.toml"), scenario()).unwrap();
    fs::write(d2.join("notes.txt"), "notes").unwrap();
    let before = listing(&d2);
    let out = swarmsim_in(
        w.path(),
        &["run", "d2/base.toml", "--out", "d2", "--force", "--quiet"],
    );
    assert_refused(
        &out,
        &["output directory d2 holds d2/base.toml, which this run reads"],
    );
    assert_eq!(listing(&d2), before);
    // The run's own copy of its scenario is an input too.
    let out = swarmsim_in(
        w.path(),
        &[
            "run",
            "d2/scenario.toml",
            "--out",
            "d2",
            "--force",
            "--quiet",
        ],
    );
    assert_refused(&out, &["holds d2/scenario.toml, which this run reads"]);
    assert_eq!(listing(&d2), before);
}

/// A finished run of `s.toml` in `w/run`.
fn finished_run(w: &TempDir) -> std::path::PathBuf {
    let out = swarmsim_in(w.path(), &["run", "s.toml", "--out", "run", "--quiet"]);
    assert!(out.status.success(), "{}", stderr(&out));
    w.path().join("run")
}

#[cfg(feature = "parquet")]
#[test]
fn convert_refuses_when_both_formats_of_a_record_are_present() {
    let w = workspace();
    let run = finished_run(&w);
    let converted = swarmsim_in(w.path(), &["convert", "run", "--to", "parquet"]);
    assert!(converted.status.success(), "{}", stderr(&converted));
    let parquet = fs::read(run.join("trajectory.parquet")).unwrap();
    // A stale CSV beside the Parquet record, with other rows.
    fs::write(
        run.join("trajectory.csv"),
        "t,robot,x,y,vx,vy,ux,uy,gap,obstacle\n",
    )
    .unwrap();
    for args in [
        &["--to", "csv"][..],
        &["--to", "parquet"],
        &["--to", "csv", "--replace"],
        &["--to", "parquet", "--replace"],
    ] {
        let out = swarmsim_in(w.path(), &[&["convert", "run"][..], args].concat());
        assert_refused(
            &out,
            &[
                "run/trajectory.csv and run/trajectory.parquet are both present",
                "remove the one that is not the run's",
            ],
        );
        assert_eq!(fs::read(run.join("trajectory.parquet")).unwrap(), parquet);
        assert!(run.join("trajectory.csv").is_file());
    }
}

#[cfg(feature = "parquet")]
#[test]
fn convert_refuses_values_plot_rejects_before_removing_anything() {
    for (file, bad) in [
        ("trajectory.csv", "nan"),
        ("trajectory.csv", "1e999"),
        ("events.csv", "inf"),
    ] {
        let w = workspace();
        let run = finished_run(&w);
        let path = run.join(file);
        let text = fs::read_to_string(&path).unwrap();
        let damaged = if file == "events.csv" {
            // The tiny run has no contact: one is added, its depth `bad`.
            format!("{text}0.01,robot_obstacle,0,0,-2.9,0.05,{bad}\n")
        } else {
            // The last row's x becomes `bad`.
            let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
            let last = lines.len() - 1;
            assert!(last >= 1, "{file} has a row");
            let mut fields: Vec<&str> = lines[last].split(',').collect();
            fields[2] = bad;
            lines[last] = fields.join(",");
            lines.join("\n") + "\n"
        };
        fs::write(&path, &damaged).unwrap();
        let before = listing(&run);
        for replace in [false, true] {
            let mut args = vec!["convert", "run", "--to", "parquet"];
            if replace {
                args.push("--replace");
            }
            let out = swarmsim_in(w.path(), &args);
            assert_refused(
                &out,
                &[file, "not a finite number", "nothing was converted"],
            );
            assert_eq!(listing(&run), before, "{file} = {bad}: nothing changed");
        }
        assert_eq!(fs::read_to_string(&path).unwrap(), damaged);
    }
}

#[test]
fn a_run_directory_name_too_long_for_its_siblings_is_named_and_leaves_nothing() {
    let w = workspace();
    for bytes in [236, 243, 255] {
        let name = "n".repeat(bytes);
        let text = scenario().replace("name = \"tiny\"", &format!("name = \"{name}\""));
        fs::write(w.path().join("long.toml"), text).unwrap();
        let out = swarmsim_in(w.path(), &["run", "long.toml", "--quiet"]);
        assert_refused(
            &out,
            &[
                format!("its name is {bytes} bytes").as_str(),
                "names are limited to 235 bytes",
                "choose a shorter --out or scenario `name`",
            ],
        );
        let runs = w.path().join("runs");
        let left = if runs.exists() {
            listing(&runs)
        } else {
            Vec::new()
        };
        assert!(left.is_empty(), "{bytes} bytes: left {left:?}");
    }
}

#[test]
fn no_command_writes_its_output_over_its_own_input() {
    let w = workspace();
    let run = finished_run(&w);
    let expect = format!("{}\n[expect]\nsteps = {{ min = 1 }}\n", scenario());
    fs::write(w.path().join("t.toml"), &expect).unwrap();
    fs::write(
        w.path().join("c.toml"),
        "scenario = \"s.toml\"\n[[axis]]\nkey = \"controller.p\"\nvalues = [0.3, 0.4]\n",
    )
    .unwrap();
    fs::create_dir(w.path().join("link")).unwrap();
    std::os::unix::fs::symlink("../c.toml", w.path().join("link/c.toml")).unwrap();
    for (args, input) in [
        (
            &["sweep", "plan", "c.toml", "--slurm", "c.toml"][..],
            "c.toml",
        ),
        (
            &["sweep", "plan", "c.toml", "--commands", "s.toml"],
            "s.toml",
        ),
        // The same file through a link.
        (
            &["sweep", "plan", "c.toml", "--slurm", "link/c.toml"],
            "c.toml",
        ),
        (&["test", "t.toml", "--junit", "t.toml"], "t.toml"),
        (
            &["replay", "run", "--out", "run/summary.json"],
            "run/summary.json",
        ),
    ] {
        let before = fs::read(w.path().join(input)).unwrap();
        let out = swarmsim_in(w.path(), args);
        let text = stderr(&out);
        assert!(!out.status.success(), "{args:?}: accepted");
        assert!(
            text.contains("an input of this command: writing it would destroy the input"),
            "{args:?}: {text}"
        );
        assert_eq!(fs::read(w.path().join(input)).unwrap(), before, "{args:?}");
    }
    // Other files are written as before.
    let out = swarmsim_in(w.path(), &["sweep", "plan", "c.toml", "--slurm", "c.sh"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let out = swarmsim_in(w.path(), &["replay", "run"]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(run.join("replay.html").is_file());
}
