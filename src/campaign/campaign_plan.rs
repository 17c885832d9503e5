//! The runs of a campaign: design points times replicates, each with its derived seed
//! and its resolved scenario, every point validated before anything runs.

use std::path::PathBuf;
use swarmsim_api::Plugin;

use super::axis::{AxisValues, value_text};
use super::campaign_error::CampaignError;
use super::campaign_loader::Campaign;
use super::design::expand_design;
use super::key_overlap::{keys_overlap, normal_key};
use super::run_seed::run_seed;
use crate::scenario::{
    KeyOverrideError, Scenario, ScenarioError, ScenarioOverrides, override_text, parse_scenario,
    relocate_error,
};
use crate::sim::{Simulation, SimulationOptions};

/// One design point: the axis values and the base scenario with them applied.
#[derive(Debug, Clone)]
pub struct DesignPoint {
    /// One value per axis, in axis order.
    pub values: Vec<toml::Value>,
    /// The base scenario's text with the values (and the `[output]` choices) applied;
    /// every line they do not touch stays where it was in the base file.
    pub text: String,
}

/// One run: a design point and a replicate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSpec {
    /// Index in the design, `point * replicates + replicate`.
    pub index: u64,
    /// The design point.
    pub point: usize,
    /// The replicate, from 0.
    pub replicate: u64,
    /// The run's scenario seed, `run_seed(campaign seed, index)`.
    pub seed: u64,
}

/// A planned campaign.
#[derive(Debug, Clone)]
pub struct CampaignPlan {
    /// The campaign.
    pub campaign: Campaign,
    /// Its design points.
    pub points: Vec<DesignPoint>,
    /// Every run, by index.
    pub runs: Vec<RunSpec>,
}

impl CampaignPlan {
    /// The run's directory name: `r` and the index, zero-padded to a common width.
    pub fn run_id(&self, index: u64) -> String {
        let width = self.runs.len().saturating_sub(1).to_string().len().max(5);
        format!("r{index:0width$}")
    }

    /// The resolved scenario text of a run.
    pub fn scenario_text(&self, run: &RunSpec) -> String {
        let seed = toml::Value::Integer(run.seed as i64);
        override_text(
            &self.points[run.point].text,
            &[("simulation.seed".to_string(), seed)],
        )
        .expect("the point's text was parsed when it was planned, and `simulation` is a table")
    }

    /// The path the run's scenario is named by in messages.
    pub fn scenario_label(&self, run: &RunSpec) -> PathBuf {
        PathBuf::from(format!(
            "{} [run {}]",
            self.campaign.scenario_path.display(),
            self.run_id(run.index)
        ))
    }

    /// `error`, found in a run's scenario text, placed in the base scenario file as
    /// written: a line the campaign left as it was keeps its line there, and an error
    /// about a key the campaign set (an axis, `[set]`, `[output]`) says which value it
    /// was given. `point` is the run's design point.
    pub fn in_written_files(
        &self,
        mut error: ScenarioError,
        point: &DesignPoint,
        run: &RunSpec,
    ) -> ScenarioError {
        error.file = self.campaign.scenario_path.clone();
        let mut sets = self.campaign.set.clone();
        sets.extend(
            self.campaign
                .axes
                .iter()
                .map(|a| a.key.clone())
                .zip(point.values.iter().cloned()),
        );
        relocate_error(
            error,
            &self.campaign.scenario_source,
            &self.scenario_text(run),
            &sets,
        )
    }

    /// Parses and validates a run's scenario.
    pub fn scenario(&self, run: &RunSpec) -> Result<Scenario, ScenarioError> {
        parse_scenario(
            &self.scenario_label(run),
            self.scenario_text(run),
            ScenarioOverrides::default(),
        )
    }
}

/// Designs of at least this many points report their check on stderr.
pub const REPORTED_DESIGN_POINTS: usize = 10_000;

/// Expands the design and validates every point, so a bad value fails the campaign
/// before any run starts; `plugins` (the list the runs will use) check axes inside
/// `[plugins]`. With `progress`, a design of [`REPORTED_DESIGN_POINTS`] or more says on
/// stderr that it is being checked, and how far, every tenth of the way: each point's
/// text is resolved, then validated as a whole scenario (0.1 to 0.2 ms for a small one).
pub fn plan_campaign(
    campaign: Campaign,
    plugins: &[Box<dyn Plugin>],
    progress: bool,
) -> Result<CampaignPlan, CampaignError> {
    // Reported with the base file's line and column, before any override sees it.
    campaign
        .scenario_source
        .parse::<toml::Table>()
        .map_err(|e: toml::de::Error| {
            crate::scenario::parse_error(&campaign.scenario_path, &campaign.scenario_source, &e)
        })?;
    // The base scenario must be valid on its own, so errors below are the axes' doing.
    parse_scenario(
        &campaign.scenario_path,
        campaign.scenario_source.clone(),
        ScenarioOverrides::default(),
    )?;
    let base = fixed_base(&campaign)?;
    let values = expand_design(&campaign.axes, campaign.file.design, campaign.file.seed);
    let report = PlanProgress::new(progress, values.len());
    let output = campaign.file.output;
    let mut points = Vec::with_capacity(values.len());
    for (p, point_values) in values.into_iter().enumerate() {
        report.at(p, "resolved");
        let mut overrides: Vec<(String, toml::Value)> = campaign
            .axes
            .iter()
            .map(|a| a.key.clone())
            .zip(point_values.iter().cloned())
            .collect();
        overrides.push((
            "output.trajectory".into(),
            toml::Value::Boolean(output.trajectory),
        ));
        if let Some(format) = output.format {
            overrides.push((
                "output.format".into(),
                toml::Value::String(format.extension().into()),
            ));
        }
        let text = override_text(&base, &overrides).map_err(|e| key_error(&campaign, &e))?;
        points.push(DesignPoint {
            values: point_values,
            text,
        });
    }
    let replicates = campaign.file.replicates as u64;
    let runs = (0..points.len() as u64 * replicates)
        .map(|index| RunSpec {
            index,
            point: (index / replicates) as usize,
            replicate: index % replicates,
            seed: run_seed(campaign.file.seed, index),
        })
        .collect();
    let plan = CampaignPlan {
        campaign,
        points,
        runs,
    };
    validate_points(&plan, plugins, &report)?;
    Ok(plan)
}

/// The base scenario with the campaign's `[set]` applied, validated, so a bad fixed
/// value is reported at its `set.KEY` before any axis is tried.
fn fixed_base(campaign: &Campaign) -> Result<String, CampaignError> {
    if campaign.set.is_empty() {
        return Ok(campaign.scenario_source.clone());
    }
    let at_set = |key: &str, value: String, message: String| -> CampaignError {
        let key = format!("set.{key}");
        ScenarioError::new(&campaign.path, key.clone(), message)
            .with_value(value)
            .at(crate::scenario::locate_key(&campaign.source, &key))
            .into()
    };
    let value_of = |key: &str| {
        campaign
            .set
            .iter()
            .find(|(k, _)| k == key)
            .map_or(String::new(), |(_, v)| v.to_string())
    };
    let text = override_text(&campaign.scenario_source, &campaign.set).map_err(|e| {
        at_set(
            &e.key,
            value_of(&e.key),
            format!(
                "unknown scenario key path in {}: {}",
                campaign.scenario_path.display(),
                e.message
            ),
        )
    })?;
    let label = PathBuf::from(format!("{} [with [set]]", campaign.scenario_path.display()));
    if let Err(e) = parse_scenario(&label, text.clone(), ScenarioOverrides::default()) {
        let keys = campaign.set.iter().map(|(k, _)| k.as_str());
        let message = e.to_string();
        return Err(match blamed_axis(keys, &e.key, &message) {
            Some(i) => at_set(&campaign.set[i].0, campaign.set[i].1.to_string(), message),
            None => ScenarioError::new(&campaign.path, "set", message)
                .at(crate::scenario::locate_key(&campaign.source, "set"))
                .into(),
        });
    }
    Ok(text)
}

/// An axis key that names no place in the scenario, reported at the axis.
fn key_error(campaign: &Campaign, e: &KeyOverrideError) -> CampaignError {
    let i = campaign
        .axes
        .iter()
        .position(|a| a.key == e.key)
        .unwrap_or(0);
    let key = format!("axis[{i}].key");
    ScenarioError::new(
        &campaign.path,
        key.clone(),
        format!(
            "unknown scenario key path in {}: {}",
            campaign.scenario_path.display(),
            super::campaign_error::one_line(&e.message)
        ),
    )
    .with_value(format!("{:?}", e.key))
    .at(crate::scenario::locate_key(&campaign.source, &key))
    .into()
}

/// Loads every point's scenario (its first replicate); with an axis inside
/// `[plugins]`, also builds its world, since plugins check their own keys there.
fn validate_points(
    plan: &CampaignPlan,
    plugins: &[Box<dyn Plugin>],
    report: &PlanProgress,
) -> Result<(), CampaignError> {
    let axes = &plan.campaign.axes;
    let builds_world = axes.iter().any(|a| a.key.starts_with("plugins."));
    let plugins = builds_world.then_some(plugins);
    let replicates = plan.campaign.file.replicates as usize;
    for (p, point) in plan.points.iter().enumerate() {
        report.at(p, "checked");
        let run = plan.runs[p * replicates];
        let result = plan.scenario(&run).map_err(|e| {
            (
                e.key.clone(),
                plan.in_written_files(e, point, &run).to_string(),
            )
        });
        let result = result.and_then(|scenario| match &plugins {
            Some(plugins) => Simulation::new(&scenario, plugins, SimulationOptions::default())
                .map(drop)
                .map_err(|e| (String::new(), e.to_string())),
            None => Ok(()),
        });
        if let Err((key, message)) = result {
            // The base scenario is valid alone, so a lone axis is to blame whatever key
            // the error names.
            let blamed = blamed_axis(axes.iter().map(|a| a.key.as_str()), &key, &message)
                .or((axes.len() == 1).then_some(0));
            let (axis, value, location) = match blamed {
                Some(a) => (
                    axes[a].key.clone(),
                    value_text(&point.values[a]),
                    axis_value_location(&plan.campaign, a, &point.values[a]),
                ),
                None => (
                    axes.iter()
                        .map(|a| a.key.as_str())
                        .collect::<Vec<_>>()
                        .join("`, `"),
                    point
                        .values
                        .iter()
                        .map(value_text)
                        .collect::<Vec<_>>()
                        .join(", "),
                    None,
                ),
            };
            let at = location.map_or(String::new(), |(line, column)| format!(":{line}:{column}"));
            return Err(CampaignError::Point {
                file: format!("{}{at}", plan.campaign.path.display()),
                run: plan.run_id(run.index),
                axis,
                value,
                message,
            });
        }
    }
    Ok(())
}

/// Line and column in the campaign file of axis `a`'s `value`: the element of its
/// `values` list when it has one, else the axis's `key` (a range or sampled axis's value
/// is on no line).
fn axis_value_location(
    campaign: &Campaign,
    a: usize,
    value: &toml::Value,
) -> Option<(usize, usize)> {
    let listed = match &campaign.axes[a].values {
        AxisValues::Listed(values) => values.iter().position(|v| v == value),
        AxisValues::Sampled { .. } => None,
    };
    let written = |path: &str| {
        crate::scenario::written_value(&campaign.source, path)
            .and(crate::scenario::locate_key(&campaign.source, path))
    };
    listed
        .and_then(|j| written(&format!("axis[{a}].values[{j}]")))
        .or_else(|| written(&format!("axis[{a}].key")))
}

/// Lines on stderr while a large design is planned: one at the start, then one every
/// tenth of the way through each phase (resolving each point's text, checking it).
struct PlanProgress {
    total: usize,
    on: bool,
}

impl PlanProgress {
    fn new(progress: bool, total: usize) -> Self {
        let on = progress && total >= REPORTED_DESIGN_POINTS;
        if on {
            eprintln!("checking {total} design points");
        }
        Self { total, on }
    }

    /// Point `p` (from 0) of the phase `done` ("resolved", "checked") is next.
    fn at(&self, p: usize, done: &str) {
        if self.on && p > 0 && p.is_multiple_of(self.total.div_ceil(10)) {
            eprintln!(
                "{done} {p} of {} design points ({}%)",
                self.total,
                p * 100 / self.total
            );
        }
    }
}

/// The axis (or `[set]` key) an error is about: the one whose key is, or contains, the
/// key the error names (`obstacles[1].center` is axis `obstacles.1.center`), or that the
/// message mentions.
fn blamed_axis<'a>(
    keys: impl Iterator<Item = &'a str>,
    error_key: &str,
    message: &str,
) -> Option<usize> {
    let error_key = normal_key(error_key);
    let keys: Vec<String> = keys.map(normal_key).collect();
    keys.iter()
        .position(|k| !error_key.is_empty() && keys_overlap(k, &error_key))
        .or_else(|| {
            let message = normal_key(message);
            keys.iter().position(|k| message.contains(k.as_str()))
        })
}
