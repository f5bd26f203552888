#!/usr/bin/env python3
"""A stand-in for `pace speed ASSET --json ...` that answers with three.js's own samples, altered as
PACE_FAKE says, so compare_three_selftest.py can show that compare_three.py catches each kind of
difference (and accepts what must pass, such as q for −q). PACE_FAKE:
  ""                      unaltered             negate             every rotation q → −q
  move:NAME:FRAME:DX      x += DX               turn:NAME:FRAME:A  rotation turned by A radians about z
  weights:NAME:FRAME:D    first weight += D     drop:NAME          object missing
  noweights:NAME          no morph weights      frames             last frame missing
  fail                    exit 2 with a message
"""
import json
import math
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
args = sys.argv[1:]
if len(args) < 3 or args[0] != "speed" or "--json" not in args:
    sys.exit("fake_pace: only `speed ASSET --json [OPTIONS]`")
fake = os.environ.get("PACE_FAKE", "")
if fake == "fail":
    print(f"pace speed: {args[1]}: /accessors/3: fake failure", file=sys.stderr)
    sys.exit(2)
options = [a for a in args[2:] if a != "--json"]
if os.environ.get("PACE_FAKE_SAMPLES"):  # the sampler's output for these options, computed once by the caller
    with open(os.environ["PACE_FAKE_SAMPLES"]) as f:
        sampled = json.load(f)
else:
    sampled = json.loads(subprocess.run(["node", os.path.join(here, "..", "..", "js", "gltf_sample.mjs"), args[1],
                                         *options], check=True, capture_output=True, text=True).stdout)
objects = [{"name": o["name"], "timing": "asset", "frames": o["frames"]} for o in sampled["objects"]]
kind, *rest = fake.split(":") if fake else [""]
for o in objects:
    for f in o["frames"]:
        if kind == "negate":
            f["rotation"] = [-c for c in f["rotation"]]
        hit = rest and o["name"] == rest[0] and f["frame"] == int(rest[1]) if kind in ("move", "turn", "weights") else False
        if hit and kind == "move":
            f["position"][0] += float(rest[2])
        if hit and kind == "turn":
            x, y, z, w = f["rotation"]
            s, c = math.sin(float(rest[2]) / 2), math.cos(float(rest[2]) / 2)  # (x y z w) · (0 0 s c)
            f["rotation"] = [x * c + y * s, y * c - x * s, z * c + w * s, w * c - z * s]
        if hit and kind == "weights":
            f["weights"][0] += float(rest[2])
    if kind == "noweights" and o["name"] == rest[0]:
        for f in o["frames"]:
            f.pop("weights", None)
    if kind == "frames":
        o["frames"] = o["frames"][:-1]
if kind == "drop":
    objects = [o for o in objects if o["name"] != rest[0]]
print(json.dumps({"scene": args[1], "objects": objects}))
