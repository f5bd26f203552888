#!/usr/bin/env python3
"""compare_three.py can fail: against fake_pace.py (three.js's own samples, altered), every kind
of difference is caught with a message naming the object and frame, and what must pass passes
(unaltered samples, q replaced by −q, differences inside the tolerance). Exit 0 when all hold."""
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
compare = os.path.join(here, "..", "compare_three.py")
fake = os.path.join(here, "fake_pace.py")
asset = os.path.join(here, "..", "assets", "samplers.glb")
frames = "--frames 10-14"
# extent of samplers.glb over these frames is about 14: position tolerance ≈ 1.4e-4
cases = [  # PACE_FAKE, expected exit code, text the output must contain
    ("", 0, "ok   samplers.glb"),
    ("negate", 0, "ok   samplers.glb"),
    ("move:rotation_cubic_child:12:2e-5", 0, "ok   samplers.glb"),
    ("move:rotation_cubic_child:12:1e-3", 1, "object 'rotation_cubic_child' frame 12 (t = 0.5 s): position"),
    ("turn:rotation_linear:13:1e-4", 1, "object 'rotation_linear' frame 13 (t = 0.541667 s): rotation"),
    ("turn:rotation_linear:13:1e-6", 0, "ok   samplers.glb"),
    ("weights:weights_cubic:11:1e-3", 1, "object 'weights_cubic' frame 11 (t = 0.458333 s): weights"),
    ("weights:weights_cubic:11:2e-6", 0, "ok   samplers.glb"),
    ("noweights:weights_linear", 1, "object 'weights_linear' frame 10 (t = 0.416667 s): no morph weights from pace"),
    ("drop:scale_step", 1, "object 'scale_step' (node 6): listed by three.js, missing from pace"),
    ("frames", 1, "frames differ: pace 10-13, three.js 10-14"),
    ("fail", 1, "pace speed failed (exit 2)"),
]
failed = 0
samples = tempfile.NamedTemporaryFile("w", suffix=".json", delete=False)
samples.write(subprocess.run(["node", os.path.join(here, "..", "..", "js", "gltf_sample.mjs"), asset, *frames.split()],
                             check=True, capture_output=True, text=True).stdout)
samples.close()
for setting, want_code, want_text in cases:
    result = subprocess.run([sys.executable, compare, fake, asset, "--case", frames], capture_output=True, text=True,
                            env={**os.environ, "PACE_FAKE": setting, "PACE_FAKE_SAMPLES": samples.name})
    output = result.stdout + result.stderr
    if result.returncode != want_code or want_text not in output:
        failed += 1
        print(f"FAIL PACE_FAKE={setting!r}: exit {result.returncode} (want {want_code}), want output containing "
              f"{want_text!r}; got:\n{output}")
    else:
        print(f"ok   PACE_FAKE={setting!r}: exit {want_code}")
os.unlink(samples.name)
print(f"compare_three_selftest: {len(cases) - failed} of {len(cases)} cases as expected")
sys.exit(1 if failed else 0)
