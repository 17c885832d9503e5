//! Ground truth from exact geometry: per-robot minimum gaps, analytic collisions and
//! closest-obstacle switches.

use bevy_ecs::prelude::Component;
use swarmsim_api::{ContactSource, ContactThresholds, Percept};

/// What one robot has been through, updated from its exact percept every step.
#[derive(Component, Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GapMonitor {
    /// Smallest exact gap to any obstacle so far (m); infinite if none was ever sensed.
    pub min_obstacle_gap: f64,
    /// Smallest rim-to-rim gap to any other robot so far (m); infinite if never near one.
    pub min_robot_gap: f64,
    /// Times the closest sensed obstacle changed from one obstacle to another.
    pub switches: u32,
    /// Starts of exact touches (gap <= 0, within [`ContactThresholds::TOUCH`]) with
    /// obstacles; a touch lasts until the gap exceeds the release distance.
    pub analytic_obstacle_collisions: u32,
    /// Starts of exact overlaps with robots of higher id (each pair counted once).
    pub analytic_robot_collisions: u32,
    /// In a run of several groups, the starts counted in `analytic_robot_collisions` by
    /// the other robot's group (indexed by group, as long as the highest one met); empty
    /// otherwise. The summary's `groups` counts each pair under both robots' groups.
    #[serde(default)]
    pub analytic_robot_collisions_by_group: Vec<u32>,
    last_closest: Option<u32>,
    overlapping: Vec<ContactSource>,
}

impl Default for GapMonitor {
    fn default() -> Self {
        Self {
            min_obstacle_gap: f64::INFINITY,
            min_robot_gap: f64::INFINITY,
            switches: 0,
            analytic_obstacle_collisions: 0,
            analytic_robot_collisions: 0,
            analytic_robot_collisions_by_group: Vec::new(),
            last_closest: None,
            overlapping: Vec::new(),
        }
    }
}

impl GapMonitor {
    /// Updates from the exact contacts of robot `id`: its percept, plus robot overlaps the
    /// robot itself does not sense (`extra_robot_gaps`, used when robots do not avoid
    /// each other). `groups`, each robot's group by id in a run of several groups,
    /// splits the robot-robot touches by the other robot's group.
    pub fn observe(
        &mut self,
        id: u32,
        percept: &Percept,
        extra_robot_gaps: &[(u32, f64)],
        thresholds: ContactThresholds,
        groups: Option<&[u32]>,
    ) {
        for c in &percept.contacts {
            match c.source {
                ContactSource::Obstacle(_) => {
                    self.min_obstacle_gap = self.min_obstacle_gap.min(c.gap)
                }
                ContactSource::Robot(_) => self.min_robot_gap = self.min_robot_gap.min(c.gap),
            }
        }
        for &(_, gap) in extra_robot_gaps {
            self.min_robot_gap = self.min_robot_gap.min(gap);
        }
        let touch = ContactThresholds::TOUCH;
        let release = thresholds.release;
        let touching_now = percept.contacts.iter().any(|c| c.gap <= touch)
            || extra_robot_gaps.iter().any(|&(_, gap)| gap <= touch);
        // Touches are rare; only then is the per-pair bookkeeping (and its allocation) done.
        if touching_now || !self.overlapping.is_empty() {
            let gap_of = |source: ContactSource| {
                percept
                    .contacts
                    .iter()
                    .filter(|c| c.source == source)
                    .map(|c| c.gap)
                    .chain(
                        extra_robot_gaps
                            .iter()
                            .filter(|&&(other, _)| ContactSource::Robot(other) == source)
                            .map(|&(_, gap)| gap),
                    )
                    .fold(f64::INFINITY, f64::min)
            };
            // Ongoing touches end only beyond the release distance.
            self.overlapping.retain(|&s| gap_of(s) <= release);
            let new_touches = percept
                .contacts
                .iter()
                .filter(|c| c.gap <= touch)
                .map(|c| c.source)
                .chain(
                    extra_robot_gaps
                        .iter()
                        .filter(|&&(_, gap)| gap <= touch)
                        .map(|&(other, _)| ContactSource::Robot(other)),
                );
            // Walked, not collected: a crowd has thousands of touching robots every step.
            for source in new_touches {
                if !self.overlapping.contains(&source) {
                    match source {
                        ContactSource::Obstacle(_) => self.analytic_obstacle_collisions += 1,
                        ContactSource::Robot(other) if other > id => {
                            self.analytic_robot_collisions += 1;
                            if let Some(&group) = groups.and_then(|g| g.get(other as usize)) {
                                let by_group = &mut self.analytic_robot_collisions_by_group;
                                if by_group.len() <= group as usize {
                                    by_group.resize(group as usize + 1, 0);
                                }
                                by_group[group as usize] += 1;
                            }
                        }
                        ContactSource::Robot(_) => {}
                    }
                    self.overlapping.push(source);
                }
            }
        }
        let closest = percept.closest_obstacle().map(|c| match c.source {
            ContactSource::Obstacle(i) => i,
            ContactSource::Robot(_) => unreachable!("closest_obstacle returns obstacles"),
        });
        if let (Some(before), Some(after)) = (self.last_closest, closest)
            && before != after
        {
            self.switches += 1;
        }
        self.last_closest = closest;
    }
}
