//! Boundary-to-boundary gaps between obstacles (Assumption 2.4): closed form for two
//! circles, one exact projection for a circle and any shape, a boundary search otherwise.

use std::f64::consts::TAU;

use glam::DVec2;
use serde::Serialize;

use crate::geometry::{Obstacle, ObstacleIndex, Shape};

/// The stated accuracy of a numerically computed gap (m).
///
/// The boundary search samples [`BOUNDARY_SAMPLES`] normal angles, then narrows every
/// local minimum of the sampled distance to a bracket of [`ANGLE_TOLERANCE`] rad. At a
/// minimum the distance is stationary, so the angle error enters quadratically and the
/// result is as accurate as the exact projection it calls (about 1e-12 m). The search
/// runs from each shape onto the other and the two answers must agree to this
/// tolerance; the tests check it against closed forms.
pub const GAP_TOLERANCE: f64 = 1e-9;

/// Normal angles sampled on the boundary searched over.
pub const BOUNDARY_SAMPLES: usize = 720;

/// Width (rad) of the bracket at which a golden-section refinement stops.
pub const ANGLE_TOLERANCE: f64 = 1e-13;

/// How a gap was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum GapMethod {
    /// Two circles: centre distance minus both radii.
    ClosedForm,
    /// A circle and another shape: the exact projection of the circle's centre.
    Projection,
    /// Two non-circular shapes: the boundary search of [`boundary_gap`].
    BoundarySearch,
    /// Two shapes with flat sides (boxes, polygons, segments): exact, from the vertices
    /// of their cores ([`core_gap`]).
    Vertices,
}

/// The gap between two obstacles and where it is attained.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ObstacleGap {
    /// Index of the first obstacle (the smaller one).
    pub a: u32,
    /// Index of the second obstacle.
    pub b: u32,
    /// Smallest boundary-to-boundary distance (m); negative when the two overlap.
    pub gap: f64,
    /// The closest point on obstacle `a`.
    #[serde(skip)]
    pub point_a: DVec2,
    /// The closest point on obstacle `b`.
    #[serde(skip)]
    pub point_b: DVec2,
    /// How it was computed.
    pub method: GapMethod,
}

/// The gap between obstacles `a` and `b` (indices `ia`, `ib`).
pub fn obstacle_gap(ia: u32, a: &Obstacle, ib: u32, b: &Obstacle) -> ObstacleGap {
    let make = |gap, point_a, point_b, method| ObstacleGap {
        a: ia,
        b: ib,
        gap,
        point_a,
        point_b,
        method,
    };
    match (&a.shape, &b.shape) {
        (Shape::Circle(ca), Shape::Circle(cb)) => {
            let axis = (b.center - a.center).normalize_or(DVec2::X);
            make(
                (b.center - a.center).length() - ca.radius - cb.radius,
                a.center + axis * ca.radius,
                b.center - axis * cb.radius,
                GapMethod::ClosedForm,
            )
        }
        (Shape::Circle(c), _) => {
            let (gap, on_circle, on_other) = circle_gap(a.center, c.radius, b);
            make(gap, on_circle, on_other, GapMethod::Projection)
        }
        (_, Shape::Circle(c)) => {
            let (gap, on_circle, on_other) = circle_gap(b.center, c.radius, a);
            make(gap, on_other, on_circle, GapMethod::Projection)
        }
        _ if a.polygonal_core().is_some() && b.polygonal_core().is_some() => {
            let (gap, pa, pb) = core_gap(a, b);
            make(gap, pa, pb, GapMethod::Vertices)
        }
        _ => {
            let (gap_ab, pa, pb) = boundary_gap(a, b);
            let (gap_ba, qb, qa) = boundary_gap(b, a);
            if gap_ab <= gap_ba {
                make(gap_ab, pa, pb, GapMethod::BoundarySearch)
            } else {
                make(gap_ba, qa, qb, GapMethod::BoundarySearch)
            }
        }
    }
}

/// Gap between the circle `(center, radius)` and `other`, with the closest points.
fn circle_gap(center: DVec2, radius: f64, other: &Obstacle) -> (f64, DVec2, DVec2) {
    let projection = other.project(center);
    let toward = (projection.point - center).normalize_or(DVec2::X);
    // Inside `other` the projection points outward, away from the circle's centre.
    let toward = if projection.signed_distance < 0.0 {
        -toward
    } else {
        toward
    };
    (
        projection.signed_distance - radius,
        center + toward * radius,
        projection.point,
    )
}

/// The gap between two shapes with flat sides, with the closest points.
///
/// Each is a convex core (polygon or segment) grown by a rounding radius. Two disjoint
/// convex polygons are closest at a vertex of one of them, so the smallest distance from
/// any core vertex to the other core, minus both roundings, is the exact gap. When the
/// shapes overlap, the result is negative (a vertex of one is inside the other), a lower
/// bound on neither the depth nor its sign beyond "they overlap".
pub fn core_gap(a: &Obstacle, b: &Obstacle) -> (f64, DVec2, DVec2) {
    let ((core_a, round_a), (core_b, round_b)) = (
        a.polygonal_core().expect("a has flat sides"),
        b.polygonal_core().expect("b has flat sides"),
    );
    let mut best = (f64::INFINITY, DVec2::ZERO, DVec2::ZERO);
    for (from, onto, flip) in [(&core_a, &core_b, false), (&core_b, &core_a, true)] {
        for &v in from {
            let (distance, foot) = distance_to_core(v, onto);
            if distance < best.0 {
                best = if flip {
                    (distance, foot, v)
                } else {
                    (distance, v, foot)
                };
            }
        }
    }
    let (distance, on_a, on_b) = best;
    // Move the core points out to the rounded boundaries along the line joining them.
    let axis = (on_b - on_a).normalize_or(DVec2::X);
    (
        distance - round_a - round_b,
        on_a + axis * round_a,
        on_b - axis * round_b,
    )
}

/// Signed distance from `q` to the convex hull of `core` (a segment or a convex polygon,
/// counter-clockwise), negative inside, with the closest point of the hull's boundary.
fn distance_to_core(q: DVec2, core: &[DVec2]) -> (f64, DVec2) {
    let n = core.len();
    let mut best = (f64::INFINITY, core[0]);
    let mut inside = n >= 3;
    for i in 0..n {
        let (a, b) = (core[i], core[(i + 1) % n]);
        let edge = b - a;
        let along = (q - a).dot(edge) / edge.length_squared();
        let foot = a + edge * along.clamp(0.0, 1.0);
        let d = q.distance(foot);
        if d < best.0 {
            best = (d, foot);
        }
        inside &= edge.perp_dot(q - a) > 0.0;
    }
    if inside { (-best.0, best.1) } else { best }
}

/// The smallest signed distance from a boundary point of `from` to `to`, with the point
/// on `from` and its projection on `to`.
///
/// The boundary of `from` is parametrised by the angle of its outward normal, which
/// every shape provides. For disjoint shapes the minimum over the boundary of `from` is
/// the distance between the two sets.
pub fn boundary_gap(from: &Obstacle, to: &Obstacle) -> (f64, DVec2, DVec2) {
    let distance = |beta: f64| to.project(from.point_with_normal(beta)).signed_distance;
    let step = TAU / BOUNDARY_SAMPLES as f64;
    let samples: Vec<f64> = (0..BOUNDARY_SAMPLES)
        .map(|i| distance(step * i as f64))
        .collect();
    let mut best = (f64::INFINITY, 0.0);
    for i in 0..BOUNDARY_SAMPLES {
        let prev = samples[(i + BOUNDARY_SAMPLES - 1) % BOUNDARY_SAMPLES];
        let next = samples[(i + 1) % BOUNDARY_SAMPLES];
        if samples[i] <= prev && samples[i] <= next {
            let beta = step * i as f64;
            let refined = golden_section_minimum(&distance, beta - step, beta + step);
            let value = distance(refined).min(samples[i]);
            let at = if value == samples[i] { beta } else { refined };
            if value < best.0 {
                best = (value, at);
            }
        }
    }
    let point = from.point_with_normal(best.1);
    (best.0, point, to.project(point).point)
}

/// The minimiser of a unimodal `f` on `[lo, hi]`, to [`ANGLE_TOLERANCE`].
fn golden_section_minimum(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = hi - ratio * (hi - lo);
    let mut x2 = lo + ratio * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    while hi - lo > ANGLE_TOLERANCE {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        }
    }
    0.5 * (lo + hi)
}

/// Every pair of obstacles with a gap of at most `reach`, ordered by `(a, b)`.
pub fn gaps_within(index: &ObstacleIndex, reach: f64) -> Vec<ObstacleGap> {
    gaps_within_where(index, reach, &|_, _| true)
}

/// [`gaps_within`] for the pairs `(a, b)`, `a < b`, that `keep` accepts.
pub fn gaps_within_where(
    index: &ObstacleIndex,
    reach: f64,
    keep: &dyn Fn(u32, u32) -> bool,
) -> Vec<ObstacleGap> {
    let obstacles = index.obstacles();
    let mut pairs = Vec::new();
    for (i, a) in obstacles.iter().enumerate() {
        let ra = a.shape.bounding_radius();
        // Any point of a shape within `reach` of `a` lies within `ra + reach` of a's centre.
        index.for_each_near(a.center, ra + reach, |j, b| {
            if j as usize <= i || !keep(i as u32, j) {
                return;
            }
            let lower_bound = (b.center - a.center).length() - ra - b.shape.bounding_radius();
            if lower_bound > reach {
                return;
            }
            let gap = obstacle_gap(i as u32, a, j, b);
            if gap.gap <= reach {
                pairs.push(gap);
            }
        });
    }
    pairs
}

/// The closest pair of obstacles (Assumption 2.4), or `None` with fewer than two.
///
/// Searches within a reach that doubles until a pair turns up, so only nearby pairs are
/// ever measured exactly.
pub fn closest_pair(index: &ObstacleIndex, initial_reach: f64) -> Option<ObstacleGap> {
    closest_pair_where(index, initial_reach, &|_, _| true)
}

/// [`closest_pair`] among the pairs `(a, b)`, `a < b`, that `keep` accepts; `None` when
/// it accepts none.
pub fn closest_pair_where(
    index: &ObstacleIndex,
    initial_reach: f64,
    keep: &dyn Fn(u32, u32) -> bool,
) -> Option<ObstacleGap> {
    let obstacles = index.obstacles();
    let n = obstacles.len() as u32;
    if !(0..n).any(|a| (a + 1..n).any(|b| keep(a, b))) {
        return None;
    }
    let extent = obstacles
        .iter()
        .map(|o| o.center.length() + o.shape.bounding_radius())
        .fold(0.0, f64::max);
    let mut reach = initial_reach.max(1e-3);
    loop {
        let pairs = gaps_within_where(index, reach, keep);
        if let Some(closest) = pairs.into_iter().min_by(|x, y| x.gap.total_cmp(&y.gap)) {
            return Some(closest);
        }
        // Two shapes inside a disk of radius `extent` are never farther apart than 2 extent.
        assert!(
            reach <= 4.0 * extent + 1.0,
            "no obstacle pair within {reach} m"
        );
        reach *= 2.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Circle, Ellipse, Superellipse};

    fn ellipse(center: DVec2, a: f64, b: f64, rotation: f64) -> Obstacle {
        Obstacle::new(
            Shape::Ellipse(Ellipse {
                semi_axes: DVec2::new(a, b),
            }),
            center,
            rotation,
        )
    }

    fn circle(center: DVec2, radius: f64) -> Obstacle {
        Obstacle::new(Shape::Circle(Circle { radius }), center, 0.0)
    }

    #[test]
    fn circles_are_closed_form() {
        let g = obstacle_gap(
            0,
            &circle(DVec2::ZERO, 1.0),
            1,
            &circle(DVec2::new(3.0, 4.0), 1.5),
        );
        assert_eq!(g.method, GapMethod::ClosedForm);
        assert!((g.gap - 2.5).abs() < 1e-15);
        assert!(((g.point_b - g.point_a).length() - 2.5).abs() < 1e-12);
    }

    #[test]
    fn boundary_search_matches_the_exact_circle_ellipse_gap() {
        // A circle's gap to an ellipse is exact through one projection; the boundary
        // search from the ellipse onto the circle must find the same value.
        for (rotation, center) in [
            (0.3, DVec2::new(2.2, 1.1)),
            (1.1, DVec2::new(-0.4, 2.0)),
            (2.0, DVec2::new(1.9, -0.2)),
        ] {
            let e = ellipse(DVec2::ZERO, 1.0, 0.4, rotation);
            let c = circle(center, 0.3);
            let exact = circle_gap(c.center, 0.3, &e).0;
            let (searched, _, _) = boundary_gap(&e, &c);
            assert!(
                (exact - searched).abs() < GAP_TOLERANCE,
                "{exact} vs {searched}"
            );
        }
    }

    #[test]
    fn aligned_ellipses_and_superellipses_have_the_axis_gap() {
        let a = ellipse(DVec2::ZERO, 1.0, 0.5, 0.0);
        let b = ellipse(DVec2::new(2.3, 0.0), 1.0, 0.5, 0.0);
        let g = obstacle_gap(0, &a, 1, &b);
        assert_eq!(g.method, GapMethod::BoundarySearch);
        assert!((g.gap - 0.3).abs() < GAP_TOLERANCE, "{}", g.gap);
        let sa = Obstacle::new(
            Shape::Superellipse(Superellipse {
                semi_axes: DVec2::new(0.8, 0.5),
                exponent: 4.0,
            }),
            DVec2::ZERO,
            0.0,
        );
        let sb = Obstacle::new(sa.shape.clone(), DVec2::new(0.0, 1.25), 0.0);
        let g = obstacle_gap(0, &sa, 1, &sb);
        assert!((g.gap - 0.25).abs() < GAP_TOLERANCE, "{}", g.gap);
    }

    #[test]
    fn rotated_ellipse_pair_agrees_both_ways() {
        let a = ellipse(DVec2::new(0.1, -0.2), 1.2, 0.3, 0.7);
        let b = ellipse(DVec2::new(1.4, 1.6), 0.9, 0.5, -0.4);
        let (ab, pa, pb) = boundary_gap(&a, &b);
        let (ba, _, _) = boundary_gap(&b, &a);
        assert!((ab - ba).abs() < GAP_TOLERANCE, "{ab} vs {ba}");
        assert!(((pb - pa).length() - ab).abs() < 1e-12);
        // No point of a dense boundary sample of `a` is closer to `b` than the answer.
        for i in 0..20_000 {
            let p = a.point_with_normal(TAU * i as f64 / 20_000.0);
            assert!(b.project(p).signed_distance >= ab - 1e-12);
        }
    }

    #[test]
    fn overlapping_shapes_have_a_negative_gap() {
        let a = ellipse(DVec2::ZERO, 1.0, 0.5, 0.0);
        let b = ellipse(DVec2::new(1.5, 0.0), 1.0, 0.5, 0.0);
        assert!(obstacle_gap(0, &a, 1, &b).gap < 0.0);
        assert!(obstacle_gap(0, &a, 1, &circle(DVec2::new(1.2, 0.0), 0.3)).gap < 0.0);
    }

    #[test]
    fn closest_pair_finds_far_apart_pairs_too() {
        let index = ObstacleIndex::new(vec![
            circle(DVec2::ZERO, 1.0),
            circle(DVec2::new(10.0, 0.0), 1.0),
            circle(DVec2::new(10.0, 7.0), 1.0),
        ]);
        let g = closest_pair(&index, 0.2).expect("three obstacles");
        assert_eq!((g.a, g.b), (1, 2));
        assert!((g.gap - 5.0).abs() < 1e-12);
        assert!(gaps_within(&index, 0.2).is_empty());
    }

    #[test]
    fn flat_shapes_have_exact_vertex_gaps() {
        use crate::geometry::{Capsule, Rectangle};
        let square = |center: DVec2, rotation: f64| {
            Obstacle::new(
                Shape::Rectangle(Rectangle {
                    half_extents: DVec2::splat(0.5),
                }),
                center,
                rotation,
            )
        };
        // A square turned 45 degrees, its corner pointing at an upright square's side.
        let g = obstacle_gap(
            0,
            &square(DVec2::ZERO, 0.0),
            1,
            &square(DVec2::new(2.0, 0.1), std::f64::consts::FRAC_PI_4),
        );
        assert_eq!(g.method, GapMethod::Vertices);
        assert!((g.gap - (1.5 - 0.5 * 2f64.sqrt())).abs() < 1e-12, "{g:?}");
        // A capsule across from a square's side: the core's distance minus its radius.
        let capsule = Obstacle::new(
            Shape::Capsule(Capsule {
                half_length: 1.0,
                radius: 0.2,
            }),
            DVec2::new(0.0, 1.5),
            0.3,
        );
        let g = obstacle_gap(0, &square(DVec2::ZERO, 0.0), 1, &capsule);
        // The square's corner (-0.5, 0.5) is nearest, at its perpendicular distance from
        // the tilted core line (the foot lies inside the core).
        let axis = DVec2::from_angle(0.3);
        let corner = DVec2::new(-0.5, 0.5) - DVec2::new(0.0, 1.5);
        assert!(corner.dot(axis).abs() < 1.0);
        let expected = corner.perp_dot(axis).abs() - 0.2;
        assert!((g.gap - expected).abs() < 1e-12, "{g:?} vs {expected}");
        // Walls that touch have gap 0.
        let g = obstacle_gap(
            0,
            &square(DVec2::ZERO, 0.0),
            1,
            &square(DVec2::new(1.0, 0.3), 0.0),
        );
        assert!(g.gap.abs() < 1e-15, "{g:?}");
    }

    #[test]
    fn curved_and_flat_shapes_meet_by_boundary_search() {
        use crate::geometry::Rectangle;
        let wall = Obstacle::new(
            Shape::Rectangle(Rectangle {
                half_extents: DVec2::new(3.0, 0.25),
            }),
            DVec2::new(0.0, -0.25),
            0.0,
        );
        // An ellipse whose lowest point is 0.3 m above the wall's top face.
        let e = ellipse(DVec2::new(0.4, 0.8), 1.0, 0.5, 0.0);
        let g = obstacle_gap(0, &e, 1, &wall);
        assert_eq!(g.method, GapMethod::BoundarySearch);
        assert!((g.gap - 0.3).abs() < GAP_TOLERANCE, "{g:?}");
        assert!(g.gap.is_finite() && g.point_a.is_finite() && g.point_b.is_finite());
    }
}
