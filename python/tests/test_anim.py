"""pace.anim against independent references: SciPy's CubicHermiteSpline and BSpline for the
curves, scipy.integrate.quad for arc length, closed forms for the timings."""

import sys
import threading

import numpy as np
import pytest

scipy = pytest.importorskip("scipy")
from scipy.integrate import quad  # noqa: E402
from scipy.interpolate import BSpline, CubicHermiteSpline  # noqa: E402
from scipy.optimize import brentq  # noqa: E402

import pace  # noqa: E402
from pace.anim import Curve, DistanceTiming, Path  # noqa: E402

POINTS = np.array([[0, 0, 0], [1, 2, 0], [4, 2, 1], [5, -1, 3], [9, 0, 0]], dtype=float)
PARAMS = np.array([0.0, 0.5, 2.0, 2.5, 4.0])


def catmull_rom_tangents(u, p):
    """The scene format's Catmull-Rom tangents: central differences inside, one-sided at the ends."""
    t = np.empty_like(p)
    t[1:-1] = (p[2:] - p[:-2]) / (u[2:] - u[:-2])[:, None]
    t[0] = (p[1] - p[0]) / (u[1] - u[0])
    t[-1] = (p[-1] - p[-2]) / (u[-1] - u[-2])
    return t


def reference_catmull_rom():
    return CubicHermiteSpline(PARAMS, POINTS, catmull_rom_tangents(PARAMS, POINTS))


def reference_length(spline, a, b, breaks):
    """Arc length of a SciPy curve by quad, segment by segment (the speed is smooth inside each)."""
    speed = spline.derivative()
    inside = [a] + [x for x in breaks if a < x < b] + [b]
    return sum(quad(lambda u: np.linalg.norm(speed(u)), lo, hi, epsabs=0, epsrel=1e-13, limit=200)[0]
               for lo, hi in zip(inside[:-1], inside[1:]))


def test_catmull_rom_points_and_tangents_match_scipy():
    path = Path("catmull-rom", POINTS.tolist(), params=PARAMS)
    reference = reference_catmull_rom()
    u = np.random.default_rng(1).uniform(0, 4, 1000)
    np.testing.assert_allclose(path.point(u), reference(u), rtol=0, atol=1e-12)
    np.testing.assert_allclose(path.tangent(u), reference.derivative()(u), rtol=0, atol=1e-11)


def test_hermite_path_matches_scipy():
    tangents = np.random.default_rng(2).normal(size=POINTS.shape)
    path = Path("hermite", POINTS, tangents=tangents, params=PARAMS)
    reference = CubicHermiteSpline(PARAMS, POINTS, tangents)
    u = np.linspace(0, 4, 777)
    np.testing.assert_allclose(path.point(u), reference(u), rtol=0, atol=1e-12)


def test_bspline_matches_scipy_clamped_uniform_bspline():
    n = len(POINTS)
    knots = np.concatenate([[0, 0, 0], np.arange(0, n - 2), [n - 3, n - 3, n - 3]]).astype(float)
    reference = BSpline(knots, POINTS, 3)
    path = Path("bspline", POINTS)
    u = np.linspace(0, n - 3, 501)
    np.testing.assert_allclose(path.point(u), reference(u), rtol=0, atol=1e-12)
    np.testing.assert_allclose(path.tangent(u[1:-1]), reference.derivative()(u[1:-1]), rtol=0, atol=1e-11)


def test_length_and_distance_match_quad():
    path = Path("catmull-rom", POINTS, params=PARAMS)
    reference = reference_catmull_rom()
    length = reference_length(reference, 0, 4, PARAMS)
    assert path.length() == pytest.approx(length, rel=1e-9)
    for u in [0.3, 1.7, 2.2, 3.9]:
        assert path.distance(u) == pytest.approx(reference_length(reference, 0, u, PARAMS), rel=0, abs=2e-9 * length)


def test_param_and_point_at_distance_invert_the_quad_arc_length():
    path = Path("catmull-rom", POINTS, params=PARAMS)
    reference = reference_catmull_rom()
    length = path.length()
    for s in np.linspace(0, length, 13):
        u_reference = brentq(lambda u: reference_length(reference, 0, u, PARAMS) - s, 0, 4, xtol=1e-14)
        assert path.param(s) == pytest.approx(u_reference, abs=1e-8)
        np.testing.assert_allclose(path.point_at_distance(s), reference(u_reference), atol=1e-8 * length)


def test_shapes_follow_the_input():
    path = Path("catmull-rom", POINTS)
    assert isinstance(path.length(), float)
    assert isinstance(path.distance(1.0), float)
    assert path.point(1.0).shape == (3,)
    assert path.point([0.0, 1.0]).shape == (2, 3)
    assert path.point(np.zeros((4, 5))).shape == (4, 5, 3)
    assert path.param(np.zeros((2, 3))).shape == (2, 3)
    assert Curve([(0, 0), (1, 1)]).value(np.zeros(7)).shape == (7,)


def test_curve_catmull_rom_and_user_slopes_match_scipy():
    t = np.array([1.0, 4.0, 5.0, 9.0, 12.0])
    v = np.array([0.0, 3.0, -1.0, 2.0, 2.5])
    curve = Curve(list(zip(t, v)))
    slopes = catmull_rom_tangents(t, v[:, None])[:, 0]
    reference = CubicHermiteSpline(t, v, slopes)
    x = np.linspace(1, 12, 1001)
    np.testing.assert_allclose(curve.value(x), reference(x), atol=1e-12)
    np.testing.assert_allclose(curve.slope(x), reference.derivative()(x), atol=1e-11)
    given = np.array([1.0, -2.0, 0.5, 0.0, 3.0])
    user = Curve(np.column_stack([t, v, given]))
    np.testing.assert_allclose(user.value(x), CubicHermiteSpline(t, v, given)(x), atol=1e-12)


def test_curve_linear_step_and_held_outside():
    knots = [(0, 1.0), (2, 3.0), (3, -1.0)]
    x = np.linspace(-1, 4, 51)
    np.testing.assert_allclose(Curve(knots, interpolation="linear").value(x), np.interp(x, [0, 2, 3], [1, 3, -1]),
                               atol=1e-14)
    step = Curve(knots, interpolation="step").value(np.array([0.5, 2.5, 3.5]))
    np.testing.assert_array_equal(step, [1.0, 3.0, -1.0])
    assert Curve(knots, extrapolation="linear").value(-1.0) != pytest.approx(1.0)


def acceleration_ease(x, k1, k2):
    """Parent, Computer Animation §3.2: accelerate over [0, k1], cruise, decelerate over [k2, 1]."""
    v0 = 2 / (1 + k2 - k1)
    if x < k1:
        return v0 * x * x / (2 * k1)
    if x <= k2:
        return v0 * k1 / 2 + v0 * (x - k1)
    return v0 * k1 / 2 + v0 * (k2 - k1) + v0 * (x - k2) - v0 * (x - k2) ** 2 / (2 * (1 - k2))


def test_distance_timings_match_closed_forms():
    t = np.linspace(-5, 60, 131)
    x = np.clip((t - 10) / 40, 0, 1)
    length = 7.5
    constant = DistanceTiming("constant-speed", frames=(10, 50), length=length)
    np.testing.assert_allclose(constant.distance(t), length * x, atol=1e-12)
    sine = DistanceTiming("ease-in-out", frames=(10, 50), length=length)
    np.testing.assert_allclose(sine.distance(t), length * (1 - np.cos(np.pi * x)) / 2, atol=1e-12)
    ease = DistanceTiming("ease-in-out", frames=(10, 50), length=length, ease="constant-acceleration",
                          ease_in=0.2, ease_out=0.3)
    expected = [length * acceleration_ease(v, 0.2, 0.7) for v in x]
    np.testing.assert_allclose(ease.distance(t), expected, atol=1e-12)


def test_distance_time_knots_are_met_and_never_go_back():
    knots = [(0, 0.0), (10, 0.1), (20, 0.8), (30, 1.0)]
    timing = DistanceTiming("distance-time", length=4.0, knots=knots)
    np.testing.assert_allclose(timing.distance(np.array([k[0] for k in knots], dtype=float)),
                               [4.0 * k[1] for k in knots], atol=1e-12)
    assert np.all(np.diff(timing.distance(np.linspace(0, 30, 3001))) >= -1e-15)


def test_bad_arguments_raise_input_error():
    with pytest.raises(pace.InputError, match='type: unknown value "catmul-rom" \\(did you mean "catmull-rom"\\?\\)'):
        Path("catmul-rom", POINTS)
    with pytest.raises(pace.InputError, match="points: expected a list of \\[x, y, z\\] or an \\(N, 3\\) array"):
        Path("catmull-rom", [[0, 0], [1, 1]])
    with pytest.raises(pace.InputError, match="point 1"):
        Path("catmull-rom", [[0, 0, 0], [np.nan, 0, 0]])
    with pytest.raises(pace.InputError, match="knot"):
        Curve([(1, 0), (1, 2)])
    with pytest.raises(pace.InputError, match="ease_in"):
        DistanceTiming("ease-in-out", frames=(0, 10), ease="constant-acceleration", ease_in=0.8, ease_out=0.5)
    with pytest.raises(ValueError):  # InputError is a ValueError
        DistanceTiming("distance-time", knots=[(0, 0.5), (10, 0.2)])


def test_the_gil_is_released_while_evaluating():
    """Another thread runs Python while this one is inside the evaluation: a watcher that finds
    this thread's top frame in evaluate() could not run at all if the call held the GIL, but for
    a switch interval or two at the bytecodes around the call (0.1 ms here: about ten thousand turns
    at most, against hundreds of thousands through a 0.3 s call)."""
    path = Path("catmull-rom", POINTS, params=PARAMS)
    distances = np.random.default_rng(3).uniform(0, path.length(), 3_000_000)
    here = threading.get_ident()
    stop = threading.Event()
    seen_inside = 0

    def evaluate():
        return path.point_at_distance(distances)

    def watch():
        nonlocal seen_inside
        while not stop.is_set():
            frame = sys._current_frames().get(here)
            if frame is not None and frame.f_code is evaluate.__code__:
                seen_inside += 1

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        watcher = threading.Thread(target=watch)
        watcher.start()
        evaluate()
        stop.set()
        watcher.join()
    finally:
        sys.setswitchinterval(interval)
    assert seen_inside > 50_000


def test_version_is_the_command_lines():
    import os
    import subprocess

    executable = os.environ.get("PACE_EXECUTABLE")
    if not executable:
        pytest.skip("PACE_EXECUTABLE is not set (ctest sets it)")
    printed = subprocess.run([executable, "--version"], capture_output=True, text=True, check=True).stdout
    assert printed.split() == ["pace", pace.__version__]
