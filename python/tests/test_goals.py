"""Goals from Python: reading them, setting them, and planning desired velocities."""

import numpy as np
import pytest
import swarmsim

from conftest import scenario

TWO_ROBOTS = """
name = "python-goals"

[simulation]
dt = 0.01
duration = 60.0

[controller]
k = 1.0
k_r = 0.05
p = 0.4
v_des = [0.0, 0.0]
avoid_robots = true

[goals]
v0 = 0.5
slow_radius = 0.5
arrival_radius = 0.05
stop_when_arrived = false

[[robots]]
position = [0.0, 0.0]
goal = [2.0, 0.0]

[[robots]]
position = [0.0, 3.0]
"""


def test_goals_and_arrivals_are_arrays_per_robot():
    sim = swarmsim.Simulation(TWO_ROBOTS)
    goals = sim.goals
    assert goals.shape == (2, 2) and goals.dtype == np.float64
    assert goals[0].tolist() == [2.0, 0.0]
    assert np.isnan(goals[1]).all(), "the second robot has no goal"
    assert sim.arrived.dtype == np.bool_ and sim.arrived.tolist() == [False, False]
    sim.step(1500)
    assert sim.arrived.tolist() == [True, False]
    assert np.linalg.norm(sim.positions[0] - goals[0]) < 0.05


def test_set_goals_sends_every_robot_to_its_new_goal():
    sim = swarmsim.Simulation(TWO_ROBOTS)
    sim.step(100)
    new = np.array([[-1.0, 0.0], [1.0, 3.0]])
    sim.set_goals(new)
    assert sim.goals.tolist() == new.tolist()
    assert sim.arrived.tolist() == [False, False]
    sim.step(1500)
    assert sim.arrived.tolist() == [True, True]
    assert np.linalg.norm(sim.positions - new, axis=1).max() < 0.05


def test_set_desired_velocities_overrides_goals_until_cleared():
    sim = swarmsim.Simulation(TWO_ROBOTS)
    planned = np.array([[0.0, 0.2], [0.2, 0.0]])
    sim.set_desired_velocities(planned)
    sim.step(800)
    assert sim.desired_velocities.tolist() == planned.tolist()
    # The paper's law regulates to the planned velocity: e^-8 of the error is left.
    assert np.abs(sim.velocities - planned).max() < 1e-3
    sim.set_desired_velocities(None)
    assert sim.desired_velocities[1].tolist() == [0.0, 0.0], "the scenario's v_des is back"
    sim.step(3000)
    assert sim.arrived[0], "back to its goal once the plan is cleared"
    assert np.linalg.norm(sim.velocities[1]) < 1e-3, "no goal, v_des = 0: it stops"


def test_bad_goals_and_velocities_are_value_errors():
    sim = swarmsim.Simulation(TWO_ROBOTS)
    with pytest.raises(ValueError, match=r"shape \(2, 2\)"):
        sim.set_goals(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="robot 1 has"):
        sim.set_goals(np.array([[0.0, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="desired velocities must be finite"):
        sim.set_desired_velocities(np.array([[0.0, 0.0], [np.inf, 0.0]]))
    without_goals = swarmsim.Simulation(scenario("paper/fig12_four_convex.toml"))
    with pytest.raises(ValueError, match=r"needs a `\[goals\]` table"):
        without_goals.set_goals(np.zeros((1, 2)))


def test_a_removed_robot_reports_its_arrival_and_nothing_senses_it():
    removing = TWO_ROBOTS.replace("stop_when_arrived = false", 'on_arrival = "remove"\nstop_when_arrived = false')
    sim = swarmsim.Simulation(removing)
    sim.step(1500)
    assert sim.arrived.tolist() == [True, False]
    # Robot 0 left the world where it arrived: its state is frozen there, finite.
    at = sim.positions[0].copy()
    assert np.linalg.norm(at - sim.goals[0]) < 0.05
    sim.step(200)
    assert sim.positions[0].tolist() == at.tolist()
    assert np.isfinite(sim.positions).all() and np.isfinite(sim.velocities).all()
    assert sim.goals[0].tolist() == [2.0, 0.0]
    # Its entry of new goals is checked but not used: it stays removed and arrived.
    sim.set_goals(np.array([[5.0, 5.0], [0.0, 4.0]]))
    sim.step(500)
    assert sim.arrived.tolist() == [True, True]
    assert sim.positions[0].tolist() == at.tolist()
