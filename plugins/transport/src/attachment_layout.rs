//! Where the robots hold the payload, and which part of its rim each robot watches.

use std::f64::consts::{PI, TAU};

use glam::DVec2;
use swarmsim_api::{ContactThresholds, PluginConfigError};

use crate::payload_frame::PayloadFrame;
use crate::payload_geometry::PayloadGeometry;

/// The attachment points and the rim sectors, in the payload's local frame.
#[derive(Clone, Debug, PartialEq)]
pub struct AttachmentLayout {
    /// Each robot's anchor: its centre, on the payload boundary (m).
    pub anchors: Vec<DVec2>,
    /// Each robot's share of the rim: the rim samples whose polar angle is closer to its
    /// attachment angle than to any other robot's (ties to the earlier robot), ordered
    /// along the rim from one end of the share to the other.
    pub rim_shares: Vec<Vec<DVec2>>,
}

/// Absolute difference of two angles, in `[0, pi]`.
fn angular_distance(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d).min(PI)
}

impl AttachmentLayout {
    /// The layout of robots of radius `robot_radius` at the polar angles `angles` (rad),
    /// with the rim sampled every `spacing` metres. Robots whose disks would touch are an
    /// error naming both angles.
    pub fn new(
        geometry: &PayloadGeometry,
        angles: &[f64],
        robot_radius: f64,
        spacing: f64,
    ) -> Result<Self, PluginConfigError> {
        let anchors: Vec<DVec2> = angles
            .iter()
            .map(|&a| geometry.boundary_at_polar_angle(a))
            .collect();
        let clearance = 2.0 * robot_radius + ContactThresholds::TOUCH;
        for i in 0..anchors.len() {
            for j in i + 1..anchors.len() {
                let distance = (anchors[i] - anchors[j]).length();
                if distance <= clearance {
                    return Err(PluginConfigError::new(
                        "payload.attach_angles_deg",
                        format!(
                            "robots at {}° and {}° would be {distance:.6} m apart, centre to centre: they \
                             must be more than 2r = {} m apart so that their disks do not touch",
                            angles[i].to_degrees(),
                            angles[j].to_degrees(),
                            2.0 * robot_radius
                        ),
                    ));
                }
            }
        }
        let mut rim_shares = vec![Vec::new(); anchors.len()];
        for sample in geometry.rim_samples(spacing) {
            let polar = sample.to_angle();
            let owner = (0..angles.len())
                .min_by(|&a, &b| {
                    angular_distance(polar, angles[a])
                        .total_cmp(&angular_distance(polar, angles[b]))
                        .then(a.cmp(&b))
                })
                .expect("at least one attachment");
            rim_shares[owner].push(sample);
        }
        for (share, &angle) in rim_shares.iter_mut().zip(angles) {
            let offset = |p: &DVec2| (p.to_angle() - angle + PI).rem_euclid(TAU) - PI;
            share.sort_by(|a, b| offset(a).total_cmp(&offset(b)));
        }
        Ok(Self {
            anchors,
            rim_shares,
        })
    }

    /// World positions of the anchors for the payload at `frame`.
    pub fn world_anchors(&self, frame: &PayloadFrame) -> Vec<DVec2> {
        self.anchors.iter().map(|&a| frame.to_world(a)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmsim_api::PayloadShape;

    #[test]
    fn shares_partition_the_rim_by_nearest_attachment_angle() {
        let g = PayloadGeometry(PayloadShape::Disk { radius: 0.5 });
        let angles: Vec<f64> = [150.0f64, 180.0, 210.0]
            .iter()
            .map(|d| d.to_radians())
            .collect();
        let layout = AttachmentLayout::new(&g, &angles, 0.1, 0.005).unwrap();
        let total: usize = layout.rim_shares.iter().map(Vec::len).sum();
        assert_eq!(total, g.rim_samples(0.005).len());
        // The middle robot watches 165..195 degrees; the outer two split the rest at 0.
        for p in &layout.rim_shares[1] {
            let deg = p.to_angle().to_degrees().rem_euclid(360.0);
            assert!((165.0..=195.0).contains(&deg), "{deg}");
        }
        for p in &layout.rim_shares[0] {
            let deg = p.to_angle().to_degrees().rem_euclid(360.0);
            assert!(deg <= 165.0 + 1e-9, "{deg}");
        }
        assert!((layout.anchors[1] - DVec2::new(-0.5, 0.0)).length() < 1e-12);
    }

    #[test]
    fn touching_robots_are_rejected() {
        let g = PayloadGeometry(PayloadShape::Disk { radius: 0.5 });
        let angles = [0.0, 20f64.to_radians()];
        let e = AttachmentLayout::new(&g, &angles, 0.1, 0.005).unwrap_err();
        assert_eq!(e.key, "payload.attach_angles_deg");
        assert!(e.message.contains("0° and 20°"), "{e}");
        assert!(AttachmentLayout::new(&g, &[0.0, 30f64.to_radians()], 0.1, 0.005).is_ok());
    }
}
