//! Each agent's observation in a learning environment: a fixed-size float64 vector in
//! the world frame or the robot's.
//!
//! In order: own velocity (2); the vector to the goal (2; zero without one); for the
//! `k_obstacles` closest sensed obstacles, the collision vector and a mask (3 each; zeros
//! and mask 0 where fewer are sensed), ordered by gap, ties by obstacle index; for the
//! `k_robots` nearest other robots within `robot_range`, their position and velocity
//! relative to the agent and a mask (5 each; zeros and mask 0 where fewer are in range),
//! ordered by distance, ties by robot id; then, with `rays`, the range each beam of the
//! ray sensor measures (one per beam, in the world's axes, the reach where it meets
//! nothing). With one obstacle slot and no rays (the defaults) this is `NavigationEnv`'s
//! observation.
//!
//! In the robot frame every one of those vectors is rotated into axes whose x axis is
//! the robot's heading: a differential-drive robot's `DriveState` heading. A holonomic
//! robot (double or single integrator) has no orientation, so its frame is the world's
//! axes: a velocity-direction frame would be undefined at rest and flip with noise.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::ops::Range;

use swarmsim_api::{ContactSource, DVec2, Percept, Robot, RobotDisk, SensedContact, SimClock};
use swarmsim_core::model::RobotNoise;
use swarmsim_core::sensing::{ObstacleGrid, RaySensor, SensorParams};

use bevy_ecs::prelude::{Entity, World};

use crate::python_world::{goals_of, headings_of, kinematics_of};

/// Numbers before the obstacle slots: velocity and goal vector.
pub const OWN_NUMBERS: usize = 4;
/// Numbers per obstacle slot: collision vector, mask.
pub const OBSTACLE_NUMBERS: usize = 3;
/// Numbers per neighbour slot: relative position, relative velocity, mask.
pub const NEIGHBOUR_NUMBERS: usize = 5;

/// The axes observation vectors (and actions) are written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// The world's axes.
    World,
    /// The robot's: x along a differential-drive robot's heading, the world's axes for a
    /// holonomic robot.
    Robot,
}

impl Frame {
    /// The names the `frame` argument accepts.
    pub const NAMES: [&'static str; 2] = ["world", "robot"];

    /// The frame named `name`, or an error listing the names.
    pub fn parse(name: &str) -> PyResult<Self> {
        match name {
            "world" => Ok(Self::World),
            "robot" => Ok(Self::Robot),
            _ => Err(PyValueError::new_err(format!(
                "frame must be one of {:?}; got {name:?}",
                Self::NAMES
            ))),
        }
    }

    /// This frame's name.
    pub fn name(self) -> &'static str {
        Self::NAMES[usize::from(self == Self::Robot)]
    }
}

/// The observation's shape: how many neighbour slots and how far neighbours are seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObservationLayout {
    /// Obstacle slots.
    pub k_obstacles: usize,
    /// Neighbour slots.
    pub k_robots: usize,
    /// Beams of the ray sensor whose ranges end the observation (0: none).
    pub rays: usize,
    /// Neighbours farther than this (m, centre to centre) are not observed.
    pub robot_range: f64,
    /// The axes vectors are written in.
    pub frame: Frame,
}

impl ObservationLayout {
    /// Numbers per agent.
    pub fn dim(&self) -> usize {
        self.first_ray() + self.rays
    }

    /// Where the beam ranges start.
    fn first_ray(&self) -> usize {
        self.first_neighbour() + NEIGHBOUR_NUMBERS * self.k_robots
    }

    /// Where the neighbour slots start.
    fn first_neighbour(&self) -> usize {
        OWN_NUMBERS + OBSTACLE_NUMBERS * self.k_obstacles
    }

    /// Writes every agent's observation, agent after agent, into `out` (`n * dim()`
    /// numbers). The percepts must describe the current state (sensed ahead).
    pub fn write(&self, world: &World, entities: &[Entity], out: &mut [f64]) {
        let dim = self.dim();
        let kinematics = kinematics_of(world, entities);
        let goals = goals_of(world, entities);
        let x: Vec<DVec2> = kinematics.iter().map(|k| k.position).collect();
        let v: Vec<DVec2> = kinematics.iter().map(|k| k.velocity).collect();
        let headings = match self.frame {
            Frame::World => None,
            Frame::Robot => Some(headings_of(world, entities)),
        };
        let mut near: Vec<(f64, usize)> = Vec::with_capacity(self.k_robots + 1);
        let mut closest: Vec<&SensedContact> = Vec::new();
        let first_neighbour = self.first_neighbour();
        let rays = (self.rays > 0).then(|| BeamRanges::of(world));
        let cells = (self.k_robots > 0).then(|| Cells::new(&x, self.robot_range));
        for (i, row) in out.chunks_exact_mut(dim).enumerate() {
            row.fill(0.0);
            row[0] = v[i].x;
            row[1] = v[i].y;
            if let Some(goal) = goals[i] {
                let to_goal = goal - x[i];
                row[2] = finite_or_zero(to_goal.x);
                row[3] = finite_or_zero(to_goal.y);
            }
            let percept = world
                .get::<Percept>(entities[i])
                .expect("robots have a Percept");
            closest.clear();
            closest.extend(
                percept
                    .contacts
                    .iter()
                    .filter(|c| matches!(c.source, ContactSource::Obstacle(_))),
            );
            closest.sort_unstable_by(|a, b| a.gap.total_cmp(&b.gap).then(a.source.cmp(&b.source)));
            closest.truncate(self.k_obstacles);
            for (slot, contact) in closest.iter().enumerate() {
                let at = OWN_NUMBERS + OBSTACLE_NUMBERS * slot;
                row[at] = finite_or_zero(contact.collision_vector.x);
                row[at + 1] = finite_or_zero(contact.collision_vector.y);
                row[at + 2] = 1.0;
            }
            near.clear();
            match &cells {
                None => {}
                Some(Some(cells)) => cells.for_each_candidate(x[i], |j| {
                    self.consider(&x, i, j, &mut near);
                }),
                Some(None) => (0..x.len()).for_each(|j| self.consider(&x, i, j, &mut near)),
            }
            for (slot, &(_, j)) in near.iter().enumerate() {
                let at = first_neighbour + NEIGHBOUR_NUMBERS * slot;
                let rel = x[j] - x[i];
                let dv = v[j] - v[i];
                row[at..at + NEIGHBOUR_NUMBERS].copy_from_slice(&[rel.x, rel.y, dv.x, dv.y, 1.0]);
            }
            if let Some(rays) = &rays {
                rays.write(world, entities[i], x[i], &mut row[self.first_ray()..]);
            }
            if let Some(Some(heading)) = headings.as_ref().map(|h| h[i]) {
                let obstacles = OWN_NUMBERS..first_neighbour;
                into_frame(row, heading, obstacles, near.len());
            }
        }
    }

    /// Keeps in `near` (sorted, nearest first, ties by id) the up to `k_robots` robots
    /// nearest to robot `i` within range, `j` considered; the result does not depend on
    /// the order robots are considered in (a stable sort by distance gives the same).
    fn consider(&self, x: &[DVec2], i: usize, j: usize, near: &mut Vec<(f64, usize)>) {
        if j == i {
            return;
        }
        let rel = x[j] - x[i];
        // sqrt(x² + y²) in this order, as numpy's norm computes it.
        let d = (rel.x * rel.x + rel.y * rel.y).sqrt();
        if d.is_nan() || d > self.robot_range {
            return;
        }
        if near.len() == self.k_robots && !closer((d, j), near[self.k_robots - 1]) {
            return;
        }
        let at = near.partition_point(|&other| closer(other, (d, j)));
        near.insert(at, (d, j));
        near.truncate(self.k_robots);
    }
}

/// The beam ranges per observation: the ray sensor's beam count with `rays`, else 0; an
/// error when `rays` asks for them in a world without the ray sensor.
pub fn beams_observed(world: &World, rays: bool) -> PyResult<usize> {
    match (rays, world.get_resource::<RaySensor>()) {
        (false, _) => Ok(0),
        (true, Some(sensor)) => Ok(sensor.beams() as usize),
        (true, None) => Err(PyValueError::new_err(
            "rays=True needs the ray sensor: the scenario's [robot] sensor is \"exact\"; set sensor = \"rays\" and rays = N",
        )),
    }
}

/// What the beam ranges of an observation are measured with.
struct BeamRanges<'w> {
    sensor: &'w RaySensor,
    obstacles: &'w ObstacleGrid,
    step: u64,
}

impl<'w> BeamRanges<'w> {
    fn of(world: &'w World) -> Self {
        Self {
            sensor: world.resource::<RaySensor>(),
            obstacles: world.resource::<ObstacleGrid>(),
            // The percepts were sensed ahead for the next step; the beams are its beams.
            step: world.resource::<SimClock>().step,
        }
    }

    /// The beam ranges of robot `entity` at `q` into `out` (one per beam).
    fn write(&self, w: &World, entity: Entity, q: DVec2, out: &mut [f64]) {
        let disk = w.get::<RobotDisk>(entity).expect("robots have a RobotDisk");
        let id = w.get::<Robot>(entity).expect("robots have a Robot").id;
        let params = SensorParams {
            radius: disk.radius,
            sensing_range: disk.sensing_range,
        };
        let noise = w.get::<RobotNoise>(entity);
        self.sensor
            .beam_ranges(id, q, self.step, params, self.obstacles, noise, out);
    }
}

/// Robots binned in square cells one `robot_range` wide, so that every robot within range
/// of a point is in the 3 x 3 cells around it: the neighbour search visits those instead
/// of every robot.
struct Cells {
    size: f64,
    origin: DVec2,
    columns: i64,
    rows: i64,
    /// Robot ids by cell (row-major), each cell's in id order.
    starts: Vec<usize>,
    ids: Vec<usize>,
}

impl Cells {
    /// Below this many robots scanning all of them is as fast; `None` then, or when the
    /// range or a position leaves nothing to bin.
    const MIN_ROBOTS: usize = 64;

    fn new(x: &[DVec2], range: f64) -> Option<Self> {
        if x.len() < Self::MIN_ROBOTS || range <= 0.0 || x.iter().any(|p| !p.is_finite()) {
            return None;
        }
        // A little wider than the range, so that rounding in the cell arithmetic can never
        // put a robot within range two cells away.
        let size = range * (1.0 + 1e-6);
        let origin = x.iter().fold(DVec2::INFINITY, |a, &p| a.min(p));
        let extent = x.iter().fold(DVec2::NEG_INFINITY, |a, &p| a.max(p)) - origin;
        let columns = (extent.x / size).floor() as i64 + 1;
        let rows = (extent.y / size).floor() as i64 + 1;
        if columns.saturating_mul(rows) > 4 * x.len() as i64 {
            return None;
        }
        let mut cells = Self {
            size,
            origin,
            columns,
            rows,
            starts: vec![0; (columns * rows) as usize + 1],
            ids: vec![0; x.len()],
        };
        let of: Vec<usize> = x.iter().map(|&p| cells.index(cells.cell(p))).collect();
        for &c in &of {
            cells.starts[c + 1] += 1;
        }
        for c in 0..cells.starts.len() - 1 {
            cells.starts[c + 1] += cells.starts[c];
        }
        let mut fill = cells.starts.clone();
        for (id, &c) in of.iter().enumerate() {
            cells.ids[fill[c]] = id;
            fill[c] += 1;
        }
        Some(cells)
    }

    fn cell(&self, p: DVec2) -> (i64, i64) {
        let c = (p - self.origin) / self.size;
        (c.x.floor() as i64, c.y.floor() as i64)
    }

    fn index(&self, (cx, cy): (i64, i64)) -> usize {
        (cy.clamp(0, self.rows - 1) * self.columns + cx.clamp(0, self.columns - 1)) as usize
    }

    /// Calls `f` with every robot in the 3 x 3 cells around `p` (a robot's own position).
    fn for_each_candidate(&self, p: DVec2, mut f: impl FnMut(usize)) {
        let (cx, cy) = self.cell(p);
        for y in (cy - 1).max(0)..=(cy + 1).min(self.rows - 1) {
            for x in (cx - 1).max(0)..=(cx + 1).min(self.columns - 1) {
                let c = (y * self.columns + x) as usize;
                self.ids[self.starts[c]..self.starts[c + 1]]
                    .iter()
                    .for_each(|&j| f(j));
            }
        }
    }
}

/// Rotates the vectors of one observation row (own velocity and goal, the obstacle slots
/// in `obstacles`, then `filled` neighbour slots after them) by `-heading`, into the axes
/// of a robot heading that way.
fn into_frame(row: &mut [f64], heading: f64, obstacles: Range<usize>, filled: usize) {
    let (sin, cos) = heading.sin_cos();
    let mut rotate = |at: usize| {
        let (x, y) = (row[at], row[at + 1]);
        row[at] = cos * x + sin * y;
        row[at + 1] = cos * y - sin * x;
    };
    rotate(0);
    rotate(2);
    let first_neighbour = obstacles.end;
    for at in obstacles.step_by(OBSTACLE_NUMBERS) {
        rotate(at);
    }
    for slot in 0..filled {
        let at = first_neighbour + NEIGHBOUR_NUMBERS * slot;
        rotate(at);
        rotate(at + 2);
    }
}

/// Each robot's vector, given in its own axes (the robot frame), in the world's: turned
/// by the robot's heading where it has one (`headings`, in the same order).
pub fn in_world_axes(vectors: &[DVec2], headings: &[Option<f64>]) -> Vec<DVec2> {
    vectors
        .iter()
        .zip(headings)
        .map(|(&v, heading)| heading.map_or(v, |h| from_frame(v, h)))
        .collect()
}

/// A vector given in the axes of a robot heading `heading`, in the world's.
pub fn from_frame(v: DVec2, heading: f64) -> DVec2 {
    let (sin, cos) = heading.sin_cos();
    DVec2::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y)
}

/// Whether `a` comes before `b`: nearer, or as near with a lower id.
fn closer(a: (f64, usize), b: (f64, usize)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// `np.nan_to_num` for the finite values these vectors have, with NaN as zero.
fn finite_or_zero(value: f64) -> f64 {
    if value.is_nan() { 0.0 } else { value }
}
