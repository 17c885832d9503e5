//! The systems of the `Control` and `Actuate` stages that run the paper's law.

use bevy_ecs::prelude::{Query, Res, Resource, Without};
use glam::DVec2;
use swarmsim_api::for_each_robot;
use swarmsim_api::{
    DesiredVelocity, ForceAccumulator, ForceLaw, Kinematics, KinematicsModel, PaperTerms, Percept,
    PotentialField, RobotDisk, RobotModel, SimClock,
};

use super::actuator_limits::ActuatorLimits;
use super::paper_controller::PaperController;
use crate::scenario::{RobotGroup, Scenario};

/// The paper's controller and the actuator limits, shared by every robot.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct PaperControl {
    /// The control law.
    pub controller: PaperController,
    /// Saturation and speed limit.
    pub limits: ActuatorLimits,
}

impl PaperControl {
    /// `[controller]`'s gains and limits: every robot's when the scenario has one group.
    pub fn shared(scenario: &Scenario) -> Self {
        let c = scenario.controller;
        Self {
            controller: PaperController {
                k: c.k,
                k_r: c.k_r,
                field: scenario.potential_field(),
            },
            limits: ActuatorLimits {
                max_force: c.max_force,
                max_speed: c.max_speed,
            },
        }
    }

    /// One group's gains and limits, its potential reaching its own sensing range.
    pub fn of_group(group: &RobotGroup, force_law: ForceLaw) -> Self {
        Self {
            controller: PaperController {
                k: group.gains.k,
                k_r: group.gains.k_r,
                field: PotentialField::new(group.gains.p, group.body.sensing_range, force_law),
            },
            limits: ActuatorLimits {
                max_force: group.gains.max_force,
                max_speed: group.gains.max_speed,
            },
        }
    }
}

/// Each group's controller and limits, by group index, when robots differ (several
/// groups); each robot uses its [`RobotDisk`]'s group and mass. Absent for one group,
/// which runs [`accumulate_paper_control`] and [`saturate_forces`] alone.
#[derive(Resource, Clone, Debug, PartialEq)]
pub struct GroupControl(pub Vec<PaperControl>);

/// The acceleration `u` of the paper's law (only the terms `terms` keeps, when given).
fn paper_acceleration(
    controller: &PaperController,
    percept: &Percept,
    v_des: DVec2,
    terms: Option<&PaperTerms>,
) -> DVec2 {
    match terms {
        None => controller.acceleration(percept, v_des),
        Some(t) => {
            let mut u = DVec2::ZERO;
            if t.regulation {
                u += controller.regulation(percept.velocity, v_des);
            }
            if t.repulsion {
                u += controller.repulsion(percept);
            }
            u
        }
    }
}

/// [`accumulate_paper_control`] for robots of several groups: each with its group's
/// gains and its own mass.
pub fn accumulate_group_control(
    control: Res<GroupControl>,
    mut robots: Query<(
        &RobotDisk,
        &Percept,
        &DesiredVelocity,
        &mut ForceAccumulator,
        Option<&PaperTerms>,
    )>,
) {
    let groups = &control.0;
    for_each_robot!(robots, |(disk, percept, v_des, mut force, terms)| {
        let controller = &groups[disk.group as usize].controller;
        force.add_acceleration(
            disk.mass,
            paper_acceleration(controller, percept, v_des.0, terms),
        );
    });
}

/// [`saturate_forces`] for robots of several groups: each with its group's limits and
/// its own mass (like [`saturate_forces`], only robots without a [`KinematicsModel`]:
/// `drive_robots` limits the others' commands, not the force they are read from).
pub fn saturate_group_forces(
    control: Res<GroupControl>,
    clock: Res<SimClock>,
    mut robots: Query<(&RobotDisk, &Kinematics, &mut ForceAccumulator), Without<KinematicsModel>>,
) {
    let groups = &control.0;
    let dt = clock.dt;
    for_each_robot!(robots, |(disk, k, mut force)| {
        let limits = groups[disk.group as usize].limits;
        force.force = limits.apply(force.force, k.velocity, disk.mass, dt);
    });
}

/// Adds `m u` of the paper's law to every robot's accumulator (only the terms a
/// robot's [`PaperTerms`] keeps, when it has one).
pub fn accumulate_paper_control(
    control: Res<PaperControl>,
    model: Res<RobotModel>,
    mut robots: Query<(
        &Percept,
        &DesiredVelocity,
        &mut ForceAccumulator,
        Option<&PaperTerms>,
    )>,
) {
    let controller = control.controller;
    let mass = model.mass;
    for_each_robot!(robots, |(percept, v_des, mut force, terms)| {
        force.add_acceleration(
            mass,
            paper_acceleration(&controller, percept, v_des.0, terms),
        );
    });
}

/// Applies the actuator limits to the accumulated force of every double integrator
/// without a [`KinematicsModel`] (the others are driven by `drive_robots`).
pub fn saturate_forces(
    control: Res<PaperControl>,
    clock: Res<SimClock>,
    model: Res<RobotModel>,
    mut robots: Query<(&Kinematics, &mut ForceAccumulator), Without<KinematicsModel>>,
) {
    let limits = control.limits;
    if limits.max_force.is_none() && limits.max_speed.is_none() {
        return;
    }
    let dt = clock.dt;
    let mass = model.mass;
    for_each_robot!(robots, |(k, mut force)| {
        force.force = limits.apply(force.force, k.velocity, mass, dt);
    });
}
