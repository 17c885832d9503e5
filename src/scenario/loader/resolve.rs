//! The loader's order of work: every section checked, the listed entries built, the
//! generators expanded and checked, the start checked, the scenario assembled.

use crate::model::NoiseTable;
use crate::scenario::goal_rules::{GoalWorld, resolve_navigation};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::ScenarioFile;
use crate::scenario::validated_scenario::{RobotInit, Scenario, SimulationParams};

use super::ScenarioOverrides;
use super::checker::Checker;
use super::generate::{GeneratedLayout, ListedEntries};
use super::group_section::GroupTable;

impl Checker<'_> {
    /// The scenario `file` describes, every value checked; `source` is its text.
    pub(super) fn resolve(
        &self,
        file: ScenarioFile,
        source: String,
    ) -> Result<Scenario, ScenarioError> {
        self.name(&file.name)?;
        let timing = self.simulation(&file.simulation)?;
        let robot = self.robot(&file)?;
        let noise = self.noise_sections(&file, robot.sensor)?;
        let controller = self.controller(&file.controller, timing.dt)?;
        let table = self.robot_groups(&file, &robot, &controller)?;
        let max_radius = table.max_radius();
        let listed = self.listed_entries(&file, &table)?;
        self.check_listed_headings(&listed, &table)?;
        let arena = listed.arena;
        let GeneratedLayout {
            obstacles,
            deviations,
            max_deviation,
            robots,
            groups,
            names,
        } = self.generate(&file, listed, &table, timing.collider_tolerance)?;
        let radii: Vec<f64> = robots.iter().map(|r| table.radius(r.group)).collect();
        if let Some(arena) = &arena {
            self.check_inside_arena(arena, &robots, &radii, &groups)?;
        }
        self.check_clearances(&robots, &radii, &obstacles, &deviations, &groups, &names)?;
        let goal_world = GoalWorld {
            obstacles: &obstacles,
            arena: arena.as_ref(),
            radius: max_radius,
        };
        let navigation = resolve_navigation(&file, &robots, &groups, &goal_world)
            .map_err(|e| self.error(&e.key, e.value, &e.message))?;
        self.check_resolution(
            &robots,
            obstacles.obstacles(),
            controller.v_des,
            timing.dt,
            &groups,
            &names,
        )?;
        let checkpoint_every = file
            .output
            .checkpoint_every
            .map(|s| self.positive("output.checkpoint_every", s))
            .transpose()?;
        let sim = &file.simulation;
        Ok(Scenario {
            path: self.path.to_path_buf(),
            source,
            robots,
            groups: table.groups,
            robot_radius: robot.radius,
            robot_mass: robot.mass,
            sensing_range: robot.sensing_range,
            kinematics: robot.kinematics,
            sensor: robot.sensor,
            noise: NoiseTable {
                default: noise.default,
                groups: groups
                    .iter()
                    .zip(noise.groups)
                    .filter_map(|(range, params)| Some((range.clone(), params?)))
                    .collect(),
            },
            obstacles,
            arena,
            max_collider_deviation: max_deviation,
            controller,
            dt: timing.dt,
            steps: timing.steps,
            seed: sim.seed,
            simulation: SimulationParams {
                record_every: sim.record_every,
                substeps: sim.substeps,
                collider_tolerance: timing.collider_tolerance,
                engine_bodies: sim.engine_bodies,
                robot_contacts: sim.robot_contacts,
                trap_time: sim.trap_time,
                trap_speed: sim.trap_speed.unwrap_or(0.01 * controller.v_des.length()),
                trap_speed_given: sim.trap_speed.is_some(),
            },
            write_trajectory: file.output.trajectory,
            checkpoint_every,
            overrides: ScenarioOverrides::default(),
            record_format: self.record_format(file.output.format)?,
            plugins: file.plugins,
            expectations: Vec::new(),
            navigation,
            name: file.name,
        })
    }

    /// Refuses a `heading` on a listed robot whose kinematics has none.
    fn check_listed_headings(
        &self,
        listed: &ListedEntries,
        table: &GroupTable,
    ) -> Result<(), ScenarioError> {
        let with_heading = listed.robots.iter().enumerate().find_map(|(i, r)| {
            let model = table.groups[table.listed[i] as usize].kinematics;
            (!model.has_heading()).then_some((i, r.heading?))
        });
        let Some((i, h)) = with_heading else {
            return Ok(());
        };
        let model = table.groups[table.listed[i] as usize].kinematics;
        Err(self.error(
            &format!("robots[{i}].heading"),
            h,
            &format!(
                "only differential-drive robots have a heading, and this robot's kinematics is {:?}",
                model.name()
            ),
        ))
    }

    /// Builds the listed obstacles, robots and arena, and checks every generator's table
    /// and the memory the generators would need before any of them runs.
    fn listed_entries(
        &self,
        file: &ScenarioFile,
        table: &GroupTable,
    ) -> Result<ListedEntries, ScenarioError> {
        let obstacles = file
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| self.obstacle(i, o))
            .collect::<Result<Vec<_>, _>>()?;
        let robots = file
            .robots
            .iter()
            .enumerate()
            .map(|(i, r)| {
                Ok(RobotInit {
                    position: self.point(&format!("robots[{i}].position"), r.position)?,
                    velocity: self.velocity(&format!("robots[{i}].velocity"), r.velocity)?,
                    heading: r
                        .heading
                        .map(|h| self.finite(&format!("robots[{i}].heading"), h))
                        .transpose()?,
                    group: table.listed[i],
                })
            })
            .collect::<Result<Vec<_>, ScenarioError>>()?;
        for (i, field) in file.obstacle_field.iter().enumerate() {
            self.obstacle_field_entry(i, field)?;
        }
        for (i, group) in file.spawn.iter().enumerate() {
            self.spawn_entry(i, group, table.radius(table.spawned[i]))?;
        }
        self.memory_fits(file, robots.len(), obstacles.len())?;
        let arena = file
            .arena
            .as_ref()
            .map(|a| self.arena(a, table.max_radius()))
            .transpose()?;
        Ok(ListedEntries {
            obstacles,
            robots,
            arena,
        })
    }
}
