//! The convex shapes an obstacle can have, in their own frame.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;
use super::capsule::Capsule;
use super::circle::Circle;
use super::convex_polygon::ConvexPolygon;
use super::ellipse::Ellipse;
use super::rectangle::Rectangle;
use super::superellipse::Superellipse;

/// A convex shape around its local origin. Circles, ellipses and superellipses are
/// strictly convex and symmetric about both local axes; rectangles, capsules and
/// polygons have flat sides.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A circle.
    Circle(Circle),
    /// An ellipse.
    Ellipse(Ellipse),
    /// A superellipse with exponent `n > 1`.
    Superellipse(Superellipse),
    /// A rectangle (scenario shape `box`).
    Rectangle(Rectangle),
    /// A capsule (scenario shape `segment`: a segment with a thickness).
    Capsule(Capsule),
    /// A convex polygon.
    Polygon(ConvexPolygon),
}

impl Shape {
    /// The boundary point closest to `q`, both in the local frame.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        match self {
            Shape::Circle(s) => s.closest_point(q),
            Shape::Ellipse(s) => s.closest_point(q),
            Shape::Superellipse(s) => s.closest_point(q),
            Shape::Rectangle(s) => s.closest_point(q),
            Shape::Capsule(s) => s.closest_point(q),
            Shape::Polygon(s) => s.closest_point(q),
        }
    }

    /// [`Shape::closest_point`], or `None` when `q` is outside and provably farther than
    /// `reach` from the boundary (only superellipses, whose iteration is costly, look for
    /// such a proof; the other shapes always answer).
    pub fn closest_point_within(&self, q: DVec2, reach: f64) -> Option<BoundaryPoint> {
        match self {
            Shape::Superellipse(s) => s.closest_point_within(q, reach),
            _ => Some(self.closest_point(q)),
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        match self {
            Shape::Circle(s) => s.contains(q),
            Shape::Ellipse(s) => s.contains(q),
            Shape::Superellipse(s) => s.contains(q),
            Shape::Rectangle(s) => s.contains(q),
            Shape::Capsule(s) => s.contains(q),
            Shape::Polygon(s) => s.contains(q),
        }
    }

    /// The boundary point whose outward normal has angle `beta` (local frame).
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        match self {
            Shape::Circle(s) => s.point_with_normal(beta),
            Shape::Ellipse(s) => s.point_with_normal(beta),
            Shape::Superellipse(s) => s.point_with_normal(beta),
            Shape::Rectangle(s) => s.point_with_normal(beta),
            Shape::Capsule(s) => s.point_with_normal(beta),
            Shape::Polygon(s) => s.point_with_normal(beta),
        }
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        match self {
            Shape::Circle(s) => s.bounding_radius(),
            Shape::Ellipse(s) => s.bounding_radius(),
            Shape::Superellipse(s) => s.bounding_radius(),
            Shape::Rectangle(s) => s.bounding_radius(),
            Shape::Capsule(s) => s.bounding_radius(),
            Shape::Polygon(s) => s.bounding_radius(),
        }
    }

    /// Half extents of the local axis-aligned bounding box.
    pub fn half_extents(&self) -> DVec2 {
        match self {
            Shape::Circle(s) => DVec2::splat(s.radius),
            Shape::Ellipse(s) => s.semi_axes,
            Shape::Superellipse(s) => s.semi_axes,
            Shape::Rectangle(s) => s.half_extents,
            Shape::Capsule(s) => DVec2::new(s.half_length + s.radius, s.radius),
            Shape::Polygon(s) => s.half_extents(),
        }
    }

    /// The short name used in scenario files.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Circle(_) => "circle",
            Shape::Ellipse(_) => "ellipse",
            Shape::Superellipse(_) => "superellipse",
            Shape::Rectangle(_) => "box",
            Shape::Capsule(_) => "segment",
            Shape::Polygon(_) => "polygon",
        }
    }

    /// `true` when the contact engine has this exact shape (a ball, cuboid, capsule or
    /// convex polygon collider), so its collider deviation is 0; curved shapes get a
    /// containing polygon instead.
    pub fn has_exact_collider(&self) -> bool {
        !matches!(self, Shape::Ellipse(_) | Shape::Superellipse(_))
    }
}
