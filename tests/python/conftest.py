"""Shared fixtures of the Python tests: the source tree's robots and scenarios, and the command.

The suite runs against an installed glissade (make test-python installs it into a venv and runs
pytest outside the source tree); GLISSADE_SOURCE_DIR names the checkout and GLISSADE_CLI the built
command the bindings are compared with.
"""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import glissade

ROOT = pathlib.Path(os.environ.get("GLISSADE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def scenario_file(name):
    """scenarios/<name>.yaml of the source tree."""
    return str(ROOT / "scenarios" / (name + ".yaml"))


def robot_file(name):
    """models/<name>/<name>.yaml of the source tree."""
    return str(ROOT / "models" / name / (name + ".yaml"))


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def anymal():
    return glissade.load_robot(robot_file("anymal"))


@pytest.fixture(scope="session")
def standing(anymal):
    """The nominal state at rest (nx,), feet on the ground."""
    return np.concatenate([anymal.q_nominal, np.zeros(anymal.nv)])


@pytest.fixture(scope="session")
def cli():
    """The glissade command of the build (GLISSADE_CLI). make test-python sets it; without it the
    comparisons with the command cannot run, which is a failure, not a skip."""
    path = os.environ.get("GLISSADE_CLI")
    assert path and os.path.exists(path), "GLISSADE_CLI must name the built glissade command"
    return path


def run_cli(cli, *args):
    """Runs the command; returns its completed process (output captured)."""
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=600, check=True)
