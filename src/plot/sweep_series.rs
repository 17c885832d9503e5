//! A metric of a merged campaign table (`results.csv`) aggregated over replicates: by
//! one axis (mean and spread), by one axis and the values of a second (one line per
//! value, or a heat map's cells), with the axes that were pooled named.

use std::collections::{BTreeMap, BTreeSet};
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

/// A campaign axis that varies among the rows used but is neither plotted nor fixed by
/// a filter: its values were averaged together.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PooledAxis {
    /// The column (axis key).
    pub key: String,
    /// Its distinct values among the rows used, as table cells.
    pub values: Vec<String>,
}

/// What to read from the table.
#[derive(Debug, Clone, Copy)]
pub struct SweepQuery<'a> {
    /// The column along x.
    pub x: &'a str,
    /// The column whose values split the data: a heat map's y (numeric) or the lines of
    /// `--series` (any cell text).
    pub by: Option<(&'a str, ByKind)>,
    /// The column plotted.
    pub metric: &'a str,
    /// `(column, value)` pairs every row kept must match.
    pub filters: &'a [(String, String)],
    /// The campaign's axis columns, to tell which ones were pooled.
    pub axes: &'a [String],
}

/// How the `by` column is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ByKind {
    /// A heat map's y: values must be numbers.
    HeatMapY,
    /// One line per value: any cell text.
    Series,
}

/// The aggregated metric.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSeries {
    /// Distinct x values, ascending.
    pub xs: Vec<f64>,
    /// Distinct values of the `by` column as cells (numerically ascending when all are
    /// numbers); empty without one.
    pub groups: Vec<String>,
    /// The groups as numbers (a heat map's y; empty otherwise).
    pub ys: Vec<f64>,
    /// `cells[(ix, igroup)]` (igroup = 0 without a `by` column).
    pub cells: BTreeMap<(usize, usize), Spread>,
    /// Completed runs used.
    pub runs: usize,
    /// Rows left out: not completed, or outside the `where` filters.
    pub left_out: usize,
    /// Axes averaged together at each point, besides replicates.
    pub pooled: Vec<PooledAxis>,
}

impl SweepSeries {
    /// Number of groups: lines of a line plot (1 without a `by` column).
    pub fn group_count(&self) -> usize {
        self.groups.len().max(1)
    }
}

/// Reads `results.csv` and aggregates the query's metric.
pub fn read_sweep_series(path: &Path, query: &SweepQuery<'_>) -> Result<SweepSeries, PlotError> {
    let read = |message: String| PlotError::Read {
        path: path.to_path_buf(),
        message,
    };
    let nothing = |message: String| PlotError::NoRows {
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
            nothing(format!(
                "{role} `{name}` is not a column; columns: {}",
                header.join(", ")
            ))
        })
    };
    let ix = column(query.x, "--x")?;
    let by = query
        .by
        .map(|(name, kind)| {
            let role = if kind == ByKind::Series {
                "--series"
            } else {
                "--y"
            };
            column(name, role).map(|i| (i, kind))
        })
        .transpose()?;
    let im = column(query.metric, "--metric")?;
    let istatus = column("status", "the table")?;
    let filters: Vec<(usize, &str)> = query
        .filters
        .iter()
        .map(|(k, v)| column(k, "--where").map(|i| (i, v.as_str())))
        .collect::<Result<_, _>>()?;
    // Which columns may have been pooled: axes not plotted and not filtered.
    let plotted: BTreeSet<usize> = [Some(ix), by.map(|b| b.0)]
        .into_iter()
        .flatten()
        .chain(filters.iter().map(|f| f.0))
        .collect();
    let candidates: Vec<usize> = query
        .axes
        .iter()
        .filter_map(|a| header.iter().position(|h| h == a))
        .filter(|i| !plotted.contains(i))
        .collect();
    // Each candidate's values at each plotted point: an axis zipped with a plotted one
    // takes one value per point, so it is pooled only where a point holds several.
    type PointValues = BTreeMap<(u64, String), BTreeSet<String>>;
    let mut pooled_values: Vec<PointValues> = vec![BTreeMap::new(); candidates.len()];
    let mut groups: BTreeMap<(u64, String), Vec<f64>> = BTreeMap::new();
    let mut tally = Tally::default();
    let mut filter_values: Vec<BTreeSet<String>> = vec![BTreeSet::new(); filters.len()];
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
        tally.rows += 1;
        for (seen, &(i, _)) in filter_values.iter_mut().zip(&filters) {
            seen.insert(record[i].to_string());
        }
        let kept = filters.iter().all(|&(i, v)| same_cell(&record[i], v));
        let completed = &record[istatus] == crate::campaign::COMPLETED;
        tally.matched += usize::from(kept);
        tally.completed += usize::from(kept && completed);
        if !completed || !kept || record[im].is_empty() {
            tally.left_out += 1;
            continue;
        }
        let xv = number(ix, "--x")?;
        let group = match by {
            Some((i, ByKind::HeatMapY)) => {
                number(i, "--y")?;
                record[i].to_string()
            }
            Some((i, ByKind::Series)) => record[i].to_string(),
            None => String::new(),
        };
        for (seen, &i) in pooled_values.iter_mut().zip(&candidates) {
            seen.entry((xv.to_bits(), group.clone()))
                .or_default()
                .insert(record[i].to_string());
        }
        groups
            .entry((xv.to_bits(), group))
            .or_default()
            .push(number(im, "--metric")?);
        tally.runs += 1;
    }
    if tally.runs == 0 {
        return Err(nothing(tally.why_empty(
            query,
            &filters,
            &header,
            &filter_values,
        )));
    }
    let mut xs: Vec<f64> = groups.keys().map(|k| f64::from_bits(k.0)).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut group_names: Vec<String> = groups.keys().map(|k| k.1.clone()).collect();
    sort_cells(&mut group_names);
    group_names.dedup();
    let ys = if matches!(by, Some((_, ByKind::HeatMapY))) {
        group_names
            .iter()
            .map(|g| g.parse::<f64>().expect("checked as a number"))
            .collect()
    } else {
        Vec::new()
    };
    let cells = groups
        .iter()
        .map(|((xb, g), values)| {
            let ix = xs.iter().position(|x| x.to_bits() == *xb).expect("listed");
            let ig = group_names.iter().position(|n| n == g).expect("listed");
            ((ix, ig), Spread::of(values))
        })
        .collect();
    let pooled = candidates
        .iter()
        .zip(pooled_values)
        .filter(|(_, points)| points.values().any(|values| values.len() > 1))
        .map(|(&i, points)| {
            let mut values: Vec<String> = points
                .into_values()
                .flatten()
                .collect::<BTreeSet<_>>()
                .into_iter()
                .collect();
            sort_cells(&mut values);
            PooledAxis {
                key: header[i].clone(),
                values,
            }
        })
        .collect();
    let groups = if by.is_some() {
        group_names
    } else {
        Vec::new()
    };
    Ok(SweepSeries {
        xs,
        groups,
        ys,
        cells,
        runs: tally.runs,
        left_out: tally.left_out,
        pooled,
    })
}

/// Row counts on the way to the rows used, to say which step matched nothing.
#[derive(Default)]
struct Tally {
    rows: usize,
    matched: usize,
    completed: usize,
    runs: usize,
    left_out: usize,
}

impl Tally {
    fn why_empty(
        &self,
        query: &SweepQuery<'_>,
        filters: &[(usize, &str)],
        header: &[String],
        filter_values: &[BTreeSet<String>],
    ) -> String {
        if self.rows == 0 {
            return "the table has no rows (did every run fail to start?)".into();
        }
        if self.matched == 0 {
            let shown: Vec<String> = filters
                .iter()
                .zip(filter_values)
                .map(|(&(i, v), seen)| {
                    let mut seen: Vec<String> = seen.iter().cloned().collect();
                    sort_cells(&mut seen);
                    format!("`{}` = {v} (the table has {})", header[i], seen.join(", "))
                })
                .collect();
            return format!(
                "--where matches none of the {} rows: {}",
                self.rows,
                shown.join("; ")
            );
        }
        let matching = if filters.is_empty() {
            ""
        } else {
            " matching --where"
        };
        if self.completed == 0 {
            return match self.matched {
                1 => format!("the one row{matching} is not a completed run"),
                n => format!("none of the {n} rows{matching} is a completed run"),
            };
        }
        match self.completed {
            1 => format!(
                "the one completed run{matching} has no value of `{}`",
                query.metric
            ),
            n => format!(
                "none of the {n} completed runs{matching} has a value of `{}`",
                query.metric
            ),
        }
    }
}

/// Sorts cells numerically when all are numbers, else as text.
fn sort_cells(cells: &mut [String]) {
    let numbers: Option<Vec<f64>> = cells.iter().map(|c| c.parse::<f64>().ok()).collect();
    if numbers.is_some() {
        cells.sort_by(|a, b| {
            let (a, b) = (a.parse::<f64>(), b.parse::<f64>());
            a.expect("a number").total_cmp(&b.expect("a number"))
        });
    } else {
        cells.sort();
    }
}

/// Whether a cell equals a `--where` value, as text or as the same number.
fn same_cell(cell: &str, value: &str) -> bool {
    cell == value || matches!((cell.parse::<f64>(), value.parse::<f64>()), (Ok(a), Ok(b)) if a == b)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = "run,status,seed,controller.p,robots.count,min_gap,error\n\
        r0,completed,1,0.1,10,0.5,\n\
        r1,completed,2,0.1,20,0.3,\n\
        r2,completed,3,0.2,10,0.7,\n\
        r3,completed,4,0.2,20,0.4,\n\
        r4,failed,5,0.2,20,,boom\n";

    fn read(query: SweepQuery<'_>) -> Result<SweepSeries, PlotError> {
        let dir = tempfile::tempdir().expect("dir");
        let path = dir.path().join("results.csv");
        std::fs::write(&path, TABLE).expect("write");
        read_sweep_series(&path, &query)
    }

    fn query<'a>(filters: &'a [(String, String)], axes: &'a [String]) -> SweepQuery<'a> {
        SweepQuery {
            x: "controller.p",
            by: None,
            metric: "min_gap",
            filters,
            axes,
        }
    }

    #[test]
    fn an_axis_not_plotted_is_reported_as_pooled() {
        let axes = ["controller.p".to_string(), "robots.count".to_string()];
        let series = read(query(&[], &axes)).expect("read");
        assert_eq!(
            series.pooled,
            [PooledAxis {
                key: "robots.count".into(),
                values: vec!["10".into(), "20".into()]
            }]
        );
        assert_eq!(series.cells[&(0, 0)].n, 2);
        let by_series = read(SweepQuery {
            by: Some(("robots.count", ByKind::Series)),
            ..query(&[], &axes)
        })
        .expect("read");
        assert!(by_series.pooled.is_empty());
        assert_eq!(by_series.groups, ["10", "20"]);
        assert_eq!(by_series.cells[&(1, 1)].mean, 0.4);
        let filters = [("robots.count".to_string(), "10".to_string())];
        let filtered = read(query(&filters, &axes)).expect("read");
        assert!(filtered.pooled.is_empty());
    }

    #[test]
    fn an_axis_zipped_with_the_plotted_one_is_not_pooled() {
        // `robots.total` advances with `robots.count` (a zip group): one value per x.
        let table = "run,status,seed,robots.count,robots.total,min_gap,error\n\
            r0,completed,1,10,20,0.5,\n\
            r1,completed,2,10,20,0.6,\n\
            r2,completed,3,20,40,0.3,\n\
            r3,completed,4,20,40,0.4,\n";
        let dir = tempfile::tempdir().expect("dir");
        let path = dir.path().join("results.csv");
        std::fs::write(&path, table).expect("write");
        let axes = ["robots.count".to_string(), "robots.total".to_string()];
        let q = SweepQuery {
            x: "robots.count",
            ..query(&[], &axes)
        };
        let series = read_sweep_series(&path, &q).expect("read");
        assert!(series.pooled.is_empty(), "{:?}", series.pooled);
        assert_eq!(series.cells[&(1, 0)].n, 2);
    }

    #[test]
    fn says_which_step_matched_nothing() {
        let axes = ["controller.p".to_string()];
        let filters = [("robots.count".to_string(), "30".to_string())];
        let e = read(query(&filters, &axes))
            .expect_err("no row")
            .to_string();
        assert!(
            e.contains(
                "--where matches none of the 5 rows: `robots.count` = 30 (the table has 10, 20)"
            ),
            "{e}"
        );
        assert!(!e.contains("cannot read"), "{e}");
        let failed = [("status".to_string(), "failed".to_string())];
        let e = read(query(&failed, &axes))
            .expect_err("no completed run")
            .to_string();
        assert!(
            e.contains("the one row matching --where is not a completed run"),
            "{e}"
        );
        let e = read(SweepQuery {
            metric: "error",
            ..query(&[], &axes)
        })
        .expect_err("no value")
        .to_string();
        assert!(
            e.contains("none of the 4 completed runs has a value of `error`"),
            "{e}"
        );
    }
}
