//! Capsule obstacles (a thick segment with round ends): the closest boundary point in
//! closed form.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// The set of points within `radius` of the segment from `(-half_length, 0)` to
/// `(half_length, 0)`: a wall of thickness `2 radius` with half-disk ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// Half the length of the core segment (m), strictly positive.
    pub half_length: f64,
    /// Half the thickness (m), strictly positive.
    pub radius: f64,
}

impl Capsule {
    /// The point of the core segment closest to `q`.
    fn core_point(&self, q: DVec2) -> DVec2 {
        DVec2::new(q.x.clamp(-self.half_length, self.half_length), 0.0)
    }

    /// The boundary point closest to `q` (local frame).
    ///
    /// It lies on the ray from the closest core point through `q`, at `radius`. On the
    /// core itself every side is equally near; the `+y` side is taken, so the answer is
    /// deterministic.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let core = self.core_point(q);
        let offset = q - core;
        let len = offset.length();
        let direction = if len > 0.0 { offset / len } else { DVec2::Y };
        BoundaryPoint {
            point: core + direction * self.radius,
            inside: len < self.radius,
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        (q - self.core_point(q)).length_squared() < self.radius * self.radius
    }

    /// A boundary point whose outward normal has angle `beta`: on the end cap facing
    /// that way (a normal along `±y` belongs to a whole flat side; its end is returned).
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let n = DVec2::from_angle(beta);
        let end = if n.x < 0.0 {
            -self.half_length
        } else {
            self.half_length
        };
        DVec2::new(end, 0.0) + n * self.radius
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.half_length + self.radius
    }
}
