//! What a replay embeds: a small JSON description of the run, and the robots' positions
//! and speed errors as quantised binary arrays.

use glam::DVec2;
use serde::Serialize;

use crate::plot::{CollisionEventKind, RunRecord, TrajectoryTable, WorldBox, obstacle_outline};

/// Most robot-frames embedded; longer runs keep every `stride`-th frame so the page
/// stays a few tens of megabytes (5 bytes per robot-frame before base64).
pub const MAX_EMBEDDED_SAMPLES: usize = 4_000_000;

/// Quantised coordinate of a robot that has no row in a frame.
pub const ABSENT_POSITION: u16 = u16::MAX;

/// Obstacle outlines have chords of at most this fraction of the world box's larger
/// side: below a pixel even when zoomed in several times.
const OUTLINE_RESOLUTION: f64 = 1.0 / 5000.0;

/// The run described in JSON for the viewer.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ReplayMeta {
    /// Scenario name.
    pub scenario: String,
    /// Number of robots.
    pub robots: usize,
    /// Number of embedded frames.
    pub frames: usize,
    /// Recorded frames per embedded frame.
    pub stride: usize,
    /// Time of each embedded frame (s).
    pub times: Vec<f64>,
    /// Robot radius (m): `[robot] radius`, the largest one when `radii` is given.
    pub radius: f64,
    /// Each robot's radius (m), by id, when the run's robots have different ones
    /// (`robots.csv`); absent otherwise, every robot having `radius`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub radii: Vec<f64>,
    /// Each robot's sensing range (m), by id, given with `radii`.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sensing_ranges: Vec<f64>,
    /// Sensing range `delta_c` (m), measured from the robot's rim (`[robot]`'s; see
    /// `sensing_ranges`).
    pub sensing_range: f64,
    /// Desired velocity (m/s).
    pub v_des: [f64; 2],
    /// Speed error (m/s) shown with the last colour; larger errors saturate.
    pub speed_error_cap: f64,
    /// `[min_x, min_y, max_x, max_y]` (m): the quantisation box of positions.
    pub bounds: [f64; 4],
    /// Obstacle outlines, each `[x0, y0, x1, y1, ...]` (m), closed.
    pub obstacles: Vec<Vec<f64>>,
    /// Collisions `[t, kind, x, y]`, kind 0 robot-obstacle and 1 robot-robot, in time order.
    pub collisions: Vec<[f64; 4]>,
    /// Trapped robots `[id, x, y]`.
    pub trapped: Vec<[f64; 3]>,
    /// Each robot's last goal `[id, x, y, arrival time]` (m, s); the time is -1 for a
    /// robot that never arrived.
    pub goals: Vec<[f64; 4]>,
    /// The robots drawn without a heading line in a run whose other robots have one
    /// (their `headings` bytes are placeholders); absent when none.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub without_heading: Vec<usize>,
}

/// Everything a replay page embeds.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayData {
    /// The description.
    pub meta: ReplayMeta,
    /// Little-endian `u16` pairs `(x, y)` per robot per frame, `0..=65534` across
    /// `meta.bounds`, [`ABSENT_POSITION`] for a missing row.
    pub positions: Vec<u8>,
    /// `|v - v_des|` per robot per frame, `0..=255` across `[0, speed_error_cap]`.
    pub speed_errors: Vec<u8>,
    /// The heading per robot per frame, `0..=255` across `[-pi, pi)` (1.4 degrees a
    /// step), when the trajectory has a `theta` column; empty otherwise.
    pub headings: Vec<u8>,
}

/// `theta` (rad) as one of 256 steps around the circle from `-pi`.
pub fn quantise_heading(theta: f64) -> u8 {
    let turns = (theta + std::f64::consts::PI) / std::f64::consts::TAU;
    // `rem_euclid` folds an angle of exactly `pi` (or any outside the range) back in.
    ((turns * 256.0).round() as i64).rem_euclid(256) as u8
}

impl ReplayData {
    /// Packs `record`, whose trajectory is `table`.
    pub fn pack(record: &RunRecord, table: &TrajectoryTable) -> Self {
        let scenario = &record.scenario;
        let robots = table.robots;
        let stride = (table.frames() * robots)
            .div_ceil(MAX_EMBEDDED_SAMPLES)
            .max(1);
        let frames: Vec<usize> = (0..table.frames()).step_by(stride).collect();
        let v_des = scenario.controller.v_des;
        let world = world_box(record, table);
        let extent = (world.max - world.min).max(DVec2::splat(1e-9));
        let error =
            |s: &crate::plot::RobotSample| (DVec2::new(s.vx as f64, s.vy as f64) - v_des).length();
        let cap = if v_des.length() > 0.0 {
            v_des.length()
        } else {
            table
                .samples
                .iter()
                .filter(|s| s.is_present())
                .map(error)
                .fold(0.0, f64::max)
                .max(1e-3)
        };
        let mut positions = Vec::with_capacity(frames.len() * robots * 4);
        let mut speed_errors = Vec::with_capacity(frames.len() * robots);
        let with_headings = table.has_headings();
        let mut headings = Vec::with_capacity(if with_headings {
            frames.len() * robots
        } else {
            0
        });
        for &frame in &frames {
            for s in table.frame(frame) {
                let (qx, qy, qe) = if s.is_present() {
                    let u = (DVec2::new(s.x as f64, s.y as f64) - world.min) / extent;
                    let quantise = |v: f64| (v.clamp(0.0, 1.0) * 65534.0).round() as u16;
                    let e = ((error(s) / cap).clamp(0.0, 1.0) * 255.0).round() as u8;
                    (quantise(u.x), quantise(u.y), e)
                } else {
                    (ABSENT_POSITION, ABSENT_POSITION, 0)
                };
                positions.extend_from_slice(&qx.to_le_bytes());
                positions.extend_from_slice(&qy.to_le_bytes());
                speed_errors.push(qe);
                if with_headings {
                    let theta = f64::from(s.theta);
                    headings.push(if theta.is_nan() {
                        0
                    } else {
                        quantise_heading(theta)
                    });
                }
            }
        }
        let chord = OUTLINE_RESOLUTION * extent.max_element();
        let round = |v: f64| (v * 1e5).round() / 1e5;
        let meta = ReplayMeta {
            scenario: record.summary.title(),
            robots,
            frames: frames.len(),
            stride,
            times: frames.iter().map(|&f| table.times[f]).collect(),
            radius: record.largest_radius(),
            radii: record.radii.clone(),
            sensing_ranges: record.sensing_ranges.clone(),
            sensing_range: scenario.sensing_range,
            v_des: [v_des.x, v_des.y],
            speed_error_cap: cap,
            bounds: [world.min.x, world.min.y, world.max.x, world.max.y],
            obstacles: scenario
                .obstacles
                .iter()
                .map(|o| {
                    obstacle_outline(o, chord)
                        .into_iter()
                        .flat_map(|p| [round(p.x), round(p.y)])
                        .collect()
                })
                .collect(),
            collisions: record
                .collisions
                .iter()
                .map(|c| {
                    let kind = match c.kind {
                        CollisionEventKind::RobotObstacle => 0.0,
                        CollisionEventKind::RobotRobot => 1.0,
                    };
                    [c.t, kind, round(c.x), round(c.y)]
                })
                .collect(),
            trapped: record
                .summary
                .trapped
                .robots
                .iter()
                .map(|t| [t.robot as f64, t.x, t.y])
                .collect(),
            goals: record
                .goals
                .iter()
                .map(|g| {
                    let arrived = g.time_to_goal_s.unwrap_or(-1.0);
                    [g.robot as f64, g.goal_x, g.goal_y, arrived]
                })
                .collect(),
            without_heading: table.robots_without_heading(),
        };
        Self {
            meta,
            positions,
            speed_errors,
            headings,
        }
    }
}

/// Every recorded position and every obstacle, with room for the sensing circles.
fn world_box(record: &RunRecord, table: &TrajectoryTable) -> WorldBox {
    let positions = table
        .samples
        .iter()
        .filter(|s| s.is_present())
        .map(|s| DVec2::new(s.x as f64, s.y as f64));
    let obstacles = record.scenario.obstacles.iter().flat_map(|o| {
        let h = o.aabb_half_extents();
        [o.center - h, o.center + h]
    });
    let goals = record.goals.iter().map(|g| DVec2::new(g.goal_x, g.goal_y));
    WorldBox::around(positions.chain(obstacles).chain(goals))
        .unwrap_or(WorldBox {
            min: DVec2::splat(-1.0),
            max: DVec2::splat(1.0),
        })
        .grown(
            record.largest_radius()
                + record
                    .sensing_ranges
                    .iter()
                    .copied()
                    .fold(record.scenario.sensing_range, f64::max),
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_are_quantised_around_the_circle_from_minus_pi() {
        use std::f64::consts::{FRAC_PI_2, PI};
        assert_eq!(quantise_heading(-PI), 0);
        assert_eq!(quantise_heading(-FRAC_PI_2), 64);
        assert_eq!(quantise_heading(0.0), 128);
        assert_eq!(quantise_heading(FRAC_PI_2), 192);
        // Just below pi is one step from -pi, the same direction: it wraps to 0.
        assert_eq!(quantise_heading(PI - 1e-6), 0);
        assert_eq!(quantise_heading(PI - PI / 128.0), 255);
    }
}
