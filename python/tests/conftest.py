"""Shared paths for the swarmsim Python tests."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def scenario(relative: str) -> pathlib.Path:
    """A shipped scenario by its path under scenarios/."""
    return REPO / "scenarios" / relative


@pytest.fixture
def swarmsim_bin() -> pathlib.Path:
    """The command-line binary, built by `cargo build --release` (or SWARMSIM_BIN)."""
    path = pathlib.Path(os.environ.get("SWARMSIM_BIN", REPO / "target" / "release" / "swarmsim"))
    if not path.is_file():
        if "SWARMSIM_BIN" in os.environ:
            pytest.fail(f"SWARMSIM_BIN={path} does not exist")
        pytest.skip(f"{path} is not built; run `cargo build --release` first")
    return path
