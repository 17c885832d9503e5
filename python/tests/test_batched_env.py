"""The batched environment: each world equals a PettingZoo NavigationEnv with its seed,
number for number; the thread count changes nothing; spaces, autoreset, Gymnasium's
vector API and argument checks."""

import hashlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

pytest.importorskip("pettingzoo", reason="the learning extra (pettingzoo) is not installed")
gymnasium = pytest.importorskip("gymnasium", reason="the learning extra (gymnasium) is not installed")

import swarmsim  # noqa: E402
from swarmsim import BatchedEnv  # noqa: E402
from swarmsim.pettingzoo_env import NavigationEnv  # noqa: E402
from swarmsim.vector_env import NavigationVectorEnv  # noqa: E402

from test_pettingzoo_env import HEAD_ON, SWAP  # noqa: E402
from conftest import scenario  # noqa: E402

# Six robots cross a disk past an ellipse: obstacle percepts, robot neighbours, arrivals.
CROSSING = """
name = "crossing"
[simulation]
dt = 0.01
duration = 40.0
seed = 11
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.4
[[spawn]]
kind = "disk"
count = 6
center = [0.0, 0.0]
radius = 1.6
min_spacing = 0.5
goal = { rule = "antipodal" }
[[obstacles]]
shape = "ellipse"
center = [0.0, 0.0]
semi_axes = [0.4, 0.25]
"""


def noisy_goal_seeking(rng, obs, bound):
    """Toward the goal at up to 0.4 m/s, plus noise; some components exceed the bound and
    are clipped."""
    to_goal = obs[:, :, 2:4]
    speed = np.linalg.norm(to_goal, axis=2, keepdims=True)
    return 0.4 * to_goal / np.maximum(speed, 0.4) + rng.uniform(-bound, bound, to_goal.shape)


def compare_with_navigation_envs(scenario, seeds, steps, policy=None, **kwargs):
    """Steps a batch and one NavigationEnv per seed with the same actions; asserts every
    observation, reward, termination and truncation is the same float, bit for bit.
    Returns the number of agent values compared and the largest mask counts seen."""
    batch = BatchedEnv(scenario, len(seeds), **kwargs)
    envs = [NavigationEnv(scenario, **kwargs) for _ in seeds]
    obs, infos = batch.reset(seed=list(seeds))
    singles = [env.reset(seed=s)[0] for env, s in zip(envs, seeds)]
    names = envs[0].possible_agents
    compared = 0
    seen = {"obstacle": 0, "neighbours": 0, "arrived": 0, "robot_hits": 0}
    for e, single in enumerate(singles):
        assert [a for i, a in enumerate(names) if infos["active"][e, i]] == envs[e].agents
        for i, agent in enumerate(names):
            if agent in single:
                assert np.array_equal(obs[e, i], single[agent]), (e, agent)
    rng = np.random.default_rng(5)
    for step in range(steps):
        actions = (policy or noisy_goal_seeking)(rng, obs, batch.action_bound)
        obs, rewards, terms, truncs, infos = batch.step(actions)
        assert not infos["autoreset"].any()
        for e, env in enumerate(envs):
            live = list(env.agents)
            o, r, te, tr, _ = env.step({a: actions[e, names.index(a)] for a in live})
            assert [a for i, a in enumerate(names) if infos["active"][e, i]] == live
            for agent in live:
                i = names.index(agent)
                assert np.array_equal(obs[e, i], o[agent]), (step, e, agent, obs[e, i] - o[agent])
                assert rewards[e, i] == r[agent], (step, e, agent)
                assert bool(terms[e, i]) == te[agent] and bool(truncs[e, i]) == tr[agent]
                compared += 1
                seen["obstacle"] += int(o[agent][6])
                seen["neighbours"] += int(o[agent][11::5].sum())
            assert np.array_equal(batch.state()[e].ravel(), env.state())
            seen["arrived"] += int(sum(te.values()))
            seen["robot_hits"] = max(seen["robot_hits"], env.simulation.collisions["robot_robot"])
            if not env.agents:
                return compared, seen
    return compared, seen


def test_each_world_equals_a_navigation_env_with_its_seed():
    compared, seen = compare_with_navigation_envs(CROSSING, [3, 8, 21], 400, k_robots=3)
    assert compared > 1500
    assert seen["obstacle"] > 0 and seen["neighbours"] > 0 and seen["arrived"] > 0, seen


def test_force_actions_and_collisions_equal_the_navigation_env():
    def head_on(rng, obs, bound):
        return np.array([[[1.0, 0.0], [-1.0, 0.0]]]) + rng.uniform(-0.1, 0.1, (1, 2, 2))

    compared, seen = compare_with_navigation_envs(
        HEAD_ON, [0], 200, head_on, action="force", k_robots=1, frame_skip=5
    )
    assert compared > 0 and seen["robot_hits"] > 0, seen


def test_the_default_bounds_and_limits_are_the_navigation_env_s():
    for scenario in (SWAP, CROSSING):
        batch, env = BatchedEnv(scenario, 2), NavigationEnv(scenario)
        assert batch.action_bound == env.action_bound
        assert batch.max_steps == env.max_steps
        assert batch.robot_range == env._range
        assert batch.n_agents == len(env.possible_agents)
    assert BatchedEnv.DEFAULT_REWARD_WEIGHTS == swarmsim.pettingzoo_env.DEFAULT_REWARD_WEIGHTS


def episode_digest(threads):
    """Runs a batch in a fresh process (the pool is sized once per process) with
    `threads` threads and returns a digest of everything it produced."""
    script = textwrap.dedent(
        f"""
        import hashlib, numpy as np, swarmsim
        batch = swarmsim.BatchedEnv({CROSSING!r}, 4, k_robots=2, max_steps=30, threads={threads})
        assert batch.threads == {threads}
        h = hashlib.sha256()
        obs, infos = batch.reset(seed=40)
        h.update(obs.tobytes())
        rng = np.random.default_rng(1)
        for _ in range(70):  # crosses two autoresets
            out = batch.step(rng.uniform(-0.5, 0.5, (4, 6, 2)))
            for a in out[:4]:
                h.update(a.tobytes())
            h.update(out[4]["seeds"].tobytes())
        print(h.hexdigest())
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True)
    return done.stdout.strip()


def test_the_same_seed_gives_the_same_batch_for_one_and_two_threads():
    one, two = episode_digest(1), episode_digest(2)
    assert len(one) == 64 and one == two


def test_autoreset_starts_the_next_seed_on_the_step_after_the_end():
    batch = BatchedEnv(SWAP, 2, max_steps=4)
    obs, infos = batch.reset(seed=10)
    assert infos["seeds"].tolist() == [10, 11]
    zeros = np.zeros((2, 4, 2))
    for step in range(1, 5):
        obs, rewards, terms, truncs, infos = batch.step(zeros)
        assert truncs.all() == (step == 4) and not infos["autoreset"].any()
    last = obs.copy()
    # The reset step: actions are ignored (NaN allowed), the worlds start seeds 12 and 13.
    obs, rewards, terms, truncs, infos = batch.step(np.full((2, 4, 2), np.nan))
    assert infos["autoreset"].all() and infos["seeds"].tolist() == [12, 13]
    assert not terms.any() and not truncs.any() and (rewards == 0).all()
    assert not np.array_equal(obs, last)
    for e, seed in enumerate([12, 13]):
        fresh, _ = NavigationEnv(SWAP, max_steps=4).reset(seed=seed)
        for i in range(4):
            assert np.array_equal(obs[e, i], fresh[f"robot_{i}"])
    obs, rewards, *_ , infos = batch.step(zeros)
    assert not infos["autoreset"].any() and (rewards != 0).all()


def test_a_world_whose_agents_all_arrived_resets_alone():
    batch = BatchedEnv(SWAP, 2)
    obs, _ = batch.reset(seed=[1, 2])
    for _ in range(batch.max_steps - 1):
        # World 0 heads for the goals (the paper's law keeps them apart); world 1 stands.
        to_goal = obs[:, :, 2:4]
        speed = np.linalg.norm(to_goal, axis=2, keepdims=True)
        actions = 0.3 * to_goal / np.maximum(speed, 0.3)
        actions[1] = 0.0
        obs, rewards, terms, truncs, infos = batch.step(actions)
        if terms[0].all():
            break
    assert terms[0].all() and not truncs.any() and not terms[1].any()
    obs, rewards, terms, truncs, infos = batch.step(np.zeros((2, 4, 2)))
    assert infos["autoreset"].tolist() == [True, False]
    assert infos["seeds"].tolist() == [3, 2]
    assert infos["active"][0].all() and (rewards[0] == 0).all() and (rewards[1] != 0).all()


def test_spaces_hold_every_value_produced_including_padding():
    env = NavigationVectorEnv(SWAP, 3, k_robots=5, max_steps=12)  # 5 slots, 3 neighbours
    obs, infos = env.reset(seed=0)
    assert obs.shape == (3, 4, 7 + 5 * 5) and obs.dtype == np.float64
    padded = 0
    for _ in range(30):
        assert env.observation_space.contains(obs)
        padded += int((obs[:, :, 7:].reshape(3, 4, 5, 5)[..., 4] == 0).sum())
        actions = env.action_space.sample()
        assert env.action_space.contains(actions)
        obs, reward, terminated, truncated, infos = env.step(actions)
        assert reward.shape == (3,) and terminated.shape == (3,) and truncated.shape == (3,)
        assert np.array_equal(reward, infos["agent_rewards"].sum(axis=1))
        assert infos["agent_rewards"].shape == (3, 4) and infos["_agent_rewards"].all()
    assert padded > 0


def test_gymnasium_vector_wrappers_run_on_it():
    from gymnasium.wrappers.vector import RecordEpisodeStatistics

    env = RecordEpisodeStatistics(NavigationVectorEnv(SWAP, 2, max_steps=5))
    assert env.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    env.reset(seed=3)
    episodes = []
    for _ in range(12):
        *_, infos = env.step(env.action_space.sample())
        if "episode" in infos:
            episodes.append(infos["episode"]["l"][infos["_episode"]].tolist())
    assert episodes == [[5, 5], [5, 5]]


def test_bad_arguments_are_refused_with_their_names():
    cases = [
        (dict(num_envs=0), "num_envs must be at least 1; got 0"),
        (dict(action="wheels"), "action must be one of"),
        (dict(k_robots=-1), "k_robots must be at least 0; got -1"),
        (dict(frame_skip=0), "frame_skip must be at least 1; got 0"),
        (dict(max_steps=0), "max_steps must be at least 1"),
        (dict(max_steps=10_000), "exceeds the scenario's 6000 steps"),
        (dict(reward_weights={"speed": 1.0}), r"unknown reward terms \['speed'\]"),
        (dict(reward_weights={"time": float("nan")}), "reward weight \"time\" must be finite"),
        (dict(robot_range=float("inf")), "robot_range must be a finite number"),
        (dict(action_bound=0.0), "action_bound must be > 0"),
        (dict(frame="body"), r"frame must be one of \[.world., .robot.\]"),
    ]
    for kwargs, message in cases:
        args = {"num_envs": 2, **kwargs}
        with pytest.raises(ValueError, match=message):
            BatchedEnv(SWAP, args.pop("num_envs"), **args)
    batch = BatchedEnv(SWAP, 2)
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        batch.step(np.zeros((2, 4, 2)))
    with pytest.raises(RuntimeError, match=r"call reset\(\) before state\(\)"):
        batch.state()
    with pytest.raises(ValueError, match="a sequence of 2 such ints; got 3 seeds"):
        batch.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match=r"seed must be None, an int in \[0, 2\^63\)"):
        batch.reset(seed=-1)
    batch.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2, 4, 2\); got shape \[2, 4, 3\]"):
        batch.step(np.zeros((2, 4, 3)))
    with pytest.raises(ValueError, match="got dtype int64"):
        batch.step(np.zeros((2, 4, 2), dtype=np.int64))
    bad = np.zeros((2, 4, 2))
    bad[1, 2, 0] = np.nan
    with pytest.raises(ValueError, match=r"env 1 agent 2 has \[NaN, 0\]"):
        batch.step(bad)
    with pytest.raises(swarmsim.ScenarioError):
        BatchedEnv(SWAP, 1, overrides={"controller.k": -1.0})


def test_float32_actions_are_widened_exactly():
    a, b = BatchedEnv(SWAP, 1), BatchedEnv(SWAP, 1)
    a.reset(seed=2)
    b.reset(seed=2)
    actions = np.random.default_rng(0).uniform(-0.2, 0.2, (1, 4, 2)).astype(np.float32)
    out32, out64 = a.step(actions), b.step(actions.astype(np.float64))
    assert hashlib.sha256(out32[0].tobytes()).digest() == hashlib.sha256(out64[0].tobytes()).digest()


def test_a_large_swarm_s_neighbours_equal_the_navigation_env_s():
    # 120 robots: the neighbour search bins robots in cells instead of scanning them all.
    crowd = SWAP.replace("count = 4", "count = 120").replace("radius = 1.0", "radius = 3.0")
    compared, seen = compare_with_navigation_envs(crowd, [4, 5], 15, k_robots=6, robot_range=0.9)
    assert compared == 2 * 15 * 120 and seen["neighbours"] > 2 * 15 * 120, seen


def test_the_robot_frame_of_holonomic_robots_is_the_world_frame():
    world, robot = BatchedEnv(CROSSING, 2, frame="world"), BatchedEnv(CROSSING, 2, frame="robot")
    assert robot.frame == "robot"
    a, _ = world.reset(seed=1)
    b, _ = robot.reset(seed=1)
    rng = np.random.default_rng(2)
    for _ in range(30):
        assert np.array_equal(a, b)
        actions = rng.uniform(-0.4, 0.4, (2, 6, 2))
        a, *_ = world.step(actions)
        b, *_ = robot.step(actions)


def rotation_of(world_vectors, robot_vectors):
    """The angle taking each robot-frame vector to its world-frame twin."""
    return np.arctan2(world_vectors[..., 1], world_vectors[..., 0]) - np.arctan2(
        robot_vectors[..., 1], robot_vectors[..., 0]
    )


DRIVES = """
name = "drives"
[simulation]
dt = 0.01
duration = 20.0
[robot]
radius = 0.05
sensing_range = 0.4
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.0, 0.0]
[[robots]]
position = [0.0, 0.0]
preset = "foot-bot"
look_ahead = 0.05
heading = 0.7
[[robots]]
position = [0.3, 0.25]
preset = "foot-bot"
look_ahead = 0.05
heading = -2.0
[[robots]]
position = [-0.3, 0.2]
"""


def test_differential_drive_robots_observe_and_act_along_their_heading():
    world = BatchedEnv(DRIVES, 1, frame="world", k_robots=2, frame_skip=5)
    robot = BatchedEnv(DRIVES, 1, frame="robot", k_robots=2, frame_skip=5)
    robot.reset()
    for _ in range(10):  # straight ahead in the robot frame: velocity along the heading
        b, *_ = robot.step(np.array([[[0.1, 0.0]] * 3]))
        assert (b[0, :2, 0] > 0.05).all() and np.abs(b[0, :2, 1]).max() < 1e-9
    a, _ = world.reset()
    b, _ = robot.reset()
    # Ahead along each foot-bot's heading (0.7 and -2.0 rad); the double integrator at +x.
    headings = np.array([0.7, -2.0])
    ahead_world = np.array([[[np.cos(h), np.sin(h)] for h in headings] + [[1.0, 0.0]]]) * 0.1
    ahead_robot = np.array([[[1.0, 0.0], [1.0, 0.0], [1.0, 0.0]]]) * 0.1
    a, *_ = world.step(ahead_world)
    b, *_ = robot.step(ahead_robot)
    checked = 0
    for _ in range(25):
        assert np.allclose(a[0, 2], b[0, 2], atol=1e-12), "the double integrator keeps world axes"
        # Both frames see one state: every vector of a foot-bot turns by one angle.
        turn = rotation_of(a[0, :2, 0:2], b[0, :2, 0:2])
        for i in range(2):
            for slot in range(2):
                at = 7 + 5 * slot
                if b[0, i, at + 4]:
                    for pair in (at, at + 2):
                        if np.linalg.norm(a[0, i, pair:pair + 2]) > 1e-6:
                            other = rotation_of(a[0, i, pair:pair + 2], b[0, i, pair:pair + 2])
                            assert np.cos(other - turn[i]) == pytest.approx(1.0, abs=1e-9)
                            checked += 1
        # Keep going the way each robot moves: the same action written in either frame.
        a, *_ = world.step(0.1 * a[:, :, 0:2] / np.linalg.norm(a[:, :, 0:2], axis=2, keepdims=True))
        b, *_ = robot.step(0.1 * b[:, :, 0:2] / np.linalg.norm(b[:, :, 0:2], axis=2, keepdims=True))
    assert checked > 50


def test_wheel_speeds_drive_differential_drive_robots():
    # The two foot-bots only, apart so that robot 0 drives on freely.
    foot_bots = DRIVES[: DRIVES.rindex("[[robots]]")].replace("[0.3, 0.25]", "[-1.0, -1.0]")
    env = BatchedEnv(foot_bots, 1, action="wheel_speeds", frame="robot", frame_skip=5, k_robots=0)
    assert env.action == "wheel_speeds" and env.action_bound == 0.3  # the preset's wheels
    obs, _ = env.reset()
    for _ in range(10):
        # Robot 0: both wheels 0.1 m/s, straight ahead; robot 1: in opposite senses, a spin.
        obs, *_ = env.step(np.array([[[0.1, 0.1], [-0.1, 0.1]]]))
    assert obs[0, 0, 0] == pytest.approx(0.1, abs=1e-9) and abs(obs[0, 0, 1]) < 1e-9
    assert np.linalg.norm(obs[0, 1, 0:2]) < 1e-9, "a spin on the spot does not move the centre"
    # Wheel speeds are clipped to the bound: 1 m/s is held at the preset's 0.3 m/s.
    fast = BatchedEnv(foot_bots, 1, action="wheel_speeds", frame="robot", frame_skip=5, k_robots=0)
    fast.reset()
    for _ in range(10):
        obs, *_ = fast.step(np.array([[[1.0, 1.0], [0.0, 0.0]]]))
    assert obs[0, 0, 0] == pytest.approx(0.3, abs=1e-9)
    with pytest.raises(ValueError, match="needs every robot to be a differential drive; robot 2 is a double-integrator"):
        BatchedEnv(DRIVES, 1, action="wheel_speeds")


# One robot at rest between three circles at known gaps: 0.2 m (east), 0.3 m (north) and
# 0.35 m (west), all within its 0.5 m range.
BETWEEN = """
name = "between"
[simulation]
dt = 0.01
duration = 1.0
[robot]
sensing_range = 0.5
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[[robots]]
position = [0.0, 0.0]
[[obstacles]]
shape = "circle"
center = [0.5, 0.0]
radius = 0.2
[[obstacles]]
shape = "circle"
center = [0.0, 0.6]
radius = 0.2
[[obstacles]]
shape = "circle"
center = [-0.65, 0.0]
radius = 0.2
"""


def test_obstacle_slots_hold_the_closest_obstacles_in_order_of_gap():
    one = BatchedEnv(BETWEEN, 1, k_robots=0)
    three = BatchedEnv(BETWEEN, 1, k_obstacles=3, k_robots=0)
    five = BatchedEnv(BETWEEN, 1, k_obstacles=5, k_robots=0)
    assert (one.observation_dim, three.observation_dim, five.observation_dim) == (7, 13, 19)
    assert three.k_obstacles == 3
    a, _ = one.reset()
    b, _ = three.reset()
    c, _ = five.reset()
    # d = q - q_P points from each obstacle's closest point to the robot's centre: the
    # gap plus the 0.1 m radius long.
    expected = [[-0.3, 0.0, 1.0], [0.0, -0.4, 1.0], [0.45, 0.0, 1.0]]
    assert np.allclose(b[0, 0, 4:13].reshape(3, 3), expected, atol=1e-12)
    assert np.array_equal(a[0, 0, 4:7], b[0, 0, 4:7]), "one slot is the closest obstacle"
    assert np.array_equal(c[0, 0, 4:13], b[0, 0, 4:13])
    assert np.array_equal(c[0, 0, 13:19], np.zeros(6)), "padding: zeros, mask 0"
    vector = NavigationVectorEnv(BETWEEN, 1, k_obstacles=5, k_robots=0)
    obs, _ = vector.reset()
    assert np.array_equal(obs, c) and vector.observation_space.contains(obs)
    with pytest.raises(ValueError, match="k_obstacles"):
        BatchedEnv(BETWEEN, 1, k_obstacles=-1)


def test_beam_ranges_end_the_observation_when_asked():
    rays = BETWEEN.replace("sensing_range = 0.5", 'sensing_range = 0.5\nsensor = "rays"\nrays = 8')
    env = BatchedEnv(rays, 1, k_robots=0, rays=True)
    assert env.rays == 8 and env.observation_dim == 7 + 8
    obs, _ = env.reset()
    beams = obs[0, 0, 7:]
    # Beam j at 45 j degrees from +x: the three circles are hit head on (centre to
    # boundary 0.3, 0.4, 0.45 m); the diagonals and the south beam meet nothing within
    # the reach r + delta_c = 0.6 m. Each circle subtends under 24 degrees either side.
    reach = 0.6
    assert np.allclose(beams, [0.3, reach, 0.4, reach, 0.45, reach, reach, reach], atol=1e-12)
    # The obstacle slot still holds the closest contact, as the beams measure it.
    assert np.allclose(obs[0, 0, 4:7], [-0.3, 0.0, 1.0], atol=1e-12)
    # With range noise the ranges move, reproducibly.
    noisy = rays.replace("[controller]", "[robot.noise]\nrange_sigma = 0.01\n\n[controller]")
    a, _ = BatchedEnv(noisy, 1, k_robots=0, rays=True).reset()
    b, _ = BatchedEnv(noisy, 1, k_robots=0, rays=True).reset()
    assert np.array_equal(a, b)
    hit = [0, 2, 4]
    assert not np.allclose(a[0, 0, 7:][hit], beams[hit], atol=1e-6)
    assert np.allclose(a[0, 0, 7:][hit], beams[hit], atol=0.06)
    with pytest.raises(ValueError, match='sensor = "rays"'):
        BatchedEnv(BETWEEN, 1, rays=True)


def test_the_pettingzoo_env_takes_the_same_observation_options():
    rays = BETWEEN.replace("sensing_range = 0.5", 'sensing_range = 0.5\nsensor = "rays"\nrays = 8')
    options = dict(k_obstacles=3, k_robots=0, rays=True)
    batch, _ = BatchedEnv(rays, 1, **options).reset(seed=0)
    env = NavigationEnv(rays, **options)
    obs, _ = env.reset(seed=0)
    assert env.observation_space("robot_0").shape == (4 + 9 + 8,)
    assert np.array_equal(obs["robot_0"], batch[0, 0])
    assert np.array_equal(env.simulation.observations(**options)[0], batch[0, 0])


# Ten robots 0.3 m apart at random in a 1 m square: placement succeeds for seeds 0 and 1,
# not for seed 2.
TIGHT = """
name = "tight"
[simulation]
dt = 0.01
duration = 1.0
seed = 0
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[[spawn]]
kind = "random"
count = 10
min = [0.0, 0.0]
max = [1.0, 1.0]
min_spacing = 0.3
"""


def test_a_seed_the_scenario_refuses_is_a_scenario_error():
    env = BatchedEnv(TIGHT, 2)
    env.reset(seed=0)
    with pytest.raises(swarmsim.ScenarioError, match=r"`spawn\[0\].count` = 10: cannot place"):
        env.reset(seed=1)  # worlds get seeds 1 and 2


def test_the_pettingzoo_env_takes_the_robot_frame_and_wheel_speeds_too():
    # The same numbers as BatchedEnv, bit for bit: observations turned into each
    # foot-bot's axes and vector actions turned back, then wheel-speed actions.
    compared, _ = compare_with_navigation_envs(
        DRIVES, [0, 1], 30, frame="robot", k_robots=2, frame_skip=5
    )
    assert compared > 100
    foot_bots = DRIVES[: DRIVES.rindex("[[robots]]")].replace("[0.3, 0.25]", "[-1.0, -1.0]")

    def wheels(rng, obs, bound):
        return rng.uniform(-bound, bound, obs.shape[:2] + (2,))

    compared, _ = compare_with_navigation_envs(
        foot_bots, [3], 30, policy=wheels, action="wheel_speeds", frame="robot", frame_skip=5
    )
    assert compared > 50
    with pytest.raises(ValueError, match="needs every robot to be a differential drive; robot 2"):
        NavigationEnv(DRIVES, action="wheel_speeds")
    with pytest.raises(ValueError, match="frame must be one of"):
        NavigationEnv(DRIVES, frame="body")
