"""The retime's choices, named once: the operator's enums, the words pace retime takes for them,
and the panel's settings (Scene.pace_timing) that its buttons pass to the operators."""

import bpy

# (identifier, label, description) as Blender's EnumProperty takes them, then pace retime's word.
TIMINGS = (
    ("CONSTANT_SPEED", "Constant speed", "Equal arc length of the world path per frame", "constant-speed"),
    ("EASE_IN_OUT", "Ease in/out", "Speed up from rest and slow down to rest (sine or constant acceleration)",
     "ease-in-out"),
    ("DISTANCE_TIME", "Distance-time knots", "Fraction of the path length at given frames, monotone between",
     "distance-time"),
    ("FCURVE", "F-curve", "Follow the custom property pace_fraction, keyed 0 to 1, as the fraction of the path",
     "distance-time"),
)
EASES = (
    ("SINE", "Sine", "s(t) = L (1 - cos(pi x)) / 2, x the fraction of the frames", "sine"),
    ("CONSTANT_ACCELERATION", "Constant acceleration",
     "Uniform acceleration over ease in, constant speed, uniform deceleration over ease out", "constant-acceleration"),
)
SCOPES = (
    ("OBJECT", "Object", "The object's own location/rotation/scale F-curves (refused when a moving parent moves it)"),
    ("ANIMATION", "Animation", "The warp from its world path, followed by every F-curve of the actions that move it "
     "(its own and its parents')"),
)
TIMING_WORDS = {item[0]: item[3] for item in TIMINGS}
EASE_WORDS = {item[0]: item[3] for item in EASES}
FRACTION_PROPERTY = "pace_fraction"  # the custom property FCURVE follows
DEFAULT_EASE_FRACTION = 0.25  # pace's default ease-in / ease-out fraction of the frames


def enum_items(choices):
    return [choice[:3] for choice in choices]


class PaceTimingSettings(bpy.types.PropertyGroup):
    ease: bpy.props.EnumProperty(name="Ease", items=enum_items(EASES), default="SINE")
    ease_in: bpy.props.FloatProperty(name="Ease in", min=0.0, max=1.0, default=DEFAULT_EASE_FRACTION,
                                     description="Fraction of the frames speeding up (constant acceleration)")
    ease_out: bpy.props.FloatProperty(name="Ease out", min=0.0, max=1.0, default=DEFAULT_EASE_FRACTION,
                                      description="Fraction of the frames slowing down (constant acceleration)")
    knots: bpy.props.StringProperty(name="Knots", default="",
                                    description="[[frame, fraction], ...] as JSON: the first at the first frame, "
                                    "the last at the last (empty: the scene's range, 0 to 1)")
    scope: bpy.props.EnumProperty(name="Scope", items=enum_items(SCOPES), default="OBJECT")


def register():
    bpy.utils.register_class(PaceTimingSettings)
    bpy.types.Scene.pace_timing = bpy.props.PointerProperty(type=PaceTimingSettings)


def unregister():
    del bpy.types.Scene.pace_timing
    bpy.utils.unregister_class(PaceTimingSettings)
