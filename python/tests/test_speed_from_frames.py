"""pace.speed_from_frames: an object's speed from EXR frames' Cryptomatte, against a NumPy decoding
of the same files read through OpenImageIO's Python module (each rank's ID compared by its bits
with the manifest's, coverages summed, the coverage-weighted pixel centre), against NumPy's cv of
the screen steps, and against `pace speed --from-frames --json`."""

import json
import os

import numpy as np
import pytest

import pace
from pace_cli import BAD_INPUT_DIR, speed_json

FRAMES = os.path.join(BAD_INPUT_DIR, "scenes", "frames", "matte.####.exr")


def numpy_centre(path, name):
    oiio = pytest.importorskip("OpenImageIO")
    image = oiio.ImageInput.open(path)
    spec = image.spec()
    pixels = image.read_image(0, 0, 0, spec.nchannels, "float").reshape(spec.height, spec.width, spec.nchannels)
    image.close()
    manifest = json.loads(next(a.value for a in spec.extra_attribs if a.name.endswith("/manifest")))
    wanted = np.uint32(int(manifest[name], 16))
    names = list(spec.channelnames)
    coverage = np.zeros((spec.height, spec.width))
    for group in ("00", "01", "02"):
        for id_channel, coverage_channel in (("R", "G"), ("B", "A")):
            ids = pixels[:, :, names.index(f"CryptoObject{group}.{id_channel}")].astype(np.float32).view(np.uint32)
            coverage += np.where(ids == wanted, pixels[:, :, names.index(f"CryptoObject{group}.{coverage_channel}")], 0)
    rows, columns = np.mgrid[0:spec.height, 0:spec.width]
    total = coverage.sum()
    return [((columns + 0.5) * coverage).sum() / total, ((rows + 0.5) * coverage).sum() / total]


def test_centres_and_summary_match_numpy():
    result = pace.speed_from_frames(FRAMES, "ball")
    np.testing.assert_array_equal(result["frame"], [1, 2])
    for k, frame in enumerate(result["frame"]):
        expected = numpy_centre(FRAMES.replace("####", f"{frame:04d}"), "ball")
        np.testing.assert_allclose(result["screen"][k], expected, rtol=1e-12)
    steps = np.linalg.norm(np.diff(result["screen"], axis=0), axis=1)
    np.testing.assert_allclose(result["screen_step"][:-1], steps, rtol=1e-14)
    assert result["summary"]["cv"] == pytest.approx(steps.std() / steps.mean(), abs=1e-12)
    np.testing.assert_allclose(result["time"], [0, 1 / 24])  # the frames' FramesPerSecond


def test_same_as_pace_speed_from_frames():
    reported = speed_json("--from-frames", FRAMES, "--object", "ball")["objects"][0]
    result = pace.speed_from_frames(FRAMES, "ball", fps=24)
    np.testing.assert_allclose(result["screen"], [f["screen"] for f in reported["frames"]], rtol=1e-15)
    assert result["summary"] == reported["summary"]
    assert result["steps"] == reported["steps"] == "screen-distance"
