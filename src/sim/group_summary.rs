//! The `groups` section of `summary.json`: collisions, gaps and trapped robots of each
//! robot group, written when a scenario has more than one group.

pub use crate::model::GROUPS_SECTION;
use crate::model::{GroupCollisionCounts, GroupSummary, TrappedRobot};
use crate::record::{EventLog, GapMonitor};
use crate::scenario::Scenario;

/// The section for `scenario`'s groups, from each robot's gap record (by id) and the
/// trapped robots; `None` for a single group.
pub(super) fn group_section(
    scenario: &Scenario,
    log: &EventLog,
    monitors: &[(u32, &GapMonitor)],
    trapped: &[TrappedRobot],
) -> Option<serde_json::Value> {
    if !scenario.heterogeneous() {
        return None;
    }
    let group_of = |id: u32| {
        scenario
            .robots
            .get(id as usize)
            .map_or(0, |r| r.group as usize)
    };
    let mut groups: Vec<GroupSummary> = scenario
        .groups
        .iter()
        .enumerate()
        .map(|(g, group)| GroupSummary {
            name: group.name.clone(),
            robots: 0,
            radius: group.body.radius,
            mass: group.body.mass,
            sensing_range: group.body.sensing_range,
            kinematics: group.kinematics.name(),
            collisions: log
                .groups
                .as_ref()
                .map(|c| GroupCollisionCounts {
                    robot_obstacle: c.robot_obstacle[g],
                    robot_robot: c.robot_robot[g],
                })
                .unwrap_or_default(),
            analytic_robot_obstacle: 0,
            analytic_robot_robot: 0,
            min_gap: None,
            min_robot_gap: None,
            trapped: 0,
        })
        .collect();
    let min = |a: Option<f64>, b: f64| match a {
        _ if !b.is_finite() => a,
        Some(a) => Some(a.min(b)),
        None => Some(b),
    };
    for (id, monitor) in monitors {
        let own = group_of(*id);
        for (other, &n) in monitor
            .analytic_robot_collisions_by_group
            .iter()
            .enumerate()
        {
            groups[own].analytic_robot_robot += u64::from(n);
            if other != own
                && let Some(g) = groups.get_mut(other)
            {
                g.analytic_robot_robot += u64::from(n);
            }
        }
        let g = &mut groups[own];
        g.robots += 1;
        g.analytic_robot_obstacle += monitor.analytic_obstacle_collisions as u64;
        g.min_gap = min(g.min_gap, monitor.min_obstacle_gap);
        g.min_robot_gap = min(g.min_robot_gap, monitor.min_robot_gap);
    }
    for t in trapped {
        groups[group_of(t.robot)].trapped += 1;
    }
    // Group 0 holds no robot when every entry names its own group; it is left out then.
    groups.retain(|g| g.robots > 0);
    Some(serde_json::to_value(&groups).expect("the group summary serializes"))
}
