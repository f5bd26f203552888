"""Coverage masks of a glTF asset rendered by Blender: an independent reference for renderers' alpha.

    blender -b --factory-startup --python coverage_mask.py -- IN.gltf|IN.glb OUT_PATTERN
        --frames LIST [--width 96] [--height 54] [--camera NAME] [--fps 24]
        [--animation NAME|INDEX] [--samples 64] [--no-resample]

Imports the asset with Blender 3.4's bundled glTF importer and renders each frame of LIST
("0-24x6,30", as pace's --frames) with Cycles on the CPU through the asset's camera, with a
transparent film, so a pixel's alpha is the fraction of its area covered by geometry (a 1-pixel box
filter, `--samples` samples per pixel, no bounces, one plain material on everything: alphaMode
MASK/BLEND and textures do not cut holes). Writes RGBA PNGs to OUT_PATTERN ("####" is the frame,
zero-padded to the run's length; a lone "#" gives four digits; "%04d" works too).

Conventions (those of pace's docs/gltf.md, so the masks compare with `pace render`'s alpha):
- frame n shows t = n / fps; every animation plays at once unless --animation picks one (by name,
  else by index); when two played channels set the same property, the later animation wins;
- the camera is the first camera node met depth first in the default scene, or --camera NAME (a
  node name, `name#index` where names repeat or are empty, else a camera's own name); its yfov
  (perspective) or 2·ymag (orthographic) spans the image height whatever the aspect ratio;
- morph weights are not clamped (shape key slider ranges are opened to Blender's limit, ±10);
- samplers the importer gets wrong (CUBICSPLINE: it drops the tangents; LINEAR rotation: it
  interpolates components instead of a slerp) are resampled exactly at the rendered frames first
  (gltf_prepare.py); --no-resample leaves them to the importer.
Blender's own frame rate is set so that its frame numbers are the asset's (render.fps = fps, and a
key at t lands on Blender frame t·fps, as the importer places it).

Exit codes: 0 written, 1 rendering failed, 2 bad arguments or an asset that cannot be used.
"""
import argparse
import math
import os
import re
import sys
import tempfile
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
try:
    import numpy
except ImportError:
    # Blender's Python takes its prefix from the first python3.11 on PATH (here: sys.prefix)
    print(f"coverage_mask: numpy is missing from Blender's Python at {sys.prefix}: run Blender with the "
          "system PATH (tests/blender/blender.sh does)", file=sys.stderr)
    sys.exit(2)
if "bool" not in vars(numpy):  # Debian's numpy lacks it; Blender 3.4's skin import uses it
    numpy.bool = bool
import bpy  # noqa: E402

import gltf_prepare  # noqa: E402


def parse_arguments():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    parser = argparse.ArgumentParser(prog="coverage_mask.py", description="Blender coverage masks of a glTF asset")
    parser.add_argument("asset")
    parser.add_argument("out_pattern")
    parser.add_argument("--frames", required=True)
    parser.add_argument("--width", type=int, default=96)
    parser.add_argument("--height", type=int, default=54)
    parser.add_argument("--camera")
    parser.add_argument("--fps", type=float, default=24.0)
    parser.add_argument("--animation")
    parser.add_argument("--samples", type=int, default=64)
    parser.add_argument("--no-resample", action="store_true")
    args = parser.parse_args(argv)
    if args.width < 1 or args.height < 1 or args.samples < 1 or not args.fps > 0:
        parser.error("--width, --height, --samples and --fps must be positive")
    return args


def parse_frame_list(spec):
    """"1-48x2,60" → sorted unique frames (items N, A-B, A-BxS; negative frames allowed), as pace."""
    frames = set()
    for item in spec.split(","):
        match = re.fullmatch(r"(-?\d+)(?:-(-?\d+)(?:[xX](-?\d+))?)?", item.strip())
        if not match:
            raise gltf_prepare.AssetError(f"frame list {spec!r}: bad item {item!r}")
        first = int(match[1])
        last = int(match[2]) if match[2] is not None else first
        step = int(match[3]) if match[3] is not None else 1
        if last < first or step < 1:
            raise gltf_prepare.AssetError(f"frame list {spec!r}: bad item {item!r}")
        frames.update(range(first, last + 1, step))
    return sorted(frames)


def expand_pattern(pattern, frame):
    if "%" in pattern:
        return pattern % frame
    out, i = "", 0
    while i < len(pattern):
        if pattern[i] == "#":
            j = i
            while j < len(pattern) and pattern[j] == "#":
                j += 1
            width = 4 if j - i == 1 else j - i
            out += f"{frame:0{width}d}"
            i = j
        else:
            out += pattern[i]
            i += 1
    if out == pattern:
        raise gltf_prepare.AssetError(f"output pattern {pattern!r} has no frame placeholder (#### or %04d)")
    return out


def played_animations(gltf, which):
    animations = gltf.get("animations", [])
    if which is None:
        return list(range(len(animations)))
    for i, a in enumerate(animations):
        if a.get("name") == which:
            return [i]
    if which.isdigit() and int(which) < len(animations):
        return [int(which)]
    raise gltf_prepare.AssetError(f"no animation named or numbered {which!r} (there are {len(animations)})")


def play(played):
    """Sets each animated datablock's action to the union of its played animations' actions
    (later animations win on shared channels) and mutes the importer's NLA tracks."""
    names = [f"coverage_anim_{i}" for i in played]
    for block in list(bpy.data.objects) + list(bpy.data.shape_keys):
        data = block.animation_data
        if data is None:
            continue
        actions = [t.strips[0].action for name in names for t in data.nla_tracks if t.name == name and t.strips]
        for track in data.nla_tracks:
            track.mute = True
        if len(actions) <= 1:
            data.action = actions[0] if actions else None
            continue
        merged = bpy.data.actions.new(f"coverage_{block.name}")
        for action in actions:
            for source in action.fcurves:
                old = merged.fcurves.find(source.data_path, index=source.array_index)
                if old is not None:
                    merged.fcurves.remove(old)
                curve = merged.fcurves.new(source.data_path, index=source.array_index)
                curve.keyframe_points.add(len(source.keyframe_points))
                for src, dst in zip(source.keyframe_points, curve.keyframe_points):
                    dst.co, dst.interpolation = src.co, src.interpolation
                    dst.handle_left_type, dst.handle_right_type = src.handle_left_type, src.handle_right_type
                    dst.handle_left, dst.handle_right = src.handle_left, src.handle_right
                curve.update()
        data.action = merged


def setup_camera(gltf, camera_node):
    obj = bpy.data.objects.get(gltf_prepare.CAMERA_NODE_NAME)
    if obj is not None and obj.type != "CAMERA":
        obj = next((c for c in obj.children if c.type == "CAMERA"), None)
    if obj is None:
        raise gltf_prepare.AssetError("Blender's importer made no camera object for the camera node")
    camera = gltf["cameras"][gltf["nodes"][camera_node]["camera"]]
    obj.data.sensor_fit = "VERTICAL"  # glTF's yfov / ymag span the image height
    if camera["type"] == "perspective":
        obj.data.type = "PERSP"
        obj.data.lens_unit = "FOV"
        obj.data.angle_y = camera["perspective"]["yfov"]
    else:
        obj.data.type = "ORTHO"
        obj.data.ortho_scale = 2 * camera["orthographic"]["ymag"]
    bpy.context.scene.camera = obj


def setup_render(scene, args):
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = args.samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.seed = 0
    for bounces in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
                    "volume_bounces", "transparent_max_bounces"):
        setattr(scene.cycles, bounces, 0)
    scene.cycles.pixel_filter_type = "BOX"  # alpha = covered fraction of the pixel's own square
    scene.cycles.filter_width = 1.0
    scene.render.film_transparent = True
    scene.render.resolution_x, scene.render.resolution_y = args.width, args.height
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1
    scene.render.use_motion_blur = False
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.image_settings.color_depth = "8"
    bpy.context.view_layer.material_override = bpy.data.materials.new("coverage")


def main():
    started = time.time()
    args = parse_arguments()
    try:
        frames = parse_frame_list(args.frames)
        expand_pattern(args.out_pattern, frames[0])
        gltf, buffers = gltf_prepare.load(args.asset)
        played = played_animations(gltf, args.animation)
        camera_node = gltf_prepare.find_camera_node(gltf, args.camera)
        glb = gltf_prepare.prepare(gltf, buffers, [f / args.fps for f in frames], camera_node,
                                   resample=not args.no_resample)
    except (gltf_prepare.AssetError, OSError, ValueError, KeyError, IndexError) as error:
        print(f"coverage_mask: {args.asset}: {error}", file=sys.stderr)
        return 2

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # the importer keys t at Blender frame t · render.fps; render.fps is a whole number
    scene.render.fps = max(1, round(args.fps))
    scene.render.fps_base = 1
    with tempfile.TemporaryDirectory() as tmp:
        prepared = os.path.join(tmp, "asset.glb")
        with open(prepared, "wb") as f:
            f.write(glb)
        if "FINISHED" not in bpy.ops.import_scene.gltf(filepath=prepared):
            print(f"coverage_mask: {args.asset}: Blender's glTF importer failed", file=sys.stderr)
            return 2
    # glTF does not clamp morph weights; Blender clamps a shape key's value to its slider range,
    # which the importer widens from the first key only: open every range as far as Blender allows
    for key in bpy.data.shape_keys:
        for block in key.key_blocks:
            block.slider_min, block.slider_max = -10.0, 10.0
    try:
        play(played)
        setup_camera(gltf, camera_node)
    except gltf_prepare.AssetError as error:
        print(f"coverage_mask: {args.asset}: {error}", file=sys.stderr)
        return 2
    setup_render(scene, args)

    for frame in frames:
        blender_frame = frame * scene.render.fps / args.fps
        whole = math.floor(blender_frame)
        scene.frame_set(whole, subframe=blender_frame - whole)
        scene.render.filepath = os.path.abspath(expand_pattern(args.out_pattern, frame))
        if "FINISHED" not in bpy.ops.render.render(write_still=True):
            print(f"coverage_mask: rendering frame {frame} failed", file=sys.stderr)
            return 1
    print(f"coverage_mask: {len(frames)} frames of {args.asset} at {args.width}x{args.height}, "
          f"{args.samples} samples, in {time.time() - started:.1f} s")
    return 0


try:
    exit_code = main()
except Exception:  # Blender would print it and exit 0: make it a failure
    traceback.print_exc()
    exit_code = 1
sys.exit(exit_code)
