//! The reference integrator's per-robot path: each robot with its own group's radius,
//! mass, sensing range, gains, limits and kinematics, as the pipeline's robots have them,
//! and the smallest gaps each robot sensed, for per-group figures.

use glam::DVec2;
use swarmsim_api::{DriveState, KinematicsModel, NeighborGrid, Percept};

use crate::control::{
    ActuatorLimits, PaperControl, PaperController, drive_wheels, hand_point_command,
    heading_sin_cos, tracking_force, velocity_command, wheel_speeds, wrap_angle,
};
use crate::scenario::Scenario;
use crate::sensing::{NeighborRadii, ObstacleGrid, SensorParams, sense_contacts_mixed};

/// One group's body, law and limits.
#[derive(Clone, Copy, Debug)]
pub(super) struct GroupParams {
    pub(super) sensor: SensorParams,
    pub(super) mass: f64,
    pub(super) controller: PaperController,
    pub(super) limits: ActuatorLimits,
    kinematics: KinematicsModel,
}

impl GroupParams {
    /// `[robot]` and `[controller]`: every robot's when there is one group.
    pub(super) fn shared(scenario: &Scenario) -> Self {
        let shared = PaperControl::shared(scenario);
        Self {
            sensor: SensorParams {
                radius: scenario.robot_radius,
                sensing_range: scenario.sensing_range,
            },
            mass: scenario.robot_mass,
            controller: shared.controller,
            limits: shared.limits,
            kinematics: scenario.kinematics,
        }
    }
}

/// The smallest gaps one group's robots sensed, over the steps taken.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceGroupFigures {
    /// The group's name (`Scenario::groups`).
    pub name: String,
    /// How many robots it holds.
    pub robots: usize,
    /// Its robots' radius (m).
    pub radius: f64,
    /// Its kinematics' name.
    pub kinematics: &'static str,
    /// Smallest sensed gap of its robots to an obstacle (m); `None` if none was sensed.
    pub min_gap: Option<f64>,
    /// Smallest sensed rim-to-rim gap of its robots to another robot (m); `None` if none
    /// was sensed (always when robots do not avoid each other: they do not sense them).
    pub min_robot_gap: Option<f64>,
}

/// Per-robot state and the group table of the per-robot path.
pub(super) struct ReferenceGroups {
    groups: Vec<GroupParams>,
    names: Vec<String>,
    /// Each robot's group, by id.
    group_of: Vec<u32>,
    /// Each robot's radius by id when there are several groups: the pipeline then senses
    /// a neighbour as a disk of its own radius (`MixedRadii`), and with one group it
    /// uses the shared-radius sensor, whose gaps round differently.
    radii: Option<Vec<f64>>,
    max_radius: f64,
    max_sensing_range: f64,
    /// Each robot's drive state (used by differential drives only).
    pub(super) drives: Vec<DriveState>,
    /// Each robot's smallest sensed (obstacle, robot) gaps so far.
    pub(super) gaps: Vec<(f64, f64)>,
}

/// What the per-robot step reads, shared by every worker.
#[derive(Clone, Copy)]
pub(super) struct GroupStepContext<'a> {
    pub(super) groups: &'a ReferenceGroups,
    pub(super) v_des: DVec2,
    pub(super) dt: f64,
    pub(super) obstacles: &'a ObstacleGrid,
    pub(super) neighbors: Option<&'a NeighborGrid>,
}

impl ReferenceGroups {
    /// The groups of `scenario`. One group takes `[robot]` and `[controller]` as the
    /// pipeline's shared resources do; several take each group's values.
    pub(super) fn new(scenario: &Scenario) -> Self {
        let c = scenario.controller;
        let groups: Vec<GroupParams> = if scenario.heterogeneous() {
            scenario
                .groups
                .iter()
                .map(|g| {
                    let control = PaperControl::of_group(g, c.force_law);
                    GroupParams {
                        sensor: SensorParams {
                            radius: g.body.radius,
                            sensing_range: g.body.sensing_range,
                        },
                        mass: g.body.mass,
                        controller: control.controller,
                        limits: control.limits,
                        kinematics: g.kinematics,
                    }
                })
                .collect()
        } else {
            vec![GroupParams::shared(scenario)]
        };
        let group_of: Vec<u32> = if scenario.heterogeneous() {
            scenario.robots.iter().map(|r| r.group).collect()
        } else {
            vec![0; scenario.robots.len()]
        };
        let radii = scenario.heterogeneous().then(|| {
            group_of
                .iter()
                .map(|&g| groups[g as usize].sensor.radius)
                .collect()
        });
        let drives = scenario
            .robots
            .iter()
            .zip(&group_of)
            .map(|(r, &g)| initial_drive(groups[g as usize].kinematics, r.heading, r.velocity))
            .collect();
        Self {
            max_radius: groups.iter().map(|g| g.sensor.radius).fold(0.0, f64::max),
            max_sensing_range: groups
                .iter()
                .map(|g| g.sensor.sensing_range)
                .fold(0.0, f64::max),
            names: scenario.groups.iter().map(|g| g.name.clone()).collect(),
            groups,
            group_of,
            radii,
            drives,
            gaps: vec![(f64::INFINITY, f64::INFINITY); scenario.robots.len()],
        }
    }

    /// The reach of the robot neighbour grid: the widest robot-robot query.
    pub(super) fn neighbor_reach(&self) -> f64 {
        2.0 * self.max_radius + self.max_sensing_range
    }

    /// Each group's smallest sensed gaps, groups without robots left out.
    pub(super) fn figures(&self) -> Vec<ReferenceGroupFigures> {
        let min = |a: Option<f64>, b: f64| match a {
            _ if !b.is_finite() => a,
            Some(a) => Some(a.min(b)),
            None => Some(b),
        };
        let mut figures: Vec<ReferenceGroupFigures> = self
            .groups
            .iter()
            .enumerate()
            .map(|(g, params)| ReferenceGroupFigures {
                name: self.names.get(g).cloned().unwrap_or_default(),
                robots: 0,
                radius: params.sensor.radius,
                kinematics: params.kinematics.name(),
                min_gap: None,
                min_robot_gap: None,
            })
            .collect();
        for (&g, &(obstacle, robot)) in self.group_of.iter().zip(&self.gaps) {
            let f = &mut figures[g as usize];
            f.robots += 1;
            f.min_gap = min(f.min_gap, obstacle);
            f.min_robot_gap = min(f.min_robot_gap, robot);
        }
        figures.retain(|f| f.robots > 0);
        figures
    }
}

/// A robot's drive state at the start, as the pipeline sets it: the given heading, else
/// the direction of the initial velocity, else 0; the wheels at the forward speed.
fn initial_drive(kinematics: KinematicsModel, heading: Option<f64>, velocity: DVec2) -> DriveState {
    if !kinematics.has_heading() {
        return DriveState::default();
    }
    let heading = wrap_angle(heading.unwrap_or(if velocity == DVec2::ZERO {
        0.0
    } else {
        velocity.y.atan2(velocity.x)
    }));
    let (sin, cos) = heading_sin_cos(heading);
    let forward = velocity.dot(DVec2::new(cos, sin));
    DriveState {
        heading,
        turn_rate: 0.0,
        left_wheel: forward,
        right_wheel: forward,
    }
}

impl GroupStepContext<'_> {
    /// Steps robots `first..first + positions.len()` in place, each with its group's
    /// values and the drive of its kinematics (`drive_robots`' arithmetic), then free
    /// motion `v += dt F / m; x += dt v`, then a differential drive's heading.
    pub(super) fn run(
        &self,
        first: usize,
        positions: &mut [DVec2],
        velocities: &mut [DVec2],
        drives: &mut [DriveState],
        gaps: &mut [(f64, f64)],
    ) {
        let groups = self.groups;
        let radii = groups.radii.as_deref().map(|radii| NeighborRadii {
            radii,
            max: groups.max_radius,
        });
        let dt = self.dt;
        let mut percept = Percept::default();
        let robots = positions
            .iter_mut()
            .zip(velocities.iter_mut())
            .zip(drives.iter_mut().zip(gaps.iter_mut()));
        for (offset, ((q, v), (drive, gap))) in robots.enumerate() {
            let id = first + offset;
            let g = groups.groups[groups.group_of[id] as usize];
            percept.velocity = *v;
            sense_contacts_mixed(
                id as u32,
                *q,
                g.sensor,
                self.obstacles,
                self.neighbors,
                radii,
                &mut percept.contacts,
            );
            for c in &percept.contacts {
                match c.source {
                    swarmsim_api::ContactSource::Obstacle(_) => gap.0 = gap.0.min(c.gap),
                    swarmsim_api::ContactSource::Robot(_) => gap.1 = gap.1.min(c.gap),
                }
            }
            let mass = g.mass;
            let force = mass * g.controller.acceleration(&percept, self.v_des);
            let force = match g.kinematics {
                KinematicsModel::DoubleIntegrator => g.limits.apply(force, *v, mass, dt),
                KinematicsModel::SingleIntegrator => {
                    let command =
                        velocity_command(*v, force, mass, g.controller.k, g.limits.max_speed);
                    tracking_force(command, *v, mass, dt, g.limits.max_force)
                }
                KinematicsModel::DifferentialDrive(model) => {
                    let hand =
                        velocity_command(*v, force, mass, g.controller.k, g.limits.max_speed);
                    let (forward, omega) =
                        hand_point_command(drive.heading, hand, model.look_ahead);
                    let command = wheel_speeds(forward, omega, model.wheel_base);
                    drive_wheels(drive, command, &model, *v, mass, dt, g.limits.max_force).force
                }
            };
            *v += force * (dt / mass);
            *q += *v * dt;
            if g.kinematics.has_heading() {
                drive.heading = wrap_angle(drive.heading + drive.turn_rate * dt);
            }
        }
    }
}
