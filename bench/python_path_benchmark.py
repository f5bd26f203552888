"""pace.anim.Path.point_at_distance over 1e6 random, unsorted distances (arc length inverted at
the default 1e-9 tolerance, threads allowed) beside SciPy's CubicHermiteSpline evaluating the same
curve at 1e6 random parameters (no arc length at all). Target (issue 23): ratio <= 2.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_path_benchmark.py [rounds]

Rounds alternate pace and SciPy so that load on a shared machine hits both; the ratio is the
median of each round's pace / SciPy."""

import statistics
import sys
import time

import numpy as np
from scipy.interpolate import CubicHermiteSpline

import pace

COUNT = 1_000_000


def curve(points_count=64, seed=7):
    """An unevenly spaced Catmull-Rom path: points, params and tangents, as pace defines it."""
    rng = np.random.default_rng(seed)
    u = np.cumsum(rng.uniform(0.2, 2.0, points_count))
    u -= u[0]
    points = np.cumsum(rng.normal(size=(points_count, 3)) * rng.uniform(0.1, 3.0, (points_count, 1)), axis=0)
    tangents = np.empty_like(points)
    tangents[1:-1] = (points[2:] - points[:-2]) / (u[2:] - u[:-2])[:, None]
    tangents[0] = (points[1] - points[0]) / (u[1] - u[0])
    tangents[-1] = (points[-1] - points[-2]) / (u[-1] - u[-2])
    return u, points, tangents


def best_of(function, argument, repeats=3):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function(argument)
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    u, points, tangents = curve()
    path = pace.anim.Path("catmull-rom", points, params=u)
    spline = CubicHermiteSpline(u, points, tangents)
    rng = np.random.default_rng(11)
    distances = rng.uniform(0, path.length(), COUNT)
    params = rng.uniform(u[0], u[-1], COUNT)
    # Same curve: at the points' parameters the two agree.
    assert np.allclose(path.point(u), spline(u), atol=1e-9)
    ratios = []
    for r in range(rounds):
        pace_s = best_of(path.point_at_distance, distances)
        scipy_s = best_of(spline, params)
        ratios.append(pace_s / scipy_s)
        print(f"round {r + 1}: pace point_at_distance {1e9 * pace_s / COUNT:6.1f} ns/point, "
              f"scipy CubicHermiteSpline {1e9 * scipy_s / COUNT:6.1f} ns/point, ratio {pace_s / scipy_s:.2f}")
    print(f"PACE_POINT_AT_DISTANCE_VS_SCIPY {statistics.median(ratios):.2f} (median of {rounds}; target <= 2)")


if __name__ == "__main__":
    main()
