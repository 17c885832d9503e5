//! Generated robot groups: grids, uniform random rectangles and disks, and rings.

use std::collections::HashMap;

use glam::DVec2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

use swarmsim_api::ContactThresholds;

use crate::geometry::ObstacleIndex;

use super::numeric_limits::{MAX_PLACEMENT_ATTEMPTS, packing_bound};
use super::schema::{SpawnEntry, SpawnKind};
use super::validated_scenario::RobotInit;

/// A spawn failure: the offending field of the group (empty for the group) and why.
pub type SpawnError = (&'static str, String);

/// Draws one candidate position; `None` rejects the draw.
type Sampler = Box<dyn Fn(&mut ChaCha8Rng) -> Option<DVec2>>;

/// Accepted positions with their robots' radii, bucketed for spacing checks.
struct Placed {
    cell: f64,
    buckets: HashMap<(i64, i64), Vec<(DVec2, f64)>>,
    /// The largest radius placed so far (m).
    max_radius: f64,
}

impl Placed {
    fn new(cell: f64) -> Self {
        Self {
            cell,
            buckets: HashMap::new(),
            max_radius: 0.0,
        }
    }

    fn key(&self, p: DVec2) -> (i64, i64) {
        (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        )
    }

    /// Whether a robot of radius `radius` at `p` is at least `spacing` from every
    /// centre and clear of every rim: a larger robot placed before may need more room
    /// than `spacing` (within one radius, `spacing` exceeds the diameter).
    fn clear_of(&self, p: DVec2, spacing: f64, radius: f64) -> bool {
        let (cx, cy) = self.key(p);
        let touch = radius + self.max_radius + ContactThresholds::TOUCH;
        let reach = (spacing.max(touch) / self.cell).ceil() as i64;
        let clear = |&(q, r): &(DVec2, f64)| {
            let d = (q - p).length();
            d >= spacing && d > radius + r + ContactThresholds::TOUCH
        };
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                if let Some(points) = self.buckets.get(&(cx + dx, cy + dy))
                    && !points.iter().all(clear)
                {
                    return false;
                }
            }
        }
        true
    }

    fn insert(&mut self, p: DVec2, radius: f64) {
        let key = self.key(p);
        self.max_radius = self.max_radius.max(radius);
        self.buckets.entry(key).or_default().push((p, radius));
    }
}

/// Places the robots of `group`, clear of obstacles (gap above `clearance`) and of
/// `existing` robots (centres at least `min_spacing` apart, rims clear). `body` is the
/// group's index and every group's radius, by index.
pub fn spawn_group(
    group: &SpawnEntry,
    body: (u32, &[f64]),
    clearance: f64,
    obstacles: &ObstacleIndex,
    existing: &[RobotInit],
    rng: &mut ChaCha8Rng,
) -> Result<Vec<RobotInit>, SpawnError> {
    let (group_index, radii) = body;
    let radius = radii[group_index as usize];
    let spacing = group.min_spacing;
    let mut placed = Placed::new(spacing);
    for r in existing {
        placed.insert(r.position, radii[r.group as usize]);
    }
    let free = |p: DVec2, placed: &Placed| {
        let mut clear = true;
        obstacles.for_each_near(p, radius + clearance, |_, o| {
            if o.project(p).signed_distance - radius <= clearance {
                clear = false;
            }
        });
        clear && placed.clear_of(p, spacing, radius)
    };
    let (area, perimeter) = match group.kind {
        SpawnKind::Grid | SpawnKind::Random => {
            let (min, max) = rectangle(group)?;
            let size = max - min;
            (size.x * size.y, 2.0 * (size.x + size.y))
        }
        SpawnKind::Disk | SpawnKind::Ring => {
            let r = group.radius.unwrap_or(0.0);
            (std::f64::consts::PI * r * r, std::f64::consts::TAU * r)
        }
    };
    // More robots than the densest packing holds can never be placed; saying so at once
    // saves drawing millions of candidates.
    let most = packing_bound(area, perimeter, spacing).floor();
    if group.count as f64 > most {
        return Err((
            "count",
            format!(
                "cannot place {} robots {spacing} m apart in this region after 0 attempts: even the densest packing holds at most {most}",
                group.count
            ),
        ));
    }
    let positions = match group.kind {
        SpawnKind::Grid => {
            let (min, max) = rectangle(group)?;
            grid_positions(group, min, max, rng, |p| free(p, &placed))?
        }
        SpawnKind::Ring => {
            let (center, r) = disk(group)?;
            let mut out = Vec::with_capacity(group.count);
            for i in 0..group.count {
                let angle = std::f64::consts::TAU * i as f64 / group.count as f64;
                let p = center + DVec2::from_angle(angle) * r;
                if !free(p, &placed) {
                    return Err((
                        "count",
                        format!(
                            "cannot place {} robots {spacing} m apart on a circle of radius {r} m: robot {i} at ({}, {}) is too close to an obstacle or another robot (neighbours on the circle are {} m apart)",
                            group.count,
                            p.x,
                            p.y,
                            2.0 * r * (std::f64::consts::PI / group.count as f64).sin()
                        ),
                    ));
                }
                placed.insert(p, radius);
                out.push(p);
            }
            out
        }
        SpawnKind::Random | SpawnKind::Disk => {
            let sample: Sampler = if group.kind == SpawnKind::Random {
                let (min, max) = rectangle(group)?;
                Box::new(move |rng: &mut ChaCha8Rng| {
                    Some(DVec2::new(
                        rng.random_range(min.x..=max.x),
                        rng.random_range(min.y..=max.y),
                    ))
                })
            } else {
                let (center, r) = disk(group)?;
                Box::new(move |rng: &mut ChaCha8Rng| {
                    let rho = r * rng.random::<f64>().sqrt();
                    let p = center
                        + DVec2::from_angle(rng.random_range(0.0..std::f64::consts::TAU)) * rho;
                    // Rounding can put a point on the rim a hair outside; such a draw is
                    // rejected like any other.
                    ((p - center).length() <= r).then_some(p)
                })
            };
            let attempts = group
                .count
                .saturating_mul(200)
                .saturating_add(1000)
                .min(MAX_PLACEMENT_ATTEMPTS);
            let mut out = Vec::with_capacity(group.count);
            for _ in 0..attempts {
                if out.len() == group.count {
                    break;
                }
                if let Some(p) = sample(rng)
                    && free(p, &placed)
                {
                    placed.insert(p, radius);
                    out.push(p);
                }
            }
            if out.len() < group.count {
                return Err((
                    "count",
                    format!(
                        "cannot place {} robots {} m apart in this region clear of obstacles after {attempts} attempts (placed {})",
                        group.count,
                        spacing,
                        out.len()
                    ),
                ));
            }
            out
        }
    };
    Ok(positions
        .into_iter()
        .map(|position| {
            let mut velocity = DVec2::from(group.velocity);
            if group.random_speed > 0.0 {
                let speed = group.random_speed * rng.random::<f64>();
                velocity += DVec2::from_angle(rng.random_range(0.0..std::f64::consts::TAU)) * speed;
            }
            RobotInit {
                position,
                velocity,
                heading: None,
                group: group_index,
            }
        })
        .collect())
}

/// The centre and radius of a disk or ring spawn.
fn disk(group: &SpawnEntry) -> Result<(DVec2, f64), SpawnError> {
    let center = DVec2::from(
        group
            .center
            .ok_or(("center", "this spawn kind needs `center`".to_string()))?,
    );
    let r = group
        .radius
        .ok_or(("radius", "this spawn kind needs `radius`".to_string()))?;
    if !(r.is_finite() && r > 0.0 && center.is_finite()) {
        return Err((
            "radius",
            format!("radius {r} and centre must be finite, radius > 0"),
        ));
    }
    Ok((center, r))
}

fn rectangle(group: &SpawnEntry) -> Result<(DVec2, DVec2), SpawnError> {
    let min = DVec2::from(
        group
            .min
            .ok_or(("min", "this spawn kind needs `min`".to_string()))?,
    );
    let max = DVec2::from(
        group
            .max
            .ok_or(("max", "this spawn kind needs `max`".to_string()))?,
    );
    if !(min.is_finite() && max.is_finite()) || max.x < min.x || max.y < min.y {
        return Err((
            "max",
            format!("region min {min:?} / max {max:?} must be finite with max >= min"),
        ));
    }
    Ok((min, max))
}

/// The widest regular grid, centred in the region, with at least `count` free points;
/// the first `count` in row-major order are taken.
fn grid_positions(
    group: &SpawnEntry,
    min: DVec2,
    max: DVec2,
    rng: &mut ChaCha8Rng,
    free: impl Fn(DVec2) -> bool,
) -> Result<Vec<DVec2>, SpawnError> {
    let size = max - min;
    let count = group.count;
    let mut spacing = (size.x * size.y / count.max(1) as f64)
        .sqrt()
        .max(group.min_spacing);
    if !spacing.is_finite() || spacing <= 0.0 {
        spacing = group.min_spacing;
    }
    let mut tries = 0usize;
    loop {
        tries += 1;
        let cols = (size.x / spacing).floor() as usize + 1;
        let rows = (size.y / spacing).floor() as usize + 1;
        if cols.saturating_mul(rows) >= count {
            let margin = 0.5 * (size - DVec2::new((cols - 1) as f64, (rows - 1) as f64) * spacing);
            // Half the slack between neighbours keeps them `min_spacing` apart; the margin
            // keeps every centre inside the region.
            let jitter = group
                .jitter
                .min(0.5 * (spacing - group.min_spacing))
                .min(margin.min_element())
                .max(0.0);
            let offset = min + margin;
            let mut out = Vec::with_capacity(count);
            'rows: for j in 0..rows {
                for i in 0..cols {
                    let mut p = offset + DVec2::new(i as f64, j as f64) * spacing;
                    if jitter > 0.0 {
                        p += DVec2::new(
                            rng.random_range(-jitter..=jitter),
                            rng.random_range(-jitter..=jitter),
                        );
                    }
                    if free(p) {
                        out.push(p);
                        if out.len() == count {
                            break 'rows;
                        }
                    }
                }
            }
            if out.len() == count {
                return Ok(out);
            }
        }
        let next = spacing * 0.97;
        if next < group.min_spacing {
            if spacing > group.min_spacing {
                spacing = group.min_spacing;
                continue;
            }
            return Err((
                "count",
                format!(
                    "cannot place {count} robots on a grid with spacing >= {} in this region [{}, {}] x [{}, {}] clear of obstacles after {tries} attempts (one per grid spacing)",
                    group.min_spacing, min.x, max.x, min.y, max.y
                ),
            ));
        }
        spacing = next;
    }
}
