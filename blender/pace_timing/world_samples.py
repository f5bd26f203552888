"""World positions and matrices as Blender evaluates them (depsgraph, matrix_world), so parents,
constraints and drivers count. Every sampler restores the scene's frame before it returns."""

import math

import numpy


def frame_range(scene):
    """The scene's frame range [A, B], whole frames."""
    return scene.frame_start, scene.frame_end


def _evaluate(scene, context, objects, times, read):
    saved = (scene.frame_current, scene.frame_subframe)
    rows = {obj.name: [] for obj in objects}
    try:
        for time in times:
            whole = math.floor(time)
            scene.frame_set(int(whole), subframe=float(time - whole))
            depsgraph = context.evaluated_depsgraph_get()
            for obj in objects:
                rows[obj.name].append(read(obj.evaluated_get(depsgraph)))
    finally:
        scene.frame_set(saved[0], subframe=saved[1])
    return rows


def world_positions(scene, context, objects, times):
    """{name: (N, 3) world positions of each object's origin at the times (frames, sub-frames allowed)}."""
    rows = _evaluate(scene, context, objects, times, lambda evaluated: tuple(evaluated.matrix_world.translation))
    return {name: numpy.array(values, dtype=float).reshape(-1, 3) for name, values in rows.items()}


def _bone_matrix(evaluated, bone):
    pose_bone = evaluated.pose.bones.get(bone) if evaluated.pose else None
    matrix = evaluated.matrix_world if pose_bone is None else evaluated.matrix_world @ pose_bone.matrix
    return tuple(value for row in matrix for value in row)


def moving(scene, context, objects_and_bones, times):
    """The (object, bone) pairs (bone '' for the object itself) whose world matrix changes over the times."""
    found = []
    for obj, bone in objects_and_bones:
        rows = _evaluate(scene, context, [obj], times, lambda evaluated: _bone_matrix(evaluated, bone))[obj.name]
        matrices = numpy.array(rows)
        scale = 1.0 + numpy.abs(matrices).max()
        if numpy.abs(matrices - matrices[0]).max() > 1e-9 * scale:
            found.append((obj, bone))
    return found
