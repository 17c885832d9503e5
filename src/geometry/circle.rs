//! Circle obstacles: the closest boundary point in closed form.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// A circle of radius `radius` centred at the local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Radius (m), strictly positive.
    pub radius: f64,
}

impl Circle {
    /// The boundary point closest to `q` (local frame).
    ///
    /// At the centre every boundary point is equally close; the +x one is returned so
    /// the answer stays deterministic.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let len = q.length();
        let direction = if len > 0.0 { q / len } else { DVec2::X };
        BoundaryPoint {
            point: direction * self.radius,
            inside: len < self.radius,
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        q.length_squared() < self.radius * self.radius
    }

    /// The boundary point whose outward normal has angle `beta`.
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        DVec2::from_angle(beta) * self.radius
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.radius
    }
}
