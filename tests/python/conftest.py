"""Fixtures of the graspbench suite (docs/python.md).

CTest runs it with PYTHONPATH at the build's python/ folder (where graspbench is built) and
GRASP_CLI at the `grasp` program, from the source tree. GRASP_YCB_DIR is the caller's: with a
mirror the YCB objects are the meshes, without one the CLI's stand-ins; both sides see the same.
"""
import json
import os
import subprocess

import pytest

import graspbench


@pytest.fixture(scope="session")
def assets():
    return graspbench.Assets()


@pytest.fixture(scope="session")
def cli():
    """Runs `grasp ARGS...`: (exit status, the JSON line or None, stderr)."""
    program = os.environ.get("GRASP_CLI")
    if not program:
        pytest.skip("GRASP_CLI (the grasp program) is not set; ctest sets it")

    def run(*args):
        done = subprocess.run([program, *args], capture_output=True, text=True, timeout=120)
        line = json.loads(done.stdout) if done.returncode == 0 else None
        return done.returncode, line, done.stderr

    return run
