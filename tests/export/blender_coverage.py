# Blender 3.4's own glTF importer and Cycles as the independent reference for `pace export`:
# imports an asset, renders coverage masks (alpha of a transparent film) through the file's
# camera at the given frames, and compares each with pace's mask of the same frame by IoU
# (sum of min / sum of max of the two coverages). Exits 1 if any IoU is below --min-iou.
#
#   blender -b --factory-startup --python-exit-code 2 --python blender_coverage.py -- \
#       --asset crane.glb --fps 24 --width 240 --height 135 --samples 32 --frames 1,24,48 \
#       --out DIR --pace DIR/pace.####.png --min-iou 0.97
#
# A thin stand-in until tests/blender/coverage_mask.py and tests/tools/iou.py (the shared Blender
# mask renderer and IoU tool) are in main; the rendering settings follow the same recipe.
import argparse
import sys

import bpy
import numpy

numpy.bool = bool  # Blender 3.4's glTF importer with Debian's numpy (skins) wants it

arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
parser = argparse.ArgumentParser()
parser.add_argument("--asset", required=True)
parser.add_argument("--fps", type=int, default=24)
parser.add_argument("--width", type=int, required=True)
parser.add_argument("--height", type=int, required=True)
parser.add_argument("--samples", type=int, default=32)
parser.add_argument("--frames", required=True, help="comma-separated frame numbers")
parser.add_argument("--out", required=True, help="directory for Blender's masks")
parser.add_argument("--pace", required=True, help="pace's masks (coverage in alpha), #### for the frame number")
parser.add_argument("--min-iou", type=float, default=0.97)
options = parser.parse_args(arguments)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = options.fps  # the importer turns seconds into frames with it: frame n at n / fps
bpy.ops.import_scene.gltf(filepath=options.asset)
cameras = [o for o in scene.objects if o.type == "CAMERA"]
if not cameras:
    sys.exit("blender_coverage: the asset has no camera")
scene.camera = cameras[0]

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = options.samples
scene.cycles.use_denoising = False
scene.cycles.use_adaptive_sampling = False
scene.cycles.max_bounces = 0
scene.cycles.pixel_filter_type = "BOX"  # pace averages samples over the pixel's square
scene.cycles.filter_width = 1.0
scene.render.film_transparent = True  # alpha = coverage
scene.render.resolution_x = options.width
scene.render.resolution_y = options.height
scene.render.resolution_percentage = 100
scene.render.threads_mode = "FIXED"
scene.render.threads = 2
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
scene.render.image_settings.color_depth = "16"


def channel(path, index):
    image = bpy.data.images.load(path)
    pixels = numpy.array(image.pixels[:], dtype=numpy.float64).reshape(image.size[1], image.size[0], image.channels)
    bpy.data.images.remove(image)
    return pixels[:, :, index]


worst = 1.0
for frame in (int(f) for f in options.frames.split(",")):
    scene.frame_set(frame)
    scene.render.filepath = f"{options.out}/blender.{frame:04d}.png"
    bpy.ops.render.render(write_still=True)
    blender = channel(scene.render.filepath, 3)
    pace = channel(options.pace.replace("####", f"{frame:04d}"), 3)
    if pace.shape != blender.shape:
        sys.exit(f"blender_coverage: frame {frame}: pace's mask is {pace.shape}, Blender's {blender.shape}")
    pace = numpy.clip(pace, 0.0, 1.0)
    union = numpy.maximum(pace, blender).sum()
    iou = numpy.minimum(pace, blender).sum() / union if union > 0 else 1.0
    worst = min(worst, iou)
    print(f"blender_coverage: frame {frame}: IoU {iou:.4f} (coverage pace {pace.mean():.4f}, Blender {blender.mean():.4f})")

print(f"blender_coverage: worst IoU {worst:.4f}, needed {options.min_iou}")
sys.exit(0 if worst >= options.min_iou else 1)
