//! The systems that turn every non-default robot's accumulated force into the body force
//! of its kinematics (`ActuateSystems::Limit`), and integrate differential-drive headings
//! after the engine step (`StepSystems::Writeback`).

use bevy_ecs::prelude::{Component, Query, Res, Without};
use swarmsim_api::{
    DriveState, ForceAccumulator, Kinematics, KinematicsModel, Percept, RobotDisk, SimClock,
    WheelCommand,
};
use swarmsim_api::{for_each_robot, for_each_robot_table};

use super::control_systems::{GroupControl, PaperControl};
use super::robot_drive::{
    WheelTurn, hand_point_command_at, heading_sin_cos, tracking_force, turn_wheels,
    velocity_command, wheel_force, wheel_speeds, wrap_angle,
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

/// Drives taken through each stage of [`drive_wheeled_robots`] at a time.
const DRIVE_CHUNK: usize = 64;

/// The component slices of one table's differential drives, as [`drive_table`] reads them.
struct WheeledTable<'a> {
    kinematics: &'a [KinematicsModel],
    disks: &'a [RobotDisk],
    percepts: &'a [Percept],
    bodies: &'a [Kinematics],
    forces: &'a mut [ForceAccumulator],
    states: &'a mut [DriveState],
    trigs: Option<&'a mut [HeadingTrig]>,
    wheels: Option<&'a [WheelCommand]>,
}

/// What every drive of a pass shares.
#[derive(Clone, Copy)]
struct DrivePass<'a> {
    shared: PaperControl,
    groups: Option<&'a [PaperControl]>,
    gain: VelocityGain,
    dt: f64,
}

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
///
/// Each drive's arithmetic is a chain of dependent steps ending in the sine and cosine of
/// its new heading, too long for the processor to overlap with the next drive's. So the
/// pass takes a table's drives [`DRIVE_CHUNK`] at a time through three stages, each over
/// all of them: the wheels and the new heading, the sines and cosines, the forces. Every
/// drive's result is the arithmetic of [`drive_wheels`], the same bits.
pub fn drive_wheeled_robots(
    control: Res<PaperControl>,
    gain: Res<VelocityGain>,
    groups: Option<Res<GroupControl>>,
    clock: Res<SimClock>,
    mut robots: Query<WheeledRobot>,
) {
    let pass = DrivePass {
        shared: *control,
        groups: groups.as_deref().map(|g| &g.0[..]),
        gain: *gain,
        dt: clock.dt,
    };
    for_each_robot_table!(robots, |(
        kinematics,
        disks,
        percepts,
        bodies,
        mut forces,
        mut states,
        mut trigs,
        wheels,
    )| {
        let table = WheeledTable {
            kinematics,
            disks,
            percepts,
            bodies,
            forces: &mut forces,
            states: &mut states,
            trigs: trigs.as_deref_mut(),
            wheels,
        };
        drive_table(&pass, table);
    });
}

/// [`drive_wheeled_robots`] on one table's slices.
fn drive_table(pass: &DrivePass<'_>, mut table: WheeledTable<'_>) {
    let mut turns: [Option<DriveTurn>; DRIVE_CHUNK] = [None; DRIVE_CHUNK];
    let mut trig = [(0.0, 1.0); DRIVE_CHUNK];
    let len = table.states.len();
    for first in (0..len).step_by(DRIVE_CHUNK) {
        let count = DRIVE_CHUNK.min(len - first);
        for (j, turn) in turns[..count].iter_mut().enumerate() {
            *turn = turn_drive(pass, &mut table, first + j);
        }
        for (turn, trig) in turns[..count].iter().zip(&mut trig) {
            if let Some(turn) = turn {
                *trig = heading_sin_cos(turn.wheels.heading);
            }
        }
        for (j, (turn, &(sin, cos))) in turns[..count].iter().zip(&trig).enumerate() {
            let Some(turn) = turn else { continue };
            let i = first + j;
            table.forces[i].force = wheel_force(
                turn.wheels.forward,
                (sin, cos),
                table.bodies[i].velocity,
                table.disks[i].mass,
                pass.dt,
                turn.max_force,
            );
            if let Some(trigs) = table.trigs.as_deref_mut() {
                trigs[i] = HeadingTrig {
                    heading: turn.wheels.heading,
                    sin,
                    cos,
                };
            }
        }
    }
}

/// A drive's wheels' turn, and the force limit its force is then held to.
#[derive(Clone, Copy)]
struct DriveTurn {
    wheels: WheelTurn,
    max_force: Option<f64>,
}

/// The wheels of drive `i` of `table` and the heading they turn it to; `None` for a wheel
/// state on a robot of another model (a plugin's), which drives nothing.
#[inline(always)]
fn turn_drive(pass: &DrivePass<'_>, table: &mut WheeledTable<'_>, i: usize) -> Option<DriveTurn> {
    let KinematicsModel::DifferentialDrive(drive) = &table.kinematics[i] else {
        return None;
    };
    let disk = &table.disks[i];
    let (g, control) = control_of(&pass.shared, pass.groups, pass.gain, disk);
    let state = &mut table.states[i];
    let command = match table.wheels {
        Some(w) => (w[i].left, w[i].right),
        None => {
            let hand = velocity_command(
                table.percepts[i].velocity,
                table.forces[i].force,
                disk.mass,
                g,
                control.limits.max_speed,
            );
            let now = table.trigs.as_deref().map_or_else(
                || heading_sin_cos(state.heading),
                |t| t[i].of(state.heading),
            );
            let (v, omega) = hand_point_command_at(now, hand, drive.look_ahead);
            wheel_speeds(v, omega, drive.wheel_base)
        }
    };
    Some(DriveTurn {
        wheels: turn_wheels(state, command, drive, pass.dt),
        max_force: control.limits.max_force,
    })
}

/// Advances every differential-drive heading by its turn rate over the step just taken.
pub fn turn_robots(clock: Res<SimClock>, mut robots: Query<&mut DriveState>) {
    let dt = clock.dt;
    for_each_robot_table!(robots, |mut states| {
        for state in states.iter_mut() {
            state.heading = wrap_angle(state.heading + state.turn_rate * dt);
        }
    });
}
