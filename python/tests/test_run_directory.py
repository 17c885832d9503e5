"""swarmsim.Simulation(out=...): a run directory written as Python steps, through the
run path of `swarmsim run`."""

import json
import subprocess
import sys

import numpy as np
import pytest
import swarmsim

from conftest import REPO, scenario

# The summary fields that depend on the machine and the moment.
WALL = {"wall_time_s", "robot_steps_per_s"}
RECORDS = ["trajectory.csv", "events.csv"]


def without_wall(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in WALL}


def cli_run(swarmsim_bin, path, out, threads, *extra):
    subprocess.run(
        [swarmsim_bin, "run", path, "--out", out, "--threads", str(threads), "--quiet", *extra],
        check=True,
        cwd=REPO,
    )
    return json.loads((out / "summary.json").read_text())


def step_to_end(sim, chunk=37):
    """Steps in uneven chunks until the run ends; returns the steps run."""
    ran = 0
    while sim.steps < sim.total_steps:
        stepped = sim.step(min(chunk, sim.total_steps - sim.steps))
        ran += stepped
        if stepped == 0:
            break
    return ran


@pytest.mark.parametrize(
    "name", ["paper/fig10_six_circles.toml", "paper/fig12_four_convex.toml", "swarm/swarm_600_mixed_field.toml"]
)
def test_a_stepped_run_writes_the_directory_swarmsim_run_writes(tmp_path, swarmsim_bin, name):
    path = scenario(name)
    overrides = {"simulation.duration": 5.0} if name.startswith("swarm/") else None
    py_out = tmp_path / "py"
    sim = swarmsim.Simulation(path, overrides=overrides, out=py_out)
    assert not py_out.exists(), "the run is staged beside its target until it finishes"
    step_to_end(sim)
    summary = sim.finish()
    assert sim.run_directory == py_out
    sets = ["--set", "simulation.duration=5.0"] if overrides else []
    cli = cli_run(swarmsim_bin, path, tmp_path / "cli", summary["threads"], *sets)
    for file in RECORDS + ["scenario.toml"]:
        assert (py_out / file).read_bytes() == (tmp_path / "cli" / file).read_bytes(), file
    written = json.loads((py_out / "summary.json").read_text())
    assert written == summary
    assert summary["status"] == "completed" and summary["wall_time_s"] > 0
    assert without_wall(summary) == without_wall(cli)
    assert sorted(p.name for p in py_out.iterdir()) == sorted(p.name for p in (tmp_path / "cli").iterdir())


def test_reading_what_robots_sense_between_steps_changes_nothing_recorded(tmp_path, swarmsim_bin):
    # Percepts are sensed again between steps for the accessors; the records and the
    # summary (gaps, switches, analytic collisions) must not see it.
    path = REPO / "tests" / "it" / "open_run_swap.toml"
    sensed = {False: 0, True: 0}
    with swarmsim.Simulation(path, out=tmp_path / "py") as sim:
        while sim.steps < sim.total_steps and not all(sim.arrived):
            for is_robot in sim.contacts["is_robot"]:
                sensed[bool(is_robot)] += 1
            sim.percepts, sim.paper_obstacle_force()
            sim.step(min(7, sim.total_steps - sim.steps))
    assert sensed[False] > 0 and sensed[True] > 0, sensed
    summary = sim.summary()
    cli = cli_run(swarmsim_bin, path, tmp_path / "cli", summary["threads"])
    for file in RECORDS:
        assert (tmp_path / "py" / file).read_bytes() == (tmp_path / "cli" / file).read_bytes(), file
    written = json.loads((tmp_path / "py" / "summary.json").read_text())
    assert without_wall(written) == without_wall(cli)


def test_a_python_controller_with_the_papers_arithmetic_writes_the_builtin_records(tmp_path, swarmsim_bin):
    # The law in numpy with the built-in rounding, m * (-k (v - v_des) + a_R), through
    # [plugins.external], against the built-in controller from the command line.
    path = scenario("paper/fig10_six_circles.toml")
    text = path.read_text() + "\n[plugins.external]\n"
    sim = swarmsim.Simulation(text, out=tmp_path / "py")
    p = sim.parameters
    v_des = np.array(p["v_des"])
    while True:
        sim.set_forces(p["mass"] * (-p["k"] * (sim.velocities - v_des) + sim.paper_obstacle_acceleration()))
        if sim.steps == sim.total_steps:
            # The final state's row records the force held at finish(), as the built-in
            # controller's row records the force it would apply there.
            break
        sim.step()
    summary = sim.finish()
    cli = cli_run(swarmsim_bin, path, tmp_path / "cli", summary["threads"])
    for file in RECORDS:
        assert (tmp_path / "py" / file).read_bytes() == (tmp_path / "cli" / file).read_bytes(), file
    # The scenario text differs by the external table, and TOML text is named by its
    # `name` key as a file is; everything else the summary reports is the same.
    assert without_wall(summary) == without_wall(cli)
    assert (tmp_path / "py" / "scenario.toml").read_text() == text


def test_the_paper_obstacle_acceleration_is_the_force_over_the_mass():
    sim = swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), overrides={"robot.mass": 2.5})
    sensed = 0
    while sim.steps < sim.total_steps:
        sim.step(100)
        a = sim.paper_obstacle_acceleration()
        assert np.array_equal(2.5 * a, sim.paper_obstacle_force())
        sensed += int(np.any(a != 0.0))
    assert sensed > 0, "the robot senses an obstacle on its way"


def test_parquet_records_are_those_of_swarmsim_run(tmp_path, swarmsim_bin):
    path = scenario("paper/fig12_four_convex.toml")
    with swarmsim.Simulation(path, overrides={"output.format": "parquet"}, out=tmp_path / "py") as sim:
        step_to_end(sim, chunk=250)
    threads = sim.summary()["threads"]
    cli_run(swarmsim_bin, path, tmp_path / "cli", threads, "--set", 'output.format="parquet"')
    for file in ["trajectory.parquet", "events.parquet"]:
        assert (tmp_path / "py" / file).read_bytes() == (tmp_path / "cli" / file).read_bytes(), file
    assert not (tmp_path / "py" / "trajectory.csv").exists()


def test_plot_replay_and_convert_read_a_python_run(tmp_path, swarmsim_bin):
    out = tmp_path / "run"
    with swarmsim.Simulation(scenario("paper/fig12_four_convex.toml"), out=out) as sim:
        step_to_end(sim, chunk=100)
    assert (out / "summary.json").is_file()
    subprocess.run([swarmsim_bin, "plot", out, "--format", "svg"], check=True, cwd=REPO, capture_output=True)
    assert {p.name for p in (out / "plots").iterdir()} >= {"trajectory.svg", "gap.svg", "velocity.svg"}
    subprocess.run([swarmsim_bin, "replay", out], check=True, cwd=REPO, capture_output=True)
    assert (out / "replay.html").stat().st_size > 0
    subprocess.run([swarmsim_bin, "convert", out, "--to", "parquet"], check=True, cwd=REPO, capture_output=True)
    assert (out / "trajectory.parquet").stat().st_size > 0 and (out / "events.parquet").is_file()
    pyarrow = pytest.importorskip("pyarrow.parquet", reason="reading the converted file needs pyarrow")
    table = pyarrow.read_table(out / "trajectory.parquet")
    rows = (out / "trajectory.csv").read_text().count("\n") - 1
    assert table.num_rows == rows


def test_warnings_and_expectations_are_those_of_swarmsim_run(tmp_path, swarmsim_bin):
    path = REPO / "tests" / "it" / "one_run_path.toml"
    sim = swarmsim.Simulation(path, out=tmp_path / "py")
    step_to_end(sim, chunk=3)
    summary = sim.finish()
    cli = cli_run(swarmsim_bin, path, tmp_path / "cli", summary["threads"])
    assert any(w["kind"] == "stiff-time-step" for w in summary["warnings"])
    assert len(summary["expectations"]) == 3 and all(e["pass"] for e in summary["expectations"])
    assert without_wall(summary) == without_wall(cli)


def test_an_expect_key_no_summary_has_fails_before_the_directory_exists(tmp_path):
    text = (REPO / "tests" / "it" / "one_run_path.toml").read_text() + "\nno_such_key = { max = 1 }\n"
    with pytest.raises(swarmsim.ScenarioError, match="no_such_key"):
        swarmsim.Simulation(text, out=tmp_path / "run")
    assert list(tmp_path.iterdir()) == []


def test_finishing_early_is_an_interrupted_run_beside_the_target(tmp_path):
    out = tmp_path / "run"
    sim = swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), out=out)
    sim.step(100)
    summary = sim.finish()
    assert summary["status"] == "interrupted" and summary["steps"] == 100
    assert "interrupted_by" not in summary, "no signal stopped it"
    assert not out.exists()
    kept = tmp_path / "run.interrupted"
    assert sim.run_directory == kept
    assert json.loads((kept / "summary.json").read_text())["status"] == "interrupted"
    # The final observation is recorded, as for an interrupted command-line run.
    assert (kept / "trajectory.csv").read_text().splitlines()[-1].startswith("1.0,")
    with pytest.raises(RuntimeError, match="has ended"):
        sim.step()
    with pytest.raises(RuntimeError, match="has ended"):
        sim.finish()


def test_an_exception_in_the_with_block_keeps_an_incomplete_run(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(ZeroDivisionError):
        with swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), out=out) as sim:
            sim.step(50)
            1 / 0
    assert not out.exists()
    kept = tmp_path / "run.incomplete"
    assert not (kept / "summary.json").exists()
    assert "ZeroDivisionError" in (kept / "incomplete.txt").read_text()
    assert (kept / "trajectory.csv").read_text().startswith("t,robot,")
    assert not any(p.name.startswith(".run.partial") for p in tmp_path.iterdir())


def test_keyboard_interrupt_in_the_with_block_is_an_interrupted_run(tmp_path):
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        with swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), out=out) as sim:
            sim.step(20)
            raise KeyboardInterrupt
    summary = json.loads((tmp_path / "run.interrupted" / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["interrupted_by"] == "SIGINT"
    assert summary["steps"] == 20


def test_a_step_that_fails_keeps_the_records_as_incomplete_and_says_where(tmp_path):
    from test_errors import RUNAWAY

    out = tmp_path / "runaway"
    sim = swarmsim.Simulation(RUNAWAY, out=out)
    with pytest.raises(RuntimeError, match="non-finite") as stopped:
        sim.step(100)
    kept = tmp_path / "runaway.incomplete"
    assert str(kept) in str(stopped.value)
    assert not out.exists() and not (kept / "summary.json").exists()
    assert "non-finite" in (kept / "incomplete.txt").read_text()
    assert (kept / "trajectory.csv").read_text().count("\n") > 10
    with pytest.raises(RuntimeError, match="has ended"):
        sim.finish()


def test_a_released_simulation_leaves_no_finished_result(tmp_path):
    out = tmp_path / "run"
    sim = swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), out=out)
    sim.step(10)
    del sim
    assert not out.exists()
    kept = tmp_path / "run.incomplete"
    assert "before finish()" in (kept / "incomplete.txt").read_text()
    assert not (kept / "summary.json").exists()



def test_a_run_that_stops_when_every_goal_is_reached_stops_where_swarmsim_run_does(tmp_path, swarmsim_bin):
    path = REPO / "tests" / "it" / "open_run_swap.toml"
    sim = swarmsim.Simulation(path, out=tmp_path / "py")
    ran = step_to_end(sim, chunk=500)
    assert ran < sim.total_steps, "every goal is reached before the duration"
    assert sim.step(10) == 0, "the run has stopped where swarmsim run stops"
    summary = sim.finish()
    assert summary["status"] == "completed"
    assert summary["navigation"]["ended_by"] == "all_arrived"
    cli = cli_run(swarmsim_bin, path, tmp_path / "cli", summary["threads"])
    assert ran == cli["steps"]
    for file in RECORDS:
        assert (tmp_path / "py" / file).read_bytes() == (tmp_path / "cli" / file).read_bytes(), file
    assert without_wall(summary) == without_wall(cli)


def test_an_interpreter_that_exits_mid_run_leaves_no_finished_result(tmp_path):
    out = tmp_path / "run"
    code = (
        "import swarmsim\n"
        f"sim = swarmsim.Simulation({str(scenario('paper/fig10_six_circles.toml'))!r}, out={str(out)!r})\n"
        "sim.step(10)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert done.returncode == 0, done.stderr
    assert not out.exists()
    left = sorted(p.name for p in tmp_path.iterdir())
    # Released at exit: kept as incomplete; not released: the staging directory, which
    # the next run into the target removes. Neither holds a summary.
    assert len(left) == 1 and (left[0] == "run.incomplete" or left[0].startswith(".run.partial-")), left
    assert not (tmp_path / left[0] / "summary.json").exists()


def test_a_non_empty_target_is_refused_without_force(tmp_path):
    (tmp_path / "keep.txt").write_text("x")
    with pytest.raises(OSError, match="force=True"):
        swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"), out=tmp_path)
    assert (tmp_path / "keep.txt").read_text() == "x"


def test_finish_without_a_directory_is_an_error():
    sim = swarmsim.Simulation(scenario("paper/fig10_six_circles.toml"))
    with pytest.raises(RuntimeError, match="out=DIR"):
        sim.finish()
    with sim:
        sim.step(3)
    assert sim.steps == 3
