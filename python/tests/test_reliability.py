"""Long calls, status and bounds of `swarmsim.Simulation`: Ctrl-C stops `step(n)` at a
step boundary, the summary says "running" before the duration is reached, and forces
set from Python are bounded like scenario values."""

import os
import signal
import threading

import numpy as np
import pytest

import swarmsim
from conftest import scenario


def external(name: str) -> str:
    return scenario(name).read_text() + "\n[plugins.external]\n"


def test_ctrl_c_interrupts_a_long_step_at_a_step_boundary():
    sim = swarmsim.Simulation(
        scenario("paper/fig08_single_ellipse.toml"), overrides={"simulation.duration": 100000.0}
    )
    requested = 1_000_000

    def interrupt():
        # A delay, not a measurement: the signal most likely arrives inside step().
        threading.Event().wait(0.3)
        os.kill(os.getpid(), signal.SIGINT)

    # Python raises KeyboardInterrupt only with its own SIGINT handler, which it does not
    # install when it starts with SIGINT ignored (as a shell's background job does): put
    # it in place, as an interactive session has it.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        thread = threading.Thread(target=interrupt)
        thread.start()
        with pytest.raises(KeyboardInterrupt):
            sim.step(requested)
        thread.join()
    finally:
        signal.signal(signal.SIGINT, previous)
    reached = sim.steps
    assert reached < requested
    # The state is whole: stepping on continues from the boundary reached.
    sim.step(1)
    assert sim.steps == reached + 1


def test_summary_status_is_running_until_the_duration_is_reached():
    sim = swarmsim.Simulation(
        scenario("paper/fig08_single_ellipse.toml"), overrides={"simulation.duration": 0.05}
    )
    assert sim.summary()["status"] == "running"
    sim.step(2)
    assert sim.summary()["status"] == "running"
    sim.step(3)
    assert sim.summary()["status"] == "completed"


@pytest.mark.parametrize("value", [1e10, -1e300, np.inf, np.nan])
def test_forces_beyond_the_force_bound_are_refused(value):
    sim = swarmsim.Simulation(external("paper/fig08_single_ellipse.toml"))
    forces = np.zeros((len(sim.positions), 2))
    forces[0, 1] = value
    with pytest.raises(ValueError, match=r"each component at most 1e9 N in magnitude; robot 0 has \[0, ") as refused:
        sim.set_forces(forces)
    assert "0000000000" not in str(refused.value)
    forces[0, 1] = 1e9
    sim.set_forces(forces)


def test_a_simulation_in_use_by_another_thread_says_so():
    """A call on a Simulation whose step() runs in another thread (GIL released) is a
    clear RuntimeError naming the object, not PyO3's bare "Already borrowed"."""
    sim = swarmsim.Simulation(scenario("swarm/swarm_600_mixed_field.toml"))
    started = threading.Event()

    def step_long():
        started.set()
        sim.step(2000)

    thread = threading.Thread(target=step_long)
    thread.start()
    started.wait()
    errors = []
    while thread.is_alive() and len(errors) < 4:
        for call in (lambda: sim.positions, lambda: sim.step(1)):
            try:
                call()
            except RuntimeError as e:
                errors.append(str(e))
    thread.join()
    assert errors, "no call overlapped the long step"
    for message in errors:
        assert "swarmsim.Simulation is in use by another thread" in message, message
        assert "Already" not in message, message
    assert "in use by another thread" not in repr(sim)
    # Once the other call has returned, the object is usable again.
    before = sim.steps
    sim.step(1)
    assert sim.steps == before + 1
