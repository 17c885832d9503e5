//! Superellipse obstacles `|x/a|^n + |y/b|^n = 1`, n > 1: closest point by safeguarded
//! Newton iteration on a graph parametrisation of each half of the first-quadrant arc.

use glam::DVec2;

use super::boundary_point::BoundaryPoint;

/// An axis-aligned superellipse centred at the local origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipse {
    /// Semi-axes `[a, b]` (m), both strictly positive.
    pub semi_axes: DVec2,
    /// Exponent `n > 1`; the shape is strictly convex for every such `n`.
    pub exponent: f64,
}

/// Samples per half-arc used to bracket every critical point for a query point inside
/// the shape, where the distance can have several local minima.
const INTERIOR_SAMPLES: usize = 128;

/// Newton stops once its next step is below this (in the half-arc parameter, which
/// spans at most `[0, 1]`) and takes it. Convergence is quadratic there, so the error
/// left is of the order of the step squared; where it is not (a double root), the step
/// still bounds the error.
const STEP_TOLERANCE: f64 = 1e-9;

/// Iteration cap of the safeguarded Newton method; bisection alone needs about 30
/// passes to reach [`STEP_TOLERANCE`], so the cap only guards against a NaN.
const MAX_ITERATIONS: usize = 100;

impl Superellipse {
    /// The boundary point closest to `q` (local frame).
    ///
    /// For `q` in the first quadrant the closest point lies on the first-quadrant arc
    /// (the shape is symmetric about both axes). That arc is split where `|x/a| = |y/b|`
    /// into two halves, each the graph of a function of one normalised coordinate: near
    /// the x axis `x/a = (1 - (y/b)^n)^(1/n)` with `|d(x/a)/d(y/b)| <= 1`, and the same with
    /// the axes swapped near the y axis. A parameter that moves the point at a bounded
    /// rate resolves the flat sides of a boxy shape (`n > 2`), where the outward-normal
    /// angle hardly changes over a long stretch of boundary. For `n < 2` the parameter is
    /// `(y/b)^(n-1)` instead, which tracks the normal near the sharply curved axis ends.
    ///
    /// The critical points of the distance are the roots of `(q - P) . P'`. Outside
    /// the shape there is exactly one on the first-quadrant arc: every exterior point lies
    /// on the outward normal ray of exactly one boundary point, and the inward normal rays
    /// of that arc reach no exterior point of the first quadrant (the level function grows
    /// with `|x|` and `|y|`). The sign at the split point picks the half, and safeguarded
    /// Newton finds the root. Inside, all sign changes on a grid are refined and the
    /// nearest wins.
    pub fn closest_point(&self, q: DVec2) -> BoundaryPoint {
        self.closest_point_within(q, f64::INFINITY)
            .expect("every point is within an infinite reach")
    }

    /// [`Superellipse::closest_point`], or `None` when `q` lies outside and provably
    /// farther than `reach` from the boundary; then the iteration is skipped. The point
    /// returned is bit for bit the one `closest_point` returns.
    ///
    /// The bound: the level function's n-th root `g` is a norm of `(x/a, y/b)`, so for
    /// the closest boundary point `P` (where `g(P) = 1`) the triangle inequality gives
    /// `g(q) <= 1 + g(q - P)`, and `g(v) <= |v| / (min(a, b) k)` with `k = 1` for
    /// `n >= 2` (the n-norm is at most the 2-norm) and `k = 2^(1/2 - 1/n) >= 1/sqrt(2)`
    /// below. Hence `|q - P| >= (g(q) - 1) min(a, b) k`. Callers leave a margin for the
    /// rounding of `g`.
    pub fn closest_point_within(&self, q: DVec2, reach: f64) -> Option<BoundaryPoint> {
        let y = q.abs();
        let exponent = Exponent::new(self.exponent);
        let z = y / self.semi_axes;
        let norm = exponent.norm(z);
        let inside = norm < 1.0;
        if !inside {
            let k = if self.exponent >= 2.0 {
                1.0
            } else {
                std::f64::consts::FRAC_1_SQRT_2
            };
            if (norm - 1.0) * (self.semi_axes.min_element() * k) > reach {
                return None;
            }
        }
        let p = if inside {
            self.nearest_interior_point(y, exponent)
        } else {
            // The boundary point on the ray through q, in normalised coordinates.
            self.nearest_exterior_point(y, exponent, z / norm)
        };
        Some(BoundaryPoint {
            point: DVec2::new(p.x.copysign(q.x), p.y.copysign(q.y)),
            inside,
        })
    }

    /// `|x/a|^n + |y/b|^n`: below 1 inside, 1 on the boundary.
    pub fn level(&self, q: DVec2) -> f64 {
        let z = (q / self.semi_axes).abs();
        z.x.powf(self.exponent) + z.y.powf(self.exponent)
    }

    /// `true` when `q` lies strictly inside.
    pub fn contains(&self, q: DVec2) -> bool {
        // The same arithmetic as `closest_point`, so both agree on points within rounding
        // of the boundary.
        Exponent::new(self.exponent).norm((q / self.semi_axes).abs()) < 1.0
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

    /// The two halves of the first-quadrant arc, for a first-quadrant query `y`: the one
    /// next to the x axis, then the one next to the y axis.
    fn halves(&self, y: DVec2, exponent: Exponent) -> [HalfArc; 2] {
        let (a, b) = (self.semi_axes.x, self.semi_axes.y);
        [
            HalfArc::new(a, b, y, exponent, false),
            HalfArc::new(b, a, y, exponent, true),
        ]
    }

    fn nearest_exterior_point(&self, y: DVec2, exponent: Exponent, radial: DVec2) -> DVec2 {
        let [near_x, near_y] = self.halves(y, exponent);
        // At the split point both halves have slope -1, so this is the sign of the
        // near-x half's residual there; the near-y half's is its negative.
        let at_split = near_x.residual_at_split();
        if at_split == 0.0 {
            return near_x.point(near_x.u_split);
        }
        let (arc, radial_y) = if at_split < 0.0 {
            (near_x, radial.y)
        } else {
            (near_y, radial.x)
        };
        if arc.axis_residual() == 0.0 {
            return arc.point(0.0);
        }
        let start = arc.parameter_of(radial_y.min(arc.exponent.split));
        arc.frame_point(arc.root(0.0, arc.u_split, false, start))
    }

    fn nearest_interior_point(&self, y: DVec2, exponent: Exponent) -> DVec2 {
        let mut best = (f64::INFINITY, DVec2::ZERO);
        let mut consider = |p: DVec2| {
            let d = (p - y).length_squared();
            if d < best.0 {
                best = (d, p);
            }
        };
        for arc in self.halves(y, exponent) {
            consider(arc.point(0.0));
            let step = arc.u_split / INTERIOR_SAMPLES as f64;
            // On the axis (`f(0) = 0`) the axis point is critical by symmetry; the slope
            // there tells whether the distance first falls, so that a minimum follows
            // before the next sign change.
            let axis = arc.residual(0.0);
            let mut prev = (0.0, if axis.f == 0.0 { axis.df } else { axis.f });
            for i in 1..=INTERIOR_SAMPLES {
                // The last sample is the split point itself, exactly.
                let u = if i == INTERIOR_SAMPLES {
                    arc.u_split
                } else {
                    step * i as f64
                };
                let f = arc.residual(u).f;
                if f == 0.0 {
                    consider(arc.point(u));
                } else if prev.1 != 0.0 && (prev.1 < 0.0) != (f < 0.0) {
                    let root = arc.root(prev.0, u, prev.1 < 0.0, 0.5 * (prev.0 + u));
                    consider(arc.frame_point(root));
                }
                prev = (u, f);
            }
        }
        best.1
    }
}

/// Powers with the exponent `n`, with fast paths for the exponents scenario files
/// usually give (integers, `n = 2, 4` for roots, `1/(n-1)` an integer as for
/// `n = 1.5`), where `exp` and `ln` would dominate.
#[derive(Clone, Copy, Debug)]
struct Exponent {
    n: f64,
    /// `n - 1`.
    p: f64,
    inv_n: f64,
    inv_p: f64,
    /// `n - 1` when it is a small integer.
    integer_p: Option<i32>,
    /// `1/(n - 1)` when it is a small integer.
    integer_inv_p: Option<i32>,
    /// `2^(-1/n)`: `X = Y` where the first-quadrant arc is split.
    split: f64,
    /// `split^(n-1)`, the split point's parameter for `n < 2`; not computed (NaN) for
    /// larger `n`, where the parameter is `Y` and this is never read.
    split_p: f64,
}

impl Exponent {
    fn new(n: f64) -> Self {
        let p = n - 1.0;
        let inv_n = 1.0 / n;
        let inv_p = 1.0 / p;
        let small_integer = |x: f64| (x.fract() == 0.0 && x <= 16.0).then_some(x as i32);
        Self {
            n,
            p,
            inv_n,
            inv_p,
            integer_p: small_integer(p),
            integer_inv_p: small_integer(inv_p),
            split: (-inv_n).exp2(),
            split_p: if n < 2.0 {
                (-p * inv_n).exp2()
            } else {
                f64::NAN
            },
        }
    }

    /// `(z.x^n + z.y^n)^(1/n)` for `z >= 0`: the level function's n-th root.
    fn norm(&self, z: DVec2) -> f64 {
        // Factored by the larger coordinate, so the powers cannot overflow.
        let big = z.max_element();
        if big == 0.0 {
            return 0.0;
        }
        let ratio = z.min_element() / big;
        big * self.root_n(1.0 + ratio * self.pow_p(ratio))
    }

    /// `y^(n-1)` for `y >= 0`.
    fn pow_p(&self, y: f64) -> f64 {
        match self.integer_p {
            Some(k) => y.powi(k),
            None => (self.p * y.ln()).exp(),
        }
    }

    /// `x^(1/n)` for `x >= 0`.
    fn root_n(&self, x: f64) -> f64 {
        if self.n == 2.0 {
            x.sqrt()
        } else if self.n == 4.0 {
            x.sqrt().sqrt()
        } else {
            (x.ln() * self.inv_n).exp()
        }
    }

    /// `u^(1/(n-1))` for `u >= 0`.
    fn root_p(&self, u: f64) -> f64 {
        match self.integer_inv_p {
            Some(k) => u.powi(k),
            None => (u.ln() * self.inv_p).exp(),
        }
    }
}

/// One half of the first-quadrant arc, written as if it were the half next to the x
/// axis: `X = (1 - Y^n)^(1/n)` for `0 <= Y <= 2^(-1/n)`, with `X = x/a`, `Y = y/b`. The
/// half next to the y axis is the same with `a, b` and the query's coordinates swapped.
#[derive(Clone, Copy, Debug)]
struct HalfArc {
    a: f64,
    b: f64,
    qx: f64,
    qy: f64,
    exponent: Exponent,
    /// The parameter is `u = Y^(n-1)` (for `n < 2`) rather than `u = Y`.
    slope_parameter: bool,
    /// Built with the axes swapped: the half next to the y axis.
    swapped: bool,
    /// The parameter at the split point.
    u_split: f64,
}

/// A point of a [`HalfArc`] and the powers its residual needs.
#[derive(Clone, Copy, Debug)]
struct ArcPoint {
    /// `X = x/a`.
    big_x: f64,
    /// `Y = y/b`.
    big_y: f64,
    /// `Y^(n-1)`.
    y_p: f64,
}

/// The residual of a [`HalfArc`] at one parameter, with what a last small step needs.
#[derive(Clone, Copy, Debug)]
struct Residual {
    /// `f(u)`.
    f: f64,
    /// `df/du`.
    df: f64,
    /// The point at `u`.
    at: ArcPoint,
    /// `dY/du`.
    dy_du: f64,
    /// `dX/dY`.
    dx_dy: f64,
}

impl HalfArc {
    fn new(a: f64, b: f64, q: DVec2, exponent: Exponent, swapped: bool) -> Self {
        let slope_parameter = exponent.n < 2.0;
        let (qx, qy) = if swapped { (q.y, q.x) } else { (q.x, q.y) };
        Self {
            a,
            b,
            qx,
            qy,
            exponent,
            slope_parameter,
            swapped,
            u_split: if slope_parameter {
                exponent.split_p
            } else {
                exponent.split
            },
        }
    }

    /// The parameter of the point with `Y = big_y`.
    fn parameter_of(&self, big_y: f64) -> f64 {
        if self.slope_parameter {
            self.exponent.pow_p(big_y)
        } else {
            big_y
        }
    }

    fn at(&self, u: f64) -> ArcPoint {
        let (big_y, y_p) = if self.slope_parameter {
            (self.exponent.root_p(u), u)
        } else {
            (u, self.exponent.pow_p(u))
        };
        let big_x = self.exponent.root_n((1.0 - big_y * y_p).max(0.0));
        ArcPoint { big_x, big_y, y_p }
    }

    /// The point at parameter `u`, in the unswapped first-quadrant frame.
    fn point(&self, u: f64) -> DVec2 {
        self.frame_point(self.at(u))
    }

    /// The point `at` in the unswapped first-quadrant frame.
    fn frame_point(&self, at: ArcPoint) -> DVec2 {
        let (x, y) = (self.a * at.big_x, self.b * at.big_y);
        if self.swapped {
            DVec2::new(y, x)
        } else {
            DVec2::new(x, y)
        }
    }

    /// `f(u) = (q - P) . dP/dY` and `df/du`. `f` is positive where moving away from
    /// the axis brings `P` closer to `q`.
    fn residual(&self, u: f64) -> Residual {
        let ArcPoint { big_x, big_y, y_p } = self.at(u);
        let (a, b, p) = (self.a, self.b, self.exponent.p);
        // X^n = 1 - Y^n, so X^(n-1) and X^(1-2n) need no further powers.
        let x_n = 1.0 - big_y * y_p;
        let inv_x_n = 1.0 / x_n;
        let dx = -y_p * big_x * inv_x_n;
        let rx = self.qx - a * big_x;
        let ry = self.qy - b * big_y;
        let f = rx * a * dx + ry * b;
        // X'' = -(n-1) Y^(n-2) X^(1-2n); with dY/du folded in, it stays finite at Y = 0.
        let x_1_2n = big_x * inv_x_n * inv_x_n;
        let (dy_du, ddx_dy_du) = if self.slope_parameter {
            let dy_du = if u > 0.0 { big_y / (p * u) } else { 0.0 };
            (dy_du, -x_1_2n)
        } else {
            let y_pm1 = if big_y > 0.0 {
                y_p / big_y
            } else if p == 1.0 {
                1.0
            } else {
                0.0
            };
            (1.0, -p * y_pm1 * x_1_2n)
        };
        let df = -(a * a * dx * dx + b * b) * dy_du + rx * a * ddx_dy_du;
        Residual {
            f,
            df,
            at: ArcPoint { big_x, big_y, y_p },
            dy_du,
            dx_dy: dx,
        }
    }

    /// `f` at the axis end `Y = 0`, where `dP/dY = (0, b)`.
    fn axis_residual(&self) -> f64 {
        self.qy * self.b
    }

    /// The sign of `f` at the split point, where `dP/dY = (-a, b)`.
    fn residual_at_split(&self) -> f64 {
        let m = self.exponent.split;
        (self.qy - self.b * m) * self.b - (self.qx - self.a * m) * self.a
    }

    /// A root of `f` in `[lo, hi]`, where `f` changes sign (`rising` when `f(lo) < 0`),
    /// from `start`.
    ///
    /// Newton's method with a bracket (as in Numerical Recipes' `rtsafe`): a step that
    /// would leave the bracket, or fails to halve the step before last, is replaced by
    /// bisection, so it converges whatever the shape of `f`.
    fn root(&self, mut lo: f64, mut hi: f64, rising: bool, start: f64) -> ArcPoint {
        let mut u = if start > lo && start < hi {
            start
        } else {
            0.5 * (lo + hi)
        };
        let mut step_before = hi - lo;
        let mut step = step_before;
        for _ in 0..MAX_ITERATIONS {
            let Residual {
                f,
                df,
                at,
                dy_du,
                dx_dy,
            } = self.residual(u);
            if f == 0.0 {
                return at;
            }
            if (f < 0.0) == rising {
                lo = u;
            } else {
                hi = u;
            }
            let newton = u - f / df;
            if (f / df).abs() < STEP_TOLERANCE {
                // Within tolerance of `u`, which is in the bracket; the clamp keeps it
                // there when `df` is tiny and of the wrong sign. So small a step moves
                // the point to first order, off the curve by its square: rounding.
                let dy = dy_du * (newton.clamp(lo, hi) - u);
                return ArcPoint {
                    big_x: at.big_x + dx_dy * dy,
                    big_y: at.big_y + dy,
                    y_p: at.y_p,
                };
            }
            let in_bracket = newton > lo && newton < hi;
            if !in_bracket || (2.0 * f).abs() > (step_before * df).abs() {
                step_before = step;
                step = 0.5 * (hi - lo);
                u = lo + step;
            } else {
                step_before = step;
                step = f / df;
                u = newton;
            }
            if step.abs() < STEP_TOLERANCE {
                break;
            }
        }
        self.at(u)
    }
}
