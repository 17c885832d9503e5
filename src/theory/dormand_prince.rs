//! The Dormand-Prince 5(4) Runge-Kutta pair with adaptive steps, and location of the
//! first time a scalar event function of the state changes sign.

use crate::geometry::bracketed_root;

/// Error control of [`integrate_until`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative error allowed per step.
    pub relative: f64,
    /// Absolute error allowed per step.
    pub absolute: f64,
    /// Largest time integrated before giving up (s).
    pub max_time: f64,
}

/// A scalar function of the state whose sign change from negative to non-negative
/// stops [`integrate_until`].
pub type Event<'a, const N: usize> = &'a dyn Fn(&[f64; N]) -> f64;

/// Where an integration stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop<const N: usize> {
    /// Time (s).
    pub time: f64,
    /// State at `time`.
    pub state: [f64; N],
    /// Index of the event that fired, `None` when `max_time` was reached.
    pub event: Option<usize>,
    /// Accepted steps.
    pub steps: usize,
}

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus the embedded fourth-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// One Dormand-Prince step of size `h` from `y` at `t`: the fifth-order result and the
/// error estimate (difference to the embedded fourth-order result).
pub fn step<const N: usize>(
    f: &impl Fn(f64, &[f64; N]) -> [f64; N],
    t: f64,
    y: &[f64; N],
    h: f64,
) -> ([f64; N], [f64; N]) {
    let mut k = [[0.0; N]; 7];
    k[0] = f(t, y);
    for s in 1..7 {
        let mut ys = *y;
        for (j, kj) in k.iter().enumerate().take(s) {
            for i in 0..N {
                ys[i] += h * A[s][j] * kj[i];
            }
        }
        k[s] = f(t + C[s] * h, &ys);
    }
    // The seventh stage is evaluated at the fifth-order solution (FSAL), so the last row
    // of A holds the fifth-order weights.
    let mut y5 = *y;
    let mut err = [0.0; N];
    for i in 0..N {
        for s in 0..6 {
            y5[i] += h * A[6][s] * k[s][i];
        }
        for s in 0..7 {
            err[i] += h * E[s] * k[s][i];
        }
    }
    (y5, err)
}

/// Integrates `y' = f(t, y)` from `(t0, y0)` with adaptive steps until one of `events`
/// changes sign from strictly negative to non-negative, and returns the state there.
///
/// An event that is not negative at the start of a step cannot fire in it, so an event
/// that starts at zero fires only after it has gone negative. The crossing is located to
/// `time_tolerance` by root finding on the size of a single step from the last accepted
/// state; a step no longer than an accepted one is at least as accurate.
pub fn integrate_until<const N: usize>(
    f: impl Fn(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y0: [f64; N],
    tolerances: Tolerances,
    events: &[Event<'_, N>],
    time_tolerance: f64,
) -> Stop<N> {
    let (mut t, mut y) = (t0, y0);
    let mut h = 1e-3;
    let mut steps = 0;
    while t - t0 < tolerances.max_time {
        let (next, err) = step(&f, t, &y, h);
        let norm = (0..N)
            .map(|i| {
                err[i].abs()
                    / (tolerances.absolute + tolerances.relative * y[i].abs().max(next[i].abs()))
            })
            .fold(0.0, f64::max);
        if norm > 1.0 {
            h *= (0.9 * norm.powf(-0.2)).max(0.2);
            continue;
        }
        for (index, event) in events.iter().enumerate() {
            if event(&y) < 0.0 && event(&next) >= 0.0 {
                let g = |tau: f64| event(&step(&f, t, &y, tau).0);
                let tau = bracketed_root(g, 0.0, h, event(&y), event(&next), time_tolerance);
                return Stop {
                    time: t + tau,
                    state: step(&f, t, &y, tau).0,
                    event: Some(index),
                    steps: steps + 1,
                };
            }
        }
        t += h;
        y = next;
        steps += 1;
        h *= if norm == 0.0 {
            5.0
        } else {
            (0.9 * norm.powf(-0.2)).clamp(0.2, 5.0)
        };
    }
    Stop {
        time: t,
        state: y,
        event: None,
        steps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `x'' + 2 z w x' + w^2 x = 0`, `x(0) = 1`, `x'(0) = -v`: underdamped, closed form.
    fn damped_oscillator(z: f64, w: f64, v: f64, t: f64) -> [f64; 2] {
        let wd = w * (1.0 - z * z).sqrt();
        let c2 = (-v + z * w) / wd;
        let e = (-z * w * t).exp();
        let (s, c) = (wd * t).sin_cos();
        let x = e * (c + c2 * s);
        let dx = e * (-z * w * (c + c2 * s) + (-wd * s + c2 * wd * c));
        [x, dx]
    }

    #[test]
    fn fifth_order_step_matches_the_closed_form() {
        let (z, w) = (0.2, 3.0);
        let f = |_t: f64, y: &[f64; 2]| [y[1], -2.0 * z * w * y[1] - w * w * y[0]];
        let mut errors = Vec::new();
        for h in [0.1, 0.05] {
            let (y, _) = step(&f, 0.0, &[1.0, -0.5], h);
            let exact = damped_oscillator(z, w, 0.5, h);
            errors.push((y[0] - exact[0]).abs());
        }
        // Local error of a fifth-order method scales as h^6.
        let order = (errors[0] / errors[1]).log2();
        assert!(order > 5.5, "observed local order {order}");
    }

    #[test]
    fn finds_the_first_minimum_of_a_damped_oscillator() {
        let (z, w, v) = (0.3, 2.0, 0.7);
        let f = |_t: f64, y: &[f64; 2]| [y[1], -2.0 * z * w * y[1] - w * w * y[0]];
        let velocity_turns = |y: &[f64; 2]| y[1];
        let stop = integrate_until(
            f,
            0.0,
            [1.0, -v],
            Tolerances {
                relative: 1e-12,
                absolute: 1e-12,
                max_time: 100.0,
            },
            &[&velocity_turns],
            1e-13,
        );
        assert_eq!(stop.event, Some(0));
        // x' = 0 where tan(wd t) = wd (c2 z w + v) ... solved here by dense sampling of
        // the closed form, which is independent of the integrator.
        let mut t_min = 0.0;
        let mut x_min = f64::INFINITY;
        let mut t = 0.0;
        while t < 3.0 {
            let x = damped_oscillator(z, w, v, t)[0];
            if x < x_min {
                x_min = x;
                t_min = t;
            }
            t += 1e-5;
        }
        assert!((stop.time - t_min).abs() < 2e-5, "{} vs {t_min}", stop.time);
        assert!(
            (stop.state[0] - x_min).abs() < 1e-9,
            "{} vs {x_min}",
            stop.state[0]
        );
        let exact = damped_oscillator(z, w, v, stop.time);
        assert!((stop.state[0] - exact[0]).abs() < 1e-10);
        assert!(stop.state[1].abs() < 1e-10);
    }
}
