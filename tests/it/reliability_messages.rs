//! Messages that name the real cause and are safe to print: control characters escaped,
//! credential-looking values of unknown keys withheld, the same rules for the same flag
//! in every command.

use crate::common::swarmsim_status;

/// Writes `text` as a scenario and runs `swarmsim check` on it; returns (code, stderr).
fn check_text(text: &str) -> (Option<i32>, String) {
    let dir = tempfile::TempDir::new().unwrap();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, text).unwrap();
    let (code, _, stderr) = swarmsim_status(&["check", file.to_str().unwrap()]);
    (code, stderr)
}

#[test]
fn control_characters_in_a_quoted_key_are_escaped() {
    // TOML escapes: the key itself holds ESC and BEL.
    let (code, stderr) = check_text("\"a\\u001b[2Jb\\u0007c\" = 1\n");
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("a\\u{1b}[2Jb\\u{7}c"), "{stderr}");
    for raw in ['\u{1b}', '\u{7}', '\0'] {
        assert!(!stderr.contains(raw), "{raw:?} printed raw: {stderr:?}");
    }
    let (code, stderr) = check_text("\"nul\\u0000key\" = 1\n");
    assert_eq!(code, Some(1), "{stderr}");
    assert!(!stderr.contains('\0'), "{stderr:?}");
}

#[test]
fn an_unknown_key_holding_a_secret_is_named_without_its_value() {
    let secret = "wJalrXUtnFEMI/K7MDENG/bPxRfiCYEXAMPLEKEY";
    let (code, stderr) = check_text(&format!(
        "name = \"x\"\naws_secret_access_key = \"{secret}\"\n"
    ));
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains(":2:1: `aws_secret_access_key`: unknown field"),
        "{stderr}"
    );
    assert!(!stderr.contains(secret), "{stderr}");
    assert!(!stderr.contains("wJalr"), "{stderr}");
    // An ordinary unknown key keeps its value in the message.
    let (_, stderr) = check_text("name = \"x\"\ncolour = \"red\"\n");
    assert!(
        stderr.contains("`colour` = \"red\": unknown field"),
        "{stderr}"
    );
}

#[test]
fn test_jobs_zero_is_refused_like_sweep_jobs_zero() {
    let (code, _, stderr) = swarmsim_status(&["test", "scenarios", "--jobs", "0"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("must be at least 1; leave --jobs out"),
        "{stderr}"
    );
}

#[test]
fn a_misspelt_condition_key_is_named_as_such() {
    let dir = tempfile::TempDir::new().unwrap();
    let base = crate::noise_bad_input::BASE;
    let file = dir.path().join("s.toml");
    std::fs::write(
        &file,
        format!("{base}\n[expect]\nmin_gap = {{ mni = 0.1 }}\n"),
    )
    .unwrap();
    let (code, _, stderr) = swarmsim_status(&["check", file.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("`expect.min_gap.mni`: not a condition key: did you mean `min`?"),
        "{stderr}"
    );
    assert!(
        !stderr.contains("not a key of the run's summary"),
        "{stderr}"
    );
}

#[test]
fn test_names_a_device_as_such_and_a_missing_path_as_missing() {
    let (code, _, stderr) = swarmsim_status(&["test", "/dev/zero"]);
    assert_ne!(code, Some(0));
    assert!(
        stderr.contains("/dev/zero: a device or other special file, not a scenario file"),
        "{stderr}"
    );
    let (code, _, stderr) = swarmsim_status(&["test", "/nonexistent/s.toml"]);
    assert_ne!(code, Some(0));
    assert!(
        stderr.contains("/nonexistent/s.toml: no such file or directory"),
        "{stderr}"
    );
}

#[test]
fn bless_says_which_condition_it_kept_and_that_it_rewrote_the_others() {
    let dir = tempfile::TempDir::new().unwrap();
    let file = dir.path().join("s.toml");
    // The robot never comes within sensing range: `min_gap` has no measured number.
    let text = format!(
        "{}\n[expect]\nsteps = 1\nmin_gap = {{ min = 0.1 }}\n",
        crate::reliability::BASE
    );
    std::fs::write(&file, &text).unwrap();
    let (_, stdout, stderr) =
        crate::common::swarmsim_status(&["test", file.to_str().unwrap(), "--bless"]);
    assert!(
        stdout.contains("`min_gap` kept as written: the run measured no number to bless it to; the file's other conditions are rewritten (diff below)"),
        "{stdout}{stderr}"
    );
    assert!(!stdout.contains("not blessed"), "{stdout}");
    let blessed = std::fs::read_to_string(&file).unwrap();
    assert!(
        blessed.contains("steps = 5") && blessed.contains("min_gap = { min = 0.1 }"),
        "{blessed}"
    );
}
