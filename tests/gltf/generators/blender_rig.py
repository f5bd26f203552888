"""blender_rig.glb: an asset as Blender 3.4's own glTF exporter writes it.

    blender -b --factory-startup --python blender_rig.py -- OUT.glb

A two-bone arm (a 12-sided tube skinned to `shoulder` and `elbow` by vertex groups) waving over
frames 0-24, and a ball with a shape key "inflate" whose value is animated while the ball drifts.
Three actions (arm "Wave", ball object "Drift", ball shape keys "Breathe"): the exporter writes one
glTF animation per action, sampled every frame (LINEAR), so every animation must play at once. The
scene's camera (16:9, perspective) and a point light (KHR_lights_punctual) are exported too.
Blender is Z-up; the exporter converts to glTF's Y-up.
"""
import math
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
scene = bpy.context.scene
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
scene.render.fps = 24
scene.render.fps_base = 1
scene.frame_start, scene.frame_end = 0, 24
scene.render.resolution_x, scene.render.resolution_y = 1920, 1080


def link(obj):
    scene.collection.objects.link(obj)
    return obj


# ---- the arm: armature with two bones along +z, a tube skinned to them ----
arm_data = bpy.data.armatures.new("arm")
arm = link(bpy.data.objects.new("arm", arm_data))
bpy.context.view_layer.objects.active = arm
bpy.ops.object.mode_set(mode="EDIT")
shoulder = arm_data.edit_bones.new("shoulder")
shoulder.head, shoulder.tail = (0, 0, 0), (0, 0, 1)
elbow = arm_data.edit_bones.new("elbow")
elbow.head, elbow.tail = (0, 0, 1), (0, 0, 2)
elbow.parent = shoulder
elbow.use_connect = True
bpy.ops.object.mode_set(mode="OBJECT")

segments, rings, radius = 12, 8, 0.25
verts = [(radius * math.cos(2 * math.pi * s / segments), radius * math.sin(2 * math.pi * s / segments), 2 * r / rings)
         for r in range(rings + 1) for s in range(segments)]
faces = [(r * segments + s, r * segments + (s + 1) % segments, (r + 1) * segments + (s + 1) % segments,
          (r + 1) * segments + s) for r in range(rings) for s in range(segments)]
faces.append(tuple(reversed(range(segments))))
faces.append(tuple(rings * segments + s for s in range(segments)))
tube_mesh = bpy.data.meshes.new("tube")
tube_mesh.from_pydata(verts, [], faces)
tube = link(bpy.data.objects.new("tube", tube_mesh))
tube.parent = arm
groups = {name: tube.vertex_groups.new(name=name) for name in ("shoulder", "elbow")}
for i, (_, _, z) in enumerate(verts):
    w = min(1.0, max(0.0, (z - 0.75) / 0.5))  # blend over z in [0.75, 1.25]
    if w < 1:
        groups["shoulder"].add([i], 1 - w, "REPLACE")
    if w > 0:
        groups["elbow"].add([i], w, "REPLACE")
tube.modifiers.new("armature", "ARMATURE").object = arm

arm.animation_data_create()
arm.animation_data.action = bpy.data.actions.new("Wave")
for bone_name, angles in (("shoulder", (0, 35, -20)), ("elbow", (0, 50, 80))):
    bone = arm.pose.bones[bone_name]
    bone.rotation_mode = "QUATERNION"
    for frame, degrees in zip((0, 12, 24), angles):
        bone.rotation_quaternion = (math.cos(math.radians(degrees) / 2), 0, 0, math.sin(math.radians(degrees) / 2))
        bone.keyframe_insert("rotation_quaternion", frame=frame)

# ---- the ball: a shape key and a drift ----
# a UV sphere built from its vertices (the operator's triangle order varies from run to run)
ball_verts = [(0, 0, 0.5)] + [(0.5 * math.sin(math.pi * r / 8) * math.cos(2 * math.pi * s / 12),
                                0.5 * math.sin(math.pi * r / 8) * math.sin(2 * math.pi * s / 12),
                                0.5 * math.cos(math.pi * r / 8)) for r in range(1, 8) for s in range(12)] + [(0, 0, -0.5)]
ring = lambda r, s: 1 + (r - 1) * 12 + s % 12  # noqa: E731
ball_faces = ([(0, ring(1, s), ring(1, s + 1)) for s in range(12)] +
              [(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s + 1)) for r in range(1, 7) for s in range(12)] +
              [(85, ring(7, s + 1), ring(7, s)) for s in range(12)])
ball_mesh = bpy.data.meshes.new("ball")
ball_mesh.from_pydata(ball_verts, [], ball_faces)
ball = link(bpy.data.objects.new("ball", ball_mesh))
ball.location = (1.6, 0, 1)
ball.shape_key_add(name="Basis")
inflate = ball.shape_key_add(name="inflate")
for point, base in zip(inflate.data, ball.data.vertices):
    point.co = base.co * (1.6 if base.co.z > 0 else 1.0)
ball.data.shape_keys.animation_data_create()
ball.data.shape_keys.animation_data.action = bpy.data.actions.new("Breathe")
for frame, value in ((0, 0.0), (12, 1.0), (24, 0.3)):
    inflate.value = value
    inflate.keyframe_insert("value", frame=frame)
ball.animation_data_create()
ball.animation_data.action = bpy.data.actions.new("Drift")
for frame, z in ((0, 1.0), (24, 1.6)):
    ball.location.z = z
    ball.keyframe_insert("location", frame=frame)

# ---- camera and light ----
cam = link(bpy.data.objects.new("camera", bpy.data.cameras.new("camera")))
cam.location = (0.4, -6.0, 1.2)
cam.rotation_euler = (math.radians(90), 0, 0)
cam.data.lens = 35
scene.camera = cam
lamp = link(bpy.data.objects.new("lamp", bpy.data.lights.new("lamp", "POINT")))
lamp.location = (2, -3, 4)
lamp.data.energy = 500

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_cameras=True, export_lights=True,
                          export_animations=True, export_skins=True, export_morph=True,
                          export_morph_normal=True, export_apply=False, export_yup=True)
