//! Refuses a scenario whose generators would need more memory than the machine has.

use crate::scenario::numeric_limits::{
    BYTES_PER_OBSTACLE, BYTES_PER_ROBOT, human_bytes, machine_memory, memory_estimate,
};
use crate::scenario::obstacle_field::requested_count;
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::ScenarioFile;

use super::checker::Checker;

impl Checker<'_> {
    /// Refuses, before anything is allocated, a scenario whose estimated memory exceeds
    /// the machine's, blaming the largest generator.
    pub(super) fn memory_fits(
        &self,
        file: &ScenarioFile,
        listed_robots: usize,
        listed_obstacles: usize,
    ) -> Result<(), ScenarioError> {
        let Some(available) = machine_memory() else {
            return Ok(());
        };
        let robots = file.spawn.iter().fold(listed_robots as u64, |n, g| {
            n.saturating_add(g.count as u64)
        });
        let obstacles = file
            .obstacle_field
            .iter()
            .fold(listed_obstacles as u64, |n, f| {
                n.saturating_add(requested_count(f) as u64)
            });
        let needed = memory_estimate(robots, obstacles);
        if needed <= available {
            return Ok(());
        }
        let largest_spawn = file.spawn.iter().enumerate().max_by_key(|(_, g)| g.count);
        let largest_field = file
            .obstacle_field
            .iter()
            .enumerate()
            .max_by_key(|(_, f)| requested_count(f));
        let spawn_bytes = largest_spawn.map_or(0, |(_, g)| g.count as u64 * BYTES_PER_ROBOT);
        let field_bytes =
            largest_field.map_or(0, |(_, f)| requested_count(f) as u64 * BYTES_PER_OBSTACLE);
        let (key, value) = match (largest_spawn, largest_field) {
            (Some((i, g)), _) if spawn_bytes >= field_bytes => {
                (format!("spawn[{i}].count"), g.count.to_string())
            }
            (_, Some((i, f))) => match f.count {
                Some(count) => (format!("obstacle_field[{i}].count"), count.to_string()),
                None => (
                    format!("obstacle_field[{i}].density"),
                    f.density.unwrap_or(0.0).to_string(),
                ),
            },
            _ => ("robots".to_string(), listed_robots.to_string()),
        };
        Err(self.error(
            &key,
            value,
            &format!(
                "the run would need about {} of memory ({robots} robots at {}, {obstacles} obstacles at {} each), more than this machine's {}",
                human_bytes(needed),
                human_bytes(BYTES_PER_ROBOT),
                human_bytes(BYTES_PER_OBSTACLE),
                human_bytes(available)
            ),
        ))
    }
}
