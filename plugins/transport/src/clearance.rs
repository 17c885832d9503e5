//! Ground-truth clearance of the payload and its robots to the obstacles, from exact geometry.

use glam::DVec2;
use swarmsim_api::{ObstacleField, PayloadShape};

use crate::payload_frame::PayloadFrame;
use crate::payload_geometry::PayloadGeometry;
use crate::rim_search::RimBlocks;

/// The payload's smallest gap to any obstacle, if one is within `reach` (m).
///
/// Exact for a disk (the gap of a disk to a convex set is the centre's distance minus the
/// radius). For a rectangle or an ellipse it is the smallest signed distance over the rim
/// samples `rim`, which exceeds the true gap by at most `h^2 / (8 rho)` for a
/// sample spacing `h` and a radius of curvature `rho` of the closer of the two boundaries
/// near the closest pair (the search over the samples is exact, see [`RimBlocks`]); an obstacle whose closest point to the centre lies inside the
/// payload counts as overlap (gap 0) even if it falls between samples.
pub fn payload_clearance(
    field: &dyn ObstacleField,
    geometry: &PayloadGeometry,
    rim: &RimBlocks,
    frame: &PayloadFrame,
    reach: f64,
) -> Option<f64> {
    let mut best = None;
    let bound = geometry.bounding_radius();
    let mut near = false;
    let mut overlap = false;
    field.for_each_near(
        frame.position,
        bound + reach,
        &mut |_, closest, sd| match geometry.0 {
            PayloadShape::Disk { radius } => lower(&mut best, sd - radius, reach),
            _ => {
                near |= sd <= bound + reach;
                overlap |= sd <= 0.0 || geometry.contains(frame.to_local(closest));
            }
        },
    );
    if near {
        if let Some(hit) = rim.closest(field, frame, reach) {
            lower(&mut best, hit.gap, reach);
        }
        if overlap {
            lower(&mut best, 0.0, reach);
        }
    }
    best
}

/// Lowers `best` to `gap` when the gap is within `reach`.
fn lower(best: &mut Option<f64>, gap: f64, reach: f64) {
    if gap <= reach {
        *best = Some(best.map_or(gap, |b: f64| b.min(gap)));
    }
}

/// The smallest gap of a robot disk at `centre` to any obstacle, if one is within `reach`.
pub fn robot_clearance(
    field: &dyn ObstacleField,
    centre: DVec2,
    radius: f64,
    reach: f64,
) -> Option<f64> {
    let mut best = None;
    field.for_each_near(centre, radius + reach, &mut |_, _, sd| {
        lower(&mut best, sd - radius, reach)
    });
    best
}
