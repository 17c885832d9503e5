//! The `navigation` section of `summary.json`: arrivals, times to goal, path lengths,
//! stuck robots.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// What one robot with a task did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotOutcome {
    /// Robot id.
    pub robot: u32,
    /// Start (m).
    pub start: DVec2,
    /// Last goal (m).
    pub goal: DVec2,
    /// Shortest free-space path through its points (m).
    pub straight: f64,
    /// Distance travelled until arrival plus the straight rest from the arrival point to
    /// the goal, or the distance travelled until the end for a robot that did not
    /// arrive (m).
    pub path_length: f64,
    /// Arrival time (s).
    pub arrived_at: Option<f64>,
    /// Position at arrival (m).
    pub arrival_point: Option<DVec2>,
    /// Position at the end (m).
    pub final_position: DVec2,
    /// A patrol: it never arrives, and is left out of the arrival statistics.
    pub looping: bool,
    /// Net displacement over the stuck window, when the window began before the end.
    pub window_displacement: Option<f64>,
}

/// Mean, median, 90th percentile and maximum; `null` when nothing was measured.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, Default, PartialEq)]
pub struct Spread {
    /// Mean.
    pub mean: Option<f64>,
    /// Median (the 50th percentile).
    pub median: Option<f64>,
    /// 90th percentile, interpolated linearly between ranks.
    pub p90: Option<f64>,
    /// Largest.
    pub max: Option<f64>,
}

impl Spread {
    /// The spread of `values` (any order).
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        Self {
            mean: Some(sorted.iter().sum::<f64>() / sorted.len() as f64),
            median: Some(percentile(&sorted, 0.5)),
            p90: Some(percentile(&sorted, 0.9)),
            max: sorted.last().copied(),
        }
    }
}

/// The `q` quantile of sorted `values`, linear between the ranks around `q (n - 1)`.
fn percentile(sorted: &[f64], q: f64) -> f64 {
    let rank = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo as f64)
}

/// A robot that has not arrived and barely moved over the stuck window.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct StuckRobot {
    /// Robot id.
    pub robot: u32,
    /// Final position x (m).
    pub x: f64,
    /// Final position y (m).
    pub y: f64,
    /// Net displacement over the window (m).
    pub displacement: f64,
}

/// The stuck robots.
#[derive(Serialize, Deserialize, Clone, Debug, Default, PartialEq)]
pub struct StuckReport {
    /// How many.
    pub count: usize,
    /// Window used (s).
    pub window_s: f64,
    /// Net displacement below which a robot that has not arrived is stuck (m).
    pub threshold_m: f64,
    /// Each stuck robot, by id.
    pub robots: Vec<StuckRobot>,
}

/// Everything the `navigation` section holds.
#[derive(Serialize, Deserialize, Clone, Debug, Default, PartialEq)]
pub struct NavigationSummary {
    /// `all_arrived` when the stop condition ended the run, else `duration`.
    pub ended_by: String,
    /// Robots with a task (patrols included).
    pub robots_with_goals: usize,
    /// Robots with a last goal (patrols excluded).
    pub robots_with_final_goals: usize,
    /// Robots that reached their last goal.
    pub arrived: usize,
    /// `arrived / robots_with_final_goals`; null without such robots.
    pub success_rate: Option<f64>,
    /// Arrival times of the robots that arrived (s).
    pub time_to_goal: Spread,
    /// When the last robot arrived (s); null unless every robot with a last goal did.
    pub makespan: Option<f64>,
    /// Arrival time minus `straight / v0`, over the robots that arrived (s).
    pub extra_time: Spread,
    /// Path length over straight length, over the robots that arrived from a start
    /// away from their goals.
    pub path_ratio: Spread,
    /// Robots not arrived that moved less than the threshold over the window.
    pub stuck: StuckReport,
}

impl NavigationSummary {
    /// The line `swarmsim run` prints: arrivals, the spread of times to goal, the
    /// makespan, path ratio and stuck robots, and what ended the run.
    pub fn human_line(&self) -> String {
        let secs = |v: Option<f64>| v.map_or("–".to_string(), |t| format!("{t:.1} s"));
        let rate = self
            .success_rate
            .map_or(String::new(), |r| format!(" ({:.0}%)", 100.0 * r));
        let ratio = self
            .path_ratio
            .mean
            .map_or("–".to_string(), |r| format!("{r:.3}"));
        format!(
            "navigation: arrived {}/{}{rate}, time to goal mean {} p90 {}, makespan {}, path ratio mean {ratio}, stuck {}; ended by {}\n",
            self.arrived,
            self.robots_with_final_goals,
            secs(self.time_to_goal.mean),
            secs(self.time_to_goal.p90),
            secs(self.makespan),
            self.stuck.count,
            self.ended_by,
        )
    }
}

/// The section for `outcomes` (robots with tasks, by id), robots seeking at `v0`.
pub fn navigation_summary(
    outcomes: &[RobotOutcome],
    v0: f64,
    ended_by: &str,
    stuck_window: f64,
    stuck_threshold: f64,
) -> NavigationSummary {
    let finite: Vec<&RobotOutcome> = outcomes.iter().filter(|o| !o.looping).collect();
    let arrived: Vec<(&RobotOutcome, f64)> = finite
        .iter()
        .filter_map(|o| o.arrived_at.map(|t| (*o, t)))
        .collect();
    let times: Vec<f64> = arrived.iter().map(|(_, t)| *t).collect();
    let extra: Vec<f64> = arrived.iter().map(|(o, t)| t - o.straight / v0).collect();
    let ratios: Vec<f64> = arrived
        .iter()
        .filter(|(o, _)| o.straight > 0.0)
        .map(|(o, _)| o.path_length / o.straight)
        .collect();
    let stuck: Vec<StuckRobot> = outcomes
        .iter()
        .filter(|o| o.arrived_at.is_none())
        .filter_map(|o| {
            let d = o.window_displacement?;
            (d < stuck_threshold).then_some(StuckRobot {
                robot: o.robot,
                x: o.final_position.x,
                y: o.final_position.y,
                displacement: d,
            })
        })
        .collect();
    let time_to_goal = Spread::of(&times);
    NavigationSummary {
        ended_by: ended_by.to_string(),
        robots_with_goals: outcomes.len(),
        robots_with_final_goals: finite.len(),
        arrived: arrived.len(),
        success_rate: (!finite.is_empty()).then(|| arrived.len() as f64 / finite.len() as f64),
        makespan: (arrived.len() == finite.len() && !finite.is_empty())
            .then_some(time_to_goal.max)
            .flatten(),
        time_to_goal,
        extra_time: Spread::of(&extra),
        path_ratio: Spread::of(&ratios),
        stuck: StuckReport {
            count: stuck.len(),
            window_s: stuck_window,
            threshold_m: stuck_threshold,
            robots: stuck,
        },
    }
}
