//! A spawn group's goal rule (`[spawn.goal]`) applied to the positions the group placed:
//! which keys each rule takes, then one goal per robot, in placement order.

use glam::DVec2;

use super::goal_rules::{GoalError, error};
use super::goal_schema::{GoalRuleEntry, GoalRuleKind, MirrorAxis};
use super::numeric_limits::{MAX_COORDINATE, MAX_LENGTH};
use super::schema::{SpawnEntry, SpawnKind};

/// The goals of spawn group `g` whose robots were placed at `starts`.
pub(super) fn group_goals(
    g: usize,
    group: &SpawnEntry,
    rule: &GoalRuleEntry,
    starts: &[DVec2],
) -> Result<Vec<DVec2>, GoalError> {
    let keys = RuleKeys {
        g,
        name: format!("{:?}", rule.rule).to_lowercase(),
    };
    refuse_unused_keys(&keys, group, rule)?;
    Ok(match rule.rule {
        GoalRuleKind::Point => {
            let p = keys.finite_pair("point", rule.point)?;
            vec![p; starts.len()]
        }
        GoalRuleKind::Antipodal => {
            let c = match rule.through {
                Some(_) => keys.finite_pair("through", rule.through)?,
                None => group_centre(group),
            };
            starts.iter().map(|&s| 2.0 * c - s).collect()
        }
        GoalRuleKind::Mirror => {
            let axis = rule.axis.ok_or_else(|| keys.missing("axis"))?;
            let at = rule.at.ok_or_else(|| keys.missing("at"))?;
            if !(at.is_finite() && at.abs() <= MAX_COORDINATE) {
                return Err(error(keys.key("at"), at, "must be a finite number"));
            }
            starts
                .iter()
                .map(|&s| match axis {
                    MirrorAxis::X => DVec2::new(2.0 * at - s.x, s.y),
                    MirrorAxis::Y => DVec2::new(s.x, 2.0 * at - s.y),
                })
                .collect()
        }
        GoalRuleKind::Offset => {
            let d = keys.finite_pair("offset", rule.offset)?;
            starts.iter().map(|&s| s + d).collect()
        }
        GoalRuleKind::Region => match group.kind {
            SpawnKind::Disk | SpawnKind::Ring => disk_region_goals(&keys, group, rule, starts)?,
            SpawnKind::Grid | SpawnKind::Random => box_region_goals(&keys, group, rule, starts)?,
        },
        GoalRuleKind::List => listed_goals(&keys, rule, starts)?,
    })
}

/// The keys of one group's goal rule, for its error messages.
struct RuleKeys {
    /// The spawn group's index.
    g: usize,
    /// The rule's name as the scenario spells it.
    name: String,
}

impl RuleKeys {
    /// The dotted key of `field`.
    fn key(&self, field: &str) -> String {
        format!("spawn[{}].goal.{field}", self.g)
    }

    /// The error of a rule that lacks `field`.
    fn missing(&self, field: &str) -> GoalError {
        error(
            format!("spawn[{}].goal", self.g),
            "…",
            format!("the `{}` goal rule needs `{field}`", self.name),
        )
    }

    /// The point `field` holds, which must be given, finite and within the coordinate
    /// bound.
    fn finite_pair(&self, field: &str, v: Option<[f64; 2]>) -> Result<DVec2, GoalError> {
        let v = v.ok_or_else(|| self.missing(field))?;
        let p = DVec2::from(v);
        if p.is_finite() && p.abs().max_element() <= MAX_COORDINATE {
            Ok(p)
        } else {
            Err(error(
                self.key(field),
                format!("{v:?}"),
                "must hold two finite numbers",
            ))
        }
    }
}

/// Refuses a key the rule does not use (a `region` takes `center` and `radius` for a disk
/// or ring group, `min` and `max` for a grid or random one).
fn refuse_unused_keys(
    keys: &RuleKeys,
    group: &SpawnEntry,
    rule: &GoalRuleEntry,
) -> Result<(), GoalError> {
    let takes: &[&str] = match rule.rule {
        GoalRuleKind::Point => &["point"],
        GoalRuleKind::Antipodal => &["through"],
        GoalRuleKind::Mirror => &["axis", "at"],
        GoalRuleKind::Offset => &["offset"],
        GoalRuleKind::Region => match group.kind {
            SpawnKind::Disk | SpawnKind::Ring => &["center", "radius"],
            SpawnKind::Grid | SpawnKind::Random => &["min", "max"],
        },
        GoalRuleKind::List => &["points"],
    };
    let present = [
        ("point", rule.point.is_some()),
        ("through", rule.through.is_some()),
        ("axis", rule.axis.is_some()),
        ("at", rule.at.is_some()),
        ("offset", rule.offset.is_some()),
        ("min", rule.min.is_some()),
        ("max", rule.max.is_some()),
        ("center", rule.center.is_some()),
        ("radius", rule.radius.is_some()),
        ("points", rule.points.is_some()),
    ];
    match present.iter().find(|(f, set)| *set && !takes.contains(f)) {
        Some((field, _)) => Err(error(
            keys.key(field),
            "…",
            format!(
                "the `{}` goal rule of a `{}` group does not use `{field}`; it takes {}",
                keys.name,
                format!("{:?}", group.kind).to_lowercase(),
                takes
                    .iter()
                    .map(|t| format!("`{t}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
        None => Ok(()),
    }
}

/// A disk or ring group's `region` goals: each start scaled about the group's centre onto
/// the goal disk.
fn disk_region_goals(
    keys: &RuleKeys,
    group: &SpawnEntry,
    rule: &GoalRuleEntry,
    starts: &[DVec2],
) -> Result<Vec<DVec2>, GoalError> {
    let c = keys.finite_pair("center", rule.center)?;
    let r = rule.radius.ok_or_else(|| keys.missing("radius"))?;
    if !(r.is_finite() && (0.0..=MAX_LENGTH).contains(&r)) {
        return Err(error(
            keys.key("radius"),
            r,
            "must be a finite number, zero or greater",
        ));
    }
    let c0 = DVec2::from(group.center.unwrap_or_default());
    let r0 = group.radius.unwrap_or(0.0);
    let scale = if r0 > 0.0 { r / r0 } else { 0.0 };
    Ok(starts.iter().map(|&s| c + (s - c0) * scale).collect())
}

/// A grid or random group's `region` goals: each start mapped from the group's rectangle
/// onto the goal rectangle.
fn box_region_goals(
    keys: &RuleKeys,
    group: &SpawnEntry,
    rule: &GoalRuleEntry,
    starts: &[DVec2],
) -> Result<Vec<DVec2>, GoalError> {
    let min = keys.finite_pair("min", rule.min)?;
    let max = keys.finite_pair("max", rule.max)?;
    if max.x < min.x || max.y < min.y {
        return Err(error(
            keys.key("max"),
            format!("{:?}", max.to_array()),
            format!("must be at least `min` = {:?} in x and y", min.to_array()),
        ));
    }
    let from_min = DVec2::from(group.min.unwrap_or_default());
    let from_size = DVec2::from(group.max.unwrap_or_default()) - from_min;
    let size = max - min;
    // A region of zero width in one direction maps onto the middle of the goal region in
    // that direction.
    let along = |s: f64, lo: f64, width: f64, to_lo: f64, to_width: f64| {
        if width > 0.0 {
            to_lo + (s - lo) / width * to_width
        } else {
            to_lo + 0.5 * to_width
        }
    };
    Ok(starts
        .iter()
        .map(|&s| {
            DVec2::new(
                along(s.x, from_min.x, from_size.x, min.x, size.x),
                along(s.y, from_min.y, from_size.y, min.y, size.y),
            )
        })
        .collect())
}

/// A `list` rule's goals: one listed point per robot, in placement order.
fn listed_goals(
    keys: &RuleKeys,
    rule: &GoalRuleEntry,
    starts: &[DVec2],
) -> Result<Vec<DVec2>, GoalError> {
    let points = rule.points.as_ref().ok_or_else(|| keys.missing("points"))?;
    if points.len() != starts.len() {
        return Err(error(
            keys.key("points"),
            format!("{} points", points.len()),
            format!(
                "gives {} goals for a group of {} robots: one per robot, in placement order",
                points.len(),
                starts.len()
            ),
        ));
    }
    points
        .iter()
        .enumerate()
        .map(|(j, p)| {
            let pair: [f64; 2] = p.as_slice().try_into().map_err(|_| {
                error(
                    format!("spawn[{}].goal.points[{j}]", keys.g),
                    format!("{p:?}"),
                    "must be a pair [x, y]",
                )
            })?;
            Ok(DVec2::from(pair))
        })
        .collect()
}

/// The centre of a group's disk or rectangle.
fn group_centre(group: &SpawnEntry) -> DVec2 {
    match group.kind {
        SpawnKind::Disk | SpawnKind::Ring => DVec2::from(group.center.unwrap_or_default()),
        SpawnKind::Grid | SpawnKind::Random => {
            0.5 * (DVec2::from(group.min.unwrap_or_default())
                + DVec2::from(group.max.unwrap_or_default()))
        }
    }
}
