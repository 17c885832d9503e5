//! The `Control`-stage system of ORCA.

use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
use swarmsim_api::for_each_robot;
use swarmsim_api::{DesiredVelocity, ForceAccumulator, NeighborGrid, Percept, RobotDisk, SimClock};

use super::neighbour_state::neighbour_state;
use super::orca::Orca;
use super::program_counts::{ProgramCounts, StepTally};
use crate::geometry::Shape;
use crate::sensing::{MixedRadii, ObstacleGrid, RaySensor};

/// ORCA as every robot uses it, with the time constant of the tracking force.
#[derive(Resource, Clone, Copy, Debug, PartialEq)]
pub struct OrcaControl {
    /// The law.
    pub orca: Orca,
    /// `tau` of `F = m (v_new - v) / tau` (s); `None` for the time step.
    pub tracking_time: Option<f64>,
}

/// Adds `m (v_new - v) / tau` to every robot's accumulator, `v_new` being ORCA's velocity
/// toward the robot's [`DesiredVelocity`] (its preferred velocity) and `v` its measured
/// one. With `tau = dt` and one substep the engine's `v += dt F / m` lands on `v_new` in
/// one step, as RVO2 sets the velocity, unless the actuator limits or a contact
/// intervene. Neighbour velocities come from the [`NeighborGrid`], by id; each robot
/// uses its own radius and mass ([`RobotDisk`]) and, with robots of several radii
/// ([`MixedRadii`]), each neighbour's radius. A sensed circle's radius comes from the
/// [`ObstacleGrid`] by id; under the [`RaySensor`] an obstacle contact is a beam's hit,
/// not the closest point, so its direction does not lead to the centre and every
/// obstacle keeps the supporting half-plane.
#[expect(
    clippy::too_many_arguments,
    reason = "a system's parameters are the resources it reads"
)]
pub fn accumulate_orca(
    control: Res<OrcaControl>,
    clock: Res<SimClock>,
    grid: Res<NeighborGrid>,
    obstacles: Res<ObstacleGrid>,
    rays: Option<Res<RaySensor>>,
    mixed: Option<Res<MixedRadii>>,
    mut counts: ResMut<ProgramCounts>,
    mut robots: Query<(
        &RobotDisk,
        &Percept,
        &DesiredVelocity,
        &mut ForceAccumulator,
    )>,
) {
    let shared = control.orca;
    let dt = clock.dt;
    let tau = control.tracking_time.unwrap_or(dt);
    let neighbor = neighbour_state(&grid, mixed.as_deref(), shared.radius);
    let shapes = obstacles.obstacles();
    let exact = rays.is_none();
    let circle = |id: u32| match shapes.get(id as usize).map(|o| &o.shape) {
        Some(Shape::Circle(c)) if exact => Some(c.radius),
        _ => None,
    };
    let tally = StepTally::default();
    for_each_robot!(robots, |(disk, percept, v_des, mut force)| {
        let orca = Orca {
            radius: disk.radius,
            ..shared
        };
        let s = orca.new_velocity(percept, neighbor, circle, v_des.0, dt);
        force.add_acceleration(disk.mass, (s.point - percept.velocity) / tau);
        tally.note(s.feasible);
    });
    counts.add(tally, clock.final_observation);
}
