//! Every input is bounded: each noise standard deviation has a finite documented bound
//! (in its unit), named with the file position, key and value when exceeded, and limits
//! print in readable notation.

use crate::noise_bad_input::{Case, check};

/// A noise key set to `noise`, expected to be refused saying `says`.
fn noise_case(noise: &'static str, key: &'static str, value: &'static str, says: &'static str) {
    check(&Case {
        sensor: "",
        noise,
        spawn: "",
        key,
        value,
        at_line: noise,
        at: value,
        says,
    });
}

#[test]
fn huge_noise_standard_deviations_are_refused_with_their_bound() {
    noise_case(
        "force_bias_sigma = 1e300",
        "robot.noise.force_bias_sigma",
        "1e300",
        "must be a finite standard deviation, zero or greater and at most 1e9 N",
    );
    noise_case(
        "range_bias_sigma = 1e308",
        "robot.noise.range_bias_sigma",
        "1e308",
        "at most 1e6 m",
    );
    noise_case(
        "velocity_sigma = 2e6",
        "robot.noise.velocity_sigma",
        "2e6",
        "at most 1e6 m/s",
    );
    noise_case(
        "velocity_bias_walk = 1e10",
        "robot.noise.velocity_bias_walk",
        "1e10",
        "at most 1e6 m/s per square root of s",
    );
    noise_case(
        "force_factor_sigma = 11.0",
        "robot.noise.force_factor_sigma",
        "11.0",
        "at most 10",
    );
    noise_case(
        "range_sigma_rel = 1e20",
        "robot.noise.range_sigma_rel",
        "1e20",
        "at most 10",
    );
    noise_case(
        "bearing_sigma_deg = 200.0",
        "robot.noise.bearing_sigma_deg",
        "200.0",
        "at most 180 degrees",
    );
}

/// `range_sigma` is set in the base file; the override replaces it on the same key.
#[test]
fn a_huge_range_sigma_is_refused() {
    let text = crate::noise_bad_input::BASE.replace("range_sigma = 0.01", "range_sigma = 1e308");
    let dir = tempfile::TempDir::new().unwrap();
    let file = dir.path().join("scenario.toml");
    std::fs::write(&file, text).unwrap();
    let (ok, _, stderr) = crate::common::swarmsim(&["check", file.to_str().unwrap()]);
    assert!(!ok, "{stderr}");
    assert!(
        stderr.contains("`robot.noise.range_sigma` = 1e308: must be a finite standard deviation, zero or greater and at most 1e6 m"),
        "{stderr}"
    );
    assert!(!stderr.contains("inf"), "{stderr}");
}

/// The arena's own keys are blamed for a huge arena or wall, not a generated wall or
/// the robot inside it.
#[test]
fn a_huge_arena_or_wall_blames_the_arena_keys() {
    let base =
        std::fs::read_to_string(crate::common::scenario_path("arena/corner_rest.toml")).unwrap();
    for (from, to, key, says) in [
        ("max = [3.0, 3.0]", "max = [3e12, 3.0]", "`arena.max`", ""),
        ("min = [0.0, 0.0]", "min = [-1e300, 0.0]", "`arena.min`", ""),
        (
            "wall_thickness = 0.2",
            "wall_thickness = 1e300",
            "`arena.wall_thickness` = 1e300",
            "lengths are limited to 1e6 m",
        ),
    ] {
        assert_eq!(base.matches(from).count(), 1, "{from}");
        let dir = tempfile::TempDir::new().unwrap();
        let file = dir.path().join("arena.toml");
        std::fs::write(&file, base.replace(from, to)).unwrap();
        let (ok, _, stderr) = crate::common::swarmsim(&["check", file.to_str().unwrap()]);
        assert!(!ok, "{to}: {stderr}");
        assert!(
            stderr.contains(key) && stderr.contains(says),
            "{to}: {stderr}"
        );
        assert!(!stderr.contains("obstacles["), "{to}: {stderr}");
        assert!(!stderr.contains("inside a wall"), "{to}: {stderr}");
    }
}
