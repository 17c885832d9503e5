//! The two-dimensional programs of RVO2 (van den Berg, Guy, Lin & Manocha, "Reciprocal
//! n-body collision avoidance", 2011; RVO2's `linearProgram1`, `linearProgram2` and
//! `linearProgram3`) in f64: the point of a disk of radius `R` that lies in every
//! half-plane and is closest to a preferred point (or furthest along a direction), and,
//! when no such point exists, the point of the disk that violates the half-planes least.
//!
//! ORCA and the control-barrier QP both use them: ORCA's velocity is the closest point
//! to the preferred velocity within the ORCA half-planes and the speed disk; the barrier
//! QP `min ||u - u_nom||^2` over half-planes and `||u|| <= a_max` is the same problem in
//! acceleration. The incremental algorithm is exact for both, because the objective is
//! strictly convex: when the optimum so far violates a new half-plane, the new optimum
//! lies on that half-plane's boundary line, where a one-dimensional program (an interval
//! of the line) finds it.

use glam::DVec2;

/// Below this `|sin|` of the angle between two unit directions they count as parallel.
/// RVO2 uses 1e-5 in f32; in f64 the intersection of two lines is well conditioned far
/// closer to parallel, so the threshold is smaller.
const PARALLEL: f64 = 1e-9;

/// A directed line; the half-plane to its left is allowed:
/// `det(direction, x - point) >= 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPlane {
    /// A point on the boundary line.
    pub point: DVec2,
    /// The line's unit direction; the allowed side is to its left.
    pub direction: DVec2,
}

impl HalfPlane {
    /// The half-plane `{x : normal . x <= bound}` (`normal` non-zero).
    pub fn from_inequality(normal: DVec2, bound: f64) -> Self {
        let length = normal.length();
        Self {
            point: normal * (bound / (length * length)),
            direction: DVec2::new(-normal.y, normal.x) / length,
        }
    }

    /// How far `x` lies outside the half-plane (negative inside).
    pub fn violation(&self, x: DVec2) -> f64 {
        self.direction.perp_dot(self.point - x)
    }
}

/// What the programs optimise.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Objective {
    /// The point closest to this one.
    Closest(DVec2),
    /// The point furthest along this unit direction.
    Direction(DVec2),
}

/// The answer of [`solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    /// The optimal point.
    pub point: DVec2,
    /// False when the half-planes and the disk have no common point: `point` then keeps
    /// the first `hard` half-planes and violates the others by the least maximum distance.
    pub feasible: bool,
}

/// The point of the disk `||x|| <= radius` inside every half-plane that is closest to
/// `preferred` (`linearProgram2` in its closest-point mode); when there is none, the
/// least-violation point of `linearProgram3`, which keeps `lines[..hard]` satisfied (they
/// must have a common point in the disk) and minimises the largest distance by which it
/// lies outside any of the others.
pub fn solve(lines: &[HalfPlane], hard: usize, radius: f64, preferred: DVec2) -> Solution {
    let mut point = DVec2::ZERO;
    let failed = linear_program2(lines, radius, Objective::Closest(preferred), &mut point);
    if failed < lines.len() {
        linear_program3(lines, hard, failed, radius, &mut point);
        return Solution {
            point,
            feasible: false,
        };
    }
    Solution {
        point,
        feasible: true,
    }
}

/// The optimum on the boundary line of `lines[line]`, within the disk and the half-planes
/// before it; false when that part of the line is empty (`result` is then unchanged).
fn linear_program1(
    lines: &[HalfPlane],
    line: usize,
    radius: f64,
    objective: Objective,
    result: &mut DVec2,
) -> bool {
    let HalfPlane { point, direction } = lines[line];
    let dot = point.dot(direction);
    let discriminant = dot * dot + radius * radius - point.length_squared();
    if discriminant < 0.0 {
        // The disk lies wholly outside this half-plane.
        return false;
    }
    let root = discriminant.sqrt();
    let mut t_left = -dot - root;
    let mut t_right = -dot + root;
    for other in &lines[..line] {
        let denominator = direction.perp_dot(other.direction);
        let numerator = other.direction.perp_dot(point - other.point);
        if denominator.abs() <= PARALLEL {
            // Parallel: the other half-plane keeps all of this line or none of it.
            if numerator < 0.0 {
                return false;
            }
            continue;
        }
        let t = numerator / denominator;
        if denominator >= 0.0 {
            t_right = t_right.min(t);
        } else {
            t_left = t_left.max(t);
        }
        if t_left > t_right {
            return false;
        }
    }
    let t = match objective {
        Objective::Direction(d) => {
            if d.dot(direction) > 0.0 {
                t_right
            } else {
                t_left
            }
        }
        Objective::Closest(p) => direction.dot(p - point).clamp(t_left, t_right),
    };
    *result = point + t * direction;
    true
}

/// Adds the half-planes one at a time, moving the optimum onto a line whenever it falls
/// outside; returns `lines.len()` on success, or the index of the first half-plane that
/// cannot be met (`result` is then the optimum of the lines before it).
fn linear_program2(
    lines: &[HalfPlane],
    radius: f64,
    objective: Objective,
    result: &mut DVec2,
) -> usize {
    *result = match objective {
        Objective::Direction(d) => d * radius,
        Objective::Closest(p) if p.length_squared() > radius * radius => p.normalize() * radius,
        Objective::Closest(p) => p,
    };
    for i in 0..lines.len() {
        if lines[i].violation(*result) > 0.0 {
            let kept = *result;
            if !linear_program1(lines, i, radius, objective, result) {
                *result = kept;
                return i;
            }
        }
    }
    lines.len()
}

/// From the first failing line `begin` on, minimises the largest violation of the lines
/// after `hard`, keeping `lines[..hard]` satisfied: for each line still violated by more
/// than the current distance, a direction-mode program over the bisectors of it and the
/// lines before it (the points equally far outside both).
fn linear_program3(
    lines: &[HalfPlane],
    hard: usize,
    begin: usize,
    radius: f64,
    result: &mut DVec2,
) {
    let mut distance = 0.0;
    let mut projected: Vec<HalfPlane> = Vec::with_capacity(lines.len());
    for i in begin..lines.len() {
        if lines[i].violation(*result) <= distance {
            continue;
        }
        projected.clear();
        projected.extend_from_slice(&lines[..hard]);
        let li = lines[i];
        // A hard line violated (the hard lines alone have no common point in the disk)
        // is taken with the hard lines only, as RVO2's loop over `numObstLines..i` is
        // then empty.
        for lj in &lines[hard..i.max(hard)] {
            let determinant = li.direction.perp_dot(lj.direction);
            let point = if determinant.abs() <= PARALLEL {
                if li.direction.dot(lj.direction) > 0.0 {
                    // Same direction: the one further in is never the binding one.
                    continue;
                }
                0.5 * (li.point + lj.point)
            } else {
                li.point + (lj.direction.perp_dot(li.point - lj.point) / determinant) * li.direction
            };
            projected.push(HalfPlane {
                point,
                direction: (lj.direction - li.direction).normalize(),
            });
        }
        let kept = *result;
        let outward = DVec2::new(-li.direction.y, li.direction.x);
        if linear_program2(&projected, radius, Objective::Direction(outward), result)
            < projected.len()
        {
            // Cannot happen in exact arithmetic (the point so far is feasible for this
            // program); on a rounding failure keep it, as RVO2 does.
            *result = kept;
        }
        distance = lines[i].violation(*result);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane(normal: [f64; 2], bound: f64) -> HalfPlane {
        HalfPlane::from_inequality(DVec2::from(normal), bound)
    }

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn hard_lines_without_a_common_point_give_an_infeasible_answer_not_a_panic() {
        // x <= -1 and x >= 1 are both hard (obstacle lines) and exclude each other; the
        // soft line y <= 0 comes after them. The least-violation pass then starts at a
        // hard line, below `hard`, where slicing the soft lines before it once panicked.
        let lines = [
            plane([1.0, 0.0], -1.0),
            plane([-1.0, 0.0], -1.0),
            plane([0.0, 1.0], 0.0),
        ];
        let s = solve(&lines, 2, 5.0, DVec2::new(3.0, 3.0));
        assert!(!s.feasible, "{s:?}");
        assert!(
            s.point.is_finite() && s.point.length() <= 5.0 + 1e-12,
            "{s:?}"
        );
        // The program keeps what it had when the second hard line failed: inside the
        // first hard line and the disk.
        assert!(lines[0].violation(s.point) <= 1e-12, "{s:?}");
    }

    #[test]
    fn from_inequality_allows_exactly_its_side() {
        let h = plane([2.0, 0.0], 1.0); // x <= 0.5
        assert!(h.violation(DVec2::new(0.4, 3.0)) < 0.0);
        assert!((h.violation(DVec2::new(0.7, -1.0)) - 0.2).abs() < 1e-15);
        assert!(h.violation(DVec2::new(0.5, 9.0)).abs() < 1e-15);
    }

    #[test]
    fn with_no_constraint_the_preferred_point_or_its_projection_on_the_disk() {
        let s = solve(&[], 0, 2.0, DVec2::new(1.0, 1.0));
        assert!(s.feasible && close(s.point, DVec2::new(1.0, 1.0)));
        let s = solve(&[], 0, 2.0, DVec2::new(3.0, 4.0));
        assert!(s.feasible && close(s.point, DVec2::new(1.2, 1.6)), "{s:?}");
    }

    #[test]
    fn an_inactive_constraint_changes_nothing() {
        let s = solve(&[plane([1.0, 0.0], 5.0)], 0, 10.0, DVec2::new(1.0, 2.0));
        assert!(s.feasible && close(s.point, DVec2::new(1.0, 2.0)));
    }

    #[test]
    fn one_active_constraint_projects_onto_its_line() {
        // x + y <= 1 from (2, 2): the projection is (0.5, 0.5).
        let s = solve(&[plane([1.0, 1.0], 1.0)], 0, 10.0, DVec2::new(2.0, 2.0));
        assert!(s.feasible && close(s.point, DVec2::new(0.5, 0.5)), "{s:?}");
    }

    #[test]
    fn two_active_constraints_meet_at_their_corner() {
        // x <= 1 and y <= -1 from (3, 3): the corner (1, -1).
        let lines = [plane([1.0, 0.0], 1.0), plane([0.0, 1.0], -1.0)];
        let s = solve(&lines, 0, 10.0, DVec2::new(3.0, 3.0));
        assert!(s.feasible && close(s.point, DVec2::new(1.0, -1.0)), "{s:?}");
        // Either order gives the same exact optimum.
        let reversed = [lines[1], lines[0]];
        let r = solve(&reversed, 0, 10.0, DVec2::new(3.0, 3.0));
        assert!(close(r.point, s.point), "{r:?}");
    }

    #[test]
    fn the_closest_point_matches_brute_force_over_a_grid() {
        // Three half-planes and a disk; the exact optimum is no farther from the
        // preferred point than any feasible grid point, and itself feasible.
        let lines = [
            plane([1.0, 0.3], 0.8),
            plane([-0.2, 1.0], 0.5),
            plane([-1.0, -1.0], 1.0),
        ];
        let preferred = DVec2::new(2.0, 1.5);
        let radius = 1.2;
        let s = solve(&lines, 0, radius, preferred);
        assert!(s.feasible);
        assert!(s.point.length() <= radius + 1e-12);
        assert!(lines.iter().all(|h| h.violation(s.point) <= 1e-12));
        let best = (s.point - preferred).length();
        let n = 400;
        for i in 0..=n {
            for j in 0..=n {
                let x = DVec2::new(
                    -radius + 2.0 * radius * f64::from(i) / f64::from(n),
                    -radius + 2.0 * radius * f64::from(j) / f64::from(n),
                );
                if x.length() <= radius && lines.iter().all(|h| h.violation(x) <= 0.0) {
                    assert!((x - preferred).length() >= best - 1e-12, "{x} beats {s:?}");
                }
            }
        }
    }

    #[test]
    fn the_optimum_on_the_disk_boundary() {
        // y >= 0.6 (as -y <= -0.6) inside the unit disk, preferring (2, 0): the optimum is
        // where the line meets the circle, (0.8, 0.6).
        let s = solve(&[plane([0.0, -1.0], -0.6)], 0, 1.0, DVec2::new(2.0, 0.0));
        assert!(s.feasible && close(s.point, DVec2::new(0.8, 0.6)), "{s:?}");
    }

    #[test]
    fn a_line_tangent_to_the_disk_is_feasible_at_the_tangent_point() {
        let s = solve(&[plane([0.0, -1.0], -1.0)], 0, 1.0, DVec2::ZERO);
        assert!(s.feasible && close(s.point, DVec2::new(0.0, 1.0)), "{s:?}");
    }

    #[test]
    fn a_constraint_outside_the_disk_is_infeasible() {
        // x >= 2 with the disk of radius 1: the least violation is the disk's point (1, 0).
        let s = solve(&[plane([-1.0, 0.0], -2.0)], 0, 1.0, DVec2::new(0.0, 0.5));
        assert!(!s.feasible);
        assert!(close(s.point, DVec2::new(1.0, 0.0)), "{s:?}");
    }

    #[test]
    fn contradictory_constraints_are_violated_equally() {
        // x >= 1 and x <= -1: the least maximum violation is 1, at x = 0.
        let lines = [plane([-1.0, 0.0], -1.0), plane([1.0, 0.0], -1.0)];
        let s = solve(&lines, 0, 5.0, DVec2::new(0.0, 0.0));
        assert!(!s.feasible);
        assert!(s.point.x.abs() < 1e-12, "{s:?}");
        for h in &lines {
            assert!((h.violation(s.point) - 1.0).abs() < 1e-12, "{s:?}");
        }
    }

    #[test]
    fn least_violation_keeps_the_hard_constraints() {
        // Hard: x <= -0.5. Soft: x >= 1 and y >= 0.3. The soft ones cannot both hold with
        // the hard one; the hard one is kept and the largest soft violation minimised:
        // x = -0.5 (violation 1.5 of x >= 1), y anywhere with y >= 0.3 - 1.5.
        let lines = [
            plane([1.0, 0.0], -0.5),
            plane([-1.0, 0.0], -1.0),
            plane([0.0, -1.0], -0.3),
        ];
        let s = solve(&lines, 1, 5.0, DVec2::new(2.0, 0.0));
        assert!(!s.feasible);
        assert!(lines[0].violation(s.point) <= 1e-12, "{s:?}");
        assert!((lines[1].violation(s.point) - 1.5).abs() < 1e-12, "{s:?}");
        assert!(lines[2].violation(s.point) <= 1.5 + 1e-12, "{s:?}");
    }
}
