"""The bad-input catalogue (tests/bad_input/catalogue.txt) through the module: every case, made
the module's call (pace.load + Scene.render_sequence, pace.retime or pace.speed_from_frames), raises pace.InputError —
a ValueError, never a crash or another error — with a one-line message holding the catalogue's
text, names the file and its place where the catalogue does, and writes no file."""

import os
import re
import shlex

import pytest

import pace
from pace_cli import BAD_INPUT_DIR

SCENES = os.path.join(BAD_INPUT_DIR, "scenes")

# Keyword arguments take the place of these options.
RENDER_OPTIONS = {"--frames": "frames", "-o": "output", "--width": "width", "--height": "height",
                  "--samples": "samples", "--exr-compression": "exr_compression", "--threads": "threads", "--aov": "aov"}
LOAD_OPTIONS = {"--animation": "animation", "--camera": "camera", "--fps": "fps"}
RETIME_OPTIONS = {"--node": "node", "-o": "output", "--ease": "ease", "--ease-in": "ease_in",
                  "--ease-out": "ease_out", "--frames": "frames", "--fps": "fps", "--animation": "animation",
                  "--scope": "scope"}
SPEED_OPTIONS = {"--from-frames": "pattern", "--object": "object", "--frames": "frames", "--fps": "fps"}
NUMBERS = {"width", "height", "samples", "threads", "fps", "ease_in", "ease_out"}
# Options of pace render the module has no keyword for yet: their cases are the command line's alone.
CLI_ONLY_OPTIONS = {"--shading"}

# Where a Python argument is typed and the option is text, the module's words differ from the
# command line's: the catalogue's text, then the module's.
MODULE_TEXT = {
    '--timing distance-time: knot 1 "x": expected FRAME:DISTANCE': "knots: expected [(frame, fraction of the length)",
    '--frames: "10-5": expected whole frames A-B with B after A': "frames (10, 5): expected whole frames (A, B) with B "
                                                                 "after A",
}


def keyword_text(text):
    """The catalogue's text with option names as the module's keywords: --ease-in -> ease_in."""
    return re.sub(r"--([a-z]+(?:-[a-z]+)*)", lambda m: m.group(1).replace("-", "_"), text)


def read_catalogue():
    cases = []
    with open(os.path.join(BAD_INPUT_DIR, "catalogue.txt"), encoding="utf-8") as catalogue:
        for number, line in enumerate(catalogue, 1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            first, extra, expected = (part.strip() for part in line.split("|", 2))
            command, scene = first.split(" ", 1) if " " in first else ("render", first)
            if " " in scene:  # "speed --from-frames PATTERN": the options before the file lead the arguments
                leading, scene = scene.rsplit(" ", 1)
                extra = f"{leading} {scene} {extra}"
            if CLI_ONLY_OPTIONS & set(shlex.split(extra)):
                continue
            cases.append(pytest.param(command, scene, shlex.split(extra), expected, id=f"{number}:{first} {extra}"))
    return cases


def number(text):
    value = float(text)
    return int(value) if value.is_integer() else value


def knots(text):
    """'0:0,12:0.3' as [(0, 0), (12, 0.3)]; an item that is not FRAME:DISTANCE stays text."""
    pairs = []
    for item in text.split(","):
        try:
            pairs.append(tuple(float(x) for x in item.split(":")))
        except ValueError:
            pairs.append(item)
    return pairs


def call(command, scene, arguments, tmp):
    """The module's call for the case; returns nothing when it does not raise."""
    words = [w.replace("{tmp}", tmp) for w in arguments]
    if command == "render":
        load, render = {}, {"output": os.path.join(tmp, "out.####.exr")}
        for option, value in zip(words[::2], words[1::2]):
            target = load if option in LOAD_OPTIONS else render
            key = (LOAD_OPTIONS | RENDER_OPTIONS)[option]
            target[key] = number(value) if key in NUMBERS else value
        pace.load(scene, **load).render_sequence(**render)
        return
    if command == "speed":
        keys = dict(zip(words[::2], words[1::2]))
        assert set(keys) <= SPEED_OPTIONS.keys(), keys
        keys = {SPEED_OPTIONS[option]: number(value) if option == "--fps" else value for option, value in keys.items()}
        pace.speed_from_frames(keys.pop("pattern"), keys.pop("object"), **keys)
        return
    assert command == "retime"
    keys, timing, at = {}, "constant-speed", 0
    while at < len(words):
        option = words[at]
        if option == "--timing":
            timing = words[at + 1]
            if timing == "distance-time":
                keys["knots"] = knots(words[at + 2])
                at += 1
            at += 2
            continue
        key = RETIME_OPTIONS[option]
        value = words[at + 1]
        if key == "frames":
            value = tuple(int(x) for x in value.split("-"))
        keys[key] = number(value) if key in NUMBERS else value
        at += 2
    pace.retime(scene, keys.pop("node"), keys.pop("output"), timing, **keys)


@pytest.mark.parametrize("command, scene, arguments, expected", read_catalogue())
def test_catalogue_case(command, scene, arguments, expected, tmp_path, monkeypatch):
    monkeypatch.chdir(SCENES)  # the catalogue names files relative to its scenes
    before = open(scene, "rb").read() if os.path.exists(scene) else None
    with pytest.raises(pace.InputError) as raised:
        call(command, scene, arguments, str(tmp_path))
    error = raised.value
    message = str(error)
    assert isinstance(error, ValueError)
    assert "\n" not in message
    module_text = [ours for theirs, ours in MODULE_TEXT.items() if theirs in expected]
    assert expected in message or keyword_text(expected) in message or (module_text and module_text[0] in message)
    if not arguments:
        assert os.path.basename(scene) in message
    if error.file is not None:
        assert os.path.basename(error.file) == os.path.basename(scene) or error.file in message
    place = re.match(r"(?:.*:)?(/[^:]*):", expected)
    if place and command == "render" and not arguments and "/file:" not in expected:
        assert error.pointer == place.group(1)
    where = re.search(r"\.(?:json|gltf):(\d+):(\d+):", expected)
    if where:
        assert (error.line, error.column) == (int(where.group(1)), int(where.group(2)))
    assert os.listdir(tmp_path) == []
    if before is not None:
        assert open(scene, "rb").read() == before

