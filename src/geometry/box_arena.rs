//! A box arena: four straight walls around an axis-aligned rectangle of free space.

use glam::DVec2;

use super::obstacle::Obstacle;
use super::rectangle::Rectangle;
use super::shape::Shape;

/// The walls of a box arena, in the order [`BoxArena::walls`] returns them.
pub const WALL_NAMES: [&str; 4] = ["bottom", "right", "top", "left"];

/// An axis-aligned rectangle of free space enclosed by four walls.
///
/// The bottom and top walls run the full width including the corners; the left and right
/// walls fill the height between them. Walls therefore meet without overlapping: at each
/// corner a side wall's end face lies on the inner face of a bottom or top wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxArena {
    /// Corner of the free space with the smallest coordinates (the walls' inner faces).
    pub min: DVec2,
    /// Corner of the free space with the largest coordinates.
    pub max: DVec2,
    /// Thickness of every wall (m).
    pub wall_thickness: f64,
}

impl BoxArena {
    /// The four walls as box obstacles: bottom, right, top, left (counter-clockwise).
    pub fn walls(&self) -> [Obstacle; 4] {
        let (min, max, t) = (self.min, self.max, self.wall_thickness);
        let mid = 0.5 * (min + max);
        let half = 0.5 * (max - min);
        let wall = |center: DVec2, half_extents: DVec2| {
            Obstacle::new(Shape::Rectangle(Rectangle { half_extents }), center, 0.0)
        };
        let across = DVec2::new(half.x + t, 0.5 * t);
        let along = DVec2::new(0.5 * t, half.y);
        [
            wall(DVec2::new(mid.x, min.y - 0.5 * t), across),
            wall(DVec2::new(max.x + 0.5 * t, mid.y), along),
            wall(DVec2::new(mid.x, max.y + 0.5 * t), across),
            wall(DVec2::new(min.x - 0.5 * t, mid.y), along),
        ]
    }

    /// The corners of the free space, counter-clockwise from `min`, each with the two
    /// walls (indices into [`BoxArena::walls`]) that meet there.
    pub fn corners(&self) -> [(DVec2, [usize; 2]); 4] {
        let (min, max) = (self.min, self.max);
        [
            (min, [0, 3]),
            (DVec2::new(max.x, min.y), [0, 1]),
            (max, [1, 2]),
            (DVec2::new(min.x, max.y), [2, 3]),
        ]
    }

    /// The smallest gap from a disk of radius `r` at `center` to the walls' inner faces;
    /// negative when the disk crosses one or lies outside.
    pub fn clearance(&self, center: DVec2, r: f64) -> f64 {
        let low = center - self.min;
        let high = self.max - center;
        low.min(high).min_element() - r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walls_enclose_the_free_space_and_touch_at_corners() {
        let arena = BoxArena {
            min: DVec2::new(-1.0, -2.0),
            max: DVec2::new(3.0, 1.0),
            wall_thickness: 0.25,
        };
        let walls = arena.walls();
        // Inner faces: the free-space corners are on the boundary of two walls each.
        for (corner, [a, b]) in arena.corners() {
            for w in [a, b] {
                let d = walls[w].project(corner).signed_distance;
                assert!(d.abs() < 1e-15, "corner {corner} wall {w}: {d}");
            }
        }
        // A point just inside the free space is outside every wall; just outside a face,
        // inside that wall.
        let inside = DVec2::new(2.999, 0.999);
        assert!(walls.iter().all(|w| !w.contains(inside)));
        assert!(walls[1].contains(DVec2::new(3.001, 0.0)));
        assert!(walls[0].contains(DVec2::new(-1.2, -2.1)));
        assert!((arena.clearance(DVec2::new(0.0, 0.0), 0.1) - 0.9).abs() < 1e-15);
    }
}
