"""A Python controller: vectorised Reynolds boids plus the paper's obstacle term, on
1,000 robots crossing a Poisson-disk obstacle field.

    python python/examples/boids_controller.py [--seconds 20]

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
    """Separation, alignment and cohesion accelerations, (N, 2)."""
    offset = positions[None, :, :] - positions[:, None, :]  # offset[i, j] = q_j - q_i
    distance = np.linalg.norm(offset, axis=2)
    np.fill_diagonal(distance, np.inf)
    near = distance < NEIGHBOUR_RANGE
    count = near.sum(axis=1, keepdims=True)
    has = count[:, 0] > 0
    safe_count = np.maximum(count, 1)

    close = distance < SEPARATION_RANGE
    away = np.where(close[:, :, None], -offset / np.maximum(distance, 1e-9)[:, :, None] ** 2, 0.0)
    separation = away.sum(axis=1)

    mean_velocity = (near[:, :, None] * velocities[None, :, :]).sum(axis=1) / safe_count
    alignment = np.where(has[:, None], mean_velocity - velocities, 0.0)

    centre = (near[:, :, None] * positions[None, :, :]).sum(axis=1) / safe_count
    cohesion = np.where(has[:, None], centre - positions, 0.0)
    return C_SEPARATION * separation + C_ALIGNMENT * alignment + C_COHESION * cohesion


def main() -> None:
    parser = argparse.ArgumentParser(description="boids + the paper's obstacle term")
    parser.add_argument("--seconds", type=float, default=20.0)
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
