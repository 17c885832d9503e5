//! `[controller]`: the paper's gains, the desired velocity and the actuator limits.

use crate::scenario::cbf_params::CbfParams;
use crate::scenario::numeric_limits::MAX_FORCE;
use crate::scenario::orca_params::OrcaParams;
use crate::scenario::scenario_error::ScenarioError;
use crate::scenario::schema::{CbfSection, ControllerSection, OrcaSection, SocialForceSection};
use crate::scenario::social_force_params::SocialForceParams;
use crate::scenario::validated_scenario::ControllerParams;

use super::checker::Checker;

impl Checker<'_> {
    /// Checks every `[controller]` key; `dt` is the step.
    pub(super) fn controller(
        &self,
        c: &ControllerSection,
        dt: f64,
    ) -> Result<ControllerParams, ScenarioError> {
        Ok(ControllerParams {
            k: self.gain("controller.k", c.k)?,
            k_r: self.gain("controller.k_r", c.k_r)?,
            p: self.gain("controller.p", c.p)?,
            v_des: self.velocity("controller.v_des", c.v_des)?,
            force_law: c.force_law,
            avoid_robots: c.avoid_robots,
            max_force: c
                .max_force
                .map(|f| self.max_force("controller.max_force", f))
                .transpose()?,
            max_speed: c
                .max_speed
                .map(|s| self.max_speed("controller.max_speed", s))
                .transpose()?,
            law: c.law,
            social_force: self.social_force(c.social_force.as_ref())?,
            orca: self.orca(c.orca.as_ref(), dt)?,
            cbf: self.cbf(c.cbf.as_ref())?,
        })
    }

    /// A gain or the potential's `p` (`[controller]`'s or a group's): positive.
    pub(super) fn gain(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.positive(key, value)
    }

    /// A force limit (N): positive.
    pub(super) fn max_force(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.positive(key, value).and_then(|f| {
            self.at_most(
                key,
                f,
                MAX_FORCE,
                &format!("is too large: forces are limited to {MAX_FORCE:e} N"),
            )
        })
    }

    /// A speed limit (m/s): positive and at most the largest speed.
    pub(super) fn max_speed(&self, key: &str, value: f64) -> Result<f64, ScenarioError> {
        self.positive(key, value).and_then(|s| self.speed(key, s))
    }

    /// Checks `[controller.social_force]`: every value given must be positive; the
    /// others take the published defaults.
    fn social_force(
        &self,
        s: Option<&SocialForceSection>,
    ) -> Result<SocialForceParams, ScenarioError> {
        let d = SocialForceParams::default();
        let Some(s) = s else { return Ok(d) };
        let value = |key: &str, given: Option<f64>, default: f64| {
            given.map_or(Ok(default), |v| {
                self.positive(&format!("controller.social_force.{key}"), v)
            })
        };
        let length = |key: &str, given: Option<f64>, default: f64| {
            given.map_or(Ok(default), |v| {
                self.length(&format!("controller.social_force.{key}"), v)
            })
        };
        Ok(SocialForceParams {
            tau: value("tau", s.tau, d.tau)?,
            a: value("a", s.a, d.a)?,
            b: length("b", s.b, d.b)?,
            a_obstacle: value("a_obstacle", s.a_obstacle, d.a_obstacle)?,
            b_obstacle: length("b_obstacle", s.b_obstacle, d.b_obstacle)?,
        })
    }

    /// Checks `[controller.orca]`: distances, horizons and speed must be positive,
    /// `max_neighbors` at least 1 and the tracking time at least the step `dt`; the
    /// others take RVO2's defaults.
    fn orca(&self, s: Option<&OrcaSection>, dt: f64) -> Result<OrcaParams, ScenarioError> {
        let d = OrcaParams::default();
        let Some(s) = s else { return Ok(d) };
        let key = |k: &str| format!("controller.orca.{k}");
        let value = |k: &str, given: Option<f64>, default: f64| {
            given.map_or(Ok(default), |v| self.positive(&key(k), v))
        };
        let max_neighbors = match s.max_neighbors {
            None => d.max_neighbors,
            Some(n) if n >= 1 => usize::try_from(n).unwrap_or(usize::MAX),
            Some(n) => {
                return Err(self.error(
                    &key("max_neighbors"),
                    n,
                    "must be an integer of at least 1",
                ));
            }
        };
        Ok(OrcaParams {
            neighbor_dist: match s.neighbor_dist {
                None => d.neighbor_dist,
                Some(v) => self.length(&key("neighbor_dist"), v)?,
            },
            max_neighbors,
            time_horizon: value("time_horizon", s.time_horizon, d.time_horizon)?,
            time_horizon_obst: value(
                "time_horizon_obst",
                s.time_horizon_obst,
                d.time_horizon_obst,
            )?,
            max_speed: match s.max_speed {
                None => d.max_speed,
                Some(v) => self
                    .positive(&key("max_speed"), v)
                    .and_then(|v| self.speed(&key("max_speed"), v))?,
            },
            tracking_time: s
                .tracking_time
                .map(|t| self.tracking_time(&key("tracking_time"), t, dt))
                .transpose()?,
            circle_cones: self.obstacle_form(
                &key("circle_obstacles"),
                s.circle_obstacles.as_deref(),
                "cone",
                "\"cone\" (the truncated velocity obstacle of the circle)",
            )?,
            polygon_edges: self.obstacle_form(
                &key("polygon_obstacles"),
                s.polygon_obstacles.as_deref(),
                "edges",
                "\"edges\" (RVO2's half-plane per edge of the polygon)",
            )?,
        })
    }

    /// How ORCA treats a kind of obstacle: `true` for its RVO2 form `rvo2` (the default,
    /// described by `described`), `false` for `"half_plane"`.
    fn obstacle_form(
        &self,
        key: &str,
        value: Option<&str>,
        rvo2: &str,
        described: &str,
    ) -> Result<bool, ScenarioError> {
        match value {
            None => Ok(true),
            Some(v) if v == rvo2 => Ok(true),
            Some("half_plane") => Ok(false),
            Some(other) => Err(self.error(
                key,
                format!("{other:?}"),
                &format!(
                    "must be {described} or \"half_plane\" (the supporting half-plane at the closest point)"
                ),
            )),
        }
    }

    /// ORCA's tracking time: the force `m (v_new - v) / tau` changes the velocity by
    /// `dt / tau` of the difference in one step, so a `tau` below `dt` overshoots the new
    /// velocity (below `dt / 2` the overshoot grows every step).
    fn tracking_time(&self, key: &str, tau: f64, dt: f64) -> Result<f64, ScenarioError> {
        let tau = self.positive(key, tau)?;
        if tau < dt {
            return Err(self.error(
                key,
                tau,
                &format!(
                    "must be at least the step `simulation.dt` = {dt:?} s: a shorter time overshoots ORCA's new velocity within one step"
                ),
            ));
        }
        Ok(tau)
    }

    /// Checks `[controller.cbf]`: every value given must be positive; the others take
    /// the defaults of [`CbfParams`].
    fn cbf(&self, s: Option<&CbfSection>) -> Result<CbfParams, ScenarioError> {
        let d = CbfParams::default();
        let Some(s) = s else { return Ok(d) };
        let value = |key: &str, given: Option<f64>, default: f64| {
            given.map_or(Ok(default), |v| {
                self.positive(&format!("controller.cbf.{key}"), v)
            })
        };
        Ok(CbfParams {
            max_acceleration: value("max_acceleration", s.max_acceleration, d.max_acceleration)?,
            safety_distance: match s.safety_distance {
                None => d.safety_distance,
                Some(v) => self.length("controller.cbf.safety_distance", v)?,
            },
            gamma: value("gamma", s.gamma, d.gamma)?,
        })
    }
}
