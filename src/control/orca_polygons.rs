//! The polygons ORCA builds its obstacle edges from, made once per obstacle when a robot
//! first senses it.

use std::sync::OnceLock;

use bevy_ecs::prelude::Resource;
use glam::DVec2;

use crate::geometry::{CircumscribedPolygon, Obstacle, Shape};

/// A convex polygon, world frame, counter-clockwise, and how far the obstacle extends
/// beyond it (m).
#[derive(Clone, Debug, PartialEq)]
pub struct OrcaPolygon {
    /// The vertices (two for a segment).
    pub vertices: Vec<DVec2>,
    /// A segment's half thickness; 0 for the other shapes.
    pub rounding: f64,
}

/// Every obstacle's [`OrcaPolygon`], by index, made on first use (`None` for circles,
/// which ORCA treats as static robots or by the supporting half-plane).
///
/// Boxes and convex polygons are their own vertices and a segment its two end points
/// grown by its half thickness, so RVO2's construction on them is exact. An ellipse or a
/// superellipse is its contact polygon, the one the contact engine collides with
/// ([`CircumscribedPolygon::around`] at `simulation.collider_tolerance`): it contains the
/// true shape and lies within the tolerance (5e-4 m by default) of it, so ORCA keeps
/// robots off the shape rapier sees, at most that much farther from the true boundary
/// than it would for the shape itself. Making a polygon is deterministic, so which robot
/// (or thread) makes it first does not change it.
#[derive(Resource, Debug)]
pub struct OrcaPolygons {
    tolerance: f64,
    polygons: Vec<OnceLock<Option<OrcaPolygon>>>,
}

impl OrcaPolygons {
    /// Room for `count` obstacles, curved ones approximated within `tolerance` (m).
    pub fn new(count: usize, tolerance: f64) -> Self {
        Self {
            tolerance,
            polygons: (0..count).map(|_| OnceLock::new()).collect(),
        }
    }

    /// The polygon of obstacle `index` (`obstacle`), made on first call.
    pub fn get(&self, index: usize, obstacle: &Obstacle) -> Option<&OrcaPolygon> {
        self.polygons
            .get(index)?
            .get_or_init(|| polygon_of(obstacle, self.tolerance))
            .as_ref()
    }
}

/// The polygon of one obstacle.
fn polygon_of(obstacle: &Obstacle, tolerance: f64) -> Option<OrcaPolygon> {
    if let Some((vertices, rounding)) = obstacle.polygonal_core() {
        return Some(OrcaPolygon { vertices, rounding });
    }
    match obstacle.shape {
        Shape::Circle(_) => None,
        _ => Some(OrcaPolygon {
            vertices: CircumscribedPolygon::around(obstacle, tolerance).vertices,
            rounding: 0.0,
        }),
    }
}
