"""A Cycles render of a small ball keyed along an uneven path, for `pace speed --from-frames`:
the view layer's Cryptomatte object pass on, multilayer 32-bit EXR frames, and the ball's projected
centre per frame computed in Blender (bpy_extras.object_utils.world_to_camera_view, as pixels: x
right, y down from the top-left corner, pixel i spanning [i, i + 1]). Run by tests/blender/blender.sh:
--python cycles_moving_ball.py -- OUT_DIR FIRST LAST SAMPLES; writes OUT_DIR/ball.####.exr and
OUT_DIR/centres.json ({"frame": [x, y]})."""
import json
import os
import sys

import bpy
from bpy_extras.object_utils import world_to_camera_view

arguments = sys.argv[sys.argv.index("--") + 1:]
out_dir, first, last, samples = arguments[0], int(arguments[1]), int(arguments[2]), int(arguments[3])

scene = bpy.context.scene
for thing in list(bpy.data.objects):
    bpy.data.objects.remove(thing, do_unlink=True)

# A small ball seen through a long lens from far away: its outline's perspective offset from its
# projected centre, about f·tan(θ)·(r/d)², stays under 0.01 px (r/d = 0.3/40, f·tan(θ) ≤ 120 px).
bpy.ops.mesh.primitive_uv_sphere_add(radius=0.3, segments=64, ring_count=32, location=(0, 0, 0))
ball = bpy.context.active_object
ball.name = "ball"
bpy.ops.object.shade_smooth()
# Keys at uneven spacing in time and space: Bézier easing between them makes the steps uneven.
for frame, location in ((first, (-2.4, 0, -0.8)), (first + 4, (-1.6, 0, 0.6)), (first + 12, (1.2, 0, 0.4)),
                        (last, (2.3, 0, -0.7))):
    ball.location = location
    ball.keyframe_insert(data_path="location", frame=frame)

camera_data = bpy.data.cameras.new("camera")
camera_data.lens = 150  # mm on the default 36 mm sensor: a horizontal field of view of about 13.7°
camera = bpy.data.objects.new("camera", camera_data)
scene.collection.objects.link(camera)
camera.location = (0, -40, 0)
camera.rotation_euler = (1.5707963267948966, 0, 0)  # looking along +y, z up
scene.camera = camera

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = samples
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
scene.render.resolution_x, scene.render.resolution_y = 240, 135
scene.render.resolution_percentage = 100
scene.render.fps = 24
scene.frame_start, scene.frame_end = first, last
bpy.context.view_layer.use_pass_cryptomatte_object = True
scene.render.image_settings.file_format = "OPEN_EXR_MULTILAYER"
scene.render.image_settings.color_depth = "32"
scene.render.filepath = os.path.join(out_dir, "ball.####")
bpy.ops.render.render(animation=True)

centres = {}
width, height = scene.render.resolution_x, scene.render.resolution_y
for frame in range(first, last + 1):
    scene.frame_set(frame)
    view = world_to_camera_view(scene, camera, ball.matrix_world.translation)  # (0, 0) bottom left, (1, 1) top right
    centres[frame] = [view.x * width, (1 - view.y) * height]
with open(os.path.join(out_dir, "centres.json"), "w", encoding="utf-8") as out:
    json.dump(centres, out)
