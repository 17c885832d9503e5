//! Ellipse obstacles: the closest boundary point by Eberly's reduction to one monotone
//! root, found by Newton's method.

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
    /// first quadrant, then find the one root of a monotone convex function, where
    /// Newton's method cannot go astray. It works inside, outside and on the axes.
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
            // r0 - 1 without cancellation, for near-circles.
            let shift = (e0 - e1) * (e0 + e1) / (e1 * e1);
            let t = root(r0 * z0, shift, z1, g);
            (r0 * y0 / (t + shift), y1 / t, inside)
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

/// The unique root `t` of `F(t) = (r0 z0/(t + shift))^2 + (z1/t)^2 - 1`, where
/// `shift = r0 - 1 >= 0`.
///
/// This is Eberly's function of `s = t - 1`, moved so the unknown is its distance from
/// the pole: near the major axis the root is of the order of `z1`, which `s` near -1
/// could not hold to more than a few digits, and the point's `x1 = y1/t` would be off
/// the boundary.
///
/// Eberly bisects `[z1, t1]`; Newton's method is much faster and just as safe here: `F`
/// is decreasing and convex on `t > 0`, so a Newton step from any point lands at or left
/// of the root, and from the left the iterates rise monotonically to it. One step from
/// the right end of the bracket gives a start far closer than its left end.
fn root(n0: f64, shift: f64, z1: f64, g: f64) -> f64 {
    let f_and_slope = |t: f64| {
        let ratio0 = n0 / (t + shift);
        let ratio1 = z1 / t;
        let f = ratio0 * ratio0 + ratio1 * ratio1 - 1.0;
        let slope = -2.0 * (ratio0 * ratio0 / (t + shift) + ratio1 * ratio1 / t);
        (f, slope)
    };
    let t0 = z1;
    let t1 = if g < 0.0 { 1.0 } else { n0.hypot(z1) };
    let (f1, slope1) = f_and_slope(t1);
    if f1 == 0.0 {
        return t1;
    }
    let mut t = (t1 - f1 / slope1).max(t0);
    // Quadratic convergence: a few passes from this start; the cap only guards the
    // monotone phase far from the root, where each step still grows `t` by half.
    for _ in 0..200 {
        let (f, slope) = f_and_slope(t);
        let step = -f / slope;
        if step.is_nan() || step <= 0.0 {
            // At the root to rounding (or just past it, which convexity rules out
            // except by rounding).
            break;
        }
        let next = t + step;
        if next == t || step <= NEWTON_STEP_TOLERANCE * t {
            t = next;
            break;
        }
        t = next;
    }
    t
}

/// Relative step at which Newton stops; the next error is then of the order of its
/// square.
const NEWTON_STEP_TOLERANCE: f64 = 1e-10;
