//! The built-in goal seeking: a plugin in the `Plan` stage like any user's planner.

use std::sync::Arc;

use bevy_ecs::prelude::{IntoScheduleConfigs, Query, Res, ResMut};
use bevy_ecs::query::Allow;
use glam::DVec2;
use swarmsim_api::config_checks::{check_keys, table};
use swarmsim_api::{
    Kinematics, OutputDirectory, Plugin, PluginContext, PluginError, Removed, Robot, RunStop,
    SenseSystems, StepSystems, SummaryExtras, flatten_summary,
};

use super::goal_progress::GoalProgress;
use super::goal_removal::{remove_arrived, removed_robots, restore_removed};
use super::goal_results_table::{GoalResultRow, GoalResults};
use super::goal_systems::{GoalTable, seek_goals, start_task, track_goals};
use super::navigation_metrics::{NavigationSummary, RobotOutcome, navigation_summary};
use super::stuck_detector::StuckDetector;
use crate::scenario::{OnArrival, Scenario};

/// The summary section this plugin writes.
const SECTION: &str = "navigation";

/// Robots with goals (`[[robots]] goal`, `[[spawn]] goal`, `[goals]`): in
/// [`StepSystems::Plan`] each one's `DesiredVelocity` becomes
/// [`goal_velocity`](super::goal_velocity) towards the point it heads for; in
/// [`StepSystems::Record`] waypoints, arrivals and path lengths are tracked and the run
/// stops once all have arrived (`[goals] stop_when_arrived`); with `on_arrival = "remove"`
/// arrived robots leave the world at the start of the next step
/// ([`remove_arrived`](super::goal_removal::remove_arrived)). When the run finishes it
/// writes the `navigation` summary section and the goals table (`goals.csv` or
/// `goals.parquet`). Without `[goals]` it installs
/// nothing.
#[derive(Debug, Default, Clone, Copy)]
pub struct GoalsPlugin;

impl Plugin for GoalsPlugin {
    fn name(&self) -> &'static str {
        "goals"
    }

    fn summary(&self) -> &'static str {
        "goal seeking in the Plan stage, arrivals, the navigation metrics (core stage, built when robots have goals)"
    }

    fn example_config(&self) -> &'static str {
        ""
    }

    fn always_built(&self) -> bool {
        true
    }

    fn summary_table(&self) -> Option<&'static str> {
        Some(crate::scenario::GOALS_TABLE)
    }

    fn summary_keys(&self) -> Vec<String> {
        let summary = serde_json::json!({ SECTION: NavigationSummary::default() });
        flatten_summary(&summary)
            .into_iter()
            .filter(|(_, leaf)| crate::model::is_testable(leaf))
            .map(|(key, _)| key)
            .collect()
    }

    fn build(&self, config: toml::Value, ctx: &mut PluginContext<'_>) -> Result<(), PluginError> {
        check_keys("", table("", &config)?, &[])?;
        let scenario = ctx.world.resource::<Scenario>();
        // `[goals]` without any goal still installs the stage, so that goals can be set
        // during the run (Python's `set_goals`).
        let Some(params) = scenario.navigation.params else {
            return Ok(());
        };
        let table = GoalTable {
            tasks: Arc::new(scenario.navigation.tasks.clone()),
            params,
        };
        let mut stuck = StuckDetector::new(
            scenario.steps,
            scenario.dt,
            params.stuck_window,
            params.stuck_distance,
        );
        let world = &mut *ctx.world;
        let robots: Vec<(bevy_ecs::entity::Entity, u32, DVec2)> = world
            .query::<(bevy_ecs::entity::Entity, &Robot, &Kinematics)>()
            .iter(world)
            .map(|(e, r, k)| (e, r.id, k.position))
            .collect();
        if stuck.snapshot_step == 0 {
            stuck.take_snapshot(robots.iter().map(|&(_, id, position)| (id, position)));
        }
        for &(entity, id, position) in &robots {
            if let Some(task) = table.task(id) {
                let progress = start_task(task, position, 0.0, params.arrival_radius);
                world.entity_mut(entity).insert(progress);
            }
        }
        world.insert_resource(table);
        world.insert_resource(stuck);
        world.init_resource::<GoalResults>();
        {
            let mut snapshot = ctx.snapshot();
            snapshot.component::<GoalProgress>("goals.progress");
            snapshot.resource::<StuckDetector>("goals.stuck");
            if params.on_arrival == OnArrival::Remove {
                // Saved as (step, id) pairs and removed again in that order on restore, so
                // the ECS tables come out as the run left them.
                snapshot.custom(
                    "goals.removed",
                    |world| swarmsim_api::snapshot::encode(&removed_robots(world)),
                    |world, bytes, _| {
                        restore_removed(
                            world,
                            &swarmsim_api::snapshot::decode::<Vec<(u64, u32)>>(bytes)?,
                        )
                    },
                );
            }
        }
        if params.on_arrival == OnArrival::Remove {
            ctx.step.add_systems(
                remove_arrived
                    .in_set(StepSystems::Sense)
                    .before(SenseSystems::Index),
            );
        }
        ctx.step.add_systems(seek_goals.in_set(StepSystems::Plan));
        ctx.step
            .add_systems(track_goals.in_set(StepSystems::Record));
        ctx.finish.add_systems(finish_navigation);
        Ok(())
    }
}

/// Writes the `navigation` section, and hands the goals table to the recording stage
/// ([`GoalResults`]), which writes it in the run's record format.
#[expect(
    clippy::too_many_arguments,
    reason = "one finishing system reads every resource the navigation summary comes from"
)]
pub fn finish_navigation(
    table: Res<GoalTable>,
    stuck: Res<StuckDetector>,
    stop: Res<RunStop>,
    output: Res<OutputDirectory>,
    mut results: ResMut<GoalResults>,
    mut extras: ResMut<SummaryExtras>,
    scenario: Res<Scenario>,
    robots: Query<(&Robot, &Kinematics, &GoalProgress), Allow<Removed>>,
) {
    let mut outcomes: Vec<RobotOutcome> = robots
        .iter()
        .filter_map(|(robot, k, p)| {
            let task = table.task(robot.id)?;
            // An arrived robot's path is completed by the straight stretch from where it
            // arrived to the goal, so that arriving anywhere on the arrival circle of a
            // straight path counts as a ratio of 1.
            let rest = p.arrival_point.map_or(0.0, |a| (task.goal() - a).length());
            Some(RobotOutcome {
                robot: robot.id,
                start: p.start,
                goal: task.goal(),
                straight: task.straight_length(p.start),
                path_length: p.path_length + rest,
                arrived_at: p.arrived_at,
                arrival_point: p.arrival_point,
                final_position: k.position,
                looping: task.looping,
                window_displacement: stuck.displacement(robot.id, k.position),
            })
        })
        .collect();
    outcomes.sort_by_key(|o| o.robot);
    let v0 = table.params.v0;
    let ended_by = stop.0.as_deref().unwrap_or("duration");
    let summary = navigation_summary(&outcomes, v0, ended_by, stuck.window, stuck.threshold);
    if output.0.is_some() {
        results.0 = outcomes
            .iter()
            .map(|o| {
                let is_stuck = summary.stuck.robots.iter().any(|s| s.robot == o.robot);
                GoalResultRow::of(o, v0, is_stuck)
            })
            .collect();
    }
    let mut section = serde_json::to_value(&summary).expect("the navigation summary serializes");
    // Robots of several groups: the same metrics over each group's robots.
    if scenario.heterogeneous() {
        let mut by_group = serde_json::Map::new();
        for (g, group) in scenario.groups.iter().enumerate() {
            let own: Vec<RobotOutcome> = outcomes
                .iter()
                .filter(|o| {
                    scenario
                        .robots
                        .get(o.robot as usize)
                        .map(|r| r.group as usize)
                        == Some(g)
                })
                .copied()
                .collect();
            if own.is_empty() {
                continue;
            }
            let metrics = navigation_summary(&own, v0, ended_by, stuck.window, stuck.threshold);
            by_group.insert(
                group.name.clone(),
                serde_json::to_value(&metrics).expect("the navigation summary serializes"),
            );
        }
        section["groups"] = serde_json::Value::Object(by_group);
    }
    extras.0.insert(SECTION.to_string(), section);
}
