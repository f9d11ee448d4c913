"""Shared fixtures: where the built tools are (C30_BIN, default build/bin)."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def bin_dir() -> pathlib.Path:
    d = pathlib.Path(os.environ.get("C30_BIN", ROOT / "build" / "bin"))
    if not d.is_dir():
        pytest.fail(f"tool directory {d} does not exist: build first (make build)")
    return d


@pytest.fixture(scope="session")
def run_tool(bin_dir):
    """Runs a tool by name; returns the CompletedProcess (text mode)."""

    def run(name, *args, stdin=None, cwd=None):
        return subprocess.run([str(bin_dir / name), *map(str, args)], input=stdin,
                              capture_output=True, text=True, timeout=60, cwd=cwd)

    return run
