"""`cmake --install build --prefix DIR` puts the package in DIR/lib/python3/dist-packages/pace/,
and the pace.pth beside Python 3.11's site directory of DIR makes it importable the way Debian's
Python reads /usr/local (site.addsitedir: what site.py does with each site directory)."""

import os
import shutil
import subprocess
import sys

import pytest


def test_installed_package_imports_through_its_pth(tmp_path):
    build = os.environ.get("PACE_BINARY_DIR")
    cmake = shutil.which("cmake")
    if not build or not cmake:
        pytest.skip("PACE_BINARY_DIR (set by ctest) or cmake missing")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True, capture_output=True)
    package = prefix / "lib" / "python3" / "dist-packages" / "pace"
    assert (package / "__init__.py").exists() and (package / "__init__.pyi").exists()
    site_dir = prefix / "lib" / ("python%d.%d" % sys.version_info[:2]) / "dist-packages"
    script = ("import site, sys; site.addsitedir(%r); import pace; "
              "print(pace.__file__); print(pace.anim.Path('bspline', [[0, 0, 0], [1, 0, 0], [2, 0, 0], "
              "[3, 0, 0]]).length())" % str(site_dir))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    printed_file, length = done.stdout.split()
    assert os.path.realpath(printed_file) == os.path.realpath(package / "__init__.py")
    assert float(length) == pytest.approx(3.0, rel=1e-12)
