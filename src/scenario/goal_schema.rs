//! The scenario keys of goals, as serde reads them: `[goals]`, a spawn group's `goal`
//! rule. Every key is documented in `scenarios/README.md`.

use serde::{Deserialize, Serialize};

use super::pair_field::optional_pair;

/// The top-level table that gives goals their parameters, and whose presence installs
/// the goal stage and its summary section.
pub const GOALS_TABLE: &str = "goals";

/// `[goals]`: how robots with a goal seek it, and what happens when they get there.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GoalsSection {
    /// Preferred speed `v0` (m/s): the desired speed far from the goal.
    pub v0: f64,
    /// Inside this distance of its current goal (m) a robot's desired speed shrinks
    /// linearly to zero at the goal.
    #[serde(default = "default_slow_radius")]
    pub slow_radius: f64,
    /// A robot within this distance of its goal (m) has reached it.
    #[serde(default = "default_arrival_radius")]
    pub arrival_radius: f64,
    /// What a robot does once it reached its last goal: `hold` (it stays) or `remove`
    /// (it leaves the world).
    #[serde(default)]
    pub on_arrival: OnArrival,
    /// End the run once every robot with a final goal has reached it.
    #[serde(default = "default_true")]
    pub stop_when_arrived: bool,
    /// Window of the stuck test (s).
    #[serde(default = "default_stuck_window")]
    pub stuck_window: f64,
    /// A robot that has not arrived and moved less than this over the window (m) is
    /// stuck; default one robot radius.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stuck_distance: Option<f64>,
}

/// The choices of `[goals] on_arrival`.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum OnArrival {
    /// The robot stays in the world; its desired velocity keeps pulling it to the goal.
    #[default]
    Hold,
    /// The robot leaves the world, as in RVO2's examples: from the next step on it has no
    /// engine body, nothing senses or drives it, and it writes no trajectory rows; the
    /// summary still counts its arrival.
    Remove,
}

/// A `[[spawn]]` group's `goal` table: one rule giving every robot of the group a goal.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GoalRuleEntry {
    /// `point`, `antipodal`, `mirror`, `offset`, `region` or `list`.
    pub rule: GoalRuleKind,
    /// The one goal of every robot (`point`).
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub point: Option<[f64; 2]>,
    /// The point starts are mirrored through (`antipodal`); default the centre of the
    /// group's disk or rectangle.
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub through: Option<[f64; 2]>,
    /// Which coordinate is mirrored (`mirror`): `x` mirrors about the vertical line
    /// `x = at`, `y` about the horizontal line `y = at`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<MirrorAxis>,
    /// Where the mirror line is (`mirror`) (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub at: Option<f64>,
    /// Goal minus start, the same for every robot (`offset`) (m).
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub offset: Option<[f64; 2]>,
    /// Smallest corner of the goal rectangle (`region`, for `grid` and `random` groups).
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub min: Option<[f64; 2]>,
    /// Largest corner of the goal rectangle (`region`, for `grid` and `random` groups).
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub max: Option<[f64; 2]>,
    /// Centre of the goal disk (`region`, for `disk` groups).
    #[serde(
        default,
        deserialize_with = "optional_pair",
        skip_serializing_if = "Option::is_none"
    )]
    pub center: Option<[f64; 2]>,
    /// Radius of the goal disk (`region`, for `disk` groups).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    /// One goal per robot, in the group's placement order (`list`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<Vec<f64>>>,
}

/// The rules of a spawn group's `goal.rule`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum GoalRuleKind {
    /// Every robot goes to `point`.
    Point,
    /// Each start mirrored through `through`: `2 c - start`.
    Antipodal,
    /// Each start mirrored about a line `x = at` or `y = at`.
    Mirror,
    /// Each start plus `offset`.
    Offset,
    /// The group's region mapped onto a second one, so the goals keep the starts' pattern.
    Region,
    /// `points`, one per robot.
    List,
}

/// The axes of `goal.axis`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum MirrorAxis {
    /// The x coordinate is mirrored (about a vertical line).
    X,
    /// The y coordinate is mirrored (about a horizontal line).
    Y,
}

fn default_slow_radius() -> f64 {
    0.5
}
fn default_arrival_radius() -> f64 {
    0.05
}
fn default_stuck_window() -> f64 {
    10.0
}
fn default_true() -> bool {
    true
}
