//! The trajectory record read back into frames: every robot's state at every recorded
//! time.

use std::path::Path;

use crate::record::{RecordFormat, RecordReadError, RecordReader, RecordRow, TrajectoryRow};

use super::plot_error::PlotError;

/// One robot at one recorded time. Stored in `f32`: a 1,000-robot run with thousands of
/// frames must fit in memory, and single precision is far finer than a pixel or a
/// quantised replay position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotSample {
    /// Position x (m).
    pub x: f32,
    /// Position y (m).
    pub y: f32,
    /// Velocity x (m/s).
    pub vx: f32,
    /// Velocity y (m/s).
    pub vy: f32,
    /// Gap to the closest sensed obstacle (m); NaN when nothing is sensed.
    pub gap: f32,
    /// Index of that obstacle; `None` when nothing is sensed.
    pub obstacle: Option<u32>,
    /// Heading (rad) of a robot that has one (the record's `theta`); NaN otherwise.
    pub theta: f32,
}

impl RobotSample {
    /// A robot with no row at this time (it never happens with files the simulator
    /// writes, but a hand-edited file must not shift the other robots).
    const ABSENT: RobotSample = RobotSample {
        x: f32::NAN,
        y: f32::NAN,
        vx: f32::NAN,
        vy: f32::NAN,
        gap: f32::NAN,
        obstacle: None,
        theta: f32::NAN,
    };

    /// `true` when the row existed.
    pub fn is_present(&self) -> bool {
        !self.x.is_nan()
    }
}

/// All recorded frames, robots in id order within each frame.
#[derive(Clone, Debug, PartialEq)]
pub struct TrajectoryTable {
    /// Recorded times (s), increasing.
    pub times: Vec<f64>,
    /// Number of robots per frame.
    pub robots: usize,
    /// `samples[frame * robots + robot]`.
    pub samples: Vec<RobotSample>,
}

impl TrajectoryTable {
    /// Reads the trajectory record at `path` (CSV or Parquet, by its extension), which
    /// holds rows for robots `0..robots`.
    pub fn read(path: &Path, robots: usize) -> Result<Self, PlotError> {
        let format = if path.extension().is_some_and(|e| e == "parquet") {
            RecordFormat::Parquet
        } else {
            RecordFormat::Csv
        };
        Self::from_rows(RecordReader::<TrajectoryRow>::open(path, format)?, robots)
    }

    /// Groups `rows`, in file order, into frames of robots `0..robots`.
    pub fn from_rows(rows: RecordReader<TrajectoryRow>, robots: usize) -> Result<Self, PlotError> {
        let path = rows.path().to_path_buf();
        let mut table = TrajectoryTable {
            times: Vec::new(),
            robots,
            samples: Vec::new(),
        };
        for row in rows {
            let (location, row) = row?;
            let format_error =
                |message: String| RecordReadError::new(&path, Some(location), message);
            let robot = row.robot as usize;
            // The simulator never writes NaN or infinity.
            if let Some((name, value)) = row.first_non_finite() {
                return Err(
                    format_error(format!("{name} is `{value}`, not a finite number")).into(),
                );
            }
            if robot >= robots {
                return Err(format_error(format!(
                    "robot {robot}, but the scenario has {robots} robots"
                ))
                .into());
            }
            let t = row.t;
            if table.times.last() != Some(&t) {
                if table.times.last().is_some_and(|&last| t < last) {
                    return Err(format_error(format!("time {t} goes backwards")).into());
                }
                table.times.push(t);
                table
                    .samples
                    .resize(table.times.len() * robots, RobotSample::ABSENT);
            }
            let frame = table.times.len() - 1;
            table.samples[frame * robots + robot] = RobotSample {
                x: row.x as f32,
                y: row.y as f32,
                vx: row.vx as f32,
                vy: row.vy as f32,
                gap: row.gap.map_or(f32::NAN, |g| g as f32),
                obstacle: row.obstacle,
                theta: row.theta.map_or(f32::NAN, |theta| theta as f32),
            };
        }
        Ok(table)
    }

    /// Number of recorded frames.
    pub fn frames(&self) -> usize {
        self.times.len()
    }

    /// Robot `robot` at frame `frame`.
    pub fn sample(&self, frame: usize, robot: usize) -> &RobotSample {
        &self.samples[frame * self.robots + robot]
    }

    /// Whether the record has headings (a `theta` column).
    pub fn has_headings(&self) -> bool {
        self.samples.iter().any(|s| !s.theta.is_nan())
    }

    /// The ids of the robots with no heading in any frame, in a record that has some
    /// headings (a run mixing differential drives with holonomic robots); empty when no
    /// robot or every robot has one.
    pub fn robots_without_heading(&self) -> Vec<usize> {
        if !self.has_headings() {
            return Vec::new();
        }
        (0..self.robots)
            .filter(|&robot| {
                (0..self.frames()).all(|frame| self.sample(frame, robot).theta.is_nan())
            })
            .collect()
    }

    /// All robots at frame `frame`.
    pub fn frame(&self, frame: usize) -> &[RobotSample] {
        &self.samples[frame * self.robots..(frame + 1) * self.robots]
    }

    /// Robot `robot` over time: `(t, sample)` for every frame where it has a row.
    pub fn robot_series(&self, robot: usize) -> impl Iterator<Item = (f64, &RobotSample)> + '_ {
        self.times
            .iter()
            .enumerate()
            .map(move |(frame, &t)| (t, self.sample(frame, robot)))
            .filter(|(_, s)| s.is_present())
    }

    /// The frame whose time is closest to `t` (the earlier one on a tie).
    pub fn frame_at(&self, t: f64) -> usize {
        let after = self.times.partition_point(|&ft| ft < t);
        if after == 0 {
            return 0;
        }
        let before = after - 1;
        match self.times.get(after) {
            Some(&next) if next - t < t - self.times[before] => after,
            _ => before,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_at_picks_the_nearest_frame_and_the_earlier_on_a_tie() {
        let table = TrajectoryTable {
            times: vec![0.0, 1.0, 2.0],
            robots: 0,
            samples: Vec::new(),
        };
        let frames: Vec<usize> = [-5.0, 0.4, 0.5, 0.6, 1.9, 7.0]
            .iter()
            .map(|&t| table.frame_at(t))
            .collect();
        assert_eq!(frames, vec![0, 0, 0, 1, 2, 2]);
    }

    #[test]
    fn rows_are_grouped_into_frames_with_empty_gaps_as_nan() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trajectory.csv");
        std::fs::write(
            &path,
            "t,robot,x,y,vx,vy,ux,uy,gap,obstacle\n\
             0.0,0,1,2,0.1,0,0,0,,\n0.0,1,3,4,0,0,0,0,0.25,2\n\
             0.1,0,1.1,2,0.1,0,0,0,,\n0.1,1,3,4,0,0,0,0,0.2,2\n",
        )
        .unwrap();
        let table = TrajectoryTable::read(&path, 2).unwrap();
        assert_eq!(table.times, vec![0.0, 0.1]);
        assert!(table.sample(0, 0).gap.is_nan() && table.sample(0, 0).obstacle.is_none());
        assert_eq!(table.sample(1, 1).obstacle, Some(2));
        assert_eq!(table.sample(1, 0).x, 1.1);
        assert!(
            TrajectoryTable::read(&path, 1).is_err(),
            "robot 1 is beyond a one-robot run"
        );
        assert!(!table.has_headings() && table.sample(0, 0).theta.is_nan());
    }

    #[test]
    fn a_theta_column_gives_each_sample_its_heading() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trajectory.csv");
        std::fs::write(
            &path,
            "t,robot,x,y,vx,vy,ux,uy,gap,obstacle,theta\n\
             0.0,0,1,2,0.1,0,0,0,,,0.5\n0.0,1,3,4,0,0,0,0,0.25,2,-3\n",
        )
        .unwrap();
        let table = TrajectoryTable::read(&path, 2).unwrap();
        assert!(table.has_headings());
        assert_eq!(table.sample(0, 0).theta, 0.5);
        assert_eq!(table.sample(0, 1).theta, -3.0);
    }
}
