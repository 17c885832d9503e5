"""swarmsim.run gives what the command line gives."""

import csv
import json
import math
import subprocess

import pytest
import swarmsim

from conftest import REPO, scenario

# The only summary fields that depend on the machine and the moment.
TIMING = {"wall_time_s", "robot_steps_per_s", "threads"}


def without_timing(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in TIMING}


@pytest.mark.parametrize("name", ["paper/fig10_six_circles.toml", "paper/fig12_four_convex.toml"])
def test_run_returns_the_cli_summary_and_files(tmp_path, swarmsim_bin, name):
    cli_out = tmp_path / "cli"
    subprocess.run(
        [swarmsim_bin, "run", scenario(name), "--out", cli_out, "--quiet"],
        check=True,
        cwd=REPO,
    )
    cli = json.loads((cli_out / "summary.json").read_text())

    py_out = tmp_path / "py"
    in_memory = swarmsim.run(str(scenario(name)))
    written = swarmsim.run(scenario(name), out=py_out)

    assert without_timing(in_memory) == without_timing(cli)
    assert without_timing(written) == without_timing(cli)
    assert json.loads((py_out / "summary.json").read_text()) == written
    for file in ["trajectory.csv", "events.csv", "scenario.toml"]:
        assert (py_out / file).read_bytes() == (cli_out / file).read_bytes(), file
    assert cli["wall_time_s"] > 0 and in_memory["wall_time_s"] > 0


def test_run_accepts_toml_text_and_overrides():
    text = scenario("paper/fig08_single_ellipse.toml").read_text()
    base = swarmsim.run(text)
    shorter = swarmsim.run(text, overrides={"simulation.duration": 10.0, "controller.p": 0.3})
    assert base["steps"] == 12000
    assert shorter["steps"] == 1000
    assert shorter["scenario"] == base["scenario"]


def test_run_refuses_a_non_empty_directory_without_force(tmp_path):
    out = tmp_path / "run"
    path = scenario("paper/fig08_single_ellipse.toml")
    swarmsim.run(path, out=out, overrides={"simulation.duration": 1.0})
    with pytest.raises(OSError, match="not empty; pass force=True to overwrite it"):
        swarmsim.run(path, out=out, overrides={"simulation.duration": 1.0})
    summary = swarmsim.run(path, out=out, overrides={"simulation.duration": 1.0}, force=True)
    assert summary["steps"] == 100


def test_record_dtypes_name_every_column_in_file_order(tmp_path):
    out = tmp_path / "run"
    swarmsim.run(scenario("paper/fig12_four_convex.toml"), out=out)
    for file, dtypes in [
        ("trajectory.csv", swarmsim.TRAJECTORY_DTYPES),
        ("events.csv", swarmsim.EVENT_DTYPES),
    ]:
        header = (out / file).read_text().splitlines()[0].split(",")
        # `theta` is written only when some robot has a heading; this run has none.
        assert header == [c for c in dtypes if c != "theta"], file
    assert list(swarmsim.TRAJECTORY_DTYPES)[-1] == "theta"
    drives = tmp_path / "drives"
    swarmsim.run(
        scenario("robots/epuck_disk_swap.toml"),
        out=drives,
        overrides={"simulation.duration": 0.5},
    )
    header = (drives / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header == list(swarmsim.TRAJECTORY_DTYPES)


def test_a_mixed_run_leaves_theta_empty_for_robots_without_a_heading(tmp_path):
    out = tmp_path / "mixed"
    swarmsim.run(
        scenario("robots/mixed_drives.toml"), out=out, overrides={"simulation.duration": 1.0}
    )
    with open(out / "robots.csv", newline="") as f:
        robots = list(csv.DictReader(f))
    drives = {int(r["robot"]) for r in robots if r["kinematics"] == "differential-drive"}
    assert len(drives) == 16
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows and list(rows[0])[-1] == "theta"
    for row in rows:
        if int(row["robot"]) in drives:
            assert -math.pi <= float(row["theta"]) < math.pi
        else:
            # Empty, never NaN: pandas reads it as NaN with TRAJECTORY_DTYPES.
            assert row["theta"] == "", row


def test_record_dtypes_come_from_the_writer_and_read_csv_as_parquet_types(tmp_path):
    pd = pytest.importorskip("pandas")
    # Built by the extension from the Parquet writer's schema, not written twice.
    assert swarmsim.TRAJECTORY_DTYPES is swarmsim._swarmsim.TRAJECTORY_DTYPES
    assert swarmsim.EVENT_DTYPES is swarmsim._swarmsim.EVENT_DTYPES
    out = tmp_path / "run"
    swarmsim.run(scenario("paper/fig12_four_convex.toml"), out=out)
    trajectory = pd.read_csv(out / "trajectory.csv", dtype=swarmsim.TRAJECTORY_DTYPES)
    assert str(trajectory["robot"].dtype) == "uint32"
    assert str(trajectory["obstacle"].dtype) == "UInt32"
    assert trajectory["obstacle"].isna().any() and trajectory["obstacle"].notna().any()
    events = pd.read_csv(out / "events.csv", dtype=swarmsim.EVENT_DTYPES)
    assert str(events["kind"].dtype) == "category"
    assert str(events["other"].dtype) == "uint32"


def test_force_replaces_only_a_run_directory(tmp_path):
    (tmp_path / "keep.txt").write_text("x")
    path = scenario("paper/fig08_single_ellipse.toml")
    with pytest.raises(OSError, match="is not a swarmsim run directory") as refused:
        swarmsim.run(path, out=tmp_path, overrides={"simulation.duration": 1.0}, force=True)
    assert "--" not in str(refused.value)
    assert (tmp_path / "keep.txt").read_text() == "x"


def test_run_gives_the_cli_warnings_and_expectations(tmp_path, swarmsim_bin):
    # A run that warns (a stiff time step), with an [expect] table that holds.
    path = REPO / "tests" / "it" / "one_run_path.toml"
    # The process's pool is sized once; the command line is given the same thread count.
    in_memory = swarmsim.run(path)
    written = swarmsim.run(path, out=tmp_path / "py")
    cli_out = tmp_path / "cli"
    threads = str(in_memory["threads"])
    subprocess.run(
        [swarmsim_bin, "run", path, "--out", cli_out, "--threads", threads, "--quiet"],
        check=True,
        cwd=REPO,
    )
    wall = {"wall_time_s", "robot_steps_per_s"}
    cli = {k: v for k, v in json.loads((cli_out / "summary.json").read_text()).items() if k not in wall}
    assert any(w["kind"] == "stiff-time-step" for w in cli["warnings"])
    assert len(cli["expectations"]) == 3 and all(e["pass"] for e in cli["expectations"])
    for summary in [in_memory, written]:
        assert {k: v for k, v in summary.items() if k not in wall} == cli
