"""A Gymnasium ``VectorEnv`` over :class:`swarmsim.BatchedEnv`: ``num_envs`` worlds stepped
together in Rust, each sub-environment one whole swarm.

Needs the ``learning`` extra (gymnasium). Gymnasium's vector API is single-agent: one
reward and one ``terminated``/``truncated`` flag per sub-environment. A multi-agent batch
fits it as a *joint* environment per world, which is the closest fit that keeps every
agent's data:

- observation: ``(n_agents, observation_dim)`` per world, so ``(num_envs, n_agents,
  observation_dim)`` in all (``swarmsim.pettingzoo_env.NavigationEnv``'s observations,
  stacked by robot id); action: ``(n_agents, 2)`` per world;
- reward: the sum of the agents' rewards (agents that arrived earlier add 0); each
  agent's own reward is in ``infos["agent_rewards"]`` ``(num_envs, n_agents)``, for
  parameter-shared multi-agent training;
- terminated: every agent of the world has arrived; truncated: ``max_steps`` reached;
  ``infos["agent_terminations"]`` and ``infos["active"]`` (the agents the step was for)
  give them per agent;
- autoreset: Gymnasium's default ``AutoresetMode.NEXT_STEP``. The step that ends an
  episode returns its last observations; the next step resets that world (its action
  is ignored; reward 0, not terminated or truncated; ``infos["autoreset"]`` says which).
  ``reset(seed=s)`` gives world ``i`` the seed ``s + i``; each autoreset adds
  ``num_envs`` to the world's seed, so ``s + i + k num_envs`` starts its ``k``-th
  later episode (``infos["seeds"]``). ``reset()`` without a seed uses the scenario's
  ``simulation.seed`` as ``s``, so runs repeat.

Flattening agents into sub-environments instead (``num_envs * n_agents`` single-agent
environments) would break Gymnasium's contract: agents of one world cannot reset on
their own.
"""

from __future__ import annotations

import pathlib
from typing import Any, Optional

import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ._swarmsim import BatchedEnv


class NavigationVectorEnv(VectorEnv):
    """``num_envs`` worlds of ``scenario`` (a path or TOML text), one joint environment
    each; the keyword arguments are :class:`swarmsim.BatchedEnv`'s."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, scenario: str | pathlib.Path, num_envs: int, **kwargs: Any):
        self.batch = BatchedEnv(scenario, num_envs, **kwargs)
        self.num_envs = num_envs
        n, dim, bound = self.batch.n_agents, self.batch.observation_dim, self.batch.action_bound
        self.single_observation_space = spaces.Box(-np.inf, np.inf, shape=(n, dim), dtype=np.float64)
        self.single_action_space = spaces.Box(-bound, bound, shape=(n, 2), dtype=np.float64)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.render_mode = None

    @property
    def radii(self) -> np.ndarray:
        """Each agent's radius (m), (n_agents,) float64, the same in every world."""
        return self.batch.radii

    @property
    def groups(self) -> list[str]:
        """The scenario's robot group names, by group index (``[robot]``'s first)."""
        return self.batch.groups

    @property
    def group_ids(self) -> np.ndarray:
        """Each agent's index into ``groups``, (n_agents,) int64, the same in every world."""
        return self.batch.group_ids

    def reset(self, *, seed: Optional[int | list[int]] = None, options: Optional[dict] = None):
        observations, infos = self.batch.reset(seed)
        return observations, self._with_masks(infos)

    def step(self, actions: np.ndarray):
        observations, rewards, terminations, truncations, infos = self.batch.step(
            np.asarray(actions, dtype=np.float64)
        )
        infos["agent_rewards"] = rewards
        infos["agent_terminations"] = terminations
        return (
            observations,
            rewards.sum(axis=1),
            terminations.all(axis=1),
            truncations.any(axis=1),
            self._with_masks(infos),
        )

    def _with_masks(self, infos: dict) -> dict:
        # Gymnasium's vector infos: every key has a `_key` mask of the worlds it is for.
        for key in list(infos):
            infos[f"_{key}"] = np.ones(self.num_envs, dtype=bool)
        return infos
