"""pace.measure_positions: pace_measure's step loop on sampled positions, against a NumPy
reference (chords between frames, population standard deviation over the mean) and against
`pace speed --json` on a glTF node (whose steps are the same chords)."""

import os

import numpy as np
import pytest

import pace
from pace_cli import BAD_INPUT_DIR, speed_json


def test_summary_matches_numpy():
    rng = np.random.default_rng(5)
    frames = np.array([1, 2, 3, 5, 6, 9, 10])
    positions = np.cumsum(rng.normal(size=(len(frames), 3)), axis=0)
    result = pace.measure_positions(frames, positions)
    steps = np.linalg.norm(np.diff(positions, axis=0), axis=1)
    speeds = steps / np.diff(frames)
    mean = speeds.mean()
    deviation = np.abs(speeds - mean) / mean
    summary = result["summary"]
    assert summary["mean_step"] == pytest.approx(mean, rel=1e-14)
    assert summary["cv"] == pytest.approx(speeds.std() / mean, rel=1e-12)
    assert summary["max_deviation"] == pytest.approx(deviation.max(), rel=1e-12)
    worst = int(np.argmax(deviation))
    assert summary["max_deviation_frames"] == [frames[worst], frames[worst + 1]]
    assert result["length"] == pytest.approx(steps.sum(), rel=1e-14)
    np.testing.assert_allclose(result["step"][:-1], steps, rtol=1e-15)
    np.testing.assert_array_equal(result["frame"], frames)
    np.testing.assert_allclose(result["time"], (frames - 1) / 24.0)


def test_same_summary_as_pace_speed_on_a_gltf_node():
    asset = os.path.join(BAD_INPUT_DIR, "scenes", "gltf", "moving.gltf")
    reported = speed_json(asset, "--object", "slider")["objects"][0]
    frames = [f["frame"] for f in reported["frames"]]
    positions = [f["position"] for f in reported["frames"]]
    result = pace.measure_positions(frames, positions)
    assert result["summary"] == reported["summary"]
    assert result["steps"] == reported["steps"] == "world-distance"


def test_bad_samples_raise_input_error():
    with pytest.raises(pace.InputError, match=r"frames\[2\]: frame 2 is not after frame 3"):
        pace.measure_positions([1, 3, 2], np.zeros((3, 3)))
    with pytest.raises(pace.InputError, match=r"positions: expected one per frame \(2\), got 3"):
        pace.measure_positions([1, 2], np.zeros((3, 3)))
    with pytest.raises(pace.InputError, match=r"positions\[1\]: expected finite"):
        pace.measure_positions([1, 2], [[0, 0, 0], [np.inf, 0, 0]])
    with pytest.raises(pace.InputError, match=r"positions\[2\]: expected finite coordinates of magnitude at most 1e\+100"):
        pace.measure_positions([1, 2, 3], [[0, 0, 0], [1, 0, 0], [0, 1e300, 0]])
    with pytest.raises(pace.InputError, match=r"frames\[0\]: expected a whole frame"):
        pace.measure_positions([1.5, 2], np.zeros((2, 3)))
