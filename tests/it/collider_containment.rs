//! Contact colliders of curved obstacles: the circumscribed polygon contains the true
//! shape, and deviates from it by the amount it reports, within tolerance.

use std::f64::consts::{FRAC_PI_4, TAU};
use std::path::Path;

use glam::DVec2;
use swarmsim::geometry::{CircumscribedPolygon, Ellipse, Obstacle, Shape, Superellipse};
use swarmsim::scenario::{ScenarioOverrides, load_scenario};

/// The shipped collider tolerance (the scenario default) and the 1 mm the issue allows.
const TOLERANCES: [f64; 2] = [5e-4, 1e-3];

/// Boundary samples per obstacle.
const SAMPLES: usize = 100_000;

/// Points per polygon edge at which the deviation is measured, both vertices included.
const EDGE_POINTS: usize = 8;

/// How closely the reported deviation must match the independent measurement (m).
const DEVIATION_AGREEMENT: f64 = 1e-9;

/// Golden-section passes that refine the best boundary sample (each shrinks the bracket
/// of two sample spacings by 0.618, to 1e-12 of it).
const REFINEMENT_PASSES: usize = 60;

/// The boundary as a closed counter-clockwise curve of `s` in `[0, 8)`, local frame,
/// starting on the +x axis: the angle parametrisation for the ellipse, and for the
/// superellipse each eighth of the curve as a graph of the coordinate that moves faster
/// (the angle parametrisation leaves 0.1 m gaps along the flat sides at `n = 10`). The
/// same sampling as in `geometry_closest_point.rs`.
fn boundary_point(shape: &Shape, s: f64) -> DVec2 {
    match shape {
        Shape::Circle(c) => DVec2::from_angle(s * FRAC_PI_4) * c.radius,
        Shape::Ellipse(e) => DVec2::from_angle(s * FRAC_PI_4) * e.semi_axes,
        Shape::Superellipse(se) => {
            let s = s.rem_euclid(8.0);
            let quadrant = (s / 2.0).floor().min(3.0);
            let w = s - 2.0 * quadrant;
            let w = if quadrant as i32 % 2 == 0 { w } else { 2.0 - w };
            let n = se.exponent;
            let m = (-1.0 / n).exp2();
            let other = |t: f64| (1.0 - t.powf(n)).max(0.0).powf(1.0 / n);
            let (x, y) = if w <= 1.0 {
                let y = w * m;
                (other(y), y)
            } else {
                let x = (2.0 - w) * m;
                (x, other(x))
            };
            let q = DVec2::new(x, y) * se.semi_axes;
            match quadrant as i32 {
                0 => q,
                1 => DVec2::new(-q.x, q.y),
                2 => -q,
                _ => DVec2::new(q.x, -q.y),
            }
        }
        other => unreachable!("{} is not a curved shape", other.kind()),
    }
}

/// Polar angle in `[0, 2 pi)`.
fn polar_angle(p: DVec2) -> f64 {
    p.y.atan2(p.x).rem_euclid(TAU)
}

/// An obstacle's boundary, densely sampled in its local frame, in curve order (which is
/// also increasing polar angle, the shapes being centred and convex).
struct SampledObstacle {
    obstacle: Obstacle,
    points: Vec<DVec2>,
    angles: Vec<f64>,
}

impl SampledObstacle {
    fn new(obstacle: Obstacle) -> Self {
        let step = 8.0 / SAMPLES as f64;
        let points: Vec<DVec2> = (0..SAMPLES)
            .map(|i| boundary_point(&obstacle.shape, step * i as f64))
            .collect();
        let angles: Vec<f64> = points.iter().map(|&p| polar_angle(p)).collect();
        assert!(
            angles.windows(2).all(|w| w[0] <= w[1]),
            "samples out of angular order"
        );
        Self {
            obstacle,
            points,
            angles,
        }
    }

    /// World point `w` in the local frame, by an independent rotation.
    fn to_local(&self, w: DVec2) -> DVec2 {
        let (sin, cos) = self
            .obstacle
            .rotation
            .y
            .atan2(self.obstacle.rotation.x)
            .sin_cos();
        let d = w - self.obstacle.center;
        DVec2::new(cos * d.x + sin * d.y, -sin * d.x + cos * d.y)
    }

    /// The distance from local point `e`, outside and near the shape, to the boundary.
    ///
    /// Starts at the sample on the ray from the centre through `e` and walks both ways
    /// until the samples are farther from the start than `e` is plus the best distance so
    /// far: by the triangle inequality such a sample is not closer, and along a convex
    /// curve the distance from the start keeps growing until the far side, which is
    /// farther still for points this near the shape. Then it refines the best sample's
    /// parameter by golden section.
    fn distance(&self, e: DVec2) -> f64 {
        let start = self
            .angles
            .partition_point(|&a| a < polar_angle(e))
            .min(SAMPLES - 1);
        let origin = self.points[start];
        let reach = (e - origin).length();
        let mut best = (reach, start);
        for direction in [1, SAMPLES - 1] {
            let mut i = start;
            for _ in 0..SAMPLES / 2 {
                i = (i + direction) % SAMPLES;
                let p = self.points[i];
                let d = (p - e).length();
                if d < best.0 {
                    best = (d, i);
                }
                if (p - origin).length() > reach + best.0 {
                    break;
                }
            }
        }
        let step = 8.0 / SAMPLES as f64;
        let shape = &self.obstacle.shape;
        let at = |s: f64| (boundary_point(shape, s) - e).length();
        let centre = step * best.1 as f64;
        let (mut lo, mut hi) = (centre - step, centre + step);
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        let mut x1 = hi - ratio * (hi - lo);
        let mut x2 = lo + ratio * (hi - lo);
        let (mut f1, mut f2) = (at(x1), at(x2));
        for _ in 0..REFINEMENT_PASSES {
            if f1 < f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - ratio * (hi - lo);
                f1 = at(x1);
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + ratio * (hi - lo);
                f2 = at(x2);
            }
        }
        best.0.min(f1).min(f2)
    }
}

/// What one polygon measured.
struct Measurement {
    vertices: usize,
    reported: f64,
    measured: f64,
}

/// Checks `CircumscribedPolygon::around(obstacle, tolerance)` and returns its figures.
fn check_polygon(sampled: &SampledObstacle, tolerance: f64, label: &str) -> Measurement {
    let polygon = CircumscribedPolygon::around(&sampled.obstacle, tolerance);
    let local: Vec<DVec2> = polygon
        .vertices
        .iter()
        .map(|&v| sampled.to_local(v))
        .collect();
    let count = local.len();
    let edge = |i: usize| (local[i], local[(i + 1) % count]);

    // Convex and counter-clockwise, so rapier's convex polyline is this very polygon.
    for i in 0..count {
        let (a, b) = edge(i);
        let c = local[(i + 2) % count];
        assert!(
            (b - a).perp_dot(c - b) > 0.0,
            "{label}: not strictly convex at vertex {}",
            (i + 1) % count
        );
    }

    // Every boundary sample is inside or on the polygon. The polygon contains the centre,
    // so a point is inside when it is on the inner side of the edge whose wedge (seen from
    // the centre) holds it; the neighbouring edges are checked too, which only adds
    // conditions that hold for a convex polygon.
    let vertex_angles: Vec<f64> = local.iter().map(|&v| polar_angle(v)).collect();
    let first = (0..count)
        .min_by(|&i, &j| vertex_angles[i].total_cmp(&vertex_angles[j]))
        .expect("a polygon has vertices");
    let sorted: Vec<usize> = (0..count).map(|k| (first + k) % count).collect();
    let sorted_angles: Vec<f64> = sorted.iter().map(|&i| vertex_angles[i]).collect();
    for &p in &sampled.points {
        let k = sorted_angles.partition_point(|&a| a <= polar_angle(p));
        let wedge = sorted[(k + count - 1) % count];
        for i in [wedge + count - 1, wedge, wedge + 1] {
            let (a, b) = edge(i % count);
            let side = (b - a).perp_dot(p - a);
            assert!(
                side >= 0.0,
                "{label}: boundary point {p:?} is outside edge {} by {:e} m",
                i % count,
                -side / (b - a).length()
            );
        }
    }

    // The deviation, measured independently along every edge.
    let mut measured: f64 = 0.0;
    for i in 0..count {
        let (a, b) = edge(i);
        for k in 0..EDGE_POINTS {
            let t = k as f64 / (EDGE_POINTS - 1) as f64;
            measured = measured.max(sampled.distance(a + (b - a) * t));
        }
    }
    assert!(
        (polygon.deviation - measured).abs() <= DEVIATION_AGREEMENT,
        "{label}: reported deviation {} but measured {measured}",
        polygon.deviation
    );
    assert!(
        polygon.deviation <= tolerance,
        "{label}: deviation {} exceeds the tolerance {tolerance} with {count} vertices",
        polygon.deviation
    );
    Measurement {
        vertices: count,
        reported: polygon.deviation,
        measured,
    }
}

fn ellipse(a: f64, b: f64, rotation_deg: f64) -> Obstacle {
    Obstacle::new(
        Shape::Ellipse(Ellipse {
            semi_axes: DVec2::new(a, b),
        }),
        DVec2::new(3.0, -1.0),
        rotation_deg.to_radians(),
    )
}

fn superellipse(a: f64, b: f64, exponent: f64, rotation_deg: f64) -> Obstacle {
    Obstacle::new(
        Shape::Superellipse(Superellipse {
            semi_axes: DVec2::new(a, b),
            exponent,
        }),
        DVec2::new(-2.0, 4.0),
        rotation_deg.to_radians(),
    )
}

/// Curved obstacles checked per scenario file: generated fields have thousands of
/// distinct shapes drawn from one distribution; the first few represent it.
const PER_FILE: usize = 12;

/// The curved, non-circular obstacles of every shipped scenario (at most [`PER_FILE`]
/// distinct ones per file).
fn scenario_obstacles() -> Vec<(String, Obstacle)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut found = Vec::new();
    for folder in ["paper", "swarm"] {
        let Ok(entries) = std::fs::read_dir(root.join(folder)) else {
            continue;
        };
        let mut paths: Vec<_> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        paths.sort();
        for path in paths {
            let scenario = load_scenario(&path, ScenarioOverrides::default())
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let before = found.len();
            for (i, obstacle) in scenario.obstacles.iter().enumerate() {
                if found.len() - before >= PER_FILE {
                    break;
                }
                if matches!(obstacle.shape, Shape::Circle(_)) {
                    continue;
                }
                // A swarm field repeats shapes; one of each is enough.
                if found.iter().any(|(_, o): &(String, Obstacle)| {
                    o.shape == obstacle.shape && o.rotation == obstacle.rotation
                }) {
                    continue;
                }
                let name = path.file_name().unwrap_or_default().to_string_lossy();
                found.push((format!("{folder}/{name} obstacle {i}"), obstacle.clone()));
            }
        }
    }
    found
}

#[test]
fn polygons_contain_the_shape_and_report_their_deviation() {
    let mut cases: Vec<(String, Obstacle)> = vec![
        ("ellipse 1 x 0.5 at 30 deg".into(), ellipse(1.0, 0.5, 30.0)),
        ("ellipse 2 x 0.2 at 0 deg".into(), ellipse(2.0, 0.2, 0.0)),
        ("ellipse 3 x 0.3 at 77 deg".into(), ellipse(3.0, 0.3, 77.0)),
        (
            "ellipse 0.1 x 0.01 at -40 deg".into(),
            ellipse(0.1, 0.01, -40.0),
        ),
        (
            "ellipse 0.3 x 0.3 at 10 deg".into(),
            ellipse(0.3, 0.3, 10.0),
        ),
    ];
    for (a, b, n, rotation) in [
        (0.8, 0.6, 1.1, 0.0),
        (0.8, 0.6, 1.5, 15.0),
        (0.8, 0.6, 2.5, 45.0),
        (0.8, 0.6, 4.0, 0.0),
        (0.8, 0.6, 10.0, -20.0),
        (1.5, 0.4, 4.0, 60.0),
        (1.5, 0.15, 10.0, 5.0),
        (0.5, 0.5, 1.1, 33.0),
        (2.0, 0.2, 1.3, -70.0),
    ] {
        cases.push((
            format!("superellipse {a} x {b}, n = {n}, at {rotation} deg"),
            superellipse(a, b, n, rotation),
        ));
    }
    cases.extend(scenario_obstacles());

    let mut largest_default: f64 = 0.0;
    for (label, obstacle) in &cases {
        let sampled = SampledObstacle::new(obstacle.clone());
        let mut line = format!("{label:55}");
        for tolerance in TOLERANCES {
            let m = check_polygon(
                &sampled,
                tolerance,
                &format!("{label}, tolerance {tolerance}"),
            );
            if tolerance == TOLERANCES[0] {
                largest_default = largest_default.max(m.reported);
            }
            line += &format!(
                " | tol {tolerance:.0e}: {:4} vertices, deviation {:.3e} (measured {:.3e})",
                m.vertices, m.reported, m.measured
            );
        }
        println!("{line}");
    }
    println!(
        "largest deviation at the default tolerance {}: {largest_default:.4e} m",
        TOLERANCES[0]
    );
}

/// `around` as first written: `with_vertex_count` at 16, 32, ... vertices, each polygon
/// built from scratch and measured at every vertex, until one is within the tolerance.
fn around_from_scratch(obstacle: &Obstacle, tolerance: f64) -> CircumscribedPolygon {
    let mut count = CircumscribedPolygon::MIN_VERTICES;
    loop {
        let polygon = CircumscribedPolygon::with_vertex_count(obstacle, count);
        if polygon.deviation <= tolerance || count >= CircumscribedPolygon::MAX_VERTICES {
            return polygon;
        }
        count *= 2;
    }
}

fn assert_bit_identical(a: &CircumscribedPolygon, b: &CircumscribedPolygon, label: &str) {
    assert_eq!(a.vertices.len(), b.vertices.len(), "{label}: vertex count");
    for (i, (u, v)) in a.vertices.iter().zip(&b.vertices).enumerate() {
        assert!(
            u.x.to_bits() == v.x.to_bits() && u.y.to_bits() == v.y.to_bits(),
            "{label}: vertex {i} {u} against {v}"
        );
    }
    assert_eq!(
        a.deviation.to_bits(),
        b.deviation.to_bits(),
        "{label}: deviation {} against {}",
        a.deviation,
        b.deviation
    );
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    /// Refining by reusing the coarser polygon's tangent lines, and dropping a coarse
    /// polygon at its first vertex beyond the tolerance, gives the polygon built from
    /// scratch, bit for bit (the contact engine and every output depend on it).
    #[test]
    fn refinement_gives_the_polygon_built_from_scratch(
        a in 0.05f64..3.0,
        aspect in 0.05f64..1.0,
        exponent in 1.05f64..12.0,
        rotation in -180.0f64..180.0,
        tolerance_exponent in -6.0f64..-1.0,
        superelliptic in proptest::bool::ANY,
    ) {
        let obstacle = if superelliptic {
            superellipse(a, a * aspect, exponent, rotation)
        } else {
            ellipse(a, a * aspect, rotation)
        };
        let tolerance = 10f64.powf(tolerance_exponent);
        assert_bit_identical(
            &CircumscribedPolygon::around(&obstacle, tolerance),
            &around_from_scratch(&obstacle, tolerance),
            &format!("{obstacle:?} at tolerance {tolerance}"),
        );
    }
}

#[test]
fn refinement_gives_the_shipped_obstacles_polygons_built_from_scratch() {
    for (label, obstacle) in scenario_obstacles() {
        for tolerance in [1e-3, 1e-4, 1e-5] {
            assert_bit_identical(
                &CircumscribedPolygon::around(&obstacle, tolerance),
                &around_from_scratch(&obstacle, tolerance),
                &format!("{label} at tolerance {tolerance}"),
            );
        }
    }
}
