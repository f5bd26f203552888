"""An F-curve c(tau) played through the warp: c(w(t)) keyed at every frame t of [A, B], and where w(t)
reaches an original key's time (where c may kink: as pace retime keys), with Bezier handles from the
chain rule, c'(w(t)) w'(t) (the left limit for the left handle, the right limit for the right one),
at a third of the spacing to the neighbouring key so that each segment is the cubic Hermite of its
ends, as pace retime writes CUBICSPLINE keys. Keys before A and after B stay as they were."""

import numpy

STEP = 1e-2  # frames: the one-sided differences' step (Blender evaluates F-curves in float32: ~1e-7 relative)
HANDLE = 1.0 / 3.0  # of the spacing to the neighbouring key
MERGED = 1e-4  # frames: a key time this near another is that key


def key_times(warp, frames, original_key_times, still_start=False, still_end=False):
    """The frames, and the earliest t where w(t) reaches each original key time inside (A, B), sorted;
    where the motion starts (still_start) or ends (still_end) at a standstill, keys at 1/2, 1/4, ...,
    1/64 frame from that end too: there c(w(t)) grows as |t - A|^1.5, which one cubic per frame misses."""
    steps = 0.5 ** numpy.arange(1, 7)
    refined = [frames[0] + steps] * still_start + [frames[-1] - steps] * still_end
    inside = numpy.array([tau for tau in original_key_times if frames[0] < tau < frames[-1]], dtype=float)
    low, high = numpy.full(inside.shape, frames[0]), numpy.full(inside.shape, frames[-1])
    for _ in range(60):  # bisection on the non-decreasing w: 48 frames / 2^60
        middle = (low + high) / 2
        reached = warp.warp(middle) >= inside
        high, low = numpy.where(reached, middle, high), numpy.where(reached, low, middle)
    kept = []
    for time in numpy.sort(numpy.concatenate([frames, high, *refined])):
        if not kept or time - kept[-1] > MERGED:
            kept.append(time)
    for frame in frames:  # a merged pair keeps the whole frame
        kept[int(numpy.argmin(numpy.abs(numpy.array(kept) - frame)))] = frame
    return numpy.array(kept)


def one_sided_slopes(function, points):
    """f at the points, and f' from the left and from the right: second-order one-sided differences."""
    value = function(points)
    before = [function(points - k * STEP) for k in (1, 2)]
    after = [function(points + k * STEP) for k in (1, 2)]
    left = (3 * value - 4 * before[0] + before[1]) / (2 * STEP)
    right = (-3 * value + 4 * after[0] - after[1]) / (2 * STEP)
    return value, left, right


def sampled(curve, warp, frames, standstill):
    """(values, left slopes, right slopes) of c(w(t)) at the key times `frames`, per frame; read before
    any rewrite.

    The slopes are the chain rule's, c'(w(t)) w'(t), except at frames where the original motion stands
    still at w(t) (`standstill`, a boolean per frame: a zero velocity, as at an auto-clamped end key): there
    c' is 0 and w' unbounded, so the composition's own one-sided differences give its slope."""

    def curve_at(taus):
        return numpy.array([curve.evaluate(tau) for tau in taus])

    value, left, right = one_sided_slopes(curve_at, warp.warp(frames))
    left, right = left * warp.rate(frames, "left"), right * warp.rate(frames, "right")
    if numpy.any(standstill):
        still = frames[standstill]
        _, composed_left, composed_right = one_sided_slopes(lambda t: curve_at(warp.warp(t)), still)
        left[standstill], right[standstill] = composed_left, composed_right
    return value, left, right


def rewrite(curve, times, samples):
    """Replaces the curve's keys in [times[0], times[-1]] by one Bezier key per time."""
    value, left, right = samples
    first, last = times[0], times[-1]
    spacing = numpy.diff(times)
    before = numpy.concatenate([[1.0], spacing]) * HANDLE  # frames from each key to its handles
    after = numpy.concatenate([spacing, [1.0]]) * HANDLE
    for point in reversed(list(curve.keyframe_points)):
        if first - 1e-6 <= point.co.x <= last + 1e-6:
            curve.keyframe_points.remove(point, fast=True)
    for time, v, slope_in, slope_out, dt_in, dt_out in zip(times, value, left, right, before, after):
        point = curve.keyframe_points.insert(float(time), float(v), options={"FAST"})
        point.interpolation = "BEZIER"
        point.handle_left_type = point.handle_right_type = "FREE"
        point.handle_left = (float(time - dt_in), float(v - slope_in * dt_in))
        point.handle_right = (float(time + dt_out), float(v + slope_out * dt_out))
    curve.update()
