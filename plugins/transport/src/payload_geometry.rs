//! The payload's shape in its own frame: boundary points, rim samples, containment.

use std::f64::consts::TAU;

use glam::DVec2;
use swarmsim_api::PayloadShape;

/// Geometry of a payload shape centred on its local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadGeometry(pub PayloadShape);

impl PayloadGeometry {
    /// The boundary point on the ray from the centre at polar angle `angle` (rad).
    ///
    /// Every supported shape is star-shaped about its centre, so each ray meets the
    /// boundary exactly once.
    pub fn boundary_at_polar_angle(&self, angle: f64) -> DVec2 {
        let direction = DVec2::from_angle(angle);
        let distance = match self.0 {
            PayloadShape::Disk { radius } => radius,
            PayloadShape::Rectangle { half_extents } => {
                let tx = if direction.x == 0.0 {
                    f64::INFINITY
                } else {
                    half_extents.x / direction.x.abs()
                };
                let ty = if direction.y == 0.0 {
                    f64::INFINITY
                } else {
                    half_extents.y / direction.y.abs()
                };
                tx.min(ty)
            }
            PayloadShape::Ellipse { semi_axes } => {
                1.0 / ((direction.x / semi_axes.x).powi(2) + (direction.y / semi_axes.y).powi(2))
                    .sqrt()
            }
        };
        distance * direction
    }

    /// The largest distance of a boundary point from the centre (m).
    pub fn bounding_radius(&self) -> f64 {
        match self.0 {
            PayloadShape::Disk { radius } => radius,
            PayloadShape::Rectangle { half_extents } => half_extents.length(),
            PayloadShape::Ellipse { semi_axes } => semi_axes.max_element(),
        }
    }

    /// `true` when `local` is inside the shape or on its boundary.
    pub fn contains(&self, local: DVec2) -> bool {
        match self.0 {
            PayloadShape::Disk { radius } => local.length_squared() <= radius * radius,
            PayloadShape::Rectangle { half_extents } => {
                local.x.abs() <= half_extents.x && local.y.abs() <= half_extents.y
            }
            PayloadShape::Ellipse { semi_axes } => (local / semi_axes).length_squared() <= 1.0,
        }
    }

    /// Points around the whole boundary, counter-clockwise, no two neighbours farther
    /// apart than `spacing` (m); a rectangle's corners are among them.
    pub fn rim_samples(&self, spacing: f64) -> Vec<DVec2> {
        match self.0 {
            PayloadShape::Disk { radius } => {
                let n = (TAU * radius / spacing).ceil().max(8.0) as usize;
                (0..n)
                    .map(|k| radius * DVec2::from_angle(TAU * k as f64 / n as f64))
                    .collect()
            }
            PayloadShape::Ellipse { semi_axes } => {
                // The parametric speed is at most max(a, b), so this step bounds the chord.
                let n = (TAU * semi_axes.max_element() / spacing).ceil().max(8.0) as usize;
                (0..n)
                    .map(|k| {
                        let t = TAU * k as f64 / n as f64;
                        DVec2::new(semi_axes.x * t.cos(), semi_axes.y * t.sin())
                    })
                    .collect()
            }
            PayloadShape::Rectangle { half_extents: h } => {
                let corners = [
                    DVec2::new(h.x, -h.y),
                    DVec2::new(h.x, h.y),
                    DVec2::new(-h.x, h.y),
                    DVec2::new(-h.x, -h.y),
                ];
                let mut points = Vec::new();
                for i in 0..4 {
                    let (a, b) = (corners[i], corners[(i + 1) % 4]);
                    let n = ((b - a).length() / spacing).ceil().max(1.0) as usize;
                    points.extend((0..n).map(|k| a.lerp(b, k as f64 / n as f64)));
                }
                points
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SHAPES: [PayloadShape; 3] = [
        PayloadShape::Disk { radius: 0.5 },
        PayloadShape::Rectangle {
            half_extents: DVec2::new(0.6, 0.3),
        },
        PayloadShape::Ellipse {
            semi_axes: DVec2::new(0.7, 0.4),
        },
    ];

    #[test]
    fn polar_boundary_points_lie_on_the_boundary() {
        for shape in SHAPES {
            let g = PayloadGeometry(shape);
            for k in 0..72 {
                let angle = k as f64 * 5f64.to_radians();
                let p = g.boundary_at_polar_angle(angle);
                assert!(
                    (p.to_angle() - angle).sin().abs() < 1e-12,
                    "{shape:?} {angle}"
                );
                assert!(
                    g.contains(p * (1.0 - 1e-9)) && !g.contains(p * (1.0 + 1e-9)),
                    "{shape:?} {angle}: {p}"
                );
            }
        }
    }

    #[test]
    fn rim_samples_are_on_the_boundary_and_dense() {
        for shape in SHAPES {
            let g = PayloadGeometry(shape);
            let samples = g.rim_samples(0.005);
            for (i, p) in samples.iter().enumerate() {
                let next = samples[(i + 1) % samples.len()];
                assert!(
                    (next - *p).length() <= 0.005 + 1e-12,
                    "{shape:?}: gap at {p}"
                );
                let on_boundary = g.boundary_at_polar_angle(p.to_angle());
                assert!(
                    (on_boundary - *p).length() < 1e-12,
                    "{shape:?}: {p} vs {on_boundary}"
                );
                assert!(p.length() <= g.bounding_radius() + 1e-12);
            }
        }
    }
}
