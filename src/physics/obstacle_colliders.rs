//! Obstacle colliders: the engine's exact shape where it has one, a containing polygon
//! for curved obstacles, given when a robot first comes near.

use glam::DVec2;
use rapier2d_f64::prelude::*;

use super::collider_owner::{ColliderOwner, OBSTACLES, PAYLOADS, ROBOTS, owned_collider};
use super::engine_membership::EngineMembership;
use super::physics_world::PhysicsWorld;
use crate::geometry::{CircumscribedPolygon, Obstacle, Shape};

impl PhysicsWorld {
    /// Creates the fixed collider of every obstacle, in index order.
    pub(super) fn insert_obstacle_colliders(&mut self) {
        let obstacles = self.obstacles.clone();
        for (i, obstacle) in obstacles.iter().enumerate() {
            // Curved obstacles get their contact polygon when a robot first comes near
            // (until then a disabled stand-in keeps their place in the collider order); the
            // polygons of a large field would otherwise dominate memory.
            let (builder, ready) = match exact_collider(obstacle) {
                Some(builder) => (builder, true),
                None => (
                    ColliderBuilder::ball(obstacle.shape.bounding_radius()).enabled(false),
                    false,
                ),
            };
            let handle = self.colliders.insert(owned_collider(
                builder,
                ColliderOwner::Obstacle(i as u32),
                OBSTACLES,
                ROBOTS | PAYLOADS,
            ));
            self.obstacle_colliders.push((handle, ready));
        }
    }

    /// Gives obstacle `i` its contact polygon, once.
    pub(super) fn give_contact_shape(&mut self, i: usize) {
        let (handle, ready) = &mut self.obstacle_colliders[i];
        if *ready {
            return;
        }
        *ready = true;
        let polygon =
            CircumscribedPolygon::around(&self.obstacles.obstacles()[i], self.collider_tolerance);
        let collider = &mut self.colliders[*handle];
        collider.set_shape(convex_shape(polygon.vertices));
        collider.set_enabled(true);
    }

    /// Gives every obstacle a robot in the engine could touch this step its contact shape.
    pub(super) fn prepare_obstacles_near_engine_robots(&mut self) {
        let mut wanted = Vec::new();
        for &id in &self.engine_robots {
            let state = &self.robots[id as usize];
            let body = &self.body_params[state.body as usize];
            let (velocity, _) = self.membership.free_step(state, body);
            let motion = velocity.length().max(state.velocity.length()) * self.membership.dt;
            // The obstacles' boxes hold their true shapes; polygons stand up to the
            // deviation outside.
            let reach = body.radius
                + self.membership.prediction
                + self.max_collider_deviation
                + motion
                + EngineMembership::SAFETY_MARGIN;
            self.obstacles.for_each_near(state.position, reach, |i, _| {
                if !self.obstacle_colliders[i as usize].1 {
                    wanted.push(i as usize);
                }
            });
        }
        for i in wanted {
            self.give_contact_shape(i);
        }
    }

    /// The signed distance (negative inside) from world point `q` to the engine's
    /// collider of obstacle `i`, and the collider's closest boundary point: what the
    /// contact engine believes, for comparison with the exact geometry. Builds the
    /// obstacle's contact shape if it has none yet.
    pub fn obstacle_collider_projection(&mut self, i: usize, q: DVec2) -> (f64, DVec2) {
        self.give_contact_shape(i);
        let collider = &self.colliders[self.obstacle_colliders[i].0];
        let projection = collider
            .shape()
            .project_point(collider.position(), q, false);
        let distance = q.distance(projection.point);
        (
            if projection.is_inside {
                -distance
            } else {
                distance
            },
            projection.point,
        )
    }

    /// The largest distance between a curved obstacle and its contact polygon (m).
    pub fn max_collider_deviation(&self) -> f64 {
        self.max_collider_deviation
    }
}

/// The shape of a convex polygon. For exponents near 1 a superellipse's tangent polygon has
/// nearly coincident vertices, which the ordered-polyline constructor rejects; the hull of
/// the same points is the same polygon.
pub(super) fn convex_shape(vertices: Vec<DVec2>) -> SharedShape {
    SharedShape::convex_hull(&vertices)
        .or_else(|| SharedShape::convex_polyline(vertices))
        .expect("the tangent polygon of a strictly convex shape has a non-degenerate hull")
}

/// The engine's own shape for an obstacle it can represent exactly: a ball, a cuboid, a
/// capsule or the obstacle's own convex polygon, placed at the obstacle's pose. `None`
/// for curved shapes, which get a containing polygon instead.
fn exact_collider(obstacle: &Obstacle) -> Option<ColliderBuilder> {
    let angle = obstacle.rotation.to_angle();
    let placed = |builder: ColliderBuilder| builder.translation(obstacle.center).rotation(angle);
    match &obstacle.shape {
        Shape::Circle(c) => Some(ColliderBuilder::ball(c.radius).translation(obstacle.center)),
        Shape::Rectangle(r) => Some(placed(ColliderBuilder::cuboid(
            r.half_extents.x,
            r.half_extents.y,
        ))),
        Shape::Capsule(c) => Some(placed(ColliderBuilder::capsule_x(c.half_length, c.radius))),
        Shape::Polygon(p) => {
            // The validated vertices as they are: no hull, no point removed.
            let shape = SharedShape::convex_polyline_unmodified(p.vertices().to_vec())
                .expect("a validated polygon has at least 3 vertices");
            Some(placed(ColliderBuilder::new(shape)))
        }
        Shape::Ellipse(_) | Shape::Superellipse(_) => None,
    }
}

/// A collider for a convex polygon (see [`convex_shape`]).
pub(super) fn convex_collider(vertices: Vec<DVec2>) -> ColliderBuilder {
    ColliderBuilder::new(convex_shape(vertices))
}
