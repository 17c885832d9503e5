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
        let mut count = Self::MIN_VERTICES;
        loop {
            let polygon = Self::with_vertex_count(obstacle, count);
            if polygon.deviation <= tolerance || count >= Self::MAX_VERTICES {
                return polygon;
            }
            count *= 2;
        }
    }

    /// The polygon tangent to `obstacle` at `count` evenly spaced normal angles.
    pub fn with_vertex_count(obstacle: &Obstacle, count: usize) -> Self {
        let step = TAU / count as f64;
        let tangents: Vec<(DVec2, f64)> = (0..count)
            .map(|i| {
                let beta = step * i as f64;
                let normal = DVec2::from_angle(beta);
                let point = obstacle.point_with_normal(beta);
                (normal, normal.dot(point) + Self::ROUNDING_MARGIN)
            })
            .collect();
        let vertices: Vec<DVec2> = (0..count)
            .map(|i| {
                let (n1, h1) = tangents[i];
                let (n2, h2) = tangents[(i + 1) % count];
                intersect(n1, h1, n2, h2)
            })
            .collect();
        let deviation = vertices
            .iter()
            .map(|&v| obstacle.project(v).signed_distance)
            .fold(0.0, f64::max);
        Self {
            vertices,
            deviation,
        }
    }
}

/// The intersection of the lines `n1 . x = h1` and `n2 . x = h2`.
fn intersect(n1: DVec2, h1: f64, n2: DVec2, h2: f64) -> DVec2 {
    let det = n1.perp_dot(n2);
    DVec2::new(h1 * n2.y - h2 * n1.y, n1.x * h2 - n2.x * h1) / det
}
