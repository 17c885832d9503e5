"""swarmsim.Campaign: a campaign's runs stepped from Python into the directory layout
`swarmsim sweep` writes, so that `sweep merge` and `sweep plot` read them."""

import csv
import json
import subprocess

import numpy as np
import pytest
import swarmsim

from conftest import REPO, scenario

# Columns of results.csv that depend on the machine and the moment, and the worker
# pool's size: a sweep runs each run on one thread, Python on the process's pool, which
# the first simulation of the process sized (the records do not depend on it).
WALL = {"wall_time_s", "robot_steps_per_s", "threads"}


def write_campaign(tmp_path, text=None, replicates=2, output=""):
    """A 2-point x `replicates` campaign of the one-robot Fig. 8 scenario in tmp_path,
    with `output` as its [output] table's lines."""
    base = tmp_path / "base.toml"
    base.write_text(text if text is not None else scenario("paper/fig08_single_ellipse.toml").read_text())
    campaign = tmp_path / "campaign.toml"
    campaign.write_text(
        f"""scenario = "base.toml"
seed = 3
replicates = {replicates}

[[axis]]
key = "controller.p"
values = [0.3, 0.5]

[output]
{output}
"""
    )
    return campaign


def step_to_end(sim):
    while sim.steps < sim.total_steps:
        if sim.step(min(500, sim.total_steps - sim.steps)) == 0:
            break


def results(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k not in WALL} for row in csv.DictReader(f)]


def test_python_runs_merge_into_the_table_swarmsim_sweep_writes(tmp_path, swarmsim_bin):
    campaign = write_campaign(tmp_path, output="trajectory = true\nevents = true\nscenario = true")
    with swarmsim.Campaign(campaign, tmp_path / "py") as c:
        runs = c.pending()
        assert [r.id for r in runs] == ["r00000", "r00001", "r00002", "r00003"]
        assert [r.values["controller.p"] for r in runs] == [0.3, 0.3, 0.5, 0.5]
        for run in runs:
            with c.simulation(run) as sim:
                step_to_end(sim)
            assert run.complete
        assert c.pending() == []
        report = c.merge()
    assert report["whole"] and report["rows"] == 4 and report["failed"] == 0
    subprocess.run(
        [swarmsim_bin, "sweep", campaign, "--out", tmp_path / "cli", "--jobs", "1", "--quiet"],
        check=True,
        cwd=REPO,
        capture_output=True,
    )
    assert results(tmp_path / "py" / "results.csv") == results(tmp_path / "cli" / "results.csv")
    for run in runs:
        py, cli = tmp_path / "py" / "runs" / run.id, tmp_path / "cli" / "runs" / run.id
        names = sorted(p.name for p in py.iterdir())
        assert names == sorted(p.name for p in cli.iterdir())
        assert set(names) >= {"trajectory.csv", "events.csv", "scenario.toml", "run.json"}
        for name in set(names) - {"summary.json"}:
            assert (py / name).read_bytes() == (cli / name).read_bytes(), (run.id, name)
        py_summary = json.loads((py / "summary.json").read_text())
        cli_summary = json.loads((cli / "summary.json").read_text())
        assert {k: v for k, v in py_summary.items() if k not in WALL} == {
            k: v for k, v in cli_summary.items() if k not in WALL
        }
    # `sweep` into the Python-written directory finds every run complete and redoes none.
    swept = subprocess.run(
        [swarmsim_bin, "sweep", campaign, "--out", tmp_path / "py", "--jobs", "1"],
        check=True,
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert "4 runs, 4 already complete, 0 completed" in swept.stderr + swept.stdout, swept.stderr


def test_a_python_controller_campaign_merges_with_sweep_merge(tmp_path, swarmsim_bin):
    # The scenario's forces come from numpy through [plugins.external], which only
    # Python can run; `swarmsim sweep merge` still reads its runs.
    text = scenario("paper/fig08_single_ellipse.toml").read_text() + "\n[plugins.external]\n"
    campaign = write_campaign(tmp_path, text, replicates=1)
    c = swarmsim.Campaign(campaign, tmp_path / "camp")
    for run in c.pending():
        with c.simulation(run.id) as sim:
            p = sim.parameters
            while True:
                force = -p["k"] * (sim.velocities - np.array(p["v_des"])) + sim.paper_obstacle_acceleration()
                sim.set_forces(p["mass"] * force)
                if sim.steps == sim.total_steps:
                    break
                sim.step()
    c.close()
    merged = subprocess.run(
        [swarmsim_bin, "sweep", "merge", tmp_path / "camp"], cwd=REPO, capture_output=True, text=True
    )
    assert merged.returncode == 0, merged.stderr
    rows = results(tmp_path / "camp" / "results.csv")
    assert [r["status"] for r in rows] == ["completed", "completed"]
    assert [float(r["controller.p"]) for r in rows] == [0.3, 0.5]
    assert all(float(r["collisions.robot_obstacle"]) == 0 for r in rows)
    status = subprocess.run(
        [swarmsim_bin, "sweep", "status", tmp_path / "camp"], cwd=REPO, capture_output=True, text=True
    )
    assert status.returncode == 0 and "2 done" in status.stdout + status.stderr, status.stdout + status.stderr
    plotted = subprocess.run(
        [swarmsim_bin, "sweep", "plot", tmp_path / "camp", "--x", "controller.p", "--metric", "min_gap"],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert plotted.returncode == 0, plotted.stderr
    assert any((tmp_path / "camp" / "plots").glob("*.png"))


def test_a_run_ended_early_or_by_an_exception_is_failed_and_pending_again(tmp_path):
    campaign = write_campaign(tmp_path, replicates=1)
    c = swarmsim.Campaign(campaign, tmp_path / "camp")
    first, second = c.pending()
    sim = c.simulation(first)
    sim.step(10)
    with pytest.raises(RuntimeError, match="campaign run is complete only at the scenario's end"):
        sim.finish()
    outcome = json.loads((first.directory / "run.json").read_text())
    assert outcome["status"] == "failed" and "step 10 of" in outcome["error"]
    assert not (first.directory / "summary.json").exists()
    with pytest.raises(ZeroDivisionError):
        with c.simulation(second) as sim:
            sim.step(5)
            1 / 0
    outcome = json.loads((second.directory / "run.json").read_text())
    assert outcome["status"] == "failed" and "ZeroDivisionError" in outcome["error"]
    assert [r.id for r in c.pending()] == [first.id, second.id]
    report = c.merge()
    assert report["failed"] == 2 and report["whole"]
    with c.simulation(first) as sim:
        step_to_end(sim)
    assert [r.id for r in c.pending()] == [second.id]
    c.close()
    with pytest.raises(RuntimeError, match="closed"):
        c.simulation(second)


def test_the_directory_is_locked_while_open_and_another_campaign_is_refused(tmp_path, swarmsim_bin):
    campaign = write_campaign(tmp_path, replicates=1)
    c = swarmsim.Campaign(campaign, tmp_path / "camp")
    swept = subprocess.run(
        [swarmsim_bin, "sweep", campaign, "--out", tmp_path / "camp"], cwd=REPO, capture_output=True, text=True
    )
    assert swept.returncode != 0 and "PID" in swept.stderr, swept.stderr
    with pytest.raises(OSError, match="in use"):
        swarmsim.Campaign(campaign, tmp_path / "camp")
    c.close()
    other = tmp_path / "other.toml"
    other.write_text(campaign.read_text().replace("seed = 3", "seed = 4"))
    with pytest.raises(OSError, match="force=True"):
        swarmsim.Campaign(other, tmp_path / "camp")
    with pytest.raises(KeyError, match="no run r00009"):
        swarmsim.Campaign(campaign, tmp_path / "camp").simulation("r00009")


def test_a_bad_axis_value_is_refused_before_any_run(tmp_path):
    campaign = write_campaign(tmp_path, replicates=1)
    campaign.write_text(campaign.read_text().replace("[0.3, 0.5]", "[0.3, -1.0]"))
    with pytest.raises(swarmsim.ScenarioError, match="controller.p"):
        swarmsim.Campaign(campaign, tmp_path / "camp")
    assert not (tmp_path / "camp" / "runs").exists() or not any((tmp_path / "camp" / "runs").iterdir())
