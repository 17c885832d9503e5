//! `Obstacle::project_within`, the contact sensor's projection: it may drop an obstacle
//! only when the exact projection lies beyond the reach, and otherwise returns that
//! projection bit for bit, so sensing with it cannot change a run's output.

use glam::DVec2;
use proptest::prelude::*;
use proptest::test_runner::Config;
use swarmsim::geometry::{Capsule, Circle, Ellipse, Obstacle, Rectangle, Shape, Superellipse};

/// One shape of every kind whose size parameters `(a, b)` and exponent `n` give one.
fn shape(kind: u8, a: f64, b: f64, n: f64) -> Shape {
    match kind % 5 {
        0 => Shape::Superellipse(Superellipse {
            semi_axes: DVec2::new(a, b),
            exponent: n,
        }),
        1 => Shape::Ellipse(Ellipse {
            semi_axes: DVec2::new(a, b),
        }),
        2 => Shape::Circle(Circle { radius: a }),
        3 => Shape::Rectangle(Rectangle {
            half_extents: DVec2::new(a, b),
        }),
        _ => Shape::Capsule(Capsule {
            half_length: a,
            radius: b,
        }),
    }
}

/// Checks one query; returns whether the obstacle was dropped.
fn check(obstacle: &Obstacle, q: DVec2, reach: f64) -> bool {
    let exact = obstacle.project(q);
    match obstacle.project_within(q, reach) {
        Some(p) => {
            assert_eq!(
                (p.point.x.to_bits(), p.point.y.to_bits()),
                (exact.point.x.to_bits(), exact.point.y.to_bits()),
                "{obstacle:?} at {q}: the point differs from project's"
            );
            assert_eq!(
                p.signed_distance.to_bits(),
                exact.signed_distance.to_bits(),
                "{obstacle:?} at {q}"
            );
            false
        }
        None => {
            assert!(
                exact.signed_distance > reach,
                "{obstacle:?} at {q} dropped at reach {reach}, distance {}",
                exact.signed_distance
            );
            true
        }
    }
}

/// Exponents below and above 2 (the two bounds), integers and the solver's fast paths.
fn exponent() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => 1.05..10.0f64,
        1 => (2u32..=6).prop_map(f64::from),
        1 => Just(1.5),
    ]
}

proptest! {
    #![proptest_config(Config { cases: 256, ..Config::default() })]

    #[test]
    fn dropped_only_beyond_the_reach_and_kept_bit_for_bit(
        kind in 0u8..5,
        (a, b) in (0.05..3.0f64, 0.05..3.0f64),
        n in exponent(),
        (center, rotation) in ((-50.0..50.0f64, -50.0..50.0f64), -3.2..3.2f64),
        offsets in proptest::collection::vec((-8.0..8.0f64, -8.0..8.0f64), 16),
        reach in 0.0..2.0f64,
    ) {
        let center = DVec2::new(center.0, center.1);
        let obstacle = Obstacle::new(shape(kind, a, b, n), center, rotation);
        for (dx, dy) in offsets {
            check(&obstacle, center + DVec2::new(dx, dy), reach);
        }
    }
}

/// Points just outside the reach along the axes and diagonals of a boxy superellipse and
/// a spiky one: the boundary of what may be dropped, where the margin is decided.
#[test]
fn kept_at_the_reach_and_dropped_well_beyond() {
    for n in [1.3, 2.0, 2.5, 4.0, 7.5] {
        let shape = Superellipse {
            semi_axes: DVec2::new(0.6, 0.3),
            exponent: n,
        };
        let obstacle = Obstacle::new(Shape::Superellipse(shape), DVec2::new(3.0, -2.0), 0.4);
        let reach = 0.6;
        let mut dropped = 0;
        for k in 0..64 {
            let beta = k as f64 * std::f64::consts::TAU / 64.0;
            let rim = obstacle.point_with_normal(beta);
            let normal = DVec2::from_angle(beta);
            // On the reach to rounding: the exact distance decides, never the bound.
            let at_reach = rim + normal * reach;
            assert!(
                obstacle.project_within(at_reach, reach).is_some(),
                "n {n}, beta {beta}"
            );
            for factor in [1.0 + 1e-6, 1.5, 3.0] {
                dropped += usize::from(check(&obstacle, rim + normal * (reach * factor), reach));
            }
        }
        // The bound is worth computing only if it drops most far points.
        assert!(
            dropped >= 64,
            "n {n}: only {dropped} of 192 far points dropped"
        );
    }
}
