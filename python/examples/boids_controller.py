"""A Python controller: vectorised Reynolds boids plus the paper's obstacle term, on
1,000 robots crossing a Poisson-disk obstacle field.

    python python/examples/boids_controller.py [--seconds 10]

Each robot applies (all numpy, no Python loop over robots)

    F = m (c_sep separation + c_ali alignment + c_coh cohesion - k (v - v_des))
        + paper_obstacle_force()

where the boids terms use the neighbours within `NEIGHBOUR_RANGE`, and the last term is
the paper's -m k_R phi'(delta*) e_d* for the closest sensed obstacle, which keeps the
paper's safety term. Actuator limits, physics and collision counting are swarmsim's.
"""

import argparse
import pathlib
import time

import numpy as np
import swarmsim

REPO = pathlib.Path(__file__).resolve().parents[2]
SCENARIO = REPO / "scenarios" / "swarm" / "swarm_1k_poisson_field.toml"

NEIGHBOUR_RANGE = 1.5  # m
SEPARATION_RANGE = 0.5  # m
C_SEPARATION = 0.6
C_ALIGNMENT = 0.4
C_COHESION = 0.05


def boids(positions: np.ndarray, velocities: np.ndarray) -> np.ndarray:
    """Separation, alignment and cohesion accelerations, (N, 2).

    Neighbour sums are matrix products with a 0/1 (or weighted) neighbour matrix, so
    the work is a few N x N array operations and BLAS calls.
    """
    sq = (positions**2).sum(axis=1)
    d2 = np.maximum(sq[:, None] + sq[None, :] - 2.0 * positions @ positions.T, 1e-18)
    np.fill_diagonal(d2, np.inf)
    near = (d2 < NEIGHBOUR_RANGE**2).astype(np.float64)
    count = near.sum(axis=1)[:, None]
    has = count > 0
    safe = np.maximum(count, 1.0)
    alignment = np.where(has, near @ velocities / safe - velocities, 0.0)
    cohesion = np.where(has, near @ positions / safe - positions, 0.0)
    # sum_j (q_i - q_j) / |q_i - q_j|^2 over the close neighbours j.
    weight = np.where(d2 < SEPARATION_RANGE**2, 1.0 / d2, 0.0)
    separation = positions * weight.sum(axis=1)[:, None] - weight @ positions
    return C_SEPARATION * separation + C_ALIGNMENT * alignment + C_COHESION * cohesion


def main() -> None:
    parser = argparse.ArgumentParser(description="boids + the paper's obstacle term")
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args()
    text = SCENARIO.read_text() + "\n[plugins.external]\n"
    sim = swarmsim.Simulation(text, overrides={"simulation.duration": args.seconds})
    p = sim.parameters
    v_des = np.array(p["v_des"])
    started = time.perf_counter()
    while sim.steps < sim.total_steps:
        v = sim.velocities
        u = boids(sim.positions, v) - p["k"] * (v - v_des)
        sim.set_forces(p["mass"] * u + sim.paper_obstacle_force())
        sim.step()
        for event in sim.events():
            print(f"t = {event['t']:.2f} s: {event['kind']} robot {event['robot']} / {event['other']}")
    wall = time.perf_counter() - started
    v = sim.velocities
    heading = v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12)
    order = np.linalg.norm(heading.mean(axis=0))
    summary = sim.summary()
    print(f"{sim.robots} robots, {sim.steps} steps ({sim.time:.1f} s) in {wall:.1f} s wall")
    print(f"collisions: {summary['collisions']}; min obstacle gap {summary['min_gap']}")
    print(f"order (|mean heading|) {order:.3f}; converged {summary['converged']}/{sim.robots}")


if __name__ == "__main__":
    main()
