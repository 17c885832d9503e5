//! Each agent's observation in a learning environment: a fixed-size float64 vector in
//! the world frame.
//!
//! In order: own velocity (2); the vector to the goal (2; zero without one); the
//! collision vector to the closest sensed obstacle and a mask (3; zeros and mask 0 when
//! nothing is sensed); for the `k_robots` nearest other robots within `robot_range`, their
//! position and velocity relative to the agent and a mask (5 each; zeros and mask 0 where
//! fewer are in range). Neighbours are ordered by distance, ties by robot id.

use swarmsim_api::{DVec2, Percept};

use crate::env_world::EnvWorld;

/// Numbers before the neighbour slots: velocity, goal vector, obstacle vector and mask.
pub const OWN_NUMBERS: usize = 7;
/// Numbers per neighbour slot: relative position, relative velocity, mask.
pub const NEIGHBOUR_NUMBERS: usize = 5;

/// The observation's shape: how many neighbour slots and how far neighbours are seen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObservationLayout {
    /// Neighbour slots.
    pub k_robots: usize,
    /// Neighbours farther than this (m, centre to centre) are not observed.
    pub robot_range: f64,
}

impl ObservationLayout {
    /// Numbers per agent.
    pub fn dim(&self) -> usize {
        OWN_NUMBERS + NEIGHBOUR_NUMBERS * self.k_robots
    }

    /// Writes every agent's observation, agent after agent, into `out` (`n * dim()`
    /// numbers). The percepts must describe the current state ([`EnvWorld::sense`]).
    pub fn write(&self, world: &EnvWorld, out: &mut [f64]) {
        let dim = self.dim();
        let kinematics = world.kinematics();
        let goals = world.goals();
        let x: Vec<DVec2> = kinematics.iter().map(|k| k.position).collect();
        let v: Vec<DVec2> = kinematics.iter().map(|k| k.velocity).collect();
        let mut near: Vec<(f64, usize)> = Vec::with_capacity(self.k_robots + 1);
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
                .world()
                .get::<Percept>(world.entities()[i])
                .expect("robots have a Percept");
            if let Some(contact) = percept.closest_obstacle() {
                row[4] = finite_or_zero(contact.collision_vector.x);
                row[5] = finite_or_zero(contact.collision_vector.y);
                row[6] = 1.0;
            }
            if self.k_robots == 0 {
                continue;
            }
            self.nearest(&x, i, &mut near);
            for (slot, &(_, j)) in near.iter().enumerate() {
                let at = OWN_NUMBERS + NEIGHBOUR_NUMBERS * slot;
                let rel = x[j] - x[i];
                let dv = v[j] - v[i];
                row[at..at + NEIGHBOUR_NUMBERS].copy_from_slice(&[rel.x, rel.y, dv.x, dv.y, 1.0]);
            }
        }
    }

    /// The up to `k_robots` robots nearest to robot `i` within range, as (distance, id)
    /// from the nearest, ties by id (a stable sort by distance would give the same).
    fn nearest(&self, x: &[DVec2], i: usize, near: &mut Vec<(f64, usize)>) {
        near.clear();
        for (j, &xj) in x.iter().enumerate() {
            if j == i {
                continue;
            }
            let rel = xj - x[i];
            // sqrt(x² + y²) in this order, as numpy's norm computes it.
            let d = (rel.x * rel.x + rel.y * rel.y).sqrt();
            if d.is_nan() || d > self.robot_range {
                continue;
            }
            let full = near.len() == self.k_robots;
            if full && !closer((d, j), near[self.k_robots - 1]) {
                continue;
            }
            let at = near.partition_point(|&other| closer(other, (d, j)));
            near.insert(at, (d, j));
            near.truncate(self.k_robots);
        }
    }
}

/// Whether `a` comes before `b`: nearer, or as near with a lower id.
fn closer(a: (f64, usize), b: (f64, usize)) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// `np.nan_to_num` for the finite values these vectors have, with NaN as zero.
fn finite_or_zero(value: f64) -> f64 {
    if value.is_nan() { 0.0 } else { value }
}
