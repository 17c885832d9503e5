//! The paper's sensor: collision vectors to everything within sensing range.

use glam::DVec2;
use swarmsim_api::{ContactSource, NeighborGrid, SensedContact};

use super::obstacle_grid::ObstacleGrid;

/// One robot's sensing parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorParams {
    /// Robot radius `r` (m).
    pub radius: f64,
    /// Sensing range `delta_c` (m).
    pub sensing_range: f64,
}

/// Fills `out` with every obstacle whose exact gap `||d|| - r` is at most `delta_c`,
/// then, when `robots` is given, every other robot sensed as a disk obstacle.
///
/// `d = q - q_P` points from the closest boundary point to the centre. If the centre is
/// inside an obstacle (a collision the controller could not prevent), `d` is reversed so
/// that the repulsion still points out of the obstacle; the gap is then negative.
pub fn sense_contacts(
    id: u32,
    q: DVec2,
    params: SensorParams,
    obstacles: &ObstacleGrid,
    robots: Option<&NeighborGrid>,
    out: &mut Vec<SensedContact>,
) {
    sense_all(id, q, params, obstacles, robots.map(|g| (g, None)), out);
}

/// Robots of differing radii: each neighbour's own radius, by id.
#[derive(Clone, Copy, Debug)]
pub struct NeighborRadii<'a> {
    /// Every robot's radius (m), by id.
    pub radii: &'a [f64],
    /// The largest of them (m).
    pub max: f64,
}

/// [`sense_contacts`], with `radii` when robots differ: another robot is then a disk of
/// its own radius `r_j`, so its gap is `||q_i - q_j|| - r_i - r_j` and the collision
/// vector runs from its rim. Without `radii` it is [`sense_contacts`].
pub fn sense_contacts_mixed(
    id: u32,
    q: DVec2,
    params: SensorParams,
    obstacles: &ObstacleGrid,
    robots: Option<&NeighborGrid>,
    radii: Option<NeighborRadii<'_>>,
    out: &mut Vec<SensedContact>,
) {
    sense_all(id, q, params, obstacles, robots.map(|g| (g, radii)), out);
}

fn sense_all(
    id: u32,
    q: DVec2,
    params: SensorParams,
    obstacles: &ObstacleGrid,
    robots: Option<(&NeighborGrid, Option<NeighborRadii<'_>>)>,
    out: &mut Vec<SensedContact>,
) {
    out.clear();
    let SensorParams {
        radius,
        sensing_range,
    } = params;
    let reach = radius + sensing_range;
    obstacles.for_each_near(q, reach, |index, obstacle| {
        // Obstacles provably beyond the reach would fail the gap test below.
        let Some(projection) = obstacle.project_within(q, reach) else {
            return;
        };
        let gap = projection.signed_distance - radius;
        if gap <= sensing_range {
            let outward = q - projection.point;
            out.push(SensedContact {
                collision_vector: if projection.signed_distance < 0.0 {
                    -outward
                } else {
                    outward
                },
                gap,
                source: ContactSource::Obstacle(index),
            });
        }
    });
    if let Some((grid, Some(mixed))) = robots {
        grid.for_each_within(q, radius + mixed.max + sensing_range, |other| {
            if other == id {
                return;
            }
            let other_radius = mixed.radii[other as usize];
            let centre = grid.position(other);
            let offset = q - centre;
            let distance = offset.length();
            let gap = distance - radius - other_radius;
            if gap > sensing_range {
                return;
            }
            let direction = if distance > 0.0 {
                offset / distance
            } else {
                DVec2::X
            };
            out.push(SensedContact {
                collision_vector: direction * (distance - other_radius).abs(),
                gap,
                source: ContactSource::Robot(other),
            });
        });
    } else if let Some((grid, None)) = robots {
        // Robots share one radius, so another robot is sensed when its centre is within
        // 2r + delta_c.
        grid.for_each_within(q, 2.0 * radius + sensing_range, |other| {
            if other == id {
                return;
            }
            let centre = grid.position(other);
            let offset = q - centre;
            let distance = offset.length();
            let direction = if distance > 0.0 {
                offset / distance
            } else {
                DVec2::X
            };
            out.push(SensedContact {
                // Measured from the other rim, always pointing away from the other centre.
                collision_vector: direction * (distance - radius).abs(),
                gap: distance - 2.0 * radius,
                source: ContactSource::Robot(other),
            });
        });
    }
}
