//! The generate-and-check phase: obstacle fields are generated around the listed
//! obstacles and walls, every contact polygon is built and held to the tolerance, and the
//! spawn groups are placed clear of it all.

use std::ops::Range;
use std::sync::Arc;

use swarmsim_api::ContactThresholds;

use crate::geometry::{BoxArena, CircumscribedPolygon, Obstacle, ObstacleIndex};
use crate::scenario::numeric_limits::readable_number;
use crate::scenario::obstacle_field::{generate_obstacle_fields, requested_count};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::ScenarioFile;
use crate::scenario::spawn::spawn_group;
use crate::scenario::validated_scenario::RobotInit;

use super::checker::Checker;
use super::group_section::GroupTable;
use super::obstacle_names::ObstacleNames;

/// The entries the file lists itself, checked: the generators place around them.
pub(super) struct ListedEntries {
    /// `[[obstacles]]`, in file order.
    pub(super) obstacles: Vec<Obstacle>,
    /// `[[robots]]`, in file order.
    pub(super) robots: Vec<RobotInit>,
    /// `[arena]`, if the file has one.
    pub(super) arena: Option<BoxArena>,
}

/// Every obstacle and robot of the run, generators expanded, contact polygons checked.
pub(super) struct GeneratedLayout {
    /// The one index of the run: spawning, the clearance checks, sensing, physics and
    /// plugins all share it.
    pub(super) obstacles: Arc<ObstacleIndex>,
    /// Each obstacle's contact-polygon deviation from its true shape (m).
    pub(super) deviations: Vec<f64>,
    /// The largest of `deviations` (0 without obstacles).
    pub(super) max_deviation: f64,
    /// Listed robots first, then each spawn group's.
    pub(super) robots: Vec<RobotInit>,
    /// The robots each spawn group placed, in file order.
    pub(super) groups: Vec<Range<usize>>,
    /// How messages name each obstacle.
    pub(super) names: ObstacleNames,
}

impl Checker<'_> {
    /// Expands the generators around `listed` and checks what they made.
    pub(super) fn generate(
        &self,
        file: &ScenarioFile,
        listed: ListedEntries,
        table: &GroupTable,
        tolerance: f64,
    ) -> Result<GeneratedLayout, ScenarioError> {
        let walls = listed.arena.map(|a| a.walls());
        // Generated obstacles keep clear of the largest robot, whichever it is.
        let (obstacles, names) = self.obstacle_fields(
            file,
            listed.obstacles,
            walls,
            &listed.robots,
            table.max_radius(),
        )?;
        let deviations = self.contact_polygons(&obstacles, &names, tolerance)?;
        let index = Arc::new(ObstacleIndex::new(obstacles));
        let max_deviation = deviations.iter().copied().fold(0.0, f64::max);
        let mut robots = listed.robots;
        let groups = self.spawn_groups(
            file,
            table,
            max_deviation.max(tolerance) + ContactThresholds::TOUCH,
            &index,
            &mut robots,
        )?;
        Ok(GeneratedLayout {
            obstacles: index,
            deviations,
            max_deviation,
            robots,
            groups,
            names,
        })
    }

    /// The listed obstacles, then the generated ones, then the arena's walls.
    fn obstacle_fields(
        &self,
        file: &ScenarioFile,
        mut obstacles: Vec<Obstacle>,
        walls: Option<[Obstacle; 4]>,
        robots: &[RobotInit],
        radius: f64,
    ) -> Result<(Vec<Obstacle>, ObstacleNames), ScenarioError> {
        let listed = obstacles.len();
        // Generated obstacles keep their gap from the walls as from listed obstacles,
        // though the walls are numbered after them.
        let mut before_fields = obstacles.clone();
        before_fields.extend(walls.iter().flatten().cloned());
        let mut field_rng = swarmsim_api::seeded_rng(file.simulation.seed, "obstacle_field");
        let generated = generate_obstacle_fields(
            &file.obstacle_field,
            &before_fields,
            robots,
            radius,
            &mut field_rng,
        )
        .map_err(|(f, key, message)| {
            let field = &file.obstacle_field[f];
            self.error(
                &format!("obstacle_field[{f}].{key}"),
                requested_count(field),
                &message,
            )
        })?;
        obstacles.extend(generated);
        let first_wall = walls.is_some().then_some(obstacles.len());
        obstacles.extend(walls.into_iter().flatten());
        let names = ObstacleNames {
            listed,
            field_counts: file.obstacle_field.iter().map(requested_count).collect(),
            first_wall,
        };
        Ok((obstacles, names))
    }

    /// Each obstacle's contact-polygon deviation, every one within `tolerance`.
    fn contact_polygons(
        &self,
        obstacles: &[Obstacle],
        names: &ObstacleNames,
        tolerance: f64,
    ) -> Result<Vec<f64>, ScenarioError> {
        let deviations = collider_deviations(obstacles, tolerance);
        // Refinement stops at a vertex cap; a shape it cannot follow closely enough would
        // have a contact polygon further out than promised.
        // Written so that a NaN deviation (a shape too large for f64) fails it too.
        if let Some((i, deviation)) = deviations
            .iter()
            .enumerate()
            .find(|(_, d)| !(d.is_finite() && **d <= tolerance))
        {
            return Err(self.error(
                &names.key(i),
                "…",
                &format!(
                    "{} has a contact polygon that stays {deviation:.3e} m from the true shape even with {} vertices, more than `simulation.collider_tolerance` = {} m",
                    names.label(i),
                    CircumscribedPolygon::MAX_VERTICES,
                    readable_number(tolerance)
                ),
            ));
        }
        Ok(deviations)
    }

    /// Places every spawn group after `robots`, each robot more than `clearance` from
    /// every obstacle; returns the robots each group placed.
    fn spawn_groups(
        &self,
        file: &ScenarioFile,
        table: &GroupTable,
        clearance: f64,
        index: &ObstacleIndex,
        robots: &mut Vec<RobotInit>,
    ) -> Result<Vec<Range<usize>>, ScenarioError> {
        let mut groups = Vec::with_capacity(file.spawn.len());
        let mut rng = swarmsim_api::seeded_rng(file.simulation.seed, "spawn");
        let radii: Vec<f64> = table.groups.iter().map(|g| g.body.radius).collect();
        for (i, group) in file.spawn.iter().enumerate() {
            let body = (table.spawned[i], radii.as_slice());
            let placed = spawn_group(group, body, clearance, index, robots, &mut rng).map_err(
                |(field, message)| {
                    let key = if field.is_empty() {
                        format!("spawn[{i}]")
                    } else {
                        format!("spawn[{i}].{field}")
                    };
                    self.error(&key, group.count, &message)
                },
            )?;
            groups.push(robots.len()..robots.len() + placed.len());
            robots.extend(placed);
        }
        Ok(groups)
    }
}

/// Each obstacle's contact-polygon deviation (0 for circles), computed on every core for
/// large fields: building the polygons is most of the time it takes to load one.
fn collider_deviations(obstacles: &[Obstacle], tolerance: f64) -> Vec<f64> {
    let deviation = |o: &Obstacle| {
        if o.shape.has_exact_collider() {
            0.0
        } else {
            CircumscribedPolygon::around(o, tolerance).deviation
        }
    };
    let threads = bevy_tasks::ComputeTaskPool::try_get()
        .map(|pool| pool.thread_num())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    // Below this many obstacles, starting threads costs more than it saves.
    let jobs = if obstacles.len() < 256 { 1 } else { threads };
    let pool = crate::parallel::WorkerPool::new(jobs).expect("at least one thread");
    pool.map(obstacles.iter().collect::<Vec<_>>(), deviation, |_| {})
        .into_iter()
        .map(|result| result.unwrap_or_else(|panic| panic!("a polygon computation {panic}")))
        .collect()
}
