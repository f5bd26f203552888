"""pace.anim.TimeWarp against closed forms: the straight-line trajectory x(tau) = (tau^2 + tau, 0, 0)
on [0, 10] has arc length s(tau) = tau^2 + tau (L = 110), so a timing s(t) gives the warp
w(t) = (-1 + sqrt(1 + 4 s(t))) / 2 and w'(t) = s'(t) / (1 + 2 w(t)), by hand."""

import math

import numpy
import pytest

import pace

TIMES = numpy.linspace(0.0, 10.0, 201)  # samples every 0.05 frames
POSITIONS = numpy.stack([TIMES**2 + TIMES, numpy.zeros_like(TIMES), numpy.zeros_like(TIMES)], axis=1)
LENGTH = 110.0


def inverse(s):
    return (-1.0 + numpy.sqrt(1.0 + 4.0 * s)) / 2.0


def test_constant_speed_warp_and_rate_follow_the_closed_form():
    warp = pace.anim.TimeWarp(TIMES, POSITIONS)
    assert warp.length == pytest.approx(LENGTH, rel=1e-9)
    assert (warp.start, warp.end) == (0.0, 10.0)
    t = numpy.linspace(0.0, 10.0, 37)
    s = LENGTH * t / 10.0
    numpy.testing.assert_allclose(warp.distance(t), s, atol=1e-9 * LENGTH)
    numpy.testing.assert_allclose(warp.warp(t), inverse(s), atol=1e-6)
    inner = t[1:-1]  # the rate at the ends is one-sided: the warp holds outside [0, 10]
    expected_rate = (LENGTH / 10.0) / (1.0 + 2.0 * inverse(LENGTH * inner / 10.0))
    numpy.testing.assert_allclose(warp.rate(inner), expected_rate, rtol=1e-5)
    numpy.testing.assert_allclose(warp.rate(inner, "left"), expected_rate, rtol=1e-5)
    assert isinstance(warp.warp(2.5), float)


def test_sine_ease_and_distance_time_follow_their_closed_forms():
    t = numpy.linspace(0.0, 10.0, 41)
    sine = pace.anim.TimeWarp(TIMES, POSITIONS, "ease-in-out")
    # 5e-5 frames: the end samples' one-sided Catmull-Rom tangents are not exact for a quadratic, and
    # the ease dwells near the ends.
    numpy.testing.assert_allclose(sine.warp(t), inverse(LENGTH * (1 - numpy.cos(math.pi * t / 10)) / 2), atol=5e-5)
    knots = [(0, 0), (4, 0.5), (10, 1)]
    curve = pace.anim.TimeWarp(TIMES, POSITIONS, "distance-time", knots=knots)
    for frame, fraction in knots:
        assert curve.warp(float(frame)) == pytest.approx(inverse(LENGTH * fraction), abs=1e-6)
    assert curve.rate(10.0, "right") == 0.0  # held after the last knot


def test_bad_timings_and_samples_raise_input_errors():
    with pytest.raises(pace.InputError, match="does not move"):
        pace.anim.TimeWarp(TIMES, numpy.zeros_like(POSITIONS))
    with pytest.raises(pace.InputError, match="must start at frame 0 and end at frame 10"):
        pace.anim.TimeWarp(TIMES, POSITIONS, "distance-time", knots=[(0, 0), (9, 1)])
    with pytest.raises(pace.InputError, match="ease_in/ease_out: only for"):
        pace.anim.TimeWarp(TIMES, POSITIONS, ease_in=0.3)
    with pytest.raises(pace.InputError, match="3 times and 201 positions"):
        pace.anim.TimeWarp([0, 1, 2], POSITIONS)
    with pytest.raises(pace.InputError, match="side"):
        pace.anim.TimeWarp(TIMES, POSITIONS).rate(1.0, "up")
