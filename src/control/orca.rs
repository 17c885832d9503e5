//! ORCA (van den Berg, Guy, Lin & Manocha, "Reciprocal n-body collision avoidance", 2011,
//! as RVO2's `Agent::computeNewVelocity`) as a pure function of a percept.

use glam::DVec2;
use swarmsim_api::{ContactSource, Percept};

use super::half_plane_program::{HalfPlane, Solution, solve};
use super::orca_obstacle_edges::{Edge, push_edge_lines, push_edges};
use crate::scenario::OrcaParams;

/// ORCA for a robot of radius `radius` among neighbours of their own radii.
///
/// What it is given: the percept (its own measured velocity, and the collision vector
/// and gap of every robot and obstacle within sensing range) and, beyond the paper's
/// sensor, each sensed neighbour's velocity, looked up by the neighbour's id (RVO2 gives
/// every agent the others' velocities the same way).
///
/// - **Robots**: the `max_neighbors` nearest sensed robots whose centres are within
///   `neighbor_dist` (the sensing range caps it: a robot is sensed within
///   `2 r + delta_c`), nearest first. Each gives RVO2's reciprocal half-plane: `u` is the
///   smallest change of the relative velocity that leaves the velocity obstacle truncated
///   at `time_horizon` (or, when the two overlap, at the time step), and the robot takes
///   half of it, `point = v + u / 2`, normal along `u`.
/// - **Obstacles**: each sensed obstacle's closest boundary point `q_P` (the collision
///   vector `d = q - q_P`, gap `delta = ||d|| - r`) gives the half-plane of the
///   supporting line through `q_P` normal to `n = d / ||d||`. A robot of radius `r`
///   moving at `v` stays off that line for `time_horizon_obst` exactly when
///   `v . n >= -delta / time_horizon_obst`; a robot already touching it (`delta < 0`) is
///   asked to move out at `-delta / time_horizon_obst`. The obstacle takes no share. For
///   a convex obstacle the supporting line at the closest point has the whole obstacle
///   on its far side, so every velocity that avoids the line for the horizon avoids the
///   obstacle too: the constraint is conservative (it forbids also velocities that would
///   pass beside the obstacle within the horizon, and it is re-made every step as the
///   closest point moves). Obstacle half-planes come first and stay hard when the
///   program is infeasible.
/// - **Circles** (with `circle_cones`, the default): a circle of radius `R` is a
///   static robot of that radius, as RVO2 builds an agent's velocity obstacle. Its centre
///   is `distance = delta + r + R` from the robot's along `-n`, and the half-plane is the
///   one of the velocity obstacle of the disk of radius `r + R`, truncated at
///   `time_horizon_obst`: `u` is the least change of the robot's velocity `v` (the
///   relative one, the circle being still) that leaves the cone bounded by the two
///   tangents from the robot to that disk and cut off by the disk of radius
///   `(r + R) / time_horizon_obst` about `centre / time_horizon_obst`, and the robot takes
///   all of it, `point = v + u`. Velocities along a tangent pass the circle at a gap of
///   zero after the horizon's cut-off, where the supporting half-plane would have
///   forbidden everything that closes the gap faster than `delta / time_horizon_obst`. A
///   robot already touching the circle (`delta <= 0`) keeps the supporting half-plane,
///   which asks it out.
/// - **Polygons** (with `polygon_edges`, the default; boxes, convex polygons, segments,
///   and ellipses and superellipses by their contact polygons): RVO2's obstacle lines,
///   one per edge that faces the robot within sensing range, nearest edge first, each
///   skipped when the lines before it already cover both its vertices' cut-off disks
///   ([`push_edge_lines`]). The polygon comes from [`ObstacleGeometry::Polygon`], placed
///   so that its closest point is where the sensor put it. A robot already touching the
///   obstacle (`delta <= 0`) keeps the supporting half-plane, as at a circle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orca {
    /// The parameters.
    pub params: OrcaParams,
    /// The robot's radius (m); each neighbour's comes from the look-up the half-planes
    /// are given.
    pub radius: f64,
    /// The robot's sensing range `delta_c` (m): polygon edges whose gap is beyond it are
    /// left out, as the sensor leaves out obstacles.
    pub sensing_range: f64,
}

/// What ORCA is given of a sensed obstacle beyond its closest point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ObstacleGeometry<'a> {
    /// Nothing: the supporting half-plane at the closest point.
    ClosestPoint,
    /// A circle of this radius (m).
    Circle(f64),
    /// The convex polygon `vertices` (world frame, counter-clockwise; two vertices make a
    /// segment) grown by `rounding` (m), whose boundary point closest to the robot is
    /// `closest` (world frame). ORCA places the vertices relative to the robot by the
    /// sensed collision vector `d`: vertex `p` is at `p - closest - d`.
    Polygon {
        /// The vertices, world frame, counter-clockwise.
        vertices: &'a [DVec2],
        /// The distance by which the obstacle extends beyond the polygon (m): a segment's
        /// half thickness, 0 for a polygon.
        rounding: f64,
        /// The obstacle's boundary point closest to the robot, world frame.
        closest: DVec2,
    },
}

/// A neighbour ORCA keeps: squared centre distance, id, relative position, sum of radii.
type Neighbor = (f64, u32, DVec2, f64);

impl Orca {
    /// The half-planes of a percept, obstacles first (polygon edges, nearest first, then
    /// the other obstacles in percept order); returns how many are obstacles'.
    /// `neighbor` gives a sensed robot's velocity and radius by id, `obstacle` what ORCA
    /// is given of a sensed obstacle by id.
    pub fn half_planes<'a>(
        &self,
        percept: &Percept,
        neighbor: impl Fn(u32) -> (DVec2, f64),
        obstacle: impl Fn(u32) -> ObstacleGeometry<'a>,
        dt: f64,
        lines: &mut Vec<HalfPlane>,
    ) -> usize {
        lines.clear();
        let r = self.radius;
        let p = &self.params;
        let v = percept.velocity;
        // Polygon edges come first, nearest first; the other obstacles' half-planes
        // follow in percept order (all of them, with no edges, as before edges existed).
        let mut edges: Vec<Edge> = Vec::new();
        let mut others: Vec<HalfPlane> = Vec::new();
        for c in &percept.contacts {
            if let ContactSource::Obstacle(id) = c.source {
                let n = c.direction();
                if n == DVec2::ZERO {
                    continue;
                }
                match obstacle(id) {
                    ObstacleGeometry::Polygon {
                        vertices,
                        rounding,
                        closest,
                    } if p.polygon_edges && c.gap > 0.0 => {
                        // The robot where the sensor puts it relative to the obstacle.
                        let origin = closest + c.collision_vector;
                        let relative: Vec<DVec2> = vertices.iter().map(|&q| q - origin).collect();
                        let radius = r + rounding;
                        push_edges(&relative, radius, radius + self.sensing_range, &mut edges);
                    }
                    ObstacleGeometry::Circle(radius) if p.circle_cones && c.gap > 0.0 => {
                        let combined = r + radius;
                        let distance = c.gap + combined;
                        let relative = -n * distance;
                        let (direction, u) = velocity_obstacle_change(
                            relative,
                            v,
                            distance * distance,
                            combined,
                            1.0 / p.time_horizon_obst,
                            dt,
                        );
                        others.push(HalfPlane {
                            point: v + u,
                            direction,
                        });
                    }
                    _ => others.push(HalfPlane {
                        point: -n * (c.gap / p.time_horizon_obst),
                        direction: DVec2::new(n.y, -n.x),
                    }),
                }
            }
        }
        push_edge_lines(&mut edges, v, 1.0 / p.time_horizon_obst, lines);
        lines.append(&mut others);
        let obstacles = lines.len();
        let mut neighbors: Vec<Neighbor> = percept
            .contacts
            .iter()
            .filter_map(|c| match c.source {
                ContactSource::Robot(id) => {
                    // The sensed gap is the rim-to-rim one, `d - r - r_j`.
                    let combined = r + neighbor(id).1;
                    let distance = c.gap + combined;
                    (distance < p.neighbor_dist).then(|| {
                        let relative = -c.direction() * distance;
                        (distance * distance, id, relative, combined)
                    })
                }
                ContactSource::Obstacle(_) => None,
            })
            .collect();
        neighbors.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        neighbors.truncate(p.max_neighbors);
        for &(distance_sq, id, relative, combined) in &neighbors {
            let relative_velocity = v - neighbor(id).0;
            lines.push(self.reciprocal(relative, relative_velocity, distance_sq, combined, v, dt));
        }
        obstacles
    }

    /// RVO2's half-plane for one neighbour at `relative` (its centre minus ours), moving
    /// at `v - relative_velocity`, the two radii summing to `combined`.
    fn reciprocal(
        &self,
        relative: DVec2,
        relative_velocity: DVec2,
        distance_sq: f64,
        combined: f64,
        v: DVec2,
        dt: f64,
    ) -> HalfPlane {
        let (direction, u) = velocity_obstacle_change(
            relative,
            relative_velocity,
            distance_sq,
            combined,
            1.0 / self.params.time_horizon,
            dt,
        );
        HalfPlane {
            point: v + 0.5 * u,
            direction,
        }
    }

    /// The new velocity: the point of the `max_speed` disk closest to `preferred` within
    /// every half-plane, or, when there is none, the least-violation velocity that keeps
    /// the obstacle half-planes.
    pub fn new_velocity<'a>(
        &self,
        percept: &Percept,
        neighbor: impl Fn(u32) -> (DVec2, f64),
        obstacle: impl Fn(u32) -> ObstacleGeometry<'a>,
        preferred: DVec2,
        dt: f64,
    ) -> Solution {
        let mut lines = Vec::with_capacity(percept.contacts.len());
        let obstacles = self.half_planes(percept, neighbor, obstacle, dt, &mut lines);
        solve(&lines, obstacles, self.params.max_speed, preferred)
    }
}

/// The least change `u` of the relative velocity that leaves the velocity obstacle of a
/// disk of radius `combined` at `relative`, truncated at the horizon `1 / inv_horizon`
/// (or, when the disks overlap, at the step `dt`), and the direction of the boundary
/// line it reaches: RVO2's construction, shared by robot neighbours and circles.
fn velocity_obstacle_change(
    relative: DVec2,
    relative_velocity: DVec2,
    distance_sq: f64,
    combined: f64,
    inv_horizon: f64,
    dt: f64,
) -> (DVec2, DVec2) {
    let combined_sq = combined * combined;
    if distance_sq > combined_sq {
        // No collision: w is the relative velocity seen from the cut-off circle's
        // centre.
        let w = relative_velocity - inv_horizon * relative;
        let w_length_sq = w.length_squared();
        let dot = w.dot(relative);
        if dot < 0.0 && dot * dot > combined_sq * w_length_sq {
            // Project on the cut-off circle.
            let w_length = w_length_sq.sqrt();
            let unit_w = w / w_length;
            (
                DVec2::new(unit_w.y, -unit_w.x),
                (combined * inv_horizon - w_length) * unit_w,
            )
        } else {
            // Project on the legs.
            let leg = (distance_sq - combined_sq).sqrt();
            let direction = if relative.perp_dot(w) > 0.0 {
                DVec2::new(
                    relative.x * leg - relative.y * combined,
                    relative.x * combined + relative.y * leg,
                ) / distance_sq
            } else {
                -DVec2::new(
                    relative.x * leg + relative.y * combined,
                    -relative.x * combined + relative.y * leg,
                ) / distance_sq
            };
            let along = relative_velocity.dot(direction);
            (direction, along * direction - relative_velocity)
        }
    } else {
        // Overlapping: leave the cut-off circle of one time step.
        let inv_dt = 1.0 / dt;
        let w = relative_velocity - inv_dt * relative;
        let w_length = w.length();
        let unit_w = if w_length > 0.0 {
            w / w_length
        } else {
            DVec2::X
        };
        (
            DVec2::new(unit_w.y, -unit_w.x),
            (combined * inv_dt - w_length) * unit_w,
        )
    }
}

#[cfg(test)]
mod tests {
    use std::f64::consts::FRAC_PI_2;

    use super::super::test_contact::contact;
    use super::*;

    fn orca() -> Orca {
        Orca {
            params: OrcaParams::default(),
            radius: 0.1,
            sensing_range: 0.5,
        }
    }

    fn robot_at(offset: DVec2, id: u32) -> swarmsim_api::SensedContact {
        // The sensor's robot contact: from the other rim, pointing away from its centre.
        let distance = offset.length();
        swarmsim_api::SensedContact {
            collision_vector: -offset / distance * (distance - 0.1),
            gap: distance - 0.2,
            source: ContactSource::Robot(id),
        }
    }

    #[test]
    fn alone_it_takes_the_preferred_velocity() {
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![],
        };
        let s = orca().new_velocity(
            &percept,
            |_| (DVec2::ZERO, 0.1),
            |_| ObstacleGeometry::ClosestPoint,
            DVec2::new(0.1, 0.0),
            0.01,
        );
        assert!(s.feasible && s.point == DVec2::new(0.1, 0.0));
    }

    #[test]
    fn a_neighbour_beyond_the_horizon_leaves_the_velocity_allowed() {
        // 2 m apart centre to centre, closing at 0.1 m/s: contact after 18 s, beyond
        // tau = 10 s. Relative, the truncated obstacle is the cone around +x cut off by
        // the circle of radius 2r/tau = 0.02 about p/tau = (0.2, 0); the relative
        // velocity (0.1, 0) lies short of it, so RVO2 projects on the cut-off circle,
        // u = (0.08, 0), and the robot may speed up to v + u/2 = 0.09 m/s.
        let percept = Percept {
            velocity: DVec2::new(0.05, 0.0),
            contacts: vec![robot_at(DVec2::new(2.0, 0.0), 1)],
        };
        let mut lines = Vec::new();
        orca().half_planes(
            &percept,
            |_| (DVec2::new(-0.05, 0.0), 0.1),
            |_| ObstacleGeometry::ClosestPoint,
            0.01,
            &mut lines,
        );
        let [h] = lines[..] else { panic!("{lines:?}") };
        assert!(
            (h.violation(percept.velocity) + 0.04).abs() < 1e-15,
            "{h:?}"
        );
        assert!(h.violation(DVec2::new(0.09, 0.3)).abs() < 1e-15, "{h:?}");
    }

    #[test]
    fn a_robot_heading_into_a_neighbour_within_the_horizon_must_turn() {
        // 1 m apart, closing at 0.2 m/s: collision at 4 s < tau = 10 s. The half-plane
        // excludes the current velocity and the robot takes half the least change.
        let percept = Percept {
            velocity: DVec2::new(0.1, 0.0),
            contacts: vec![robot_at(DVec2::new(1.0, 0.0), 1)],
        };
        let mut lines = Vec::new();
        orca().half_planes(
            &percept,
            |_| (DVec2::new(-0.1, 0.0), 0.1),
            |_| ObstacleGeometry::ClosestPoint,
            0.01,
            &mut lines,
        );
        let h = lines[0];
        assert!(h.violation(percept.velocity) > 0.0, "{h:?}");
        // The relative velocity 0.2 m/s lies on the cone's axis, whose half-angle is
        // asin(2r / d) = asin(0.2); the least change to a leg is 0.2 sin(asin 0.2) =
        // 0.04, and this robot takes half of it.
        let change = h.violation(percept.velocity);
        assert!((change - 0.02).abs() < 1e-12, "{change}");
    }

    #[test]
    fn an_obstacle_bounds_the_approach_speed_by_gap_over_horizon() {
        // A wall 0.5 m ahead (gap 0.4 m for r = 0.1): v . n >= -0.04 with n = -x, i.e.
        // v_x <= 0.04 m/s. Preferring 0.1 m/s straight at it, ORCA picks 0.04.
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![contact(0.4, -DVec2::X, ContactSource::Obstacle(0))],
        };
        let s = orca().new_velocity(
            &percept,
            |_| (DVec2::ZERO, 0.1),
            |_| ObstacleGeometry::ClosestPoint,
            DVec2::new(0.1, 0.05),
            0.01,
        );
        assert!(s.feasible);
        assert!((s.point - DVec2::new(0.04, 0.05)).length() < 1e-15, "{s:?}");
    }

    /// ORCA's velocity among `percept`'s contacts, alone (no robot neighbour), the sensed
    /// obstacle a circle of radius `circle` or another shape (`None`).
    fn beside_circle(
        o: &Orca,
        percept: &Percept,
        circle: Option<f64>,
        preferred: DVec2,
    ) -> Solution {
        let geometry = circle.map_or(ObstacleGeometry::ClosestPoint, ObstacleGeometry::Circle);
        o.new_velocity(
            percept,
            |_| (DVec2::ZERO, 0.1),
            |_| geometry,
            preferred,
            0.01,
        )
    }

    #[test]
    fn a_circle_turns_the_robot_onto_the_tangent_of_its_cone() {
        // A circle of radius 0.3 m centred 1 m ahead (gap 0.6 m for r = 0.1 m), the robot
        // at (0.1, 0) m/s preferring the same. As a static robot the circle's velocity
        // obstacle is the cone of the disk of radius 0.4 about (1, 0), half-angle
        // asin(0.4), cut off at (1, 0) / 10 s: the velocity lies on its axis, at the
        // cut-off circle's centre, so RVO2 projects on a leg (the right one on a tie) and
        // the robot takes the point of that leg closest to (0.1, 0): speed 0.1 cos(a)
        // along the tangent at -a, sin(a) = 0.4. The supporting half-plane of the closest
        // point instead caps the approach at gap / horizon: (0.06, 0).
        let percept = Percept {
            velocity: DVec2::new(0.1, 0.0),
            contacts: vec![contact(0.6, -DVec2::X, ContactSource::Obstacle(0))],
        };
        let preferred = DVec2::new(0.1, 0.0);
        let s = beside_circle(&orca(), &percept, Some(0.3), preferred);
        let a = 0.4f64.asin();
        let tangent = 0.1 * a.cos() * DVec2::new(a.cos(), -a.sin());
        assert!(
            s.feasible && (s.point - tangent).length() < 1e-15,
            "{s:?} {tangent}"
        );
        let half_plane = Orca {
            params: OrcaParams {
                circle_cones: false,
                ..OrcaParams::default()
            },
            radius: 0.1,
            sensing_range: 0.5,
        };
        let s = beside_circle(&half_plane, &percept, Some(0.3), preferred);
        assert!(
            s.feasible && (s.point - DVec2::new(0.06, 0.0)).length() < 1e-15,
            "{s:?}"
        );
        // Other shapes (no radius) keep the half-plane under the default too.
        let s = beside_circle(&orca(), &percept, None, preferred);
        assert!((s.point - DVec2::new(0.06, 0.0)).length() < 1e-15, "{s:?}");
    }

    #[test]
    fn a_circle_off_the_path_leaves_the_preferred_velocity_allowed() {
        // The same circle 1 m away but 30 degrees off the heading: the velocity lies
        // outside the cone of half-angle asin(0.4) = 23.6 degrees, so it stands. The
        // supporting half-plane of the closest point, v . (cos 30, sin 30) <= gap /
        // horizon = 0.06 m/s, forbids it (0.15 cos 30 = 0.13 m/s) and slows the robot.
        let toward = DVec2::from_angle(30f64.to_radians());
        let percept = Percept {
            velocity: DVec2::new(0.15, 0.0),
            contacts: vec![contact(0.6, -toward, ContactSource::Obstacle(0))],
        };
        let preferred = DVec2::new(0.15, 0.0);
        let s = beside_circle(&orca(), &percept, Some(0.3), preferred);
        assert!(s.feasible && s.point == preferred, "{s:?}");
        let s = beside_circle(&orca(), &percept, None, preferred);
        assert!(s.point.x < 0.15 - 1e-3, "{s:?}");
    }

    /// ORCA's velocity at `velocity` (also the preferred one) beside the polygon
    /// `vertices` (counter-clockwise, world frame, grown by `rounding`) whose closest
    /// point to the robot at `position` is `closest`, alone.
    fn beside_polygon(
        o: &Orca,
        position: DVec2,
        vertices: &[DVec2],
        rounding: f64,
        closest: DVec2,
        velocity: DVec2,
    ) -> Solution {
        let d = position - closest;
        let percept = Percept {
            velocity,
            contacts: vec![swarmsim_api::SensedContact {
                collision_vector: d,
                gap: d.length() - rounding - 0.1,
                source: ContactSource::Obstacle(0),
            }],
        };
        let geometry = ObstacleGeometry::Polygon {
            vertices,
            rounding,
            closest,
        };
        o.new_velocity(
            &percept,
            |_| (DVec2::ZERO, 0.1),
            |_| geometry,
            velocity,
            0.01,
        )
    }

    /// ORCA with `polygon_obstacles = "half_plane"`.
    fn half_plane_orca() -> Orca {
        Orca {
            params: OrcaParams {
                polygon_edges: false,
                ..OrcaParams::default()
            },
            ..orca()
        }
    }

    /// The unit square from the origin, counter-clockwise.
    const SQUARE: [DVec2; 4] = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
    ];

    #[test]
    fn a_robot_beside_a_vertex_gets_the_vertex_cone() {
        // The robot at (-0.35, -0.05), just below the line of the square's bottom edge,
        // heading +x at 0.1 m/s. RVO2 sees that edge obliquely: its left vertex, the
        // corner at the origin, p = (0.35, 0.05) relative, defines the velocity obstacle,
        // the cone of the disk of radius r about p. Its left leg points into the square
        // (foreign, replaced by the left edge's direction); the velocity is nearer the
        // right leg, at angle atan2(0.05, 0.35) - asin(0.1 / |p|) = -8.3 degrees, which
        // passes through the origin (the horizon's cut-off lies behind), so the robot
        // takes the point of that tangent nearest (0.1, 0). The left edge's vertices lie
        // beyond that line: it is covered and adds nothing.
        let p = DVec2::new(0.35, 0.05);
        let angle = p.y.atan2(p.x) - (0.1 / p.length()).asin();
        let tangent = DVec2::from_angle(angle);
        let expected = 0.1 * angle.cos() * tangent;
        let position = DVec2::new(-0.35, -0.05);
        let v = DVec2::new(0.1, 0.0);
        let s = beside_polygon(&orca(), position, &SQUARE, 0.0, DVec2::ZERO, v);
        assert!(
            s.feasible && (s.point - expected).length() < 1e-15,
            "{s:?} {expected}"
        );
        let mut lines = Vec::new();
        let percept = Percept {
            velocity: v,
            contacts: vec![swarmsim_api::SensedContact {
                collision_vector: position,
                gap: position.length() - 0.1,
                source: ContactSource::Obstacle(0),
            }],
        };
        let geometry = ObstacleGeometry::Polygon {
            vertices: &SQUARE,
            rounding: 0.0,
            closest: DVec2::ZERO,
        };
        let obstacles = orca().half_planes(
            &percept,
            |_| (DVec2::ZERO, 0.1),
            |_| geometry,
            0.01,
            &mut lines,
        );
        assert_eq!((obstacles, lines.len()), (1, 1), "{lines:?}");
        // The supporting half-plane at the corner instead holds the approach along
        // -d / |d| to gap / horizon, slowing the robot without turning it onto the
        // tangent.
        let s = beside_polygon(&half_plane_orca(), position, &SQUARE, 0.0, DVec2::ZERO, v);
        let n = position / position.length();
        assert!(
            (s.point.dot(-n) - (position.length() - 0.1) / 10.0).abs() < 1e-15,
            "{s:?}"
        );
    }

    #[test]
    fn a_robot_heading_at_a_face_is_held_by_its_cut_off_line() {
        // Straight at the middle of the square's left face, 0.5 m away: the velocity
        // obstacle's nearest boundary is the edge's cut-off line, v_x <= gap / horizon =
        // 0.04 m/s, as the supporting half-plane; the face's neighbours are covered.
        let position = DVec2::new(-0.5, 0.5);
        let closest = DVec2::new(0.0, 0.5);
        let v = DVec2::new(0.1, 0.0);
        let s = beside_polygon(&orca(), position, &SQUARE, 0.0, closest, v);
        assert!(
            s.feasible && (s.point - DVec2::new(0.04, 0.0)).length() < 1e-15,
            "{s:?}"
        );
    }

    #[test]
    fn a_segment_seen_end_on_turns_the_robot_onto_the_end_cone() {
        // A segment from (0, -0.5) to (0, 0.5), 0.1 m thick (rounding 0.05 m), and the
        // robot 0.01 m to its left, below it, heading +y at it. As RVO2 stores a
        // two-vertex obstacle, its two edges run opposite ways; only the edge from
        // (0, 0.5) to (0, -0.5) has the robot on its right, and it is seen obliquely past
        // its right vertex, the end a = (0, -0.5): the velocity obstacle is the cone of
        // the disk of radius r + 0.05 about a, and the velocity is nearer its left leg,
        // at atan2(a_y, a_x) + asin(0.15 / |a|) relative, through the origin.
        let ends = [DVec2::new(0.0, -0.5), DVec2::new(0.0, 0.5)];
        let position = DVec2::new(-0.01, -0.9);
        let a = ends[0] - position;
        let angle = a.y.atan2(a.x) + (0.15 / a.length()).asin();
        let expected = 0.1 * (angle - FRAC_PI_2).cos() * DVec2::from_angle(angle);
        // The closest boundary point of the capsule is on its end cap.
        let closest = ends[0] - a.normalize() * 0.05;
        let v = DVec2::new(0.0, 0.1);
        let s = beside_polygon(&orca(), position, &ends, 0.05, closest, v);
        assert!(
            s.feasible && (s.point - expected).length() < 1e-15,
            "{s:?} {expected}"
        );
        // Head-on at its middle, 0.5 m away, the cut-off line holds v_x to gap /
        // horizon = (0.5 - 0.15) / 10 m/s.
        let s = beside_polygon(
            &orca(),
            DVec2::new(-0.5, 0.0),
            &ends,
            0.05,
            DVec2::new(-0.05, 0.0),
            DVec2::new(0.1, 0.0),
        );
        assert!(
            s.feasible && (s.point - DVec2::new(0.035, 0.0)).length() < 1e-15,
            "{s:?}"
        );
    }

    #[test]
    fn only_the_nearest_max_neighbors_within_neighbor_dist_count() {
        let o = Orca {
            params: OrcaParams {
                neighbor_dist: 1.0,
                max_neighbors: 2,
                ..OrcaParams::default()
            },
            radius: 0.1,
            sensing_range: 0.5,
        };
        let percept = Percept {
            velocity: DVec2::ZERO,
            contacts: vec![
                robot_at(DVec2::new(0.9, 0.0), 3),
                robot_at(DVec2::new(0.0, 0.5), 1),
                robot_at(DVec2::new(0.0, -1.5), 2),
                robot_at(DVec2::new(-0.7, 0.0), 4),
            ],
        };
        let mut lines = Vec::new();
        let obstacles = o.half_planes(
            &percept,
            |_| (DVec2::ZERO, 0.1),
            |_| ObstacleGeometry::ClosestPoint,
            0.01,
            &mut lines,
        );
        assert_eq!((obstacles, lines.len()), (0, 2));
    }
}
