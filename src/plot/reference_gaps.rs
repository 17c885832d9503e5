//! Reference lines for the gap figure: the equilibrium gap `delta_e` (Eq. 5 as
//! corrected in ERRATA item 2) and the head-on clearance (ERRATA item 4), both from the
//! theory check.

use crate::scenario::Scenario;
use crate::theory::{TheoryParams, headon_clearance};

/// A horizontal line on the gap figure.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceGap {
    /// Legend text.
    pub label: String,
    /// The gap (m).
    pub gap: f64,
}

/// The reference gaps a scenario's controller implies.
///
/// `delta_e` is where repulsion balances velocity regulation head-on
/// ([`swarmsim_api::PotentialField::equilibrium_gap`]): a robot that stops in front of
/// an obstacle sits there. The head-on clearance is the smallest gap of a robot that
/// enters the sensing range heading straight at an obstacle, at the fastest speed any
/// robot of the scenario can enter with (the larger of `|v_des|` and every initial
/// speed), as `swarmsim check` reports it. Both need a nonzero desired velocity.
pub fn reference_gaps(scenario: &Scenario) -> Vec<ReferenceGap> {
    let c = &scenario.controller;
    let speed = c.v_des.length();
    let mut gaps = Vec::new();
    if speed <= 0.0 || c.k_r <= 0.0 {
        return gaps;
    }
    let delta_e = scenario
        .potential_field()
        .equilibrium_gap(c.k, c.k_r, speed);
    gaps.push(ReferenceGap {
        label: format!("δe = {delta_e:.4} m (equilibrium gap)"),
        gap: delta_e,
    });
    let v0 = scenario
        .robots
        .iter()
        .map(|r| r.velocity.length())
        .fold(speed, f64::max);
    let headon = headon_clearance(&TheoryParams::of(scenario), v0);
    gaps.push(ReferenceGap {
        label: if headon.collides {
            format!("head-on entry at {v0:.3} m/s reaches the obstacle")
        } else {
            format!(
                "head-on clearance = {:.4} m (entry at {v0:.3} m/s)",
                headon.min_gap
            )
        },
        gap: headon.min_gap,
    });
    gaps
}
