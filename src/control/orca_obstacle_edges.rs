//! RVO2's obstacle half-planes (`Agent::computeNewVelocity`, its obstacle part): one per
//! edge of a convex polygon, from the edge's two vertices, nearest edge first.

use glam::DVec2;

use super::half_plane_program::HalfPlane;

/// RVO2's `RVO_EPSILON` (velocity units, m/s): an edge counts as covered by an earlier
/// half-plane when both of its vertices' cut-off disks lie beyond that half-plane's line
/// to within this.
const COVERED_EPSILON: f64 = 1e-5;

/// One edge of a convex obstacle polygon as RVO2 stores it (an `Obstacle` and its
/// `next_`), relative to the robot: the polygon is counter-clockwise, so its outside is to
/// the right of every edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Edge {
    /// Squared distance from the robot's centre to the edge (RVO2's sort key).
    pub distance_sq: f64,
    /// The edge's first vertex (RVO2's "left" vertex as the robot sees it), relative.
    pub start: DVec2,
    /// Its second vertex, relative.
    pub end: DVec2,
    /// Unit direction from `start` to `end`.
    pub direction: DVec2,
    /// Unit direction of the edge before, ending at `start`.
    pub previous_direction: DVec2,
    /// Unit direction of the edge after, starting at `end`.
    pub next_direction: DVec2,
    /// The robot's radius plus the obstacle's rounding (a segment's half thickness): the
    /// radius RVO2's construction grows the polygon by.
    pub radius: f64,
}

/// Appends to `edges` each edge of the counter-clockwise convex polygon `vertices`
/// (relative to the robot; two vertices make a segment, whose two edges run opposite
/// ways, as RVO2 stores a two-vertex obstacle) that faces the robot and lies within
/// `range` of its centre.
///
/// RVO2 keeps an edge when the agent is strictly to its right; an edge seen exactly
/// edge-on (the robot on its line) is kept here too, so a segment seen exactly end-on
/// is not dropped: RVO2's oblique-view case then takes both legs from the nearer vertex,
/// the limit of a slightly tilted view.
pub(super) fn push_edges(vertices: &[DVec2], radius: f64, range: f64, edges: &mut Vec<Edge>) {
    let n = vertices.len();
    if n < 2 {
        return;
    }
    let direction = |i: usize| (vertices[(i + 1) % n] - vertices[i]).normalize_or_zero();
    for i in 0..n {
        let start = vertices[i];
        let end = vertices[(i + 1) % n];
        let along = end - start;
        if start.perp_dot(along) > 0.0 || along == DVec2::ZERO {
            // The robot is inside the edge's half-plane (left of it): the edge faces away.
            continue;
        }
        let s = (-start).dot(along) / along.length_squared();
        let distance_sq = (start + s.clamp(0.0, 1.0) * along).length_squared();
        if distance_sq > range * range {
            continue;
        }
        edges.push(Edge {
            distance_sq,
            start,
            end,
            direction: direction(i),
            previous_direction: direction((i + n - 1) % n),
            next_direction: direction((i + 1) % n),
            radius,
        });
    }
}

/// RVO2's half-plane of every edge of `edges` not already covered by the half-planes
/// before it in `lines`, nearest edge first (ties in the order given), for a robot at
/// velocity `velocity` and the obstacle horizon `1 / inv_horizon`.
///
/// Every vertex of a swarmsim obstacle is convex (the shapes are convex), so RVO2's
/// branches for non-convex vertices never apply and are left out.
pub(super) fn push_edge_lines(
    edges: &mut [Edge],
    velocity: DVec2,
    inv_horizon: f64,
    lines: &mut Vec<HalfPlane>,
) {
    edges.sort_by(|a, b| a.distance_sq.total_cmp(&b.distance_sq));
    for edge in edges.iter() {
        if let Some(line) = edge_line(edge, velocity, inv_horizon, lines) {
            lines.push(line);
        }
    }
}

/// The half-plane of one edge, or `None` when the earlier `lines` cover it or the
/// velocity projects on a foreign leg.
fn edge_line(
    edge: &Edge,
    velocity: DVec2,
    inv_horizon: f64,
    lines: &[HalfPlane],
) -> Option<HalfPlane> {
    let Edge {
        start: relative1,
        end: relative2,
        radius,
        ..
    } = *edge;
    // Already covered: both vertices' cut-off disks beyond an earlier line.
    let beyond = |p: DVec2, line: &HalfPlane| {
        (inv_horizon * p - line.point).perp_dot(line.direction) - inv_horizon * radius
            >= -COVERED_EPSILON
    };
    if lines
        .iter()
        .any(|line| beyond(relative1, line) && beyond(relative2, line))
    {
        return None;
    }
    let dist_sq1 = relative1.length_squared();
    let dist_sq2 = relative2.length_squared();
    let radius_sq = radius * radius;
    let obstacle_vector = relative2 - relative1;
    let s = (-relative1).dot(obstacle_vector) / obstacle_vector.length_squared();
    let dist_sq_line = (-relative1 - s * obstacle_vector).length_squared();
    let through_origin = |direction: DVec2| HalfPlane {
        point: DVec2::ZERO,
        direction,
    };
    if s < 0.0 && dist_sq1 <= radius_sq {
        // Collision with the left vertex: do not move further toward it.
        return Some(through_origin(
            DVec2::new(-relative1.y, relative1.x).normalize(),
        ));
    }
    if s > 1.0 && dist_sq2 <= radius_sq {
        // Collision with the right vertex, unless the next edge takes care of it.
        return (relative2.perp_dot(edge.next_direction) >= 0.0)
            .then(|| through_origin(DVec2::new(-relative2.y, relative2.x).normalize()));
    }
    if (0.0..=1.0).contains(&s) && dist_sq_line <= radius_sq {
        // Collision with the edge itself.
        return Some(through_origin(-edge.direction));
    }
    // No collision: the legs. Seen obliquely, both come from one vertex.
    let left_leg_of = |p: DVec2, dist_sq: f64| {
        let leg = (dist_sq - radius_sq).sqrt();
        DVec2::new(p.x * leg - p.y * radius, p.x * radius + p.y * leg) / dist_sq
    };
    let right_leg_of = |p: DVec2, dist_sq: f64| {
        let leg = (dist_sq - radius_sq).sqrt();
        DVec2::new(p.x * leg + p.y * radius, -p.x * radius + p.y * leg) / dist_sq
    };
    // RVO2's obstacle1 and obstacle2 after the oblique cases: their points, obstacle1's
    // direction and its predecessor's, obstacle2's direction.
    let (point1, point2, direction1, left_neighbor_direction, direction2, single);
    let (mut left_leg, mut right_leg);
    if s < 0.0 && dist_sq_line <= radius_sq {
        // The left vertex defines the velocity obstacle.
        (point1, point2, single) = (relative1, relative1, true);
        (direction1, left_neighbor_direction, direction2) =
            (edge.direction, edge.previous_direction, edge.direction);
        left_leg = left_leg_of(relative1, dist_sq1);
        right_leg = right_leg_of(relative1, dist_sq1);
    } else if s > 1.0 && dist_sq_line <= radius_sq {
        // The right vertex defines it.
        (point1, point2, single) = (relative2, relative2, true);
        (direction1, left_neighbor_direction, direction2) =
            (edge.next_direction, edge.direction, edge.next_direction);
        left_leg = left_leg_of(relative2, dist_sq2);
        right_leg = right_leg_of(relative2, dist_sq2);
    } else {
        (point1, point2, single) = (relative1, relative2, false);
        (direction1, left_neighbor_direction, direction2) =
            (edge.direction, edge.previous_direction, edge.next_direction);
        left_leg = left_leg_of(relative1, dist_sq1);
        right_leg = right_leg_of(relative2, dist_sq2);
    }
    // A leg never points into the neighbouring edge at a convex vertex: take that edge's
    // cut-off line instead; a velocity projected on such a foreign leg adds no line.
    let mut left_foreign = false;
    let mut right_foreign = false;
    if left_leg.perp_dot(-left_neighbor_direction) >= 0.0 {
        left_leg = -left_neighbor_direction;
        left_foreign = true;
    }
    if right_leg.perp_dot(direction2) <= 0.0 {
        right_leg = direction2;
        right_foreign = true;
    }
    let left_cutoff = inv_horizon * point1;
    let right_cutoff = inv_horizon * point2;
    let cutoff_vector = right_cutoff - left_cutoff;
    let t = if single {
        0.5
    } else {
        (velocity - left_cutoff).dot(cutoff_vector) / cutoff_vector.length_squared()
    };
    let t_left = (velocity - left_cutoff).dot(left_leg);
    let t_right = (velocity - right_cutoff).dot(right_leg);
    let on_cutoff_circle = |centre: DVec2| {
        // The velocity at the circle's centre has no nearest point on it; moving straight
        // away from the vertex is the way out.
        let unit_w = (velocity - centre)
            .try_normalize()
            .unwrap_or_else(|| (-centre).try_normalize().unwrap_or(DVec2::X));
        HalfPlane {
            direction: DVec2::new(unit_w.y, -unit_w.x),
            point: centre + radius * inv_horizon * unit_w,
        }
    };
    if (t < 0.0 && t_left < 0.0) || (single && t_left < 0.0 && t_right < 0.0) {
        return Some(on_cutoff_circle(left_cutoff));
    }
    if t > 1.0 && t_right < 0.0 {
        return Some(on_cutoff_circle(right_cutoff));
    }
    // The nearest of the cut-off line and the two legs.
    let dist_sq_cutoff = if !(0.0..=1.0).contains(&t) || single {
        f64::INFINITY
    } else {
        (velocity - (left_cutoff + t * cutoff_vector)).length_squared()
    };
    let dist_sq_left = if t_left < 0.0 {
        f64::INFINITY
    } else {
        (velocity - (left_cutoff + t_left * left_leg)).length_squared()
    };
    let dist_sq_right = if t_right < 0.0 {
        f64::INFINITY
    } else {
        (velocity - (right_cutoff + t_right * right_leg)).length_squared()
    };
    let along = |origin: DVec2, direction: DVec2| HalfPlane {
        direction,
        point: origin + radius * inv_horizon * DVec2::new(-direction.y, direction.x),
    };
    if dist_sq_cutoff <= dist_sq_left && dist_sq_cutoff <= dist_sq_right {
        return Some(along(left_cutoff, -direction1));
    }
    if dist_sq_left <= dist_sq_right {
        return (!left_foreign).then(|| along(left_cutoff, left_leg));
    }
    (!right_foreign).then(|| along(right_cutoff, -right_leg))
}
