//! Expands the axes into design points: a grid over listed axes and zip groups, with
//! sampled axes drawn together as one random or Latin hypercube block.

use rand::Rng;
use rand::seq::SliceRandom;

use super::axis::{Axis, AxisValues, sample_at};
use super::campaign_file::DesignKind;

/// The design points, each holding one value per axis in axis order. The first factor
/// (axis, zip group or sampled block, by its first axis in file order) varies slowest.
pub fn expand_design(axes: &[Axis], design: DesignKind, seed: u64) -> Vec<Vec<toml::Value>> {
    let factors = factors(axes);
    let columns = sampled_columns(axes, design, seed);
    let mut points = vec![Vec::<(usize, toml::Value)>::new()];
    for factor in &factors {
        let len = axes[factor[0]].len();
        let mut next = Vec::with_capacity(points.len() * len);
        for point in &points {
            for i in 0..len {
                let mut p = point.clone();
                for &a in factor {
                    let value = match &axes[a].values {
                        AxisValues::Listed(v) => v[i].clone(),
                        AxisValues::Sampled { .. } => toml::Value::Float(columns[a][i]),
                    };
                    p.push((a, value));
                }
                next.push(p);
            }
        }
        points = next;
    }
    points
        .into_iter()
        .map(|mut p| {
            p.sort_by_key(|(a, _)| *a);
            p.into_iter().map(|(_, v)| v).collect()
        })
        .collect()
}

/// The number of design points [`expand_design`] gives, counted without expanding them;
/// `None` when it overflows `u64`.
pub fn design_points(axes: &[Axis]) -> Option<u64> {
    factors(axes).iter().try_fold(1u64, |points, factor| {
        points.checked_mul(axes[factor[0]].len() as u64)
    })
}

/// Groups of axes that advance together: a zip group, the sampled block, or one axis.
fn factors(axes: &[Axis]) -> Vec<Vec<usize>> {
    let mut factors: Vec<(Option<String>, Vec<usize>)> = Vec::new();
    for (i, axis) in axes.iter().enumerate() {
        let group = match (&axis.values, &axis.zip) {
            (AxisValues::Sampled { .. }, _) => Some("\0sampled".to_string()),
            (_, Some(zip)) => Some(zip.clone()),
            _ => None,
        };
        match factors.iter_mut().find(|(g, _)| g.is_some() && *g == group) {
            Some((_, members)) => members.push(i),
            None => factors.push((group, vec![i])),
        }
    }
    factors.into_iter().map(|(_, m)| m).collect()
}

/// The drawn values of every sampled axis (empty for listed axes).
fn sampled_columns(axes: &[Axis], design: DesignKind, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = swarmsim_api::seeded_rng(seed, "campaign_design");
    axes.iter()
        .map(|axis| {
            let AxisValues::Sampled {
                min,
                max,
                samples,
                spacing,
            } = axis.values
            else {
                return Vec::new();
            };
            let fractions: Vec<f64> = match design {
                DesignKind::Lhs => {
                    // One draw in each of `samples` equal strata, strata shuffled per axis.
                    let mut strata: Vec<usize> = (0..samples).collect();
                    strata.shuffle(&mut rng);
                    strata
                        .into_iter()
                        .map(|s| (s as f64 + rng.random::<f64>()) / samples as f64)
                        .collect()
                }
                DesignKind::Random => (0..samples).map(|_| rng.random::<f64>()).collect(),
                DesignKind::Grid => {
                    unreachable!("the campaign loader refuses sampled axes in a grid design")
                }
            };
            fractions
                .into_iter()
                .map(|u| sample_at(min, max, u, spacing))
                .collect()
        })
        .collect()
}
