"""Blender's side of bench/blender_benchmark.sh: renders a glTF asset's frames with Cycles as a
user of Blender would, the way `pace render ASSET` does with its defaults where both have them.

    blender -b --factory-startup --python bench/blender_render.py -- ASSET FIRST LAST WIDTH HEIGHT OUT

Imports ASSET with Blender's bundled glTF importer, renders frames FIRST..LAST through the asset's
first camera with Cycles on the CPU, 1 sample, no denoising, no adaptive sampling, to RGBA PNGs
OUT####.png. The importer keys a glTF time t at Blender frame t * fps (fps 24, as pace's default),
so Blender frame n shows what pace's frame n shows.
"""
import sys

import bpy
import numpy

if "bool" not in vars(numpy):  # Blender 3.4's skin import uses numpy.bool, which Debian's numpy dropped
    numpy.bool = bool


def main():
    asset, first, last, width, height, out = sys.argv[sys.argv.index("--") + 1:]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = 24
    bpy.ops.import_scene.gltf(filepath=asset)
    cameras = [obj for obj in scene.objects if obj.type == "CAMERA"]
    if not cameras:
        raise SystemExit(f"{asset}: no camera")
    scene.camera = cameras[0]
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 1
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.render.resolution_x = int(width)
    scene.render.resolution_y = int(height)
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.frame_start = int(first)
    scene.frame_end = int(last)
    scene.render.filepath = out
    bpy.ops.render.render(animation=True)


main()
