"""A PettingZoo ``ParallelEnv`` over any swarmsim scenario: one agent per robot.

Needs the ``learning`` extra (``pip install "./python[learning]"``: pettingzoo and
gymnasium); the base package stays numpy-only.

Each agent's observation (float64; in the world's axes, or with ``frame="robot"`` in a
differential-drive robot's, for observations and vector actions) is, as
``Simulation.observations`` and
``BatchedEnv`` build it (one definition, in Rust):

- its own velocity (2),
- the vector to its goal (2; zero for a robot without one),
- for the ``k_obstacles`` (default 1) closest sensed obstacles, the collision vector and
  a mask (3 each; zeros and mask 0 where fewer are sensed),
- for the ``k_robots`` nearest other robots within ``robot_range``, their position and
  velocity relative to it and a mask (5 each; zeros and mask 0 where fewer are in range),
- with ``rays``, the ray sensor's beam ranges (one per beam),

so ``4 + 3 k_obstacles + 5 k_robots`` (+ beams) numbers. An action is, per ``action``:

- ``"desired_velocity"`` (default): the velocity (m/s) the paper's law regulates to,
  keeping its obstacle term, so a policy learns on top of the safety filter;
- ``"force"``: the force (N) itself, in place of the paper's law (the scenario gets a
  ``[plugins.external]`` table); actuator limits still apply;
- ``"wheel_speeds"``: left and right wheel speeds (m/s) of differential-drive robots
  (bound: their ``max_wheel_speed``).

Rewards are sums of documented terms with weights (``reward_weights``, defaults in
:data:`DEFAULT_REWARD_WEIGHTS`): progress toward the goal (m), arrival (once), robot-robot
and robot-obstacle collisions (rapier contacts that started, each counted for every robot
in it), time (per step) and control effort (squared action norm). An agent terminates when
it arrives; every agent is truncated after ``max_steps`` steps (default: the scenario's
duration). The same seed gives the same episode.
"""

from __future__ import annotations

import functools
import pathlib
from typing import Any, Optional

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from ._swarmsim import BatchedEnv, Simulation

#: Weights of the reward terms; ``reward_weights`` replaces any of them. Defined in Rust
#: with the terms, which :class:`swarmsim.BatchedEnv` computes the same way.
DEFAULT_REWARD_WEIGHTS = dict(BatchedEnv.DEFAULT_REWARD_WEIGHTS)

ACTIONS = ("desired_velocity", "force", "wheel_speeds")
FRAMES = ("world", "robot")


class NavigationEnv(ParallelEnv):
    """One agent per robot of ``scenario`` (a path or TOML text).

    ``frame_skip`` simulation steps pass per environment step, with the action held.
    ``action_bound`` bounds each action component (m/s for desired velocities, N for
    forces); by default twice the scenario's ``[goals] v0`` (or ``|v_des|``, at least
    0.1 m/s) for velocities and 1 N for forces.
    """

    metadata = {"name": "swarmsim_navigation_v0", "render_modes": []}

    def __init__(
        self,
        scenario: str | pathlib.Path,
        *,
        action: str = "desired_velocity",
        k_obstacles: int = 1,
        k_robots: int = 4,
        robot_range: Optional[float] = None,
        rays: bool = False,
        frame: str = "world",
        frame_skip: int = 10,
        max_steps: Optional[int] = None,
        action_bound: Optional[float] = None,
        reward_weights: Optional[dict[str, float]] = None,
        overrides: Optional[dict[str, Any]] = None,
        threads: Optional[int] = None,
    ):
        if action not in ACTIONS:
            raise ValueError(f"action must be one of {ACTIONS}; got {action!r}")
        if frame not in FRAMES:
            raise ValueError(f"frame must be one of {list(FRAMES)}; got {frame!r}")
        if k_obstacles < 0 or k_robots < 0 or frame_skip < 1:
            raise ValueError("k_obstacles and k_robots must be >= 0 and frame_skip >= 1")
        unknown = set(reward_weights or {}) - set(DEFAULT_REWARD_WEIGHTS)
        if unknown:
            raise ValueError(
                f"unknown reward terms {sorted(unknown)}; the terms are {sorted(DEFAULT_REWARD_WEIGHTS)}"
            )
        path = pathlib.Path(str(scenario))
        text = path.read_text() if "\n" not in str(scenario) and path.is_file() else str(scenario)
        if action == "force" and "[plugins.external]" not in text:
            text += "\n[plugins.external]\n"
        self._text = text
        self._action = action
        self._k = k_robots
        self._k_obstacles = k_obstacles
        self._rays = rays
        self._frame = frame
        self._frame_skip = frame_skip
        self._overrides = dict(overrides or {})
        self._threads = threads
        self.weights = {**DEFAULT_REWARD_WEIGHTS, **(reward_weights or {})}

        probe = Simulation(text, self._overrides, threads)
        params = probe.parameters
        self._n = probe.robots
        # The scenario's entries give every episode's robots in one order, whatever the
        # seed, so the groups are read once.
        self._radii = probe.radii
        self._groups = probe.groups
        self._group_ids = probe.group_ids
        self._range = (
            robot_range
            if robot_range is not None
            else 2 * params["radius"] + params["sensing_range"]
        )
        self._dim = self._observe(probe).shape[1]
        goals = probe.goals
        speed = float(np.linalg.norm(params["v_des"]))
        if np.isfinite(goals).any():
            # The goal stage's preferred speed is not among the parameters; the largest
            # desired speed it asks for once the robots move is v0.
            probe.step(1)
            speed = max(speed, float(np.linalg.norm(probe.desired_velocities, axis=1).max()))
        if action == "wheel_speeds":
            wheels = probe.max_wheel_speeds
            holonomic = np.flatnonzero(np.isnan(wheels))
            if holonomic.size:
                raise ValueError(
                    'action="wheel_speeds" needs every robot to be a differential drive; '
                    f"robot {holonomic[0]} is not"
                )
            if action_bound is None:
                action_bound = float(wheels.max())
        if action_bound is None:
            action_bound = 2 * max(speed, 0.1) if action == "desired_velocity" else 1.0
        self.action_bound = float(action_bound)
        self.max_steps = (
            max_steps if max_steps is not None else probe.total_steps // frame_skip
        )
        if self.max_steps * frame_skip > probe.total_steps:
            raise ValueError(
                f"max_steps * frame_skip = {self.max_steps * frame_skip} exceeds the scenario's "
                f"{probe.total_steps} steps; override simulation.duration"
            )
        self.possible_agents = [f"robot_{i}" for i in range(self._n)]
        self.agents: list[str] = []
        self._sim: Optional[Simulation] = None

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Box:
        return spaces.Box(-np.inf, np.inf, shape=(self._dim,), dtype=np.float64)

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Box:
        b = self.action_bound
        return spaces.Box(-b, b, shape=(2,), dtype=np.float64)

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        overrides = dict(self._overrides)
        if seed is not None:
            overrides["simulation.seed"] = int(seed)
        self._sim = Simulation(self._text, overrides, self._threads)
        self._steps = 0
        self._arrived = self._sim.arrived.copy()
        self._distance = self._goal_distance()
        self.agents = [a for i, a in enumerate(self.possible_agents) if not self._arrived[i]]
        observations = self._observations()
        return {a: observations[a] for a in self.agents}, {a: {} for a in self.agents}

    def step(self, actions: dict[str, np.ndarray]):
        sim = self._sim
        if sim is None:
            raise RuntimeError("call reset() before step()")
        command = np.zeros((self._n, 2))
        for agent, a in actions.items():
            i = self.possible_agents.index(agent)
            command[i] = np.clip(np.asarray(a, dtype=np.float64), -self.action_bound, self.action_bound)
        # Clipped in the observation's axes, applied in the world's (as BatchedEnv does).
        if self._action == "wheel_speeds":
            sim.set_wheel_speeds(command)
        else:
            applied = sim.in_world_axes(command) if self._frame == "robot" else command
            if self._action == "force":
                sim.set_forces(applied)
            else:
                sim.set_desired_velocities(applied)
        sim.step(self._frame_skip)
        self._steps += 1
        robot_hits = np.zeros(self._n)
        obstacle_hits = np.zeros(self._n)
        for e in sim.events():
            if e["kind"] == "robot_robot":
                robot_hits[e["robot"]] += 1
                robot_hits[e["other"]] += 1
            elif e["kind"] == "robot_obstacle":
                obstacle_hits[e["robot"]] += 1
        distance = self._goal_distance()
        arrived = sim.arrived
        newly = arrived & ~self._arrived
        w = self.weights
        reward = (
            w["progress"] * (self._distance - distance)
            + w["arrival"] * newly
            + w["robot_collision"] * robot_hits
            + w["obstacle_collision"] * obstacle_hits
            + w["time"]
            + w["effort"] * (command**2).sum(axis=1)
        )
        self._distance = distance
        self._arrived = arrived.copy()
        observations = self._observations()
        truncated = self._steps >= self.max_steps
        live = self.agents
        out = (
            {a: observations[a] for a in live},
            {a: float(reward[self.possible_agents.index(a)]) for a in live},
            {a: bool(arrived[self.possible_agents.index(a)]) for a in live},
            {a: truncated for a in live},
            {a: {"arrived": bool(arrived[self.possible_agents.index(a)])} for a in live},
        )
        self.agents = [] if truncated else [a for a in live if not out[2][a]]
        return out

    @property
    def radii(self) -> np.ndarray:
        """Each agent's radius (m), (N,) float64 in ``possible_agents`` order."""
        return self._radii.copy()

    @property
    def groups(self) -> list[str]:
        """The scenario's robot group names, by group index (``[robot]``'s first)."""
        return list(self._groups)

    @property
    def group_ids(self) -> np.ndarray:
        """Each agent's index into ``groups``, (N,) int64 in ``possible_agents`` order."""
        return self._group_ids.copy()

    def agent_group(self, agent: str) -> str:
        """The name of ``agent``'s group."""
        return self._groups[self._group_ids[self.possible_agents.index(agent)]]

    @property
    def simulation(self) -> Simulation:
        """The episode's simulation (positions, collisions, ``summary()`` and the rest)."""
        if self._sim is None:
            raise RuntimeError("call reset() first")
        return self._sim

    def state(self) -> np.ndarray:
        """Every robot's position and velocity, (N, 4) flattened."""
        sim = self._sim
        if sim is None:
            raise RuntimeError("call reset() before state()")
        return np.concatenate([sim.positions, sim.velocities], axis=1).ravel()

    def _goal_distance(self) -> np.ndarray:
        offset = self._sim.goals - self._sim.positions
        return np.where(np.isfinite(offset).all(axis=1), np.linalg.norm(np.nan_to_num(offset), axis=1), 0.0)

    def _observe(self, sim: Simulation) -> np.ndarray:
        return sim.observations(
            k_obstacles=self._k_obstacles,
            k_robots=self._k,
            robot_range=self._range,
            rays=self._rays,
            frame=self._frame,
        )

    def _observations(self) -> dict[str, np.ndarray]:
        rows = self._observe(self._sim)
        return {a: rows[i] for i, a in enumerate(self.possible_agents)}
