"""The `pace` executable the tests compare the module with (ctest sets PACE_EXECUTABLE)."""

import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("PACE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BAD_INPUT_DIR = os.path.join(SOURCE_DIR, "tests", "bad_input")


def executable():
    path = os.environ.get("PACE_EXECUTABLE")
    if not path or not os.path.exists(path):
        pytest.skip("PACE_EXECUTABLE is not set to the pace executable (ctest sets it)")
    return path


def run(*arguments, cwd=None):
    return subprocess.run([executable(), *arguments], capture_output=True, text=True, check=True, cwd=cwd)


def speed_json(*arguments):
    return json.loads(run("speed", *arguments, "--json").stdout)
