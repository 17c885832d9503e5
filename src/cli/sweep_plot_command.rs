//! `swarmsim sweep plot`: a metric of a merged campaign over one axis (line with error
//! bars over replicates) or two (heat map), with `swarmsim check` bounds overlaid.

use std::path::{Path, PathBuf};
use swarmsim_api::Plugin;

use crate::campaign::{CampaignManifest, RESULTS_FILE, load_campaign, plan_campaign, value_text};
use crate::plot::{
    FigureFormat, SweepFigure, SweepReference, SweepSeries, read_sweep_series, write_figure_as,
};
use crate::theory::CheckReport;

/// Arguments of `swarmsim sweep plot`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepPlotArgs {
    /// The campaign directory (with results.csv, from `sweep` or `sweep merge`).
    pub dir: PathBuf,
    /// The axis (column) along x.
    #[arg(long)]
    pub x: String,
    /// A second axis along y: draws a heat map.
    #[arg(long)]
    pub y: Option<String>,
    /// The column plotted (e.g. trapped.count, collisions.robot_obstacle).
    #[arg(long)]
    pub metric: String,
    /// Keep only rows whose column KEY equals VALUE; repeatable.
    #[arg(long = "where", value_name = "KEY=VALUE")]
    pub filters: Vec<String>,
    /// Overlay a `swarmsim check --json` quantity along x (e.g. p_max_geometric),
    /// evaluated on each design point's scenario; repeatable.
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
    let series = read_sweep_series(
        &args.dir.join(RESULTS_FILE),
        &args.x,
        args.y.as_deref(),
        &args.metric,
        &filters,
    )
    .map_err(|e| e.to_string())?;
    if args.log_x && series.xs.iter().any(|&x| x <= 0.0) {
        return Err(format!("--log-x: `{}` has values at or below 0", args.x));
    }
    let label = |key: &str| {
        manifest
            .axes
            .iter()
            .find(|a| a.key == key)
            .map_or_else(|| key.to_string(), |a| a.label.clone())
    };
    let references = check_references(&manifest, args, &filters, &series, plugins)?;
    let kind = if args.y.is_some() {
        "mean per cell"
    } else {
        "mean ± sd"
    };
    let mut detail = format!("{} completed runs, {kind} over replicates", series.runs);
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
    let figure = SweepFigure {
        title: format!(
            "{} over {}",
            args.metric,
            args.y.as_ref().map_or(label(&args.x), |y| format!(
                "{} and {}",
                label(&args.x),
                label(y)
            ))
        ),
        detail,
        x_label: label(&args.x),
        y_label: args.y.as_deref().map_or(args.metric.clone(), label),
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

fn default_stem(args: &SweepPlotArgs, filters: &[(String, String)]) -> String {
    let mut stem = format!("{}_over_{}", args.metric, args.x);
    if let Some(y) = &args.y {
        stem += &format!("_and_{y}");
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

/// Each `--check` quantity at every y of the figure (once for a line), from the first
/// design point with that y that passes the filters.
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
    let campaign = load_campaign(Path::new(&manifest.campaign)).map_err(|e| e.to_string())?;
    let plan = plan_campaign(campaign, plugins).map_err(|e| e.to_string())?;
    let axes = &plan.campaign.axes;
    let index_of = |key: &str| axes.iter().position(|a| a.key == key);
    let y_axis = args
        .y
        .as_deref()
        .map(|y| index_of(y).ok_or(format!("--y {y} is not an axis")));
    let y_axis = y_axis.transpose()?;
    let ys: Vec<Option<f64>> = if y_axis.is_some() {
        series.ys.iter().map(|&y| Some(y)).collect()
    } else {
        vec![None]
    };
    let mut reports = Vec::new();
    for y in ys {
        let point = plan.points.iter().position(|p| {
            let passes = filters
                .iter()
                .all(|(k, v)| index_of(k).is_none_or(|a| value_text(&p.values[a]) == *v));
            let at_y = match (y_axis, y) {
                (Some(a), Some(y)) => value_text(&p.values[a]).parse::<f64>().ok() == Some(y),
                _ => true,
            };
            passes && at_y
        });
        let Some(point) = point else { continue };
        let run = plan.runs[point * plan.campaign.file.replicates as usize];
        let scenario = plan.scenario(&run).map_err(|e| e.to_string())?;
        let report = serde_json::to_value(CheckReport::for_scenario(&scenario, None))
            .map_err(|e| e.to_string())?;
        reports.push((y.unwrap_or(0.0), report));
    }
    args.checks
        .iter()
        .map(|key| {
            let points: Vec<(f64, f64)> = reports
                .iter()
                .filter_map(|(y, r)| r.get(key).and_then(|v| v.as_f64()).map(|x| (x, *y)))
                .collect();
            if points.is_empty() && reports.iter().all(|(_, r)| r.get(key).is_none()) {
                return Err(format!(
                    "--check {key}: not a key of `swarmsim check --json`"
                ));
            }
            Ok(SweepReference {
                label: format!("check: {key}"),
                points,
            })
        })
        .collect()
}
