//! The warnings `swarmsim run` prints and writes into `summary.json`: every warning of
//! `check` that needs no search over obstacle pairs, so it costs nothing for a large field.

use swarmsim_api::PotentialField;

use crate::scenario::Scenario;
use crate::scenario::numeric_limits::{ROUNDING_WARN_FRACTION, rounding_fraction, rounding_step};

use super::equilibrium::EquilibriumGap;
use super::headon_clearance::{HeadOnClearance, headon_clearance};
use super::noise_check::noise_check;
use super::theory_params::TheoryParams;
use super::time_step_stiffness::LocalStiffness;
use crate::model::{CheckWarning, WarningKind};

/// The fastest entry any robot of the scenario can make into an obstacle's range: the
/// larger of every initial speed and `|v_des|` (velocity regulation never drives a robot
/// faster before it senses an obstacle).
pub fn default_entry_speed(scenario: &Scenario, params: &TheoryParams) -> f64 {
    scenario
        .robots
        .iter()
        .map(|robot| robot.velocity.length())
        .fold(params.speed, f64::max)
}

/// The run-time warnings of `scenario`: the time step against the local period at the
/// head-on clearance, the force law's gap floor, positions f64 resolves coarsely, and
/// what noise and latency do to the head-on clearance.
pub fn run_warnings(scenario: &Scenario) -> Vec<CheckWarning> {
    let params = TheoryParams::of(scenario);
    let headon = headon_clearance(&params, default_entry_speed(scenario, &params));
    let mut warnings = Vec::new();
    if !headon.collides
        && let Some(w) =
            LocalStiffness::at(&params, headon.min_gap, scenario.dt).warning(scenario.dt)
    {
        warnings.push(w);
    }
    warnings.extend(repulsion_floor_warning(&params, &headon));
    warnings.extend(rounding_warning(scenario));
    if let Some((_, noise_warnings)) = noise_check(scenario, &params, &headon) {
        warnings.extend(noise_warnings);
    }
    warnings
}

/// A warning when the gaps a robot reaches (the equilibrium gap, the head-on clearance)
/// lie below the field's gap floor, `dc` times [`PotentialField::GAP_FLOOR_FRACTION`]:
/// there the repulsion stops growing and the force law no longer means what the paper
/// says. It happens for sensing ranges of about 1e4 m and more with the paper's gains.
pub fn repulsion_floor_warning(
    params: &TheoryParams,
    headon: &HeadOnClearance,
) -> Option<CheckWarning> {
    let dc = params.sensing_range();
    let floor = dc * PotentialField::GAP_FLOOR_FRACTION;
    let delta_e = EquilibriumGap::of(params).delta_e;
    let reached = if headon.collides {
        delta_e
    } else {
        headon.min_gap.min(delta_e)
    };
    // A NaN gap warns too.
    (reached.is_nan() || reached <= floor).then(|| {
        CheckWarning::new(
            WarningKind::FlooredRepulsion,
            format!(
                "sensing_range = {dc} m puts the force law's gap floor (dc x {} = {floor:.4e} m) above the gaps a robot reaches (delta_e = {delta_e:.4e} m, head-on clearance {}): closer than the floor the repulsion stops growing, so the law loses its meaning; use a smaller sensing range",
                PotentialField::GAP_FLOOR_FRACTION,
                if headon.collides {
                    "none: the robot collides".to_string()
                } else {
                    format!("{:.4e} m", headon.min_gap)
                }
            ),
        )
    })
}

/// A warning when robots start so far from the origin that f64 resolves their positions
/// to more than [`ROUNDING_WARN_FRACTION`] of one step's travel (the loader rejects
/// beyond `ROUNDING_REJECT_FRACTION`).
pub fn rounding_warning(scenario: &Scenario) -> Option<CheckWarning> {
    let speed = scenario
        .robots
        .iter()
        .map(|r| r.velocity.length())
        .fold(scenario.controller.v_des.length(), f64::max);
    let step = speed * scenario.dt;
    let coordinate = scenario
        .robots
        .iter()
        .map(|r| r.position.abs().max_element())
        .fold(0.0, f64::max);
    let fraction = rounding_fraction(coordinate, step)?;
    (fraction > ROUNDING_WARN_FRACTION).then(|| {
        CheckWarning::new(
            WarningKind::PositionRounding,
            format!(
                "robots start up to {coordinate:e} m from the origin, where f64 resolves positions only to {:.3e} m, {fraction:.3e} of one step's travel |v| dt = {step:.3e} m (more than {ROUNDING_WARN_FRACTION}): paths there carry rounding error of that order every step; move the scenario nearer the origin",
                rounding_step(coordinate)
            ),
        )
    })
}
