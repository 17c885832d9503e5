//! Exact closest boundary points of circles, ellipses and superellipses, checked against
//! brute-force sampling of each boundary.

use std::f64::consts::{FRAC_PI_4, TAU};

use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::Config;
use swarmsim::geometry::{Circle, Ellipse, Obstacle, Shape, Superellipse};

/// Boundary samples per shape for the brute-force minimum.
const SAMPLES: usize = 200_000;

/// How far the solver's distance may exceed the brute-force minimum (m).
const DISTANCE_SLACK: f64 = 1e-9;

/// How far off the boundary a returned point may be (m), measured as the level-set
/// residual over the gradient. Rounding, including the world-frame round trip of points
/// 50 m from the origin, stays below 1e-13 m.
const OFF_BOUNDARY: f64 = 1e-12;

/// Query points closer to the boundary than this (m, by the same measure) are on it to
/// rounding, and their inside/outside flag is not checked.
const BOUNDARY_BAND: f64 = 1e-10;

/// Golden-section passes that refine the best sample (each shrinks the bracket by 0.618).
const REFINEMENT_PASSES: usize = 100;

/// The shape's implicit function, 1 on the boundary and below 1 inside.
fn level(shape: &Shape, p: DVec2) -> f64 {
    match shape {
        Shape::Circle(c) => p.length_squared() / (c.radius * c.radius),
        Shape::Ellipse(e) => (p / e.semi_axes).length_squared(),
        Shape::Superellipse(s) => {
            let z = (p / s.semi_axes).abs();
            z.x.powf(s.exponent) + z.y.powf(s.exponent)
        }
        other => unreachable!("{} is not a curved shape", other.kind()),
    }
}

/// The gradient of `level`.
fn level_gradient(shape: &Shape, p: DVec2) -> DVec2 {
    match shape {
        Shape::Circle(c) => 2.0 * p / (c.radius * c.radius),
        Shape::Ellipse(e) => 2.0 * p / (e.semi_axes * e.semi_axes),
        Shape::Superellipse(s) => {
            let z = p / s.semi_axes;
            let k = s.exponent - 1.0;
            s.exponent
                * DVec2::new(
                    z.x.abs().powf(k).copysign(z.x) / s.semi_axes.x,
                    z.y.abs().powf(k).copysign(z.y) / s.semi_axes.y,
                )
        }
        other => unreachable!("{} is not a curved shape", other.kind()),
    }
}

/// Outward unit normal at boundary point `p`.
fn outward_normal(shape: &Shape, p: DVec2) -> DVec2 {
    level_gradient(shape, p).normalize()
}

/// First-order distance from `p` to the boundary (m): the level residual over the
/// gradient, accurate for points within rounding of the boundary.
fn off_boundary(shape: &Shape, p: DVec2) -> f64 {
    (level(shape, p) - 1.0).abs() / level_gradient(shape, p).length()
}

/// The boundary as a closed counter-clockwise curve of the parameter `s` in `[0, 8)`.
///
/// Circle and ellipse: the angle parametrisation `(a cos t, b sin t)`, `t = s pi/4`.
/// Superellipse: each eighth of the curve as a graph. The angle parametrisation
/// `x = a sgn(c)|c|^(2/n)` is no good for brute force at large `n`: next to the axes
/// `|c|^(2/n)` climbs so steeply that at `n = 10` the first step of 200k samples jumps
/// 0.1 m along a flat side. In the first quadrant, with `X = x/a`, `Y = y/b` and
/// `m = 2^(-1/n)` (where `X = Y`), `s` in `[0, 1]` walks `Y = s m` with
/// `X = (1 - Y^n)^(1/n)`, then `[1, 2]` walks `X` from `m` back to 0. On either piece the
/// other coordinate moves no faster than the one stepped, so samples are evenly spread.
fn boundary_point(shape: &Shape, s: f64) -> DVec2 {
    match shape {
        Shape::Circle(c) => DVec2::from_angle(s * FRAC_PI_4) * c.radius,
        Shape::Ellipse(e) => DVec2::from_angle(s * FRAC_PI_4) * e.semi_axes,
        Shape::Superellipse(se) => {
            let s = s.rem_euclid(8.0);
            let quadrant = (s / 2.0).floor().min(3.0);
            let w = s - 2.0 * quadrant;
            // Walk each quadrant from the axis met first when going counter-clockwise.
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

/// A dense sampling of a boundary, in curve order.
struct SampledBoundary {
    shape: Shape,
    points: Vec<DVec2>,
    /// The longest chord between consecutive samples (m).
    max_chord: f64,
}

impl SampledBoundary {
    fn new(shape: Shape) -> Self {
        let step = 8.0 / SAMPLES as f64;
        let points: Vec<DVec2> = (0..SAMPLES)
            .map(|i| boundary_point(&shape, step * i as f64))
            .collect();
        let mut max_chord: f64 = 0.0;
        let mut previous_normal = outward_normal(&shape, points[SAMPLES - 1]);
        for (i, &p) in points.iter().enumerate() {
            let before = points[(i + SAMPLES - 1) % SAMPLES];
            max_chord = max_chord.max((p - before).length());
            let normal = outward_normal(&shape, p);
            // The lower bound in `check` needs the tangent to turn by at most 90 degrees
            // between neighbouring samples.
            assert!(
                normal.dot(previous_normal) >= 0.0,
                "sampling too coarse at {p:?} for {shape:?}"
            );
            previous_normal = normal;
        }
        Self {
            shape,
            points,
            max_chord,
        }
    }

    /// The smallest sampled distance to `q`, and the sample's index.
    fn nearest(&self, q: DVec2) -> (f64, usize) {
        let (index, d2) = self
            .points
            .iter()
            .map(|p| (*p - q).length_squared())
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |best, (i, d2)| if d2 < best.1 { (i, d2) } else { best },
            );
        (d2.sqrt(), index)
    }

    /// The distance from `q` to the boundary after golden-section refinement of the
    /// parameter between the best sample's neighbours: a true boundary distance that is
    /// at most the sampled minimum, and close to the exact one where the distance is
    /// unimodal there.
    fn refined(&self, q: DVec2, sampled: (f64, usize)) -> f64 {
        let step = 8.0 / SAMPLES as f64;
        let distance = |s: f64| (boundary_point(&self.shape, s) - q).length();
        let centre = step * sampled.1 as f64;
        let (mut lo, mut hi) = (centre - step, centre + step);
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        let mut x1 = hi - ratio * (hi - lo);
        let mut x2 = lo + ratio * (hi - lo);
        let (mut f1, mut f2) = (distance(x1), distance(x2));
        for _ in 0..REFINEMENT_PASSES {
            if f1 < f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - ratio * (hi - lo);
                f1 = distance(x1);
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + ratio * (hi - lo);
                f2 = distance(x2);
            }
        }
        sampled.0.min(f1).min(f2)
    }
}

/// What a query point is, for the failure message and the extra expectation it carries.
#[derive(Clone, Copy, Debug)]
enum Expectation {
    /// Nothing beyond the brute-force comparison.
    None,
    /// On the outward normal at gap `g`: by convexity the distance is exactly `g`.
    Distance(f64),
    /// On the inward normal at depth `g`: the foot of the normal is at distance `g`,
    /// so the closest point is at most that far.
    AtMost(f64),
}

/// Checks one answer against the sampled boundary. All points are in the shape's frame.
fn check(
    boundary: &SampledBoundary,
    q: DVec2,
    point: DVec2,
    distance: f64,
    inside: bool,
    expectation: Expectation,
    label: &str,
) {
    let shape = &boundary.shape;
    let context =
        || format!("{label}: shape {shape:?}, query {q:?}, answer {point:?} at {distance}");
    let off = off_boundary(shape, point);
    assert!(
        off <= OFF_BOUNDARY,
        "off the boundary by {off:e} m; {}",
        context()
    );
    assert!(
        ((q - point).length() - distance).abs() <= 1e-12 * (1.0 + distance),
        "distance does not match the point; {}",
        context()
    );
    let sampled = boundary.nearest(q);
    let refined = boundary.refined(q, sampled);
    assert!(
        distance <= refined + DISTANCE_SLACK,
        "a boundary point at {refined} (sampled {}) is closer by {:e}; {}",
        sampled.0,
        distance - refined,
        context()
    );
    // The exact closest point lies on the arc between two neighbouring samples. That arc
    // lies in the triangle of their chord and tangents, and with the tangent turning by
    // at most 90 degrees every point of it is within one chord of a sample. So the exact
    // minimum is at least the sampled one minus the longest chord.
    assert!(
        distance >= sampled.0 - boundary.max_chord,
        "closer than the boundary allows (sampled {}, chord {}); {}",
        sampled.0,
        boundary.max_chord,
        context()
    );
    let q_level = level(shape, q);
    if off_boundary(shape, q) > BOUNDARY_BAND {
        assert_eq!(
            inside,
            q_level < 1.0,
            "wrong side (level {q_level}); {}",
            context()
        );
    }
    match expectation {
        Expectation::None => {}
        Expectation::Distance(g) => assert!(
            (distance - g).abs() <= DISTANCE_SLACK,
            "expected distance {g}; {}",
            context()
        ),
        Expectation::AtMost(g) => assert!(
            distance <= g + DISTANCE_SLACK,
            "expected at most {g}; {}",
            context()
        ),
    }
}

/// A query point in the shape's frame, from a kind and two numbers in `[0, 1)`.
fn query(shape: &Shape, kind: u8, u1: f64, u2: f64) -> (DVec2, Expectation, &'static str) {
    let extent = shape.half_extents();
    let on_boundary = boundary_point(shape, 8.0 * u1);
    let normal = outward_normal(shape, on_boundary);
    // Gaps from 1e-6 to 1e-2 m, evenly in the logarithm.
    let gap = 10f64.powf(-6.0 + 4.0 * u2);
    match kind {
        0 => {
            let radius = shape.bounding_radius() * (2.0 + 18.0 * u2);
            (
                DVec2::from_angle(TAU * u1) * radius,
                Expectation::None,
                "far outside",
            )
        }
        1 => (
            on_boundary + normal * gap,
            Expectation::Distance(gap),
            "just outside",
        ),
        2 => (
            on_boundary - normal * gap,
            Expectation::AtMost(gap),
            "just inside",
        ),
        3 => {
            let offset = DVec2::new(u1 - 0.5, u2 - 0.5) * 2e-3 * extent.min_element();
            (offset, Expectation::None, "near the centre")
        }
        4 => {
            // Both axes, inside and outside, up to three semi-axes out.
            let t = (2.0 * u2 - 1.0) * 3.0;
            let q = if u1 < 0.5 {
                DVec2::new(t * extent.x, 0.0)
            } else {
                DVec2::new(0.0, t * extent.y)
            };
            (q, Expectation::None, "on an axis")
        }
        5 => (DVec2::ZERO, Expectation::None, "at the centre"),
        6 => (on_boundary * u2, Expectation::None, "inside"),
        _ => (on_boundary * (1.0 + u2), Expectation::None, "outside"),
    }
}

/// Runs every query through `Shape::closest_point` (local frame, so points exactly on
/// the axes stay exact) and through `Obstacle::project` with the given placement.
fn check_queries(shape: Shape, center: DVec2, rotation: f64, queries: &[(u8, f64, f64)]) {
    let boundary = SampledBoundary::new(shape.clone());
    let obstacle = Obstacle::new(shape.clone(), center, rotation);
    let (sin, cos) = rotation.sin_cos();
    let to_world = |p: DVec2| center + DVec2::new(cos * p.x - sin * p.y, sin * p.x + cos * p.y);
    let to_local = |w: DVec2| {
        let d = w - center;
        DVec2::new(cos * d.x + sin * d.y, -sin * d.x + cos * d.y)
    };
    for &(kind, u1, u2) in queries {
        let (q, expectation, label) = query(&shape, kind, u1, u2);
        let local = shape.closest_point(q);
        let local_distance = (q - local.point).length();
        check(
            &boundary,
            q,
            local.point,
            local_distance,
            local.inside,
            expectation,
            label,
        );

        let world_query = to_world(q);
        let projection = obstacle.project(world_query);
        let q_back = to_local(world_query);
        let point_back = to_local(projection.point);
        let world_label = format!("{label} (world frame, centre {center:?}, rotation {rotation})");
        assert!(
            ((world_query - projection.point).length() - projection.signed_distance.abs()).abs()
                <= 1e-9,
            "signed distance does not match the point; {world_label}"
        );
        check(
            &boundary,
            q_back,
            point_back,
            projection.signed_distance.abs(),
            projection.signed_distance < 0.0,
            expectation,
            &world_label,
        );
    }
}

/// Every kind of query once, then `extra` random ones.
fn queries(extra: usize) -> impl Strategy<Value = Vec<(u8, f64, f64)>> {
    let kinds = (0u8..8, 0.0..1.0f64, 0.0..1.0f64);
    proptest::collection::vec(kinds, extra).prop_map(|mut random| {
        let mut all: Vec<(u8, f64, f64)> = (0u8..8).map(|k| (k, 0.37, 0.61)).collect();
        all.append(&mut random);
        all
    })
}

fn placement() -> impl Strategy<Value = (DVec2, f64)> {
    ((-50.0..50.0f64, -50.0..50.0f64), -3.2..3.2f64).prop_map(|((x, y), r)| (DVec2::new(x, y), r))
}

/// Semi-axes from 0.1 to 3 m with an aspect ratio up to 10, either axis the longer.
fn semi_axes() -> impl Strategy<Value = DVec2> {
    (0.1..3.0f64, 1.0..10.0f64, any::<bool>()).prop_map(|(a, ratio, swap)| {
        if swap {
            DVec2::new(a / ratio, a)
        } else {
            DVec2::new(a, a / ratio)
        }
    })
}

/// Exponents from 1.1 to 10, with the integers and 2 and 4 (which have their own fast
/// paths in the solver) drawn often.
fn exponent() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => 1.1..10.0f64,
        1 => (2u32..=10).prop_map(f64::from),
        1 => Just(1.1),
        1 => Just(10.0),
    ]
}

proptest! {
    #![proptest_config(Config { cases: 48, ..Config::default() })]

    #[test]
    fn circle_matches_brute_force(
        radius in 0.05..5.0f64,
        (center, rotation) in placement(),
        queries in queries(6),
    ) {
        check_queries(Shape::Circle(Circle { radius }), center, rotation, &queries);
    }

    #[test]
    fn ellipse_matches_brute_force(
        semi_axes in semi_axes(),
        (center, rotation) in placement(),
        queries in queries(6),
    ) {
        check_queries(Shape::Ellipse(Ellipse { semi_axes }), center, rotation, &queries);
    }

    #[test]
    fn superellipse_matches_brute_force(
        semi_axes in semi_axes(),
        exponent in exponent(),
        (center, rotation) in placement(),
        queries in queries(6),
    ) {
        let shape = Shape::Superellipse(Superellipse { semi_axes, exponent });
        check_queries(shape, center, rotation, &queries);
    }
}

fn assert_close(actual: DVec2, expected: DVec2, tolerance: f64) {
    assert!(
        (actual - expected).length() <= tolerance,
        "{actual:?} is not {expected:?}"
    );
}

#[test]
fn ellipse_known_points() {
    let shape = Shape::Ellipse(Ellipse {
        semi_axes: DVec2::new(2.0, 1.0),
    });
    let above = shape.closest_point(DVec2::new(0.0, 3.0));
    assert_close(above.point, DVec2::new(0.0, 1.0), 1e-15);
    assert!(!above.inside);
    assert_close(
        shape.closest_point(DVec2::new(5.0, 0.0)).point,
        DVec2::new(2.0, 0.0),
        1e-15,
    );
    // Inside on the major axis, within (a^2 - b^2)/a of the centre, the closest points
    // are off the axis: x = a^2 x_q/(a^2 - b^2), here -2/3, with y from the ellipse.
    let off_axis = shape.closest_point(DVec2::new(-0.5, 0.0)).point;
    assert_close(
        off_axis.abs(),
        DVec2::new(2.0 / 3.0, 8f64.sqrt() / 3.0),
        1e-15,
    );
    assert!(off_axis.x < 0.0);
    assert_close(
        shape.closest_point(DVec2::new(-1.8, 0.0)).point,
        DVec2::new(-2.0, 0.0),
        1e-15,
    );
    let centre = shape.closest_point(DVec2::ZERO);
    assert!(centre.inside);
    assert!((centre.point.length() - 1.0).abs() <= 1e-15 && centre.point.x.abs() <= 1e-15);

    // Rotated by 90 degrees and moved: the local y axis points along world -x.
    let obstacle = Obstacle::new(shape, DVec2::new(10.0, -5.0), std::f64::consts::FRAC_PI_2);
    let projection = obstacle.project(DVec2::new(7.0, -5.0));
    assert_close(projection.point, DVec2::new(9.0, -5.0), 1e-12);
    assert!((projection.signed_distance - 2.0).abs() <= 1e-12);
    // Inside on the minor axis the end of that axis is closest.
    let inside = obstacle.project(DVec2::new(9.5, -5.0));
    assert_close(inside.point, DVec2::new(9.0, -5.0), 1e-12);
    assert!((inside.signed_distance + 0.5).abs() <= 1e-12, "{inside:?}");
}

#[test]
fn circle_known_points() {
    let shape = Shape::Circle(Circle { radius: 2.0 });
    // At the centre every boundary point is closest; the +x one is the documented answer.
    let centre = shape.closest_point(DVec2::ZERO);
    assert_eq!(centre.point, DVec2::new(2.0, 0.0));
    assert!(centre.inside);
    assert_close(
        shape.closest_point(DVec2::new(3.0, 4.0)).point,
        DVec2::new(1.2, 1.6),
        1e-15,
    );
    let obstacle = Obstacle::new(shape, DVec2::new(1.0, 1.0), 0.3);
    let projection = obstacle.project(DVec2::new(1.0, 1.5));
    assert!((projection.signed_distance + 1.5).abs() <= 1e-15);
    assert_close(projection.point, DVec2::new(1.0, 3.0), 1e-15);
}

#[test]
fn superellipse_known_points() {
    // A square-ish superellipse is symmetric about the diagonal.
    let square = Shape::Superellipse(Superellipse {
        semi_axes: DVec2::new(1.0, 1.0),
        exponent: 4.0,
    });
    let corner = 2f64.powf(-0.25);
    assert_close(
        square.closest_point(DVec2::new(2.0, 2.0)).point,
        DVec2::splat(corner),
        1e-14,
    );
    assert_close(
        square.closest_point(DVec2::new(0.0, -3.0)).point,
        DVec2::new(0.0, -1.0),
        1e-15,
    );

    // Next to the flat side of a boxy shape the closest point is the foot of the
    // perpendicular, to 1e-11 m. The outward normal there is within 1e-15 rad of the
    // axis, below what a bracket on the normal angle resolves.
    let boxy = Shape::Superellipse(Superellipse {
        semi_axes: DVec2::new(0.8, 0.6),
        exponent: 10.0,
    });
    for (q, foot) in [
        (DVec2::new(1.0, 0.01), DVec2::new(0.8, 0.01)),
        (DVec2::new(0.7, 0.02), DVec2::new(0.8, 0.02)),
        (DVec2::new(-0.05, 0.7), DVec2::new(-0.05, 0.6)),
    ] {
        let answer = boxy.closest_point(q);
        assert_close(answer.point, foot, 1e-9);
    }
    // From the centre of a boxy shape the nearest side is the shorter semi-axis away.
    let centre = boxy.closest_point(DVec2::ZERO);
    assert!(centre.inside);
    assert_close(centre.point.abs(), DVec2::new(0.0, 0.6), 1e-12);
}
