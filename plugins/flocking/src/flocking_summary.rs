//! The finish-schedule system that puts a `flocking` object into `summary.json`.

use bevy_ecs::prelude::{Res, ResMut, Resource};
use serde_json::{Value, json};
use swarmsim_api::{RunFailure, SummaryExtras, flatten_summary};

use crate::config::FlockingConfig;
use crate::metrics::FlockMetrics;
use crate::metrics_history::FlockMetricsHistory;
use crate::metrics_writer::MetricsWriter;

/// The configuration the run used, echoed into the summary.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct SummaryConfig(pub FlockingConfig);

/// The section name in `summary.json`.
pub const SUMMARY_SECTION: &str = "flocking";

/// The `flocking` section: the final value of every metric at the top level, extremes
/// over the run under `over_run`, and the configuration under `config`.
pub fn flocking_section(config: &FlockingConfig, history: &FlockMetricsHistory) -> Value {
    let mut section = match history.last() {
        Some(last) => serde_json::to_value(last).expect("metrics serialize"),
        None => json!({}),
    };
    let c = config;
    let mean_degree_over_run = if history.rows.is_empty() {
        None
    } else {
        Some(
            history.rows.iter().map(|(_, m)| m.mean_degree).sum::<f64>()
                / history.rows.len() as f64,
        )
    };
    let object = section.as_object_mut().expect("metrics are an object");
    object.insert("time".into(), json!(history.rows.last().map(|r| r.0)));
    object.insert(
        "over_run".into(),
        json!({
            "min_inter_robot_gap": history.min_inter_robot_gap,
            "max_components": history.max_components(),
            "min_order_after_start": history.rows.iter().skip(1).map(|(_, m)| m.order).reduce(f64::min),
            "mean_degree": mean_degree_over_run,
            "recorded_rows": history.rows.len(),
        }),
    );
    object.insert(
        "config".into(),
        json!({
            "spacing": c.spacing,
            "range": c.range,
            "epsilon": c.epsilon,
            "a": c.a,
            "b": c.b,
            "h": c.h,
            "c1": c.c1,
            "c2": c.c2,
            "control": c.control,
            "noise": {
                "range_sd": c.noise.range_sd,
                "bearing_sd_deg": c.noise.bearing_sd.to_degrees(),
                "velocity_sd": c.noise.velocity_sd,
            },
        }),
    );
    section
}

/// Flushes `metrics.csv` and writes the `flocking` summary section
/// ([`flocking_section`]).
pub fn write_flocking_summary(
    config: Res<SummaryConfig>,
    history: Res<FlockMetricsHistory>,
    writer: Option<ResMut<MetricsWriter>>,
    mut failure: ResMut<RunFailure>,
    mut extras: ResMut<SummaryExtras>,
) {
    let section = flocking_section(&config.0, &history);
    if let Some(mut writer) = writer {
        writer.flush(&mut failure);
    }
    extras.0.insert(SUMMARY_SECTION.to_string(), section);
}

/// Every dotted key with a number, boolean or optional number that the `flocking` section has, read off a section built from
/// `example_config` (a `[plugins.flocking]` table) and one recorded state.
pub fn flocking_summary_keys(example_config: &str) -> Vec<String> {
    let document: toml::Table = example_config
        .parse()
        .expect("the example configuration is TOML");
    let table = document["plugins"][SUMMARY_SECTION].clone();
    let config = FlockingConfig::from_toml(table).expect("the example configuration is valid");
    let history = FlockMetricsHistory {
        rows: vec![(0.0, FlockMetrics::default())],
        min_inter_robot_gap: None,
    };
    let summary = json!({ SUMMARY_SECTION: flocking_section(&config, &history) });
    flatten_summary(&summary)
        .into_iter()
        .filter(|(_, leaf)| leaf.is_number() || leaf.is_boolean() || leaf.is_null())
        .map(|(key, _)| key)
        .collect()
}
