//! The systems that turn every non-default robot's accumulated force into the body force
//! of its kinematics (`ActuateSystems::Limit`), and integrate differential-drive headings
//! after the engine step (`StepSystems::Writeback`).

use bevy_ecs::prelude::{Component, Query, Res, Without};
use swarmsim_api::for_each_robot;
use swarmsim_api::{
    DriveState, ForceAccumulator, Kinematics, KinematicsModel, Percept, RobotDisk, SimClock,
    WheelCommand,
};

use super::control_systems::{GroupControl, PaperControl};
use super::robot_drive::{
    drive_wheels, hand_point_command_at, heading_sin_cos, tracking_force, velocity_command,
    wheel_speeds, wrap_angle,
};
use super::velocity_gain::VelocityGain;

/// The sine and cosine of a differential drive's heading, kept from the step before.
///
/// `drive_wheeled_robots` takes them of the heading the robot will have after the step, the one
/// `turn_robots` then sets by the same arithmetic; the next step's hand point reads them
/// instead of taking [`heading_sin_cos`] again. They are used only while `heading` is the robot's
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
            heading_sin_cos(heading)
        }
    }
}

/// What `drive_robots` reads and writes of each holonomic robot with a model.
type HolonomicRobot<'a> = (
    &'a KinematicsModel,
    &'a RobotDisk,
    &'a Percept,
    &'a Kinematics,
    &'a mut ForceAccumulator,
);

/// What `drive_wheeled_robots` reads and writes of each differential drive.
type WheeledRobot<'a> = (
    &'a KinematicsModel,
    &'a RobotDisk,
    &'a Percept,
    &'a Kinematics,
    &'a mut ForceAccumulator,
    &'a mut DriveState,
    Option<&'a mut HeadingTrig>,
    Option<&'a WheelCommand>,
);

/// The `[controller]` law and limits of a robot's group, and its velocity-form gain.
fn control_of<'a>(
    shared: &'a PaperControl,
    groups: Option<&'a [PaperControl]>,
    gain: VelocityGain,
    disk: &RobotDisk,
) -> (f64, &'a PaperControl) {
    let control = groups.map_or(shared, |g| &g[disk.group as usize]);
    (gain.gain(control.controller.k), control)
}

/// Replaces the accumulated force of every holonomic robot with a [`KinematicsModel`]
/// (robots without one are double integrators limited by `saturate_forces`) by the force
/// its body is driven with: the force itself, limited, for a double integrator; the
/// force tracking the velocity command for a single integrator (docs/robot_models.md).
/// Each robot is driven with its own mass and, when robots form several groups
/// ([`GroupControl`]), its group's `k` and limits; the velocity form reads the force
/// with the law's [`VelocityGain`]. Differential drives, which carry a [`DriveState`],
/// are `drive_wheeled_robots`' work, so this pass fetches no wheel state.
pub fn drive_robots(
    control: Res<PaperControl>,
    gain: Res<VelocityGain>,
    groups: Option<Res<GroupControl>>,
    clock: Res<SimClock>,
    mut robots: Query<HolonomicRobot, Without<DriveState>>,
) {
    let dt = clock.dt;
    let gain = *gain;
    let shared = *control;
    let groups = groups.as_deref().map(|g| &g.0[..]);
    for_each_robot!(robots, |(kinematics, disk, percept, body, mut force)| {
        let mass = disk.mass;
        let (g, control) = control_of(&shared, groups, gain, disk);
        let limits = control.limits;
        match kinematics {
            KinematicsModel::DoubleIntegrator => {
                force.force = limits.apply(force.force, body.velocity, mass, dt);
            }
            KinematicsModel::SingleIntegrator => {
                let command =
                    velocity_command(percept.velocity, force.force, mass, g, limits.max_speed);
                force.force = tracking_force(command, body.velocity, mass, dt, limits.max_force);
            }
            // A drive without its wheel state has nothing to turn its force into; set-up
            // gives every drive one, so none is left here.
            KinematicsModel::DifferentialDrive(_) => {}
        }
    });
}

/// Replaces the accumulated force of every differential drive by the force tracking the
/// wheels' motion along its new heading, without lateral velocity (docs/robot_models.md):
/// the wheels a plugin commands ([`WheelCommand`]), else the hand point's command from
/// the velocity form of the force, both within the wheel limits. Mass, group and gain as
/// in [`drive_robots`].
pub fn drive_wheeled_robots(
    control: Res<PaperControl>,
    gain: Res<VelocityGain>,
    groups: Option<Res<GroupControl>>,
    clock: Res<SimClock>,
    mut robots: Query<WheeledRobot>,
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
        mut state,
        mut trig,
        wheels,
    )| {
        // A wheel state on a robot of another model (a plugin's) drives nothing.
        let KinematicsModel::DifferentialDrive(drive) = kinematics else {
            return;
        };
        let mass = disk.mass;
        let (g, control) = control_of(&shared, groups, gain, disk);
        let limits = control.limits;
        let command = match wheels {
            Some(w) => (w.left, w.right),
            None => {
                let hand =
                    velocity_command(percept.velocity, force.force, mass, g, limits.max_speed);
                let now = trig
                    .as_deref()
                    .map_or_else(|| heading_sin_cos(state.heading), |t| t.of(state.heading));
                let (v, omega) = hand_point_command_at(now, hand, drive.look_ahead);
                wheel_speeds(v, omega, drive.wheel_base)
            }
        };
        let step = drive_wheels(
            &mut state,
            command,
            drive,
            body.velocity,
            mass,
            dt,
            limits.max_force,
        );
        if let Some(t) = trig.as_deref_mut() {
            let (sin, cos) = step.heading_trig;
            *t = HeadingTrig {
                heading: step.heading,
                sin,
                cos,
            };
        }
        force.force = step.force;
    });
}

/// Advances every differential-drive heading by its turn rate over the step just taken.
pub fn turn_robots(clock: Res<SimClock>, mut robots: Query<&mut DriveState>) {
    let dt = clock.dt;
    for_each_robot!(robots, |mut state| {
        state.heading = wrap_angle(state.heading + state.turn_rate * dt);
    });
}
