//! `swarmsim sweep plot`: a metric of a merged campaign over one axis (line with error
//! bars over replicates), one line per value of another axis (`--series`), or over two
//! axes (heat map), with `swarmsim check` quantities drawn where their unit belongs.

use std::path::{Path, PathBuf};
use swarmsim_api::Plugin;

use crate::campaign::{
    CampaignManifest, CampaignPlan, RESULTS_FILE, load_campaign, plan_campaign, spec_hash,
    value_text,
};
use crate::plot::{
    ByKind, FigureFormat, ReferencePlacement, SweepFigure, SweepQuery, SweepReference, SweepSeries,
    axis_unit, check_unit, metric_unit, read_sweep_series, write_figure_as,
};
use crate::theory::CheckReport;

/// How runs at the same plotted position but different values of an unplotted axis
/// are combined.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum PoolMode {
    /// Average them with the replicates (said in the subtitle).
    Mean,
}

/// Arguments of `swarmsim sweep plot`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepPlotArgs {
    /// The campaign directory (with results.csv, from `sweep` or `sweep merge`).
    pub dir: PathBuf,
    /// The axis (column) along x.
    #[arg(long)]
    pub x: String,
    /// A second axis along y: draws a heat map.
    #[arg(long, conflicts_with = "series")]
    pub y: Option<String>,
    /// A second axis drawn as one line per value, with a legend.
    #[arg(long, value_name = "AXIS")]
    pub series: Option<String>,
    /// The column plotted (e.g. trapped.count, collisions.robot_obstacle).
    #[arg(long)]
    pub metric: String,
    /// Keep only rows whose column KEY equals VALUE; repeatable.
    #[arg(long = "where", value_name = "KEY=VALUE")]
    pub filters: Vec<String>,
    /// Average over axes that are neither plotted nor fixed by --where. Without it such
    /// axes are still averaged, and named in the subtitle and on stderr.
    #[arg(long, value_enum)]
    pub pool: Option<PoolMode>,
    /// Draw a `swarmsim check --json` quantity, evaluated on each design point's
    /// scenario: along x when it has the x axis's unit (p_max_geometric over
    /// controller.p), as a curve on the metric's axis when it has the metric's
    /// (delta_e with min_gap); refused otherwise. Repeatable.
    #[arg(long = "check", value_name = "KEY")]
    pub checks: Vec<String>,
    /// Draw x on a log scale.
    #[arg(long)]
    pub log_x: bool,
    /// Output directory [default: DIR/plots].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// File name without extension [default: from the metric and axes].
    #[arg(long)]
    pub name: Option<String>,
    /// Image files to write.
    #[arg(long, value_enum, default_value = "both")]
    pub format: FigureFormat,
}

/// Runs `swarmsim sweep plot`.
pub fn sweep_plot_command(args: &SweepPlotArgs, plugins: &[Box<dyn Plugin>]) -> Result<(), String> {
    let filters: Vec<(String, String)> = args
        .filters
        .iter()
        .map(|f| {
            f.split_once('=')
                .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
                .ok_or_else(|| format!("--where {f}: expected KEY=VALUE"))
        })
        .collect::<Result<_, _>>()?;
    let manifest = CampaignManifest::read(&args.dir).map_err(|e| e.to_string())?;
    let axes: Vec<String> = manifest.axes.iter().map(|a| a.key.clone()).collect();
    let by = match (&args.y, &args.series) {
        (Some(y), _) => Some((y.as_str(), ByKind::HeatMapY)),
        (None, Some(s)) => Some((s.as_str(), ByKind::Series)),
        (None, None) => None,
    };
    let series = read_sweep_series(
        &args.dir.join(RESULTS_FILE),
        &SweepQuery {
            x: &args.x,
            by,
            metric: &args.metric,
            filters: &filters,
            axes: &axes,
        },
    )
    .map_err(|e| e.to_string())?;
    if args.log_x && series.xs.iter().any(|&x| x <= 0.0) {
        return Err(format!("--log-x: `{}` has values at or below 0", args.x));
    }
    let label = |key: &str| axis_label(&manifest, key);
    let references = check_references(&manifest, args, &filters, &series, plugins)?;
    let pooled: Vec<String> = series
        .pooled
        .iter()
        .map(|p| format!("`{}` ({})", p.key, p.values.join(", ")))
        .collect();
    let kind = if args.y.is_some() {
        "mean per cell"
    } else {
        "mean ± sd"
    };
    let mut detail = format!("{} completed runs, {kind} over replicates", series.runs);
    if !pooled.is_empty() {
        detail += &format!(" and pooled over {}", pooled.join(", "));
        if args.pool.is_none() {
            eprintln!(
                "warning: each point averages runs with different {}; draw one line per value with --series, fix one with --where KEY=VALUE, or say so with --pool mean",
                pooled.join(" and ")
            );
        }
    }
    if series.left_out > 0 {
        detail += &format!(
            "; {} rows left out (not completed or filtered)",
            series.left_out
        );
    }
    if !filters.is_empty() {
        let shown: Vec<String> = filters.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        detail += &format!("; {}", shown.join(", "));
    }
    let second = args.y.as_ref().or(args.series.as_ref());
    let figure = SweepFigure {
        title: format!(
            "{} over {}",
            args.metric,
            second.map_or(label(&args.x), |s| format!(
                "{} and {}",
                label(&args.x),
                label(s)
            ))
        ),
        detail,
        x_label: label(&args.x),
        y_label: args.y.as_deref().map_or(args.metric.clone(), label),
        series_label: args.series.as_deref().map(label),
        metric: args.metric.clone(),
        series,
        references,
        log_x: args.log_x,
    };
    let out = args.out.clone().unwrap_or_else(|| args.dir.join("plots"));
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let stem = args
        .name
        .clone()
        .unwrap_or_else(|| default_stem(args, &filters));
    let written = write_figure_as(&figure, &out, &stem, args.format).map_err(|e| e.to_string())?;
    for path in written {
        println!("{}", path.display());
    }
    Ok(())
}

/// The axis's title in figures (its `label`), or the key for a column that is no axis.
fn axis_label(manifest: &CampaignManifest, key: &str) -> String {
    manifest
        .axes
        .iter()
        .find(|a| a.key == key)
        .map_or_else(|| key.to_string(), |a| a.label.clone())
}

fn default_stem(args: &SweepPlotArgs, filters: &[(String, String)]) -> String {
    let mut stem = format!("{}_over_{}", args.metric, args.x);
    if let Some(y) = &args.y {
        stem += &format!("_and_{y}");
    }
    if let Some(series) = &args.series {
        stem += &format!("_by_{series}");
    }
    for (k, v) in filters {
        stem += &format!("_{k}_{v}");
    }
    stem.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Whether a design point's cell text is the table's value `cell`, as text or number.
fn same_value(point: &str, cell: &str) -> bool {
    point == cell || matches!((point.parse::<f64>(), cell.parse::<f64>()), (Ok(a), Ok(b)) if a == b)
}

/// The `swarmsim check` report of the first design point at every plotted cell
/// `(x index, group index)` that passes the filters.
struct CellReports {
    reports: Vec<((usize, usize), serde_json::Value)>,
}

impl CellReports {
    fn compute(
        plan: &CampaignPlan,
        args: &SweepPlotArgs,
        filters: &[(String, String)],
        series: &SweepSeries,
    ) -> Result<Self, String> {
        let axes = &plan.campaign.axes;
        let index_of = |key: &str, flag: &str| {
            axes.iter().position(|a| a.key == key).ok_or(format!(
                "--check needs {flag} {key} to be an axis of the campaign"
            ))
        };
        let x_axis = index_of(&args.x, "--x")?;
        let by_axis = match args.y.as_deref().or(args.series.as_deref()) {
            Some(key) => Some(index_of(key, "the second axis")?),
            None => None,
        };
        let mut reports = Vec::new();
        for &(ix, g) in series.cells.keys() {
            let point = plan.points.iter().position(|p| {
                let text = |a: usize| value_text(&p.values[a]);
                let passes = filters.iter().all(|(k, v)| {
                    axes.iter()
                        .position(|a| a.key == *k)
                        .is_none_or(|a| same_value(&text(a), v))
                });
                let at_x = text(x_axis).parse::<f64>().ok() == Some(series.xs[ix]);
                let at_group = by_axis.is_none_or(|a| same_value(&text(a), &series.groups[g]));
                passes && at_x && at_group
            });
            let Some(point) = point else { continue };
            let run = plan.runs[point * plan.campaign.file.replicates as usize];
            let scenario = plan.scenario(&run).map_err(|e| e.to_string())?;
            let report = serde_json::to_value(CheckReport::for_scenario(&scenario, None))
                .map_err(|e| e.to_string())?;
            reports.push(((ix, g), report));
        }
        Ok(Self { reports })
    }

    /// `(x index, group, value)` of `key` at every cell that has it as a number.
    fn values(&self, key: &str) -> Vec<(usize, usize, f64)> {
        self.reports
            .iter()
            .filter_map(|((ix, g), r)| r.get(key).and_then(|v| v.as_f64()).map(|v| (*ix, *g, v)))
            .collect()
    }
}

/// Warns when the campaign's files now give other scenarios than the runs were made
/// from (a base scenario or `[set]` edited since the sweep): the `--check` references
/// come from today's files, the plotted metric from the runs.
fn warn_if_changed_since_the_sweep(manifest: &CampaignManifest, plan: &CampaignPlan) {
    let made: std::collections::HashMap<&str, &str> = manifest
        .runs
        .iter()
        .filter_map(|r| Some((r.run.as_str(), r.spec_hash.as_deref()?)))
        .collect();
    let changed = plan
        .runs
        .iter()
        .filter(|run| {
            made.get(plan.run_id(run.index).as_str())
                .is_some_and(|&hash| hash != spec_hash(&plan.scenario_text(run)))
        })
        .count();
    if changed > 0 {
        eprintln!(
            "warning: --check: {changed} of {} runs were made from another scenario than {} and {} give now (edited since the sweep); the check references are computed from the files as they are now, the metric from the runs: sweep again to bring them together",
            made.len(),
            plan.campaign.path.display(),
            plan.campaign.scenario_path.display()
        );
    }
}

/// Each `--check` quantity, placed by its unit.
fn check_references(
    manifest: &CampaignManifest,
    args: &SweepPlotArgs,
    filters: &[(String, String)],
    series: &SweepSeries,
    plugins: &[Box<dyn Plugin>],
) -> Result<Vec<SweepReference>, String> {
    if args.checks.is_empty() {
        return Ok(Vec::new());
    }
    let unit_text =
        |u: Option<crate::plot::Unit>| u.map_or("an unknown unit".into(), |u| u.to_string());
    let x_unit = axis_unit(&args.x);
    let metric_unit = metric_unit(&args.metric);
    let heat_map = args.y.is_some();
    let placements: Vec<ReferencePlacement> = args
        .checks
        .iter()
        .map(|key| -> Result<ReferencePlacement, String> {
            let unit = check_unit(key).ok_or_else(|| {
                format!(
                    "--check {key}: not a quantity of `swarmsim check --json` with a unit this figure can place (e.g. delta_e, p_max_geometric, min_obstacle_gap)"
                )
            })?;
            if Some(unit) == x_unit {
                Ok(ReferencePlacement::AlongX)
            } else if Some(unit) == metric_unit && !heat_map {
                Ok(ReferencePlacement::OnMetric)
            } else if Some(unit) == metric_unit {
                Err(format!(
                    "--check {key} is in {unit}, the unit of the metric `{}`, which a heat map shows as colour: drop --y (or use --series) to draw it as a curve over the design points",
                    args.metric
                ))
            } else {
                Err(format!(
                    "--check {key} is in {unit}, but the x axis `{}` is in {} and the metric `{}` in {}: there is no axis to draw it on",
                    args.x,
                    unit_text(x_unit),
                    args.metric,
                    unit_text(metric_unit)
                ))
            }
        })
        .collect::<Result<_, String>>()?;
    let campaign = load_campaign(Path::new(&manifest.campaign)).map_err(|e| e.to_string())?;
    let plan = plan_campaign(campaign, plugins, true).map_err(|e| e.to_string())?;
    warn_if_changed_since_the_sweep(manifest, &plan);
    let reports = CellReports::compute(&plan, args, filters, series)?;
    let series_label = args.series.as_deref().map(|key| axis_label(manifest, key));
    let mut references = Vec::new();
    for (key, placement) in args.checks.iter().zip(placements) {
        let values = reports.values(key);
        if values.is_empty() {
            return Err(format!(
                "--check {key}: `swarmsim check` gives no value for any plotted design point (null: e.g. fewer than two obstacles)"
            ));
        }
        let groups: Vec<usize> = if heat_map {
            vec![0]
        } else {
            (0..series.group_count()).collect()
        };
        for g in groups {
            let points: Vec<(f64, f64)> = values
                .iter()
                .filter(|(_, vg, _)| heat_map || *vg == g)
                .map(|&(ix, vg, v)| match (placement, heat_map) {
                    // A heat map: x(y), one point per y (from its first x).
                    (_, true) => (v, series.ys[vg]),
                    (ReferencePlacement::AlongX, false) => (v, 0.0),
                    (ReferencePlacement::OnMetric, false) => (series.xs[ix], v),
                })
                .fold(Vec::new(), |mut kept: Vec<(f64, f64)>, (a, b)| {
                    if !(heat_map && kept.iter().any(|k| k.1 == b)) {
                        kept.push((a, b));
                    }
                    kept
                });
            if points.is_empty() {
                continue;
            }
            let label = match (&series_label, series.groups.get(g)) {
                (Some(axis), Some(value)) => format!("check: {key} ({axis} = {value})"),
                _ => format!("check: {key}"),
            };
            references.push(SweepReference {
                label,
                points,
                placement,
                group: args.series.is_some().then_some(g),
            });
        }
    }
    Ok(references)
}
