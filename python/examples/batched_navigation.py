"""The scripted policy of scripted_navigation.py on a batch of worlds stepped together in
Rust: each robot asks for the velocity towards its goal, the paper's law keeps the
obstacle term under it, and finished worlds start their next seed by themselves.

    pip install "./python[learning]"
    python python/examples/batched_navigation.py scenarios/benchmarks/field_traverse.toml 4
"""

import sys
import time

import numpy as np
import swarmsim


def main(path: str, num_envs: int) -> None:
    env = swarmsim.BatchedEnv(path, num_envs, k_robots=4, frame_skip=10)
    obs, infos = env.reset(seed=1)
    speed = env.action_bound / 2
    episodes, arrived, returns = 0, 0, np.zeros(num_envs)
    finished_returns = []
    start = time.perf_counter()
    steps = 0
    while episodes < num_envs:
        to_goal = obs[:, :, 2:4]
        distance = np.linalg.norm(to_goal, axis=2, keepdims=True)
        obs, rewards, terminations, truncations, infos = env.step(speed * to_goal / np.maximum(distance, 0.5))
        steps += 1
        returns += rewards.sum(axis=1)
        # A world whose episode ended this step is reset by the next one.
        over = truncations[:, 0] | ~(infos["active"] & ~terminations).any(axis=1)
        over &= ~infos["autoreset"]
        for e in np.flatnonzero(over):
            episodes += 1
            arrived += int(terminations[e].sum())
            finished_returns.append(returns[e])
            returns[e] = 0.0
    wall = time.perf_counter() - start
    print(
        f"{episodes} episodes of {env.n_agents} robots: {arrived} arrivals, "
        f"mean return {np.mean(finished_returns):.2f}; {steps} batch steps, "
        f"{steps * num_envs / wall:,.0f} env-steps/s, "
        f"{steps * num_envs * env.n_agents / wall:,.0f} agent-steps/s"
    )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/benchmarks/field_traverse.toml",
         int(sys.argv[2]) if len(sys.argv) > 2 else 4)
