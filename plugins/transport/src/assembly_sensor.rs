//! What a transport robot senses: the closest obstacle to its part of the payload+robot assembly.
//!
//! A robot welded (or pinned) to a payload is one body with it. Its obstacle sensor covers
//! its own disk and its share of the payload rim, so that an obstacle the payload is about
//! to hit is sensed before contact even where no robot disk leads.

use glam::DVec2;
use swarmsim_api::ObstacleField;

use crate::payload_frame::PayloadFrame;
use crate::rim_search::RimBlocks;

/// Which part of the assembly a robot's sensor covers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SensingCoverage {
    /// Its own disk and its share of the payload rim (the design; the default).
    #[default]
    Assembly,
    /// Only its own disk, as a free robot would sense: kept to measure what covering
    /// the payload buys.
    OwnDisk,
}

/// The closest sensed obstacle: the paper's `delta*` and `e_d*`, measured from the
/// assembly part that is closest to it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AssemblyContact {
    /// Gap between the assembly part and the obstacle (m), `<= 0` in contact.
    pub gap: f64,
    /// Unit vector from the obstacle towards the assembly part (the direction `e_d`).
    pub direction: DVec2,
    /// Obstacle index.
    pub obstacle: u32,
    /// `true` when the closest part is the payload rim, `false` for the robot's disk.
    pub on_rim: bool,
}

/// The unit vector pointing out of the obstacle at `closest`, seen from `point`.
fn away_from_obstacle(point: DVec2, closest: DVec2, signed_distance: f64) -> DVec2 {
    let v = point - closest;
    if signed_distance < 0.0 {
        -v.normalize_or_zero()
    } else {
        v.normalize_or_zero()
    }
}

/// Keeps `candidate` if it is closer than `best` (ties to the lower obstacle index).
fn keep_closest(best: &mut Option<AssemblyContact>, candidate: AssemblyContact) {
    let better = best.is_none_or(|b| {
        candidate
            .gap
            .total_cmp(&b.gap)
            .then(candidate.obstacle.cmp(&b.obstacle))
            == std::cmp::Ordering::Less
    });
    if better {
        *best = Some(candidate);
    }
}

/// The assembly part a robot senses from.
#[derive(Clone, Copy, Debug)]
pub struct SensedBody<'a> {
    /// The robot's centre (m).
    pub centre: DVec2,
    /// The robot's radius (m).
    pub radius: f64,
    /// The robot's rim share and the payload's current frame; `None` senses only the
    /// disk.
    pub rim: Option<(&'a RimBlocks, PayloadFrame)>,
}

/// The closest obstacle within `sensing_range` of `body`, or `None`.
pub fn sense_assembly(
    field: &dyn ObstacleField,
    body: SensedBody<'_>,
    sensing_range: f64,
) -> Option<AssemblyContact> {
    let mut best = None;
    field.for_each_near(
        body.centre,
        body.radius + sensing_range,
        &mut |obstacle, closest, sd| {
            let gap = sd - body.radius;
            if gap <= sensing_range {
                keep_closest(
                    &mut best,
                    AssemblyContact {
                        gap,
                        direction: away_from_obstacle(body.centre, closest, sd),
                        obstacle,
                        on_rim: false,
                    },
                );
            }
        },
    );
    if let Some((rim, frame)) = body.rim
        && let Some(hit) = rim.closest(field, &frame, sensing_range)
    {
        keep_closest(
            &mut best,
            AssemblyContact {
                gap: hit.gap,
                direction: away_from_obstacle(hit.point, hit.closest, hit.gap),
                obstacle: hit.obstacle,
                on_rim: true,
            },
        );
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One disk obstacle, for tests.
    struct Disk {
        centre: DVec2,
        radius: f64,
    }

    impl ObstacleField for Disk {
        fn for_each_near(&self, point: DVec2, _reach: f64, visit: &mut dyn FnMut(u32, DVec2, f64)) {
            let d = point - self.centre;
            visit(
                0,
                self.centre + self.radius * d.normalize(),
                d.length() - self.radius,
            );
        }
    }

    #[test]
    fn the_rim_senses_an_obstacle_the_robot_disk_is_far_from() {
        let field = Disk {
            centre: DVec2::new(0.8, 0.0),
            radius: 0.2,
        };
        let frame = PayloadFrame {
            position: DVec2::ZERO,
            angle: 0.0,
        };
        let rim = RimBlocks::new(vec![DVec2::new(0.5, 0.0), DVec2::new(0.0, 0.5)]);
        let robot = SensedBody {
            centre: DVec2::new(0.0, 0.5),
            radius: 0.1,
            rim: Some((&rim, frame)),
        };
        let c = sense_assembly(&field, robot, 0.5).unwrap();
        assert!(c.on_rim && (c.gap - 0.1).abs() < 1e-12, "{c:?}");
        assert!((c.direction - DVec2::new(-1.0, 0.0)).length() < 1e-12);
        // The robot's own disk is 0.643 m from the obstacle: beyond its 0.5 m range.
        assert!(sense_assembly(&field, SensedBody { rim: None, ..robot }, 0.5).is_none());
        let own = sense_assembly(&field, SensedBody { rim: None, ..robot }, 0.7).unwrap();
        assert!(
            !own.on_rim && (own.gap - (0.8f64.hypot(0.5) - 0.3)).abs() < 1e-12,
            "{own:?}"
        );
    }
}
