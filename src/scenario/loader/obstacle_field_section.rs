//! One `[[obstacle_field]]` table, checked before it is generated.

use crate::scenario::key_locator::locate;
use crate::scenario::numeric_limits::{MAX_LENGTH, MIN_LENGTH};
use crate::scenario::obstacle_field::requested_count;
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{ObstacleFieldEntry, ShapeKind};
use swarmsim_api::physical_bounds::length_rule;

use super::checker::Checker;

impl Checker<'_> {
    /// Checks one `[[obstacle_field]]` table before generating it.
    pub(super) fn obstacle_field_entry(
        &self,
        i: usize,
        field: &ObstacleFieldEntry,
    ) -> Result<(), ScenarioError> {
        let key = |name: &str| format!("obstacle_field[{i}].{name}");
        let min = self.point(&key("min"), field.min)?;
        let max = self.point(&key("max"), field.max)?;
        if max.x < min.x || max.y < min.y {
            return Err(self.error(
                &key("max"),
                format!("[{}, {}]", max.x, max.y),
                &format!(
                    "must be at least `min` = [{}, {}] in both coordinates",
                    min.x, min.y
                ),
            ));
        }
        match (field.count, field.density) {
            (Some(_), Some(_)) => {
                return Err(self.error(
                    &key("density"),
                    "…",
                    "give `count` or `density`, not both",
                ));
            }
            (None, None) => {
                return Err(ScenarioError::new(
                    self.path,
                    key("count"),
                    "missing: an obstacle field needs `count` or `density`",
                )
                .at(locate(self.source, &format!("obstacle_field[{i}]"))));
            }
            (Some(0), None) => return Err(self.error(&key("count"), 0, "must be at least 1")),
            (None, Some(density)) => {
                self.positive(&key("density"), density)?;
                if requested_count(field) == 0 {
                    return Err(self.error(
                        &key("density"),
                        density,
                        "gives no obstacle at all in the region (density times area rounds to 0)",
                    ));
                }
            }
            (Some(_), None) => {}
        }
        self.length(&key("min_gap"), field.min_gap)?;
        if field.shapes.is_empty() {
            return Err(self.error(&key("shapes"), "[]", "must list at least one shape"));
        }
        if field.shapes.contains(&ShapeKind::Segment) {
            return Err(self.error(
                &key("shapes"),
                "…",
                "cannot generate `segment`s; list them under [[obstacles]] (fields place circles, ellipses, superellipses, boxes and polygons)",
            ));
        }
        let [fewest, most] = field.sides;
        if !(3..=most).contains(&fewest) {
            return Err(self.error(
                &key("sides"),
                format!("[{fewest}, {most}]"),
                "must be [low, high] with 3 <= low <= high",
            ));
        }
        let range = |name: &str, [lo, hi]: [f64; 2], valid: &dyn Fn(f64) -> bool, rule: &str| {
            if valid(lo) && valid(hi) && lo <= hi {
                Ok(())
            } else {
                Err(self.error(
                    &key(name),
                    format!("[{lo}, {hi}]"),
                    &format!("must be [low, high] with low <= high, {rule}"),
                ))
            }
        };
        range(
            "size",
            field.size,
            &|v| length_rule(v).is_none(),
            &format!("both lengths, from {MIN_LENGTH:e} m to {MAX_LENGTH:e} m"),
        )?;
        range(
            "aspect",
            field.aspect,
            &|v| v.is_finite() && v > 0.0 && v <= 1.0,
            "both in (0, 1]",
        )?;
        range(
            "exponent",
            field.exponent,
            &|v| v.is_finite() && v > 1.0,
            "both finite and greater than 1 (a superellipse is strictly convex only then)",
        )?;
        Ok(())
    }
}
