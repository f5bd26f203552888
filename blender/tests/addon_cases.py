"""The pace_timing add-on in Blender's background mode: installs the zip, builds scenes by script and
checks the operators against references computed here from Blender's own matrix_world, with plain
Python and NumPy (never pace): chords and their cv, the distance to a densely sampled original path,
arc length along it for the timings' closed forms s(t), and F-curve keys compared before and after.

blender -b --factory-startup --python addon_cases.py -- ZIP CASE   (run_blender_case.py sets the user folders)
"""

import math
import sys

import bpy
import numpy

ZIP, CASE = sys.argv[sys.argv.index("--") + 1:][:2]
FIRST, LAST = 1, 49
DENSE = 40  # reference samples of the original path per frame


# ---- the scene --------------------------------------------------------------------------------


def empty_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for action in list(bpy.data.actions):
        bpy.data.actions.remove(action)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = FIRST, LAST
    scene.render.fps, scene.render.fps_base = 24, 1.0
    return scene


def new_object(name, parent=None):
    obj = bpy.data.objects.new(name, None)  # an empty: its origin is what moves
    bpy.context.scene.collection.objects.link(obj)
    obj.parent = parent
    return obj


def key(obj, path, frames_values):
    for frame, value in frames_values:
        setattr(obj, path, value)
        obj.keyframe_insert(path, frame=frame)


def activate(obj):
    bpy.context.view_layer.objects.active = obj


def curved_ball():
    """A keyed object on a curved path with uneven spacing (keys far apart in frames, then close)."""
    ball = new_object("Ball")
    key(ball, "location", [(1, (0, 0, 0)), (9, (1, 2, 0)), (30, (4, 3, 1)), (49, (8, 0, 2))])
    key(ball, "rotation_euler", [(1, (0, 0, 0)), (49, (0, 0, 2))])
    return ball


def other_object():
    other = new_object("Other")
    key(other, "location", [(1, (5, 5, 5)), (20, (6, 5, 4)), (49, (5, 7, 5))])
    return other


# ---- references from Blender's evaluation ------------------------------------------------------


def world_positions(obj, times):
    scene = bpy.context.scene
    rows = []
    for time in times:
        scene.frame_set(int(math.floor(time)), subframe=float(time - math.floor(time)))
        rows.append(tuple(obj.matrix_world.translation))
    scene.frame_set(FIRST)
    return numpy.array(rows)


def frame_positions(obj):
    return world_positions(obj, range(FIRST, LAST + 1))


def dense_path(obj):
    return world_positions(obj, numpy.linspace(FIRST, LAST, (LAST - FIRST) * DENSE + 1))


def chord_figures(positions):
    """pace speed's definition, by hand: chords between whole frames; cv = population std / mean."""
    steps = [math.dist(a, b) for a, b in zip(positions[:-1], positions[1:])]
    mean = sum(steps) / len(steps)
    std = math.sqrt(sum((step - mean) ** 2 for step in steps) / len(steps))
    return sum(steps), mean, std / mean


def along_path(path, points):
    """(distance to the polyline, arc length along it at the nearest point) for each point."""
    a, b = path[:-1], path[1:]
    segment = b - a
    lengths = numpy.linalg.norm(segment, axis=1)
    start = numpy.concatenate([[0.0], numpy.cumsum(lengths)])[:-1]
    result = []
    for point in points:
        t = numpy.clip(((point - a) * segment).sum(axis=1) / numpy.maximum(lengths**2, 1e-300), 0.0, 1.0)
        nearest = a + t[:, None] * segment
        distance = numpy.linalg.norm(point - nearest, axis=1)
        k = int(numpy.argmin(distance))
        result.append((distance[k], start[k] + t[k] * lengths[k]))
    return numpy.array(result), lengths.sum()


def keys_of(obj):
    """Every F-curve key of the object's action: (path, index, co, handles, interpolation)."""
    if obj.animation_data is None:
        return None
    action = obj.animation_data.action
    return (None if action is None else action.name,
            [(curve.data_path, curve.array_index,
              [(tuple(p.co), tuple(p.handle_left), tuple(p.handle_right), p.interpolation)
               for p in curve.keyframe_points]) for curve in action.fcurves])


def fingerprint():
    """What a refusal must leave as it was: every object's animation, transform and custom properties."""
    return [(obj.name, obj.animation_data is None, keys_of(obj), tuple(obj.location), tuple(obj.rotation_euler),
             sorted(obj.keys())) for obj in bpy.data.objects] + [sorted(action.name for action in bpy.data.actions)]


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def retimed_on_path(obj, original_path, original_frames, timing_s=None, half_frames_follow=True, **retime):
    """Retimes obj and checks what every timing promises: each frame within 1e-4 L of the original
    path, first and last positions kept, and, given s(x) (x the fraction of the frames), each frame's
    arc length along the original path within 1e-4 L of L s(x), at the frames and (half_frames_follow)
    half-way between them. Returns the new frame positions."""
    bpy.ops.pace.retime(**retime)
    after = frame_positions(obj)
    measured, length = along_path(original_path, after)
    worst = measured[:, 0].max()
    print("retime %s: worst distance to the original path %.3g (1e-4 L = %.3g)" % (retime, worst, 1e-4 * length))
    check(worst <= 1e-4 * length, "a frame is %.3g off the original path (L %.6g)" % (worst, length))
    # Between frames the Bezier keys' handles (the chain rule's c'(w(t)) w'(t)) keep the motion near the
    # path too: a half frame within 5e-4 L (not the frames' 1e-4 L: one cubic per frame follows c(w(t))
    # only approximately where the retime packs several original frames into one, or starts from a
    # standstill, where c(w(t)) grows as (t - A)^1.5).
    halves = world_positions(obj, numpy.arange(FIRST, LAST) + 0.5)
    half_measured = along_path(original_path, halves)[0]
    worst_half = half_measured[:, 0].max()
    midway = numpy.abs(half_measured[:, 1] - (measured[:-1, 1] + measured[1:, 1]) / 2).max()
    print("retime %s: half frames: worst distance %.3g (after frame %d), worst offset from midway %.3g" % (retime, worst_half, FIRST + int(numpy.argmax(half_measured[:, 0])), midway))
    check(worst_half <= 5e-4 * length, "a half frame is %.3g off the original path (L %.6g)" % (worst_half, length))
    for end in (0, -1):
        check(numpy.linalg.norm(after[end] - original_frames[end]) <= 1e-9 * (1 + length),
              "the %s frame moved: %s -> %s" % ("first" if end == 0 else "last", original_frames[end], after[end]))
    if timing_s is not None:
        x = (numpy.arange(FIRST, LAST + 1) - FIRST) / (LAST - FIRST)
        expected = numpy.array([timing_s(value) for value in x]) * length
        error = numpy.abs(measured[:, 1] - expected).max()
        print("retime %s: worst |s - s(t)| %.3g" % (retime, error))
        check(error <= 1e-4 * length, "arc length off its closed form by %.3g (L %.6g)" % (error, length))
        x_half = x[:-1] + 0.5 / (LAST - FIRST)
        half_error = numpy.abs(half_measured[:, 1] - numpy.array([timing_s(value) for value in x_half]) * length)
        print("retime %s: half frames: worst |s - s(t)| %.3g (after frame %d)"
              % (retime, half_error.max(), FIRST + int(numpy.argmax(half_error))))
        if half_frames_follow:  # the handles' slopes, c'(w(t)) w'(t), carry the timing between frames
            check(half_error.max() <= 1e-4 * length, "a half frame's arc length is off its closed form by %.3g "
                  "(L %.6g)" % (half_error.max(), length))
    return after


# ---- the cases ---------------------------------------------------------------------------------


def case_measure():
    ball = curved_ball()
    activate(ball)
    positions = frame_positions(ball)
    length, mean, cv = chord_figures(positions)
    check(cv > 0.1, "the test path should be uneven (cv %.3g)" % cv)
    bpy.ops.pace.measure()
    print("measure: pace cv %.12g, reference %.12g" % (ball["pace_cv"], cv))
    for name, reference in (("pace_cv", cv), ("pace_length", length), ("pace_mean_step", mean)):
        check(abs(ball[name] - reference) <= 1e-9 * reference, "%s %.12g, expected %.12g" % (name, ball[name],
                                                                                            reference))
    steps = [math.dist(a, b) for a, b in zip(positions[:-1], positions[1:])]
    worst = max(range(len(steps)), key=lambda k: abs(steps[k] - mean))
    check(abs(ball["pace_worst_step"] - abs(steps[worst] - mean) / mean) <= 1e-9, "worst step")
    check(list(ball["pace_worst_frames"]) == [FIRST + worst, FIRST + worst + 1], "worst step's frames")
    check(bpy.data.images.get("pace speed: Ball") is not None, "the speed graph image")
    drawn = drawn_panel()
    check("cv: %.4g" % cv in drawn and "pace.retime" in drawn, "the panel shows %s" % drawn)


class RecordingLayout:
    """Stands in for a UI layout in background mode (no window): records what the panel draws."""

    def __init__(self, record):
        self.record = record

    def __getattr__(self, name):
        def call(*args, **keywords):
            self.record.append((name, args, keywords))
            return RecordingLayout(self.record)

        return call

    def __setattr__(self, name, value):  # an operator button's properties
        object.__setattr__(self, name, value)


def drawn_panel():
    record = []
    panel = bpy.types.PACE_PT_timing
    check(panel.poll(bpy.context), "the panel polls on the active object")
    stand_in = type("Drawn", (), {"layout": RecordingLayout(record)})()
    panel.draw(stand_in, bpy.context)
    return repr(record)


def case_constant_speed():
    ball, other = curved_ball(), other_object()
    twin = ball.copy()  # a linked duplicate: shares Ball's action
    bpy.context.scene.collection.objects.link(twin)
    twin.location.x += 1
    check(twin.animation_data.action == ball.animation_data.action, "the twin shares the action")
    activate(ball)
    path, frames = dense_path(ball), frame_positions(ball)
    untouched = (keys_of(other), keys_of(twin))
    after = retimed_on_path(ball, path, frames, lambda x: x, timing="CONSTANT_SPEED")
    cv = chord_figures(after)[2]
    print("constant speed: cv %.3g before, %.3g after" % (chord_figures(frames)[2], cv))
    check(cv <= 1e-3, "cv %.3g after a constant-speed retime" % cv)
    check((keys_of(other), keys_of(twin)) == untouched, "another object's F-curves changed")
    check(ball.animation_data.action != twin.animation_data.action, "the shared action was not made single-user")
    check(abs(ball["pace_cv"] - cv) <= 1e-9, "the retime's stored cv")


def acceleration_s(k1, k2):
    v = 2.0 / (1.0 + k2 - k1)  # the top speed, in path lengths per interval
    return lambda x: (v * x * x / (2 * k1) if x < k1 else
                      v * (x - k1 / 2) if x <= k2 else 1 - v * (1 - x) ** 2 / (2 * (1 - k2)))


def case_ease_in_out():
    other = other_object()
    untouched = keys_of(other)
    for s, retime in (((lambda x: (1 - math.cos(math.pi * x)) / 2), dict(ease="SINE")),
                      (acceleration_s(0.2, 0.7), dict(ease="CONSTANT_ACCELERATION", ease_in=0.2, ease_out=0.3))):
        ball = curved_ball()  # a fresh one each time
        activate(ball)
        path, frames = dense_path(ball), frame_positions(ball)
        retimed_on_path(ball, path, frames, s, timing="EASE_IN_OUT", **retime)
        bpy.data.actions.remove(ball.animation_data.action)
        bpy.data.objects.remove(ball)
    check(keys_of(other) == untouched, "another object's F-curves changed")


def case_distance_time():
    ball = curved_ball()
    activate(ball)
    path, frames = dense_path(ball), frame_positions(ball)
    knots = [[1, 0], [13, 0.1], [25, 0.6], [49, 1]]
    after = retimed_on_path(ball, path, frames, timing="DISTANCE_TIME", knots=str(knots))
    measured, length = along_path(path, after)
    for frame, fraction in knots:  # the closed form at the knots; monotone between them
        s = measured[frame - FIRST, 1]
        check(abs(s - fraction * length) <= 1e-4 * length, "frame %d at %.6g, expected %.6g" % (frame, s,
                                                                                               fraction * length))
    check(numpy.all(numpy.diff(measured[:, 1]) >= -1e-4 * length), "the distance decreases")


def case_fcurve():
    ball, other = curved_ball(), other_object()
    activate(ball)
    path, frames = dense_path(ball), frame_positions(ball)
    untouched = keys_of(other)
    bpy.ops.pace.key_fraction()
    curve = ball.animation_data.action.fcurves.find('["pace_fraction"]')
    check(curve is not None and [tuple(p.co) for p in curve.keyframe_points] == [(1, 0), (49, 1)],
          "pace_fraction keyed 0 at the first frame, 1 at the last")
    ball["pace_fraction"] = 0.8  # the animator's shape: a key in the middle
    ball.keyframe_insert('["pace_fraction"]', frame=17)
    fraction = [curve.evaluate(frame) for frame in range(FIRST, LAST + 1)]
    # Between frames the retime follows the monotone interpolation of the F-curve's values at the frames,
    # not Blender's Bezier, so only the frames are held to it.
    retimed_on_path(ball, path, frames, lambda x: curve.evaluate(FIRST + x * (LAST - FIRST)),
                    half_frames_follow=False, timing="FCURVE")
    check([curve.evaluate(frame) for frame in range(FIRST, LAST + 1)] == fraction, "pace_fraction was rewritten")
    check(keys_of(other) == untouched, "another object's F-curves changed")


def rotating_arm():
    arm = new_object("Arm")
    key(arm, "rotation_euler", [(1, (0, 0, 0)), (20, (0, 0, 0.6)), (49, (0, 0, 3))])
    hand = new_object("Hand", parent=arm)
    key(hand, "location", [(1, (3, 0, 0)), (49, (3, 0, 1))])
    return arm, hand


def case_animation_scope():
    arm, hand = rotating_arm()
    other = other_object()
    activate(hand)
    path, frames = dense_path(hand), frame_positions(hand)
    untouched = keys_of(other)
    before = chord_figures(frames)[2]
    after = retimed_on_path(hand, path, frames, lambda x: x, timing="CONSTANT_SPEED", scope="ANIMATION")
    cv = chord_figures(after)[2]
    print("animation scope: world cv %.3g before, %.3g after" % (before, cv))
    check(before > 0.1 and cv <= 1e-3, "world cv %.3g -> %.3g" % (before, cv))
    keyed = {point.co.x for point in arm.animation_data.action.fcurves.find("rotation_euler", index=2).keyframe_points}
    check(set(range(FIRST, LAST + 1)) <= keyed, "the parent's rotation was not rewritten (keys at every frame)")
    check(keys_of(other) == untouched, "another object's F-curves changed")


def refused(expected, **retime):
    """The retime raises Blender's error report naming `expected`, and nothing of the file changes."""
    bpy.context.scene.frame_set(FIRST)  # evaluated as the retime leaves the scene (keying left other values set)
    before = fingerprint()
    try:
        bpy.ops.pace.retime(**retime)
    except RuntimeError as error:
        print("refused: %s" % error)
        check(expected in str(error), "the refusal %r does not say %r" % (str(error), expected))
    else:
        raise AssertionError("retime %s was not refused" % retime)
    check(fingerprint() == before, "a refused retime changed the file")


def case_refusals():
    still = new_object("Still")
    activate(still)
    refused("no animation")
    check(still.animation_data is None, "animation_data was created")
    parked = new_object("Parked")
    key(parked, "location", [(1, (1, 2, 3)), (49, (1, 2, 3))])
    activate(parked)
    refused("does not move")
    mover = new_object("Mover")
    key(mover, "location", [(1, (0, 0, 0)), (49, (4, 0, 0))])
    follower = new_object("Follower")
    key(follower, "rotation_euler", [(1, (0, 0, 0)), (49, (0, 0, 1))])
    follower.constraints.new("COPY_LOCATION").target = mover
    activate(follower)
    refused("bake 'Follower' first")
    arm, hand = rotating_arm()
    activate(hand)
    refused("scope 'ANIMATION'")
    ball = curved_ball()
    activate(ball)
    refused("knots", timing="DISTANCE_TIME", knots="[[1, 0], [20, 1]]")
    refused("pace_fraction", timing="FCURVE")
    refused("ease", timing="EASE_IN_OUT", ease="CONSTANT_ACCELERATION", ease_in=0.7, ease_out=0.5)
    layered = curved_ball()
    layered.animation_data.nla_tracks.new().strips.new("layer", 1, bpy.data.actions.new("Layer"))
    activate(layered)
    refused("NLA strips")
    driven = curved_ball()
    driven.driver_add("location", 2).driver.expression = "frame / 10"
    activate(driven)
    refused("driver on location[2]")


def case_module_from_sys_path():
    import os

    from pace_timing import pace_module

    module = pace_module.pace()
    addon = os.path.dirname(os.path.abspath(pace_module.__file__))
    print("pace from %s" % module.__file__)
    check(not os.path.abspath(module.__file__).startswith(addon), "pace came from inside the add-on")
    case_measure()


def main():
    bpy.ops.preferences.addon_install(filepath=ZIP)
    bpy.ops.preferences.addon_enable(module="pace_timing")
    empty_scene()
    globals()["case_" + CASE]()
    print("CASE PASSED " + CASE)


main()
