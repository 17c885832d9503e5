//! The local stiffness of the field near the head-on clearance and the time step it
//! allows.

use serde::Serialize;

use super::theory_params::TheoryParams;
use crate::model::{CheckWarning, WarningKind};

/// The largest time step, as a fraction of the local period, before `check` warns.
///
/// Semi-implicit Euler is stable up to `omega dt = 2`, but the simulated clearance
/// drifts from Eq. (26) long before that: for the paper's gains at `v0 = 0.5` m/s
/// (clearance 0.0888 m, period 2.36 s) the simulator's minimum gap is 1.3 mm too large
/// at `dt = 0.01` s (0.0042 of the period) and 14 mm too large at `dt = 0.1` s (0.042).
/// The error is first order in `dt`; at 1/100 of a period it is about 3.5% of the
/// clearance there.
pub const MAX_STEP_FRACTION_OF_PERIOD: f64 = 1.0 / 100.0;

/// The linearised oscillation of the gap about a given gap: `delta'' = -k_R phi''(delta)
/// (delta - delta_0) + ...`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LocalStiffness {
    /// The gap where it is evaluated (m).
    pub gap: f64,
    /// `omega = sqrt(k_R phi''(gap))` (rad/s).
    pub omega: f64,
    /// `2 pi / omega` (s).
    pub period: f64,
    /// `dt / period`.
    pub dt_fraction: f64,
}

impl LocalStiffness {
    /// The stiffness at `gap` for a run with step `dt`.
    pub fn at(params: &TheoryParams, gap: f64, dt: f64) -> Self {
        let omega = (params.k_r * params.field.curvature(gap)).max(0.0).sqrt();
        let period = std::f64::consts::TAU / omega;
        Self {
            gap,
            omega,
            period,
            dt_fraction: dt / period,
        }
    }

    /// A warning when `dt` exceeds [`MAX_STEP_FRACTION_OF_PERIOD`] of the period.
    pub fn warning(&self, dt: f64) -> Option<CheckWarning> {
        (self.dt_fraction > MAX_STEP_FRACTION_OF_PERIOD).then(|| {
            CheckWarning::new(
                WarningKind::StiffTimeStep,
                format!(
                    "dt = {dt} s is {:.3} of the local period {:.4} s at the head-on clearance {:.4} m (omega = sqrt(k_R phi'') = {:.3} rad/s); keep it below {MAX_STEP_FRACTION_OF_PERIOD} (dt <= {:.2e} s)",
                    self.dt_fraction,
                    self.period,
                    self.gap,
                    self.omega,
                    MAX_STEP_FRACTION_OF_PERIOD * self.period
                ),
            )
        })
    }
}
