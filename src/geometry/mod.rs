//! Obstacle shapes, exact projection onto their boundaries, conservative colliders, and
//! the walls of an arena.

mod boundary_point;
mod box_arena;
mod bracketed_root;
mod capsule;
mod circle;
mod circumscribed_polygon;
mod convex_polygon;
mod ellipse;
mod obstacle;
mod obstacle_index;
mod rectangle;
mod shape;
mod superellipse;

pub use boundary_point::BoundaryPoint;
pub use box_arena::{BoxArena, WALL_NAMES};
pub use bracketed_root::bracketed_root;
pub use capsule::Capsule;
pub use circle::Circle;
pub use circumscribed_polygon::CircumscribedPolygon;
pub use convex_polygon::{ConvexPolygon, PolygonError};
pub use ellipse::Ellipse;
pub use obstacle::{Obstacle, Projection};
pub use obstacle_index::ObstacleIndex;
pub use rectangle::Rectangle;
pub use shape::Shape;
pub use superellipse::Superellipse;
