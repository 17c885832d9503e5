"""Environment steps per second of a random policy on navigation, VMAS against swarmsim,
at the (num_envs, n_agents) counts of docs/learning.md.

    pip install "./python[learning]" vmas torch
    python python/benchmarks/vmas_navigation.py --runs 5 [--only vmas-1t,vmas-2t,pettingzoo,loop,batched]

One environment step is 0.1 s of simulated time in each: VMAS's ``navigation`` world
steps with dt = 0.1 s (2 substeps); swarmsim's steps 10 steps of 0.01 s (the
PettingZoo env's default ``frame_skip``; the Python loop calls ``step(10)``).
A batch step advances all ``num_envs`` worlds once; env-steps/s is batch steps/s times
``num_envs``, agent-steps/s times ``num_envs * n_agents``.

- **vmas**: ``vmas.make_env("navigation", num_envs, n_agents=...)`` on the CPU, actions
  from ``env.get_random_action`` (uniform in the action range), ``env.step`` once per
  env step; no reset (the scenario has no time limit). Robots start at VMAS's density
  (agents and goals drawn in a square of half-side 1 m for 10 agents), and the square
  grows with the count at the same density: half-side ``sqrt(n / 10)`` m.
- **pettingzoo**: ``num_envs`` separate ``swarmsim.pettingzoo_env.NavigationEnv``
  (``k_robots = 4``), each stepped with a dict of uniform random desired velocities.
- **loop**: ``num_envs`` separate ``swarmsim.Simulation``, each given uniform random
  desired velocities (``set_desired_velocities``) and ``step(10)``, reading positions,
  velocities and arrivals back, with no observation built: the floor a Python-side
  environment pays.
- **batched**: ``swarmsim.BatchedEnv``, the ``num_envs`` worlds stepped together in
  Rust (``k_robots = 4``), given uniform random desired velocities.

swarmsim's worlds are the same square at the same density, with ``[[spawn]]`` random
starts and antipodal goals (VMAS draws its goals at random), the paper's law with
``avoid_robots`` on (VMAS's agents collide and sense one another with LIDAR).

Each configuration runs ``--runs`` times, interleaved across backends, each run timing
enough steps for about ``--seconds`` (at least one), as the one untimed warm-up step
estimates; the table gives the median. ``vmas-1t`` and ``vmas-2t`` run VMAS with 1 and 2
torch threads: on a loaded machine two threads can be much slower than one. ``uptime``'s load is printed before and after, since the machine is shared.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import time

import numpy as np

CONFIGS = [(1, 10), (64, 10), (16, 100), (1, 1000)]
ENV_STEP = 0.1  # s of simulated time per environment step, VMAS's dt
SIM_DT = 0.01  # swarmsim's step; --sim-dt changes it
FRAME_SKIP = 10  # ENV_STEP / SIM_DT


def half_side(n_agents: int) -> float:
    """VMAS's default spawn square (half-side 1 m) holds 10 agents; keep that density."""
    return math.sqrt(n_agents / 10)


def swarmsim_scenario(n_agents: int) -> str:
    """A navigation scenario at VMAS's density: random starts, antipodal goals."""
    L = half_side(n_agents)
    return f"""
name = "vmas-like-navigation-{n_agents}"
[simulation]
dt = {SIM_DT}
duration = 100000.0
seed = 1
[robot]
radius = 0.1
sensing_range = 0.35
[controller]
k = 1.0
k_r = 0.05
p = 0.32
v_des = [0.0, 0.0]
avoid_robots = true
[goals]
v0 = 0.5
stop_when_arrived = false
[[spawn]]
kind = "random"
count = {n_agents}
min = [{-L}, {-L}]
max = [{L}, {L}]
min_spacing = 0.25
goal = {{ rule = "antipodal", through = [0.0, 0.0] }}
"""


class Bench:
    """One backend at one (num_envs, n_agents): ``step()`` advances every env once."""

    def step(self) -> None:
        raise NotImplementedError


class VmasBench(Bench):
    def __init__(self, num_envs: int, n_agents: int, seed: int, torch_threads: int):
        import torch
        import vmas

        self.torch_threads = torch_threads
        torch.set_num_threads(torch_threads)

        L = half_side(n_agents)
        self.env = vmas.make_env(
            "navigation",
            num_envs=num_envs,
            device="cpu",
            continuous_actions=True,
            seed=seed,
            n_agents=n_agents,
            world_spawning_x=L,
            world_spawning_y=L,
        )
        self.env.reset()

    def step(self) -> None:
        import torch

        # The thread count is per process; each VMAS backend runs with its own.
        torch.set_num_threads(self.torch_threads)
        actions = [self.env.get_random_action(agent) for agent in self.env.agents]
        self.env.step(actions)


class PettingZooBench(Bench):
    def __init__(self, num_envs: int, n_agents: int, seed: int, threads: int):
        from swarmsim.pettingzoo_env import NavigationEnv

        text = swarmsim_scenario(n_agents)
        self.envs = [
            NavigationEnv(text, k_robots=4, frame_skip=FRAME_SKIP, threads=threads)
            for _ in range(num_envs)
        ]
        for i, env in enumerate(self.envs):
            env.reset(seed=seed + i)
        self.rng = np.random.default_rng(seed)

    def step(self) -> None:
        for env in self.envs:
            b = env.action_bound
            actions = {a: self.rng.uniform(-b, b, 2) for a in env.agents}
            env.step(actions)


class LoopBench(Bench):
    def __init__(self, num_envs: int, n_agents: int, seed: int, threads: int):
        import swarmsim

        text = swarmsim_scenario(n_agents)
        self.sims = [
            swarmsim.Simulation(text, {"simulation.seed": seed + i}, threads) for i in range(num_envs)
        ]
        self.n = n_agents
        self.rng = np.random.default_rng(seed)
        self.bound = 1.0  # 2 v0, as the PettingZoo env's default bound

    def step(self) -> None:
        for sim in self.sims:
            sim.set_desired_velocities(self.rng.uniform(-self.bound, self.bound, (self.n, 2)))
            sim.step(FRAME_SKIP)
            sim.positions, sim.velocities, sim.arrived


class BatchedBench(Bench):
    """``swarmsim.BatchedEnv``: the ``num_envs`` worlds stepped together in Rust, each
    batch step given a ``(num_envs, n_agents, 2)`` array of uniform random desired
    velocities, the observations and rewards read back as arrays."""

    def __init__(self, num_envs: int, n_agents: int, seed: int, threads: int):
        import swarmsim

        self.env = swarmsim.BatchedEnv(
            swarmsim_scenario(n_agents), num_envs, k_robots=4, frame_skip=FRAME_SKIP, threads=threads
        )
        self.env.reset(seed=seed)
        self.rng = np.random.default_rng(seed)
        self.shape = (num_envs, n_agents, 2)

    def step(self) -> None:
        b = self.env.action_bound
        self.env.step(self.rng.uniform(-b, b, self.shape))


def make(backend: str, num_envs: int, n_agents: int, seed: int, threads: int) -> Bench | None:
    if backend.startswith("vmas-"):  # vmas-1t, vmas-2t: torch's thread count
        return VmasBench(num_envs, n_agents, seed, int(backend[len("vmas-") : -1]))
    if backend == "pettingzoo":
        return PettingZooBench(num_envs, n_agents, seed, threads)
    if backend == "loop":
        return LoopBench(num_envs, n_agents, seed, threads)
    if backend == "batched":
        return BatchedBench(num_envs, n_agents, seed, threads)
    raise ValueError(f"unknown backend {backend!r}")


def steps_per_run(bench: Bench, seconds: float, max_steps: int) -> int:
    """Runs one untimed warm-up step (first-call costs stay out) and, from its time, the
    steps that fill about ``seconds``: at least 1, at most ``max_steps``."""
    start = time.perf_counter()
    bench.step()
    one = time.perf_counter() - start
    return int(min(max_steps, max(1, seconds / max(one, 1e-9))))


def timed(bench: Bench, steps: int) -> float:
    """Batch steps/s over ``steps`` steps."""
    start = time.perf_counter()
    for _ in range(steps):
        bench.step()
    return steps / (time.perf_counter() - start)


def figure(rate: float) -> str:
    """Three significant digits, with thousands separators: 0.0241, 78.1, 17,700."""
    if rate <= 0:
        return "0"
    exponent = math.floor(math.log10(rate))
    return f"{round(rate, 2 - exponent):,.{max(0, 2 - exponent)}f}"


def uptime() -> str:
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def main() -> None:
    global SIM_DT, FRAME_SKIP
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=1.5, help="timed seconds per run")
    parser.add_argument("--max-steps", type=int, default=2000)
    parser.add_argument("--threads", type=int, default=2, help="swarmsim's worker threads")
    parser.add_argument(
        "--only",
        default="vmas-1t,pettingzoo,loop,batched",
        help="backends: vmas-Nt (VMAS with N torch threads), pettingzoo, loop, batched",
    )
    parser.add_argument("--configs", default=",".join(f"{e}x{n}" for e, n in CONFIGS))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--sim-dt",
        type=float,
        default=SIM_DT,
        help="swarmsim's step (s); an env step is 0.1 s, so 0.05 takes VMAS's 2 physics steps",
    )
    args = parser.parse_args()
    SIM_DT, FRAME_SKIP = args.sim_dt, round(ENV_STEP / args.sim_dt)
    if abs(FRAME_SKIP * SIM_DT - ENV_STEP) > 1e-12:
        parser.error(f"--sim-dt {args.sim_dt} does not divide the 0.1 s environment step")
    backends = args.only.split(",")
    configs = [tuple(int(v) for v in c.split("x")) for c in args.configs.split(",")]

    if any(b.startswith("vmas-") for b in backends):
        import torch
        import vmas

        print(f"vmas {vmas.__version__}, torch {torch.__version__}")
    print(f"cpus {os.cpu_count()}; swarmsim dt {SIM_DT} s x {FRAME_SKIP}; before: {uptime()}")
    results: dict[tuple[str, int, int], list[float]] = {}
    for num_envs, n_agents in configs:
        benches: dict[str, Bench] = {}
        for b in backends:
            t0 = time.perf_counter()
            bench = make(b, num_envs, n_agents, args.seed, args.threads)
            if bench is None:
                print(f"{b:10s} ({num_envs}, {n_agents}): not available")
                continue
            benches[b] = bench
            print(f"{b:10s} ({num_envs}, {n_agents}): built in {time.perf_counter() - t0:.1f} s", flush=True)
        steps = {b: steps_per_run(bench, args.seconds, args.max_steps) for b, bench in benches.items()}
        for run in range(args.runs):
            for b, bench in benches.items():
                rate = timed(bench, steps[b])
                results.setdefault((b, num_envs, n_agents), []).append(rate)
                print(
                    f"  run {run}: {b:10s} ({num_envs:3d}, {n_agents:4d}) {figure(rate):>10s} batch steps/s "
                    f"({steps[b]} steps)",
                    flush=True,
                )
        del benches
    print(f"after: {uptime()}")
    print()
    print("| backend | num_envs | n_agents | batch steps/s | env-steps/s | agent-steps/s |")
    print("|---|---|---|---|---|---|")
    for (b, num_envs, n_agents), rates in results.items():
        med = statistics.median(rates)
        print(
            f"| {b} | {num_envs} | {n_agents} | {figure(med)} | {figure(med * num_envs)} "
            f"| {figure(med * num_envs * n_agents)} |"
        )


if __name__ == "__main__":
    main()
