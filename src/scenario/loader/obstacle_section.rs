//! One `[[obstacles]]` entry: its shape's values checked, its obstacle built.

use crate::geometry::{
    Capsule, Circle, ConvexPolygon, Ellipse, Obstacle, PolygonError, Rectangle, Shape, Superellipse,
};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::ObstacleEntry;

use super::checker::Checker;

impl Checker<'_> {
    /// Obstacle `i` of `[[obstacles]]`: every coordinate a bounded point, every size a
    /// bounded length.
    pub(super) fn obstacle(
        &self,
        i: usize,
        entry: &ObstacleEntry,
    ) -> Result<Obstacle, ScenarioError> {
        let key = |field: &str| format!("obstacles[{i}].{field}");
        Ok(match *entry {
            ObstacleEntry::Box {
                center,
                size,
                rotation_deg,
            } => Obstacle::new(
                Shape::Rectangle(Rectangle {
                    half_extents: 0.5 * self.length_pair(&key("size"), size, "side lengths")?,
                }),
                self.point(&key("center"), center)?,
                self.finite(&key("rotation_deg"), rotation_deg)?
                    .to_radians(),
            ),
            ObstacleEntry::Segment {
                from,
                to,
                thickness,
            } => {
                let a = self.point(&key("from"), from)?;
                let b = self.point(&key("to"), to)?;
                let thickness = self.length(&key("thickness"), thickness)?;
                let length = a.distance(b);
                if length <= 0.0 {
                    return Err(self.error(
                        &key("to"),
                        format!("{to:?}"),
                        "equals `from`: a segment must have a length greater than zero (use a circle for a round post)",
                    ));
                }
                Obstacle::new(
                    Shape::Capsule(Capsule {
                        half_length: 0.5 * length,
                        radius: 0.5 * thickness,
                    }),
                    0.5 * (a + b),
                    (b - a).to_angle(),
                )
            }
            ObstacleEntry::Polygon { ref vertices } => self.polygon(i, vertices)?,
            ObstacleEntry::Circle { center, radius } => Obstacle::new(
                Shape::Circle(Circle {
                    radius: self.length(&key("radius"), radius)?,
                }),
                self.point(&key("center"), center)?,
                0.0,
            ),
            ObstacleEntry::Ellipse {
                center,
                semi_axes,
                rotation_deg,
            } => Obstacle::new(
                Shape::Ellipse(Ellipse {
                    semi_axes: self.length_pair(&key("semi_axes"), semi_axes, "semi-axes")?,
                }),
                self.point(&key("center"), center)?,
                self.finite(&key("rotation_deg"), rotation_deg)?
                    .to_radians(),
            ),
            ObstacleEntry::Superellipse {
                center,
                semi_axes,
                exponent,
                rotation_deg,
            } => {
                if !(exponent.is_finite() && exponent > 1.0) {
                    return Err(self.error(
                        &key("exponent"),
                        exponent,
                        "must be a finite number greater than 1 (the shape is strictly convex only then)",
                    ));
                }
                Obstacle::new(
                    Shape::Superellipse(Superellipse {
                        semi_axes: self.length_pair(&key("semi_axes"), semi_axes, "semi-axes")?,
                        exponent,
                    }),
                    self.point(&key("center"), center)?,
                    self.finite(&key("rotation_deg"), rotation_deg)?
                        .to_radians(),
                )
            }
        })
    }

    /// A `polygon` obstacle: every vertex a bounded point, the whole convex.
    pub(super) fn polygon(
        &self,
        i: usize,
        vertices: &[Vec<f64>],
    ) -> Result<Obstacle, ScenarioError> {
        let key = format!("obstacles[{i}].vertices");
        let mut points = Vec::with_capacity(vertices.len());
        for (j, v) in vertices.iter().enumerate() {
            let vertex_key = format!("{key}[{j}]");
            let pair = <[f64; 2]>::try_from(v.as_slice()).map_err(|_| {
                self.error(
                    &vertex_key,
                    format!("{v:?}"),
                    "must be a pair [x, y] of two numbers",
                )
            })?;
            points.push(self.point(&vertex_key, pair)?);
        }
        let (polygon, center) = ConvexPolygon::from_world_vertices(&points).map_err(|e| {
            let at = match e {
                PolygonError::TooFewVertices(_) => key.clone(),
                PolygonError::RepeatedVertex(j)
                | PolygonError::Collinear(j)
                | PolygonError::NotConvex(j)
                | PolygonError::SelfIntersecting(j) => format!("{key}[{j}]"),
            };
            let written = match e {
                PolygonError::TooFewVertices(_) => format!("{vertices:?}"),
                _ => "…".to_string(),
            };
            self.error(&at, written, &format!("not a convex polygon: {e}"))
        })?;
        Ok(Obstacle::new(Shape::Polygon(polygon), center, 0.0))
    }
}
