//! The `Control`-stage system of ORCA.

use bevy_ecs::prelude::{Query, Res, ResMut, Resource};
use swarmsim_api::for_each_robot;
use swarmsim_api::{
    DesiredVelocity, ForceAccumulator, Kinematics, NeighborGrid, Percept, RobotDisk, SimClock,
};

use super::neighbour_state::neighbour_state;
use super::orca::{ObstacleGeometry, Orca};
use super::orca_polygons::OrcaPolygons;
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
/// [`ObstacleGrid`] by id, another shape's polygon from [`OrcaPolygons`] and its
/// closest point to the robot's position by the exact projection (the baseline is given
/// the geometry of what it senses, as RVO2 gives its agents the obstacles' vertices);
/// under the [`RaySensor`] an obstacle contact is a beam's hit, not the closest point, so
/// its direction does not lead to the centre and every obstacle keeps the supporting
/// half-plane.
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
    polygons: Res<OrcaPolygons>,
    mut counts: ResMut<ProgramCounts>,
    mut robots: Query<(
        &RobotDisk,
        &Kinematics,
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
    let edges = shared.params.polygon_edges;
    let polygons = &*polygons;
    let tally = StepTally::default();
    for_each_robot!(robots, |(disk, k, percept, v_des, mut force)| {
        let orca = Orca {
            radius: disk.radius,
            sensing_range: disk.sensing_range,
            ..shared
        };
        let geometry = |id: u32| {
            let Some(o) = shapes.get(id as usize).filter(|_| exact) else {
                return ObstacleGeometry::ClosestPoint;
            };
            match &o.shape {
                Shape::Circle(c) => ObstacleGeometry::Circle(c.radius),
                _ if edges => match polygons.get(id as usize, o) {
                    Some(p) => ObstacleGeometry::Polygon {
                        vertices: &p.vertices,
                        rounding: p.rounding,
                        closest: o.project(k.position).point,
                    },
                    None => ObstacleGeometry::ClosestPoint,
                },
                _ => ObstacleGeometry::ClosestPoint,
            }
        };
        let s = orca.new_velocity(percept, neighbor, geometry, v_des.0, dt);
        force.add_acceleration(disk.mass, (s.point - percept.velocity) / tau);
        tally.note(s.feasible);
    });
    counts.add(tally, clock.final_observation);
}
