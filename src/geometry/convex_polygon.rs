//! Convex polygon obstacles: validation of the vertex list and the exact closest
//! boundary point.

use std::f64::consts::TAU;
use std::sync::Arc;

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// Why a vertex list is not a convex polygon. Vertex numbers count from 0 in the order
/// given.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// A vertex equal to the one before it.
    #[error("vertex {0} repeats the vertex before it")]
    RepeatedVertex(usize),
    /// A vertex on the line through its neighbours: not a corner of a strictly convex
    /// polygon.
    #[error("vertex {0} lies on the line through its neighbours; remove it")]
    Collinear(usize),
    /// A vertex turning the other way from the polygon's winding.
    #[error("vertex {0} is a reflex corner: the polygon is not convex there")]
    NotConvex(usize),
    /// All turns are the same way but the boundary winds around more than once.
    #[error("the boundary crosses itself: by vertex {0} it has turned more than a full circle")]
    SelfIntersecting(usize),
}

/// A convex polygon, vertices counter-clockwise in its local frame (around its vertex
/// mean, which is inside).
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexPolygon {
    vertices: Arc<[DVec2]>,
    bounding_radius: f64,
    half_extents: DVec2,
}

impl ConvexPolygon {
    /// Checks `vertices` (world frame, either winding) and returns the polygon around
    /// their mean, counter-clockwise, together with that mean.
    ///
    /// Clockwise input is reversed, so both windings are accepted. Every vertex must be a
    /// proper corner (no repeats, no three in a line), every turn the same way, and the
    /// turns must add up to one full circle (a star polygon turns twice).
    pub fn from_world_vertices(vertices: &[DVec2]) -> Result<(Self, DVec2), PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices(n));
        }
        for i in 0..n {
            if vertices[i] == vertices[(i + n - 1) % n] {
                return Err(PolygonError::RepeatedVertex(i));
            }
        }
        let turn = |i: usize| {
            let prev = vertices[(i + n - 1) % n];
            let next = vertices[(i + 1) % n];
            let (a, b) = (vertices[i] - prev, next - vertices[i]);
            (a.perp_dot(b), a.dot(b))
        };
        let turns: Vec<(f64, f64)> = (0..n).map(turn).collect();
        if let Some(i) = turns.iter().position(|(cross, _)| *cross == 0.0) {
            return Err(PolygonError::Collinear(i));
        }
        let left = turns.iter().filter(|(cross, _)| *cross > 0.0).count();
        let counter_clockwise = 2 * left >= n;
        if let Some(i) = turns
            .iter()
            .position(|(cross, _)| (*cross > 0.0) != counter_clockwise)
        {
            return Err(PolygonError::NotConvex(i));
        }
        let mut turned = 0.0;
        for (i, (cross, dot)) in turns.iter().enumerate() {
            turned += cross.abs().atan2(*dot);
            // A simple convex polygon turns exactly once; rounding stays far below 1 rad.
            if turned > TAU + 1.0 {
                return Err(PolygonError::SelfIntersecting(i));
            }
        }
        if turned > TAU + 1.0e-6 {
            return Err(PolygonError::SelfIntersecting(n - 1));
        }
        let center = vertices.iter().copied().sum::<DVec2>() / n as f64;
        let mut local: Vec<DVec2> = vertices.iter().map(|&v| v - center).collect();
        if !counter_clockwise {
            local.reverse();
        }
        Ok((Self::from_local_ccw(local), center))
    }

    /// A polygon from counter-clockwise local vertices that are known to be convex.
    pub fn from_local_ccw(vertices: Vec<DVec2>) -> Self {
        let bounding_radius = vertices.iter().map(|v| v.length()).fold(0.0, f64::max);
        let half_extents = vertices.iter().fold(DVec2::ZERO, |h, v| h.max(v.abs()));
        Self {
            vertices: vertices.into(),
            bounding_radius,
            half_extents,
        }
    }

    /// The vertices, counter-clockwise, local frame.
    pub fn vertices(&self) -> &[DVec2] {
        &self.vertices
    }

    /// The boundary point closest to `q` (local frame): the nearest of the closest
    /// points of the edges, the first edge winning ties.
    ///
    /// For a point inside as well as outside, the closest boundary point lies on some
    /// edge, and on that edge it is the edge's own closest point; so the minimum over
    /// edges is exact.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let v = &self.vertices;
        let n = v.len();
        let mut best = (f64::INFINITY, v[0]);
        let mut inside = true;
        for i in 0..n {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let edge = b - a;
            let along = (q - a).dot(edge) / edge.length_squared();
            let foot = a + edge * along.clamp(0.0, 1.0);
            let d2 = (q - foot).length_squared();
            if d2 < best.0 {
                best = (d2, foot);
            }
            inside &= edge.perp_dot(q - a) > 0.0;
        }
        BoundaryPoint {
            point: best.1,
            inside,
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        let v = &self.vertices;
        let n = v.len();
        (0..n).all(|i| (v[(i + 1) % n] - v[i]).perp_dot(q - v[i]) > 0.0)
    }

    /// A boundary point whose outward normal has angle `beta`: the first vertex
    /// farthest in that direction.
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let n = DVec2::from_angle(beta);
        let mut best = self.vertices[0];
        for &v in self.vertices.iter().skip(1) {
            if v.dot(n) > best.dot(n) {
                best = v;
            }
        }
        best
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.bounding_radius
    }

    /// Half extents of the local axis-aligned bounding box around the origin.
    pub fn half_extents(&self) -> DVec2 {
        self.half_extents
    }

    /// The longest edge (m).
    pub fn longest_edge(&self) -> f64 {
        let v = &self.vertices;
        (0..v.len())
            .map(|i| v[i].distance(v[(i + 1) % v.len()]))
            .fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn world(points: &[[f64; 2]]) -> Vec<DVec2> {
        points.iter().map(|&p| DVec2::from(p)).collect()
    }

    #[test]
    fn clockwise_input_is_reordered_counter_clockwise() {
        let (polygon, center) =
            ConvexPolygon::from_world_vertices(&world(&[[0.0, 0.0], [0.0, 1.0], [1.0, 0.0]]))
                .unwrap();
        let v = polygon.vertices();
        for i in 0..3 {
            assert!((v[(i + 1) % 3] - v[i]).perp_dot(v[(i + 2) % 3] - v[(i + 1) % 3]) > 0.0);
        }
        assert!((center - DVec2::splat(1.0 / 3.0)).length() < 1e-15);
    }

    #[test]
    fn bad_vertex_lists_name_the_vertex() {
        let cases = [
            (
                vec![[0.0, 0.0], [1.0, 0.0]],
                PolygonError::TooFewVertices(2),
            ),
            (
                vec![[0.0, 0.0], [2.0, 0.0], [1.0, 0.5], [2.0, 2.0], [0.0, 2.0]],
                PolygonError::NotConvex(2),
            ),
            (
                vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]],
                PolygonError::Collinear(1),
            ),
            (
                vec![[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 1.0]],
                PolygonError::RepeatedVertex(2),
            ),
        ];
        for (points, expected) in cases {
            assert_eq!(
                ConvexPolygon::from_world_vertices(&world(&points)).unwrap_err(),
                expected
            );
        }
        // A pentagram: every turn the same way, twice around.
        let star: Vec<DVec2> = (0..5)
            .map(|i| DVec2::from_angle(TAU * (2 * i) as f64 / 5.0))
            .collect();
        assert!(matches!(
            ConvexPolygon::from_world_vertices(&star),
            Err(PolygonError::SelfIntersecting(_))
        ));
    }
}
