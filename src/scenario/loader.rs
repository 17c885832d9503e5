//! Reads a scenario file, checks every value, and expands generators.

use std::path::Path;

use glam::DVec2;

use crate::geometry::{Circle, CircumscribedPolygon, Ellipse, Obstacle, ObstacleIndex, Shape, Superellipse};

use super::key_locator::{line_column, locate};
use super::scenario::{ControllerParams, RobotInit, Scenario};
use super::scenario_error::ScenarioError;
use super::schema::{ObstacleEntry, ScenarioFile};
use super::spawn::spawn_group;

/// Command-line values that replace the file's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScenarioOverrides {
    /// Replaces `simulation.duration`.
    pub duration: Option<f64>,
    /// Replaces `simulation.seed`.
    pub seed: Option<u64>,
}

/// Reads and validates the scenario at `path`.
pub fn load_scenario(path: &Path, overrides: ScenarioOverrides) -> Result<Scenario, ScenarioError> {
    let source = std::fs::read_to_string(path)
        .map_err(|e| ScenarioError::new(path, "", format!("cannot read the scenario file: {e}")))?;
    parse_scenario(path, source, overrides)
}

/// Parses and validates scenario text; `path` is used in messages and for provenance.
pub fn parse_scenario(
    path: &Path,
    source: String,
    overrides: ScenarioOverrides,
) -> Result<Scenario, ScenarioError> {
    let mut file: ScenarioFile = toml::from_str(&source).map_err(|e| {
        let location = e.span().map(|s| line_column(&source, s.start));
        let message = e.message().to_string();
        let value = e.span().map(|s| source[s].trim().to_string()).filter(|v| !v.is_empty());
        let mut err = ScenarioError::new(path, "", message).at(location);
        err.value = value;
        err
    })?;
    if let Some(duration) = overrides.duration {
        file.simulation.duration = duration;
    }
    if let Some(seed) = overrides.seed {
        file.simulation.seed = seed;
    }
    Checker { path, source: &source }.resolve(file, source.clone())
}

struct Checker<'a> {
    path: &'a Path,
    source: &'a str,
}

impl Checker<'_> {
    fn error(&self, key: &str, value: impl std::fmt::Display, message: &str) -> ScenarioError {
        ScenarioError::new(self.path, key, message)
            .with_value(value)
            .at(locate(self.source, key))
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

    fn resolve(&self, file: ScenarioFile, source: String) -> Result<Scenario, ScenarioError> {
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
            return Err(self.error("simulation.substeps", sim.substeps, "must be between 1 and 64"));
        }
        self.positive("simulation.trap_time", sim.trap_time)?;
        if let Some(s) = sim.trap_speed {
            self.positive("simulation.trap_speed", s)?;
        }
        let steps = (duration / dt).round() as u64;
        if steps == 0 {
            return Err(self.error("simulation.duration", duration, "is shorter than one time step"));
        }

        let radius = self.positive("robot.radius", file.robot.radius)?;
        let mass = self.positive("robot.mass", file.robot.mass)?;
        let sensing_range = self.positive("robot.sensing_range", file.robot.sensing_range)?;

        let c = &file.controller;
        let controller = ControllerParams {
            k: self.positive("controller.k", c.k)?,
            k_r: self.positive("controller.k_r", c.k_r)?,
            p: self.positive("controller.p", c.p)?,
            v_des: self.vector("controller.v_des", c.v_des)?,
            force_law: c.force_law,
            avoid_robots: c.avoid_robots,
            max_force: c.max_force.map(|f| self.positive("controller.max_force", f)).transpose()?,
            max_speed: c.max_speed.map(|s| self.positive("controller.max_speed", s)).transpose()?,
        };

        let obstacles = file
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| self.obstacle(i, o))
            .collect::<Result<Vec<_>, _>>()?;
        let deviations: Vec<f64> = obstacles
            .iter()
            .map(|o| match o.shape {
                Shape::Circle(_) => 0.0,
                _ => CircumscribedPolygon::around(o, tolerance).deviation,
            })
            .collect();

        let index = ObstacleIndex::new(obstacles.clone());
        let max_deviation = deviations.iter().copied().fold(0.0, f64::max);
        let mut robots = Vec::new();
        for (i, r) in file.robots.iter().enumerate() {
            robots.push(RobotInit {
                position: self.vector(&format!("robots[{i}].position"), r.position)?,
                velocity: self.vector(&format!("robots[{i}].velocity"), r.velocity)?,
            });
        }
        let mut rng = crate::seeded_rng(sim.seed, "spawn");
        for (i, group) in file.spawn.iter().enumerate() {
            let key = format!("spawn[{i}]");
            self.positive(&format!("{key}.min_spacing"), group.min_spacing)?;
            if group.min_spacing < 2.0 * radius {
                return Err(self.error(
                    &format!("{key}.min_spacing"),
                    group.min_spacing,
                    &format!("must be at least the robot diameter 2r = {}", 2.0 * radius),
                ));
            }
            let placed = spawn_group(group, radius, max_deviation.max(tolerance), &index, &robots, &mut rng)
                .map_err(|(field, message)| {
                    let field_key = if field.is_empty() { key.clone() } else { format!("{key}.{field}") };
                    let value = match field {
                        "count" | "" => group.count.to_string(),
                        _ => "…".to_string(),
                    };
                    self.error(&field_key, value, &message)
                })?;
            robots.extend(placed);
        }
        self.check_clearances(&robots, radius, &index, &deviations, file.robots.len())?;

        Ok(Scenario {
            path: self.path.to_path_buf(),
            source,
            robots,
            robot_radius: radius,
            robot_mass: mass,
            sensing_range,
            obstacles,
            controller,
            dt,
            steps,
            seed: sim.seed,
            file,
        })
    }

    fn obstacle(&self, i: usize, entry: &ObstacleEntry) -> Result<Obstacle, ScenarioError> {
        let key = |field: &str| format!("obstacles[{i}].{field}");
        Ok(match *entry {
            ObstacleEntry::Circle { center, radius } => Obstacle::new(
                Shape::Circle(Circle {
                    radius: self.positive(&key("radius"), radius)?,
                }),
                self.vector(&key("center"), center)?,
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
                self.vector(&key("center"), center)?,
                self.finite(&key("rotation_deg"), rotation_deg)?.to_radians(),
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
                    self.vector(&key("center"), center)?,
                    self.finite(&key("rotation_deg"), rotation_deg)?.to_radians(),
                )
            }
        })
    }

    fn semi_axes(&self, key: &str, value: [f64; 2]) -> Result<DVec2, ScenarioError> {
        if value.iter().all(|v| v.is_finite() && *v > 0.0) {
            Ok(DVec2::from(value))
        } else {
            Err(self.error(key, format!("{value:?}"), "both semi-axes must be finite and greater than zero"))
        }
    }

    /// Every robot must start clear of every obstacle's contact polygon and of every
    /// other robot.
    fn check_clearances(
        &self,
        robots: &[RobotInit],
        radius: f64,
        obstacles: &ObstacleIndex,
        deviations: &[f64],
        listed: usize,
    ) -> Result<(), ScenarioError> {
        let robot_key = |i: usize| {
            if i < listed {
                format!("robots[{i}].position")
            } else {
                "spawn".to_string()
            }
        };
        let reach = radius + deviations.iter().copied().fold(0.0, f64::max);
        for (i, r) in robots.iter().enumerate() {
            let mut clash: Option<(u32, f64)> = None;
            obstacles.for_each_near(r.position, reach, |j, o| {
                let gap = o.project(r.position).signed_distance - radius;
                if clash.is_none() && gap <= deviations[j as usize] {
                    clash = Some((j, gap));
                }
            });
            if let Some((j, gap)) = clash {
                return Err(self.error(
                    &robot_key(i),
                    format!("[{}, {}]", r.position.x, r.position.y),
                    &format!(
                        "robot {i} starts inside or touching obstacle {j} (gap {gap:.6} m; it must exceed the contact polygon's deviation {:.6} m)",
                        deviations[j as usize]
                    ),
                ));
            }
        }
        let mut grid = swarmsim_api::NeighborGrid::default();
        grid.rebuild(2.0 * radius, robots.iter().map(|r| (r.position, r.velocity)));
        for (i, r) in robots.iter().enumerate() {
            let mut clash = None;
            grid.for_each_within(r.position, 2.0 * radius, |j| {
                if j as usize != i && clash.is_none() {
                    clash = Some(j as usize);
                }
            });
            if let Some(j) = clash {
                let (a, b) = (i.min(j), i.max(j));
                return Err(self.error(
                    &robot_key(b),
                    format!("[{}, {}]", robots[b].position.x, robots[b].position.y),
                    &format!("robot {b} starts inside or touching robot {a} (centres {:.6} m apart, diameter {})", (robots[a].position - robots[b].position).length(), 2.0 * radius),
                ));
            }
        }
        Ok(())
    }
}
