"""The shared-policy wrapper of python/examples/ppo_swap.py: one slot per agent, black
death after an arrival, truncation at the world's reset, and a short PPO update over it.
Needs stable-baselines3 (and torch), which the learning extra does not install."""

import pathlib
import sys

import numpy as np
import pytest

pytest.importorskip("pettingzoo", reason="the learning extra (pettingzoo) is not installed")
pytest.importorskip(
    "stable_baselines3", reason="stable-baselines3 is not installed (python/examples/ppo_swap.py needs it)"
)

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "examples"))
import ppo_swap  # noqa: E402

# Robot 0 is 0.5 m from its goal, robot 1 1.0 m: robot 0 arrives first.
TWO = """
name = "two-goals"
[simulation]
dt = 0.01
duration = 60.0
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.0, 0.0]
[goals]
v0 = 0.1
arrival_radius = 0.1
[[robots]]
position = [0.0, 0.0]
goal = [0.5, 0.0]
[[robots]]
position = [0.0, 2.0]
goal = [1.0, 2.0]
"""


def toward_goal(obs: np.ndarray) -> np.ndarray:
    """Full speed (+1 in the normalised action) along each slot's goal vector."""
    to_goal = obs[:, 2:4]
    norm = np.linalg.norm(to_goal, axis=1, keepdims=True)
    return np.where(norm > 0, to_goal / np.maximum(norm, 1e-12), 0.0).astype(np.float32)


def test_an_arrived_slot_gets_black_death_until_its_world_resets():
    venv = ppo_swap.SharedPolicyVecEnv(TWO, 1, seed=5, k_robots=1, frame_skip=10, max_steps=500)
    obs = venv.reset()
    first = obs.copy()
    assert obs.shape == (2, 12) and obs.dtype == np.float32
    arrived_at = {}
    for t in range(200):
        action = toward_goal(obs)
        venv.step_async(action)
        obs, rewards, dones, infos = venv.step_wait()
        for k in np.flatnonzero(dones):
            arrived_at.setdefault(k, (t, dict(infos[k])))
        if 0 in arrived_at and 1 not in arrived_at and t > arrived_at[0][0]:
            # Robot 0 arrived earlier: zero observation, zero reward, not done.
            assert not obs[0].any() and rewards[0] == 0.0 and not dones[0]
        if 1 in arrived_at:
            break
    t0, info0 = arrived_at[0]
    t1, info1 = arrived_at[1]
    assert t0 < t1
    assert info0["TimeLimit.truncated"] is False and info0["terminal_observation"].any()
    assert info1["TimeLimit.truncated"] is False
    # The world reset at robot 1's arrival: robot 0's padding episode ended with it, as a
    # truncation, and both slots start over from the scenario's start.
    assert dones[0] and infos[0]["TimeLimit.truncated"] is True
    np.testing.assert_array_equal(obs, first)
    (episode,) = venv.episodes
    assert episode["success"] == 1.0 and episode["robot_collisions"] == 0
    assert episode["length"] == t1 + 1
    assert episode["env_steps"] == 2 * (t1 + 1)


def test_ppo_updates_a_shared_policy_over_the_swap():
    import torch
    from stable_baselines3 import PPO

    torch.set_num_threads(1)
    venv = ppo_swap.SharedPolicyVecEnv(ppo_swap.SCENARIO, 1, seed=1, **ppo_swap.ENV_KWARGS)
    model = PPO("MlpPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=1, device="cpu")
    before = [p.detach().clone() for p in model.policy.parameters()]
    model.learn(total_timesteps=2 * 64 * venv.num_envs)
    assert venv.total_steps == 2 * 64 * venv.num_envs
    assert any(not torch.equal(a, b) for a, b in zip(before, model.policy.parameters()))
