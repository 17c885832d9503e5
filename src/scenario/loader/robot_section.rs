//! `[robot]` and the noise tables: the robots' size, mass, sensing range and sensor, the
//! default noise and each spawn group's own.

use swarmsim_api::{DifferentialDrive, KinematicsModel};

use crate::model::{NoiseParams, SensorModel};
use crate::scenario::robot_presets::{RobotPreset, preset_names, robot_preset};
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{DriveKeys, ScenarioFile};

use super::checker::Checker;

/// The `[robot]` values, checked.
pub(super) struct RobotParams {
    /// Robot radius (m).
    pub(super) radius: f64,
    /// Robot mass (kg).
    pub(super) mass: f64,
    /// Sensing range (m).
    pub(super) sensing_range: f64,
    /// How robots perceive obstacles.
    pub(super) sensor: SensorModel,
    /// How robots move.
    pub(super) kinematics: KinematicsModel,
}

/// Radius and mass without a preset or a key (m, kg).
const DEFAULT_RADIUS: f64 = 0.1;
const DEFAULT_MASS: f64 = 1.0;

/// The names `[robot] kinematics` takes.
const KINEMATICS_NAMES: &str =
    "\"double-integrator\", \"single-integrator\" or \"differential-drive\"";

/// The noise of every robot: the `[robot.noise]` default and, per spawn group (in file
/// order), the group's own table when it has one.
pub(super) struct NoiseSections {
    /// `[robot.noise]`, or no noise when the table is absent.
    pub(super) default: NoiseParams,
    /// `spawn[i].noise`, its absent keys taken from the default.
    pub(super) groups: Vec<Option<NoiseParams>>,
}

impl Checker<'_> {
    /// Checks `[robot]`, its sensor keys included.
    pub(super) fn robot(&self, file: &ScenarioFile) -> Result<RobotParams, ScenarioError> {
        let robot = &file.robot;
        let preset = self.preset("robot.preset", robot.preset.as_deref())?;
        let radius = robot
            .radius
            .or(preset.map(|p| p.radius))
            .unwrap_or(DEFAULT_RADIUS);
        let mass = robot
            .mass
            .or(preset.map(|p| p.mass))
            .unwrap_or(DEFAULT_MASS);
        let radius = self.robot_radius("robot.radius", radius)?;
        Ok(RobotParams {
            radius,
            mass: self.robot_mass("robot.mass", mass)?,
            sensing_range: self.sensing_range("robot.sensing_range", robot.sensing_range)?,
            sensor: self.sensor_model(robot)?,
            kinematics: self.kinematics("robot", &robot.drive_keys(), None, radius)?,
        })
    }

    /// The preset `name` names, if any; an unknown name is an error at `key`.
    pub(super) fn preset(
        &self,
        key: &str,
        name: Option<&str>,
    ) -> Result<Option<&'static RobotPreset>, ScenarioError> {
        name.map(|name| {
            robot_preset(name).ok_or_else(|| {
                self.error(
                    key,
                    format!("{name:?}"),
                    &format!("is not a known robot; the presets are {}", preset_names()),
                )
            })
        })
        .transpose()
    }

    /// The kinematics the keys of `prefix` (`robot`, `spawn[1]`, `robots[0]`) choose, a
    /// preset filling what they leave out (a preset is a differential drive unless
    /// `kinematics` says otherwise). A group passes `[robot]`'s keys as `fallback`: they
    /// fill what the group and its preset leave out, so a group may change one wheel key
    /// of `[robot]`'s drive. `radius` is the robots' radius (the default look-ahead is
    /// half of it).
    pub(super) fn kinematics(
        &self,
        prefix: &str,
        keys: &DriveKeys<'_>,
        fallback: Option<&DriveKeys<'_>>,
        radius: f64,
    ) -> Result<KinematicsModel, ScenarioError> {
        let key = |field: &str| format!("{prefix}.{field}");
        let preset = self.preset(&key("preset"), keys.preset)?;
        let fallback_preset = match fallback {
            Some(f) => self.preset("robot.preset", f.preset)?,
            None => None,
        };
        let name = keys
            .kinematics
            .or(preset.map(|_| "differential-drive"))
            .or(fallback.and_then(|f| f.kinematics))
            .or(fallback_preset.map(|_| "differential-drive"))
            .unwrap_or("double-integrator");
        let kinematics_key = if keys.kinematics.is_some() || fallback.is_none() {
            key("kinematics")
        } else {
            "robot.kinematics".to_string()
        };
        let sources = DriveSources {
            prefix,
            keys,
            preset,
            base: fallback.copied().unwrap_or_default(),
            base_preset: fallback_preset,
        };
        let model = match name {
            "double-integrator" => KinematicsModel::DoubleIntegrator,
            "single-integrator" => KinematicsModel::SingleIntegrator,
            "differential-drive" => self.differential_drive(&sources, &kinematics_key, radius)?,
            other => {
                return Err(self.error(
                    &kinematics_key,
                    format!("{other:?}"),
                    &format!("is not a robot model; use {KINEMATICS_NAMES}"),
                ));
            }
        };
        if !model.has_heading()
            && let Some((field, Some(value))) = keys.wheel_keys().find(|(_, v)| v.is_some())
        {
            return Err(self.error(
                &key(field),
                value,
                &format!("is a differential-drive key, but the robots' kinematics is {name:?}"),
            ));
        }
        Ok(model)
    }

    /// The differential drive the keys of `sources` describe; `kinematics_key` is the key
    /// an error about the model as a whole names.
    fn differential_drive(
        &self,
        sources: &DriveSources<'_>,
        kinematics_key: &str,
        radius: f64,
    ) -> Result<KinematicsModel, ScenarioError> {
        let (keys, base) = (sources.keys, &sources.base);
        let name = "differential-drive";
        let (wheel_base, wheel_base_key) = sources
            .pick(
                keys.wheel_base,
                sources.preset.map(|p| p.wheel_base),
                base.wheel_base,
                sources.base_preset.map(|p| p.wheel_base),
                "wheel_base",
            )
            .ok_or_else(|| {
                self.error(
                    kinematics_key,
                    format!("{name:?}"),
                    "needs `wheel_base` (or a `preset`)",
                )
            })?;
        let max_wheel_speed = sources
            .pick(
                keys.max_wheel_speed,
                sources.preset.map(|p| p.max_wheel_speed),
                base.max_wheel_speed,
                sources.base_preset.map(|p| p.max_wheel_speed),
                "max_wheel_speed",
            )
            .map(|(s, k)| self.positive_speed(&k, s))
            .transpose()?;
        let max_wheel_acceleration = sources
            .pick(
                keys.max_wheel_acceleration,
                None,
                base.max_wheel_acceleration,
                None,
                "max_wheel_acceleration",
            )
            .map(|(a, k)| self.positive(&k, a))
            .transpose()?;
        let (look_ahead, look_ahead_key) = sources
            .pick(keys.look_ahead, None, base.look_ahead, None, "look_ahead")
            .unwrap_or((0.5 * radius, sources.key("radius")));
        let wheel_base = self.length(&wheel_base_key, wheel_base)?;
        let look_ahead = self.length(&look_ahead_key, look_ahead)?;
        // Unbounded wheels let a steep repulsion command any turn rate within one step:
        // the robot spins to an arbitrary heading and its body is driven at any speed
        // along it, through an obstacle.
        if max_wheel_speed.is_none() {
            return Err(self.error(
                kinematics_key,
                format!("{name:?}"),
                "needs `max_wheel_speed` (or a `preset`): unbounded wheels let the repulsion spin the robot and drive it at any speed within one step",
            ));
        }
        Ok(KinematicsModel::DifferentialDrive(DifferentialDrive {
            wheel_base,
            max_wheel_speed,
            max_wheel_acceleration,
            look_ahead,
        }))
    }

    /// A speed greater than zero.
    fn positive_speed(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        let value = self.speed(key, value)?;
        self.positive(key, value)
    }

    /// A robot radius (`[robot] radius` or a group's): a length.
    pub(super) fn robot_radius(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.length(key, value)
    }

    /// A robot mass (`[robot] mass` or a group's): a mass.
    pub(super) fn robot_mass(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.mass(key, value)
    }

    /// A sensing range (`[robot] sensing_range` or a group's): a length.
    pub(super) fn sensing_range(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.length(key, value)
    }

    /// Checks `[robot.noise]` and every spawn group's `noise` table.
    pub(super) fn noise_sections(
        &self,
        file: &ScenarioFile,
        sensor: SensorModel,
    ) -> Result<NoiseSections, ScenarioError> {
        let default = match &file.robot.noise {
            Some(section) => {
                self.noise_section("robot.noise", section, &NoiseParams::default(), sensor)?
            }
            None => NoiseParams::default(),
        };
        let groups = file
            .spawn
            .iter()
            .enumerate()
            .map(|(i, group)| {
                group
                    .noise
                    .as_ref()
                    .map(|section| {
                        self.noise_section(&format!("spawn[{i}].noise"), section, &default, sensor)
                    })
                    .transpose()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(NoiseSections { default, groups })
    }
}

/// Where a robot entry's drive figures come from, in order: the entry's own keys, its
/// preset, then `[robot]`'s keys and preset (for a group).
struct DriveSources<'a> {
    /// The entry's key prefix (`robot`, `spawn[1]`, `robots[0]`).
    prefix: &'a str,
    /// The entry's own keys.
    keys: &'a DriveKeys<'a>,
    /// The entry's preset.
    preset: Option<&'static RobotPreset>,
    /// `[robot]`'s keys for a group, none for `[robot]` itself.
    base: DriveKeys<'a>,
    /// `[robot]`'s preset for a group.
    base_preset: Option<&'static RobotPreset>,
}

impl DriveSources<'_> {
    /// `prefix.field`.
    fn key(&self, field: &str) -> String {
        format!("{}.{field}", self.prefix)
    }

    /// The first of the four sources that gives `field`, with the key to name in an error.
    fn pick(
        &self,
        own: Option<f64>,
        own_preset: Option<f64>,
        base: Option<f64>,
        base_preset: Option<f64>,
        field: &str,
    ) -> Option<(f64, String)> {
        match (own, own_preset, base, base_preset) {
            (Some(v), ..) => Some((v, self.key(field))),
            (None, Some(v), ..) => Some((v, self.key("preset"))),
            (None, None, Some(v), _) => Some((v, format!("robot.{field}"))),
            (None, None, None, Some(v)) => Some((v, "robot.preset".to_string())),
            _ => None,
        }
    }
}
