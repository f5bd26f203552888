"""Runs one case of addon_cases.py in Blender's background mode with the add-on's zip, in a fresh
user config and scripts folder (the machine's Blender settings are never read or changed).
Exit 77 (a ctest skip) when Blender is not installed.

Case module_from_sys_path: the zip without its copy of the module, with the build's python/ folder
on Blender's sys.path instead (PYTHONPATH, standing in for an install prefix's pace.pth)."""

import os
import shutil
import subprocess
import sys
import tempfile
import zipfile

zip_path, case = sys.argv[1], sys.argv[2]
blender = shutil.which("blender")
if blender is None:
    print("blender is not installed (bash scripts/setup.sh --test)")
    sys.exit(77)
with tempfile.TemporaryDirectory(prefix="pace-addon-") as home:
    environment = dict(os.environ, BLENDER_USER_CONFIG=os.path.join(home, "config"),
                       BLENDER_USER_SCRIPTS=os.path.join(home, "scripts"), PYTHONDONTWRITEBYTECODE="1")
    environment.pop("PYTHONPATH", None)  # the add-on must find pace by itself (the copy in its zip)
    if case == "module_from_sys_path":
        stripped = os.path.join(home, "pace_timing.zip")
        with zipfile.ZipFile(zip_path) as full, zipfile.ZipFile(stripped, "w") as part:
            for item in full.infolist():
                if not item.filename.startswith("pace_timing/pace/"):
                    part.writestr(item, full.read(item))
        zip_path = stripped
        environment["PYTHONPATH"] = sys.argv[3]
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "addon_cases.py")
    done = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", script, "--",
                           zip_path, case], env=environment, capture_output=True, text=True, timeout=300)
    print(done.stdout[-20000:])
    print(done.stderr[-20000:], file=sys.stderr)
    if done.returncode != 0 or ("CASE PASSED " + case) not in done.stdout:
        sys.exit(1)
