//! One world of a learning environment: a scenario built as `swarmsim.Simulation` builds
//! it, stepped with an action held, counting the collisions each robot took part in.

use bevy_ecs::message::{MessageCursor, Messages};
use bevy_ecs::prelude::{Entity, World};
use swarmsim_api::{
    CollisionKind, CollisionStarted, DVec2, DesiredVelocity, Kinematics, KinematicsModel,
};
use swarmsim_core::goals::has_arrived;
use swarmsim_core::scenario::Scenario;
use swarmsim_core::sim::{SimError, Simulation, SimulationOptions};

use crate::action_kind::ActionKind;
use crate::external_control::ExternalForces;
use crate::python_planner::PlannedVelocities;
use crate::python_world::{
    goals_of, headings_of, hold_wheel_speeds, kinematics_of, python_plugins, robots_by_id,
};
use crate::robot_groups::RobotGroupTable;

/// A simulation with its robots in id order and the collisions of the last `advance`.
pub struct EnvWorld {
    sim: Simulation,
    entities: Vec<Entity>,
    cursor: MessageCursor<CollisionStarted>,
    /// Robot-robot contacts that started in the last `advance`, per robot (each contact
    /// counts for both robots).
    pub robot_hits: Vec<f64>,
    /// Robot-obstacle contacts that started in the last `advance`, per robot.
    pub obstacle_hits: Vec<f64>,
}

impl EnvWorld {
    /// Builds `scenario` with the plugins `swarmsim.Simulation` has (the default ones,
    /// `[plugins.external]` forces and desired velocities from Python).
    pub fn build(scenario: &Scenario) -> Result<Self, SimError> {
        let mut sim = Simulation::new(scenario, &python_plugins(), SimulationOptions::default())?;
        let entities = robots_by_id(sim.world_mut());
        let n = entities.len();
        Ok(Self {
            sim,
            entities,
            cursor: MessageCursor::default(),
            robot_hits: vec![0.0; n],
            obstacle_hits: vec![0.0; n],
        })
    }

    /// The world itself.
    pub fn world(&self) -> &World {
        self.sim.world()
    }

    /// Robot entities by robot id.
    pub fn entities(&self) -> &[Entity] {
        &self.entities
    }

    /// Steps in the scenario's whole duration.
    pub fn total_steps(&self) -> u64 {
        self.sim.steps()
    }

    /// Each robot's (position, velocity), by id.
    pub fn kinematics(&self) -> Vec<Kinematics> {
        kinematics_of(self.world(), &self.entities)
    }

    /// Each robot's goal, by id.
    pub fn goals(&self) -> Vec<Option<DVec2>> {
        goals_of(self.world(), &self.entities)
    }

    /// Each differential-drive robot's heading (rad), by id; `None` for holonomic robots.
    pub fn headings(&self) -> Vec<Option<f64>> {
        headings_of(self.world(), &self.entities)
    }

    /// Each robot's model, by id (a robot without the component is a double integrator).
    pub fn models(&self) -> Vec<KinematicsModel> {
        let world = self.world();
        self.entities
            .iter()
            .map(|&e| world.get::<KinematicsModel>(e).copied().unwrap_or_default())
            .collect()
    }

    /// Each robot's group and radius, by id.
    pub fn groups(&self) -> RobotGroupTable {
        RobotGroupTable::of(self.world(), &self.entities)
    }

    /// Whether each robot has reached its goal, by id.
    pub fn arrived(&self) -> Vec<bool> {
        let world = self.world();
        self.entities
            .iter()
            .map(|&e| has_arrived(world, e))
            .collect()
    }

    /// Each robot's desired velocity as its controller last read it (NaN when it has
    /// none).
    pub fn desired_velocities(&self) -> Vec<DVec2> {
        let world = self.world();
        self.entities
            .iter()
            .map(|&e| world.get::<DesiredVelocity>(e).map_or(DVec2::NAN, |v| v.0))
            .collect()
    }

    /// Makes the percepts describe the current state: the next step's `Sense` stage runs
    /// now (noise and delay included), and that step then skips it.
    pub fn sense(&mut self) -> Result<(), SimError> {
        self.sim.sense_ahead()
    }

    /// Holds `command` (one vector per robot, by id) as the action of `kind`.
    pub fn set_action(&mut self, kind: ActionKind, command: Vec<DVec2>) {
        let world = self.sim.world_mut();
        match kind {
            ActionKind::DesiredVelocity => {
                world.resource_mut::<PlannedVelocities>().0 = Some(command)
            }
            ActionKind::Force => world.resource_mut::<ExternalForces>().0 = command,
            ActionKind::WheelSpeeds => hold_wheel_speeds(world, &self.entities, command),
        }
    }

    /// Steps `n` times, counting the collisions that start.
    pub fn advance(&mut self, n: u64) -> Result<(), SimError> {
        self.robot_hits.fill(0.0);
        self.obstacle_hits.fill(0.0);
        for _ in 0..n {
            self.sim.step()?;
            // Messages live for two steps: read them after every one.
            let messages = self.sim.world().resource::<Messages<CollisionStarted>>();
            for e in self.cursor.read(messages) {
                match e.kind {
                    CollisionKind::RobotRobot => {
                        self.robot_hits[e.robot as usize] += 1.0;
                        self.robot_hits[e.other as usize] += 1.0;
                    }
                    CollisionKind::RobotObstacle => self.obstacle_hits[e.robot as usize] += 1.0,
                    CollisionKind::PayloadObstacle | CollisionKind::RobotPayload => {}
                }
            }
        }
        Ok(())
    }
}
