//! The answer of a closest-boundary-point query.

use glam::DVec2;

/// The point of a shape's boundary closest to a query point, and which side the query
/// point was on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryPoint {
    /// The closest boundary point, in the frame the query was made in.
    pub point: DVec2,
    /// `true` when the query point lies strictly inside the shape.
    pub inside: bool,
}
