"""Robot groups in the learning environments: each agent's radius, group name and group
index, from NavigationEnv, BatchedEnv and NavigationVectorEnv, equal to the episode's
Simulation and the same whatever the seed."""

import numpy as np
import pytest

pytest.importorskip("pettingzoo", reason="the learning extra (pettingzoo) is not installed")
pytest.importorskip("gymnasium", reason="the learning extra (gymnasium) is not installed")

from swarmsim import BatchedEnv  # noqa: E402
from swarmsim.pettingzoo_env import NavigationEnv  # noqa: E402
from swarmsim.vector_env import NavigationVectorEnv  # noqa: E402

# One small single integrator listed by itself (robot 0: listed robots come first), two
# large robots spawned, then three of [robot] (group 0), each 2 m from its goal; the
# jitter makes the seed move the spawned robots.
MIXED = """
name = "mixed-groups"
[simulation]
dt = 0.01
duration = 10.0
seed = 4
[robot]
radius = 0.05
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.2
[[spawn]]
kind = "grid"
count = 2
min = [0.0, 4.0]
max = [1.0, 5.0]
min_spacing = 0.5
jitter = 0.05
group = "large"
robot_radius = 0.2
mass = 3.0
goal = { rule = "offset", offset = [2.0, 0.0] }
[[spawn]]
kind = "grid"
count = 3
min = [0.0, 0.0]
max = [1.0, 2.0]
min_spacing = 0.5
jitter = 0.05
goal = { rule = "offset", offset = [2.0, 0.0] }
[[robots]]
position = [0.0, -2.0]
goal = [2.0, -2.0]
group = "small"
radius = 0.03
kinematics = "single-integrator"
"""

GROUPS = ["default", "small", "large"]
IDS = [1, 2, 2, 0, 0, 0]
RADII = [0.03, 0.2, 0.2, 0.05, 0.05, 0.05]


def test_navigation_env_gives_each_agents_group_and_radius():
    env = NavigationEnv(MIXED, frame_skip=5)
    assert env.groups == GROUPS
    ids = env.group_ids
    assert ids.dtype == np.int64 and ids.tolist() == IDS
    radii = env.radii
    assert radii.dtype == np.float64 and radii.tolist() == RADII
    assert [env.agent_group(a) for a in env.possible_agents] == [GROUPS[i] for i in IDS]
    first = None
    for seed in (1, 2):
        env.reset(seed=seed)
        sim = env.simulation
        if first is None:
            first = sim.positions
        else:
            assert not np.array_equal(first, sim.positions), "the seed must move the robots"
        # The episode's world agrees, whatever the seed.
        assert sim.groups == env.groups
        assert np.array_equal(sim.group_ids, env.group_ids)
        assert np.array_equal(sim.radii, env.radii)
    # Copies: writing to one leaves the env's own.
    env.radii[0] = 9.0
    assert env.radii[0] == 0.03


def test_batched_env_gives_the_groups_shared_by_its_worlds():
    batch = BatchedEnv(MIXED, 3, frame_skip=5)
    assert batch.groups == GROUPS
    ids = batch.group_ids
    assert ids.dtype == np.int64 and ids.shape == (batch.n_agents,) and ids.tolist() == IDS
    radii = batch.radii
    assert radii.dtype == np.float64 and radii.tolist() == RADII
    batch.reset(seed=[5, 6, 7])
    state = batch.state()
    assert not np.array_equal(state[0], state[1])
    # The groups are the scenario's order of entries, not the worlds' seeds.
    assert batch.group_ids.tolist() == IDS and batch.radii.tolist() == RADII
    vector = NavigationVectorEnv(MIXED, 2, frame_skip=5)
    assert vector.groups == GROUPS
    assert vector.group_ids.tolist() == IDS and vector.radii.tolist() == RADII


def test_a_single_group_scenario_has_only_the_default_group():
    plain = MIXED.split("[[robots]]")[0]
    plain = plain.replace('group = "large"\nrobot_radius = 0.2\nmass = 3.0\n', "")
    batch = BatchedEnv(plain, 1, frame_skip=5)
    assert batch.groups == ["default"]
    assert batch.group_ids.tolist() == [0] * 5
    assert batch.radii.tolist() == [0.05] * 5
    env = NavigationEnv(plain, frame_skip=5)
    assert env.groups == ["default"] and env.group_ids.tolist() == [0] * 5
