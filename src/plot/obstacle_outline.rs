//! Obstacle boundaries as closed polylines whose chords are shorter than a given length,
//! so that drawn shapes are true to within a fraction of a pixel.

use std::f64::consts::TAU;

use glam::DVec2;

use crate::geometry::Obstacle;

/// Intervals of the normal angle sampled before refinement.
const INITIAL_SAMPLES: usize = 64;

/// Deepest halving of a normal-angle interval. A superellipse with a large exponent
/// packs a stretch of its flat side into normal angles as small as `1e-100` rad next to
/// an axis; halving stops anyway once the angle cannot be split in `f64`.
const MAX_DEPTH: u32 = 1100;

/// The boundary of `obstacle`, world frame, with consecutive points at most
/// `max_chord` apart; the last point repeats the first.
///
/// It walks the exact boundary by outward-normal angle
/// ([`Obstacle::point_with_normal`]) and halves every interval whose chord is too long.
/// A chord of a convex curve deviates from the arc by less than its own length, so the
/// polyline is within `max_chord` of the true shape. The one exception is where the
/// normal angle cannot be split any further in `f64`: the middle of a superellipse's
/// flat side, which is straight there to far below `max_chord`.
pub fn obstacle_outline(obstacle: &Obstacle, max_chord: f64) -> Vec<DVec2> {
    if let Some((core, rounding)) = obstacle.polygonal_core() {
        return rounded_core_outline(&core, rounding, max_chord);
    }
    let at = |beta: f64| obstacle.point_with_normal(beta);
    let mut points = Vec::new();
    for i in 0..INITIAL_SAMPLES {
        let b0 = TAU * i as f64 / INITIAL_SAMPLES as f64;
        let b1 = TAU * (i + 1) as f64 / INITIAL_SAMPLES as f64;
        let p0 = at(b0);
        points.push(p0);
        refine(
            &at,
            (b0, p0),
            (b1, at(b1)),
            max_chord,
            MAX_DEPTH,
            &mut points,
        );
    }
    points.push(points[0]);
    points
}

/// Pushes the interior points of `(a, b)`, halving until chords are short enough.
fn refine(
    at: &impl Fn(f64) -> DVec2,
    a: (f64, DVec2),
    b: (f64, DVec2),
    max_chord: f64,
    depth: u32,
    points: &mut Vec<DVec2>,
) {
    let mid_beta = 0.5 * (a.0 + b.0);
    if depth == 0 || a.1.distance(b.1) <= max_chord || mid_beta == a.0 || mid_beta == b.0 {
        return;
    }
    let mid = (mid_beta, at(mid_beta));
    refine(at, a, mid, max_chord, depth - 1, points);
    points.push(mid.1);
    refine(at, mid, b, max_chord, depth - 1, points);
}

/// The boundary of the points within `rounding` of the convex hull of `core`
/// (counter-clockwise; a segment when it has two points): the core's edges moved out by
/// `rounding`, joined by arcs around each core point with chords at most `max_chord`.
/// Without rounding it is the polygon itself, exact.
fn rounded_core_outline(core: &[DVec2], rounding: f64, max_chord: f64) -> Vec<DVec2> {
    let n = core.len();
    if rounding <= 0.0 {
        let mut points = core.to_vec();
        points.push(core[0]);
        return points;
    }
    let mut points = Vec::new();
    for i in 0..n {
        // Outward normals of the edges before and after core point i.
        let normal = |a: DVec2, b: DVec2| -(b - a).perp().normalize();
        let before = normal(core[(i + n - 1) % n], core[i]);
        let after = normal(core[i], core[(i + 1) % n]);
        let (start, mut sweep) = (before.to_angle(), after.to_angle() - before.to_angle());
        if sweep <= 0.0 {
            sweep += TAU;
        }
        let steps = ((sweep * rounding / max_chord).ceil() as usize).max(1);
        for k in 0..=steps {
            let angle = start + sweep * k as f64 / steps as f64;
            points.push(core[i] + rounding * DVec2::from_angle(angle));
        }
    }
    points.push(points[0]);
    points
}

/// A circle as a closed polyline with chords at most `max_chord` long (at least 24
/// sides, so that small disks still look round).
pub fn circle_outline(center: DVec2, radius: f64, max_chord: f64) -> Vec<DVec2> {
    let sides = ((TAU * radius / max_chord).ceil() as usize).clamp(24, 100_000);
    (0..=sides)
        .map(|i| center + radius * DVec2::from_angle(TAU * i as f64 / sides as f64))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Ellipse, Shape, Superellipse};

    fn assert_fine_and_on_boundary(obstacle: &Obstacle, max_chord: f64) {
        let outline = obstacle_outline(obstacle, max_chord);
        assert_eq!(outline.first(), outline.last());
        for pair in outline.windows(2) {
            let deviation = obstacle
                .project(0.5 * (pair[0] + pair[1]))
                .signed_distance
                .abs();
            // Short chords everywhere, except across a stretch that is straight anyway.
            assert!(
                pair[0].distance(pair[1]) <= max_chord || deviation < 1e-3 * max_chord,
                "{pair:?}: deviation {deviation}"
            );
            assert!(deviation <= max_chord, "{pair:?}: deviation {deviation}");
        }
        for p in &outline {
            assert!(obstacle.project(*p).signed_distance.abs() < 1e-9, "{p}");
        }
    }

    #[test]
    fn rotated_ellipse_outline_is_finer_than_the_tolerance() {
        let ellipse = Shape::Ellipse(Ellipse {
            semi_axes: DVec2::new(1.0, 0.5),
        });
        assert_fine_and_on_boundary(&Obstacle::new(ellipse, DVec2::new(0.3, -0.2), 0.5), 0.004);
    }

    #[test]
    fn boxy_superellipse_flat_sides_are_refined() {
        let boxy = Shape::Superellipse(Superellipse {
            semi_axes: DVec2::new(1.5, 0.4),
            exponent: 12.0,
        });
        assert_fine_and_on_boundary(&Obstacle::new(boxy, DVec2::ZERO, 0.0), 0.005);
    }
}
