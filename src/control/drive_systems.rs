//! The systems that turn every non-default robot's accumulated force into the body force
//! of its kinematics (`ActuateSystems::Limit`), and integrate differential-drive headings
//! after the engine step (`StepSystems::Writeback`).

use bevy_ecs::prelude::{Component, Query, Res};
use glam::DVec2;
use swarmsim_api::for_each_robot;
use swarmsim_api::{
    DriveState, ForceAccumulator, Kinematics, KinematicsModel, Percept, RobotDisk, SimClock,
    WheelCommand,
};

use super::control_systems::{GroupControl, PaperControl};
use super::robot_drive::{
    hand_point_command_at, limit_wheels, tracking_force, unicycle, velocity_command, wheel_speeds,
    wrap_angle,
};
use super::velocity_gain::VelocityGain;

/// The sine and cosine of a differential drive's heading, kept from the step before.
///
/// `drive_robots` takes them of the heading the robot will have after the step, the one
/// `turn_robots` then sets by the same arithmetic; the next step's hand point reads them
/// instead of taking `sin_cos` again. They are used only while `heading` is the robot's
/// heading bit for bit, so a heading set otherwise (a resumed run, whose cache starts
/// empty, or a plugin) is taken afresh: the result is the same either way.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct HeadingTrig {
    /// The heading the values are of (rad); NaN when there are none yet.
    pub heading: f64,
    /// `sin heading`.
    pub sin: f64,
    /// `cos heading`.
    pub cos: f64,
}

impl HeadingTrig {
    /// No values yet.
    pub const EMPTY: Self = Self {
        heading: f64::NAN,
        sin: 0.0,
        cos: 1.0,
    };

    /// `(sin, cos)` of `heading`, from the kept values when they are of it.
    fn of(&self, heading: f64) -> (f64, f64) {
        if self.heading.to_bits() == heading.to_bits() {
            (self.sin, self.cos)
        } else {
            heading.sin_cos()
        }
    }
}

/// What `drive_robots` reads and writes of each robot.
type DrivenRobot<'a> = (
    &'a KinematicsModel,
    &'a RobotDisk,
    &'a Percept,
    &'a Kinematics,
    &'a mut ForceAccumulator,
    Option<(&'a mut DriveState, Option<&'a mut HeadingTrig>)>,
    Option<&'a WheelCommand>,
);

/// Replaces the accumulated force of every robot with a [`KinematicsModel`] by the force
/// its body is driven with: the force itself, limited, for a double integrator; the
/// force tracking the velocity command for a single integrator; the force tracking the
/// wheels' motion along the new heading, without lateral velocity, for a differential
/// drive (docs/robot_models.md). Each robot is driven with its own mass and, when robots
/// form several groups ([`GroupControl`]), its group's `k` and limits; the velocity form
/// reads the force with the law's [`VelocityGain`].
pub fn drive_robots(
    control: Res<PaperControl>,
    gain: Res<VelocityGain>,
    groups: Option<Res<GroupControl>>,
    clock: Res<SimClock>,
    mut robots: Query<DrivenRobot>,
) {
    let dt = clock.dt;
    let gain = *gain;
    let shared = *control;
    let groups = groups.as_deref().map(|g| &g.0[..]);
    for_each_robot!(robots, |(
        kinematics,
        disk,
        percept,
        body,
        mut force,
        state,
        wheels,
    )| {
        let mass = disk.mass;
        let control = groups.map_or(&shared, |g| &g[disk.group as usize]);
        let (g, limits) = (gain.gain(control.controller.k), control.limits);
        match kinematics {
            KinematicsModel::DoubleIntegrator => {
                force.force = limits.apply(force.force, body.velocity, mass, dt);
            }
            KinematicsModel::SingleIntegrator => {
                let command =
                    velocity_command(percept.velocity, force.force, mass, g, limits.max_speed);
                force.force = tracking_force(command, body.velocity, mass, dt, limits.max_force);
            }
            KinematicsModel::DifferentialDrive(drive) => {
                let Some((mut state, mut trig)) = state else {
                    return;
                };
                let command = match wheels {
                    Some(w) => (w.left, w.right),
                    None => {
                        let hand = velocity_command(
                            percept.velocity,
                            force.force,
                            mass,
                            g,
                            limits.max_speed,
                        );
                        let now = trig
                            .as_deref()
                            .map_or_else(|| state.heading.sin_cos(), |t| t.of(state.heading));
                        let (v, omega) = hand_point_command_at(now, hand, drive.look_ahead);
                        wheel_speeds(v, omega, drive.wheel_base)
                    }
                };
                let previous = (state.left_wheel, state.right_wheel);
                let (left, right) = limit_wheels(command, previous, drive, dt);
                let (v, omega) = unicycle(left, right, drive.wheel_base);
                state.left_wheel = left;
                state.right_wheel = right;
                state.turn_rate = omega;
                // The body moves along the heading it has at the end of the step, the one
                // `turn_robots` integrates, so its velocity has no sideways part then.
                let next = wrap_angle(state.heading + omega * dt);
                let (s, c) = next.sin_cos();
                if let Some(t) = trig.as_deref_mut() {
                    *t = HeadingTrig {
                        heading: next,
                        sin: s,
                        cos: c,
                    };
                }
                let target = v * DVec2::new(c, s);
                force.force = tracking_force(target, body.velocity, mass, dt, limits.max_force);
            }
        }
    });
}

/// Advances every differential-drive heading by its turn rate over the step just taken.
pub fn turn_robots(clock: Res<SimClock>, mut robots: Query<&mut DriveState>) {
    let dt = clock.dt;
    for_each_robot!(robots, |mut state| {
        state.heading = wrap_angle(state.heading + state.turn_rate * dt);
    });
}
