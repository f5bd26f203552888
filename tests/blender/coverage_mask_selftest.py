#!/usr/bin/env python3
"""coverage_mask.py checked against a rasterizer of its own (plain Python, here): the camera
conventions (perspective yfov over the image height, orthographic ymag, glTF's −Z view and +Y up),
the frame → time mapping, node transforms and morph weights (animated, mesh defaults and node
overrides, sparse targets) must give the masks Blender renders, IoU ≥ 0.98.

    coverage_mask_selftest.py [--keep DIR]

Cases: morph.gltf at frames 0, 12 and 15 (orthographic camera; one node moved by its animation, five
sets of weights, one above 1 at frame 15: not clamped) and skin.glb at frame 0 (perspective camera; the limb in its bind pose, so skinning
is the identity and the rasterizer need not skin). Then animations merged on one Blender datablock:
skin.glb's animation split in two (two joints each) must render as the original (IoU ≥ 0.999).
Exit 0 pass, 1 fail, 77 Blender missing.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import gltf_prepare  # noqa: E402
import iou as iou_tool  # noqa: E402

ASSETS = os.path.join(HERE, "..", "gltf", "assets")
WIDTH, HEIGHT, SUB = 96, 54, 5  # SUB × SUB samples per pixel (odd: no pixel is exactly half covered)


def quaternion_matrix(q):
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def local_matrix(node, animated):
    """4×4 row-major from the node's matrix or T·R·S (animated values override)."""
    if "matrix" in node:
        m = node["matrix"]
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
    t = animated.get("translation", node.get("translation", [0, 0, 0]))
    r = quaternion_matrix(animated.get("rotation", node.get("rotation", [0, 0, 0, 1])))
    s = animated.get("scale", node.get("scale", [1, 1, 1]))
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def multiply(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inverse_rigid(m):
    """Inverse of a rotation + translation (a camera's world matrix; no scale in these assets)."""
    r = [[m[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(r[i][k] * m[k][3] for k in range(3)) for i in range(3)]
    return [r[i] + [t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def transform(m, p):
    return [m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2] + m[i][3] for i in range(3)]


def animated_values(gltf, buffers, t):
    """{node: {path: value}} for every channel at time t (all animations)."""
    values = {}
    for animation in gltf.get("animations", []):
        for channel in animation["channels"]:
            sampler = animation["samplers"][channel["sampler"]]
            node, path = channel["target"]["node"], channel["target"]["path"]
            width = gltf_prepare.morph_target_count(gltf, node) if path == "weights" else 1
            times = [e[0] for e in gltf_prepare.read_accessor(gltf, buffers, sampler["input"])]
            output = gltf_prepare.read_accessor(gltf, buffers, sampler["output"])
            values.setdefault(node, {})[path] = gltf_prepare.evaluate(
                times, output, sampler.get("interpolation", "LINEAR"), path, t, width)
    return values


def rasterize(asset, frame, fps=24.0):
    """Coverage (0..1 per pixel) of every mesh through the asset's first camera at frame / fps."""
    gltf, buffers = gltf_prepare.load(asset)
    animated = animated_values(gltf, buffers, frame / fps)
    world = {}

    def visit(i, parent):
        world[i] = multiply(parent, local_matrix(gltf["nodes"][i], animated.get(i, {})))
        for c in gltf["nodes"][i].get("children", []):
            visit(c, world[i])
    identity = [[float(i == j) for j in range(4)] for i in range(4)]
    for root in gltf["scenes"][gltf.get("scene", 0)]["nodes"]:
        visit(root, identity)

    camera_node = gltf_prepare.find_camera_node(gltf)
    camera = gltf["cameras"][gltf["nodes"][camera_node]["camera"]]
    view = inverse_rigid(world[camera_node])

    def project(p):  # → pixel coordinates (x right, y down)
        x, y, z = transform(view, p)
        if camera["type"] == "perspective":
            half = math.tan(camera["perspective"]["yfov"] / 2)
            x, y = x / (-z * half), y / (-z * half)
        else:
            x, y = x / camera["orthographic"]["ymag"], y / camera["orthographic"]["ymag"]
        return WIDTH / 2 + x * HEIGHT / 2, HEIGHT / 2 - y * HEIGHT / 2

    covered = bytearray(WIDTH * HEIGHT * SUB * SUB)
    for i, node in enumerate(gltf["nodes"]):
        if "mesh" not in node or i not in world:
            continue
        mesh = gltf["meshes"][node["mesh"]]
        weights = animated.get(i, {}).get("weights", node.get("weights", mesh.get("weights", [])))
        for primitive in mesh["primitives"]:
            positions = [list(p) for p in gltf_prepare.read_accessor(gltf, buffers, primitive["attributes"]["POSITION"])]
            for w, target in zip(weights, primitive.get("targets", [])):
                for p, d in zip(positions, gltf_prepare.read_accessor(gltf, buffers, target["POSITION"])):
                    for k in range(3):
                        p[k] += w * d[k]
            # a skinned mesh: only its bind pose is drawn here (its node transform is ignored)
            matrix = identity if "skin" in node else world[i]
            screen = [project(transform(matrix, p)) for p in positions]
            indices = [e[0] for e in gltf_prepare.read_accessor(gltf, buffers, primitive["indices"])]
            for a, b, c in zip(indices[::3], indices[1::3], indices[2::3]):
                fill(covered, screen[int(a)], screen[int(b)], screen[int(c)])
    return [sum(covered[(y * WIDTH + x) * SUB * SUB:(y * WIDTH + x + 1) * SUB * SUB]) / (SUB * SUB)
            for y in range(HEIGHT) for x in range(WIDTH)]


def fill(covered, a, b, c):
    area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    if area == 0:
        return
    x0, x1 = max(0, int(min(a[0], b[0], c[0]))), min(WIDTH - 1, int(max(a[0], b[0], c[0])))
    y0, y1 = max(0, int(min(a[1], b[1], c[1]))), min(HEIGHT - 1, int(max(a[1], b[1], c[1])))
    for py in range(y0, y1 + 1):
        for px in range(x0, x1 + 1):
            for s in range(SUB * SUB):
                x, y = px + (s % SUB + 0.5) / SUB, py + (s // SUB + 0.5) / SUB
                e0 = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])
                e1 = (c[0] - b[0]) * (y - b[1]) - (c[1] - b[1]) * (x - b[0])
                e2 = (a[0] - c[0]) * (y - c[1]) - (a[1] - c[1]) * (x - c[0])
                if (e0 >= 0 and e1 >= 0 and e2 >= 0) or (e0 <= 0 and e1 <= 0 and e2 <= 0):
                    covered[(py * WIDTH + px) * SUB * SUB + s] = 1


def split_animation(source, target):
    """skin.glb with its one animation split into two, channel by channel (both play by default)."""
    gltf, buffers = gltf_prepare.load(source)
    (animation,) = gltf["animations"]
    halves = [animation["channels"][0::2], animation["channels"][1::2]]
    gltf["animations"] = [{"name": f"half_{k}", "samplers": animation["samplers"], "channels": channels}
                          for k, channels in enumerate(halves)]
    glb = gltf_prepare.prepare(gltf, buffers, [], gltf_prepare.find_camera_node(gltf), resample=False)
    with open(target, "wb") as f:
        f.write(glb)


def render(blender, asset, pattern, frames):
    command = [blender, "--python", os.path.join(HERE, "coverage_mask.py"), "--",
               asset, pattern, "--frames", ",".join(map(str, frames)), "--width", str(WIDTH), "--height", str(HEIGHT)]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        print(f"FAIL {os.path.basename(asset)}: coverage_mask.py exit {result.returncode}\n{result.stderr[-2000:]}")
        return False
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--keep", help="write the masks here instead of a temporary folder")
    args = parser.parse_args()
    blender = os.path.join(HERE, "blender.sh")
    if shutil.which("blender", path="/usr/sbin:/usr/bin:/sbin:/bin") is None:
        print("coverage_mask_selftest: SKIP: blender not found (scripts/setup.sh installs it)", file=sys.stderr)
        return 77
    # (asset, frames rendered, frames also rasterized here); skin 6 and 18 are for the split below
    cases = [("morph.gltf", [0, 12, 15], [0, 12, 15]), ("skin.glb", [0, 6, 18], [0])]  # morph 15: a weight > 1
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or tmp
        for asset, frames, rasterized in cases:
            path = os.path.join(ASSETS, asset)
            pattern = os.path.join(out, asset.split(".")[0] + ".####.png")
            if not render(blender, path, pattern, frames):
                failed = True
                continue
            for frame in rasterized:
                _, _, blender_alpha = iou_tool.read_alpha(pattern.replace("####", f"{frame:04d}"))
                value, area_blender, area_here = iou_tool.iou(blender_alpha, rasterize(path, frame), 0.5)
                ok = value >= 0.98 and area_here > 100
                failed |= not ok
                print(f"{'ok  ' if ok else 'FAIL'} {asset} frame {frame}: IoU {value:.4f} (Blender {area_blender} px, "
                      f"rasterized here {area_here} px)")

        split = os.path.join(out, "skin_split.glb")
        split_animation(os.path.join(ASSETS, "skin.glb"), split)
        frames = [6, 18]
        if render(blender, split, os.path.join(out, "skin_split.####.png"), frames):
            for frame in frames:
                _, _, whole = iou_tool.read_alpha(os.path.join(out, f"skin.{frame:04d}.png"))
                _, _, halves = iou_tool.read_alpha(os.path.join(out, f"skin_split.{frame:04d}.png"))
                value, area_whole, _ = iou_tool.iou(whole, halves, 0.5)
                ok = value >= 0.999 and area_whole > 100
                failed |= not ok
                print(f"{'ok  ' if ok else 'FAIL'} skin.glb frame {frame}, animation split in two: IoU {value:.4f} "
                      f"with the original ({area_whole} px)")
        else:
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
