"""Shared helpers of the tie Python tests: the shipped problems and the `tie` CLI they are compared
with. CTest sets TIE_CLI (the tie executable) and PYTHONPATH (<build>/python); by hand:

    PYTHONPATH=build/python TIE_CLI=build/apps/tie/tie /usr/bin/python3 -m pytest tests/python
"""

import json
import os
import re
import subprocess

import pytest

SOURCE_DIR = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.environ.get("TIE_CLI", os.path.join(SOURCE_DIR, "build", "tools", "tie", "tie"))


def problem_path(name):
    return os.path.join(SOURCE_DIR, "problems", name + ".yaml")


def run_cli(*args):
    """The JSON document a successful `tie ARGS...` prints."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def cli_error(*args):
    """The message of a `tie ARGS...` that fails with bad input (exit 2), without 'tie: error: '."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)
    assert done.returncode == 2, (done.returncode, done.stdout, done.stderr)
    assert done.stdout == ""
    return re.sub(r"^tie: (error: )?", "", done.stderr.rstrip("\n"))


@pytest.fixture(scope="session")
def cli():
    assert os.access(CLI, os.X_OK), f"no tie executable at {CLI} (set TIE_CLI)"
    return CLI
