#!/usr/bin/env python3
"""pace's glTF motion against three.js's: world positions and rotations of every animated node.

    compare_three.py PACE ASSET [--case "OPTIONS"]... [--position-tolerance 1e-5] [--rotation-tolerance 1e-5]

For each case (default: one case with no options), runs

    PACE speed ASSET --json OPTIONS
    node tests/js/gltf_sample.mjs ASSET OPTIONS          (three.js GLTFLoader + AnimationMixer)

with the same OPTIONS (--frames, --fps, --animation) and asserts that both list the same objects
(by name) and the same frames (so with no --frames, pace's default range is checked too), that each
frame's time agrees, that world positions agree to position-tolerance × extent (extent: the
diagonal of the animated bounds, as gltf_sample.mjs computes it) and world rotations to
rotation-tolerance (the distance between unit quaternions, q or −q, whichever is nearer; 1e-5 is
about 2e-5 rad). Where three.js applies morph weights (a node whose mesh has morph targets), pace must
report them too, as many, each within rotation-tolerance (absolute): weights missing from pace's
output are a difference, never a comparison left out.

Exit codes: 0 all agree, 1 a difference (each is listed: object, frame, time, both values), or pace
or the sampler failed, 77 Node.js is missing (ctest SKIP_RETURN_CODE).
"""
import argparse
import json
import math
import os
import shlex
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLER = os.path.join(HERE, "..", "js", "gltf_sample.mjs")
SKIP = 77
MAX_LISTED = 25  # differences printed per case; all are counted


def run_json(what, command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise Failure(f"{what} failed (exit {result.returncode}): {shlex.join(command)}\n{result.stderr.strip()}")
    try:
        return json.loads(result.stdout)
    except json.JSONDecodeError as error:
        raise Failure(f"{what} printed no JSON ({error}): {shlex.join(command)}\n{result.stdout[:400]}")


class Failure(Exception):
    pass


def quaternion_distance(p, q):
    """Distance between rotations given as quaternions, up to sign (q and −q are one rotation)."""
    same = math.sqrt(sum((a - b) ** 2 for a, b in zip(p, q)))
    opposite = math.sqrt(sum((a + b) ** 2 for a, b in zip(p, q)))
    return min(same, opposite)


def compare_case(pace, asset, options, position_tolerance, rotation_tolerance):
    """Returns (differences, summary line)."""
    reference = run_json("three.js sampler", ["node", SAMPLER, asset, *options])
    measured = run_json("pace speed", [pace, "speed", asset, "--json", *options])
    extent = reference["extent"]
    position_limit = position_tolerance * extent
    differences = []

    ours = {o["name"]: o for o in measured.get("objects", [])}
    theirs = {o["name"]: o for o in reference["objects"]}
    for name in sorted(theirs.keys() - ours.keys()):
        differences.append(f"object {name!r} (node {theirs[name]['node']}): listed by three.js, missing from pace")
    for name in sorted(ours.keys() - theirs.keys()):
        differences.append(f"object {name!r}: listed by pace, not an animated node (or below one) for three.js")

    worst_position = worst_rotation = worst_weights = 0.0
    weights_compared = 0
    for name in [o["name"] for o in reference["objects"] if o["name"] in ours]:
        want_frames = theirs[name]["frames"]
        got_frames = ours[name].get("frames", [])
        want_list = [f["frame"] for f in want_frames]
        got_list = [f["frame"] for f in got_frames]
        if want_list != got_list:
            differences.append(f"object {name!r}: frames differ: pace {compact(got_list)}, three.js {compact(want_list)}")
            continue
        for want, got in zip(want_frames, got_frames):
            where = f"object {name!r} frame {want['frame']} (t = {want['time']:.6g} s)"
            if abs(got.get("time", math.nan) - want["time"]) > 1e-9:
                differences.append(f"{where}: time pace {got.get('time')} s, three.js {want['time']} s")
            missing = [k for k, n in (("position", 3), ("rotation", 4)) if len(got.get(k) or []) != n]
            if missing:
                differences.append(f"{where}: pace gives no {' or '.join(missing)} of the right size")
                continue
            error = math.dist(got["position"], want["position"])
            worst_position = max(worst_position, error)
            if not error <= position_limit:
                differences.append(f"{where}: position pace {fmt(got['position'])}, three.js {fmt(want['position'])}: "
                                   f"{error:.3g} apart > {position_limit:.3g} ({position_tolerance:g} × extent {extent:.4g})")
            error = quaternion_distance(got["rotation"], want["rotation"])
            worst_rotation = max(worst_rotation, error)
            if not error <= rotation_tolerance:
                differences.append(f"{where}: rotation pace {fmt(got['rotation'])}, three.js {fmt(want['rotation'])}: "
                                   f"{error:.3g} apart (up to sign) > {rotation_tolerance:g}")
            if "weights" in want:
                if "weights" not in got:
                    differences.append(f"{where}: no morph weights from pace, {len(want['weights'])} from three.js "
                                       f"{fmt(want['weights'])}")
                    continue
                weights_compared += 1
                if len(got["weights"]) != len(want["weights"]):
                    differences.append(f"{where}: {len(got['weights'])} morph weights from pace, {len(want['weights'])} from three.js")
                    continue
                error = max(abs(a - b) for a, b in zip(got["weights"], want["weights"]))
                worst_weights = max(worst_weights, error)
                if not error <= rotation_tolerance:
                    differences.append(f"{where}: weights pace {fmt(got['weights'])}, three.js {fmt(want['weights'])}")

    frames = len(reference["frames"])
    summary = (f"{len(theirs)} objects × {frames} frames ({compact(reference['frames'])}, {reference['fps']} fps, "
               f"animations {', '.join(reference['animations'])}); extent {extent:.4g}; largest differences: position "
               f"{worst_position:.2g} ({worst_position / extent:.2g} × extent), rotation {worst_rotation:.2g}")
    if weights_compared:
        summary += f", weights {worst_weights:.2g} ({weights_compared} samples)"
    return differences, summary


def compact(frames):
    """[0, 1, 2, 3, 7] → '0-3,7'; [0, 3, 6, 9] → '0-9x3' (for messages, in pace's --frames syntax)."""
    parts, i = [], 0
    while i < len(frames):
        j = i
        step = frames[i + 1] - frames[i] if i + 1 < len(frames) else 1
        while j + 1 < len(frames) and frames[j + 1] - frames[j] == step:
            j += 1
        if j - i >= 2 or (j > i and step == 1):
            parts.append(f"{frames[i]}-{frames[j]}" + (f"x{step}" if step != 1 else ""))
            i = j + 1
        else:
            parts.append(str(frames[i]))
            i += 1
    return ",".join(parts) if parts else "none"


def fmt(values):
    return "[" + ", ".join(f"{v:.7g}" for v in values) + "]"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pace")
    parser.add_argument("asset")
    parser.add_argument("--case", action="append", default=None,
                        help='options for both pace speed and the sampler, e.g. "--frames 0-48 --fps 30"')
    parser.add_argument("--position-tolerance", type=float, default=1e-5)
    parser.add_argument("--rotation-tolerance", type=float, default=1e-5)
    args = parser.parse_args()
    if shutil.which("node") is None:
        print("compare_three: SKIP: node (Node.js) not found; scripts/setup.sh installs it", file=sys.stderr)
        return SKIP
    if not os.access(args.pace, os.X_OK):
        print(f"compare_three: {args.pace} is not an executable pace", file=sys.stderr)
        return 1

    failed = False
    for case in args.case or [""]:
        label = f"{os.path.basename(args.asset)} [{case or 'defaults'}]"
        try:
            differences, summary = compare_case(args.pace, args.asset, shlex.split(case),
                                                args.position_tolerance, args.rotation_tolerance)
        except Failure as failure:
            print(f"FAIL {label}: {failure}")
            failed = True
            continue
        if differences:
            failed = True
            print(f"FAIL {label}: differences: {len(differences)}; {summary}")
            for line in differences[:MAX_LISTED]:
                print(f"  {line}")
            if len(differences) > MAX_LISTED:
                print(f"  ... and {len(differences) - MAX_LISTED} more")
        else:
            print(f"ok   {label}: {summary}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
