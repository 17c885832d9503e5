//! Superellipse obstacles `|x/a|^n + |y/b|^n = 1`, n > 1: closest point by bracketed
//! root finding on the outward-normal angle.

use std::f64::consts::FRAC_PI_2;

use glam::DVec2;

use super::boundary_point::BoundaryPoint;
use super::bracketed_root::bracketed_root;

/// An axis-aligned superellipse centred at the local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipse {
    /// Semi-axes `[a, b]` (m), both strictly positive.
    pub semi_axes: DVec2,
    /// Exponent `n > 1`; the shape is strictly convex for every such `n`.
    pub exponent: f64,
}

/// Samples of the normal angle used to bracket every critical point for a query point
/// inside the shape, where the distance can have several local minima.
const INTERIOR_SAMPLES: usize = 256;

/// Width (rad) of the normal-angle bracket at which root finding stops; the boundary
/// point then moves by at most this times the largest radius of curvature.
const ROOT_TOLERANCE: f64 = 1e-14;

impl Superellipse {
    /// The boundary point closest to `q` (local frame).
    ///
    /// The boundary is parametrised by the angle `beta` of its outward normal. For `q` in
    /// the first quadrant the closest point lies on the first-quadrant arc (the shape is
    /// symmetric about both axes), where `g(beta) = (q - P(beta)) x n(beta)` vanishes
    /// exactly at the critical points of the distance. `g(0) <= 0 <= g(pi/2)`.
    ///
    /// Outside the shape `g` has exactly one root: every exterior point lies on the
    /// outward normal ray of exactly one boundary point, and the inward rays of the
    /// first-quadrant arc only reach points inside the shape. So bisection on the
    /// bracket `[0, pi/2]` cannot pick a wrong root. Inside, all sign changes on a fine
    /// grid are refined and the nearest wins.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        let y = q.abs();
        let inside = self.level(y) < 1.0;
        let beta = if inside {
            self.nearest_interior_root(y)
        } else {
            self.refine_root(y, 0.0, FRAC_PI_2)
        };
        let p = self.point_with_normal(beta);
        BoundaryPoint {
            point: DVec2::new(p.x.copysign(q.x), p.y.copysign(q.y)),
            inside,
        }
    }

    /// `|x/a|^n + |y/b|^n`: below 1 inside, 1 on the boundary.
    pub fn level(&self, q: DVec2) -> f64 {
        let z = (q / self.semi_axes).abs();
        z.x.powf(self.exponent) + z.y.powf(self.exponent)
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        self.level(q) < 1.0
    }

    /// The boundary point whose outward normal has angle `beta`, for any `beta`.
    pub fn point_with_normal(&self, beta: f64) -> DVec2 {
        let (s, c) = beta.sin_cos();
        let p = self.first_quadrant_point(c.abs(), s.abs());
        DVec2::new(p.x.copysign(c), p.y.copysign(s))
    }

    /// Radius of the smallest origin-centred disk that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        // The shape lies inside its bounding box, whose corner is the farthest point.
        self.semi_axes.length()
    }

    /// The first-quadrant boundary point with outward normal `(c, s)`, `c, s >= 0`.
    ///
    /// On the boundary, the gradient of the level function is parallel to the normal:
    /// `X^(n-1)/a ∝ c` and `Y^(n-1)/b ∝ s` with `X = x/a`, `Y = y/b`, `X^n + Y^n = 1`.
    fn first_quadrant_point(&self, c: f64, s: f64) -> DVec2 {
        let (a, b) = (self.semi_axes.x, self.semi_axes.y);
        let n = self.exponent;
        let scale = a.max(b);
        // Scaling both factors by the same constant cancels in X and Y below, and keeps
        // the power from underflowing when n is close to 1.
        let inv = 1.0 / (n - 1.0);
        let big_a = (a / scale * c).powf(inv);
        let big_b = (b / scale * s).powf(inv);
        let norm = (big_a.powf(n) + big_b.powf(n)).powf(1.0 / n);
        DVec2::new(a * big_a / norm, b * big_b / norm)
    }

    /// `g(beta)`: positive when `q` lies counter-clockwise of the normal line at `P(beta)`.
    fn normal_offset(&self, y: DVec2, beta: f64) -> f64 {
        let (s, c) = beta.sin_cos();
        let p = self.first_quadrant_point(c, s);
        (y.x - p.x) * s - (y.y - p.y) * c
    }

    /// The root of `g` on `[lo, hi]`, where `g` changes sign.
    fn refine_root(&self, y: DVec2, lo: f64, hi: f64) -> f64 {
        let g = |beta: f64| self.normal_offset(y, beta);
        bracketed_root(g, lo, hi, g(lo), g(hi), ROOT_TOLERANCE)
    }

    fn nearest_interior_root(&self, y: DVec2) -> f64 {
        let mut best = (f64::INFINITY, 0.0);
        let mut consider = |beta: f64| {
            let d = (self.point_with_normal(beta) - y).length_squared();
            if d < best.0 {
                best = (d, beta);
            }
        };
        consider(0.0);
        consider(FRAC_PI_2);
        let step = FRAC_PI_2 / INTERIOR_SAMPLES as f64;
        let mut prev = self.normal_offset(y, 0.0);
        for i in 1..=INTERIOR_SAMPLES {
            let beta = step * i as f64;
            let g = self.normal_offset(y, beta);
            if (prev < 0.0) != (g < 0.0) {
                consider(self.refine_root(y, beta - step, beta));
            }
            prev = g;
        }
        best.1
    }
}
