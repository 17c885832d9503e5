//! `swarmsim check` per robot group: each group's own `delta_e`, `p` bounds and head-on
//! clearance, when a scenario has more than one group.

use serde::Serialize;

use crate::scenario::{ControllerParams, RobotGroup, Scenario};

use super::check_report::CheckReport;

/// The bounds of one group, from the whole check run on the scenario as if every robot
/// were of that group.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupCheck {
    /// The group's name.
    pub name: String,
    /// Robot radius (m).
    pub radius: f64,
    /// Hand-point look-ahead `l` of a differential-drive group (m); null otherwise.
    pub look_ahead: Option<f64>,
    /// The radius the group's bounds use (m): `r`, or `r + l` for a differential drive.
    pub safety_radius: f64,
    /// Sensing range (m).
    pub sensing_range: f64,
    /// Gains `k`, `k_R` and `p`.
    pub k: f64,
    /// Repulsion gain.
    pub k_r: f64,
    /// Potential shape.
    pub p: f64,
    /// Equilibrium gap, Eq. (5) corrected (m).
    pub delta_e: f64,
    /// The largest `p` of Eq. (49) at `delta_s = r`.
    pub p_max_theorem: Option<f64>,
    /// The largest `p` of Eq. (49) over the sensed obstacle pairs.
    pub p_max_geometric: Option<f64>,
    /// The group's `p` meets the geometric bound.
    pub p_ok: bool,
    /// Head-on clearance, Eq. (26) (m); 0 on collision.
    pub headon_min_gap: f64,
    /// The group's head-on robot reaches the obstacle.
    pub headon_collides: bool,
    /// Preconditions that fail for this group.
    pub preconditions_failed: Vec<&'static str>,
    /// Every bound holds: no precondition fails and the head-on robot stops short.
    pub holds: bool,
}

/// `scenario` as if every robot were of `group`: its body, kinematics and gains in
/// `[robot]` and `[controller]`, and one group.
fn as_group(scenario: &Scenario, group: &RobotGroup) -> Scenario {
    let mut one = scenario.clone();
    one.robot_radius = group.body.radius;
    one.robot_mass = group.body.mass;
    one.sensing_range = group.body.sensing_range;
    one.kinematics = group.kinematics;
    one.controller = ControllerParams {
        k: group.gains.k,
        k_r: group.gains.k_r,
        p: group.gains.p,
        max_speed: group.gains.max_speed,
        max_force: group.gains.max_force,
        ..scenario.controller
    };
    one.groups = vec![RobotGroup {
        name: group.name.clone(),
        ..group.clone()
    }];
    for r in &mut one.robots {
        r.group = 0;
    }
    one
}

/// Each group's bounds (groups without robots left out); `None` for one group.
pub fn group_checks(scenario: &Scenario, v0: Option<f64>) -> Option<Vec<GroupCheck>> {
    if !scenario.heterogeneous() {
        return None;
    }
    let checks = scenario
        .groups
        .iter()
        .enumerate()
        .filter(|(g, _)| scenario.robots.iter().any(|r| r.group as usize == *g))
        .map(|(_, group)| {
            let report = CheckReport::for_scenario(&as_group(scenario, group), v0);
            GroupCheck {
                name: group.name.clone(),
                radius: report.robot_radius,
                look_ahead: report.look_ahead,
                safety_radius: report.safety_radius,
                sensing_range: report.sensing_range,
                k: report.k,
                k_r: report.k_r,
                p: report.p,
                delta_e: report.delta_e,
                p_max_theorem: report.p_max_theorem,
                p_max_geometric: report.p_max_geometric,
                p_ok: report.p_ok,
                headon_min_gap: report.headon_min_gap,
                headon_collides: report.headon_collides,
                holds: report.preconditions_failed.is_empty() && !report.headon_collides,
                preconditions_failed: report.preconditions_failed,
            }
        })
        .collect();
    Some(checks)
}
