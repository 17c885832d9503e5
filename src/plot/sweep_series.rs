//! A metric of a merged campaign table (`results.csv`) aggregated over replicates: by
//! one axis (mean and spread) or by two (mean per cell).

use std::collections::BTreeMap;
use std::path::Path;

use super::plot_error::PlotError;

/// Mean, sample standard deviation and count of the values at one axis position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one value).
    pub sd: f64,
    /// Number of runs.
    pub n: usize,
}

impl Spread {
    fn of(values: &[f64]) -> Self {
        let n = values.len();
        let mean = values.iter().sum::<f64>() / n as f64;
        let sd = if n > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        Self { mean, sd, n }
    }
}

/// The aggregated metric.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSeries {
    /// Distinct x values, ascending.
    pub xs: Vec<f64>,
    /// Distinct y values, ascending (empty for a line).
    pub ys: Vec<f64>,
    /// `cells[(ix, iy)]` (iy = 0 for a line).
    pub cells: BTreeMap<(usize, usize), Spread>,
    /// Completed runs used.
    pub runs: usize,
    /// Rows left out: not completed, or outside the `where` filters.
    pub left_out: usize,
}

/// Reads `results.csv` and aggregates `metric` over `x` (and `y`), keeping the rows
/// whose columns equal every `(key, value)` of `filters`.
pub fn read_sweep_series(
    path: &Path,
    x: &str,
    y: Option<&str>,
    metric: &str,
    filters: &[(String, String)],
) -> Result<SweepSeries, PlotError> {
    let read = |message: String| PlotError::Read {
        path: path.to_path_buf(),
        message,
    };
    let mut reader = csv::Reader::from_path(path).map_err(|e| read(e.to_string()))?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| read(e.to_string()))?
        .iter()
        .map(String::from)
        .collect();
    let column = |name: &str, role: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            read(format!(
                "{role} `{name}` is not a column; columns: {}",
                header.join(", ")
            ))
        })
    };
    let ix = column(x, "--x")?;
    let iy = y.map(|y| column(y, "--y")).transpose()?;
    let im = column(metric, "--metric")?;
    let istatus = column("status", "the table")?;
    let filters: Vec<(usize, &str)> = filters
        .iter()
        .map(|(k, v)| column(k, "--where").map(|i| (i, v.as_str())))
        .collect::<Result<_, _>>()?;
    let mut groups: BTreeMap<(u64, u64), Vec<f64>> = BTreeMap::new();
    let (mut runs, mut left_out) = (0, 0);
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(|e| read(e.to_string()))?;
        let number = |i: usize, what: &str| {
            record[i]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| PlotError::Format {
                    path: path.to_path_buf(),
                    line: line as u64 + 2,
                    message: format!(
                        "{what} `{}` = {:?} is not a finite number",
                        header[i], &record[i]
                    ),
                })
        };
        let kept = filters.iter().all(|&(i, v)| same_cell(&record[i], v));
        if &record[istatus] != crate::campaign::COMPLETED || !kept || record[im].is_empty() {
            left_out += 1;
            continue;
        }
        let xv = number(ix, "--x")?;
        let yv = iy.map(|i| number(i, "--y")).transpose()?.unwrap_or(0.0);
        groups
            .entry((xv.to_bits(), yv.to_bits()))
            .or_default()
            .push(number(im, "--metric")?);
        runs += 1;
    }
    if runs == 0 {
        return Err(read(format!(
            "no completed run has a value of `{metric}` (after --where)"
        )));
    }
    let sorted = |pick: fn(&(u64, u64)) -> u64| {
        let mut v: Vec<f64> = groups.keys().map(|k| f64::from_bits(pick(k))).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let xs = sorted(|k| k.0);
    let ys = if iy.is_some() {
        sorted(|k| k.1)
    } else {
        Vec::new()
    };
    let position = |v: &[f64], bits: u64| v.iter().position(|&a| a.to_bits() == bits).unwrap_or(0);
    let cells = groups
        .iter()
        .map(|(&(xb, yb), values)| ((position(&xs, xb), position(&ys, yb)), Spread::of(values)))
        .collect();
    Ok(SweepSeries {
        xs,
        ys,
        cells,
        runs,
        left_out,
    })
}

/// Whether a cell equals a `--where` value, as text or as the same number.
fn same_cell(cell: &str, value: &str) -> bool {
    cell == value || matches!((cell.parse::<f64>(), value.parse::<f64>()), (Ok(a), Ok(b)) if a == b)
}
