"""Throughput of a Python control loop against the same scenario run in Rust alone.

    python python/benchmarks/step_loop.py [--steps 200] [--runs 3] [--threads 2]

Prints robot-steps/s (median of the runs) for, on scenarios/swarm/swarm_10k_poisson_field.toml:
- rust: swarmsim.run with the built-in controller (no Python per step);
- python-regulation: a loop of set_forces(-m k (v - v_des)) + step();
- python-paper-law: the paper's law in numpy, with paper_obstacle_force(), + step();
and the per-call overhead of step() for one robot (fig08): a loop of step(1) against
one step(n) call of the same length.
"""

import argparse
import pathlib
import statistics
import time

import numpy as np
import swarmsim

REPO = pathlib.Path(__file__).resolve().parents[2]
SWARM = REPO / "scenarios" / "swarm" / "swarm_10k_poisson_field.toml"
SINGLE = REPO / "scenarios" / "paper" / "fig08_single_ellipse.toml"


def external(path: pathlib.Path) -> str:
    return path.read_text() + "\n[plugins.external]\n"


def python_loop(steps: int, with_obstacle_term: bool) -> float:
    sim = swarmsim.Simulation(external(SWARM), overrides={"simulation.duration": steps * 0.01})
    p = sim.parameters
    v_des = np.array(p["v_des"])
    m, k = p["mass"], p["k"]
    start = time.perf_counter()
    for _ in range(steps):
        force = m * (-k * (sim.velocities - v_des))
        if with_obstacle_term:
            force += sim.paper_obstacle_force()
        sim.set_forces(force)
        sim.step()
    return sim.robots * steps / (time.perf_counter() - start)


def rust_run(steps: int) -> float:
    summary = swarmsim.run(SWARM, overrides={"simulation.duration": steps * 0.01})
    return summary["robot_steps_per_s"]


def step_overhead(calls: int) -> float:
    """Seconds a step(1) call costs beyond the step itself, for one robot."""
    overrides = {"simulation.duration": calls * 0.01}
    looped = swarmsim.Simulation(SINGLE, overrides=overrides)
    start = time.perf_counter()
    for _ in range(calls):
        looped.step()
    loop_s = time.perf_counter() - start
    single = swarmsim.Simulation(SINGLE, overrides=overrides)
    start = time.perf_counter()
    single.step(calls)
    one_call_s = time.perf_counter() - start
    return (loop_s - one_call_s) / calls, one_call_s / calls


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()
    swarmsim.Simulation(SINGLE, threads=args.threads)  # sizes the worker pool
    # Interleaved, so that load from elsewhere on the machine falls on all three alike.
    rows = {"rust (swarmsim.run)": [], "python-regulation": [], "python-paper-law": []}
    for _ in range(args.runs):
        rows["rust (swarmsim.run)"].append(rust_run(args.steps))
        rows["python-regulation"].append(python_loop(args.steps, False))
        rows["python-paper-law"].append(python_loop(args.steps, True))
    for name, values in rows.items():
        print(f"{name:24s} {statistics.median(values) / 1e6:6.2f} M robot-steps/s  (runs: "
              + ", ".join(f"{v / 1e6:.2f}" for v in values) + ")")
    rust = statistics.median(rows["rust (swarmsim.run)"])
    for name in ["python-regulation", "python-paper-law"]:
        print(f"{name} / rust: {statistics.median(rows[name]) / rust:.2f}")
    overheads = [step_overhead(20000) for _ in range(args.runs)]
    extra = statistics.median(o[0] for o in overheads)
    inside = statistics.median(o[1] for o in overheads)
    print(f"step() per-call overhead, 1 robot: {extra * 1e6:.2f} us (the step itself: {inside * 1e6:.2f} us)")


if __name__ == "__main__":
    main()
