//! The report of `swarmsim check`: every guarantee's precondition evaluated for one
//! scenario, under the keys the JSON output promises.

use serde::Serialize;

use crate::scenario::Scenario;

use super::arena_check::ArenaCheck;
use super::equilibrium::EquilibriumGap;
use super::headon_clearance::{HeadOnClearance, headon_clearance};
use super::no_trap_bound::{geometric_delta_s, largest_admissible_p, theorem_delta_s};
use super::noise_check::{NoiseCheck, noise_check};
use super::obstacle_gaps::{GAP_TOLERANCE, GapMethod, closest_pair_where, gaps_within_where};
use super::run_warnings::{default_entry_speed, repulsion_floor_warning, rounding_warning};
use super::shape_regularity::shape_warnings;
use super::stopping_distance::stopping_warnings;
use super::theory_params::TheoryParams;
use super::time_step_stiffness::LocalStiffness;
use crate::model::{CheckWarning, WarningKind};

/// Theorem 5.1 for one pair of obstacles that a robot can sense at the same time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairBound {
    /// First obstacle (scenario order).
    pub a: u32,
    /// Second obstacle.
    pub b: u32,
    /// Boundary-to-boundary gap `g` (m).
    pub gap: f64,
    /// How `gap` was computed.
    pub method: GapMethod,
    /// `g/2 - r`, the smallest gap of a point equidistant from both (m).
    pub delta_s: f64,
    /// The largest `p` satisfying Eq. (49) at `delta_s`; null means no bound.
    pub p_max: Option<f64>,
    /// The scenario's `p` is below `p_max`.
    pub p_ok: bool,
}

/// Everything `swarmsim check` reports. Keys listed in the issue are stable.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CheckReport {
    /// Scenario name.
    pub scenario: String,
    /// `gradient` or `as-printed`.
    pub force_law: String,
    /// `[controller] law`; every quantity here is of the paper's law, whichever runs.
    #[serde(skip_serializing_if = "crate::scenario::ControllerLaw::is_paper")]
    pub law: crate::scenario::ControllerLaw,
    /// Velocity gain `k` (1/s).
    pub k: f64,
    /// Repulsion gain `k_R`.
    pub k_r: f64,
    /// Shape parameter `p`.
    pub p: f64,
    /// Sensing range `delta_c` (m).
    pub sensing_range: f64,
    /// Robot radius `r` (m).
    pub robot_radius: f64,
    /// Hand-point look-ahead `l` of a differential drive (m); null for holonomic robots.
    pub look_ahead: Option<f64>,
    /// The radius every bound below is computed at (m): `r`, or `r + l` for a
    /// differential drive (Assumption 2.4's `2 (r + l)`, `delta_s`, the head-on and
    /// equilibrium gaps of the disk around the hand point, which contains the body).
    pub safety_radius: f64,
    /// `|v_des|` (m/s).
    pub v_des: f64,
    /// Time step of the scenario (s).
    pub dt: f64,
    /// Eq. (5) corrected: `k |v_des| = -k_R phi'(delta_e)` under the scenario's law (m).
    pub delta_e: f64,
    /// Eq. (5) exactly as printed (m).
    pub delta_e_as_printed_eq5: f64,
    /// Smallest boundary-to-boundary gap between two obstacles (m); null with fewer
    /// than two obstacles.
    pub min_obstacle_gap: Option<f64>,
    /// The two obstacles at `min_obstacle_gap`.
    pub min_obstacle_gap_pair: Option<[u32; 2]>,
    /// Accuracy of gaps that are not closed form (m).
    pub gap_tolerance: f64,
    /// Assumption 2.4: `min_obstacle_gap > 2r` (true when there is no pair).
    pub assumption_2_4: bool,
    /// `delta_s = r`, where the paper's proof evaluates Eq. (49) (m).
    pub delta_s_theorem: f64,
    /// The largest `p` satisfying Eq. (49) at `delta_s = r`, with the scenario's law.
    pub p_max_theorem: Option<f64>,
    /// The scenario's `p` is below `p_max_theorem`.
    pub p_ok_theorem: bool,
    /// The smallest `g/2 - r` over the pairs in `obstacle_pairs` (m).
    pub delta_s_geometric: Option<f64>,
    /// The largest `p` satisfying Eq. (49) at every pair's `g/2 - r` (ERRATA item 3);
    /// null when no two obstacles can be sensed at once.
    pub p_max_geometric: Option<f64>,
    /// The scenario's `p` satisfies the geometry-aware bound of every pair.
    pub p_ok: bool,
    /// Every pair of obstacles closer than `2 (r + dc)`, so both can be sensed at once
    /// (two arena walls only in `arena`).
    pub obstacle_pairs: Vec<PairBound>,
    /// The arena's corners and facing walls; absent when the world is open.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub arena: Option<ArenaCheck>,
    /// Entry speed used for the head-on clearance (m/s).
    pub headon_v0: f64,
    /// Smallest gap on the head-on line, Eq. (26) integrated (m); 0 on collision.
    pub headon_min_gap: f64,
    /// The head-on robot reaches the obstacle.
    pub headon_collides: bool,
    /// Estimated error of `headon_min_gap` (m).
    pub headon_error_estimate: f64,
    /// Details of the head-on integration.
    pub headon: HeadOnClearance,
    /// Eq. (39): the largest repulsive force, `m k_R |phi'(headon_min_gap)|` (N); null
    /// when the head-on robot collides (no bound).
    pub max_repulsive_force: Option<f64>,
    /// The same per unit mass, the repulsive term of the control input (m/s^2).
    pub max_repulsive_acceleration: Option<f64>,
    /// Local stiffness at the head-on clearance; null on collision.
    pub stiffness: Option<LocalStiffness>,
    /// Keys of the preconditions that fail; `--strict` exits non-zero unless empty.
    pub preconditions_failed: Vec<&'static str>,
    /// What noise, the ray sensor and latency do to the head-on clearance; absent for
    /// the paper's exact robot.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub noise: Option<NoiseCheck>,
    /// Which guarantees hold with goals; absent without goals.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub goals: Option<super::goal_check::GoalCheck>,
    /// Everything worth a look.
    pub warnings: Vec<CheckWarning>,
    /// Each robot group's bounds, when the scenario has more than one group; the
    /// quantities above are then those of `[robot]` and `[controller]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub groups: Option<Vec<super::GroupCheck>>,
}

impl CheckReport {
    /// Evaluates `scenario`, with head-on entry speed `v0` or, by default, the largest
    /// of every robot's initial speed and `|v_des|`.
    ///
    /// Velocity regulation never drives a robot faster than the larger of its initial
    /// speed and `|v_des|` before it senses an obstacle, so the default is the fastest
    /// entry any robot of the scenario can make.
    pub fn for_scenario(scenario: &Scenario, v0: Option<f64>) -> Self {
        let params = TheoryParams::of(scenario);
        let r = params.radius;
        let dc = params.sensing_range();
        let p = params.p();
        let mut warnings = Vec::new();
        for (i, o) in scenario.obstacles.iter().enumerate() {
            warnings.extend(shape_warnings(i, o, r));
        }

        let equilibrium = EquilibriumGap::of(&params);

        let index = &scenario.obstacles;
        // Pairs of arena walls are reported in `arena`: they are one boundary, whose
        // corners are concave, not two convex obstacles.
        let first_wall = scenario.first_wall().map(|w| w as u32);
        let not_two_walls = |a: u32, b: u32| first_wall.is_none_or(|w| a < w || b < w);
        let arena = scenario.arena.zip(first_wall).map(|(arena, first)| {
            ArenaCheck::of(
                &arena,
                first,
                &params,
                scenario.controller.v_des,
                &mut warnings,
            )
        });
        let closest = closest_pair_where(index, 2.0 * (r + dc), &not_two_walls);
        let assumption_2_4 = closest.is_none_or(|c| c.gap > 2.0 * r);
        if let Some(c) = closest
            && !assumption_2_4
        {
            warnings.push(CheckWarning::new(
                WarningKind::Assumption24,
                format!(
                    "obstacles {} and {} are {:.6} m apart, not more than the robot's diameter {} m (Assumption 2.4)",
                    c.a,
                    c.b,
                    c.gap,
                    2.0 * r
                ),
            ));
        }

        let delta_s_theorem = theorem_delta_s(&params);
        let p_max_theorem = largest_admissible_p(&params, delta_s_theorem);
        let p_ok_theorem = p_max_theorem.is_none_or(|max| p < max);
        let obstacle_pairs: Vec<PairBound> =
            gaps_within_where(index, 2.0 * (r + dc), &not_two_walls)
                .into_iter()
                .map(|g| {
                    let delta_s = geometric_delta_s(&params, g.gap);
                    let p_max = largest_admissible_p(&params, delta_s);
                    PairBound {
                        a: g.a,
                        b: g.b,
                        gap: g.gap,
                        method: g.method,
                        delta_s,
                        p_max,
                        p_ok: p_max.is_none_or(|max| p < max),
                    }
                })
                .collect();
        let delta_s_geometric = obstacle_pairs
            .iter()
            .map(|b| b.delta_s)
            .min_by(f64::total_cmp);
        let p_max_geometric = obstacle_pairs
            .iter()
            .filter_map(|b| b.p_max)
            .min_by(f64::total_cmp);
        let p_ok = obstacle_pairs.iter().all(|b| b.p_ok)
            && arena.iter().flat_map(|a| &a.facing_walls).all(|f| f.p_ok);
        for b in obstacle_pairs.iter().filter(|b| !b.p_ok) {
            warnings.push(CheckWarning::new(
                WarningKind::NoTrapBound,
                format!(
                    "p = {p} is not below {:.4}, the largest p for which Eq. (49) holds between obstacles {} and {} (g = {:.4} m, delta_s = g/2 - r = {:.4} m): a robot may stop for good in front of their gap",
                    b.p_max.unwrap_or(0.0),
                    b.a,
                    b.b,
                    b.gap,
                    b.delta_s
                ),
            ));
        }

        let headon_v0 = v0.unwrap_or(default_entry_speed(scenario, &params));
        let headon = headon_clearance(&params, headon_v0);
        let max_repulsion = (!headon.collides).then(|| params.repulsion(headon.min_gap));
        let mass = scenario.robot_mass;
        warnings.extend(stopping_warnings(
            &headon,
            dc,
            mass,
            max_repulsion,
            scenario.controller.max_force,
        ));
        let stiffness =
            (!headon.collides).then(|| LocalStiffness::at(&params, headon.min_gap, scenario.dt));
        if let Some(w) = stiffness.and_then(|s| s.warning(scenario.dt)) {
            warnings.push(w);
        }
        warnings.extend(repulsion_floor_warning(&params, &headon));
        warnings.extend(rounding_warning(scenario));
        let noise = noise_check(scenario, &params, &headon).map(|(check, noise_warnings)| {
            warnings.extend(noise_warnings);
            check
        });
        if scenario.controller.avoid_robots && scenario.robots.len() > 1 {
            warnings.push(CheckWarning::new(
                WarningKind::RobotsAsObstacles,
                "robots sense each other as disk obstacles; those obstacles move, which the single-robot analysis of Sections 4 and 5 does not cover",
            ));
        }

        let goals = super::goal_check::goal_check(scenario).map(|(check, goal_warnings)| {
            warnings.extend(goal_warnings);
            check
        });
        let has = |kind: WarningKind| warnings.iter().any(|w| w.kind == kind);
        let mut preconditions_failed = Vec::new();
        for (failed, key) in [
            (has(WarningKind::NotStrictlyConvex), "strictly_convex"),
            (!assumption_2_4, "assumption_2_4"),
            (!p_ok, "p_ok"),
            (has(WarningKind::StoppingDistance), "stopping_distance"),
            (has(WarningKind::ForceSaturation), "max_repulsive_force"),
            (has(WarningKind::StiffTimeStep), "time_step"),
            (has(WarningKind::FlooredRepulsion), "repulsion_floor"),
            (has(WarningKind::PositionRounding), "position_resolution"),
            (has(WarningKind::ConcaveCorner), "convex_free_space"),
            (
                has(WarningKind::NoisyRange) || has(WarningKind::Latency),
                "noise_bounds",
            ),
        ] {
            if failed {
                preconditions_failed.push(key);
            }
        }

        Self {
            scenario: scenario.name.clone(),
            force_law: params.field.law.name().to_string(),
            law: scenario.controller.law,
            k: params.k,
            k_r: params.k_r,
            p,
            sensing_range: dc,
            robot_radius: scenario.robot_radius,
            look_ahead: super::theory_params::look_ahead(scenario),
            safety_radius: r,
            v_des: params.speed,
            dt: scenario.dt,
            delta_e: equilibrium.delta_e,
            delta_e_as_printed_eq5: equilibrium.delta_e_as_printed_eq5,
            min_obstacle_gap: closest.map(|c| c.gap),
            min_obstacle_gap_pair: closest.map(|c| [c.a, c.b]),
            gap_tolerance: GAP_TOLERANCE,
            assumption_2_4,
            delta_s_theorem,
            p_max_theorem,
            p_ok_theorem,
            delta_s_geometric,
            p_max_geometric,
            p_ok,
            obstacle_pairs,
            arena,
            headon_v0,
            headon_min_gap: headon.min_gap,
            headon_collides: headon.collides,
            headon_error_estimate: headon.error_estimate,
            headon,
            max_repulsive_force: max_repulsion.map(|a| mass * a),
            max_repulsive_acceleration: max_repulsion,
            stiffness,
            preconditions_failed,
            noise,
            goals,
            warnings,
            groups: super::group_checks(scenario, v0),
        }
    }
}
