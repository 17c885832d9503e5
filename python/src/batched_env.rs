//! `swarmsim.BatchedEnv`: `num_envs` independent worlds of one scenario stepped together
//! in Rust, on the worker pool with the GIL released, with numpy arrays of shape
//! `(num_envs, n_agents, dim)` in and out and automatic reset of finished worlds.

use std::sync::{Mutex, MutexGuard, TryLockError};

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{PyArray1, PyArray2, PyArray3, PyReadonlyArray3, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use swarmsim_api::KinematicsModel;

use crate::action_kind::{ActionKind, EXTERNAL_TABLE};
use crate::env_episode::{EnvConfig, Episode, EpisodeError, StepOutput};
use crate::env_world::EnvWorld;
use crate::errors::{scenario_error, sim_error, without_panic};
use crate::observation_layout::{Frame, ObservationLayout, beams_observed};
use crate::parallel_envs::map_envs;
use crate::reward_terms::{DEFAULT_WEIGHTS, RewardWeights};
use crate::robot_groups::RobotGroupTable;
use crate::scenario_input::ScenarioText;
use crate::thread_count::pool_with;

/// A batch of `num_envs` navigation environments over one scenario, one agent per robot,
/// stepped together in Rust.
///
/// Observations, rewards, terminations and truncation are those of
/// `swarmsim.pettingzoo_env.NavigationEnv` (one definition, in Rust): env ``i`` reset with
/// seed ``s`` equals a `NavigationEnv` reset with seed ``s``, number for number, for any
/// thread count. A world whose episode ended (every agent arrived, or ``max_steps``
/// reached) is reset by the next ``step``, which ignores its actions and returns its first
/// observations with zero rewards and no termination or truncation (Gymnasium's
/// next-step autoreset); its seed is the previous one plus ``num_envs``.
#[pyclass(module = "swarmsim", name = "BatchedEnv", frozen)]
pub struct PyBatchedEnv {
    state: Mutex<BatchState>,
}

/// The state of one [`PyBatchedEnv`].
struct BatchState {
    config: EnvConfig,
    num_envs: usize,
    /// The scenario's own seed: the base when `reset` gets none.
    scenario_seed: u64,
    threads: usize,
    /// Each agent's group and radius: the same in every world, whose robots the
    /// scenario's entries give in one order whatever the seed.
    groups: RobotGroupTable,
    /// Empty until the first `reset`.
    envs: Vec<EnvSlot>,
}

/// One world of the batch.
struct EnvSlot {
    episode: Episode,
    /// Its episode ended in the last step: the next step resets it.
    needs_reset: bool,
}

/// What one world gives in a step: its output and whether it was reset instead of
/// stepped.
struct SlotOutput {
    output: StepOutput,
    reset: bool,
}

impl PyBatchedEnv {
    fn lock(&self) -> PyResult<MutexGuard<'_, BatchState>> {
        match self.state.try_lock() {
            Ok(state) => Ok(state),
            // A panic is caught inside every call, so a poisoned lock holds a whole state.
            Err(TryLockError::Poisoned(poisoned)) => Ok(poisoned.into_inner()),
            Err(TryLockError::WouldBlock) => Err(PyRuntimeError::new_err(
                "this swarmsim.BatchedEnv is in use by another thread (reset() or step() is \
                 running with the GIL released); use one BatchedEnv per thread",
            )),
        }
    }
}

#[pymethods]
impl PyBatchedEnv {
    /// Builds a batch of `num_envs` environments over `scenario` (a path or TOML text).
    ///
    /// ``action`` is ``"desired_velocity"`` (m/s, tracked by the paper's law with its
    /// obstacle term), ``"force"`` (N, in place of the law; the scenario gets
    /// ``[plugins.external]``) or ``"wheel_speeds"`` (left and right, m/s, for scenarios
    /// of differential-drive robots only; default bound their ``max_wheel_speed``).
    /// ``k_obstacles`` obstacle slots (the closest sensed obstacles); ``k_robots``
    /// neighbour slots within ``robot_range`` (m; default ``2 radius + sensing_range``);
    /// ``rays``: the ray sensor's beam ranges end each observation (``[robot] sensor =
    /// "rays"`` only); ``frame`` ``"world"`` or ``"robot"`` (vectors
    /// and actions in axes along a differential-drive robot's heading; a holonomic robot's
    /// are the world's); ``frame_skip`` simulation steps per
    /// environment step; truncation after ``max_steps`` (default: the scenario's
    /// duration); ``action_bound`` per component (default: twice the fastest desired
    /// speed, at least 0.1 m/s, or 1 N); ``reward_weights`` replaces any of
    /// ``DEFAULT_REWARD_WEIGHTS``; ``overrides`` as for ``Simulation``; ``threads`` sizes
    /// the worker pool (once per process).
    #[new]
    #[pyo3(signature = (scenario, num_envs, *, action="desired_velocity", k_obstacles=1, k_robots=4, rays=false,
        robot_range=None, frame="world", frame_skip=10, max_steps=None, action_bound=None,
        reward_weights=None, overrides=None, threads=None))]
    #[expect(clippy::too_many_arguments, reason = "Python keyword arguments")]
    fn new(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        num_envs: i64,
        action: &str,
        k_obstacles: i64,
        k_robots: i64,
        rays: bool,
        robot_range: Option<f64>,
        frame: &str,
        frame_skip: i64,
        max_steps: Option<i64>,
        action_bound: Option<f64>,
        reward_weights: Option<&Bound<'_, PyDict>>,
        overrides: Option<&Bound<'_, PyDict>>,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        without_panic(|| {
            let num_envs = at_least("num_envs", num_envs, 1)?;
            let action = ActionKind::parse(action)?;
            let frame = Frame::parse(frame)?;
            let k_obstacles = at_least("k_obstacles", k_obstacles, 0)?;
            let k_robots = at_least("k_robots", k_robots, 0)?;
            let frame_skip = at_least("frame_skip", frame_skip, 1)? as u64;
            let weights = RewardWeights::from_dict(reward_weights)?;
            if let Some(range) = robot_range
                && !(range.is_finite() && range >= 0.0)
            {
                return Err(PyValueError::new_err(format!(
                    "robot_range must be a finite number >= 0 (m); got {range}"
                )));
            }
            let mut text = ScenarioText::read(scenario, overrides)?;
            if action == ActionKind::Force && !text.source().contains(EXTERNAL_TABLE) {
                text.append(&format!("\n{EXTERNAL_TABLE}\n"));
            }
            let scenario = text.parse().map_err(|e| scenario_error(&e))?;
            let threads = pool_with(threads)?;
            let mut probe =
                py.detach(|| without_panic(|| EnvWorld::build(&scenario).map_err(sim_error)))?;
            let total = probe.total_steps();
            let max_steps = match max_steps {
                Some(m) => at_least("max_steps", m, 1)? as u64,
                None => total / frame_skip,
            };
            if max_steps == 0 {
                return Err(PyValueError::new_err(format!(
                    "the scenario's {total} steps are fewer than frame_skip = {frame_skip}; \
                     override simulation.duration"
                )));
            }
            if max_steps * frame_skip > total {
                return Err(PyValueError::new_err(format!(
                    "max_steps * frame_skip = {} exceeds the scenario's {total} steps; \
                     override simulation.duration",
                    max_steps * frame_skip
                )));
            }
            let wheel_limit = if action == ActionKind::WheelSpeeds {
                Some(fastest_wheel(&probe)?)
            } else {
                None
            };
            let action_bound = match (action_bound, action) {
                (Some(b), _) => action.check_bound(b)?,
                (None, ActionKind::DesiredVelocity) => {
                    let speed = fastest_desired_speed(py, &mut probe, &scenario)?;
                    action.check_bound(2.0 * speed.max(0.1))?
                }
                (None, ActionKind::Force) => 1.0,
                (None, ActionKind::WheelSpeeds) => {
                    action.check_bound(wheel_limit.expect("checked above"))?
                }
            };
            let robot_range =
                robot_range.unwrap_or(2.0 * scenario.robot_radius + scenario.sensing_range);
            let rays = beams_observed(probe.world(), rays)?;
            Ok(Self {
                state: Mutex::new(BatchState {
                    config: EnvConfig {
                        text,
                        action,
                        action_bound,
                        layout: ObservationLayout {
                            k_obstacles,
                            k_robots,
                            rays,
                            robot_range,
                            frame,
                        },
                        frame_skip,
                        max_steps,
                        weights,
                        agents: probe.entities().len(),
                    },
                    num_envs,
                    scenario_seed: scenario.seed,
                    threads,
                    groups: probe.groups(),
                    envs: Vec::new(),
                }),
            })
        })
    }

    /// Starts a new episode in every world and returns ``(observations, infos)``:
    /// observations of shape (num_envs, n_agents, observation_dim); infos ``active``
    /// (num_envs, n_agents) bool (agents not yet at their goal) and ``seeds`` (num_envs,).
    ///
    /// ``seed`` is an int ``s`` (world ``i`` gets ``s + i``), a sequence of ``num_envs``
    /// ints, or None (the scenario's ``simulation.seed`` as ``s``).
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &self,
        py: Python<'py>,
        seed: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let mut guard = self.lock()?;
        let state = &mut *guard;
        let mut seeds = seeds_of(seed, state.num_envs, state.scenario_seed)?;
        let config = &state.config;
        let results = py.detach(|| map_envs(&mut seeds, |_, &mut s| Episode::start(config, s)));
        let mut envs = Vec::with_capacity(state.num_envs);
        let mut observations = Vec::with_capacity(state.num_envs);
        for result in results {
            let (episode, obs) = result.map_err(EpisodeError::into_py)?;
            envs.push(EnvSlot {
                episode,
                needs_reset: false,
            });
            observations.push(obs);
        }
        state.envs = envs;
        let infos = PyDict::new(py);
        let active: Vec<Vec<bool>> = state
            .envs
            .iter()
            .map(|s| s.episode.active.clone())
            .collect();
        infos.set_item("active", bool_matrix(py, &active))?;
        infos.set_item("seeds", seeds_array(py, &state.envs))?;
        let obs = observation_array(py, &observations, state.config.layout.dim())?;
        PyTuple::new(py, [obs.into_any(), infos.into_any()])
    }

    /// Advances every world one environment step with `actions`, a float64 (or float32)
    /// array of shape (num_envs, n_agents, 2), and returns ``(observations, rewards,
    /// terminations, truncations, infos)``: (num_envs, n_agents, observation_dim),
    /// (num_envs, n_agents) float64, and two (num_envs, n_agents) bool arrays.
    ///
    /// Rewards are zero for agents that were not active (arrived earlier); terminations
    /// say which robots have arrived. infos: ``active`` (num_envs, n_agents), the agents
    /// the step is for; ``autoreset`` (num_envs,), the worlds reset by this step instead
    /// of stepped (their actions ignored); ``seeds`` (num_envs,), each world's episode
    /// seed. Actions of inactive agents and of reset worlds are ignored (NaN allowed).
    fn step<'py>(
        &self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let mut guard = self.lock()?;
        let state = &mut *guard;
        if state.envs.is_empty() {
            return Err(PyRuntimeError::new_err("call reset() before step()"));
        }
        let (e, n) = (state.num_envs, state.config.agents);
        let actions = action_values(actions, e, n)?;
        for (env, slot) in state.envs.iter().enumerate() {
            if slot.needs_reset {
                continue;
            }
            for (agent, &active) in slot.episode.active.iter().enumerate() {
                let a = &actions[(env * n + agent) * 2..(env * n + agent) * 2 + 2];
                if active && !(a[0].is_finite() && a[1].is_finite()) {
                    return Err(PyValueError::new_err(format!(
                        "actions must be finite for active agents; env {env} agent {agent} has [{}, {}]",
                        a[0], a[1]
                    )));
                }
            }
        }
        let config = &state.config;
        let num_envs = state.num_envs as u64;
        let results = py.detach(|| {
            map_envs(&mut state.envs, |i, slot| {
                let mine = &actions[i * n * 2..(i + 1) * n * 2];
                step_slot(config, num_envs, slot, mine)
            })
        });
        let dim = config.layout.dim();
        let mut observations = Vec::with_capacity(e);
        let mut rewards = Vec::with_capacity(e * n);
        let mut terminations = Vec::with_capacity(e);
        let mut truncations = Vec::with_capacity(e);
        let mut active = Vec::with_capacity(e);
        let mut reset = Vec::with_capacity(e);
        for result in results {
            let out = result.map_err(EpisodeError::into_py)?;
            observations.push(out.output.observations);
            rewards.extend(out.output.rewards);
            truncations.push(vec![out.output.truncated; n]);
            terminations.push(out.output.terminations);
            active.push(out.output.active);
            reset.push(out.reset);
        }
        let infos = PyDict::new(py);
        infos.set_item("active", bool_matrix(py, &active))?;
        infos.set_item(
            "autoreset",
            PyArray1::from_owned_array(py, Array1::from(reset)),
        )?;
        infos.set_item("seeds", seeds_array(py, &state.envs))?;
        let rewards = Array2::from_shape_vec((e, n), rewards).expect("n rewards per env");
        PyTuple::new(
            py,
            [
                observation_array(py, &observations, dim)?.into_any(),
                PyArray2::from_owned_array(py, rewards).into_any(),
                bool_matrix(py, &terminations).into_any(),
                bool_matrix(py, &truncations).into_any(),
                infos.into_any(),
            ],
        )
    }

    /// Every robot's position and velocity (m, m/s) in the world's axes, shape
    /// (num_envs, n_agents, 4): ``x, y, vx, vy`` (row ``e`` flattened is
    /// ``NavigationEnv.state()``), for a centralised critic.
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let state = self.lock()?;
        if state.envs.is_empty() {
            return Err(PyRuntimeError::new_err("call reset() before state()"));
        }
        let rows: Vec<Vec<f64>> = state
            .envs
            .iter()
            .map(|slot| {
                let kinematics = slot.episode.world().kinematics();
                kinematics
                    .iter()
                    .flat_map(|k| [k.position.x, k.position.y, k.velocity.x, k.velocity.y])
                    .collect()
            })
            .collect();
        observation_array(py, &rows, 4)
    }

    /// Worlds in the batch.
    #[getter]
    fn num_envs(&self) -> PyResult<usize> {
        Ok(self.lock()?.num_envs)
    }

    /// Agents (robots) per world.
    #[getter]
    fn n_agents(&self) -> PyResult<usize> {
        Ok(self.lock()?.config.agents)
    }

    /// Each agent's radius (m), shape (n_agents,), float64, by robot id: its group's. The
    /// same for every world.
    #[getter]
    fn radii<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let radii = Array1::from(self.lock()?.groups.radii.clone());
        Ok(PyArray1::from_owned_array(py, radii))
    }

    /// The scenario's robot group names, by group index; ``group_ids`` indexes it.
    #[getter]
    fn groups(&self) -> PyResult<Vec<String>> {
        Ok(self.lock()?.groups.names.clone())
    }

    /// Each agent's group index into ``groups``, shape (n_agents,), int64, by robot id
    /// (-1 for a robot a plugin added). The same for every world.
    #[getter]
    fn group_ids<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let ids = Array1::from(self.lock()?.groups.group_of.clone());
        Ok(PyArray1::from_owned_array(py, ids))
    }

    /// Numbers per agent observation: ``4 + 3 k_obstacles + 5 k_robots`` plus one per
    /// beam with ``rays``.
    #[getter]
    fn observation_dim(&self) -> PyResult<usize> {
        Ok(self.lock()?.config.layout.dim())
    }

    /// Beam ranges per observation (0 without ``rays``).
    #[getter]
    fn rays(&self) -> PyResult<usize> {
        Ok(self.lock()?.config.layout.rays)
    }

    /// Obstacle slots per observation.
    #[getter]
    fn k_obstacles(&self) -> PyResult<usize> {
        Ok(self.lock()?.config.layout.k_obstacles)
    }

    /// Neighbour slots per observation.
    #[getter]
    fn k_robots(&self) -> PyResult<usize> {
        Ok(self.lock()?.config.layout.k_robots)
    }

    /// Neighbours farther than this (m) are not observed.
    #[getter]
    fn robot_range(&self) -> PyResult<f64> {
        Ok(self.lock()?.config.layout.robot_range)
    }

    /// ``"world"`` or ``"robot"``: the axes of observation vectors and actions.
    #[getter]
    fn frame(&self) -> PyResult<&'static str> {
        Ok(self.lock()?.config.layout.frame.name())
    }

    /// Each action component is clipped to ``[-action_bound, action_bound]``.
    #[getter]
    fn action_bound(&self) -> PyResult<f64> {
        Ok(self.lock()?.config.action_bound)
    }

    /// ``"desired_velocity"``, ``"force"`` or ``"wheel_speeds"``.
    #[getter]
    fn action(&self) -> PyResult<&'static str> {
        Ok(self.lock()?.config.action.name())
    }

    /// Environment steps after which every agent is truncated.
    #[getter]
    fn max_steps(&self) -> PyResult<u64> {
        Ok(self.lock()?.config.max_steps)
    }

    /// Simulation steps per environment step.
    #[getter]
    fn frame_skip(&self) -> PyResult<u64> {
        Ok(self.lock()?.config.frame_skip)
    }

    /// Worker threads of the pool the worlds step on.
    #[getter]
    fn threads(&self) -> PyResult<usize> {
        Ok(self.lock()?.threads)
    }

    /// The reward's weights, term name to weight.
    #[getter]
    fn reward_weights<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let weights = self.lock()?.config.weights;
        let dict = PyDict::new(py);
        for (name, w) in weights.named() {
            dict.set_item(name, w)?;
        }
        Ok(dict)
    }

    /// The reward terms and their default weights.
    #[classattr]
    #[pyo3(name = "DEFAULT_REWARD_WEIGHTS")]
    fn default_reward_weights(py: Python<'_>) -> PyResult<Py<PyDict>> {
        let dict = PyDict::new(py);
        for (name, w) in DEFAULT_WEIGHTS {
            dict.set_item(name, w)?;
        }
        Ok(dict.unbind())
    }

    fn __repr__(&self) -> String {
        match self.lock() {
            Ok(s) => format!(
                "BatchedEnv(num_envs={}, n_agents={}, action={:?}, observation_dim={})",
                s.num_envs,
                s.config.agents,
                s.config.action.name(),
                s.config.layout.dim()
            ),
            Err(_) => "BatchedEnv(in use by another thread)".to_string(),
        }
    }
}

/// Steps one world, or resets it when its episode ended in the previous step.
fn step_slot(
    config: &EnvConfig,
    num_envs: u64,
    slot: &mut EnvSlot,
    actions: &[f64],
) -> Result<SlotOutput, EpisodeError> {
    if slot.needs_reset {
        // Each world's seeds stay apart from the others': s + i, s + i + num_envs, ...
        let seed = (slot.episode.seed.wrapping_add(num_envs)) & (i64::MAX as u64);
        let (episode, observations) = Episode::start(config, seed)?;
        let output = StepOutput {
            observations,
            rewards: vec![0.0; config.agents],
            terminations: vec![false; config.agents],
            truncated: false,
            active: episode.active.clone(),
        };
        *slot = EnvSlot {
            episode,
            needs_reset: false,
        };
        return Ok(SlotOutput {
            output,
            reset: true,
        });
    }
    let output = slot.episode.step(config, actions)?;
    slot.needs_reset = slot.episode.is_over(config);
    Ok(SlotOutput {
        output,
        reset: false,
    })
}

/// The speed the default velocity bound is twice of: `|v_des|`, or with goals the
/// fastest desired speed after one step (the goal stage's `v0`), as `NavigationEnv`'s
/// probe measured it.
fn fastest_desired_speed(
    py: Python<'_>,
    probe: &mut EnvWorld,
    scenario: &swarmsim_core::scenario::Scenario,
) -> PyResult<f64> {
    let v = scenario.controller.v_des;
    let mut speed = (v.x * v.x + v.y * v.y).sqrt();
    if probe.goals().iter().any(Option::is_some) {
        py.detach(|| without_panic(|| probe.advance(1).map_err(sim_error)))?;
        let speeds: Vec<f64> = probe
            .desired_velocities()
            .iter()
            .map(|d| (d.x * d.x + d.y * d.y).sqrt())
            .collect();
        // numpy's max is NaN when one is, and Python's max(speed, nan) keeps speed.
        if !speeds.iter().any(|s| s.is_nan()) {
            speed = speeds.into_iter().fold(speed, f64::max);
        }
    }
    Ok(speed)
}

/// The largest `max_wheel_speed` of the robots (the default wheel-speed bound), or an
/// error naming a robot that is not a differential drive.
fn fastest_wheel(probe: &EnvWorld) -> PyResult<f64> {
    let mut fastest: f64 = 0.0;
    for (id, model) in probe.models().into_iter().enumerate() {
        match model {
            KinematicsModel::DifferentialDrive(drive) => {
                fastest = fastest.max(drive.max_wheel_speed.unwrap_or(1.0));
            }
            other => {
                return Err(PyValueError::new_err(format!(
                    "action=\"wheel_speeds\" needs every robot to be a differential drive; \
                     robot {id} is a {}",
                    other.name()
                )));
            }
        }
    }
    Ok(fastest)
}

fn at_least(name: &str, value: i64, min: i64) -> PyResult<usize> {
    if value < min {
        return Err(PyValueError::new_err(format!(
            "{name} must be at least {min}; got {value}"
        )));
    }
    usize::try_from(value)
        .map_err(|_| PyValueError::new_err(format!("{name} is too large: {value}")))
}

/// Each world's seed for `reset(seed)`.
fn seeds_of(seed: Option<&Bound<'_, PyAny>>, num_envs: usize, base: u64) -> PyResult<Vec<u64>> {
    let bad = |what: String| {
        PyValueError::new_err(format!(
            "seed must be None, an int in [0, 2^63) or a sequence of {num_envs} such ints; got {what}"
        ))
    };
    let check = |s: i64| u64::try_from(s).map_err(|_| bad(s.to_string()));
    let Some(seed) = seed.filter(|s| !s.is_none()) else {
        return Ok((0..num_envs as u64)
            .map(|i| base.wrapping_add(i) & (i64::MAX as u64))
            .collect());
    };
    if let Ok(s) = seed.extract::<i64>() {
        let s = check(s)?;
        return Ok((0..num_envs as u64)
            .map(|i| s.wrapping_add(i) & (i64::MAX as u64))
            .collect());
    }
    let list: Vec<i64> = seed.extract().map_err(|_| bad(seed.to_string()))?;
    if list.len() != num_envs {
        return Err(bad(format!("{} seeds", list.len())));
    }
    list.into_iter().map(check).collect()
}

/// The actions as `num_envs * n * 2` numbers, from a float64 or float32 array of shape
/// (num_envs, n, 2).
fn action_values(actions: &Bound<'_, PyAny>, e: usize, n: usize) -> PyResult<Vec<f64>> {
    let expected = format!("actions must be a float64 numpy array of shape ({e}, {n}, 2)");
    let values: (Vec<usize>, Vec<f64>) =
        if let Ok(a) = actions.extract::<PyReadonlyArray3<'_, f64>>() {
            (a.shape().to_vec(), a.as_array().iter().copied().collect())
        } else if let Ok(a) = actions.extract::<PyReadonlyArray3<'_, f32>>() {
            (
                a.shape().to_vec(),
                a.as_array().iter().map(|&x| f64::from(x)).collect(),
            )
        } else {
            let got = match (actions.getattr("dtype"), actions.getattr("shape")) {
                (Ok(dtype), Ok(shape)) => format!("dtype {dtype} and shape {shape}"),
                _ => format!("a {}", actions.get_type().name()?),
            };
            return Err(PyValueError::new_err(format!("{expected}; got {got}")));
        };
    if values.0 != [e, n, 2] {
        return Err(PyValueError::new_err(format!(
            "{expected}; got shape {:?}",
            values.0
        )));
    }
    Ok(values.1)
}

fn observation_array<'py>(
    py: Python<'py>,
    per_env: &[Vec<f64>],
    dim: usize,
) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let n = per_env.first().map_or(0, |o| o.len() / dim);
    let flat: Vec<f64> = per_env.concat();
    let array = Array3::from_shape_vec((per_env.len(), n, dim), flat)
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok(PyArray3::from_owned_array(py, array))
}

fn bool_matrix<'py>(py: Python<'py>, rows: &[Vec<bool>]) -> Bound<'py, PyArray2<bool>> {
    let n = rows.first().map_or(0, Vec::len);
    let array = Array2::from_shape_vec((rows.len(), n), rows.concat()).expect("n per env");
    PyArray2::from_owned_array(py, array)
}

fn seeds_array<'py>(py: Python<'py>, envs: &[EnvSlot]) -> Bound<'py, PyArray1<u64>> {
    let seeds: Array1<u64> = envs.iter().map(|s| s.episode.seed).collect();
    PyArray1::from_owned_array(py, seeds)
}
