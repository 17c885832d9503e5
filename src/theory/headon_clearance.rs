//! The head-on clearance: the smallest gap of Eq. (26),
//! `delta'' + k delta' + k_R phi'(delta) + k v = 0`, for a robot entering the sensing
//! range at speed `v0` (ERRATA item 4), integrated with adaptive Dormand-Prince steps.

use serde::Serialize;

use super::dormand_prince::{Tolerances, integrate_until};
use super::theory_params::TheoryParams;

/// Relative and absolute step tolerance of the reported integration.
pub const HEADON_TOLERANCE: f64 = 1e-12;

/// The looser tolerance of the second integration that estimates the error.
pub const HEADON_CHECK_TOLERANCE: f64 = 1e-9;

/// A turn-back this close to `delta_e` (m) is the creeping approach into the saddle.
const SADDLE_TOLERANCE: f64 = 1e-9;

/// Time resolution (s) to which the minimum and a collision are located.
const EVENT_TIME_TOLERANCE: f64 = 1e-12;

/// What Eq. (26) says about a head-on entry.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct HeadOnClearance {
    /// Speed at which the robot enters the sensing range, heading at the obstacle (m/s).
    pub v0: f64,
    /// Smallest gap reached (m); 0 when the robot reaches the obstacle.
    pub min_gap: f64,
    /// Time from entering the range to the smallest gap, or to the impact (s).
    pub time: f64,
    /// The robot reaches the obstacle: the sensing range does not cover its stopping
    /// distance under this force law.
    pub collides: bool,
    /// Approach speed at impact (m/s), when it collides.
    pub impact_speed: Option<f64>,
    /// The approach never turns back and creeps into the saddle at `delta_e`, the
    /// infimum (overdamped case).
    pub approaches_saddle: bool,
    /// `|min_gap|` difference to an integration at [`HEADON_CHECK_TOLERANCE`], a bound
    /// on the error of the reported value since the reported one is far tighter (m).
    pub error_estimate: f64,
}

/// Integrates Eq. (26) from `delta = dc`, `delta' = -v0`.
///
/// The repulsion is the field's own slope, floor included, so a robot that gets closer
/// than the floor meets the same capped force as in the simulator.
pub fn headon_clearance(params: &TheoryParams, v0: f64) -> HeadOnClearance {
    headon_clearance_under_range_error(params, v0, 0.0)
}

/// [`headon_clearance`] for a robot whose sensor reports every gap `range_error` (m)
/// too large: the repulsion acts as at `delta + range_error`, and the robot enters the
/// range when the reported gap is `dc`, at the true gap `dc - range_error`. The true gap
/// is reported; a positive error is the worst case of a bounded one.
pub fn headon_clearance_under_range_error(
    params: &TheoryParams,
    v0: f64,
    range_error: f64,
) -> HeadOnClearance {
    let fine = integrate(params, v0, HEADON_TOLERANCE, range_error);
    let coarse = integrate(params, v0, HEADON_CHECK_TOLERANCE, range_error);
    HeadOnClearance {
        error_estimate: (fine.min_gap - coarse.min_gap).abs(),
        ..fine
    }
}

fn integrate(params: &TheoryParams, v0: f64, tolerance: f64, range_error: f64) -> HeadOnClearance {
    let dc = params.sensing_range();
    let (k, kv) = (params.k, params.k * params.speed);
    let mut result = HeadOnClearance {
        v0,
        min_gap: dc,
        time: 0.0,
        collides: false,
        impact_speed: None,
        approaches_saddle: false,
        error_estimate: 0.0,
    };
    if v0 <= 0.0 && kv <= 0.0 {
        return result;
    }
    let delta_e = params
        .field
        .equilibrium_gap(params.k, params.k_r, params.speed);
    // The slowest mode of the linearisation at delta_e bounds how long an approach that
    // never turns back can take to settle; 60 of its time constants leave e^-60.
    let omega2 = params.k_r * params.field.curvature(delta_e);
    let slow_rate = 0.5 * k - (0.25 * k * k - omega2).max(0.0).sqrt();
    let max_time = 60.0 / slow_rate.max(1e-3 * k);
    let rhs = |_t: f64, y: &[f64; 2]| {
        [
            y[1],
            -k * y[1] - params.k_r * params.field.slope(y[0] + range_error) - kv,
        ]
    };
    let turns_back = |y: &[f64; 2]| y[1];
    let reaches_obstacle = |y: &[f64; 2]| -y[0];
    let stop = integrate_until(
        rhs,
        0.0,
        [dc - range_error, -v0],
        Tolerances {
            relative: tolerance,
            absolute: tolerance,
            max_time,
        },
        &[&turns_back, &reaches_obstacle],
        EVENT_TIME_TOLERANCE,
    );
    result.time = stop.time;
    match stop.event {
        Some(0) => {
            result.min_gap = stop.state[0];
            // Rounding can turn a creeping approach back a hair above delta_e.
            result.approaches_saddle = (result.min_gap - delta_e).abs() < SADDLE_TOLERANCE;
        }
        Some(_) => {
            result.min_gap = 0.0;
            result.collides = true;
            result.impact_speed = Some(-stop.state[1]);
        }
        None => {
            result.min_gap = delta_e.min(stop.state[0]);
            result.approaches_saddle = true;
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;
    use swarmsim_api::{ForceLaw, PotentialField};

    fn paper(law: ForceLaw) -> TheoryParams {
        TheoryParams {
            k: 1.0,
            k_r: 0.05,
            field: PotentialField::new(0.4, 0.5, law),
            speed: 0.1,
            radius: 0.1,
        }
    }

    /// Fixed-step classical RK4 on Eq. (26), the independent reference: returns the
    /// smallest gap over the steps, refined by a parabola through the three samples
    /// around it.
    fn rk4_min_gap(params: &TheoryParams, v0: f64, h: f64) -> f64 {
        let (k, kv) = (params.k, params.k * params.speed);
        let f = |y: [f64; 2]| [y[1], -k * y[1] - params.k_r * params.field.slope(y[0]) - kv];
        let mut y = [params.sensing_range(), -v0];
        let mut history = vec![y[0]];
        loop {
            let k1 = f(y);
            let k2 = f([y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]]);
            let k3 = f([y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]]);
            let k4 = f([y[0] + h * k3[0], y[1] + h * k3[1]]);
            for i in 0..2 {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            history.push(y[0]);
            let n = history.len();
            if n >= 3 && history[n - 1] > history[n - 2] {
                let (a, b, c) = (history[n - 3], history[n - 2], history[n - 1]);
                // Vertex of the parabola through three equally spaced samples.
                return b - (c - a).powi(2) / (8.0 * (a - 2.0 * b + c));
            }
        }
    }

    #[test]
    fn paper_gains_match_the_errata_clearances() {
        let params = paper(ForceLaw::Gradient);
        for (v0, expected) in [(0.1, 0.187), (0.3, 0.154), (0.5, 0.089)] {
            let c = headon_clearance(&params, v0);
            assert!(!c.collides);
            assert!(
                (c.min_gap - expected).abs() < 5e-4,
                "v0 {v0}: {}",
                c.min_gap
            );
            assert!(c.error_estimate < 1e-6, "{c:?}");
        }
    }

    #[test]
    fn adaptive_result_agrees_with_fine_fixed_step_rk4() {
        // RK4's global error is O(h^4): h = 1e-3 s leaves far below 1e-9 m on this
        // smooth problem, so the difference measures the adaptive integrator's error.
        for law in [ForceLaw::Gradient, ForceLaw::AsPrinted] {
            let params = paper(law);
            for v0 in [0.1, 0.3] {
                let adaptive = headon_clearance(&params, v0).min_gap;
                let reference = rk4_min_gap(&params, v0, 1e-3);
                let coarser = rk4_min_gap(&params, v0, 2e-3);
                assert!(
                    (reference - coarser).abs() < 1e-8,
                    "{law:?} {v0}: RK4 not converged"
                );
                assert!(
                    (adaptive - reference).abs() < 1e-8,
                    "{law:?} {v0}: {adaptive} vs {reference}"
                );
            }
        }
    }

    #[test]
    fn printed_law_lets_a_fast_robot_hit_the_obstacle() {
        let c = headon_clearance(&paper(ForceLaw::AsPrinted), 0.5);
        assert!(c.collides, "{c:?}");
        assert_eq!(c.min_gap, 0.0);
        assert!(c.impact_speed.unwrap() > 0.0);
    }

    #[test]
    fn overdamped_approach_creeps_into_the_saddle() {
        let mut params = paper(ForceLaw::Gradient);
        params.k = 20.0;
        params.speed = 0.01;
        let c = headon_clearance(&params, 0.0);
        let delta_e = params
            .field
            .equilibrium_gap(params.k, params.k_r, params.speed);
        assert!(c.approaches_saddle, "{c:?}");
        assert!((c.min_gap - delta_e).abs() < 1e-9);
    }
}
