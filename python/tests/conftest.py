"""Shared fixtures: the CLI built beside the module (VJSYNTH_CLI, set by CTest), run as a user would."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("VJSYNTH_CLI", str(ROOT / "build" / "vjsynth"))

# Fields that are wall times: they differ between any two runs, so comparisons leave them out.
TIMINGS = {"seconds", "reachable_seconds"}


def run_cli(*args, cwd=None, check=True):
    """Runs `vjsynth ARGS`; returns (exit status, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check and p.returncode not in (0, 1):
        raise AssertionError(f"vjsynth {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_errors(*args):
    """The problems `vjsynth ARGS` reports with exit status 2, without their 'error: ' prefix."""
    status, _, err = run_cli(*args, check=False)
    assert status == 2, f"expected exit status 2, got {status}: {err}"
    return [line[len("error: "):] for line in err.splitlines() if line.startswith("error: ")]


def without_timings(value):
    """The JSON value with every wall-time field removed, at any depth."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def read_json(path):
    return json.loads(pathlib.Path(path).read_text())


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def default_spec_path():
    return ROOT / "specs" / "default.json"
