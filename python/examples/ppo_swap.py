"""PPO (stable-baselines3) with one policy shared by every robot, on the four-robot
circle swap, through the PettingZoo environment; writes the learning curve.

    pip install "./python[learning]" stable-baselines3 matplotlib   # torch comes with it
    python python/examples/ppo_swap.py --minutes 4 --seed 1 --figure docs/learning_ppo_swap.png

A time budget (``--minutes``) makes the number of steps depend on the machine; ``--steps``
trains for a fixed number of agent env steps instead, which repeats a run exactly (one
torch thread, the same seed).

Parameter sharing: every robot of every world is one slot of a stable-baselines3
``VecEnv`` (``SharedPolicyVecEnv`` below), so one policy and one value function learn from
all of them. SuperSuit 3.11 (``pettingzoo_env_to_vec_env_v1`` + ``concat_vec_envs_v1``)
does the same for a PettingZoo env, but refuses one whose agents leave before the
episode ends, as ``NavigationEnv``'s do on arrival, unless ``black_death_v3`` is put in
front; and its stable-baselines3 wrapper then reports a time limit as a terminal state.
The wrapper here gives an arrived robot's slot the same black death (zero observation,
zero reward) until its world resets, and passes time limits as truncations.

The scenario (``scenarios/learning/circle_swap_4.toml``) starts the four robots evenly on
a 1 m circle, each bound for the antipodal point. Without a policy, the paper's law
(which here senses no other robot) drives all four into a jam at the centre, where they
stay: 0 of 4 arrive. The policy picks each robot's desired velocity, and the paper's law
tracks it with its obstacle term, so the policy has to learn to go round.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import time

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv
from swarmsim.pettingzoo_env import NavigationEnv

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = REPO / "scenarios" / "learning" / "circle_swap_4.toml"

#: Environment settings of the run in docs/learning.md: 10 simulation steps (0.1 s) per
#: environment step, episodes of at most 300 of them (30 s; the straight swap at the
#: action bound of 0.2 m/s takes 10 s), and the other three robots in each observation.
ENV_KWARGS = dict(k_robots=3, frame_skip=10, max_steps=300)


class SharedPolicyVecEnv(VecEnv):
    """``num_worlds`` copies of a ``NavigationEnv``, each agent one slot: slot
    ``w * n + i`` is agent ``i`` of world ``w``.

    Actions are in ``[-1, 1]^2`` and scaled by the env's ``action_bound``, so the policy's
    initial unit-variance Gaussian is not clipped to a bang-bang command. Observations
    are float32. A slot whose agent arrived gets a zero observation and zero reward, and
    is not done, until every agent of its world is done; the world then resets (with the
    next seed) and those slots end their padding episode as a truncation, so the value of
    the zero observation is bootstrapped, not learnt as a terminal state.

    ``episodes`` collects one record per finished world episode: the env steps taken so
    far over all slots, the mean return over the world's agents, the fraction that
    arrived, and the robot-robot and robot-obstacle contacts that started in it.
    """

    def __init__(self, scenario: str | pathlib.Path, num_worlds: int, seed: int, **env_kwargs):
        self.worlds = [NavigationEnv(scenario, **env_kwargs) for _ in range(num_worlds)]
        first = self.worlds[0]
        self.agents = list(first.possible_agents)
        self.n = len(self.agents)
        dim = first.observation_space(self.agents[0]).shape[0]
        observation_space = spaces.Box(-np.inf, np.inf, shape=(dim,), dtype=np.float32)
        action_space = spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
        self.render_mode = None
        super().__init__(num_worlds * self.n, observation_space, action_space)
        self._seed = seed
        self._episodes_started = 0
        self._actions = np.zeros((self.num_envs, 2), dtype=np.float32)
        self._returns = np.zeros((num_worlds, self.n))
        self.total_steps = 0
        self.episodes: list[dict] = []

    # -- VecEnv -----------------------------------------------------------------------
    def reset(self) -> np.ndarray:
        obs = np.zeros((self.num_envs, self.observation_space.shape[0]), dtype=np.float32)
        for w in range(len(self.worlds)):
            obs[w * self.n : (w + 1) * self.n] = self._reset_world(w)
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, dtype=np.float32)

    def step_wait(self):
        obs = np.zeros((self.num_envs, self.observation_space.shape[0]), dtype=np.float32)
        rewards = np.zeros(self.num_envs, dtype=np.float32)
        dones = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict] = [{} for _ in range(self.num_envs)]
        self.total_steps += self.num_envs
        for w, env in enumerate(self.worlds):
            base = w * self.n
            live = set(env.agents)
            commands = {
                a: self._actions[base + i].astype(np.float64) * env.action_bound
                for i, a in enumerate(self.agents)
                if a in live
            }
            o, r, term, trunc, _ = env.step(commands)
            for i, a in enumerate(self.agents):
                k = base + i
                if a not in o:
                    continue  # arrived earlier: zero observation and reward
                rewards[k] = r[a]
                self._returns[w, i] += r[a]
                if term[a] or trunc[a]:
                    dones[k] = True
                    infos[k]["terminal_observation"] = o[a].astype(np.float32)
                    infos[k]["TimeLimit.truncated"] = bool(trunc[a] and not term[a])
                else:
                    obs[k] = o[a]
            if not env.agents:
                self._record(w, env)
                for i, a in enumerate(self.agents):
                    k = base + i
                    if a not in o:  # a padding slot: its episode ends here, cut short
                        dones[k] = True
                        infos[k]["terminal_observation"] = np.zeros_like(obs[k])
                        infos[k]["TimeLimit.truncated"] = True
                obs[base : base + self.n] = self._reset_world(w)
        return obs, rewards, dones, infos

    def close(self) -> None:
        pass

    def get_attr(self, attr_name, indices=None):
        return [getattr(self, attr_name) for _ in self._indices(indices)]

    def set_attr(self, attr_name, value, indices=None):
        setattr(self, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        raise NotImplementedError("SharedPolicyVecEnv has no per-slot env methods")

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._indices(indices)]

    # -- helpers ----------------------------------------------------------------------
    def _indices(self, indices):
        if indices is None:
            return range(self.num_envs)
        return [indices] if isinstance(indices, int) else indices

    def _reset_world(self, w: int) -> np.ndarray:
        env = self.worlds[w]
        o, _ = env.reset(seed=self._seed + self._episodes_started)
        self._episodes_started += 1
        self._returns[w] = 0.0
        return np.stack([o.get(a, np.zeros(self.observation_space.shape)) for a in self.agents]).astype(
            np.float32
        )

    def _record(self, w: int, env: NavigationEnv) -> None:
        sim = env.simulation
        collisions = sim.collisions
        self.episodes.append(
            {
                "env_steps": self.total_steps,
                "return": float(self._returns[w].mean()),
                "success": float(sim.arrived.mean()),
                "robot_collisions": int(collisions["robot_robot"]),
                "obstacle_collisions": int(collisions["robot_obstacle"]),
                "length": int(env._steps),
            }
        )


class StopAfter(BaseCallback):
    """Stops training after ``seconds`` of wall time."""

    def __init__(self, seconds: float):
        super().__init__()
        self.deadline = time.monotonic() + seconds

    def _on_step(self) -> bool:
        return time.monotonic() < self.deadline


def evaluate(model: PPO | None, seed: int) -> dict:
    """One episode of the deterministic policy (or, with ``model=None``, of each robot
    asking for the straight velocity to its goal at the action bound, slowing inside
    0.5 m)."""
    env = NavigationEnv(SCENARIO, **ENV_KWARGS)
    obs, _ = env.reset(seed=seed)
    total = 0.0
    while env.agents:
        if model is None:
            actions = {}
            for a, o in obs.items():
                to_goal = o[2:4]
                actions[a] = env.action_bound * to_goal / max(np.linalg.norm(to_goal), 0.5)
        else:
            batch = np.stack([obs[a] for a in env.agents]).astype(np.float32)
            out, _ = model.predict(batch, deterministic=True)
            actions = {a: out[j].astype(np.float64) * env.action_bound for j, a in enumerate(env.agents)}
        obs, rewards, _, _, _ = env.step(actions)
        total += sum(rewards.values())
    sim = env.simulation
    return {
        "env_steps": env._steps,
        "arrived": int(sim.arrived.sum()),
        "robots": sim.robots,
        "mean_return": total / sim.robots,
        "robot_collisions": int(sim.collisions["robot_robot"]),
        "time_s": round(sim.time, 2),
    }


def smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Trailing mean over ``window`` episodes (shorter at the start)."""
    c = np.cumsum(np.insert(values, 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    lo = np.maximum(idx - window, 0)
    return (c[idx] - c[lo]) / (idx - lo)


def plot(episodes: list[dict], path: pathlib.Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = np.array([e["env_steps"] for e in episodes]) / 1e3
    series = [
        ("return", "episode return (mean over robots)"),
        ("success", "success rate (arrived / 4)"),
        ("robot_collisions", "robot-robot contacts per episode"),
    ]
    fig, axes = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    for ax, (key, label) in zip(axes, series):
        y = np.array([e[key] for e in episodes], dtype=float)
        ax.plot(x, y, ".", color="0.7", markersize=3, label="episode")
        ax.plot(x, smooth(y, 20), color="C0", label="mean of the last 20")
        ax.set_ylabel(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="lower right")
    axes[-1].set_xlabel("agent env steps (thousands; one per robot per 0.1 s)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--minutes", type=float, default=4.0, help="wall-time budget of training")
    parser.add_argument(
        "--steps", type=int, default=None, help="agent env steps instead of a time budget (repeatable)"
    )
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--worlds", type=int, default=4, help="worlds stepped per PPO step")
    parser.add_argument("--figure", type=pathlib.Path, default=None, help="learning-curve PNG")
    parser.add_argument("--log", type=pathlib.Path, default=None, help="episode records as JSON")
    args = parser.parse_args()

    # One thread: the policy is tiny, and the machine is shared.
    torch.set_num_threads(1)
    venv = SharedPolicyVecEnv(SCENARIO, args.worlds, args.seed, **ENV_KWARGS)
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=256,
        batch_size=512,
        n_epochs=10,
        learning_rate=3e-4,
        gamma=0.99,
        gae_lambda=0.95,
        ent_coef=0.0,
        policy_kwargs=dict(net_arch=[64, 64]),
        seed=args.seed,
        device="cpu",
        verbose=0,
    )
    baseline = evaluate(None, args.seed)
    start = time.monotonic()
    if args.steps is None:
        model.learn(total_timesteps=10**9, callback=StopAfter(60 * args.minutes))
    else:
        model.learn(total_timesteps=args.steps)
    wall = time.monotonic() - start
    result = evaluate(model, args.seed)
    episodes = venv.episodes
    last = episodes[-20:]
    report = {
        "seed": args.seed,
        "worlds": args.worlds,
        "wall_s": round(wall, 1),
        "agent_env_steps": venv.total_steps,
        "episodes": len(episodes),
        "last_20": {
            k: round(float(np.mean([e[k] for e in last])), 3)
            for k in ("return", "success", "robot_collisions")
        },
        "straight_to_goal": baseline,
        "trained_deterministic": result,
    }
    print(json.dumps(report, indent=2))
    if args.log:
        args.log.write_text(json.dumps({"report": report, "episodes": episodes}, indent=1))
    if args.figure:
        title = (
            f"PPO, one policy for 4 robots, circle swap (seed {args.seed}, "
            f"{wall / 60:.1f} min on 1 thread, {venv.total_steps / 1e3:.0f}k agent steps)"
        )
        plot(episodes, args.figure, title)
        print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
