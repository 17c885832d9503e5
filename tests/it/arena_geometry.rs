//! Flat-sided shapes (box, segment, convex polygon): exact closest points against a brute
//! force that knows only the boundary as a curve, and exact engine colliders.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::Config;
use swarmsim::geometry::{Capsule, ConvexPolygon, Obstacle, Rectangle, Shape};
use swarmsim::physics::PhysicsWorld;

use crate::common;

/// Samples per boundary piece before refinement.
const SAMPLES: usize = 4096;

/// Agreement required between the exact and the brute-force distance (m).
const TOLERANCE: f64 = 1e-9;

/// One smooth piece of a boundary, as a function of `t` in `[0, 1]`, world frame.
type Piece = Box<dyn Fn(f64) -> DVec2>;

/// The boundary as pieces: edges for polygons and boxes; two sides and two half circles
/// for a capsule. Built from the shape's defining numbers, not from its projection code.
fn boundary(obstacle: &Obstacle) -> Vec<Piece> {
    let o = obstacle.clone();
    let world = move |p: DVec2| o.rotation.rotate(p) + o.center;
    let edges = |corners: Vec<DVec2>| -> Vec<Piece> {
        (0..corners.len())
            .map(|i| {
                let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
                Box::new(move |t: f64| world(a + (b - a) * t)) as Piece
            })
            .collect()
    };
    match &obstacle.shape {
        Shape::Rectangle(r) => {
            let h = r.half_extents;
            edges(vec![
                DVec2::new(-h.x, -h.y),
                DVec2::new(h.x, -h.y),
                DVec2::new(h.x, h.y),
                DVec2::new(-h.x, h.y),
            ])
        }
        Shape::Polygon(p) => edges(p.vertices().to_vec()),
        Shape::Capsule(c) => {
            // In order around the boundary: bottom side, right end, top side, left end.
            let (l, r) = (c.half_length, c.radius);
            let side = |a: DVec2, b: DVec2| edges(vec![a, b]).into_iter().next().unwrap();
            let end = |x: f64, start: f64| -> Piece {
                Box::new(move |t: f64| {
                    world(DVec2::new(x, 0.0) + r * DVec2::from_angle(start + PI * t))
                })
            };
            vec![
                side(DVec2::new(-l, -r), DVec2::new(l, -r)),
                end(l, -PI / 2.0),
                side(DVec2::new(l, r), DVec2::new(-l, r)),
                end(-l, PI / 2.0),
            ]
        }
        _ => unreachable!("only flat-sided shapes here"),
    }
}

/// The smallest distance from `q` to the boundary: dense samples, then golden-section
/// refinement around the best sample of every piece.
fn brute_force_distance(pieces: &[Piece], q: DVec2) -> f64 {
    let mut best = f64::INFINITY;
    for piece in pieces {
        let f = |t: f64| piece(t).distance(q);
        let (mut t_best, mut d_best) = (0.0, f(0.0));
        for i in 1..=SAMPLES {
            let t = i as f64 / SAMPLES as f64;
            let d = f(t);
            if d < d_best {
                (t_best, d_best) = (t, d);
            }
        }
        let h = 1.0 / SAMPLES as f64;
        let (mut lo, mut hi) = ((t_best - h).max(0.0), (t_best + h).min(1.0));
        for _ in 0..200 {
            let m1 = lo + (hi - lo) / 3.0;
            let m2 = hi - (hi - lo) / 3.0;
            if f(m1) <= f(m2) {
                hi = m2;
            } else {
                lo = m1;
            }
        }
        best = best.min(d_best).min(f(0.5 * (lo + hi)));
    }
    best
}

/// Crossing-number inside test on the sampled boundary (independent of the half-plane
/// test the shapes use).
fn brute_force_inside(pieces: &[Piece], q: DVec2) -> bool {
    let mut points = Vec::new();
    for piece in pieces {
        for i in 0..256 {
            points.push(piece(i as f64 / 256.0));
        }
    }
    let mut inside = false;
    for i in 0..points.len() {
        let (a, b) = (points[i], points[(i + 1) % points.len()]);
        if (a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    inside
}

fn check(obstacle: &Obstacle, q: DVec2) {
    let pieces = boundary(obstacle);
    let projection = obstacle.project(q);
    let expected = brute_force_distance(&pieces, q);
    assert!(
        (projection.signed_distance.abs() - expected).abs() <= TOLERANCE,
        "{obstacle:?} at {q}: exact {} vs brute force {expected}",
        projection.signed_distance
    );
    // The returned point is on the boundary and at the stated distance.
    assert!(brute_force_distance(&pieces, projection.point) <= TOLERANCE);
    assert!((projection.point.distance(q) - projection.signed_distance.abs()).abs() <= 1e-12);
    if expected > 1e-6 {
        assert_eq!(
            projection.signed_distance < 0.0,
            brute_force_inside(&pieces, q),
            "{obstacle:?} at {q}: side"
        );
        assert_eq!(obstacle.contains(q), projection.signed_distance < 0.0);
    }
}

/// Query points: around the shape out to three times its size, and some inside.
fn queries() -> impl Strategy<Value = Vec<(f64, f64)>> {
    proptest::collection::vec((0.0..TAU, 0.0..3.0f64), 12)
}

fn place(obstacle: &Obstacle, (angle, scale): (f64, f64)) -> DVec2 {
    obstacle.center + DVec2::from_angle(angle) * scale * obstacle.shape.bounding_radius()
}

/// A random convex polygon: sorted random angles on an ellipse, at least 3 distinct.
fn polygon_vertices() -> impl Strategy<Value = Vec<DVec2>> {
    (
        proptest::collection::btree_set(0u32..360, 3..12),
        0.2..3.0f64,
        0.2..3.0f64,
        -20.0..20.0f64,
        -20.0..20.0f64,
    )
        .prop_map(|(angles, a, b, x, y)| {
            angles
                .into_iter()
                .map(|deg| {
                    DVec2::new(x, y)
                        + DVec2::from_angle((deg as f64).to_radians()) * DVec2::new(a, b)
                })
                .collect()
        })
}

proptest! {
    #![proptest_config(Config { cases: 48, ..Config::default() })]

    #[test]
    fn box_matches_brute_force(
        hx in 0.05..4.0f64,
        hy in 0.05..4.0f64,
        cx in -20.0..20.0f64,
        cy in -20.0..20.0f64,
        rotation in 0.0..TAU,
        qs in queries(),
    ) {
        let o = Obstacle::new(
            Shape::Rectangle(Rectangle { half_extents: DVec2::new(hx, hy) }),
            DVec2::new(cx, cy),
            rotation,
        );
        for q in qs {
            check(&o, place(&o, q));
        }
    }

    #[test]
    fn segment_matches_brute_force(
        half_length in 0.05..4.0f64,
        radius in 0.01..1.0f64,
        cx in -20.0..20.0f64,
        cy in -20.0..20.0f64,
        rotation in 0.0..TAU,
        qs in queries(),
    ) {
        let o = Obstacle::new(
            Shape::Capsule(Capsule { half_length, radius }),
            DVec2::new(cx, cy),
            rotation,
        );
        for q in qs {
            check(&o, place(&o, q));
        }
    }

    #[test]
    fn polygon_matches_brute_force(vertices in polygon_vertices(), qs in queries()) {
        // Either winding is accepted: feed half the cases clockwise.
        let mut input = vertices.clone();
        if vertices.len() % 2 == 0 {
            input.reverse();
        }
        let (polygon, center) = ConvexPolygon::from_world_vertices(&input).expect("convex");
        let o = Obstacle::new(Shape::Polygon(polygon), center, 0.0);
        for q in qs {
            check(&o, place(&o, q));
        }
    }
}

/// A scenario with one obstacle of every flat-sided shape.
const FLAT_SHAPES: &str = r#"
name = "flat-shapes"
[simulation]
dt = 0.01
duration = 0.1
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.1, 0.0]
[arena]
kind = "box"
min = [-10.0, -10.0]
max = [10.0, 10.0]
wall_thickness = 0.4
[[robots]]
position = [-8.0, 0.0]
[[obstacles]]
shape = "box"
center = [0.0, 3.0]
size = [2.0, 0.6]
rotation_deg = 27.0
[[obstacles]]
shape = "segment"
from = [-3.0, -2.0]
to = [1.5, -4.0]
thickness = 0.3
[[obstacles]]
shape = "polygon"
vertices = [[4.0, 0.0], [6.0, -1.0], [7.0, 1.0], [5.0, 2.5]]
"#;

#[test]
fn engine_colliders_are_the_exact_shapes() {
    let scenario = common::parse(FLAT_SHAPES);
    assert_eq!(scenario.max_collider_deviation, 0.0);
    let (mut sim, summary) = common::run(&scenario);
    assert_eq!(summary.max_collider_deviation, 0.0);
    let mut physics = sim.world_mut().resource_mut::<PhysicsWorld>();
    let mut worst: f64 = 0.0;
    for (i, o) in scenario.obstacles.iter().enumerate() {
        for k in 0..400 {
            let angle = TAU * k as f64 / 400.0;
            for scale in [0.3, 0.9, 1.0, 1.1, 2.0] {
                let q = o.center
                    + DVec2::from_angle(angle) * scale * o.shape.bounding_radius().min(3.0);
                let exact = o.project(q);
                let (engine, point) = physics.obstacle_collider_projection(i, q);
                worst = worst.max((engine - exact.signed_distance).abs());
                assert!(
                    (engine - exact.signed_distance).abs() < 1e-9,
                    "obstacle {i} ({}) at {q}: engine {engine} vs exact {}",
                    o.shape.kind(),
                    exact.signed_distance
                );
                assert!(point.distance(exact.point) < 1e-6 || exact.signed_distance < 0.0);
            }
        }
    }
    assert!(worst < 1e-9, "{worst}");
}
