//! A convex polygon that contains a curved shape, for the contact engine.

use std::f64::consts::TAU;

use glam::DVec2;

use super::obstacle::Obstacle;

/// A convex polygon whose edges are tangent to an obstacle's boundary, so it contains
/// the true shape and is never smaller.
#[derive(Clone, Debug, PartialEq)]
pub struct CircumscribedPolygon {
    /// Vertices in counter-clockwise order, world frame.
    pub vertices: Vec<DVec2>,
    /// The largest distance from the polygon to the true shape (its Hausdorff distance),
    /// attained at a vertex (m).
    pub deviation: f64,
}

impl CircumscribedPolygon {
    /// The fewest vertices tried; a power of two so refinement reuses tangent points.
    pub const MIN_VERTICES: usize = 16;
    /// Refinement stops here even if the tolerance is not met.
    pub const MAX_VERTICES: usize = 4096;
    /// How far every edge is moved out from its tangent line (m). Tangent points and
    /// vertices are rounded, so an exact tangent polygon can cut into the shape by an
    /// ulp or so; a nanometre covers the rounding of coordinates up to 1e5 m and is
    /// included in the reported deviation.
    pub const ROUNDING_MARGIN: f64 = 1e-9;

    /// The coarsest polygon, doubling the vertex count from [`Self::MIN_VERTICES`],
    /// whose deviation from `obstacle` is at most `tolerance`.
    ///
    /// Edges lie on tangent lines at evenly spaced outward-normal angles, moved out by
    /// [`Self::ROUNDING_MARGIN`]. The distance from a point to a convex set is convex
    /// along a segment, so the largest deviation of the polygon is at a vertex, where the
    /// exact projection measures it.
    pub fn around(obstacle: &Obstacle, tolerance: f64) -> Self {
        let mut tangents = tangent_lines(obstacle, Self::MIN_VERTICES);
        loop {
            let vertices = corners(&tangents);
            let last = tangents.len() >= Self::MAX_VERTICES;
            // A polygon that will be refined is dropped at its first vertex beyond the
            // tolerance: only the one returned needs its whole deviation.
            if let Some(deviation) =
                deviation_within(obstacle, &vertices, (!last).then_some(tolerance))
            {
                return Self {
                    vertices,
                    deviation,
                };
            }
            tangents = refined(obstacle, &tangents);
        }
    }

    /// The polygon tangent to `obstacle` at `count` evenly spaced normal angles.
    pub fn with_vertex_count(obstacle: &Obstacle, count: usize) -> Self {
        let vertices = corners(&tangent_lines(obstacle, count));
        let deviation = deviation_within(obstacle, &vertices, None)
            .expect("without a bound every polygon has a deviation");
        Self {
            vertices,
            deviation,
        }
    }
}

/// The tangent line `n . x = h` (moved out by the rounding margin) at the `i`-th of
/// `count` evenly spaced normal angles.
fn tangent_line(obstacle: &Obstacle, count: usize, i: usize) -> (DVec2, f64) {
    let step = TAU / count as f64;
    let beta = step * i as f64;
    let normal = DVec2::from_angle(beta);
    let point = obstacle.point_with_normal(beta);
    (
        normal,
        normal.dot(point) + CircumscribedPolygon::ROUNDING_MARGIN,
    )
}

fn tangent_lines(obstacle: &Obstacle, count: usize) -> Vec<(DVec2, f64)> {
    (0..count)
        .map(|i| tangent_line(obstacle, count, i))
        .collect()
}

/// The tangent lines at twice as many angles. The even ones are those of `coarse`, bit
/// for bit: `TAU / 2n` is exactly half of `TAU / n`, so `(TAU / 2n) * 2i` rounds to the
/// same angle as `(TAU / n) * i`.
fn refined(obstacle: &Obstacle, coarse: &[(DVec2, f64)]) -> Vec<(DVec2, f64)> {
    let count = 2 * coarse.len();
    (0..count)
        .map(|i| {
            if i % 2 == 0 {
                coarse[i / 2]
            } else {
                tangent_line(obstacle, count, i)
            }
        })
        .collect()
}

/// The polygon's vertices: consecutive tangent lines' intersections.
fn corners(tangents: &[(DVec2, f64)]) -> Vec<DVec2> {
    let count = tangents.len();
    (0..count)
        .map(|i| {
            let (n1, h1) = tangents[i];
            let (n2, h2) = tangents[(i + 1) % count];
            intersect(n1, h1, n2, h2)
        })
        .collect()
}

/// The largest signed distance from `vertices` to `obstacle` (at least 0), or `None` as
/// soon as one is beyond `bound`, or when the largest is not within it (a NaN bound).
fn deviation_within(obstacle: &Obstacle, vertices: &[DVec2], bound: Option<f64>) -> Option<f64> {
    let mut deviation = 0.0;
    for &v in vertices {
        let distance = obstacle.project(v).signed_distance;
        if bound.is_some_and(|b| distance > b) {
            return None;
        }
        deviation = f64::max(deviation, distance);
    }
    bound.is_none_or(|b| deviation <= b).then_some(deviation)
}

/// The intersection of the lines `n1 . x = h1` and `n2 . x = h2`.
fn intersect(n1: DVec2, h1: f64, n2: DVec2, h2: f64) -> DVec2 {
    let det = n1.perp_dot(n2);
    DVec2::new(h1 * n2.y - h2 * n1.y, n1.x * h2 - n2.x * h1) / det
}
