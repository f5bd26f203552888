"""bpy.ops.pace.retime(): the active object's motion retimed by distance along its world path
(docs/blender.md). The warp w(t) = tau(s(t)) is pace's (pace.anim.TimeWarp over the world path
sampled at sub-frames from Blender's depsgraph); every F-curve of the plan (retime_plan.py)
becomes c(w(t)), so the first and last frames keep their positions and each frame lands on the
original path. One undo step; refusals change nothing."""

import bpy
import numpy

from .active_object import ActiveObjectOperator
from . import fcurve_warp, pace_module, retime_plan, settings, speed_measure, world_samples

SUBFRAMES = 10  # world-path samples per frame for the arc length (Catmull-Rom through them)
STANDSTILL = 0.01  # of the mean speed: below it the handles come from the composition itself (fcurve_warp)
END = 1e-3  # frames: the step that measures the speed at the first and last frames


def single_user_action(obj):
    """The object's action, copied first when linked duplicates (or others) share it."""
    action = obj.animation_data.action
    if action.users > 1 + int(action.use_fake_user):
        action = action.copy()
        obj.animation_data.action = action
    return action


def retime(context, obj, timing_keywords, plan):
    """Warps the plan's F-curves; returns (before, after) measurements. Changes nothing when it raises."""
    pace = pace_module.pace()
    scene = context.scene
    first, last = plan.first, plan.last
    times = numpy.linspace(first, last, (last - first) * SUBFRAMES + 1)
    path = world_samples.world_positions(scene, context, [obj], times)[obj.name]
    chords = numpy.linalg.norm(numpy.diff(path, axis=0), axis=1).sum()
    if not chords > 1e-9 * (1.0 + numpy.abs(path).max()):
        raise retime_plan.Refusal("pace: '%s' does not move in %s (its world path has length 0): nothing to retime"
                                  % (obj.name, plan.frames_text()))
    try:
        warp = pace.anim.TimeWarp(times, path, **timing_keywords)
    except ValueError as error:  # pace.InputError: the timing's words or knots
        raise retime_plan.Refusal("pace: %s" % error) from None
    before = speed_measure.measure(scene, context, obj)
    whole_frames = numpy.arange(first, last + 1, dtype=float)
    original_keys = {point.co.x for mover in plan.movers if mover.name in plan.curves
                     for data_path, index in plan.curves[mover.name]
                     for point in mover.animation_data.action.fcurves.find(data_path, index=index).keyframe_points}
    # Where the original motion stands still at w(t): its speed (from the sampled path) under 1% of the mean.
    speed = numpy.linalg.norm(numpy.gradient(path, times, axis=0), axis=1)

    def standing_still(at):
        return numpy.interp(warp.warp(at), times, speed) < STANDSTILL * speed.mean()

    # At the ends (an auto-clamped key's zero velocity is the usual start and stop) the speed over END frames.
    end = world_samples.world_positions(scene, context, [obj], [first, first + END, last - END, last])[obj.name]
    end_speed = numpy.linalg.norm(end[[1, 3]] - end[[0, 2]], axis=1) / END
    ends = end_speed < STANDSTILL * speed.mean()
    key_times = fcurve_warp.key_times(warp, whole_frames, sorted(original_keys), *ends)
    standstill = standing_still(key_times)
    standstill[[0, -1]] |= ends
    rewrites = []
    for mover in plan.movers:
        if mover.name not in plan.curves:
            continue
        action = mover.animation_data.action
        for data_path, index in plan.curves[mover.name]:
            curve = action.fcurves.find(data_path, index=index)
            rewrites.append((mover, data_path, index, fcurve_warp.sampled(curve, warp, key_times, standstill)))
    # Sampled everything from the original curves; now the only changes.
    actions = {mover.name: single_user_action(mover) for mover in plan.movers if mover.name in plan.curves}
    for mover, data_path, index, samples in rewrites:
        fcurve_warp.rewrite(actions[mover.name].fcurves.find(data_path, index=index), key_times, samples)
    return before, speed_measure.measure(scene, context, obj)


class PACE_OT_retime(ActiveObjectOperator, bpy.types.Operator):
    """Retime the active object so that it travels its world path as the timing says"""

    bl_idname = "pace.retime"
    bl_label = "Retime by distance"

    timing: bpy.props.EnumProperty(name="Timing", items=settings.enum_items(settings.TIMINGS),
                                   default="CONSTANT_SPEED")
    ease: bpy.props.EnumProperty(name="Ease", items=settings.enum_items(settings.EASES), default="SINE")
    ease_in: bpy.props.FloatProperty(name="Ease in", min=0.0, max=1.0, default=settings.DEFAULT_EASE_FRACTION)
    ease_out: bpy.props.FloatProperty(name="Ease out", min=0.0, max=1.0, default=settings.DEFAULT_EASE_FRACTION)
    knots: bpy.props.StringProperty(name="Knots", default="",
                                    description="[[frame, fraction], ...] as JSON (DISTANCE_TIME)")
    scope: bpy.props.EnumProperty(name="Scope", items=settings.enum_items(settings.SCOPES), default="OBJECT")


    def execute(self, context):
        obj = context.active_object
        scene = context.scene
        try:
            plan = retime_plan.plan_retime(scene, context, obj, self.scope)
            keywords = retime_plan.timing_keywords(obj, self.timing, self.ease, self.ease_in, self.ease_out,
                                                   self.knots, plan.first, plan.last)
            before, after = retime(context, obj, keywords, plan)
        except (retime_plan.Refusal, ImportError) as refusal:
            self.report({"ERROR"}, str(refusal))
            return {"CANCELLED"}
        speed_measure.store(obj, after)
        self.report({"INFO"}, "pace: %s retimed (%s, %s): cv %.4g before, %.4g after; length %.6g"
                    % (obj.name, self.timing, plan.frames_text(), before["summary"]["cv"], after["summary"]["cv"],
                       after["length"]))
        return {"FINISHED"}


def register():
    bpy.utils.register_class(PACE_OT_retime)


def unregister():
    bpy.utils.unregister_class(PACE_OT_retime)
