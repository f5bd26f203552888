"""pace timing: measure how evenly the active object moves and retime it by distance (docs/blender.md).

The numbers come from pace itself (the Python module `import pace`): the speed measurement is
pace_measure's (`pace.measure_positions`, as `pace speed` measures world positions) and the warp
is anim's (`pace.anim.TimeWarp`, as `pace retime` warps), fed with Blender's own evaluation of the
object's world position (depsgraph, matrix_world).
"""

bl_info = {
    "name": "pace timing",
    "author": "pace",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > pace",
    "description": "Measure the active object's world speed (cv, steps) and retime it to constant speed, "
    "an ease or a distance-time curve",
    "category": "Animation",
}

from . import fraction_operator, measure_operator, panel, retime_operator, settings  # noqa: E402 (bl_info first, as Blender reads it)

_modules = (settings, measure_operator, retime_operator, fraction_operator, panel)


def register():
    for module in _modules:
        module.register()


def unregister():
    for module in reversed(_modules):
        module.unregister()
