//! The per-group keys of `[[spawn]]` and `[[robots]]`: each entry's body and gains,
//! `[robot]` and `[controller]` for the keys it leaves out, gathered into groups.

use swarmsim_api::{KinematicsModel, RobotModel};

use crate::scenario::robot_group::{DEFAULT_GROUP, GroupGains, RobotGroup};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{DriveKeys, GroupKeys, ScenarioFile};
use crate::scenario::validated_scenario::ControllerParams;

use super::checker::Checker;
use super::robot_section::RobotParams;

/// Every group of the run and the group of each entry.
pub(super) struct GroupTable {
    /// Group 0 is [`DEFAULT_GROUP`]; the others in the order entries first name them,
    /// `[[robots]]` before `[[spawn]]`.
    pub(super) groups: Vec<RobotGroup>,
    /// The group of each `[[robots]]` entry.
    pub(super) listed: Vec<u32>,
    /// The group of each `[[spawn]]` group.
    pub(super) spawned: Vec<u32>,
}

impl GroupTable {
    /// The largest robot radius of any group (m): the reach of every robot-robot query.
    pub(super) fn max_radius(&self) -> f64 {
        self.groups
            .iter()
            .map(|g| g.body.radius)
            .fold(0.0, f64::max)
    }

    /// The radius of group `g` (m).
    pub(super) fn radius(&self, g: u32) -> f64 {
        self.groups[g as usize].body.radius
    }
}

impl Checker<'_> {
    /// Checks every entry's per-group keys and gathers the groups.
    pub(super) fn robot_groups(
        &self,
        file: &ScenarioFile,
        robot: &RobotParams,
        controller: &ControllerParams,
    ) -> Result<GroupTable, ScenarioError> {
        let default = RobotGroup {
            name: DEFAULT_GROUP.to_string(),
            body: RobotModel {
                radius: robot.radius,
                mass: robot.mass,
                sensing_range: robot.sensing_range,
            },
            gains: GroupGains {
                k: controller.k,
                k_r: controller.k_r,
                p: controller.p,
                max_speed: controller.max_speed,
                max_force: controller.max_force,
            },
            kinematics: robot.kinematics,
        };
        let mut table = GroupTable {
            groups: vec![default],
            listed: Vec::with_capacity(file.robots.len()),
            spawned: Vec::with_capacity(file.spawn.len()),
        };
        let base_drive = file.robot.drive_keys();
        for (i, entry) in file.robots.iter().enumerate() {
            let at = format!("robots[{i}]");
            let g = self.entry_group(&at, entry.group_keys(), &base_drive, &mut table)?;
            table.listed.push(g);
        }
        for (i, entry) in file.spawn.iter().enumerate() {
            let at = format!("spawn[{i}]");
            let g = self.entry_group(&at, entry.group_keys(), &base_drive, &mut table)?;
            table.spawned.push(g);
        }
        Ok(table)
    }

    /// The group of the entry at `entry` (`spawn[1]`), added to `table` when it is new.
    /// `base_drive` is `[robot]`'s kinematics keys, for those the entry leaves out.
    fn entry_group(
        &self,
        entry: &str,
        keys: GroupKeys<'_>,
        base_drive: &DriveKeys<'_>,
        table: &mut GroupTable,
    ) -> Result<u32, ScenarioError> {
        if !keys.overrides_any() && keys.group.is_none() {
            return Ok(0);
        }
        let key = |field: &str| format!("{entry}.{field}");
        let name = match keys.group {
            Some(name) => {
                self.group_name(&key("group"), name)?;
                name.to_string()
            }
            None => entry.to_string(),
        };
        let base = &table.groups[0];
        let given = |value: Option<f64>, default: f64, check: &dyn Fn(f64) -> Result<f64, _>| {
            value.map_or(Ok(default), check)
        };
        let optional = |value: Option<f64>,
                        default: Option<f64>,
                        check: &dyn Fn(f64) -> Result<f64, ScenarioError>| {
            value.map(check).transpose().map(|v| v.or(default))
        };
        let radius_key = key(keys.radius_key);
        // A preset fills the body the entry leaves out, before `[robot]` does.
        let preset = self.preset(&key("preset"), keys.drive.preset)?;
        let radius = given(
            keys.radius.or(preset.map(|p| p.radius)),
            base.body.radius,
            &|v| self.robot_radius(&radius_key, v),
        )?;
        let kinematics = if keys.drive.any() {
            self.kinematics(entry, &keys.drive, Some(base_drive), radius)?
        } else {
            base.kinematics
        };
        let group = RobotGroup {
            name,
            body: RobotModel {
                radius,
                mass: given(keys.mass.or(preset.map(|p| p.mass)), base.body.mass, &|v| {
                    self.robot_mass(&key("mass"), v)
                })?,
                sensing_range: given(keys.sensing_range, base.body.sensing_range, &|v| {
                    self.sensing_range(&key("sensing_range"), v)
                })?,
            },
            gains: GroupGains {
                k: given(keys.k, base.gains.k, &|v| self.gain(&key("k"), v))?,
                k_r: given(keys.k_r, base.gains.k_r, &|v| self.gain(&key("k_r"), v))?,
                p: given(keys.p, base.gains.p, &|v| self.gain(&key("p"), v))?,
                max_speed: optional(keys.max_speed, base.gains.max_speed, &|v| {
                    self.max_speed(&key("max_speed"), v)
                })?,
                max_force: optional(keys.max_force, base.gains.max_force, &|v| {
                    self.max_force(&key("max_force"), v)
                })?,
            },
            kinematics,
        };
        match table.groups.iter().position(|g| g.name == group.name) {
            None => {
                table.groups.push(group);
                Ok(table.groups.len() as u32 - 1)
            }
            Some(g) if table.groups[g] == group => Ok(g as u32),
            Some(g) => Err(self.error(
                &key("group"),
                format!("{:?}", group.name),
                &format!(
                    "names a group whose robots differ from an earlier entry's (or, for {DEFAULT_GROUP:?}, from `[robot]`/`[controller]`): {}; give the same values or another name",
                    group.differences(&table.groups[g]).join(", ")
                ),
            )),
        }
    }

    /// A group name is written in output tables: one plain, non-empty word.
    fn group_name(&self, key: &str, name: &str) -> Result<(), ScenarioError> {
        let plain = name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if name.is_empty() || !plain {
            return Err(self.error(
                key,
                format!("{name:?}"),
                "must be non-empty and use only ASCII letters, digits, `-`, `_` and `.`",
            ));
        }
        Ok(())
    }
}

impl RobotGroup {
    /// Each value in which this entry's group differs from `earlier`, as
    /// "`key` = this entry's (earlier: the other's)", for the message that refuses it.
    fn differences(&self, earlier: &RobotGroup) -> Vec<String> {
        let mut found = Vec::new();
        let mut compare = |key: &str, this: String, other: String| {
            if this != other {
                found.push(format!("`{key}` = {this} (earlier: {other})"));
            }
        };
        let number = |v: f64| format!("{v:?}");
        let limit = |v: Option<f64>| v.map_or_else(|| "none".to_owned(), number);
        let (a, b) = (self, earlier);
        compare("radius", number(a.body.radius), number(b.body.radius));
        compare("mass", number(a.body.mass), number(b.body.mass));
        let range = (a.body.sensing_range, b.body.sensing_range);
        compare("sensing_range", number(range.0), number(range.1));
        compare("k", number(a.gains.k), number(b.gains.k));
        compare("k_r", number(a.gains.k_r), number(b.gains.k_r));
        compare("p", number(a.gains.p), number(b.gains.p));
        let speed = (a.gains.max_speed, b.gains.max_speed);
        compare("max_speed", limit(speed.0), limit(speed.1));
        let force = (a.gains.max_force, b.gains.max_force);
        compare("max_force", limit(force.0), limit(force.1));
        let name = |k: &KinematicsModel| format!("{:?}", k.name());
        compare("kinematics", name(&a.kinematics), name(&b.kinematics));
        if let (KinematicsModel::DifferentialDrive(x), KinematicsModel::DifferentialDrive(y)) =
            (a.kinematics, b.kinematics)
        {
            compare("wheel_base", number(x.wheel_base), number(y.wheel_base));
            let speed = (x.max_wheel_speed, y.max_wheel_speed);
            compare("max_wheel_speed", limit(speed.0), limit(speed.1));
            let accel = (x.max_wheel_acceleration, y.max_wheel_acceleration);
            compare("max_wheel_acceleration", limit(accel.0), limit(accel.1));
            compare("look_ahead", number(x.look_ahead), number(y.look_ahead));
        }
        found
    }
}
