"""The sidebar panel "pace" in the 3D view: the active object's figures (from pace.measure), its
speed graph, and the retime buttons with the settings they pass (Scene.pace_timing)."""

import bpy

from . import speed_graph

FIGURES = (("pace_length", "Length", "%.4g"), ("pace_mean_step", "Mean step", "%.4g"), ("pace_cv", "cv", "%.4g"))


class PACE_PT_timing(bpy.types.Panel):
    bl_idname = "PACE_PT_timing"
    bl_label = "pace"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "pace"

    @classmethod
    def poll(cls, context):
        return context.active_object is not None

    def draw(self, context):
        layout = self.layout
        obj = context.active_object
        settings = context.scene.pace_timing
        layout.operator("pace.measure", icon="DRIVER_DISTANCE")
        if "pace_cv" in obj:
            column = layout.column(align=True)
            for key, label, style in FIGURES:
                column.label(text="%s: %s" % (label, style % obj[key]))
            frames = list(obj["pace_worst_frames"])
            column.label(text="Worst step: frames %d-%d, %.1f%% off" % (frames[0], frames[1],
                                                                       100 * obj["pace_worst_step"]))
            image = bpy.data.images.get(speed_graph.image_name(obj))
            if image is not None:
                image.preview_ensure()
                layout.template_icon(icon_value=image.preview.icon_id, scale=6.0)
        layout.separator()
        layout.prop(settings, "scope")
        layout.operator("pace.retime", text="Constant speed").scope = settings.scope
        box = layout.box()
        box.prop(settings, "ease")
        if settings.ease == "CONSTANT_ACCELERATION":
            row = box.row(align=True)
            row.prop(settings, "ease_in")
            row.prop(settings, "ease_out")
        ease = box.operator("pace.retime", text="Ease in/out")
        ease.timing, ease.ease, ease.ease_in, ease.ease_out = "EASE_IN_OUT", settings.ease, settings.ease_in, \
            settings.ease_out
        ease.scope = settings.scope
        box = layout.box()
        box.prop(settings, "knots")
        knots = box.operator("pace.retime", text="Distance-time knots")
        knots.timing, knots.knots, knots.scope = "DISTANCE_TIME", settings.knots, settings.scope
        box = layout.box()
        box.operator("pace.key_fraction")
        curve = box.operator("pace.retime", text="Follow pace_fraction")
        curve.timing, curve.scope = "FCURVE", settings.scope


def register():
    bpy.utils.register_class(PACE_PT_timing)


def unregister():
    bpy.utils.unregister_class(PACE_PT_timing)
