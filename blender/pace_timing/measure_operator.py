"""bpy.ops.pace.measure(): the active object's world speed, stored as obj["pace_cv"],
obj["pace_length"], obj["pace_mean_step"], obj["pace_worst_step"], obj["pace_worst_frames"]."""

import bpy

from .active_object import ActiveObjectOperator
from . import speed_graph, speed_measure


class PACE_OT_measure(ActiveObjectOperator, bpy.types.Operator):
    """Measure how evenly the active object moves in world space over the scene's frame range"""

    bl_idname = "pace.measure"
    bl_label = "Measure speed"


    def execute(self, context):
        obj = context.active_object
        try:
            measured = speed_measure.measure(context.scene, context, obj)
        except (ImportError, ValueError) as error:  # pace.InputError is a ValueError
            self.report({"ERROR"}, "pace: %s" % error)
            return {"CANCELLED"}
        speed_measure.store(obj, measured)
        speed_graph.draw(obj, measured)
        summary = measured["summary"]
        self.report({"INFO"}, "pace: %s: length %.6g, mean step %.6g, cv %.4g, worst step %.1f%% off (frames %d-%d)"
                    % (obj.name, measured["length"], summary["mean_step"], summary["cv"],
                       100 * summary["max_deviation"], *summary["max_deviation_frames"]))
        return {"FINISHED"}


def register():
    bpy.utils.register_class(PACE_OT_measure)


def unregister():
    bpy.utils.unregister_class(PACE_OT_measure)
