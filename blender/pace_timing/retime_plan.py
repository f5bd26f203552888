"""What a retime will change, and the refusals made before anything changes: no animation, a path
that does not move, a moving parent in object scope, a constraint whose target moves, NLA strips,
drivers or F-curve modifiers on the curves to rewrite, and an FCURVE timing without its curve."""

import json

from . import settings, world_samples

# The F-curves of an object's own transform (scope OBJECT rewrites these only).
TRANSFORM_PATHS = frozenset({
    "location", "rotation_euler", "rotation_quaternion", "rotation_axis_angle", "scale", "delta_location",
    "delta_rotation_euler", "delta_rotation_quaternion", "delta_scale"})
FRACTION_PATH = '["%s"]' % settings.FRACTION_PROPERTY
BAKE_HINT = "Object > Animation > Bake Action with Visual Keying"


class Refusal(Exception):
    """A retime that cannot be done; its message says why and what to do instead."""


class Plan:
    """The objects whose actions the warp rewrites, and which of their F-curves (by data path and index)."""

    def __init__(self, obj, scope, first, last):
        self.obj = obj
        self.scope = scope
        self.first, self.last = first, last
        self.movers = [obj] + (list(ancestors(obj)) if scope == "ANIMATION" else [])
        self.curves = {}  # object name -> [(data_path, array_index)] of its action to rewrite
        for mover in self.movers:
            action = mover.animation_data.action if mover.animation_data else None
            if action is None:
                continue
            chosen = [(curve.data_path, curve.array_index) for curve in action.fcurves if rewritten(curve, scope)]
            if chosen:
                self.curves[mover.name] = chosen

    def frames_text(self):
        return "frames %d-%d" % (self.first, self.last)


def ancestors(obj):
    parent = obj.parent
    while parent is not None:
        yield parent
        parent = parent.parent


def rewritten(curve, scope):
    if curve.data_path == FRACTION_PATH:
        return False  # the timing itself, never warped
    return scope == "ANIMATION" or curve.data_path in TRANSFORM_PATHS


def plan_retime(scene, context, obj, scope):
    """The plan, or a Refusal: every check that can be made before anything changes."""
    first, last = world_samples.frame_range(scene)
    if last <= first:
        raise Refusal("pace: the scene's frame range %d-%d has no frames to retime" % (first, last))
    plan = Plan(obj, scope, first, last)
    what = "location/rotation/scale F-curves" if scope == "OBJECT" else "F-curves (its own or its parents')"
    if not plan.curves:
        raise Refusal("pace: '%s' has no animation to retime (no %s in its action); key its motion first"
                      % (obj.name, what))
    whole_frames = list(range(first, last + 1))
    for mover in plan.movers:
        data = mover.animation_data
        strips = [track.name for track in data.nla_tracks if not track.mute and len(track.strips)] if data else []
        if strips:
            raise Refusal("pace: '%s' has NLA strips (track '%s'): the retime rewrites the active action only, so "
                          "the result would not follow the timing; bake the NLA into one action first (%s)"
                          % (mover.name, strips[0], BAKE_HINT))
        wanted = set(plan.curves.get(mover.name, []))
        for driver in (data.drivers if data else []):
            if (driver.data_path, driver.array_index) in wanted or driver.data_path in TRANSFORM_PATHS:
                raise Refusal("pace: '%s' has a driver on %s[%d]: its keys do not decide that channel; bake it "
                              "first (%s)" % (mover.name, driver.data_path, driver.array_index, BAKE_HINT))
        for curve in (data.action.fcurves if data and data.action else []):
            if (curve.data_path, curve.array_index) in wanted and len(curve.modifiers):
                raise Refusal("pace: the F-curve %s[%d] of '%s' has modifiers (%s): apply or remove them first"
                              % (curve.data_path, curve.array_index, mover.name, curve.modifiers[0].type))
    check_what_moves_it(scene, context, plan, whole_frames)
    return plan


def check_what_moves_it(scene, context, plan, whole_frames):
    """Refuses motion the rewritten F-curves do not hold: a moving parent (object scope) and constraint
    targets outside the movers that move."""
    obj = plan.obj
    names = {mover.name for mover in plan.movers}
    if plan.scope == "OBJECT" and obj.parent is not None:
        holders = [(parent, "") for parent in ancestors(obj)]
        if obj.parent_type == "BONE" and obj.parent_bone:
            holders.append((obj.parent, obj.parent_bone))
        moved = world_samples.moving(scene, context, holders, whole_frames)
        if moved:
            parent, bone = moved[0]
            raise Refusal("pace: '%s' is moved by its parent '%s'%s in %s: retiming its own channels cannot make "
                          "its world speed follow the timing; retime with scope 'ANIMATION' (the warp from its "
                          "world path, followed by every F-curve of the actions that move it)"
                          % (obj.name, parent.name, " (bone '%s')" % bone if bone else "", plan.frames_text()))
    for mover in plan.movers:
        for constraint in mover.constraints:
            if constraint.mute or constraint.influence == 0:
                continue
            targets = [getattr(constraint, "target", None)]
            targets += [target.target for target in getattr(constraint, "targets", [])]
            for target in targets:
                if target is None or target.name in names:
                    continue
                if world_samples.moving(scene, context, [(target, "")], whole_frames):
                    raise Refusal("pace: constraint '%s' on '%s' follows '%s', which moves in %s: bake '%s' first "
                                  "(%s, Clear Constraints), then retime"
                                  % (constraint.name, mover.name, target.name, plan.frames_text(), mover.name,
                                     BAKE_HINT))


def timing_keywords(obj, timing, ease, ease_in, ease_out, knots, first, last):
    """pace.anim.TimeWarp's timing word and keywords for the operator's choices (FCURVE: knots at every
    frame from the pace_fraction F-curve); pace checks them as pace retime checks its options."""
    keywords = {"timing": settings.TIMING_WORDS[timing]}
    if timing == "EASE_IN_OUT":
        keywords["ease"] = settings.EASE_WORDS[ease]
        if ease == "CONSTANT_ACCELERATION":
            keywords["ease_in"], keywords["ease_out"] = ease_in, ease_out
    elif timing == "DISTANCE_TIME":
        try:
            given = json.loads(knots) if knots.strip() else [[first, 0], [last, 1]]
            keywords["knots"] = [[float(frame), float(fraction)] for frame, fraction in given]
        except (ValueError, TypeError) as error:
            raise Refusal("pace: knots %r: expected a JSON list [[frame, fraction], ...] from frame %d to frame %d "
                          "(%s)" % (knots, first, last, error)) from None
    elif timing == "FCURVE":
        action = obj.animation_data.action if obj.animation_data else None
        curve = action.fcurves.find(FRACTION_PATH) if action else None
        if curve is None:
            raise Refusal("pace: timing 'FCURVE' follows the custom property %s of '%s', keyed from 0 at frame %d to "
                          "1 at frame %d; it has no such F-curve (the panel's 'Key pace_fraction' adds one)"
                          % (settings.FRACTION_PROPERTY, obj.name, first, last))
        keywords["knots"] = [[float(frame), curve.evaluate(frame)] for frame in range(first, last + 1)]
    return keywords
