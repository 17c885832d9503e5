//! Obstacle shapes, exact projection onto their boundaries, and conservative colliders.

mod boundary_point;
mod bracketed_root;
mod circle;
mod circumscribed_polygon;
mod ellipse;
mod obstacle;
mod obstacle_index;
mod shape;
mod superellipse;

pub use boundary_point::BoundaryPoint;
pub use bracketed_root::bracketed_root;
pub use circle::Circle;
pub use circumscribed_polygon::CircumscribedPolygon;
pub use ellipse::Ellipse;
pub use obstacle::{Obstacle, Projection};
pub use obstacle_index::ObstacleIndex;
pub use shape::Shape;
pub use superellipse::Superellipse;
