//! The robot models' arithmetic: the velocity form of a force command, the force that
//! makes a body track a velocity, and the differential drive's hand point and wheels.
//! Pure functions; `drive_systems.rs` applies them to the robots.

use glam::DVec2;
use swarmsim_api::{DifferentialDrive, DriveState};

/// The velocity command of a velocity-input robot whose controllers asked for `force`.
///
/// A force term `F` is the acceleration `u = F / m`; with `u = g (v* - v) + w` the
/// robot's velocity relaxes to `v + u / g`, so that is the command, `gain` being the law's
/// `g` (`VelocityGain`). For the paper's law (`g = k`) it is
/// `v_des - (k_R / k) phi'(delta*) e_d*`, independent of the measured velocity `v`.
/// The command is capped at `max_speed`.
pub fn velocity_command(
    measured_velocity: DVec2,
    force: DVec2,
    mass: f64,
    gain: f64,
    max_speed: Option<f64>,
) -> DVec2 {
    let v = measured_velocity + force / (mass * gain);
    match max_speed {
        Some(s) => v.clamp_length_max(s),
        None => v,
    }
}

/// The body force that brings `velocity` to `target` in one step of `dt`,
/// `m (target - v) / dt`, saturated at `max_force` (the robot's drive cannot push harder,
/// so a blocked robot presses on what blocks it with at most that force).
pub fn tracking_force(
    target: DVec2,
    velocity: DVec2,
    mass: f64,
    dt: f64,
    max_force: Option<f64>,
) -> DVec2 {
    let f = (target - velocity) * (mass / dt);
    match max_force {
        Some(m) => f.clamp_length_max(m),
        None => f,
    }
}

/// `(sin heading, cos heading)`, as every differential-drive computation takes them.
///
/// `libm`'s `sincos` is the same Rust code on every platform, where the platform's own
/// `sin_cos` may round differently from one C library to another, and it takes about two
/// thirds of the time (docs/performance.md). Within 1 ulp of the exact values.
pub fn heading_sin_cos(heading: f64) -> (f64, f64) {
    libm::sincos(heading)
}

/// Forward speed `v` and turn rate `omega` that move the hand point
/// `p = q + l (cos theta, sin theta)` at `hand_velocity`: `v = e . v_p`,
/// `omega = (e_perp . v_p) / l` with `e = (cos theta, sin theta)`.
pub fn hand_point_command(heading: f64, hand_velocity: DVec2, look_ahead: f64) -> (f64, f64) {
    hand_point_command_at(heading_sin_cos(heading), hand_velocity, look_ahead)
}

/// [`hand_point_command`] from the heading's `(sin theta, cos theta)`, for a caller that
/// has them already.
pub fn hand_point_command_at(
    (s, c): (f64, f64),
    hand_velocity: DVec2,
    look_ahead: f64,
) -> (f64, f64) {
    let v = c * hand_velocity.x + s * hand_velocity.y;
    let omega = (-s * hand_velocity.x + c * hand_velocity.y) / look_ahead;
    (v, omega)
}

/// Left and right wheel speeds of forward speed `v` and turn rate `omega`:
/// `v -+ omega b / 2`.
pub fn wheel_speeds(v: f64, omega: f64, wheel_base: f64) -> (f64, f64) {
    let half = 0.5 * omega * wheel_base;
    (v - half, v + half)
}

/// Forward speed and turn rate of the wheel speeds `(left, right)`.
pub fn unicycle(left: f64, right: f64, wheel_base: f64) -> (f64, f64) {
    (0.5 * (left + right), (right - left) / wheel_base)
}

/// The wheel speeds actually driven, from the command `(left, right)` and the last
/// step's wheel speeds `previous`.
///
/// Both limits scale the pair by one factor rather than clip each wheel, so the ratio
/// of the wheels, and with it the radius of the turn, is kept: first the speed limit on
/// the command, then the acceleration limit on the change from `previous`.
pub fn limit_wheels(
    command: (f64, f64),
    previous: (f64, f64),
    drive: &DifferentialDrive,
    dt: f64,
) -> (f64, f64) {
    let (mut left, mut right) = command;
    if let Some(max) = drive.max_wheel_speed {
        let largest = left.abs().max(right.abs());
        if largest > max {
            let scale = max / largest;
            left *= scale;
            right *= scale;
        }
    }
    if let Some(max) = drive.max_wheel_acceleration {
        let (dl, dr) = (left - previous.0, right - previous.1);
        let largest = dl.abs().max(dr.abs());
        let step = max * dt;
        if largest > step {
            let scale = step / largest;
            left = previous.0 + dl * scale;
            right = previous.1 + dr * scale;
        }
    }
    (left, right)
}

/// What one step of a differential drive turns its wheel command into.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelStep {
    /// The body force along the heading at the end of the step.
    pub force: DVec2,
    /// That heading (rad), the one the heading pass then sets by the same arithmetic.
    pub heading: f64,
    /// Its `(sin, cos)`.
    pub heading_trig: (f64, f64),
}

/// One step of a differential drive from its wheel command: the wheels within their
/// limits (kept in `state` with the turn rate they give), then the force that moves the
/// body along the heading it has at the end of the step, so that its velocity has no
/// sideways part then. The pipeline's drive pass and the reference integrator share its
/// two halves, [`turn_wheels`] and [`wheel_force`].
pub fn drive_wheels(
    state: &mut DriveState,
    command: (f64, f64),
    drive: &DifferentialDrive,
    velocity: DVec2,
    mass: f64,
    dt: f64,
    max_force: Option<f64>,
) -> WheelStep {
    let turn = turn_wheels(state, command, drive, dt);
    let heading_trig = heading_sin_cos(turn.heading);
    WheelStep {
        force: wheel_force(turn.forward, heading_trig, velocity, mass, dt, max_force),
        heading: turn.heading,
        heading_trig,
    }
}

/// The wheels' part of one step of a differential drive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WheelTurn {
    /// Forward speed of the wheels driven (m/s).
    pub forward: f64,
    /// The heading at the end of the step (rad).
    pub heading: f64,
}

/// The first half of [`drive_wheels`]: the wheels within their limits, kept in `state`
/// with the turn rate they give, and the forward speed and the heading at the end of the
/// step they make.
#[inline]
pub fn turn_wheels(
    state: &mut DriveState,
    command: (f64, f64),
    drive: &DifferentialDrive,
    dt: f64,
) -> WheelTurn {
    let previous = (state.left_wheel, state.right_wheel);
    let (left, right) = limit_wheels(command, previous, drive, dt);
    let (forward, omega) = unicycle(left, right, drive.wheel_base);
    state.left_wheel = left;
    state.right_wheel = right;
    state.turn_rate = omega;
    WheelTurn {
        forward,
        heading: wrap_angle(state.heading + omega * dt),
    }
}

/// The second half of [`drive_wheels`]: the force that moves the body at `forward` along
/// the heading of `(sin, cos)`.
#[inline]
pub fn wheel_force(
    forward: f64,
    (s, c): (f64, f64),
    velocity: DVec2,
    mass: f64,
    dt: f64,
    max_force: Option<f64>,
) -> DVec2 {
    tracking_force(forward * DVec2::new(c, s), velocity, mass, dt, max_force)
}

/// `angle` wrapped into `[-pi, pi)`.
pub fn wrap_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let shifted = angle + PI;
    // A heading that stays in range, the usual case, skips the division of `rem_euclid`;
    // `rem_euclid` returns such a value unchanged, so the result is the same bits.
    if (0.0..TAU).contains(&shifted) {
        shifted - PI
    } else {
        shifted.rem_euclid(TAU) - PI
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive() -> DifferentialDrive {
        DifferentialDrive {
            wheel_base: 0.1,
            max_wheel_speed: Some(0.2),
            max_wheel_acceleration: None,
            look_ahead: 0.05,
        }
    }

    #[test]
    fn the_velocity_form_of_the_paper_law_does_not_depend_on_the_measured_velocity() {
        let (k, m, v_des, w) = (2.0, 0.5, DVec2::new(0.1, 0.0), DVec2::new(0.0, 0.3));
        for v in [DVec2::ZERO, DVec2::new(0.4, -0.2)] {
            let force = m * (-k * (v - v_des) + w);
            let cmd = velocity_command(v, force, m, k, None);
            assert!((cmd - (v_des + w / k)).length() < 1e-15);
        }
    }

    #[test]
    fn the_hand_point_moves_at_the_command() {
        let heading = 0.7;
        let v_p = DVec2::new(-0.03, 0.08);
        let (v, omega) = hand_point_command(heading, v_p, 0.05);
        let e = DVec2::new(heading.cos(), heading.sin());
        let hand = v * e + 0.05 * omega * e.perp();
        assert!((hand - v_p).length() < 1e-15);
    }

    #[test]
    fn wheel_limits_keep_the_turn_radius() {
        let (l, r) = limit_wheels((0.1, 0.4), (0.0, 0.0), &drive(), 0.01);
        assert_eq!(r, 0.2);
        assert!((l - 0.05).abs() < 1e-15);
        let mut ramp = drive();
        ramp.max_wheel_acceleration = Some(1.0);
        let (l, r) = limit_wheels((0.1, 0.2), (0.0, 0.0), &ramp, 0.01);
        assert!((r - 0.01).abs() < 1e-15 && (l - 0.005).abs() < 1e-15);
        // Back and forth through (v, omega), to rounding.
        let (back_l, back_r) = wheel_speeds(unicycle(l, r, 0.1).0, unicycle(l, r, 0.1).1, 0.1);
        assert!((back_l - l).abs() < 1e-15 && (back_r - r).abs() < 1e-15);
    }

    #[test]
    fn angles_wrap_into_the_half_open_interval() {
        use std::f64::consts::PI;
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert_eq!(wrap_angle(PI), -PI);
        assert_eq!(wrap_angle(0.25), 0.25);
    }
}
