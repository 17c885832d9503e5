//! Which figures a run gets, and writing them all.

use std::path::{Path, PathBuf};

use super::arrivals_figure::ArrivalsFigure;
use super::collision_count_figure::CollisionCountFigure;
use super::density_figure::DensityFigure;
use super::figure_output::{FigureFormat, write_figure};
use super::gap_figure::GapFigure;
use super::marked_times::marked_times;
use super::plot_error::PlotError;
use super::reference_gaps::reference_gaps;
use super::robot_selection::default_selection;
use super::run_record::RunRecord;
use super::trajectory_figure::TrajectoryFigure;
use super::velocity_figure::VelocityFigure;

/// Above this many robots a run is a swarm: density snapshots and collision counts
/// replace the drawing of every path.
pub const SWARM_THRESHOLD: usize = 50;

/// Number of marked times (A, B, ...).
const MARKED_TIMES: usize = 4;

/// What to draw and where.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotRequest {
    /// Directory the figures go into (created if missing).
    pub out_dir: PathBuf,
    /// PNG, SVG or both.
    pub format: FigureFormat,
    /// Robots to draw; `None` draws every path (not for swarms) and singles out the
    /// default selection.
    pub robots: Option<Vec<u32>>,
}

/// The files written, and notes on figures that could not be made.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PlotOutcome {
    /// Files written.
    pub files: Vec<PathBuf>,
    /// Why a figure is missing, one line each.
    pub notes: Vec<String>,
}

/// Writes every figure `record` supports.
///
/// A run with at most [`SWARM_THRESHOLD`] robots gets `trajectory`, `velocity` and
/// `gap`; a swarm gets `density` and `collisions`, plus `velocity` and `gap` for the
/// selected robots, and `trajectory` only for an explicit `--robots` list.
pub fn write_figures(record: &RunRecord, request: &PlotRequest) -> Result<PlotOutcome, PlotError> {
    create_dir(&request.out_dir)?;
    let swarm = record.robots() > SWARM_THRESHOLD;
    let selected = request
        .robots
        .clone()
        .unwrap_or_else(|| default_selection(record));
    let mut outcome = PlotOutcome::default();
    let marks = record
        .trajectory
        .as_ref()
        .map(|t| marked_times(t, &selected, MARKED_TIMES))
        .unwrap_or_default();
    let paths = match (&request.robots, swarm) {
        (Some(list), _) => Some(list.clone()),
        (None, false) => Some((0..record.robots() as u32).collect()),
        (None, true) => None,
    };
    let out = &request.out_dir;
    let format = request.format;
    match paths {
        Some(paths) => {
            let figure = TrajectoryFigure {
                record,
                paths,
                highlighted: selected.clone(),
                marks: marks.clone(),
            };
            outcome.files.extend(write_figure(&figure, out, format)?);
        }
        None => outcome.notes.push(format!(
            "trajectory: skipped for a swarm of {} robots (give --robots to draw some paths)",
            record.robots()
        )),
    }
    if !record.goals.is_empty() {
        outcome
            .files
            .extend(write_figure(&ArrivalsFigure { record }, out, format)?);
    }
    let Some(table) = record.trajectory.as_ref().filter(|t| t.frames() > 0) else {
        outcome.notes.push(
            "velocity, gap, density: no trajectory.csv rows (output.trajectory = false?)"
                .to_string(),
        );
        if swarm {
            outcome
                .files
                .extend(write_figure(&CollisionCountFigure { record }, out, format)?);
        }
        return Ok(outcome);
    };
    let velocity = VelocityFigure {
        record,
        table,
        robots: selected.clone(),
        marks: marks.clone(),
    };
    outcome.files.extend(write_figure(&velocity, out, format)?);
    let gap = GapFigure {
        record,
        table,
        robots: selected,
        marks,
        references: reference_gaps(&record.scenario),
    };
    outcome.files.extend(write_figure(&gap, out, format)?);
    if swarm {
        outcome
            .files
            .extend(write_figure(&DensityFigure { record, table }, out, format)?);
        outcome
            .files
            .extend(write_figure(&CollisionCountFigure { record }, out, format)?);
    }
    Ok(outcome)
}

fn create_dir(dir: &Path) -> Result<(), PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError::Write {
        path: dir.to_path_buf(),
        message: e.to_string(),
    })
}
