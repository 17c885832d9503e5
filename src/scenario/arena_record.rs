//! The arena of a scenario as `summary.json` records it.

use crate::model::ArenaRecord;

use super::validated_scenario::Scenario;

impl ArenaRecord {
    /// The record of `scenario`'s arena, if it has one.
    pub fn of(scenario: &Scenario) -> Option<Self> {
        let (arena, first) = (scenario.arena?, scenario.first_wall()? as u32);
        Some(Self {
            kind: "box",
            min: arena.min.to_array(),
            max: arena.max.to_array(),
            wall_thickness: arena.wall_thickness,
            walls: [first, first + 1, first + 2, first + 3],
        })
    }
}
