//! Reads a scenario file, checks every value, and expands generators.

use std::ops::Range;
use std::path::Path;

use glam::DVec2;
use swarmsim_api::ContactThresholds;

use crate::geometry::{
    BoxArena, Capsule, Circle, CircumscribedPolygon, ConvexPolygon, Ellipse, Obstacle,
    ObstacleIndex, PolygonError, Rectangle, Shape, Superellipse, WALL_NAMES,
};

use super::expect_table::read_expect_table;
use super::key_locator::{key_at, line_column, locate, written_value};
use super::numeric_limits::{
    BYTES_PER_OBSTACLE, BYTES_PER_ROBOT, MAX_COORDINATE, MAX_FORCE, MAX_LENGTH, MAX_RELATIVE_SIGMA,
    MAX_SPEED, ROUNDING_REJECT_FRACTION, human_bytes, machine_memory, memory_estimate,
    readable_number, rounding_fraction, rounding_step,
};
use super::obstacle_field::{generate_obstacle_fields, requested_count};
use super::scenario_error::ScenarioError;
use super::schema::{
    ArenaSection, NoiseSection, ObstacleEntry, ObstacleFieldEntry, RayPhase, RobotDefaults,
    ScenarioFile, SensorKind, ShapeKind, SpawnEntry, SpawnKind,
};
use crate::noise::{NoiseParams, NoiseTable, SensorModel};

/// Most beams a ray sensor may have: ten per degree is far finer than any range sensor.
pub const MAX_RAYS: u32 = 36_000;

/// Longest latency (steps): each robot keeps this many percepts.
pub const MAX_LATENCY_STEPS: usize = 10_000;
use super::spawn::spawn_group;
use super::validated_scenario::{ControllerParams, RobotInit, Scenario, SimulationParams};

/// Command-line values that replace the file's.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ScenarioOverrides {
    /// Replaces `simulation.duration`.
    pub duration: Option<f64>,
    /// Replaces `simulation.seed`.
    pub seed: Option<u64>,
}

/// Reads and validates the scenario at `path`.
///
/// Devices and files larger than
/// [`MAX_SCENARIO_BYTES`](super::numeric_limits::MAX_SCENARIO_BYTES) are refused without
/// being read, so `/dev/zero` cannot exhaust memory.
pub fn load_scenario(path: &Path, overrides: ScenarioOverrides) -> Result<Scenario, ScenarioError> {
    parse_scenario(path, read_scenario_source(path)?, overrides)
}

/// The text of the scenario file at `path`, refused when it is not a regular file, is
/// larger than [`MAX_SCENARIO_BYTES`](super::numeric_limits::MAX_SCENARIO_BYTES) or is
/// not UTF-8.
pub fn read_scenario_source(path: &Path) -> Result<String, ScenarioError> {
    super::bounded_text::read_bounded_text(path, "scenario file")
}

/// Parses and validates scenario text; `path` is used in messages and for provenance.
pub fn parse_scenario(
    path: &Path,
    source: String,
    overrides: ScenarioOverrides,
) -> Result<Scenario, ScenarioError> {
    let mut file: ScenarioFile =
        toml::from_str(&source).map_err(|e| parse_error(path, &source, &e))?;
    // Read before the generators run, so a malformed condition is reported at once; the
    // keys are checked against the plugins before the run is built.
    let expectations = read_expect_table(path, &source)?;
    let mut overridden = Vec::new();
    if let Some(duration) = overrides.duration {
        file.simulation.duration = duration;
        overridden.push(("simulation.duration", "--duration"));
    }
    if let Some(seed) = overrides.seed {
        file.simulation.seed = seed;
        overridden.push(("simulation.seed", "--seed"));
    }
    let mut scenario = Checker {
        path,
        source: &source,
        overridden: &overridden,
    }
    .resolve(file, source.clone())?;
    scenario.expectations = expectations;
    scenario.overrides = overrides;
    Ok(scenario)
}

/// A toml error names only a span; this finds the key and the value written there.
pub(crate) fn parse_error(path: &Path, source: &str, error: &toml::de::Error) -> ScenarioError {
    let message = error.message();
    let named_field = field_named_in(message);
    let Some(span) = error.span() else {
        return ScenarioError::new(path, named_field.unwrap_or_default(), message);
    };
    let mut location = Some(line_column(source, span.start));
    let (mut key, mut value) = match key_at(source, span.start) {
        Some(at) if !(at.table || at.path.is_empty()) => (at.path, at.value),
        Some(at) => (at.path, None),
        None => (String::new(), None),
    };
    // Errors about a whole table (a missing key, a key the chosen shape does not take)
    // come with the table's span; the key they name is inside it.
    if let Some(field) = named_field
        && value.is_none()
    {
        key = if key.is_empty() {
            field.to_string()
        } else {
            format!("{key}.{field}")
        };
        if let Some(written) = written_value(source, &key) {
            value = Some(written);
            location = locate(source, &key);
        }
    }
    // A file passed by mistake (credentials, configuration) must not have its values
    // printed: an unknown key that looks like a credential is named without its value.
    if message.starts_with("unknown field")
        && value
            .as_deref()
            .is_some_and(|v| super::secret_value::looks_secret(&key, v))
    {
        value = None;
    }
    let mut err = ScenarioError::new(path, key, message).at(location);
    err.value = value;
    err
}

/// The key a serde message such as "missing field `k`" or "unknown field `foo`, ..." names.
fn field_named_in(message: &str) -> Option<&str> {
    let rest = ["missing field `", "unknown field `"]
        .iter()
        .find_map(|prefix| message.strip_prefix(prefix))?;
    rest.split('`').next().filter(|f| !f.is_empty())
}

/// More steps than any run could finish; a larger count means a mistyped `dt` or
/// `duration`.
const MAX_STEPS: f64 = 1e12;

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
    if threads == 1 || obstacles.len() < 256 {
        return obstacles.iter().map(deviation).collect();
    }
    let chunk = obstacles.len().div_ceil(threads);
    std::thread::scope(|scope| {
        let parts: Vec<_> = obstacles
            .chunks(chunk)
            .map(|part| scope.spawn(move || part.iter().map(deviation).collect::<Vec<f64>>()))
            .collect();
        parts
            .into_iter()
            .flat_map(|part| part.join().expect("a polygon computation panicked"))
            .collect()
    })
}

/// How messages name an obstacle: listed ones by their `[[obstacles]]` entry, generated
/// ones by the `[[obstacle_field]]` that made them.
struct ObstacleNames {
    listed: usize,
    field_counts: Vec<usize>,
    /// Index of the first arena wall; the walls are the last obstacles.
    first_wall: Option<usize>,
}

impl ObstacleNames {
    /// The field that generated obstacle `i`, if it is a generated one.
    fn field_of(&self, i: usize) -> Option<usize> {
        let mut end = self.listed;
        self.field_counts
            .iter()
            .position(|&count| {
                end += count;
                i < end
            })
            .filter(|_| i >= self.listed)
    }

    /// Which wall of the arena obstacle `i` is, if it is one.
    fn wall_of(&self, i: usize) -> Option<&'static str> {
        let first = self.first_wall?;
        (i >= first).then(|| WALL_NAMES[(i - first).min(3)])
    }

    /// The scenario key to blame for obstacle `i`.
    fn key(&self, i: usize) -> String {
        if self.wall_of(i).is_some() {
            return "arena".to_string();
        }
        match self.field_of(i) {
            Some(f) => format!("obstacle_field[{f}]"),
            None => format!("obstacles[{i}]"),
        }
    }

    /// Obstacle `i` as messages name it.
    fn label(&self, i: usize) -> String {
        if let Some(wall) = self.wall_of(i) {
            return format!("obstacle {i} (the arena's {wall} wall)");
        }
        match self.field_of(i) {
            Some(f) => format!("obstacle {i} (generated by obstacle_field[{f}])"),
            None => format!("obstacle {i} (obstacles[{i}])"),
        }
    }
}

/// The key to blame for robot `i` of `count`, and how to tell the reader which robot it
/// is: listed robots come first, then the spawn `groups`.
fn robot_origin(i: usize, count: usize, groups: &[Range<usize>]) -> (String, String) {
    let listed = groups.first().map_or(count, |g| g.start);
    if i < listed {
        (
            format!("robots[{i}].position"),
            format!("robot {i} (robots[{i}])"),
        )
    } else {
        let g = groups.iter().position(|g| g.contains(&i)).unwrap_or(0);
        let nth = i - groups.get(g).map_or(0, |g| g.start);
        (
            format!("spawn[{g}]"),
            format!("robot {i} (spawn[{g}], number {nth} of the group)"),
        )
    }
}

struct Checker<'a> {
    path: &'a Path,
    source: &'a str,
    /// Keys whose values came from the command line, with the flag that set them.
    overridden: &'a [(&'static str, &'static str)],
}

impl Checker<'_> {
    /// An error at `key`: the value is shown as written in the file when the key is there,
    /// else as `value` (a computed position, say, or a command-line value).
    fn error(&self, key: &str, value: impl std::fmt::Display, message: &str) -> ScenarioError {
        if let Some((_, flag)) = self.overridden.iter().find(|(k, _)| *k == key) {
            return ScenarioError::new(
                self.path,
                key,
                format!("{message} (the value was given by {flag})"),
            )
            .with_value(value);
        }
        let written = written_value(self.source, key).unwrap_or_else(|| value.to_string());
        ScenarioError::new(self.path, key, message)
            .with_value(written)
            .at(locate(self.source, key))
    }

    /// The name becomes the default output directory `runs/<name>`, so it must be one
    /// plain path component.
    fn name(&self, name: &str) -> Result<(), ScenarioError> {
        let plain = name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if name.is_empty() || !plain || name.starts_with('.') {
            return Err(self.error(
                "name",
                format!("{name:?}"),
                "must be non-empty, use only ASCII letters, digits, `-`, `_` and `.`, and not start with `.`",
            ));
        }
        Ok(())
    }

    fn non_negative(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() && value >= 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number, zero or greater"))
        }
    }

    fn finite(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number"))
        }
    }

    fn positive(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.error(key, value, "must be a finite number greater than zero"))
        }
    }

    fn vector(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        if value.iter().all(|v| v.is_finite()) {
            Ok(DVec2::from(value))
        } else {
            Err(self.error(key, format!("{value:?}"), "must hold two finite numbers"))
        }
    }

    /// `value` if it is at most `max`, else an error about `key` saying `rule`.
    fn at_most(&self, key: &str, value: f64, max: f64, rule: &str) -> Result<f64, ScenarioError> {
        if value <= max {
            Ok(value)
        } else {
            Err(self.error(key, value, rule))
        }
    }

    /// A length: finite, greater than zero, at most [`MAX_LENGTH`].
    fn length(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        let value = self.positive(key, value)?;
        self.at_most(
            key,
            value,
            MAX_LENGTH,
            &format!("is too large: lengths are limited to {MAX_LENGTH:e} m"),
        )
    }

    /// A position: two finite coordinates of magnitude at most [`MAX_COORDINATE`].
    fn point(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        let point = self.vector(key, value)?;
        if point.abs().max_element() <= MAX_COORDINATE {
            Ok(point)
        } else {
            Err(self.error(
                key,
                format!("{value:?}"),
                &format!(
                    "is too far from the origin: coordinates are limited to ±{MAX_COORDINATE:e} m"
                ),
            ))
        }
    }

    /// A velocity: finite components and a magnitude of at most [`MAX_SPEED`] (so its
    /// square never overflows).
    fn velocity(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        let v = self.vector(key, value)?;
        if v.abs().max_element() <= MAX_SPEED && v.length() <= MAX_SPEED {
            Ok(v)
        } else {
            Err(self.error(
                key,
                format!("{value:?}"),
                &format!("is too fast: speeds are limited to {MAX_SPEED:e} m/s"),
            ))
        }
    }

    /// A speed: finite, zero or more, at most [`MAX_SPEED`].
    fn speed(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        let value = self.non_negative(key, value)?;
        self.at_most(
            key,
            value,
            MAX_SPEED,
            &format!("is too fast: speeds are limited to {MAX_SPEED:e} m/s"),
        )
    }

    fn resolve(&self, file: ScenarioFile, source: String) -> Result<Scenario, ScenarioError> {
        self.name(&file.name)?;
        let sim = &file.simulation;
        let dt = self.positive("simulation.dt", sim.dt)?;
        let duration = self.positive("simulation.duration", sim.duration)?;
        if sim.record_every == 0 {
            return Err(self.error("simulation.record_every", 0, "must be at least 1"));
        }
        let tolerance = self.positive("simulation.collider_tolerance", sim.collider_tolerance)?;
        if tolerance > 1e-3 {
            return Err(self.error(
                "simulation.collider_tolerance",
                tolerance,
                "must be at most 0.001 m: contact polygons may not stand further than 1 mm from the true shape",
            ));
        }
        if sim.substeps == 0 || sim.substeps > 64 {
            return Err(self.error(
                "simulation.substeps",
                sim.substeps,
                "must be between 1 and 64",
            ));
        }
        self.positive("simulation.trap_time", sim.trap_time)?;
        if let Some(s) = sim.trap_speed {
            self.positive("simulation.trap_speed", s)?;
        }
        if dt > duration {
            return Err(self.error(
                "simulation.dt",
                dt,
                &format!("is longer than the whole run (`simulation.duration` = {duration} s): the run would have no step"),
            ));
        }
        let steps = (duration / dt).round();
        if steps < 1.0 {
            return Err(self.error(
                "simulation.duration",
                duration,
                "is shorter than one time step",
            ));
        }
        if steps > MAX_STEPS {
            return Err(self.error(
                "simulation.duration",
                duration,
                &format!("needs {steps:e} steps of dt = {dt} s; at most {MAX_STEPS:e} are allowed"),
            ));
        }
        let steps = steps as u64;

        let radius = self.length("robot.radius", file.robot.radius)?;
        let mass = self.positive("robot.mass", file.robot.mass)?;
        let sensing_range = self.length("robot.sensing_range", file.robot.sensing_range)?;
        let sensor = self.sensor_model(&file.robot)?;
        let default_noise = match &file.robot.noise {
            Some(section) => {
                self.noise_section("robot.noise", section, &NoiseParams::default(), sensor)?
            }
            None => NoiseParams::default(),
        };
        let group_noise = file
            .spawn
            .iter()
            .enumerate()
            .map(|(i, group)| {
                group
                    .noise
                    .as_ref()
                    .map(|section| {
                        self.noise_section(
                            &format!("spawn[{i}].noise"),
                            section,
                            &default_noise,
                            sensor,
                        )
                    })
                    .transpose()
            })
            .collect::<Result<Vec<_>, _>>()?;

        let c = &file.controller;
        let controller = ControllerParams {
            k: self.positive("controller.k", c.k)?,
            k_r: self.positive("controller.k_r", c.k_r)?,
            p: self.positive("controller.p", c.p)?,
            v_des: self.velocity("controller.v_des", c.v_des)?,
            force_law: c.force_law,
            avoid_robots: c.avoid_robots,
            max_force: c
                .max_force
                .map(|f| self.positive("controller.max_force", f))
                .transpose()?,
            max_speed: c
                .max_speed
                .map(|s| {
                    self.positive("controller.max_speed", s)
                        .and_then(|s| self.speed("controller.max_speed", s))
                })
                .transpose()?,
        };

        let mut obstacles = file
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| self.obstacle(i, o))
            .collect::<Result<Vec<_>, _>>()?;
        let mut robots = Vec::new();
        for (i, r) in file.robots.iter().enumerate() {
            robots.push(RobotInit {
                position: self.point(&format!("robots[{i}].position"), r.position)?,
                velocity: self.velocity(&format!("robots[{i}].velocity"), r.velocity)?,
            });
        }
        for (i, field) in file.obstacle_field.iter().enumerate() {
            self.obstacle_field_entry(i, field)?;
        }
        for (i, group) in file.spawn.iter().enumerate() {
            self.spawn_entry(i, group, radius)?;
        }
        self.memory_fits(&file, robots.len(), obstacles.len())?;
        let arena = file
            .arena
            .as_ref()
            .map(|a| self.arena(a, radius))
            .transpose()?;
        let walls = arena.map(|a| a.walls());
        let listed_obstacles = obstacles.len();
        // Generated obstacles keep their gap from the walls as from listed obstacles,
        // though the walls are numbered after them.
        let mut before_fields = obstacles.clone();
        before_fields.extend(walls.iter().flatten().cloned());
        let mut field_rng = crate::seeded_rng(sim.seed, "obstacle_field");
        let generated = generate_obstacle_fields(
            &file.obstacle_field,
            &before_fields,
            &robots,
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
            listed: listed_obstacles,
            field_counts: file.obstacle_field.iter().map(requested_count).collect(),
            first_wall,
        };
        let deviations = collider_deviations(&obstacles, tolerance);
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
                    "{} has a contact polygon that stays {deviation:.3e} m from the true shape even with {} vertices, more than `simulation.collider_tolerance` = {tolerance} m",
                    names.label(i),
                    CircumscribedPolygon::MAX_VERTICES
                ),
            ));
        }

        // The one index of the run: spawning, the clearance checks, sensing, physics and
        // plugins all share it.
        let index = std::sync::Arc::new(ObstacleIndex::new(obstacles));
        let max_deviation = deviations.iter().copied().fold(0.0, f64::max);
        let mut groups = Vec::with_capacity(file.spawn.len());
        let mut rng = crate::seeded_rng(sim.seed, "spawn");
        for (i, group) in file.spawn.iter().enumerate() {
            let placed = spawn_group(
                group,
                radius,
                max_deviation.max(tolerance) + ContactThresholds::TOUCH,
                &index,
                &robots,
                &mut rng,
            )
            .map_err(|(field, message)| {
                let key = if field.is_empty() {
                    format!("spawn[{i}]")
                } else {
                    format!("spawn[{i}].{field}")
                };
                self.error(&key, group.count, &message)
            })?;
            groups.push(robots.len()..robots.len() + placed.len());
            robots.extend(placed);
        }
        let noise = NoiseTable {
            default: default_noise,
            groups: groups
                .iter()
                .zip(group_noise)
                .filter_map(|(range, params)| Some((range.clone(), params?)))
                .collect(),
        };
        if let Some(arena) = &arena {
            self.check_inside_arena(arena, &robots, radius, &groups)?;
        }
        self.check_clearances(&robots, radius, &index, &deviations, &groups, &names)?;
        self.check_resolution(
            &robots,
            index.obstacles(),
            controller.v_des,
            dt,
            &groups,
            &names,
        )?;

        Ok(Scenario {
            path: self.path.to_path_buf(),
            source,
            robots,
            robot_radius: radius,
            robot_mass: mass,
            sensing_range,
            sensor,
            noise,
            obstacles: index,
            arena,
            max_collider_deviation: max_deviation,
            controller,
            dt,
            steps,
            seed: sim.seed,
            name: file.name,
            simulation: SimulationParams {
                record_every: sim.record_every,
                substeps: sim.substeps,
                collider_tolerance: tolerance,
                engine_bodies: sim.engine_bodies,
                robot_contacts: sim.robot_contacts,
                trap_time: sim.trap_time,
                trap_speed: sim.trap_speed.unwrap_or(0.01 * controller.v_des.length()),
            },
            write_trajectory: file.output.trajectory,
            checkpoint_every: file
                .output
                .checkpoint_every
                .map(|s| self.positive("output.checkpoint_every", s))
                .transpose()?,
            overrides: ScenarioOverrides::default(),
            record_format: file.output.format,
            plugins: file.plugins,
            expectations: Vec::new(),
        })
    }

    /// `[robot] sensor`, `rays` and `ray_phase`: the beam keys belong to the ray sensor
    /// only, and it needs a beam count.
    fn sensor_model(&self, robot: &RobotDefaults) -> Result<SensorModel, ScenarioError> {
        match robot.sensor {
            SensorKind::Exact => {
                for (key, given) in [
                    ("robot.rays", robot.rays.is_some()),
                    ("robot.ray_phase", robot.ray_phase.is_some()),
                ] {
                    if given {
                        return Err(self.error(
                            key,
                            "…",
                            "applies only to the ray sensor: set `robot.sensor = \"rays\"` or remove this key",
                        ));
                    }
                }
                Ok(SensorModel::Exact)
            }
            SensorKind::Rays => {
                let Some(beams) = robot.rays else {
                    return Err(self.error(
                        "robot.sensor",
                        "\"rays\"",
                        "needs `robot.rays`, the number of beams (for example `rays = 32`)",
                    ));
                };
                if !(1..=i64::from(MAX_RAYS)).contains(&beams) {
                    return Err(self.error(
                        "robot.rays",
                        beams,
                        &format!("must be a number of beams from 1 to {MAX_RAYS}"),
                    ));
                }
                Ok(SensorModel::Rays {
                    beams: beams as u32,
                    random_phase: robot.ray_phase == Some(RayPhase::Random),
                })
            }
        }
    }

    /// A `[robot.noise]` table (`prefix` = `robot.noise`) or a spawn group's (`prefix` =
    /// `spawn[i].noise`): every key checked, absent keys taken from `base`.
    fn noise_section(
        &self,
        prefix: &str,
        section: &NoiseSection,
        base: &NoiseParams,
        sensor: SensorModel,
    ) -> Result<NoiseParams, ScenarioError> {
        let key = |name: &str| format!("{prefix}.{name}");
        // Each standard deviation is bounded like the values of its unit, so the noise
        // cannot carry a robot past the coordinate bound or make a percept infinite.
        let sigma = |name: &str, value: Option<f64>, inherited: f64| {
            let (limit, unit) = match name {
                "range_sigma" | "range_bias_sigma" => (MAX_LENGTH, " m"),
                "velocity_sigma" | "velocity_bias_sigma" => (MAX_SPEED, " m/s"),
                "velocity_bias_walk" => (MAX_SPEED, " m/s per square root of s"),
                "force_bias_sigma" => (MAX_FORCE, " N"),
                "bearing_sigma_deg" => (180.0, " degrees"),
                _ => (MAX_RELATIVE_SIGMA, ""),
            };
            match value {
                None => Ok(inherited),
                Some(v) if v.is_finite() && (0.0..=limit).contains(&v) => Ok(v),
                Some(v) => Err(self.error(
                    &key(name),
                    v,
                    &format!(
                        "must be a finite standard deviation, zero or greater and at most {}{unit}",
                        readable_number(limit)
                    ),
                )),
            }
        };
        if matches!(sensor, SensorModel::Rays { .. }) {
            for (name, given) in [
                (
                    "detection_probability",
                    section.detection_probability.is_some(),
                ),
                ("range_bias_sigma", section.range_bias_sigma.is_some()),
            ] {
                if given {
                    return Err(self.error(
                        &key(name),
                        "…",
                        "applies only to the exact sensor (`robot.sensor = \"exact\"`); the ray sensor takes `range_sigma`, `range_sigma_rel` and `bearing_sigma_deg` on each beam",
                    ));
                }
            }
        }
        let detection_probability = match section.detection_probability {
            None => base.detection_probability,
            Some(p) if (0.0..=1.0).contains(&p) => p,
            Some(p) => {
                return Err(self.error(
                    &key("detection_probability"),
                    p,
                    "must be a probability, from 0 to 1",
                ));
            }
        };
        let latency_steps = match section.latency_steps {
            None => base.latency_steps,
            Some(k) if (0..=MAX_LATENCY_STEPS as i64).contains(&k) => k as usize,
            Some(k) => {
                return Err(self.error(
                    &key("latency_steps"),
                    k,
                    &format!("must be a whole number of steps from 0 to {MAX_LATENCY_STEPS}"),
                ));
            }
        };
        let bearing_sigma_deg = sigma(
            "bearing_sigma_deg",
            section.bearing_sigma_deg,
            base.bearing_sigma_deg,
        )?;
        Ok(NoiseParams {
            range_sigma: sigma("range_sigma", section.range_sigma, base.range_sigma)?,
            range_sigma_rel: sigma(
                "range_sigma_rel",
                section.range_sigma_rel,
                base.range_sigma_rel,
            )?,
            bearing_sigma_deg,
            detection_probability,
            range_bias_sigma: sigma(
                "range_bias_sigma",
                section.range_bias_sigma,
                base.range_bias_sigma,
            )?,
            velocity_sigma: sigma(
                "velocity_sigma",
                section.velocity_sigma,
                base.velocity_sigma,
            )?,
            velocity_bias_sigma: sigma(
                "velocity_bias_sigma",
                section.velocity_bias_sigma,
                base.velocity_bias_sigma,
            )?,
            velocity_bias_walk: sigma(
                "velocity_bias_walk",
                section.velocity_bias_walk,
                base.velocity_bias_walk,
            )?,
            force_factor_sigma: sigma(
                "force_factor_sigma",
                section.force_factor_sigma,
                base.force_factor_sigma,
            )?,
            force_bias_sigma: sigma(
                "force_bias_sigma",
                section.force_bias_sigma,
                base.force_bias_sigma,
            )?,
            latency_steps,
        })
    }

    fn obstacle(&self, i: usize, entry: &ObstacleEntry) -> Result<Obstacle, ScenarioError> {
        let key = |field: &str| format!("obstacles[{i}].{field}");
        Ok(match *entry {
            ObstacleEntry::Box {
                center,
                size,
                rotation_deg,
            } => {
                if !size.iter().all(|v| v.is_finite() && *v > 0.0) {
                    return Err(self.error(
                        &key("size"),
                        format!("{size:?}"),
                        "both side lengths must be finite and greater than zero",
                    ));
                }
                Obstacle::new(
                    Shape::Rectangle(Rectangle {
                        half_extents: 0.5 * DVec2::from(size),
                    }),
                    self.vector(&key("center"), center)?,
                    self.finite(&key("rotation_deg"), rotation_deg)?
                        .to_radians(),
                )
            }
            ObstacleEntry::Segment {
                from,
                to,
                thickness,
            } => {
                let a = self.vector(&key("from"), from)?;
                let b = self.vector(&key("to"), to)?;
                let thickness = self.positive(&key("thickness"), thickness)?;
                let length = a.distance(b);
                if length <= 0.0 {
                    return Err(self.error(
                        &key("to"),
                        format!("{to:?}"),
                        "equals `from`: a segment must have a length greater than zero (use a circle for a round post)",
                    ));
                }
                Obstacle::new(
                    Shape::Capsule(Capsule {
                        half_length: 0.5 * length,
                        radius: 0.5 * thickness,
                    }),
                    0.5 * (a + b),
                    (b - a).to_angle(),
                )
            }
            ObstacleEntry::Polygon { ref vertices } => self.polygon(i, vertices)?,
            ObstacleEntry::Circle { center, radius } => Obstacle::new(
                Shape::Circle(Circle {
                    radius: self.length(&key("radius"), radius)?,
                }),
                self.point(&key("center"), center)?,
                0.0,
            ),
            ObstacleEntry::Ellipse {
                center,
                semi_axes,
                rotation_deg,
            } => Obstacle::new(
                Shape::Ellipse(Ellipse {
                    semi_axes: self.semi_axes(&key("semi_axes"), semi_axes)?,
                }),
                self.point(&key("center"), center)?,
                self.finite(&key("rotation_deg"), rotation_deg)?
                    .to_radians(),
            ),
            ObstacleEntry::Superellipse {
                center,
                semi_axes,
                exponent,
                rotation_deg,
            } => {
                if !(exponent.is_finite() && exponent > 1.0) {
                    return Err(self.error(
                        &key("exponent"),
                        exponent,
                        "must be a finite number greater than 1 (the shape is strictly convex only then)",
                    ));
                }
                Obstacle::new(
                    Shape::Superellipse(Superellipse {
                        semi_axes: self.semi_axes(&key("semi_axes"), semi_axes)?,
                        exponent,
                    }),
                    self.point(&key("center"), center)?,
                    self.finite(&key("rotation_deg"), rotation_deg)?
                        .to_radians(),
                )
            }
        })
    }

    /// A `polygon` obstacle: every vertex a finite pair, the whole convex.
    fn polygon(&self, i: usize, vertices: &[Vec<f64>]) -> Result<Obstacle, ScenarioError> {
        let key = format!("obstacles[{i}].vertices");
        let mut points = Vec::with_capacity(vertices.len());
        for (j, v) in vertices.iter().enumerate() {
            let vertex_key = format!("{key}[{j}]");
            let pair = <[f64; 2]>::try_from(v.as_slice()).map_err(|_| {
                self.error(
                    &vertex_key,
                    format!("{v:?}"),
                    "must be a pair [x, y] of two numbers",
                )
            })?;
            points.push(self.vector(&vertex_key, pair)?);
        }
        let (polygon, center) = ConvexPolygon::from_world_vertices(&points).map_err(|e| {
            let at = match e {
                PolygonError::TooFewVertices(_) => key.clone(),
                PolygonError::RepeatedVertex(j)
                | PolygonError::Collinear(j)
                | PolygonError::NotConvex(j)
                | PolygonError::SelfIntersecting(j) => format!("{key}[{j}]"),
            };
            let written = match e {
                PolygonError::TooFewVertices(_) => format!("{vertices:?}"),
                _ => "…".to_string(),
            };
            self.error(&at, written, &format!("not a convex polygon: {e}"))
        })?;
        Ok(Obstacle::new(Shape::Polygon(polygon), center, 0.0))
    }

    /// `[arena]`: the free space must hold a robot with room to spare.
    fn arena(&self, arena: &ArenaSection, radius: f64) -> Result<BoxArena, ScenarioError> {
        // Bounded like every position and length, before walls are made from them.
        let min = self.point("arena.min", arena.min)?;
        let max = self.point("arena.max", arena.max)?;
        let wall_thickness = self.length("arena.wall_thickness", arena.wall_thickness)?;
        let size = max - min;
        let needed = 2.0 * (radius + ContactThresholds::TOUCH);
        if !(size.x > needed && size.y > needed) {
            return Err(self.error(
                "arena.max",
                format!("[{}, {}]", max.x, max.y),
                &format!(
                    "leaves a free space of {} m x {} m from `min` = [{}, {}]; a robot of diameter {} m needs more than {needed:e} m in both directions",
                    size.x,
                    size.y,
                    min.x,
                    min.y,
                    2.0 * radius
                ),
            ));
        }
        Ok(BoxArena {
            min,
            max,
            wall_thickness,
        })
    }

    /// Every robot must start inside the arena's free space, clear of the walls.
    fn check_inside_arena(
        &self,
        arena: &BoxArena,
        robots: &[RobotInit],
        radius: f64,
        groups: &[Range<usize>],
    ) -> Result<(), ScenarioError> {
        for (i, r) in robots.iter().enumerate() {
            let clearance = arena.clearance(r.position, radius);
            if clearance > ContactThresholds::TOUCH {
                continue;
            }
            let (key, who) = robot_origin(i, robots.len(), groups);
            let outside = r.position.cmplt(arena.min).any() || r.position.cmpgt(arena.max).any();
            let how = if outside {
                "outside the arena"
            } else if clearance < 0.0 {
                "crossing an arena wall"
            } else {
                "touching an arena wall"
            };
            return Err(self.error(
                &key,
                format!("[{}, {}]", r.position.x, r.position.y),
                &format!(
                    "{who} starts {how}: the free space is [{}, {}] x [{}, {}] and the robot's rim must stay more than {:e} m inside it (its gap is {clearance:.3e} m)",
                    arena.min.x,
                    arena.max.x,
                    arena.min.y,
                    arena.max.y,
                    ContactThresholds::TOUCH
                ),
            ));
        }
        Ok(())
    }

    fn semi_axes(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        if value
            .iter()
            .all(|v| v.is_finite() && *v > 0.0 && *v <= MAX_LENGTH)
        {
            Ok(DVec2::from(value))
        } else if value.iter().all(|v| v.is_finite() && *v > 0.0) {
            Err(self.error(
                key,
                format!("{value:?}"),
                &format!("is too large: lengths are limited to {MAX_LENGTH:e} m"),
            ))
        } else {
            Err(self.error(
                key,
                format!("{value:?}"),
                "both semi-axes must be finite and greater than zero",
            ))
        }
    }

    /// Checks one `[[obstacle_field]]` table before generating it.
    fn obstacle_field_entry(
        &self,
        i: usize,
        field: &ObstacleFieldEntry,
    ) -> Result<(), ScenarioError> {
        let key = |name: &str| format!("obstacle_field[{i}].{name}");
        let min = self.point(&key("min"), field.min)?;
        let max = self.point(&key("max"), field.max)?;
        if max.x < min.x || max.y < min.y {
            return Err(self.error(
                &key("max"),
                format!("[{}, {}]", max.x, max.y),
                &format!(
                    "must be at least `min` = [{}, {}] in both coordinates",
                    min.x, min.y
                ),
            ));
        }
        match (field.count, field.density) {
            (Some(_), Some(_)) => {
                return Err(self.error(
                    &key("density"),
                    "…",
                    "give `count` or `density`, not both",
                ));
            }
            (None, None) => {
                return Err(ScenarioError::new(
                    self.path,
                    key("count"),
                    "missing: an obstacle field needs `count` or `density`",
                )
                .at(locate(self.source, &format!("obstacle_field[{i}]"))));
            }
            (Some(0), None) => return Err(self.error(&key("count"), 0, "must be at least 1")),
            (None, Some(density)) => {
                self.positive(&key("density"), density)?;
                if requested_count(field) == 0 {
                    return Err(self.error(
                        &key("density"),
                        density,
                        "gives no obstacle at all in the region (density times area rounds to 0)",
                    ));
                }
            }
            (Some(_), None) => {}
        }
        self.length(&key("min_gap"), field.min_gap)?;
        if field.shapes.is_empty() {
            return Err(self.error(&key("shapes"), "[]", "must list at least one shape"));
        }
        if field.shapes.contains(&ShapeKind::Segment) {
            return Err(self.error(
                &key("shapes"),
                "…",
                "cannot generate `segment`s; list them under [[obstacles]] (fields place circles, ellipses, superellipses, boxes and polygons)",
            ));
        }
        let [fewest, most] = field.sides;
        if !(3..=most).contains(&fewest) {
            return Err(self.error(
                &key("sides"),
                format!("[{fewest}, {most}]"),
                "must be [low, high] with 3 <= low <= high",
            ));
        }
        let range = |name: &str, [lo, hi]: [f64; 2], valid: &dyn Fn(f64) -> bool, rule: &str| {
            if valid(lo) && valid(hi) && lo <= hi {
                Ok(())
            } else {
                Err(self.error(
                    &key(name),
                    format!("[{lo}, {hi}]"),
                    &format!("must be [low, high] with low <= high, {rule}"),
                ))
            }
        };
        range(
            "size",
            field.size,
            &|v| v.is_finite() && v > 0.0 && v <= MAX_LENGTH,
            &format!("both finite, greater than zero and at most {MAX_LENGTH:e} m"),
        )?;
        range(
            "aspect",
            field.aspect,
            &|v| v.is_finite() && v > 0.0 && v <= 1.0,
            "both in (0, 1]",
        )?;
        range(
            "exponent",
            field.exponent,
            &|v| v.is_finite() && v > 1.0,
            "both finite and greater than 1 (a superellipse is strictly convex only then)",
        )?;
        Ok(())
    }

    /// Checks one `[[spawn]]` table before placing it.
    fn spawn_entry(&self, i: usize, group: &SpawnEntry, radius: f64) -> Result<(), ScenarioError> {
        let key = |field: &str| format!("spawn[{i}].{field}");
        if group.count == 0 {
            return Err(self.error(&key("count"), 0, "must be at least 1"));
        }
        let spacing = self.length(&key("min_spacing"), group.min_spacing)?;
        if spacing <= 2.0 * radius + ContactThresholds::TOUCH {
            return Err(self.error(
                &key("min_spacing"),
                spacing,
                &format!(
                    "must exceed the robot diameter 2r = {} m, or neighbours would start touching",
                    2.0 * radius
                ),
            ));
        }
        self.velocity(&key("velocity"), group.velocity)?;
        self.speed(&key("random_speed"), group.random_speed)?;
        self.non_negative(&key("jitter"), group.jitter)?;
        if group.jitter > 0.0 {
            self.length(&key("jitter"), group.jitter)?;
        }
        let (needs, unused): (&[&str], &[&str]) = match group.kind {
            SpawnKind::Grid => (&["min", "max"], &["center", "radius"]),
            SpawnKind::Random => (&["min", "max"], &["center", "radius", "jitter"]),
            SpawnKind::Disk => (&["center", "radius"], &["min", "max", "jitter"]),
        };
        let present = |field: &str| match field {
            "min" => group.min.is_some(),
            "max" => group.max.is_some(),
            "center" => group.center.is_some(),
            "radius" => group.radius.is_some(),
            "jitter" => group.jitter != 0.0,
            _ => false,
        };
        let kind = match group.kind {
            SpawnKind::Grid => "grid",
            SpawnKind::Random => "random",
            SpawnKind::Disk => "disk",
        };
        if let Some(field) = needs.iter().find(|f| !present(f)) {
            return Err(ScenarioError::new(
                self.path,
                key(field),
                format!("missing: a `{kind}` spawn needs `{field}`"),
            )
            .at(locate(self.source, &format!("spawn[{i}]"))));
        }
        if let Some(field) = unused.iter().find(|f| present(f)) {
            return Err(self.error(
                &key(field),
                "…",
                &format!("a `{kind}` spawn does not use `{field}`; remove it"),
            ));
        }
        if let (Some(min), Some(max)) = (group.min, group.max) {
            let min = self.point(&key("min"), min)?;
            let max = self.point(&key("max"), max)?;
            if max.x < min.x || max.y < min.y {
                return Err(self.error(
                    &key("max"),
                    format!("[{}, {}]", max.x, max.y),
                    &format!(
                        "must be at least `min` = [{}, {}] in both coordinates",
                        min.x, min.y
                    ),
                ));
            }
        }
        if let Some(center) = group.center {
            self.point(&key("center"), center)?;
        }
        if let Some(r) = group.radius {
            self.length(&key("radius"), r)?;
        }
        Ok(())
    }

    /// Refuses, before anything is allocated, a scenario whose estimated memory exceeds
    /// the machine's, blaming the largest generator.
    fn memory_fits(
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

    /// Rejects positions so far from the origin that f64 cannot resolve one step of
    /// motion there (see [`ROUNDING_REJECT_FRACTION`]).
    fn check_resolution(
        &self,
        robots: &[RobotInit],
        obstacles: &[Obstacle],
        v_des: DVec2,
        dt: f64,
        groups: &[Range<usize>],
        names: &ObstacleNames,
    ) -> Result<(), ScenarioError> {
        let speed = robots
            .iter()
            .map(|r| r.velocity.length())
            .fold(v_des.length(), f64::max);
        let step = speed * dt;
        let listed = groups.first().map_or(robots.len(), |g| g.start);
        let robot_key = |i: usize| {
            if i < listed {
                format!("robots[{i}].position")
            } else {
                let g = groups.iter().position(|g| g.contains(&i)).unwrap_or(0);
                format!("spawn[{g}]")
            }
        };
        let farthest_robot = robots
            .iter()
            .enumerate()
            .map(|(i, r)| (robot_key(i), r.position))
            .max_by(|a, b| a.1.abs().max_element().total_cmp(&b.1.abs().max_element()));
        let farthest_obstacle = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let key = match names.field_of(i) {
                    Some(_) => names.key(i),
                    None => format!("obstacles[{i}].center"),
                };
                (key, o.center)
            })
            .max_by(|a, b| a.1.abs().max_element().total_cmp(&b.1.abs().max_element()));
        for (key, at) in farthest_robot.into_iter().chain(farthest_obstacle) {
            let coordinate = at.abs().max_element();
            if let Some(fraction) = rounding_fraction(coordinate, step)
                && fraction > ROUNDING_REJECT_FRACTION
            {
                return Err(self.error(
                    &key,
                    format!("[{}, {}]", at.x, at.y),
                    &format!(
                        "is too far from the origin for f64: positions near {coordinate:e} m are resolved only to {:.3e} m, which is {fraction:.3e} of one step's travel |v| dt = {step:.3e} m (at most {ROUNDING_REJECT_FRACTION} is allowed); move the scenario nearer the origin",
                        rounding_step(coordinate)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Every robot must start clear of every obstacle's contact polygon and of every
    /// other robot.
    fn check_clearances(
        &self,
        robots: &[RobotInit],
        radius: f64,
        obstacles: &ObstacleIndex,
        deviations: &[f64],
        groups: &[Range<usize>],
        names: &ObstacleNames,
    ) -> Result<(), ScenarioError> {
        let origin = |i: usize| robot_origin(i, robots.len(), groups);
        let position = |r: &RobotInit| format!("[{}, {}]", r.position.x, r.position.y);
        let reach =
            radius + deviations.iter().copied().fold(0.0, f64::max) + ContactThresholds::TOUCH;
        for (i, r) in robots.iter().enumerate() {
            let mut clash: Option<(u32, f64)> = None;
            obstacles.for_each_near(r.position, reach, |j, o| {
                let gap = o.project(r.position).signed_distance - radius;
                if clash.is_none() && gap <= deviations[j as usize] + ContactThresholds::TOUCH {
                    clash = Some((j, gap));
                }
            });
            if let Some((j, gap)) = clash {
                let (key, who) = origin(i);
                let how = if gap < 0.0 { "inside" } else { "touching" };
                return Err(self.error(
                    &key,
                    position(r),
                    &format!(
                        "{who} starts {how} {}: its gap is {gap:.3e} m and must exceed {:.3e} m (the contact polygon's deviation from the true shape, plus {:e} m)",
                        names.label(j as usize),
                        deviations[j as usize] + ContactThresholds::TOUCH,
                        ContactThresholds::TOUCH
                    ),
                ));
            }
        }
        let contact = 2.0 * radius + ContactThresholds::TOUCH;
        let mut grid = swarmsim_api::NeighborGrid::default();
        grid.rebuild(contact, robots.iter().map(|r| (r.position, r.velocity)));
        for (i, r) in robots.iter().enumerate() {
            let mut clash = None;
            grid.for_each_within(r.position, contact, |j| {
                if j as usize != i && clash.is_none() {
                    clash = Some(j as usize);
                }
            });
            if let Some(j) = clash {
                let (a, b) = (i.min(j), i.max(j));
                let (key, who) = origin(b);
                let (_, other) = origin(a);
                let distance = (robots[a].position - robots[b].position).length();
                let how = if distance < 2.0 * radius {
                    "inside"
                } else {
                    "touching"
                };
                return Err(self.error(
                    &key,
                    position(&robots[b]),
                    &format!(
                        "{who} starts {how} {other} at {}: their centres are {distance:.6} m apart and must be more than 2r = {} m apart",
                        position(&robots[a]),
                        2.0 * radius
                    ),
                ));
            }
        }
        Ok(())
    }
}
