//! Shape checks: flat stretches (not strictly convex at the simulator's resolution) and
//! degenerate curvature of superellipses.

use std::f64::consts::FRAC_PI_2;

use crate::geometry::{Obstacle, Shape};

use crate::model::{CheckWarning, WarningKind};

/// A boundary that stays within this distance of a straight line (m) is flat for every
/// purpose of the simulator: it is far below the contact polygons' tolerance.
pub const FLATNESS_TOLERANCE: f64 = 1e-6;

/// The length of the longest boundary stretch of `obstacle` that lies within
/// [`FLATNESS_TOLERANCE`] of its tangent line (m).
///
/// Where the boundary bends with radius of curvature `rho`, it leaves its tangent line
/// by `tol` after `sqrt(2 rho tol)` on either side. A superellipse
/// `|x/a|^n + |y/b|^n = 1` with `n > 2` has zero curvature at its axis vertices: near
/// `(a, 0)` it leaves the tangent `x = a` by `(a/n) |y/b|^n`, so the flat stretch there
/// is `2 b (n tol / a)^(1/n)`. With `n < 2` it is flattest between the vertices, where
/// `rho` is found by sampling (`rho = |dP/d beta|` in the normal angle `beta`).
pub fn flat_length(obstacle: &Obstacle) -> f64 {
    let tol = FLATNESS_TOLERANCE;
    let bending = |rho: f64| 2.0 * (2.0 * rho * tol).sqrt();
    match &obstacle.shape {
        Shape::Circle(c) => bending(c.radius),
        // Flat sides: the whole longest side is straight.
        Shape::Rectangle(r) => 2.0 * r.half_extents.max_element(),
        Shape::Capsule(c) => 2.0 * c.half_length,
        Shape::Polygon(p) => p.longest_edge(),
        Shape::Ellipse(e) => {
            let (a, b) = (e.semi_axes.x, e.semi_axes.y);
            bending((a * a / b).max(b * b / a))
        }
        Shape::Superellipse(s) => {
            let (a, b, n) = (s.semi_axes.x, s.semi_axes.y, s.exponent);
            if n > 2.0 {
                let at_x_vertex = 2.0 * b * (n * tol / a).powf(1.0 / n);
                let at_y_vertex = 2.0 * a * (n * tol / b).powf(1.0 / n);
                return at_x_vertex.max(at_y_vertex);
            }
            let samples = 2048;
            let h = FRAC_PI_2 / samples as f64;
            let rho_max = (1..samples)
                .map(|i| {
                    let beta = h * i as f64;
                    let step = 1e-4 * h;
                    (s.point_with_normal(beta + step) - s.point_with_normal(beta - step)).length()
                        / (2.0 * step)
                })
                .fold(0.0, f64::max);
            bending(rho_max)
        }
    }
}

/// Warnings for obstacle `index`, given the robot radius `r`.
///
/// A flat stretch at least as long as the robot's diameter counts as not strictly
/// convex: a robot resting against it head-on has a whole segment of nearly equal
/// equilibria instead of the isolated saddle of Theorem 4.5, so nothing pushes it off.
pub fn shape_warnings(index: usize, obstacle: &Obstacle, r: f64) -> Vec<CheckWarning> {
    let mut warnings = Vec::new();
    let flat = flat_length(obstacle);
    if flat >= 2.0 * r {
        warnings.push(CheckWarning::new(
            WarningKind::NotStrictlyConvex,
            format!(
                "obstacle {index} ({}) is flat to within {FLATNESS_TOLERANCE:e} m over {flat:.3} m, at least the robot's diameter {:.3} m: the saddle of Theorem 4.5 degenerates into a segment of near-equilibria",
                obstacle.shape.kind(),
                2.0 * r
            ),
        ));
    }
    let corners = match &obstacle.shape {
        Shape::Rectangle(_) => Some("4 corners"),
        Shape::Polygon(p) => Some(if p.vertices().len() == 3 {
            "3 corners"
        } else {
            "corners"
        }),
        Shape::Circle(_) | Shape::Ellipse(_) | Shape::Superellipse(_) | Shape::Capsule(_) => None,
    };
    if let Some(corners) = corners {
        warnings.push(CheckWarning::new(
            WarningKind::DegenerateCurvature,
            format!(
                "obstacle {index} ({}) has {corners} (infinite curvature); the paper assumes a twice differentiable boundary (Problem 2.3, Eq. 20). The closest point is still exact and continuous outside the obstacle",
                obstacle.shape.kind()
            ),
        ));
    }
    if let Shape::Capsule(_) = &obstacle.shape {
        warnings.push(CheckWarning::new(
            WarningKind::DegenerateCurvature,
            format!(
                "obstacle {index} (segment) has a curvature that jumps from 0 to 1/radius where its flat sides meet its round ends; the paper assumes a twice differentiable boundary (Problem 2.3, Eq. 20)"
            ),
        ));
    }
    if let Shape::Superellipse(s) = &obstacle.shape
        && s.exponent != 2.0
    {
        let (what, why) = if s.exponent > 2.0 {
            (
                "zero curvature (infinite radius of curvature)",
                "finite radius of curvature",
            )
        } else {
            (
                "infinite curvature (zero radius of curvature)",
                "twice differentiable boundary",
            )
        };
        warnings.push(CheckWarning::new(
            WarningKind::DegenerateCurvature,
            format!(
                "obstacle {index} (superellipse, exponent {}) has {what} at its four axis vertices; the paper assumes a {why} (Problem 2.3, Eq. 20)",
                s.exponent
            ),
        ));
    }
    warnings
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Ellipse, Superellipse};
    use glam::DVec2;

    fn superellipse(n: f64) -> Obstacle {
        Obstacle::new(
            Shape::Superellipse(Superellipse {
                semi_axes: DVec2::new(1.0, 0.5),
                exponent: n,
            }),
            DVec2::ZERO,
            0.0,
        )
    }

    #[test]
    fn flat_length_matches_the_boundary() {
        // Walk the superellipse's boundary away from each axis vertex until it leaves
        // the vertex's tangent line by the tolerance; the longer stretch is the answer.
        let o = superellipse(6.0);
        let n = 6.0f64;
        let stretch = |along: f64, across: f64| {
            let mut t = 0.0;
            while across - across * (1.0 - (t / along).powf(n)).powf(1.0 / n) < FLATNESS_TOLERANCE {
                t += 1e-5;
            }
            2.0 * t
        };
        let walked = stretch(0.5, 1.0).max(stretch(1.0, 0.5));
        let predicted = flat_length(&o);
        assert!(
            (walked - predicted).abs() < 0.01 * predicted,
            "{walked} vs {predicted}"
        );
    }

    #[test]
    fn boxes_warn_and_ellipses_do_not() {
        assert!(
            shape_warnings(0, &superellipse(20.0), 0.1)
                .iter()
                .any(|w| w.kind == WarningKind::NotStrictlyConvex)
        );
        let e = Obstacle::new(
            Shape::Ellipse(Ellipse {
                semi_axes: DVec2::new(1.0, 0.5),
            }),
            DVec2::ZERO,
            0.0,
        );
        assert!(shape_warnings(0, &e, 0.1).is_empty());
        let w = shape_warnings(0, &superellipse(4.0), 0.1);
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].kind, WarningKind::DegenerateCurvature);
        assert!(shape_warnings(0, &superellipse(2.0), 0.1).is_empty());
        // Close to n = 1 the superellipse is nearly a diamond with straight sides.
        assert!(
            shape_warnings(0, &superellipse(1.001), 0.1)
                .iter()
                .any(|w| w.kind == WarningKind::NotStrictlyConvex)
        );
        assert!(
            !shape_warnings(0, &superellipse(1.5), 0.1)
                .iter()
                .any(|w| w.kind == WarningKind::NotStrictlyConvex)
        );
    }
}
