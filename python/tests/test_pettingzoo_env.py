"""The PettingZoo environment: PettingZoo's own API test, seeding, and rewards against a
hand computation."""

import numpy as np
import pytest

pettingzoo = pytest.importorskip("pettingzoo", reason="the learning extra (pettingzoo) is not installed")
from pettingzoo.test import parallel_api_test  # noqa: E402

from swarmsim.pettingzoo_env import DEFAULT_REWARD_WEIGHTS, NavigationEnv  # noqa: E402

from conftest import scenario  # noqa: E402

SWAP = """
name = "four-swap"
[simulation]
dt = 0.01
duration = 60.0
seed = 3
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.3
[[spawn]]
kind = "disk"
count = 4
center = [0.0, 0.0]
radius = 1.0
min_spacing = 0.4
goal = { rule = "antipodal" }
"""

HEAD_ON = """
name = "head-on"
[simulation]
dt = 0.01
duration = 20.0
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = false
[goals]
v0 = 0.2
[[robots]]
position = [-0.5, 0.0]
goal = [1.0, 0.0]
[[robots]]
position = [0.5, 0.0]
goal = [-1.0, 0.0]
"""


def test_parallel_api_test_passes():
    parallel_api_test(NavigationEnv(SWAP, k_robots=3), num_cycles=200)


def test_spaces_are_the_same_objects_and_hold_every_observation():
    env = NavigationEnv(SWAP, k_robots=5)  # more slots than neighbours: padding
    assert env.observation_space("robot_0") is env.observation_space("robot_0")
    assert env.action_space("robot_1") is env.action_space("robot_1")
    observations, _ = env.reset(seed=1)
    for _ in range(20):
        for agent, obs in observations.items():
            assert obs.shape == (7 + 5 * 5,)
            assert env.observation_space(agent).contains(obs)
        actions = {a: env.action_space(a).sample() for a in env.agents}
        observations, *_ = env.step(actions)


def episode(env, seed):
    observations, _ = env.reset(seed=seed)
    trace = []
    rng = np.random.default_rng(0)
    while env.agents:
        actions = {a: rng.uniform(-0.3, 0.3, 2) for a in env.agents}
        observations, rewards, *_ = env.step(actions)
        trace.append((sorted(observations.items()), sorted(rewards.items())))
    return trace


def test_the_same_seed_gives_the_same_episode():
    env = NavigationEnv(SWAP, max_steps=60)
    first = episode(env, seed=7)
    second = episode(env, seed=7)
    assert len(first) == 60
    for (o1, r1), (o2, r2) in zip(first, second):
        assert r1 == r2
        for (a1, x1), (a2, x2) in zip(o1, o2):
            assert a1 == a2 and np.array_equal(x1, x2)
    other = episode(NavigationEnv(SWAP, max_steps=60), seed=8)
    assert other[0][0][0][1].tolist() != first[0][0][0][1].tolist(), "another seed, other starts"


def test_rewards_equal_the_terms_computed_by_hand():
    env = NavigationEnv(HEAD_ON, action="force", k_robots=1, frame_skip=5)
    env.reset()
    state = env.state().reshape(2, 4)
    goals = np.array([[1.0, 0.0], [-1.0, 0.0]])
    before = np.linalg.norm(goals - state[:, :2], axis=1)
    push = {"robot_0": np.array([1.0, 0.0]), "robot_1": np.array([-1.0, 0.0])}
    counted = 0
    for _ in range(200):
        _, rewards, _, _, _ = env.step(push)
        state = env.state().reshape(2, 4)
        after = np.linalg.norm(goals - state[:, :2], axis=1)
        total = env.simulation.collisions["robot_robot"]
        hits, counted = total - counted, total
        w = DEFAULT_REWARD_WEIGHTS
        for i, agent in enumerate(["robot_0", "robot_1"]):
            expected = (
                w["progress"] * (before[i] - after[i])
                + w["time"]
                + w["robot_collision"] * hits
            )
            assert rewards[agent] == pytest.approx(expected, abs=1e-12), (agent, total)
        before = after
        if counted:
            break
    collided = counted > 0
    assert collided, "driven head on without avoidance, the two robots must touch"


def test_bad_arguments_are_value_errors():
    with pytest.raises(ValueError, match="action must be one of"):
        NavigationEnv(SWAP, action="wheels")
    with pytest.raises(ValueError, match="unknown reward terms"):
        NavigationEnv(SWAP, reward_weights={"speed": 1.0})
    with pytest.raises(ValueError, match="exceeds the scenario"):
        NavigationEnv(SWAP, max_steps=10_000)
    env = NavigationEnv(scenario("paper/fig12_four_convex.toml"))
    assert env.possible_agents == ["robot_0"]
