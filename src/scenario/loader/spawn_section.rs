//! One `[[spawn]]` table, checked before its robots are placed.

use swarmsim_api::ContactThresholds;

use crate::scenario::key_locator::locate;
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{SpawnEntry, SpawnKind};

use super::checker::Checker;

impl Checker<'_> {
    /// Checks one `[[spawn]]` table before placing it.
    pub(super) fn spawn_entry(
        &self,
        i: usize,
        group: &SpawnEntry,
        radius: f64,
    ) -> Result<(), ScenarioError> {
        let key = |field: &str| format!("spawn[{i}].{field}");
        if group.count == 0 {
            return Err(self.error(&key("count"), 0, "must be at least 1"));
        }
        let spacing = self.length(&key("min_spacing"), group.min_spacing)?;
        if spacing <= 2.0 * radius + ContactThresholds::TOUCH {
            return Err(self.error(
                &key("min_spacing"),
                spacing,
                &format!(
                    "must exceed the robot diameter 2r = {} m, or neighbours would start touching",
                    2.0 * radius
                ),
            ));
        }
        self.velocity(&key("velocity"), group.velocity)?;
        self.speed(&key("random_speed"), group.random_speed)?;
        self.non_negative(&key("jitter"), group.jitter)?;
        if group.jitter > 0.0 {
            self.length(&key("jitter"), group.jitter)?;
        }
        let (needs, unused): (&[&str], &[&str]) = match group.kind {
            SpawnKind::Grid => (&["min", "max"], &["center", "radius"]),
            SpawnKind::Random => (&["min", "max"], &["center", "radius", "jitter"]),
            SpawnKind::Disk | SpawnKind::Ring => (&["center", "radius"], &["min", "max", "jitter"]),
        };
        let present = |field: &str| match field {
            "min" => group.min.is_some(),
            "max" => group.max.is_some(),
            "center" => group.center.is_some(),
            "radius" => group.radius.is_some(),
            "jitter" => group.jitter != 0.0,
            _ => false,
        };
        let kind = match group.kind {
            SpawnKind::Grid => "grid",
            SpawnKind::Random => "random",
            SpawnKind::Disk => "disk",
            SpawnKind::Ring => "ring",
        };
        if let Some(field) = needs.iter().find(|f| !present(f)) {
            return Err(ScenarioError::new(
                self.path,
                key(field),
                format!("missing: a `{kind}` spawn needs `{field}`"),
            )
            .at(locate(self.source, &format!("spawn[{i}]"))));
        }
        if let Some(field) = unused.iter().find(|f| present(f)) {
            return Err(self.error(
                &key(field),
                "…",
                &format!("a `{kind}` spawn does not use `{field}`; remove it"),
            ));
        }
        if let (Some(min), Some(max)) = (group.min, group.max) {
            let min = self.point(&key("min"), min)?;
            let max = self.point(&key("max"), max)?;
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
        }
        if let Some(center) = group.center {
            self.point(&key("center"), center)?;
        }
        if let Some(r) = group.radius {
            self.length(&key("radius"), r)?;
        }
        Ok(())
    }
}
