//! The engine's part of a checkpoint: every rapier set that carries state from one step
//! to the next, and the per-robot state kept beside it.
//!
//! Saved: bodies, colliders (contact polygons included), the island manager, the broad
//! phase (its tree and pair set), the narrow phase (contact graph, manifolds with their
//! solver contacts and warm-start impulses), joints and soft bodies (none), and the
//! robots' free-motion state and engine membership. Not saved, because rapier keeps only
//! per-step workspace in them: the physics pipeline, the CCD solver and the event
//! collector; the resumed run starts them fresh. Fixed at build time from the scenario,
//! and built again identically: the obstacle index, integration parameters, the
//! membership rule and robot parameters.

use rapier2d_f64::prelude::*;
use serde::{Deserialize, Serialize};

use super::engine_membership::RobotState;
use super::physics_world::PhysicsWorld;

/// The saved state, borrowed from the world.
#[derive(Serialize)]
struct SavedRef<'a> {
    bodies: &'a RigidBodySet,
    colliders: &'a ColliderSet,
    islands: &'a IslandManager,
    broad_phase: &'a BroadPhaseBvh,
    narrow_phase: &'a NarrowPhase,
    impulse_joints: &'a ImpulseJointSet,
    multibody_joints: &'a MultibodyJointSet,
    soft_bodies: &'a SoftBodySet,
    robots: &'a [RobotState],
    robot_bodies: &'a [RigidBodyHandle],
    engine_robots: &'a [u32],
    released: &'a [u32],
    every_robot_in_engine: bool,
    payload_bodies: &'a [RigidBodyHandle],
    obstacle_colliders: &'a [(ColliderHandle, bool)],
    max_collider_deviation: f64,
}

/// The saved state, owned, as read back.
#[derive(Deserialize)]
struct Saved {
    bodies: RigidBodySet,
    colliders: ColliderSet,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
    robots: Vec<RobotState>,
    robot_bodies: Vec<RigidBodyHandle>,
    engine_robots: Vec<u32>,
    released: Vec<u32>,
    every_robot_in_engine: bool,
    payload_bodies: Vec<RigidBodyHandle>,
    obstacle_colliders: Vec<(ColliderHandle, bool)>,
    max_collider_deviation: f64,
}

impl PhysicsWorld {
    /// The engine state, encoded for a checkpoint.
    pub fn save_state(&self) -> Result<Vec<u8>, String> {
        swarmsim_api::snapshot::encode(&SavedRef {
            bodies: &self.bodies,
            colliders: &self.colliders,
            islands: &self.islands,
            broad_phase: &self.broad_phase,
            narrow_phase: &self.narrow_phase,
            impulse_joints: &self.impulse_joints,
            multibody_joints: &self.multibody_joints,
            soft_bodies: &self.soft_bodies,
            robots: &self.robots,
            robot_bodies: &self.robot_bodies,
            engine_robots: &self.engine_robots,
            released: &self.released,
            every_robot_in_engine: self.every_robot_in_engine,
            payload_bodies: &self.payload_bodies,
            obstacle_colliders: &self.obstacle_colliders,
            max_collider_deviation: self.max_collider_deviation,
        })
    }

    /// Replaces the engine state with what [`Self::save_state`] encoded; the world must
    /// have been built from the same scenario (same robots, obstacles and payloads).
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let saved: Saved = swarmsim_api::snapshot::decode(bytes)?;
        if saved.robots.len() != self.robots.len()
            || saved.obstacle_colliders.len() != self.obstacle_colliders.len()
            || saved.payload_bodies.len() != self.payload_bodies.len()
        {
            return Err(format!(
                "the checkpoint has {} robots, {} obstacles and {} payloads; this run has {}, {} and {}",
                saved.robots.len(),
                saved.obstacle_colliders.len(),
                saved.payload_bodies.len(),
                self.robots.len(),
                self.obstacle_colliders.len(),
                self.payload_bodies.len()
            ));
        }
        self.bodies = saved.bodies;
        self.colliders = saved.colliders;
        self.islands = saved.islands;
        self.broad_phase = saved.broad_phase;
        self.narrow_phase = saved.narrow_phase;
        self.impulse_joints = saved.impulse_joints;
        self.multibody_joints = saved.multibody_joints;
        self.soft_bodies = saved.soft_bodies;
        self.robots = saved.robots;
        self.robot_bodies = saved.robot_bodies;
        self.engine_robots = saved.engine_robots;
        self.released = saved.released;
        self.every_robot_in_engine = saved.every_robot_in_engine;
        self.payload_bodies = saved.payload_bodies;
        self.obstacle_colliders = saved.obstacle_colliders;
        self.max_collider_deviation = saved.max_collider_deviation;
        Ok(())
    }
}
