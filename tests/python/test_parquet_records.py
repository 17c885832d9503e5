"""Parquet records read by real tools: pyarrow and pandas open the trajectory of a shipped
scenario and the events of a scenario with deliberate impacts, and find the same columns,
types, rows and values (bit for bit) as the CSV run of the same scenario."""

import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

REPO = Path(__file__).resolve().parents[2]
SWARMSIM = Path(os.environ.get("SWARMSIM_BIN", REPO / "target" / "release" / "swarmsim"))

# No shipped scenario has a collision (the controller avoids them), so the events come
# from robots that ignore obstacles (k_r tiny): three drive into a circle, and a fast
# robot runs into a slower one ahead of it (0.6 m/s against 0 m/s, both relaxing to
# v_des = 0.3 m/s; the 0.3 m rim-to-rim gap closes at t = ln 2 s).
IMPACTS = """
name = "impacts"
[simulation]
dt = 0.01
duration = 30.0
record_every = 10
[controller]
k = 1.0
k_r = 1e-9
p = 0.4
v_des = [0.3, 0.0]
[[robots]]
position = [-3.0, -0.5]
velocity = [0.3, 0.0]
[[robots]]
position = [-3.0, 0.0]
velocity = [0.3, 0.0]
[[robots]]
position = [-3.0, 0.5]
velocity = [0.3, 0.0]
[[robots]]
position = [-2.0, 3.0]
velocity = [0.6, 0.0]
[[robots]]
position = [-1.5, 3.0]
velocity = [0.0, 0.0]
[[obstacles]]
shape = "circle"
center = [0.0, 0.0]
radius = 1.0
"""

# (scenario file, duration override): a swarm for the trajectory, the impacts for the
# events. A None file is the inline IMPACTS scenario.
SCENARIOS = {
    # 100 s: long enough that robots reach the obstacles, so gap and obstacle hold both
    # values and nulls.
    "swarm": ("scenarios/swarm/swarm_600_mixed_field.toml", "100"),
    "collisions": (None, "30"),
}

TRAJECTORY_TYPES = {
    "t": pa.float64(),
    "robot": pa.uint32(),
    "x": pa.float64(),
    "y": pa.float64(),
    "vx": pa.float64(),
    "vy": pa.float64(),
    "ux": pa.float64(),
    "uy": pa.float64(),
    "gap": pa.float64(),
    "obstacle": pa.uint32(),
}
TRAJECTORY_NULLABLE = {"gap", "obstacle"}
EVENT_TYPES = {
    "t": pa.float64(),
    "kind": pa.dictionary(pa.int32(), pa.string()),
    "robot": pa.uint32(),
    "other": pa.uint32(),
    "x": pa.float64(),
    "y": pa.float64(),
    "depth": pa.float64(),
}
FLOAT_COLUMNS = {"t", "x", "y", "vx", "vy", "ux", "uy", "gap", "depth"}


def run(scenario, duration, fmt, out):
    subprocess.run(
        [str(SWARMSIM), "run", str(scenario), "--out", str(out), "--quiet",
         "--duration", duration, "--format", fmt, "--threads", "2"],
        check=True,
    )
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    if not SWARMSIM.is_file():
        pytest.fail(f"{SWARMSIM} is missing: build it with cargo build --release first")
    root = tmp_path_factory.mktemp("runs")
    impacts = root / "impacts.toml"
    impacts.write_text(IMPACTS)
    files = {
        name: REPO / scenario if scenario else impacts
        for name, (scenario, _) in SCENARIOS.items()
    }
    return {
        name: {
            fmt: run(files[name], duration, fmt, root / f"{name}-{fmt}")
            for fmt in ("csv", "parquet")
        }
        for name, (_, duration) in SCENARIOS.items()
    }


def read_csv(path, types):
    # Before pandas 3 the default float parser is fast but not always correctly rounded;
    # pandas 3 rounds correctly by default and deprecates the option.
    precision = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    return pd.read_csv(path, dtype={
        name: "float64" for name in types if name in FLOAT_COLUMNS
    } | {"kind": "string"}, **precision)


def assert_same_values(csv_frame, table, types):
    assert len(csv_frame) == table.num_rows
    for name in types:
        column = table.column(name)
        if name in FLOAT_COLUMNS:
            values = column.to_numpy(zero_copy_only=False)
            expected = csv_frame[name].to_numpy(dtype="float64")
            missing = np.isnan(expected)
            assert np.array_equal(missing, np.isnan(values)), name
            # Bit for bit, not within a tolerance.
            assert np.array_equal(
                expected[~missing].view(np.uint64), values[~missing].view(np.uint64)
            ), name
        elif name == "kind":
            assert column.to_pylist() == csv_frame[name].tolist()
        else:
            csv_column = csv_frame[name]
            assert column.null_count == int(csv_column.isna().sum()), name
            present = ~csv_column.isna().to_numpy()
            values = column.to_numpy(zero_copy_only=False)
            parquet_values = np.asarray(values, dtype="float64")[present]
            assert np.array_equal(csv_column.to_numpy(dtype="float64")[present], parquet_values), name


def check_schema(table, types, nullable):
    assert table.schema.names == list(types)
    for field in table.schema:
        assert field.type == types[field.name], (field.name, field.type)
        assert field.nullable == (field.name in nullable), field.name


def test_trajectory_columns_types_rows_and_values(runs):
    csv_dir, parquet_dir = runs["swarm"]["csv"], runs["swarm"]["parquet"]
    path = parquet_dir / "trajectory.parquet"
    table = pq.read_table(path)
    check_schema(table, TRAJECTORY_TYPES, TRAJECTORY_NULLABLE)
    frame = pd.read_parquet(path)
    assert str(frame["robot"].dtype) == "uint32"
    assert all(str(frame[c].dtype) == "float64" for c in FLOAT_COLUMNS & set(frame.columns))
    nullable = pd.read_parquet(path, dtype_backend="numpy_nullable")
    assert str(nullable["obstacle"].dtype) == "UInt32"
    csv_frame = read_csv(csv_dir / "trajectory.csv", TRAJECTORY_TYPES)
    assert list(csv_frame.columns) == list(TRAJECTORY_TYPES)
    assert table.num_rows > 10_000
    assert csv_frame["gap"].isna().any() and csv_frame["gap"].notna().any()
    assert_same_values(csv_frame, table, TRAJECTORY_TYPES)


def test_events_columns_types_rows_and_values(runs):
    csv_dir, parquet_dir = runs["collisions"]["csv"], runs["collisions"]["parquet"]
    path = parquet_dir / "events.parquet"
    table = pq.read_table(path)
    check_schema(table, EVENT_TYPES, set())
    frame = pd.read_parquet(path)
    assert isinstance(frame["kind"].dtype, pd.CategoricalDtype)
    csv_frame = read_csv(csv_dir / "events.csv", EVENT_TYPES)
    assert list(csv_frame.columns) == list(EVENT_TYPES)
    kinds = set(csv_frame["kind"])
    assert {"robot_obstacle", "robot_robot"} <= kinds, kinds
    assert (csv_frame["kind"] == "robot_obstacle").sum() >= 3, csv_frame
    assert_same_values(csv_frame, table, EVENT_TYPES)


def test_metadata_and_row_groups(runs):
    summary = pd.read_json(runs["swarm"]["parquet"] / "summary.json", typ="series")
    for name in ("trajectory", "events"):
        meta = pq.read_metadata(runs["swarm"]["parquet"] / f"{name}.parquet")
        kv = {k.decode(): v.decode() for k, v in meta.metadata.items()}
        assert kv["scenario"] == summary["scenario"]
        assert kv["seed"] == str(summary["seed"])
        assert kv["swarmsim_version"] == summary["swarmsim_version"]
        assert all(meta.row_group(i).num_rows <= 1 << 20 for i in range(meta.num_row_groups))


def test_csv_floats_are_shortest_round_trip_representations(runs):
    """Each CSV float is the shortest text that parses back to the same double, so the
    CSV and the Parquet file can hold the same bits."""
    text = (runs["swarm"]["csv"] / "trajectory.csv").read_text().splitlines()[1:2001]
    checked = 0
    for line in text:
        for field in line.split(","):
            if not field or re.fullmatch(r"\d+", field):
                continue
            value = float(field)
            digits = lambda s: len(re.sub(r"e.*$", "", s.lstrip("-")).replace(".", "").strip("0"))
            assert digits(field) <= max(digits(repr(value)), 1), (field, repr(value))
            checked += 1
    assert checked > 1000
