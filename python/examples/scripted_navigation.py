"""A scripted policy through the PettingZoo API: each robot asks for the velocity
towards its goal, and the paper's law keeps the obstacle term under it.

    pip install "./python[learning]"
    python python/examples/scripted_navigation.py scenarios/benchmarks/field_traverse.toml
"""

import sys

import numpy as np
from swarmsim.pettingzoo_env import NavigationEnv


def main(path: str) -> None:
    env = NavigationEnv(path, k_robots=4, frame_skip=10)
    observations, _ = env.reset(seed=1)
    speed = env.action_bound / 2
    total = {agent: 0.0 for agent in env.possible_agents}
    steps = 0
    while env.agents:
        actions = {}
        for agent, obs in observations.items():
            to_goal = obs[2:4]
            distance = np.linalg.norm(to_goal)
            actions[agent] = speed * to_goal / max(distance, 0.5)
        observations, rewards, _, _, _ = env.step(actions)
        for agent, r in rewards.items():
            total[agent] += r
        steps += 1
    arrived = int(env.simulation.arrived.sum())
    print(
        f"{steps} env steps, {arrived}/{len(total)} arrived, "
        f"mean return {np.mean(list(total.values())):.2f}, "
        f"collisions {env.simulation.collisions}"
    )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/benchmarks/field_traverse.toml")
