//! A checked axis: its key and its values, or how to sample them.

use super::campaign_file::Spacing;

/// What an axis takes.
#[derive(Debug, Clone, PartialEq)]
pub enum AxisValues {
    /// A fixed list (from `values`, or a `start`/`stop`/`num` range).
    Listed(Vec<toml::Value>),
    /// Drawn by the campaign's `design` from `[min, max]`.
    Sampled {
        /// Lower end.
        min: f64,
        /// Upper end.
        max: f64,
        /// Number of samples.
        samples: usize,
        /// Uniform or log-uniform.
        spacing: Spacing,
    },
}

/// One axis of a campaign.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The scenario key, dotted path.
    pub key: String,
    /// Title in figures.
    pub label: String,
    /// The zip group, if any.
    pub zip: Option<String>,
    /// Its values.
    pub values: AxisValues,
}

impl Axis {
    /// Number of values (or samples).
    pub fn len(&self) -> usize {
        match &self.values {
            AxisValues::Listed(v) => v.len(),
            AxisValues::Sampled { samples, .. } => *samples,
        }
    }

    /// Whether the axis has no values (never true for a checked campaign).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// `num` values from `start` to `stop` inclusive, evenly spaced or evenly spaced in log.
pub fn range_values(start: f64, stop: f64, num: usize, spacing: Spacing) -> Vec<f64> {
    let at = |i: usize| {
        if num == 1 || i == 0 {
            return start;
        }
        if i == num - 1 {
            return stop;
        }
        let f = i as f64 / (num - 1) as f64;
        match spacing {
            Spacing::Linear => start + (stop - start) * f,
            Spacing::Log => (start.ln() + (stop.ln() - start.ln()) * f).exp(),
        }
    };
    (0..num).map(at).collect()
}

/// A value in `[min, max]` at fraction `u` in `[0, 1)`, linearly or in log.
pub fn sample_at(min: f64, max: f64, u: f64, spacing: Spacing) -> f64 {
    match spacing {
        Spacing::Linear => min + (max - min) * u,
        Spacing::Log => (min.ln() + (max.ln() - min.ln()) * u).exp(),
    }
}

/// A value as a table cell and in messages: numbers and strings bare, lists inline.
pub fn value_text(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) => f.to_string(),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_hit_both_ends() {
        assert_eq!(
            range_values(0.0, 1.0, 5, Spacing::Linear),
            [0.0, 0.25, 0.5, 0.75, 1.0]
        );
        let log = range_values(0.01, 1.0, 3, Spacing::Log);
        assert_eq!(log[0], 0.01);
        assert!((log[1] - 0.1).abs() < 1e-15);
        assert_eq!(log[2], 1.0);
        assert_eq!(range_values(2.0, 3.0, 1, Spacing::Linear), [2.0]);
    }
}
