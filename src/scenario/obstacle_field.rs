//! Generated obstacle fields: Poisson-disk placement of random strictly convex shapes with
//! a guaranteed smallest gap between obstacle boundaries.

use std::collections::HashMap;

use glam::DVec2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use swarmsim_api::NeighborGrid;

use crate::geometry::{
    Circle, ConvexPolygon, Ellipse, Obstacle, ObstacleIndex, Rectangle, Shape, Superellipse,
};

use super::numeric_limits::{MAX_PLACEMENT_ATTEMPTS, packing_bound};
use super::schema::{ObstacleFieldEntry, ShapeKind};
use super::validated_scenario::RobotInit;

/// A field failure: the index of the `[[obstacle_field]]` table, the offending key of it,
/// and why.
pub type FieldError = (usize, &'static str, String);

/// Bounding circles of the obstacles generated so far, bucketed for gap checks.
struct PlacedCircles {
    cell: f64,
    largest_radius: f64,
    buckets: HashMap<(i64, i64), Vec<(DVec2, f64)>>,
}

impl PlacedCircles {
    fn key(&self, p: DVec2) -> (i64, i64) {
        (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        )
    }

    /// `true` when a disk of `radius` at `center` keeps `gap` from every placed circle.
    fn clear_of(&self, center: DVec2, radius: f64, gap: f64) -> bool {
        let reach = radius + self.largest_radius + gap;
        let rings = (reach / self.cell).ceil() as i64;
        let (cx, cy) = self.key(center);
        for dy in -rings..=rings {
            for dx in -rings..=rings {
                if let Some(circles) = self.buckets.get(&(cx + dx, cy + dy))
                    && circles
                        .iter()
                        .any(|&(c, r)| (c - center).length() < radius + r + gap)
                {
                    return false;
                }
            }
        }
        true
    }

    fn insert(&mut self, center: DVec2, radius: f64) {
        self.largest_radius = self.largest_radius.max(radius);
        let key = self.key(center);
        self.buckets.entry(key).or_default().push((center, radius));
    }
}

/// The number of obstacles `field` asks for: `count`, or `density` times the region's area,
/// rounded.
pub fn requested_count(field: &ObstacleFieldEntry) -> usize {
    match (field.count, field.density) {
        (Some(count), _) => count,
        (None, Some(density)) => {
            let size = DVec2::from(field.max) - DVec2::from(field.min);
            (density * size.x * size.y).round() as usize
        }
        (None, None) => 0,
    }
}

/// The largest bounding radius a shape of `field` can have: a superellipse's corner
/// reaches `sqrt(2)` times its larger semi-axis as the exponent grows, a box's corner
/// `sqrt(1 + aspect^2)` times its half length.
fn largest_bounding_radius(field: &ObstacleFieldEntry) -> f64 {
    let corner = if field.shapes.contains(&ShapeKind::Superellipse)
        || field.shapes.contains(&ShapeKind::Box)
    {
        std::f64::consts::SQRT_2
    } else {
        1.0
    };
    field.size[1] * corner
}

/// Draws one shape of `field`. Every draw of a field takes the same number of values from
/// `rng`, whatever the shape, so one attempt never shifts the numbers of the next; the
/// polygon side count is drawn only by fields that list polygons, so the draws of other
/// fields are those they always were.
fn draw_obstacle(field: &ObstacleFieldEntry, rng: &mut ChaCha8Rng) -> Obstacle {
    let center = DVec2::new(
        rng.random_range(field.min[0]..=field.max[0]),
        rng.random_range(field.min[1]..=field.max[1]),
    );
    let kind = field.shapes[rng.random_range(0..field.shapes.len())];
    let size = rng.random_range(field.size[0]..=field.size[1]);
    let aspect = rng.random_range(field.aspect[0]..=field.aspect[1]);
    let exponent = rng.random_range(field.exponent[0]..=field.exponent[1]);
    let rotation = rng.random_range(0.0..std::f64::consts::PI);
    let sides = if field.shapes.contains(&ShapeKind::Polygon) {
        rng.random_range(field.sides[0]..=field.sides[1])
    } else {
        0
    };
    let semi_axes = DVec2::new(size, size * aspect);
    let shape = match kind {
        ShapeKind::Box => Shape::Rectangle(Rectangle {
            half_extents: semi_axes,
        }),
        // A regular polygon of circumradius `size`, squeezed by `aspect` across: an
        // affine image of a convex polygon is convex, counter-clockwise still.
        ShapeKind::Polygon => Shape::Polygon(ConvexPolygon::from_local_ccw(
            (0..sides)
                .map(|i| {
                    DVec2::from_angle(std::f64::consts::TAU * i as f64 / sides as f64) * semi_axes
                })
                .collect(),
        )),
        ShapeKind::Segment => unreachable!("fields are checked not to list segments"),
        ShapeKind::Circle => Shape::Circle(Circle { radius: size }),
        ShapeKind::Ellipse => Shape::Ellipse(Ellipse { semi_axes }),
        ShapeKind::Superellipse => Shape::Superellipse(Superellipse {
            semi_axes,
            exponent,
        }),
    };
    let rotation = if kind == ShapeKind::Circle {
        0.0
    } else {
        rotation
    };
    Obstacle::new(shape, center, rotation)
}

/// Expands every `[[obstacle_field]]` of `fields`, in order, into obstacles.
///
/// Each obstacle keeps its field's `min_gap` from the boundary of every obstacle placed
/// before it (the `listed` obstacles, earlier fields, earlier obstacles of its field), and
/// its bounding circle keeps `min_gap` from the rim of every listed robot. Candidates are
/// drawn uniformly in the region and kept when clear (random sequential adsorption, a
/// Poisson-disk process); at most `200 * count + 1000` are drawn per field.
pub fn generate_obstacle_fields(
    fields: &[ObstacleFieldEntry],
    listed: &[Obstacle],
    robots: &[RobotInit],
    robot_radius: f64,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<Obstacle>, FieldError> {
    let mut out = Vec::new();
    if fields.is_empty() {
        return Ok(out);
    }
    let largest = fields
        .iter()
        .map(largest_bounding_radius)
        .fold(0.0, f64::max);
    let widest_gap = fields.iter().map(|f| f.min_gap).fold(0.0, f64::max);
    let mut placed = PlacedCircles {
        cell: 2.0 * largest + widest_gap,
        largest_radius: 0.0,
        buckets: HashMap::new(),
    };
    let listed_index = ObstacleIndex::new(listed.to_vec());
    let mut robot_grid = NeighborGrid::default();
    if !robots.is_empty() {
        robot_grid.rebuild(
            largest + robot_radius + widest_gap,
            robots.iter().map(|r| (r.position, r.velocity)),
        );
    }
    for (f, field) in fields.iter().enumerate() {
        let count = requested_count(field);
        let gap = field.min_gap;
        let attempts = count
            .saturating_mul(200)
            .saturating_add(1000)
            .min(MAX_PLACEMENT_ATTEMPTS);
        // Bounding circles are at least `size[0]` in radius and keep `gap` apart: more
        // than the densest packing of such disks can never be placed.
        let size = DVec2::from(field.max) - DVec2::from(field.min);
        let most = packing_bound(
            size.x * size.y,
            2.0 * (size.x + size.y),
            2.0 * field.size[0] + gap,
        )
        .floor();
        if count as f64 > most {
            return Err((
                f,
                "count",
                format!(
                    "cannot place {count} obstacles {gap} m apart in this region [{}, {}] x [{}, {}] after 0 attempts: even the densest packing holds at most {most}",
                    field.min[0], field.max[0], field.min[1], field.max[1]
                ),
            ));
        }
        let mut made = 0;
        for _ in 0..attempts {
            if made == count {
                break;
            }
            let candidate = draw_obstacle(field, rng);
            let center = candidate.center;
            let radius = candidate.shape.bounding_radius();
            if !placed.clear_of(center, radius, gap) {
                continue;
            }
            let mut clear = true;
            listed_index.for_each_near(center, radius + gap, |_, o| {
                clear &= o.project(center).signed_distance >= radius + gap;
            });
            robot_grid.for_each_within(center, radius + robot_radius + gap, |_| clear = false);
            if clear {
                placed.insert(center, radius);
                out.push(candidate);
                made += 1;
            }
        }
        if made < count {
            return Err((
                f,
                "count",
                format!(
                    "cannot place {count} obstacles {gap} m apart in this region [{}, {}] x [{}, {}] after {attempts} attempts (placed {made})",
                    field.min[0], field.max[0], field.min[1], field.max[1]
                ),
            ));
        }
    }
    Ok(out)
}
