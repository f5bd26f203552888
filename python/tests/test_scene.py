"""pace.load, Scene.speed(), Scene.render() and Scene.render_sequence() against the command
line: `pace speed --json`'s numbers, and the EXR `pace render` writes read by OpenImageIO."""

import os

import numpy as np
import pytest

import pace
from pace_cli import BAD_INPUT_DIR, SOURCE_DIR, run, speed_json

oiio = pytest.importorskip("OpenImageIO")

SCENE = os.path.join(SOURCE_DIR, "scenes", "side_by_side.json")
ASSET = os.path.join(BAD_INPUT_DIR, "scenes", "gltf", "moving.gltf")


def read_exr(path):
    image = oiio.ImageBuf(path)
    assert not image.has_error, image.geterror()
    return image.get_pixels(oiio.FLOAT)


def assert_speed_matches_cli(measured, printed):
    assert list(measured) == [o["name"] for o in printed["objects"]]
    for reported in printed["objects"]:
        ours = measured[reported["name"]]
        frames = reported["frames"]
        for key in ["frame", "time", "u", "s", "speed", "step", "screen_step"]:
            np.testing.assert_array_equal(ours[key], [f[key] for f in frames], err_msg=key)
        np.testing.assert_array_equal(ours["position"], [f["position"] for f in frames])
        screen = [f["screen"] if f["screen"] is not None else [np.nan, np.nan] for f in frames]
        np.testing.assert_array_equal(ours["screen"], screen)
        assert ours["position"].shape == (len(frames), 3) and ours["screen"].shape == (len(frames), 2)
        for key in ["timing", "steps", "length", "summary"]:
            assert ours[key] == reported[key], key


def test_scene_properties():
    scene = pace.load(SCENE)
    printed = speed_json(SCENE)
    assert scene.frames == sorted({f["frame"] for o in printed["objects"] for f in o["frames"]})
    assert scene.fps > 0
    assert set(o["name"] for o in printed["objects"]) <= set(scene.objects)


def test_speed_equals_the_command_lines_json():
    assert_speed_matches_cli(pace.load(SCENE).speed(), speed_json(SCENE))


def test_speed_of_one_object_and_some_frames():
    scene = pace.load(SCENE)
    name = scene.speed() and next(iter(scene.speed()))
    assert_speed_matches_cli(scene.speed(name, frames="2-20x3"), speed_json(SCENE, "--object", name, "--frames", "2-20x3"))


def test_speed_of_a_gltf_asset_with_its_options():
    measured = pace.load(ASSET, fps=30).speed()
    assert_speed_matches_cli(measured, speed_json(ASSET, "--fps", "30"))


def test_render_equals_the_exr_pace_render_writes(tmp_path):
    scene = pace.load(SCENE)
    frame = scene.frames[len(scene.frames) // 2]
    pixels = scene.render(frame, width=96, height=54, samples=2)
    assert pixels.dtype == np.float32 and pixels.shape == (54, 96, 4)
    run("render", SCENE, "--frames", str(frame), "-o", str(tmp_path / "f.####.exr"), "--width", "96", "--height",
        "54", "--samples", "2", "--quiet")
    written = read_exr(str(tmp_path / f"f.{frame:04d}.exr"))
    # The EXR holds half floats: within half's rounding (2^-11 relative) of the float32 pixels.
    np.testing.assert_allclose(pixels, written, rtol=2.0 ** -11, atol=2.0 ** -24)
    assert pixels[..., 3].min() < 1  # some background, whose colour RGB carries
    assert np.array_equal(pixels.astype(np.float16).astype(np.float32), written)


def test_render_sequence_writes_what_pace_render_writes(tmp_path):
    scene = pace.load(SCENE)
    result = scene.render_sequence(frames="1-3", output=str(tmp_path / "py.####.exr"), width=48, height=27,
                                   samples=1)
    assert result["frames"] == [1, 2, 3]
    run("render", SCENE, "--frames", "1-3", "-o", str(tmp_path / "cli.####.exr"), "--width", "48", "--height", "27",
        "--samples", "1", "--quiet")
    for frame in [1, 2, 3]:
        np.testing.assert_array_equal(read_exr(str(tmp_path / f"py.{frame:04d}.exr")),
                                      read_exr(str(tmp_path / f"cli.{frame:04d}.exr")))


def test_render_sequence_writes_the_passes_pace_render_writes(tmp_path):
    """aov= as a list gives the channels and pixels of `pace render --aov depth,cryptomatte`."""
    scene = pace.load(SCENE)
    scene.render_sequence(frames="2", output=str(tmp_path / "py.####.exr"), width=48, height=27, samples=2,
                          aov=["depth", "cryptomatte"])
    run("render", SCENE, "--frames", "2", "-o", str(tmp_path / "cli.####.exr"), "--width", "48", "--height", "27",
        "--samples", "2", "--aov", "depth,cryptomatte", "--quiet")
    ours, theirs = (oiio.ImageBuf(str(tmp_path / f"{who}.0002.exr")) for who in ("py", "cli"))
    names = list(ours.spec().channelnames)
    assert "Z" in names and "CryptoObject00.R" in names
    assert names == list(theirs.spec().channelnames)
    np.testing.assert_array_equal(ours.get_pixels(oiio.FLOAT), theirs.get_pixels(oiio.FLOAT))
