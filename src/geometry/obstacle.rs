//! An obstacle: a shape placed in the world, with exact projection of world points.

use glam::DVec2;

use super::shape::Shape;

/// A convex obstacle: a [`Shape`] rotated by `rotation` and moved to `center`.
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    /// The shape in its local frame.
    pub shape: Shape,
    /// World position of the shape's centre (m).
    pub center: DVec2,
    /// `(cos, sin)` of the rotation from the local to the world frame.
    pub rotation: DVec2,
}

/// The exact projection of a world point onto an obstacle's boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// The closest boundary point, world frame.
    pub point: DVec2,
    /// Distance from the query point to `point`, negative when the query is inside.
    pub signed_distance: f64,
}

/// Relative margin (of the reach plus the shape's size) by which a lower bound on the
/// distance must exceed the reach before [`Obstacle::project_within`] drops the
/// obstacle: far above the rounding of the bounds and of the projection itself (about
/// 1e-15 relative), so no obstacle whose computed distance is within the reach is lost.
const PROOF_MARGIN: f64 = 1e-9;

impl Obstacle {
    /// An obstacle with rotation `rotation_rad` (counter-clockwise).
    pub fn new(shape: Shape, center: DVec2, rotation_rad: f64) -> Self {
        Self {
            shape,
            center,
            rotation: DVec2::from_angle(rotation_rad),
        }
    }

    /// World point `q` in the local frame.
    pub fn to_local(&self, q: DVec2) -> DVec2 {
        let d = q - self.center;
        // The inverse rotation: rotate by the conjugate (cos, -sin).
        DVec2::new(self.rotation.x, -self.rotation.y).rotate(d)
    }

    /// Local point `p` in the world frame.
    pub fn to_world(&self, p: DVec2) -> DVec2 {
        self.rotation.rotate(p) + self.center
    }

    /// The closest boundary point to world point `q`, and the signed distance to it.
    pub fn project(&self, q: DVec2) -> Projection {
        let local = self.to_local(q);
        let boundary = self.shape.closest_point(local);
        let distance = (local - boundary.point).length();
        Projection {
            point: self.to_world(boundary.point),
            signed_distance: if boundary.inside { -distance } else { distance },
        }
    }

    /// [`Obstacle::project`] when the obstacle may have a boundary point within `reach`
    /// of `q` (or contains `q`); `None` only when every boundary point is provably
    /// farther, the projection's distance then exceeding `reach`. A returned projection
    /// is bit for bit `project(q)`.
    ///
    /// The proofs are a test against the local bounding box (the distance is at least
    /// the larger excess of `|local|` over the half extents) and the shape's own bound;
    /// both must clear `reach` by a margin well above their rounding.
    pub fn project_within(&self, q: DVec2, reach: f64) -> Option<Projection> {
        let local = self.to_local(q);
        let h = self.shape.half_extents();
        let limit = reach + PROOF_MARGIN * (reach.abs() + h.x + h.y);
        if (local.abs() - h).max_element() > limit {
            return None;
        }
        let boundary = self.shape.closest_point_within(local, limit)?;
        let distance = (local - boundary.point).length();
        Some(Projection {
            point: self.to_world(boundary.point),
            signed_distance: if boundary.inside { -distance } else { distance },
        })
    }

    /// `true` when world point `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        self.shape.contains(self.to_local(q))
    }

    /// The world boundary point whose outward world normal has angle `beta`.
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let local_beta = beta - self.rotation.to_angle();
        self.to_world(self.shape.point_with_normal(local_beta))
    }

    /// Half extents of the world axis-aligned bounding box around `center`.
    pub fn aabb_half_extents(&self) -> DVec2 {
        match &self.shape {
            Shape::Circle(c) => DVec2::splat(c.radius),
            _ => {
                // The rotated local box contains the shape; its AABB is conservative (and
                // exact for rectangles).
                let h = self.shape.half_extents();
                let (c, s) = (self.rotation.x.abs(), self.rotation.y.abs());
                DVec2::new(h.x * c + h.y * s, h.x * s + h.y * c)
            }
        }
    }
}

impl Obstacle {
    /// For a shape with flat sides, its core and rounding: the shape is the set of points
    /// within `rounding` of the convex hull of the core points (world frame). A box or a
    /// polygon is its own core (rounding 0), a capsule is its segment grown by its
    /// radius. `None` for curved shapes.
    pub fn polygonal_core(&self) -> Option<(Vec<DVec2>, f64)> {
        let world = |points: &[DVec2]| points.iter().map(|&p| self.to_world(p)).collect();
        match &self.shape {
            Shape::Rectangle(r) => Some((world(&r.corners()), 0.0)),
            Shape::Polygon(p) => Some((world(p.vertices()), 0.0)),
            Shape::Capsule(c) => Some((
                world(&[
                    DVec2::new(-c.half_length, 0.0),
                    DVec2::new(c.half_length, 0.0),
                ]),
                c.radius,
            )),
            Shape::Circle(_) | Shape::Ellipse(_) | Shape::Superellipse(_) => None,
        }
    }
}
