"""Throughput of swarmsim.BatchedEnv against Python loops and the Rust world alone.

    python python/benchmarks/batched_env.py [--runs 5] [--threads 2] [--frame-skip 1]

For (num_envs, n_agents) in (1, 10), (64, 10), (16, 100), (1, 1000), with a random policy
(desired velocities, uniform in the action box) on a navigation scenario (n robots on a
disk, antipodal goals, no obstacles), prints env-steps/s and agent-steps/s (medians of the
runs, interleaved) of:

- batched: ``BatchedEnv.step`` (observations with k_robots = 4, rewards, autoreset);
- pettingzoo: one ``NavigationEnv`` per world, stepped in a Python loop (observations
  built in Python);
- python-loop: one ``Simulation`` per world, ``set_desired_velocities`` + ``step`` +
  reading positions and velocities (no observation built);
- rust: one world of the same scenario stepped by one ``Simulation.step(n)`` call (the
  Rust loop, the built-in controller seeking the goals, no Python per step), as
  robot-steps/s.

An environment step is ``frame_skip`` simulation steps; agent-steps/s counts environment
steps times agents, so with ``--frame-skip 1`` it compares with robot-steps/s directly.
"""

import argparse
import math
import os
import statistics
import time

# numpy's BLAS threads spin between calls and take cores from the worlds; the loops here
# use no BLAS.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import swarmsim  # noqa: E402
from swarmsim.pettingzoo_env import NavigationEnv  # noqa: E402

CASES = [(1, 10), (64, 10), (16, 100), (1, 1000)]


def navigation(n: int, duration: float) -> str:
    # About one robot per 1.5 m² of the disk, as in a sparse swarm.
    radius = max(1.0, math.sqrt(1.5 * n / math.pi))
    return f"""
name = "navigation-{n}"
[simulation]
dt = 0.01
duration = {duration}
seed = 1
[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
[goals]
v0 = 0.3
[[spawn]]
kind = "disk"
count = {n}
center = [0.0, 0.0]
radius = {radius:.3f}
min_spacing = 0.45
goal = {{ rule = "antipodal" }}
"""


def agent_steps_budget(n_envs: int, n: int) -> int:
    """Environment steps per timed run: about 100k agent-steps, at least 20 steps."""
    return max(20, 100_000 // (n_envs * n))


def batched(n_envs, n, steps, frame_skip, threads):
    env = swarmsim.BatchedEnv(
        navigation(n, 1000.0), n_envs, frame_skip=frame_skip, max_steps=200, threads=threads
    )
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    b = env.action_bound
    actions = [rng.uniform(-b, b, (n_envs, n, 2)) for _ in range(16)]
    start = time.perf_counter()
    for t in range(steps):
        env.step(actions[t % 16])
    return time.perf_counter() - start


def pettingzoo(n_envs, n, steps, frame_skip, threads):
    envs = [NavigationEnv(navigation(n, 1000.0), frame_skip=frame_skip, max_steps=200, threads=threads)
            for _ in range(n_envs)]
    for i, env in enumerate(envs):
        env.reset(seed=i)
    rng = np.random.default_rng(0)
    b = envs[0].action_bound
    start = time.perf_counter()
    for _ in range(steps):
        for i, env in enumerate(envs):
            if not env.agents:
                env.reset(seed=i)
            env.step({a: rng.uniform(-b, b, 2) for a in env.agents})
    return time.perf_counter() - start


def python_loop(n_envs, n, steps, frame_skip, threads):
    sims = [swarmsim.Simulation(navigation(n, 1000.0), {"simulation.seed": i}, threads) for i in range(n_envs)]
    rng = np.random.default_rng(0)
    start = time.perf_counter()
    for _ in range(steps):
        for sim in sims:
            sim.set_desired_velocities(rng.uniform(-0.6, 0.6, (n, 2)))
            sim.step(frame_skip)
            sim.positions, sim.velocities
    return time.perf_counter() - start


def rust_robot_steps_per_s(n, steps, threads):
    # One step(steps) call: the Rust world's loop, no Python per step.
    sim = swarmsim.Simulation(navigation(n, steps * 0.01 + 1.0), threads=threads)
    start = time.perf_counter()
    sim.step(steps)
    return n * steps / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--frame-skip", type=int, default=1)
    args = parser.parse_args()
    fs = args.frame_skip
    print(f"frame_skip={fs} threads={args.threads} load average {os.getloadavg()[0]:.1f}")
    print("| (num_envs, n_agents) | loop | env-steps/s | agent-steps/s | / rust robot-steps/s |")
    print("|---|---|---|---|---|")
    for n_envs, n in CASES:
        steps = agent_steps_budget(n_envs, n)
        times = {"batched": [], "pettingzoo": [], "python-loop": []}
        rust = []
        for _ in range(args.runs):
            times["batched"].append(batched(n_envs, n, steps, fs, args.threads))
            # The Python env builds its observations in O(n²) Python: fewer steps.
            py_steps = max(3, steps // (10 if n >= 100 else 1))
            times["pettingzoo"].append(pettingzoo(n_envs, n, py_steps, fs, args.threads) * steps / py_steps)
            times["python-loop"].append(python_loop(n_envs, n, steps, fs, args.threads))
            rust.append(rust_robot_steps_per_s(n, max(500, steps * fs * n_envs // 4), args.threads))
        rust_rate = statistics.median(rust)
        for loop, t in times.items():
            env_rate = n_envs * steps / statistics.median(t)
            agent_rate = env_rate * n
            robot_rate = agent_rate * fs
            print(f"| ({n_envs}, {n}) | {loop} | {env_rate:,.0f} | {agent_rate:,.0f} | {robot_rate / rust_rate:.2f} |")
        print(f"| ({n_envs}, {n}) | rust (one world) | | {rust_rate:,.0f} robot-steps/s | 1.00 |")
    print(f"load average after: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
