//! The `[plugins.transport]` and `[plugins.transport.payload]` tables: keys, defaults and validation.

use glam::DVec2;
use serde::Deserialize;
use swarmsim_api::config_checks::{length, mass, non_negative, positive};
use swarmsim_api::{JointKind, PayloadShape, PluginConfigError};

use swarmsim_api::config_checks::{Expected, check_keys};

/// Which velocity law the robots run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// `u = -kp e`: leaves a steady-state error under drag.
    P,
    /// `u = -kp e - ki integral(e) dt`, the integral clamped at `integral_limit`.
    Pi,
}

impl ControllerKind {
    /// The name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::P => "p",
            ControllerKind::Pi => "pi",
        }
    }
}

/// A validated `[plugins.transport.payload]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct PayloadConfig {
    /// Shape, centred on the payload's local origin.
    pub shape: PayloadShape,
    /// Initial centre (m).
    pub center: DVec2,
    /// Initial rotation (rad, counter-clockwise; the file gives degrees).
    pub rotation: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Viscous drag coefficient (N s/m), unknown to the robots.
    pub drag: f64,
    /// Viscous angular drag coefficient (N m s), unknown to the robots.
    pub angular_drag: f64,
    /// Polar angles of the attachment points in the payload frame (rad; the file gives
    /// degrees), one robot each, in file order.
    pub attach_angles: Vec<f64>,
    /// How the robots are held.
    pub joint: JointKind,
}

/// A validated `[plugins.transport]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct TransportConfig {
    /// P or PI.
    pub controller: ControllerKind,
    /// Proportional gain `kp` (N s/m).
    pub kp: f64,
    /// Integral gain `ki` (N/m); read but unused with `controller = "p"`.
    pub ki: Option<f64>,
    /// Largest norm of the integral state (m); read but unused with `controller = "p"`.
    pub integral_limit: Option<f64>,
    /// `v_des` from the table, if given; otherwise `[controller] v_des` applies.
    pub v_des: Option<DVec2>,
    /// Saturation of each robot's total force (N), if any.
    pub max_force: Option<f64>,
    /// The payload.
    pub payload: PayloadConfig,
}

const TOP_KEYS: &[(&str, Expected)] = &[
    ("controller", Expected::String),
    ("kp", Expected::Number),
    ("ki", Expected::Number),
    ("integral_limit", Expected::Number),
    ("v_des", Expected::Pair),
    ("max_force", Expected::Number),
    ("payload", Expected::Table),
];

const PAYLOAD_KEYS: &[(&str, Expected)] = &[
    ("shape", Expected::String),
    ("center", Expected::Pair),
    ("radius", Expected::Number),
    ("size", Expected::Pair),
    ("semi_axes", Expected::Pair),
    ("rotation_deg", Expected::Number),
    ("mass", Expected::Number),
    ("drag", Expected::Number),
    ("angular_drag", Expected::Number),
    ("attach_angles_deg", Expected::NumberArray),
    ("joint", Expected::String),
];

impl TransportConfig {
    /// Reads and checks a `[plugins.transport]` table. Errors name the offending key
    /// (relative to the table, e.g. `payload.mass`) and value.
    pub fn from_toml(value: &toml::Value) -> Result<Self, PluginConfigError> {
        let table = value
            .as_table()
            .ok_or_else(|| PluginConfigError::new("", format!("must be a table, got {value}")))?;
        check_keys("", table, TOP_KEYS)?;
        let payload = table.get("payload").ok_or_else(|| {
            PluginConfigError::new(
                "payload",
                "missing: the `[plugins.transport.payload]` table is required",
            )
        })?;
        check_keys(
            "payload.",
            payload.as_table().expect("checked to be a table"),
            PAYLOAD_KEYS,
        )?;
        let raw: RawConfig = value
            .clone()
            .try_into()
            .map_err(|e: toml::de::Error| PluginConfigError::new("", e.message().to_string()))?;
        raw.validate()
    }

    /// The velocity the robots regulate to: this table's `v_des`, else `default`.
    pub fn desired_velocity(&self, default: DVec2) -> DVec2 {
        self.v_des.unwrap_or(default)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    controller: Option<String>,
    kp: Option<f64>,
    ki: Option<f64>,
    integral_limit: Option<f64>,
    v_des: Option<[f64; 2]>,
    max_force: Option<f64>,
    payload: RawPayload,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPayload {
    shape: Option<String>,
    center: Option<[f64; 2]>,
    radius: Option<f64>,
    size: Option<[f64; 2]>,
    semi_axes: Option<[f64; 2]>,
    rotation_deg: Option<f64>,
    mass: Option<f64>,
    drag: Option<f64>,
    angular_drag: Option<f64>,
    attach_angles_deg: Option<Vec<f64>>,
    joint: Option<String>,
}

fn missing(key: &str, what: &str) -> PluginConfigError {
    PluginConfigError::new(key, format!("missing: {what} is required"))
}

fn finite(key: &str, value: f64) -> Result<f64, PluginConfigError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(PluginConfigError::new(
            key,
            format!("{value} is not allowed: must be finite"),
        ))
    }
}

fn finite_pair(key: &str, [x, y]: [f64; 2]) -> Result<DVec2, PluginConfigError> {
    if x.is_finite() && y.is_finite() {
        Ok(DVec2::new(x, y))
    } else {
        Err(PluginConfigError::new(
            key,
            format!("[{x}, {y}] is not allowed: both numbers must be finite"),
        ))
    }
}

/// Two lengths (a rectangle's sides, an ellipse's semi-axes), each by the shared rule.
fn length_pair(key: &str, [x, y]: [f64; 2]) -> Result<DVec2, PluginConfigError> {
    Ok(DVec2::new(length(key, x)?, length(key, y)?))
}

impl RawConfig {
    fn validate(self) -> Result<TransportConfig, PluginConfigError> {
        let controller = match self.controller.as_deref() {
            None | Some("pi") => ControllerKind::Pi,
            Some("p") => ControllerKind::P,
            Some(other) => {
                return Err(PluginConfigError::new(
                    "controller",
                    format!("\"{other}\" is not allowed: expected \"p\" or \"pi\""),
                ));
            }
        };
        let kp = positive(
            "kp",
            self.kp
                .ok_or_else(|| missing("kp", "the proportional gain kp (N s/m)"))?,
        )?;
        let ki = self.ki.map(|v| positive("ki", v)).transpose()?;
        let integral_limit = self
            .integral_limit
            .map(|v| positive("integral_limit", v))
            .transpose()?;
        if controller == ControllerKind::Pi {
            if ki.is_none() {
                return Err(missing(
                    "ki",
                    "with controller = \"pi\", the integral gain ki (N/m)",
                ));
            }
            if integral_limit.is_none() {
                return Err(missing(
                    "integral_limit",
                    "with controller = \"pi\", the anti-windup limit of the integral (m)",
                ));
            }
        }
        let v_des = self.v_des.map(|v| finite_pair("v_des", v)).transpose()?;
        let max_force = self
            .max_force
            .map(|v| positive("max_force", v))
            .transpose()?;
        Ok(TransportConfig {
            controller,
            kp,
            ki,
            integral_limit,
            v_des,
            max_force,
            payload: self.payload.validate()?,
        })
    }
}

impl RawPayload {
    fn shape(&self) -> Result<PayloadShape, PluginConfigError> {
        let name = self.shape.as_deref().ok_or_else(|| {
            missing(
                "payload.shape",
                "the shape (\"disk\", \"rectangle\" or \"ellipse\")",
            )
        })?;
        let (own_key, others): (&str, [(&str, bool); 2]) = match name {
            "disk" => (
                "radius",
                [
                    ("size", self.size.is_some()),
                    ("semi_axes", self.semi_axes.is_some()),
                ],
            ),
            "rectangle" => (
                "size",
                [
                    ("radius", self.radius.is_some()),
                    ("semi_axes", self.semi_axes.is_some()),
                ],
            ),
            "ellipse" => (
                "semi_axes",
                [
                    ("radius", self.radius.is_some()),
                    ("size", self.size.is_some()),
                ],
            ),
            other => {
                return Err(PluginConfigError::new(
                    "payload.shape",
                    format!(
                        "\"{other}\" is not allowed: expected \"disk\", \"rectangle\" or \"ellipse\""
                    ),
                ));
            }
        };
        if let Some((key, _)) = others.iter().find(|(_, given)| *given) {
            return Err(PluginConfigError::new(
                format!("payload.{key}"),
                format!("not allowed with shape = \"{name}\", which takes `{own_key}`"),
            ));
        }
        let own = format!("payload.{own_key}");
        Ok(match name {
            "disk" => PayloadShape::Disk {
                radius: length(
                    &own,
                    self.radius.ok_or_else(|| missing(&own, "the radius (m)"))?,
                )?,
            },
            "rectangle" => PayloadShape::Rectangle {
                half_extents: 0.5
                    * length_pair(
                        &own,
                        self.size
                            .ok_or_else(|| missing(&own, "size = [w, h] (m)"))?,
                    )?,
            },
            _ => PayloadShape::Ellipse {
                semi_axes: length_pair(
                    &own,
                    self.semi_axes
                        .ok_or_else(|| missing(&own, "semi_axes = [a, b] (m)"))?,
                )?,
            },
        })
    }

    fn validate(self) -> Result<PayloadConfig, PluginConfigError> {
        let shape = self.shape()?;
        let center = finite_pair(
            "payload.center",
            self.center
                .ok_or_else(|| missing("payload.center", "the initial centre [x, y] (m)"))?,
        )?;
        let rotation =
            finite("payload.rotation_deg", self.rotation_deg.unwrap_or(0.0))?.to_radians();
        let mass = mass(
            "payload.mass",
            self.mass
                .ok_or_else(|| missing("payload.mass", "the mass (kg)"))?,
        )?;
        let drag = non_negative("payload.drag", self.drag.unwrap_or(0.0))?;
        let angular_drag = non_negative("payload.angular_drag", self.angular_drag.unwrap_or(0.0))?;
        let degrees = self.attach_angles_deg.ok_or_else(|| {
            missing(
                "payload.attach_angles_deg",
                "the list of attachment angles (degrees)",
            )
        })?;
        if degrees.is_empty() {
            return Err(PluginConfigError::new(
                "payload.attach_angles_deg",
                "[] is not allowed: at least one robot must hold the payload",
            ));
        }
        if let Some(bad) = degrees.iter().find(|d| !d.is_finite()) {
            return Err(PluginConfigError::new(
                "payload.attach_angles_deg",
                format!("{bad} is not allowed: every angle must be finite"),
            ));
        }
        let joint = match self.joint.as_deref() {
            None | Some("fixed") => JointKind::Fixed,
            Some("revolute") => JointKind::Revolute,
            Some(other) => {
                return Err(PluginConfigError::new(
                    "payload.joint",
                    format!("\"{other}\" is not allowed: expected \"fixed\" or \"revolute\""),
                ));
            }
        };
        Ok(PayloadConfig {
            shape,
            center,
            rotation,
            mass,
            drag,
            angular_drag,
            attach_angles: degrees.iter().map(|d| d.to_radians()).collect(),
            joint,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAYLOAD: &str = "[payload]\nshape = \"disk\"\ncenter = [0, 0]\nradius = 0.5\nmass = 2\n\
                           attach_angles_deg = [0, 90, 180, 270]\n";

    fn parse(text: &str) -> Result<TransportConfig, PluginConfigError> {
        TransportConfig::from_toml(&toml::from_str::<toml::Value>(text).expect("valid TOML"))
    }

    #[test]
    fn the_issue_example_parses() {
        let c = parse(
            "controller = \"pi\"\nkp = 0.5\nki = 0.2\nintegral_limit = 1.0\nv_des = [0.1, 0.0]\n\
             [payload]\nshape = \"disk\"\ncenter = [0.0, 0.0]\nradius = 0.5\nrotation_deg = 0.0\n\
             mass = 2.0\ndrag = 1.0\nangular_drag = 0.1\nattach_angles_deg = [0.0, 90.0, 180.0, 270.0]\n\
             joint = \"fixed\"\n",
        )
        .unwrap();
        assert_eq!(c.controller, ControllerKind::Pi);
        assert_eq!((c.kp, c.ki, c.integral_limit), (0.5, Some(0.2), Some(1.0)));
        assert_eq!(c.v_des, Some(DVec2::new(0.1, 0.0)));
        assert_eq!(c.payload.shape, PayloadShape::Disk { radius: 0.5 });
        assert_eq!(
            (c.payload.mass, c.payload.drag, c.payload.angular_drag),
            (2.0, 1.0, 0.1)
        );
        assert_eq!(c.payload.attach_angles.len(), 4);
        assert!((c.payload.attach_angles[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(c.payload.joint, JointKind::Fixed);
    }

    #[test]
    fn p_needs_no_integral_keys_and_shapes_take_their_own_size_key() {
        let c = parse(&format!("controller = \"p\"\nkp = 1\n{PAYLOAD}")).unwrap();
        assert_eq!(
            (c.controller, c.ki, c.integral_limit),
            (ControllerKind::P, None, None)
        );
        let c = parse(
            "kp = 1\nki = 1\nintegral_limit = 1\n[payload]\nshape = \"rectangle\"\ncenter = [0, 0]\n\
             size = [2, 1]\nmass = 1\nattach_angles_deg = [0]\njoint = \"revolute\"\n",
        )
        .unwrap();
        assert_eq!(
            c.payload.shape,
            PayloadShape::Rectangle {
                half_extents: DVec2::new(1.0, 0.5)
            }
        );
        assert_eq!(c.payload.joint, JointKind::Revolute);
        let c = parse(
            "kp = 1\nki = 1\nintegral_limit = 1\n[payload]\nshape = \"ellipse\"\ncenter = [0, 0]\n\
             semi_axes = [2, 1]\nmass = 1\nattach_angles_deg = [0]\n",
        )
        .unwrap();
        assert_eq!(
            c.payload.shape,
            PayloadShape::Ellipse {
                semi_axes: DVec2::new(2.0, 1.0)
            }
        );
    }

    #[test]
    fn errors_name_the_key_and_the_value() {
        let pi = "kp = 0.5\nki = 0.2\nintegral_limit = 1\n";
        let cases = [
            (format!("{pi}gain = 1\n{PAYLOAD}"), "gain", "unknown key"),
            (
                format!("{pi}{PAYLOAD}colour = 1\n"),
                "payload.colour",
                "unknown key",
            ),
            (
                format!("{pi}controller = \"pid\"\n{PAYLOAD}"),
                "controller",
                "\"pid\" is not allowed",
            ),
            (
                format!("{pi}controller = 1\n{PAYLOAD}"),
                "controller",
                "must be a string, got 1",
            ),
            (
                format!("ki = 0.2\nintegral_limit = 1\n{PAYLOAD}"),
                "kp",
                "missing",
            ),
            (
                format!("kp = -0.5\nki = 0.2\nintegral_limit = 1\n{PAYLOAD}"),
                "kp",
                "-0.5 is not allowed",
            ),
            (
                format!("kp = 0.5\nintegral_limit = 1\n{PAYLOAD}"),
                "ki",
                "missing",
            ),
            (
                format!("kp = 0.5\nki = 0.2\n{PAYLOAD}"),
                "integral_limit",
                "missing",
            ),
            (
                format!("{pi}v_des = [0.1]\n{PAYLOAD}"),
                "v_des",
                "two numbers",
            ),
            (
                format!("{pi}v_des = [nan, 0]\n{PAYLOAD}"),
                "v_des",
                "finite",
            ),
            (
                format!("{pi}max_force = 0\n{PAYLOAD}"),
                "max_force",
                "0 is not allowed",
            ),
            (pi.to_string(), "payload", "missing"),
            (
                format!("{pi}{}", PAYLOAD.replace("disk", "square")),
                "payload.shape",
                "\"square\" is not allowed",
            ),
            (
                format!("{pi}{PAYLOAD}size = [1, 1]\n"),
                "payload.size",
                "not allowed with shape = \"disk\"",
            ),
            (
                format!("{pi}{}", PAYLOAD.replace("radius = 0.5", "radius = 0")),
                "payload.radius",
                "0 is not allowed",
            ),
            (
                format!("{pi}{}", PAYLOAD.replace("mass = 2", "mass = -2")),
                "payload.mass",
                "-2 is not allowed",
            ),
            (
                format!("{pi}{PAYLOAD}drag = -1\n"),
                "payload.drag",
                "-1 is not allowed",
            ),
            (
                format!("{pi}{PAYLOAD}angular_drag = inf\n"),
                "payload.angular_drag",
                "inf is not allowed",
            ),
            (
                format!("{pi}{PAYLOAD}joint = \"ball\"\n"),
                "payload.joint",
                "\"ball\" is not allowed",
            ),
            (
                format!("{pi}{}", PAYLOAD.replace("[0, 90, 180, 270]", "[]")),
                "payload.attach_angles_deg",
                "[] is not allowed",
            ),
            (
                format!(
                    "{pi}{}",
                    PAYLOAD.replace("[0, 90, 180, 270]", "[0, \"north\"]")
                ),
                "payload.attach_angles_deg",
                "must be an array of numbers",
            ),
            (
                format!("{pi}{}", PAYLOAD.replace("center = [0, 0]\n", "")),
                "payload.center",
                "missing",
            ),
        ];
        for (text, key, message) in cases {
            let e = parse(&text).expect_err(&text);
            assert_eq!(e.key, key, "{text}: {e}");
            assert!(e.message.contains(message), "{text}: {e}");
        }
    }
}
