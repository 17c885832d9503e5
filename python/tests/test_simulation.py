"""swarmsim.Simulation: state as numpy arrays, Python controllers, the GIL released."""

import threading
import time

import numpy as np
import pytest
import swarmsim

from conftest import scenario


def external(name: str) -> str:
    return scenario(name).read_text() + "\n[plugins.external]\n"


def test_positions_and_velocities_are_float64_rows_per_robot():
    sim = swarmsim.Simulation(scenario("swarm/swarm_600_mixed_field.toml"))
    for array in [sim.positions, sim.velocities, sim.paper_obstacle_force()]:
        assert array.shape == (600, 2)
        assert array.dtype == np.float64
    percepts = sim.percepts
    assert percepts["gap"].shape == (600,) and percepts["gap"].dtype == np.float64
    assert percepts["collision_vector"].shape == (600, 2)
    assert percepts["obstacle"].shape == (600,) and percepts["obstacle"].dtype == np.int64
    before = sim.positions
    sim.step(10)
    assert sim.steps == 10 and sim.time == pytest.approx(0.1)
    assert not np.array_equal(before, sim.positions)


def test_percepts_describe_the_current_state():
    sim = swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"))
    seen = False
    while sim.steps < sim.total_steps and not seen:
        sim.step(50)
        p = sim.percepts
        if p["obstacle"][0] >= 0:
            seen = True
            radius = sim.parameters["radius"]
            vector = p["collision_vector"][0]
            assert np.linalg.norm(vector) - radius == pytest.approx(p["gap"][0], abs=1e-12)
            assert p["gap"][0] <= sim.parameters["sensing_range"]
    assert seen, "the robot never sensed an obstacle"


@pytest.mark.parametrize(
    "name, duration",
    [
        ("paper/fig12_four_convex.toml", None),
        ("paper/fig10_six_circles.toml", None),
        ("swarm/swarm_600_mixed_field.toml", 20.0),
    ],
)
def test_the_paper_law_in_numpy_reproduces_the_builtin_controller(name, duration):
    overrides = {} if duration is None else {"simulation.duration": duration}
    builtin = swarmsim.Simulation(scenario(name), overrides=overrides)
    python = swarmsim.Simulation(external(name), overrides=overrides)
    p = python.parameters
    v_des = np.array(p["v_des"])
    worst = 0.0
    for _ in range(builtin.total_steps):
        force = p["mass"] * (-p["k"] * (python.velocities - v_des)) + python.paper_obstacle_force()
        python.set_forces(force)
        python.step()
        builtin.step()
        worst = max(worst, np.abs(python.positions - builtin.positions).max())
    assert worst <= 1e-12
    assert np.abs(python.velocities - builtin.velocities).max() <= 1e-12
    ours, theirs = python.summary(), builtin.summary()
    for key in ["collisions", "analytic_collisions", "min_gap", "switches", "converged"]:
        assert ours[key] == theirs[key], key


def test_forces_hold_and_actuator_limits_apply():
    sim = swarmsim.Simulation(
        external("paper/fig08_single_ellipse.toml"), overrides={"controller.max_force": 0.01}
    )
    start = sim.velocities.copy()
    sim.set_forces(np.array([[1.0, 0.0]]))
    sim.step(10)
    # Saturated at 0.01 N on a 1 kg robot for 10 steps of 0.01 s.
    assert sim.velocities[0, 0] - start[0, 0] == pytest.approx(0.001, rel=1e-9)


def test_collisions_and_events():
    sim = swarmsim.Simulation(external("paper/fig08_single_ellipse.toml"))
    m = sim.parameters["mass"]
    for _ in range(3000):
        # Straight at the ellipse, no obstacle term.
        sim.set_forces(m * -1.0 * (sim.velocities - np.array([[0.5, 0.0]])))
        sim.step()
        if sim.collisions["robot_obstacle"]:
            break
    assert sim.collisions["robot_obstacle"] == 1
    events = sim.events()
    assert len(events) == 1 and events[0]["kind"] == "robot_obstacle"
    # Stamped with the time the step that made contact started.
    assert events[0]["robot"] == 0 and events[0]["t"] == pytest.approx(sim.time - sim.dt)
    assert sim.events() == []
    assert sim.summary()["collisions"]["robot_obstacle"] == 1


def test_step_releases_the_gil():
    """While one thread is inside a long step(), another thread keeps running Python."""
    long_run = swarmsim.Simulation(scenario("swarm/swarm_600_mixed_field.toml"))
    short = swarmsim.Simulation(
        scenario("paper/fig08_single_ellipse.toml"), overrides={"simulation.duration": 1e6}
    )
    inside = {}
    started = threading.Event()

    def step_long():
        started.set()
        inside["start"] = time.perf_counter()
        long_run.step(3000)
        inside["end"] = time.perf_counter()

    stamps = []
    thread = threading.Thread(target=step_long)
    thread.start()
    started.wait()
    while thread.is_alive():
        short.step(1)
        stamps.append(time.perf_counter())
    thread.join()
    start, end = inside["start"], inside["end"]
    during = [t for t in stamps if start < t < end]
    # With the GIL held for the whole call, the other thread could run only before the
    # call began (one switch interval), never across most of it.
    assert len(during) >= 2
    assert during[-1] - during[0] > 0.5 * (end - start), (start, end, during[:3], during[-3:])
