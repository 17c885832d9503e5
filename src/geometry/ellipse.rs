//! Ellipse obstacles: the closest boundary point by Eberly's robust bisection.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// An axis-aligned ellipse `(x/a)^2 + (y/b)^2 = 1` centred at the local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// Semi-axes `[a, b]` (m), both strictly positive.
    pub semi_axes: DVec2,
}

impl Ellipse {
    /// The boundary point closest to `q` (local frame).
    ///
    /// The method is D. Eberly's, "Distance from a point to an ellipse": reflect into the
    /// first quadrant, then bisect the one root of a monotone function. It has no
    /// starting guess to get wrong and works inside, outside and on the axes.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let (a, b) = (self.semi_axes.x, self.semi_axes.y);
        let y = q.abs();
        // Eberly's derivation needs the major axis first.
        let (point, inside) = if a >= b {
            let (x0, x1, inside) = first_quadrant(a, b, y.x, y.y);
            (DVec2::new(x0, x1), inside)
        } else {
            let (x1, x0, inside) = first_quadrant(b, a, y.y, y.x);
            (DVec2::new(x0, x1), inside)
        };
        BoundaryPoint {
            point: DVec2::new(point.x.copysign(q.x), point.y.copysign(q.y)),
            inside,
        }
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        let z = q / self.semi_axes;
        z.length_squared() < 1.0
    }

    /// The boundary point whose outward normal has angle `beta`.
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let (a, b) = (self.semi_axes.x, self.semi_axes.y);
        let (s, c) = beta.sin_cos();
        let denom = ((a * c).powi(2) + (b * s).powi(2)).sqrt();
        DVec2::new(a * a * c / denom, b * b * s / denom)
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.semi_axes.max_element()
    }
}

/// Closest point for `e0 >= e1 > 0` and `y0, y1 >= 0`; returns `(x0, x1, inside)`.
fn first_quadrant(e0: f64, e1: f64, y0: f64, y1: f64) -> (f64, f64, bool) {
    let z0 = y0 / e0;
    let z1 = y1 / e1;
    let g = z0 * z0 + z1 * z1 - 1.0;
    let inside = g < 0.0;
    if y1 > 0.0 {
        if y0 > 0.0 {
            if g == 0.0 {
                return (y0, y1, false);
            }
            let r0 = (e0 / e1) * (e0 / e1);
            let sbar = root(r0, z0, z1, g);
            (r0 * y0 / (sbar + r0), y1 / (sbar + 1.0), inside)
        } else {
            (0.0, e1, inside)
        }
    } else {
        let numer0 = e0 * y0;
        let denom0 = e0 * e0 - e1 * e1;
        if numer0 < denom0 {
            let xde0 = numer0 / denom0;
            (e0 * xde0, e1 * (1.0 - xde0 * xde0).max(0.0).sqrt(), inside)
        } else {
            (e0, 0.0, inside)
        }
    }
}

/// The unique root `s` of `(r0 z0/(s + r0))^2 + (z1/(s + 1))^2 - 1` by bisection.
fn root(r0: f64, z0: f64, z1: f64, g: f64) -> f64 {
    let n0 = r0 * z0;
    let mut s0 = z1 - 1.0;
    let mut s1 = if g < 0.0 { 0.0 } else { n0.hypot(z1) - 1.0 };
    let mut s = 0.0;
    // Bisection halves the bracket each pass; 1100 passes exhaust every f64 bracket.
    for _ in 0..1100 {
        s = 0.5 * (s0 + s1);
        if s == s0 || s == s1 {
            break;
        }
        let ratio0 = n0 / (s + r0);
        let ratio1 = z1 / (s + 1.0);
        let gs = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
        if gs > 0.0 {
            s0 = s;
        } else if gs < 0.0 {
            s1 = s;
        } else {
            break;
        }
    }
    s
}
