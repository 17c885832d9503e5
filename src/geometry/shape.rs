//! The strictly convex shapes an obstacle can have, in their own frame.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;
use super::circle::Circle;
use super::ellipse::Ellipse;
use super::superellipse::Superellipse;

/// A strictly convex shape centred at its local origin, symmetric about both local axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A circle.
    Circle(Circle),
    /// An ellipse.
    Ellipse(Ellipse),
    /// A superellipse with exponent `n > 1`.
    Superellipse(Superellipse),
}

impl Shape {
    /// The boundary point closest to `q`, both in the local frame.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        match self {
            Shape::Circle(s) => s.closest_point(q),
            Shape::Ellipse(s) => s.closest_point(q),
            Shape::Superellipse(s) => s.closest_point(q),
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        match self {
            Shape::Circle(s) => s.contains(q),
            Shape::Ellipse(s) => s.contains(q),
            Shape::Superellipse(s) => s.contains(q),
        }
    }

    /// The boundary point whose outward normal has angle `beta` (local frame).
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        match self {
            Shape::Circle(s) => s.point_with_normal(beta),
            Shape::Ellipse(s) => s.point_with_normal(beta),
            Shape::Superellipse(s) => s.point_with_normal(beta),
        }
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        match self {
            Shape::Circle(s) => s.bounding_radius(),
            Shape::Ellipse(s) => s.bounding_radius(),
            Shape::Superellipse(s) => s.bounding_radius(),
        }
    }

    /// Half extents of the local axis-aligned bounding box.
    pub fn half_extents(&self) -> DVec2 {
        match self {
            Shape::Circle(s) => DVec2::splat(s.radius),
            Shape::Ellipse(s) => s.semi_axes,
            Shape::Superellipse(s) => s.semi_axes,
        }
    }

    /// The short name used in scenario files.
    pub fn kind(&self) -> &'static str {
        match self {
            Shape::Circle(_) => "circle",
            Shape::Ellipse(_) => "ellipse",
            Shape::Superellipse(_) => "superellipse",
        }
    }
}
