#!/usr/bin/env python3
"""`pace retime` played by three.js: the retimed motion against the original, both sampled by
three.js (tests/js/gltf_sample.mjs, GLTFLoader + AnimationMixer) — pace's own evaluation is not used.

    check_retime_three.py PACE ASSET --node NAME [--retime "OPTIONS"] [--child NAME] [--child-moves]
                          [--untouched NAME]... [--follows NAME]... [--straight]

Runs `PACE retime ASSET --node NAME -o OUT.glb OPTIONS`; the frames A-B it must have retimed come
from ASSET itself (the min and max of the time accessors of the node's channels, times fps,
rounded; --frames in OPTIONS overrides them) and pace must say it retimed those. Then it samples the ORIGINAL file at 32 samples per frame (the reference path and rotations) and
OUT at 8 samples per frame (three.js sampling frame n·8+k of fps·8). L is the original path's length.
Checks, for the node:
  - ends: the first and last positions are the original's (1e-5·L);
  - path: every retimed sample lies within 1e-4·L of the original path (the dense polyline);
  - distance: the arc length along the original path at each sample follows the timing's closed
    form s(t) = L·progress(t) (1e-4·L), x = (t − A) / (B − A): constant-speed x; ease-in-out sine
    (1 − cos πx) / 2; ease-in-out constant-acceleration with k1 = ease-in, k2 = 1 − ease-out
    (Parent §3.2; v0 = 2 / (1 + k2 − k1)): v0 x² / (2 k1) up to k1, then v0 (k1 / 2 + x − k1) up to
    k2, then 1 − v0 (1 − x)² / (2 (1 − k2)); distance-time knots (frame, fraction): the cubic
    Hermite through them with monotone slopes (secants at the ends, 0 beside a flat or turning
    segment, otherwise the Fritsch–Butland weighted harmonic mean of the two secants); steps in that
    arc length have cv ≤ 1e-3 (constant speed);
  - length: the retimed path's length is the original's (1e-5 relative; both polylines' lengths
    Richardson-extrapolated from spacings h and 2h, so chords' shortfall does not count);
  - rotation: at each sample, the node's world rotation is the original's at the same point of the
    path (2e-3 rad), and so are its morph weights, if it has any (1e-3: the point of the path is
    found from positions, which lie up to 1e-4·L off it between frames);
  - --straight (a straight path: chords are arcs): the world steps have cv ≤ 1e-3 at 8 samples per
    frame and ≤ 1e-6 between frames (constant speed);
  - --child NAME: the child's pose relative to the node (position and rotation) is the original's
    at the same point of the path (1e-4·L, 2e-3 rad); with --child-moves the opposite must hold
    (the child was not retimed with its parent: its relative pose must differ — the check can fail);
  - --untouched NAME: that node moves at frame times exactly as in the original (1e-6);
  - --follows NAME (--scope animation: the whole clip follows one warp): that node's world position
    and rotation are the original's at the same point of the node's path, i.e. at the original time
    the clip's warp shows there (1e-4·L, 2e-3 rad).
Exit codes: 0 pass, 1 a check failed (each is printed), 77 Node.js missing (ctest SKIP_RETURN_CODE).
"""
import argparse
import json
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

from check_retime_kept import load

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLER = os.path.join(HERE, "..", "js", "gltf_sample.mjs")
DENSE = 32  # samples per frame of the original
SPARSE = 8  # samples per frame of the retimed file
SKIP = 77


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"check_retime_three: failed (exit {result.returncode}): {shlex.join(command)}\n{result.stderr}")
    return result.stdout


def sample(asset, fps, first, last, per_frame):
    out = run(["node", SAMPLER, asset, "--fps", repr(fps * per_frame), "--frames",
               f"{first * per_frame}-{last * per_frame}"])
    return {o["name"]: o["frames"] for o in json.loads(out)["objects"]}


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def qmul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz]


def qconj(q):
    return [-q[0], -q[1], -q[2], q[3]]


def qrotate(q, v):
    return qmul(qmul(q, v + [0.0]), qconj(q))[:3]


def qangle(p, q):
    """The angle (radians) of the rotation between unit quaternions p and q, up to sign."""
    return 2 * math.acos(min(1.0, abs(dot(p, q))))


def qnlerp(p, q, s):
    if dot(p, q) < 0:
        q = [-c for c in q]
    r = [a + (b - a) * s for a, b in zip(p, q)]
    n = norm(r)
    return [c / n for c in r]


def polyline_length(points, every=1):
    picked = points[::every]
    if (len(points) - 1) % every:
        picked.append(points[-1])
    return sum(norm(sub(b, a)) for a, b in zip(picked, picked[1:]))


def extrapolated_length(points):
    """Richardson: chords fall short by O(h²), so L ≈ L_h + (L_h − L_2h) / 3."""
    fine, coarse = polyline_length(points), polyline_length(points, 2)
    return fine + (fine - coarse) / 3


class Path:
    """The original dense polyline: the nearest point to a position, as a fractional sample index."""

    def __init__(self, points):
        self.points = points
        self.s = [0.0]
        for a, b in zip(points, points[1:]):
            self.s.append(self.s[-1] + norm(sub(b, a)))
        self.scale = extrapolated_length(points) / self.s[-1]  # polyline arc length → path arc length

    def nearest(self, p, hint):
        """(distance, fractional index) of the nearest point, searching near `hint` first."""
        best = (math.inf, 0.0)
        window = range(max(0, hint - 4 * DENSE), min(len(self.points) - 1, hint + 4 * DENSE))
        for candidates in (window, range(len(self.points) - 1)):
            for i in candidates:
                a, b = self.points[i], self.points[i + 1]
                ab = sub(b, a)
                length2 = dot(ab, ab)
                s = 0.0 if length2 == 0 else min(1.0, max(0.0, dot(sub(p, a), ab) / length2))
                d = norm(sub(p, [x + s * y for x, y in zip(a, ab)]))
                if d < best[0]:
                    best = (d, i + s)
            if best[0] < 1e-3 * self.s[-1]:
                break
        return best

    def arc_length(self, index):
        i = min(int(index), len(self.s) - 2)
        return self.scale * (self.s[i] + (index - i) * (self.s[i + 1] - self.s[i]))


def at_index(frames, index, key):
    i = min(int(index), len(frames) - 2)
    s = index - i
    a, b = frames[i][key], frames[i + 1][key]
    if key == "rotation":
        return qnlerp(a, b, s)
    return [x + s * (y - x) for x, y in zip(a, b)]


def relative_pose(parent, child):
    """The child's position and rotation in its parent's frame (parents without scale)."""
    inverse = qconj(parent["rotation"])
    return qrotate(inverse, sub(child["position"], parent["position"])), qmul(inverse, child["rotation"])


def timing_word(words):
    return words[words.index("--timing") + 1] if "--timing" in words else "constant-speed"


def option(words, name, default):
    return float(words[words.index(name) + 1]) if name in words else default


def acceleration_ease(x, k1, k2):
    """Constant acceleration on [0, k1], speed v0 on [k1, k2], constant deceleration on [k2, 1]."""
    v0 = 2 / (1 + k2 - k1)
    if x < k1:
        return v0 * x * x / (2 * k1)
    if x <= k2:
        return v0 * (k1 / 2 + x - k1)
    return 1 - v0 * (1 - x) ** 2 / (2 * (1 - k2))


def monotone_hermite(knots, t):
    """The cubic Hermite through (frame, fraction) knots with monotone slopes: the end slopes the end
    secants; an inner slope 0 where the secants beside it are not both positive, else the
    Fritsch–Butland weighted harmonic mean (w1 + w2) / (w1 / d1 + w2 / d2), w1 = 2 h2 + h1,
    w2 = h2 + 2 h1 (h1, h2 the spans before and after, d1, d2 their secants)."""
    times, values = [k[0] for k in knots], [k[1] for k in knots]
    n = len(knots)
    d = [(values[i + 1] - values[i]) / (times[i + 1] - times[i]) for i in range(n - 1)]
    h = [times[i + 1] - times[i] for i in range(n - 1)]
    m = [d[0]] + [0.0] * (n - 2) + [d[-1]]
    for i in range(1, n - 1):
        if d[i - 1] * d[i] > 0:
            w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
            m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i])
    if t <= times[0]:
        return values[0]
    if t >= times[-1]:
        return values[-1]
    i = max(k for k in range(n - 1) if times[k] <= t)
    s = (t - times[i]) / h[i]
    return ((2 * s ** 3 - 3 * s ** 2 + 1) * values[i] + (s ** 3 - 2 * s ** 2 + s) * h[i] * m[i] +
            (-2 * s ** 3 + 3 * s ** 2) * values[i + 1] + (s ** 3 - s ** 2) * h[i] * m[i + 1])


def expected_progress(words, t, first, last):
    """The fraction of the length covered at frame t, by the timing's closed form (None: none known)."""
    x = (t - first) / (last - first)
    word = timing_word(words)
    if word == "constant-speed":
        return x
    ease = words[words.index("--ease") + 1] if "--ease" in words else "sine"
    if word == "ease-in-out" and ease == "sine":
        return (1 - math.cos(math.pi * x)) / 2
    if word == "ease-in-out" and ease == "constant-acceleration":
        return acceleration_ease(x, option(words, "--ease-in", 0.25), 1 - option(words, "--ease-out", 0.25))
    if word == "distance-time":
        knots = [[float(c) for c in pair.split(":")] for pair in words[words.index("--timing") + 2].split(",")]
        return monotone_hermite(knots, t)
    return None


def frames_in_file(asset, node_name, words, fps):
    """The frames pace retime must retime, from ASSET: --frames A-B if given, else the node's
    channels' time accessors' min and max (seconds) times fps, rounded."""
    if "--frames" in words:
        first, last = words[words.index("--frames") + 1].split("-")
        return int(first), int(last)
    document, _ = load(asset)
    nodes = [i for i, node in enumerate(document.get("nodes", [])) if node.get("name") == node_name]
    if len(nodes) != 1:
        sys.exit(f"check_retime_three: expected one node named {node_name!r} in {asset}, found {len(nodes)}")
    chosen = words[words.index("--animation") + 1] if "--animation" in words else None
    low, high = math.inf, -math.inf
    for a, animation in enumerate(document.get("animations", [])):
        if chosen is not None and chosen not in (animation.get("name"), str(a)):
            continue
        for channel in animation["channels"]:
            if channel["target"].get("node") != nodes[0]:
                continue
            times = document["accessors"][animation["samplers"][channel["sampler"]]["input"]]
            low, high = min(low, times["min"][0]), max(high, times["max"][0])
    if low == math.inf:
        sys.exit(f"check_retime_three: no channel of {asset} animates {node_name!r}")
    return round(low * fps), round(high * fps)


def cv(values):
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / len(values)) / mean


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("pace")
    parser.add_argument("asset")
    parser.add_argument("--node", required=True)
    parser.add_argument("--retime", default="", help="options for pace retime, in one argument")
    parser.add_argument("--fps", type=float, default=24)
    parser.add_argument("--child")
    parser.add_argument("--child-moves", action="store_true")
    parser.add_argument("--untouched", action="append", default=[])
    parser.add_argument("--follows", action="append", default=[])
    parser.add_argument("--straight", action="store_true")
    args = parser.parse_args()
    if shutil.which("node") is None:
        print("check_retime_three: SKIP: node not found", file=sys.stderr)
        return SKIP

    words = shlex.split(args.retime)
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "retimed.glb")
        printed = run([args.pace, "retime", args.asset, "--node", args.node, "-o", out, "--fps", repr(args.fps),
                       *words])
        first, last = frames_in_file(args.asset, args.node, words, args.fps)
        match = re.search(r"frames (-?\d+)-(-?\d+):", printed)
        if not match or (int(match.group(1)), int(match.group(2))) != (first, last):
            sys.exit(f"check_retime_three: pace retime should have retimed frames {first}-{last} (the input's "
                     f"time accessors), but said:\n{printed}")
        original = sample(args.asset, args.fps, first, last, DENSE)
        retimed = sample(out, args.fps, first, last, SPARSE)

    failures = []
    report = []

    def check(what, value, limit, fail_above=True):
        ok = value <= limit if fail_above else value > limit
        report.append(f"{'ok  ' if ok else 'FAIL'} {what}: {value:.3g} ({'≤' if fail_above else '>'} {limit:.3g})")
        if not ok:
            failures.append(what)

    node_original, node_retimed = original[args.node], retimed[args.node]
    path = Path([f["position"] for f in node_original])
    length = extrapolated_length(path.points)
    positions = [f["position"] for f in node_retimed]
    check("ends: first position", norm(sub(positions[0], path.points[0])) / length, 1e-5)
    check("ends: last position", norm(sub(positions[-1], path.points[-1])) / length, 1e-5)
    check("length (relative)", abs(extrapolated_length(positions) - length) / length, 1e-5)

    hint, worst_path, worst_rotation, worst_distance, worst_weights, along = 0, 0.0, 0.0, 0.0, None, []
    worst_child_position = worst_child_rotation = 0.0
    worst_follows = {name: [0.0, 0.0] for name in args.follows}  # position (·L), rotation (rad)
    progress_known = expected_progress(words, first, first, last) is not None
    for k, frame in enumerate(node_retimed):
        distance, index = path.nearest(frame["position"], hint)
        hint = int(index)
        worst_path = max(worst_path, distance)
        along.append(path.arc_length(index))
        want = at_index(node_original, index, "rotation")
        worst_rotation = max(worst_rotation, qangle(want, frame["rotation"]))
        if "weights" in frame:
            difference = max(abs(a - b) for a, b in zip(at_index(node_original, index, "weights"), frame["weights"]))
            worst_weights = max(worst_weights or 0.0, difference)
        if progress_known:
            t = first + (last - first) * k / (len(node_retimed) - 1)
            worst_distance = max(worst_distance, abs(along[-1] - length * expected_progress(words, t, first, last)))
        for name in args.follows:
            got = retimed[name][k]
            worst = worst_follows[name]
            worst[0] = max(worst[0], norm(sub(got["position"], at_index(original[name], index, "position"))) / length)
            worst[1] = max(worst[1], qangle(at_index(original[name], index, "rotation"), got["rotation"]))
        if args.child:
            got_position, got_rotation = relative_pose(frame, retimed[args.child][k])
            parent_then = {"position": at_index(node_original, index, "position"), "rotation": want}
            child_then = {"position": at_index(original[args.child], index, "position"),
                          "rotation": at_index(original[args.child], index, "rotation")}
            want_position, want_rotation = relative_pose(parent_then, child_then)
            worst_child_position = max(worst_child_position, norm(sub(got_position, want_position)) / length)
            worst_child_rotation = max(worst_child_rotation, qangle(want_rotation, got_rotation))
    check("path: farthest sample from the original path (·L)", worst_path / length, 1e-4)
    check("rotation at the same point of the path (rad)", worst_rotation, 2e-3)
    if worst_weights is not None:
        check("morph weights at the same point of the path", worst_weights, 1e-3)
    if progress_known:
        check("distance along the path against the timing's closed form (·L)", worst_distance / length, 1e-4)
        if timing_word(words) == "constant-speed":
            check("cv of arc-length steps, 8 per frame", cv([b - a for a, b in zip(along, along[1:])]), 1e-3)
    if args.straight:
        steps = [norm(sub(b, a)) for a, b in zip(positions, positions[1:])]
        frames = positions[::SPARSE]
        check("cv of world steps, 8 per frame", cv(steps), 1e-3)
        check("cv of world steps between frames", cv([norm(sub(b, a)) for a, b in zip(frames, frames[1:])]), 1e-6)
    if args.child:
        if args.child_moves:
            check(f"{args.child} NOT retimed: its relative rotation differs (rad)", worst_child_rotation, 2e-3,
                  fail_above=False)
        else:
            check(f"{args.child}: relative position at the same point of the path (·L)", worst_child_position, 1e-4)
            check(f"{args.child}: relative rotation at the same point of the path (rad)", worst_child_rotation, 2e-3)
    for name, (position, rotation) in worst_follows.items():
        check(f"{name}: world position at the clip's warped time (·L)", position, 1e-4)
        check(f"{name}: world rotation at the clip's warped time (rad)", rotation, 2e-3)
    for name in args.untouched:
        worst = 0.0
        for a, b in zip(original[name][::DENSE], retimed[name][::SPARSE]):
            worst = max(worst, norm(sub(a["position"], b["position"])), qangle(a["rotation"], b["rotation"]))
        check(f"{name} untouched at frame times", worst, 1e-6)

    print(f"check_retime_three: {args.asset} --node {args.node} {args.retime}: frames {first}-{last}, "
          f"length {length:.6g}, {len(node_retimed)} retimed samples")
    print("\n".join(report))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
