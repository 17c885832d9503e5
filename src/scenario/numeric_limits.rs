//! The documented bounds on scenario values: sizes, coordinates, speeds, file size,
//! placement attempts and memory, and the f64 resolution test for positions far from the
//! origin.

/// Largest allowed coordinate magnitude (m), for positions, centres and regions.
pub const MAX_COORDINATE: f64 = 1e9;

/// The bounds on lengths and masses, shared with the plugins' configurations.
pub use swarmsim_api::physical_bounds::{MAX_LENGTH, MAX_MASS, MIN_LENGTH, MIN_MASS};

/// Shortest allowed segment obstacle and polygon edge (m): below it a shape's squared
/// lengths and cross products lose their precision, or underflow to zero (a 1e-300 m
/// segment's squared length is 0), and the shape is a point. The same 1e-9 m is what
/// "touching" means at the start checks.
pub const MIN_EDGE_LENGTH: f64 = 1e-9;

/// The distance from `a` to `b` without underflow or overflow: `hypot` scales, where
/// `sqrt(dx^2 + dy^2)` is 0 for a 2e-300 m distance.
pub fn robust_distance(a: glam::DVec2, b: glam::DVec2) -> f64 {
    let d = b - a;
    d.x.hypot(d.y)
}

/// Most beams a ray sensor may have: ten per degree is far finer than any range sensor.
pub const MAX_RAYS: u32 = 36_000;

/// Longest latency (steps): each robot keeps this many percepts.
pub const MAX_LATENCY_STEPS: usize = 10_000;

/// Largest allowed speed (m/s): `v_des`, initial velocities, speed limits.
pub const MAX_SPEED: f64 = 1e6;

/// Largest allowed force (N): `controller.max_force`, force noise, forces set from Python.
pub const MAX_FORCE: f64 = 1e9;

/// Largest allowed dimensionless standard deviation: `range_sigma_rel` and
/// `force_factor_sigma` (10 is an error ten times the value itself).
pub const MAX_RELATIVE_SIGMA: f64 = 10.0;

/// Largest scenario file read (bytes): 16 MiB.
pub const MAX_SCENARIO_BYTES: u64 = 16 << 20;

/// Most candidates a generator (random spawn, disk spawn, obstacle field) draws before it
/// gives up.
pub const MAX_PLACEMENT_ATTEMPTS: usize = 10_000_000;

/// Memory a robot takes during a run, measured with `swarmsim bench` (2005 MB peak for
/// 10^6 robots and 86,505 obstacles), rounded up (bytes).
pub const BYTES_PER_ROBOT: u64 = 2560;

/// Memory an obstacle takes during a run, rounded up (bytes).
pub const BYTES_PER_OBSTACLE: u64 = 2048;

/// A position is rejected when f64's spacing there exceeds this fraction of one step's
/// travel `|v| dt`: the motion would be rounded away (at 1e14 m a robot at 0.1 m/s and
/// `dt = 0.01` s does not move at all).
pub const ROUNDING_REJECT_FRACTION: f64 = 1e-3;

/// A position gets a warning when f64's spacing there exceeds this fraction of one step's
/// travel: `tests/it/precision.rs` holds free motion to 1e-6 of the distance travelled.
pub const ROUNDING_WARN_FRACTION: f64 = 1e-6;

/// The spacing of f64 values at `x`: the smallest change a coordinate of that size can
/// take.
pub fn rounding_step(x: f64) -> f64 {
    let a = x.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// f64's spacing at `coordinate` as a fraction of `step_length`; `None` for a robot that
/// does not move.
pub fn rounding_fraction(coordinate: f64, step_length: f64) -> Option<f64> {
    (step_length > 0.0).then(|| rounding_step(coordinate) / step_length)
}

/// Estimated peak memory of a run (bytes).
pub fn memory_estimate(robots: u64, obstacles: u64) -> u64 {
    robots
        .saturating_mul(BYTES_PER_ROBOT)
        .saturating_add(obstacles.saturating_mul(BYTES_PER_OBSTACLE))
}

/// The machine's physical memory (bytes), from `/proc/meminfo`; `None` where it cannot be
/// read.
pub fn machine_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// `bytes` for people: `2.4 TiB`.
pub fn human_bytes(bytes: u64) -> String {
    let units = ["B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < units.len() {
        value /= 1024.0;
        unit += 1;
    }
    format!("{value:.1} {}", units[unit])
}

/// The most disks of diameter `spacing` whose centres fit in a region of `area` (m²)
/// grown by `spacing / 2` on every side (`perimeter` m long), in the densest (hexagonal)
/// packing: no generator can place more.
pub fn packing_bound(area: f64, perimeter: f64, spacing: f64) -> f64 {
    let grown = area + perimeter * spacing / 2.0 + std::f64::consts::PI * spacing * spacing / 4.0;
    grown / (spacing * spacing * 3f64.sqrt() / 2.0)
}

/// `x` as a message shows it (shared with the plugins' messages).
pub use swarmsim_api::readable_number;

#[cfg(test)]
mod tests {
    use super::*;
    use swarmsim_api::physical_bounds::{length_rule, mass_rule};

    #[test]
    fn rounding_step_is_the_ulp() {
        assert_eq!(rounding_step(1.0), f64::EPSILON);
        assert_eq!(rounding_step(-2.0), 2.0 * f64::EPSILON);
        // At 1e14 m the spacing (1/64 m) is larger than a 1 mm step.
        assert!(rounding_fraction(1e14, 1e-3).expect("moves") > 10.0);
        assert_eq!(rounding_fraction(1.0, 0.0), None);
    }

    #[test]
    fn robust_distance_of_tiny_and_huge_vectors() {
        use glam::DVec2;
        // The naive length underflows to zero here; hypot does not.
        let (a, b) = (DVec2::ZERO, DVec2::new(2e-300, 0.0));
        assert_eq!(a.distance(b), 0.0);
        assert_eq!(robust_distance(a, b), 2e-300);
        assert_eq!(robust_distance(a, DVec2::new(3e-300, 4e-300)), 5e-300);
        assert_eq!(robust_distance(a, DVec2::new(3e300, 4e300)), 5e300);
    }

    #[test]
    fn packing_bound_of_a_unit_square() {
        // A 10 x 10 square at spacing 1 holds a 11 x 11 grid; hexagonal packing more.
        let bound = packing_bound(100.0, 40.0, 1.0);
        assert!(bound > 121.0 && bound < 150.0, "{bound}");
    }

    #[test]
    fn human_bytes_picks_the_unit() {
        assert_eq!(human_bytes(2560), "2.5 KiB");
        assert_eq!(human_bytes(3 << 30), "3.0 GiB");
    }

    #[test]
    fn readable_number_never_prints_hundreds_of_digits() {
        assert_eq!(readable_number(180.0), "180");
        assert_eq!(readable_number(0.05), "0.05");
        assert_eq!(readable_number(1e300), "1e300");
        assert_eq!(readable_number(-5e301), "-5e301");
        assert_eq!(readable_number(1e-300), "1e-300");
        assert_eq!(readable_number(1e9), "1e9");
        assert_eq!(readable_number(1e6), "1e6");
        assert_eq!(readable_number(12345.5), "12345.5");
        assert_eq!(readable_number(0.0), "0");
    }

    #[test]
    fn lengths_between_the_bounds_pass_and_others_say_why() {
        for ok in [MIN_LENGTH, 0.1, MAX_LENGTH] {
            assert_eq!(length_rule(ok), None, "{ok}");
        }
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(
                length_rule(bad)
                    .expect("refused")
                    .contains("greater than zero")
            );
        }
        for tiny in [1e-300, 9.9e-7, f64::MIN_POSITIVE] {
            assert!(
                length_rule(tiny)
                    .expect("refused")
                    .contains("at least 1e-6 m")
            );
        }
        assert!(
            length_rule(1.1e6)
                .expect("refused")
                .contains("limited to 1e6 m")
        );
    }

    #[test]
    fn masses_between_the_bounds_pass_and_others_say_why() {
        for ok in [MIN_MASS, 1.0, MAX_MASS] {
            assert_eq!(mass_rule(ok), None, "{ok}");
        }
        assert!(
            mass_rule(0.0)
                .expect("refused")
                .contains("greater than zero")
        );
        for bad in [1e-300, 9e-10, 1.1e9, 1e300] {
            assert!(
                mass_rule(bad)
                    .expect("refused")
                    .contains("between 1e-9 kg and 1e9 kg"),
                "{bad}"
            );
        }
    }
}
