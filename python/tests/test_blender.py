"""The module loads inside Debian's Blender 3.4 (the same Python 3.11) and evaluates there."""

import os
import shutil
import subprocess
import sys

import pytest

import pace


def test_pace_imports_inside_blender():
    blender = shutil.which("blender")
    if blender is None:
        pytest.skip("blender is not installed (bash scripts/setup.sh --test)")
    package_parent = os.path.dirname(os.path.dirname(pace.__file__))
    script = ("import sys; sys.path.insert(0, %r); import pace; "
              "print('PACE', pace.__version__, pace.anim.Path('catmull-rom', [[0, 0, 0], [3, 4, 0]]).length(), "
              "sys.version_info[:2])" % package_parent)
    done = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python-expr", script],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    line = next(line for line in done.stdout.splitlines() if line.startswith("PACE "))
    assert line == "PACE %s 5.0 (%d, %d)" % (pace.__version__, sys.version_info[0], sys.version_info[1])
