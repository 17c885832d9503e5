//! One episode of a learning environment: a world from a seed, stepped with actions,
//! giving observations, rewards, terminations and truncation.

use pyo3::PyErr;
use pyo3::exceptions::PyRuntimeError;
use swarmsim_api::DVec2;
use swarmsim_core::scenario::ScenarioError as CoreScenarioError;

use crate::action_kind::{ActionKind, clipped};
use crate::env_world::EnvWorld;
use crate::errors::scenario_error;
use crate::observation_layout::{Frame, ObservationLayout, in_world_axes};
use crate::reward_terms::{RewardInputs, RewardWeights, goal_distance};
use crate::scenario_input::ScenarioText;

/// What every episode of an environment shares.
#[derive(Clone, Debug)]
pub struct EnvConfig {
    /// The scenario, before its seed is set.
    pub text: ScenarioText,
    /// What an action means.
    pub action: ActionKind,
    /// Each component of an action is clipped to `[-action_bound, action_bound]`.
    pub action_bound: f64,
    /// The observation.
    pub layout: ObservationLayout,
    /// Simulation steps per environment step, the action held.
    pub frame_skip: u64,
    /// Environment steps after which every agent is truncated.
    pub max_steps: u64,
    /// The reward's weights.
    pub weights: RewardWeights,
    /// Robots (agents) in every episode.
    pub agents: usize,
}

/// What one environment step gives, per agent in id order.
#[derive(Clone, Debug, Default)]
pub struct StepOutput {
    /// `agents * layout.dim()` numbers.
    pub observations: Vec<f64>,
    /// Zero for agents that were not active.
    pub rewards: Vec<f64>,
    /// Whether each robot has arrived.
    pub terminations: Vec<bool>,
    /// Whether the step limit was reached (for every agent).
    pub truncated: bool,
    /// The agents the step's rewards are for: active before it.
    pub active: Vec<bool>,
}

/// An episode in progress.
pub struct Episode {
    world: EnvWorld,
    /// The seed the world was built with.
    pub seed: u64,
    steps: u64,
    arrived: Vec<bool>,
    distance: Vec<f64>,
    /// Agents that have neither arrived nor been truncated.
    pub active: Vec<bool>,
}

/// Why an episode could not start or step: its scenario (a seed for which the scenario
/// does not validate) or the run.
#[derive(Debug)]
pub enum EpisodeError {
    /// The scenario with the episode's seed is refused.
    Scenario(CoreScenarioError),
    /// The world could not be built or stepped.
    Run(String),
}

impl From<String> for EpisodeError {
    fn from(message: String) -> Self {
        Self::Run(message)
    }
}

impl EpisodeError {
    /// The Python exception: `swarmsim.ScenarioError` for the scenario, `RuntimeError`
    /// for the run.
    pub fn into_py(self) -> PyErr {
        match self {
            Self::Scenario(e) => scenario_error(&e),
            Self::Run(message) => PyRuntimeError::new_err(message),
        }
    }
}

impl Episode {
    /// Builds the world of `config`'s scenario with `simulation.seed = seed` and returns
    /// the episode with its first observations.
    pub fn start(config: &EnvConfig, seed: u64) -> Result<(Self, Vec<f64>), EpisodeError> {
        let seed_value =
            i64::try_from(seed).map_err(|_| format!("seed {seed} is above 2^63 - 1"))?;
        let scenario = config
            .text
            .with_override("simulation.seed", toml::Value::Integer(seed_value))
            .parse()
            .map_err(EpisodeError::Scenario)?;
        let world = EnvWorld::build(&scenario).map_err(|e| e.to_string())?;
        if world.entities().len() != config.agents {
            return Err(EpisodeError::Run(format!(
                "seed {seed} gives {} robots, but the environment has {} agents; \
                 a scenario whose robot count depends on its seed cannot be batched",
                world.entities().len(),
                config.agents
            )));
        }
        let arrived = world.arrived();
        let mut episode = Self {
            distance: distances(&world),
            active: arrived.iter().map(|a| !a).collect(),
            arrived,
            steps: 0,
            seed,
            world,
        };
        let observations = episode.observe(config)?;
        Ok((episode, observations))
    }

    /// The episode's world.
    pub fn world(&self) -> &EnvWorld {
        &self.world
    }

    /// Whether the episode has ended: truncated, or no agent left active.
    pub fn is_over(&self, config: &EnvConfig) -> bool {
        self.steps >= config.max_steps || !self.active.contains(&true)
    }

    /// One environment step: `actions` holds two numbers per agent, finite for every
    /// active agent (inactive agents get a zero action).
    pub fn step(
        &mut self,
        config: &EnvConfig,
        actions: &[f64],
    ) -> Result<StepOutput, EpisodeError> {
        let command: Vec<DVec2> = actions
            .chunks_exact(2)
            .zip(&self.active)
            .map(|(a, &active)| {
                if active {
                    clipped([a[0], a[1]], config.action_bound).unwrap_or(DVec2::NAN)
                } else {
                    DVec2::ZERO
                }
            })
            .collect();
        if command.iter().any(|c| c.is_nan()) {
            return Err(EpisodeError::Run(
                "actions of active agents must be finite".to_string(),
            ));
        }
        // Clipped in the observation's axes, applied in the world's.
        let applied = match config.layout.frame {
            Frame::Robot if config.action.is_vector() => {
                in_world_axes(&command, &self.world.headings())
            }
            _ => command.clone(),
        };
        self.world.set_action(config.action, applied);
        self.world
            .advance(config.frame_skip)
            .map_err(|e| e.to_string())?;
        self.steps += 1;
        let distance = distances(&self.world);
        let arrived = self.world.arrived();
        let rewards = (0..config.agents)
            .map(|i| {
                if !self.active[i] {
                    return 0.0;
                }
                config.weights.reward(&RewardInputs {
                    distance_before: self.distance[i],
                    distance_after: distance[i],
                    arrived_now: arrived[i] && !self.arrived[i],
                    robot_hits: self.world.robot_hits[i],
                    obstacle_hits: self.world.obstacle_hits[i],
                    action: command[i],
                })
            })
            .collect();
        let truncated = self.steps >= config.max_steps;
        let before = self.active.clone();
        for (active, &a) in self.active.iter_mut().zip(&arrived) {
            *active = *active && !a && !truncated;
        }
        self.distance = distance;
        self.arrived.clone_from(&arrived);
        Ok(StepOutput {
            observations: self.observe(config)?,
            rewards,
            terminations: arrived,
            truncated,
            active: before,
        })
    }

    fn observe(&mut self, config: &EnvConfig) -> Result<Vec<f64>, String> {
        self.world.sense().map_err(|e| e.to_string())?;
        let mut out = vec![0.0; config.agents * config.layout.dim()];
        config
            .layout
            .write(self.world.world(), self.world.entities(), &mut out);
        Ok(out)
    }
}

fn distances(world: &EnvWorld) -> Vec<f64> {
    world
        .kinematics()
        .iter()
        .zip(world.goals())
        .map(|(k, goal)| goal_distance(k.position, goal))
        .collect()
}
