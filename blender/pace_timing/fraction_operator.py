"""bpy.ops.pace.key_fraction(): the custom property pace_fraction on the active object, keyed 0 at
the first frame and 1 at the last, for the animator to shape in the Graph Editor; the retime's
timing 'FCURVE' follows it as the fraction of the path travelled."""

import bpy

from .active_object import ActiveObjectOperator
from . import settings, world_samples


class PACE_OT_key_fraction(ActiveObjectOperator, bpy.types.Operator):
    """Key the custom property pace_fraction from 0 (first frame) to 1 (last frame) to shape the timing"""

    bl_idname = "pace.key_fraction"
    bl_label = "Key pace_fraction"


    def execute(self, context):
        obj = context.active_object
        first, last = world_samples.frame_range(context.scene)
        name = settings.FRACTION_PROPERTY
        for frame, fraction in ((first, 0.0), (last, 1.0)):
            obj[name] = fraction
            obj.keyframe_insert(data_path='["%s"]' % name, frame=frame)
        return {"FINISHED"}


def register():
    bpy.utils.register_class(PACE_OT_key_fraction)


def unregister():
    bpy.utils.unregister_class(PACE_OT_key_fraction)
