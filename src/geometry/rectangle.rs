//! Rectangle (box) obstacles: the closest boundary point in closed form.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// An axis-aligned rectangle centred at the local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rectangle {
    /// Half the side lengths along the local x and y axes (m), both strictly positive.
    pub half_extents: DVec2,
}

impl Rectangle {
    /// The boundary point closest to `q` (local frame).
    ///
    /// Outside, it is `q` clamped to the rectangle. Inside, it is the foot on the
    /// nearest side; where two sides are equally near (the diagonals of the inner
    /// medial axis) the vertical side (`x = ±hx`) is taken, so the answer is
    /// deterministic.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let h = self.half_extents;
        let a = q.abs();
        if a.x >= h.x || a.y >= h.y {
            return BoundaryPoint {
                point: q.clamp(-h, h),
                inside: false,
            };
        }
        let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
        let point = if h.x - a.x <= h.y - a.y {
            DVec2::new(sign(q.x) * h.x, q.y)
        } else {
            DVec2::new(q.x, sign(q.y) * h.y)
        };
        BoundaryPoint {
            point,
            inside: true,
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        let a = q.abs();
        a.x < self.half_extents.x && a.y < self.half_extents.y
    }

    /// A boundary point whose outward normal has angle `beta`: the corner in that
    /// direction (on a side, the normal is one of the four axis directions and every
    /// point of the side has it; the corner is one of them).
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let n = DVec2::from_angle(beta);
        let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
        DVec2::new(
            sign(n.x) * self.half_extents.x,
            sign(n.y) * self.half_extents.y,
        )
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.half_extents.length()
    }

    /// The corners, counter-clockwise from `(hx, -hy)`.
    pub fn corners(&self) -> [DVec2; 4] {
        let h = self.half_extents;
        [
            DVec2::new(h.x, -h.y),
            DVec2::new(h.x, h.y),
            DVec2::new(-h.x, h.y),
            DVec2::new(-h.x, -h.y),
        ]
    }
}
