//! A run directory read back: scenario, trajectory, collisions and the summary's traps.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::goals::GoalResultRow;
use crate::record::{
    EventRow, ROBOT_TABLE_FILE, RecordFormat, RecordReader, RecordRow, RobotTableRow,
    TrajectoryRow, read_goal_table,
};
use crate::scenario::{Scenario, ScenarioOverrides, parse_scenario};

use super::collision_events::{CollisionEvent, CollisionEventKind, read_collision_events};
use super::plot_error::PlotError;
use super::trajectory_table::TrajectoryTable;

/// A robot the summary reports as trapped.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub struct TrappedMark {
    /// Robot id.
    pub robot: u32,
    /// Final position x (m).
    pub x: f64,
    /// Final position y (m).
    pub y: f64,
}

/// The parts of `summary.json` the figures use.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct SummaryExcerpt {
    /// Scenario name.
    pub scenario: String,
    /// Seed the run used (it may differ from the file's after `--seed`).
    pub seed: u64,
    /// Simulated time (s): the time reached, for an interrupted run.
    pub sim_time: f64,
    /// `completed` or `interrupted`; absent in runs written before statuses existed.
    #[serde(default)]
    pub status: Option<String>,
    /// The signal that interrupted the run.
    #[serde(default)]
    pub interrupted_by: Option<String>,
    /// Trapped robots.
    pub trapped: TrappedExcerpt,
}

impl SummaryExcerpt {
    /// `interrupted at t = ... s (SIGINT)` for an interrupted run, else `None`.
    pub fn interrupted_label(&self) -> Option<String> {
        (self.status.as_deref() == Some("interrupted")).then(|| {
            format!(
                "interrupted at t = {} s ({})",
                self.sim_time,
                self.interrupted_by.as_deref().unwrap_or("signal")
            )
        })
    }

    /// The scenario name as figure titles show it: marked when the run was interrupted.
    pub fn title(&self) -> String {
        match self.interrupted_label() {
            Some(label) => format!("{} ({label})", self.scenario),
            None => self.scenario.clone(),
        }
    }
}

/// `summary.trapped`, reduced to the robots.
#[derive(Clone, Debug, PartialEq, Deserialize)]
pub struct TrappedExcerpt {
    /// Each trapped robot.
    pub robots: Vec<TrappedMark>,
}

/// Everything a figure or a replay needs from one run directory.
#[derive(Clone, Debug)]
pub struct RunRecord {
    /// The run directory.
    pub dir: PathBuf,
    /// The scenario as run: the copy in the directory, with the run's seed and duration.
    pub scenario: Scenario,
    /// The summary excerpt.
    pub summary: SummaryExcerpt,
    /// The trajectory; `None` when the run was made with `output.trajectory = false`.
    pub trajectory: Option<TrajectoryTable>,
    /// Collisions, in time order.
    pub collisions: Vec<CollisionEvent>,
    /// `goals.csv` or `goals.parquet`: one row per robot with a goal; empty for a run
    /// without goals.
    pub goals: Vec<GoalResultRow>,
    /// Each robot's radius from `robots.csv`, by id; empty when the run wrote none (one
    /// group: every robot has `[robot] radius`).
    pub radii: Vec<f64>,
    /// Each robot's sensing range from `robots.csv`, by id; empty likewise.
    pub sensing_ranges: Vec<f64>,
}

impl RunRecord {
    /// Reads `dir`, which `swarmsim run` wrote.
    pub fn load(dir: &Path) -> Result<Self, PlotError> {
        let read = |name: &str| {
            let path = dir.join(name);
            std::fs::read_to_string(&path)
                .map(|text| (path.clone(), text))
                .map_err(|e| PlotError::Read {
                    path,
                    message: e.to_string(),
                })
        };
        let (summary_path, summary_text) = read("summary.json")?;
        let summary: SummaryExcerpt =
            serde_json::from_str(&summary_text).map_err(|e| PlotError::Format {
                path: summary_path,
                line: e.line() as u64,
                message: e.to_string(),
            })?;
        let (scenario_path, scenario_text) = read("scenario.toml")?;
        let overrides = ScenarioOverrides {
            duration: Some(summary.sim_time),
            seed: Some(summary.seed),
        };
        let scenario = parse_scenario(&scenario_path, scenario_text, overrides).map_err(|e| {
            PlotError::Format {
                path: scenario_path.clone(),
                line: e.location.map_or(0, |(line, _)| line as u64),
                message: e.to_string(),
            }
        })?;
        let trajectory = RecordReader::<TrajectoryRow>::find(dir)?
            .map(|rows| TrajectoryTable::from_rows(rows, scenario.robots.len()))
            .transpose()?;
        let events = RecordReader::<EventRow>::find(dir)?.ok_or_else(|| PlotError::Read {
            path: dir.join("events.csv"),
            message: "no events.csv or events.parquet in the run directory".to_string(),
        })?;
        let events_path = events.path().to_path_buf();
        let collisions = read_collision_events(events)?;
        check_event_ids(&events_path, &collisions, &scenario)?;
        // `goals.csv` or `goals.parquet`, whichever the run wrote.
        let goals = read_goal_table(dir)?.unwrap_or_default();
        if let Some((goals_path, _)) = RecordFormat::find(dir, GoalResultRow::STEM) {
            check_goal_rows(&goals_path, &goals)?;
        }
        let (radii, sensing_ranges): (Vec<f64>, Vec<f64>) =
            read_bodies(&dir.join(ROBOT_TABLE_FILE), scenario.robots.len())?
                .into_iter()
                .unzip();
        Ok(Self {
            dir: dir.to_path_buf(),
            scenario,
            summary,
            trajectory,
            collisions,
            goals,
            radii,
            sensing_ranges,
        })
    }

    /// Number of robots.
    pub fn robots(&self) -> usize {
        self.scenario.robots.len()
    }

    /// Robot `robot`'s radius (m): its row of `robots.csv` when the run wrote one (robots
    /// of several groups), else `[robot] radius`.
    pub fn radius(&self, robot: usize) -> f64 {
        self.radii
            .get(robot)
            .copied()
            .unwrap_or(self.scenario.robot_radius)
    }

    /// Robot `robot`'s sensing range (m), from `robots.csv` likewise.
    pub fn sensing_range(&self, robot: usize) -> f64 {
        self.sensing_ranges
            .get(robot)
            .copied()
            .unwrap_or(self.scenario.sensing_range)
    }

    /// The largest robot radius (m).
    pub fn largest_radius(&self) -> f64 {
        self.radii
            .iter()
            .copied()
            .fold(self.scenario.robot_radius, f64::max)
    }
}

/// The `(radius, sensing_range)` of each row of `robots.csv` at `path`, by id, when the
/// file is there; every robot of the run must have its row, in id order, with a positive
/// finite radius and a finite sensing range from 0.
fn read_bodies(path: &Path, robots: usize) -> Result<Vec<(f64, f64)>, PlotError> {
    if !path.is_file() {
        return Ok(Vec::new());
    }
    let fail = |line: u64, message: String| PlotError::Format {
        path: path.to_path_buf(),
        line,
        message,
    };
    let mut reader = csv::Reader::from_path(path).map_err(|e| PlotError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let mut radii = Vec::with_capacity(robots);
    for row in reader.deserialize::<RobotTableRow>() {
        let line = radii.len() as u64 + 2;
        let row = row.map_err(|e| fail(line, e.to_string()))?;
        if row.robot as usize != radii.len() {
            return Err(fail(
                line,
                format!("robot {}, expected robot {}", row.robot, radii.len()),
            ));
        }
        if !(row.radius.is_finite() && row.radius > 0.0) {
            return Err(fail(
                line,
                format!("radius `{}` is not a positive length", row.radius),
            ));
        }
        if !(row.sensing_range.is_finite() && row.sensing_range >= 0.0) {
            return Err(fail(
                line,
                format!("sensing_range `{}` is not a length", row.sensing_range),
            ));
        }
        radii.push((row.radius, row.sensing_range));
    }
    if radii.len() != robots {
        return Err(fail(
            radii.len() as u64 + 1,
            format!("{} robots, but the scenario has {robots}", radii.len()),
        ));
    }
    Ok(radii)
}

/// Every event must name robots (and obstacles) the run has, at a finite time and place:
/// the simulator writes nothing else.
fn check_event_ids(
    path: &Path,
    events: &[CollisionEvent],
    scenario: &Scenario,
) -> Result<(), PlotError> {
    let robots = scenario.robots.len();
    let obstacles = scenario.obstacles.len();
    for (row, e) in events.iter().enumerate() {
        let problem = if ![e.t, e.x, e.y, e.depth].iter().all(|v| v.is_finite()) {
            Some(format!(
                "t, x, y and depth must be finite numbers; got {}, {}, {}, {}",
                e.t, e.x, e.y, e.depth
            ))
        } else if e.robot as usize >= robots {
            Some(format!(
                "robot {}, but the scenario has {robots} robots",
                e.robot
            ))
        } else {
            match e.kind {
                CollisionEventKind::RobotRobot if e.other as usize >= robots => Some(format!(
                    "other robot {}, but the scenario has {robots} robots",
                    e.other
                )),
                CollisionEventKind::RobotObstacle if e.other as usize >= obstacles => {
                    Some(format!(
                        "obstacle {}, but the scenario has {obstacles} obstacles",
                        e.other
                    ))
                }
                _ => None,
            }
        };
        if let Some(message) = problem {
            return Err(PlotError::Format {
                path: path.to_path_buf(),
                // Rows follow the header; a repeated header would shift this by one.
                line: row as u64 + 2,
                message,
            });
        }
    }
    Ok(())
}

/// Goals and arrivals are drawn where they are: every coordinate must be a number.
fn check_goal_rows(path: &Path, rows: &[GoalResultRow]) -> Result<(), PlotError> {
    for (i, row) in rows.iter().enumerate() {
        let arrival = [row.arrival_x, row.arrival_y, row.time_to_goal_s];
        let finite = [row.goal_x, row.goal_y, row.final_x, row.final_y]
            .into_iter()
            .chain(arrival.into_iter().flatten())
            .all(f64::is_finite);
        if !finite {
            return Err(PlotError::Format {
                path: path.to_path_buf(),
                line: i as u64 + 2,
                message: format!(
                    "robot {}: a goal, arrival or final coordinate is not a finite number",
                    row.robot
                ),
            });
        }
    }
    Ok(())
}
