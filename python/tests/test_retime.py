"""pace.retime against `pace retime`: the same file, byte for byte, and the before/after figures
it prints; the after figures also against `pace speed --json` on the written file."""

import os
import re

import pytest

import pace
from pace_cli import BAD_INPUT_DIR, run, speed_json

ASSET = os.path.join(BAD_INPUT_DIR, "scenes", "gltf", "moving.gltf")

PRINTED = re.compile(r"(before|after)\s+length (\S+), mean speed (\S+) per frame, cv of steps (\S+), "
                     r"worst frame (-?\d+)-(-?\d+) \(([-+\d.e]+)% from the mean\)")


def printed_figures(stdout):
    figures = {}
    for when, length, mean, cv, start, end, percent in PRINTED.findall(stdout):
        figures[when] = {"length": float(length), "mean_step": float(mean), "cv": float(cv),
                         "max_deviation_frames": (int(start), int(end)), "max_deviation": float(percent) / 100}
    assert set(figures) == {"before", "after"}, stdout
    return figures


@pytest.mark.parametrize("timing, keys, options", [
    ("constant-speed", {}, []),
    ("ease-in-out", {"ease": "constant-acceleration", "ease_in": 0.3, "ease_out": 0.2},
     ["--ease", "constant-acceleration", "--ease-in", "0.3", "--ease-out", "0.2"]),
    ("distance-time", {"knots": [(0, 0), (12, 0.3), (24, 1)]}, ["0:0,12:0.3,24:1"]),
])
def test_retime_writes_what_pace_retime_writes(timing, keys, options, tmp_path):
    ours = str(tmp_path / "module.glb")
    result = pace.retime(ASSET, "slider", ours, timing, **keys)
    theirs = str(tmp_path / "cli.glb")
    timing_words = ["--timing", timing] + (options if timing == "distance-time" else [])
    extra = [] if timing == "distance-time" else options
    stdout = run("retime", ASSET, "--node", "slider", "-o", theirs, *timing_words, *extra).stdout
    assert open(ours, "rb").read() == open(theirs, "rb").read()
    assert result["output"] == ours and result["node"] == "slider"
    assert result["bytes"] == os.path.getsize(ours)
    for when, figures in printed_figures(stdout).items():
        for key, value in figures.items():
            if key == "max_deviation_frames":
                assert result[when][key] == value
            else:  # printed to 3 or 6 significant digits
                assert result[when][key] == pytest.approx(value, rel=5e-3, abs=1e-12), (when, key)
    after = speed_json(ours, "--object", "slider", "--frames", "{}-{}".format(*result["frames"]))["objects"][0]
    assert result["after"]["cv"] == after["summary"]["cv"]
    assert result["after"]["length"] == after["length"]


def test_retime_refuses_unknown_keywords(tmp_path):
    with pytest.raises(pace.InputError, match='keyword: unknown value "eas"'):
        pace.retime(ASSET, "slider", str(tmp_path / "o.glb"), "ease-in-out", eas="sine")
    assert os.listdir(tmp_path) == []


WORLD_RIG = os.path.join(os.path.dirname(BAD_INPUT_DIR), "gltf", "assets", "world_rig.glb")


def test_retime_scope_animation_writes_what_pace_retime_writes(tmp_path):
    """The hand's world motion comes from its turning ancestors: scope="animation" retimes the clip
    as `pace retime --scope animation` does, byte for byte; without a scope it is refused, as the
    command line refuses it, and nothing is written."""
    ours, theirs = str(tmp_path / "module.glb"), str(tmp_path / "cli.glb")
    with pytest.raises(pace.InputError, match="--scope animation"):
        pace.retime(WORLD_RIG, "hand", ours)
    assert os.listdir(tmp_path) == []
    result = pace.retime(WORLD_RIG, "hand", ours, scope="animation")
    run("retime", WORLD_RIG, "--node", "hand", "--scope", "animation", "-o", theirs)
    assert open(ours, "rb").read() == open(theirs, "rb").read()
    assert result["after"]["cv"] < 1e-3 < result["before"]["cv"]
