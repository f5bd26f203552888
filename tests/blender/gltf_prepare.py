"""Reads a glTF 2.0 asset (.glb, .gltf with external or data: buffers) and rewrites it as one GLB
for Blender's importer, the way coverage_mask.py needs it. Plain Python (runs inside Blender and
under python3), standard library only.

What it changes, and why:
- Samplers Blender 3.4 imports inexactly are replaced by LINEAR samplers keyed at the frames to be
  rendered, with values evaluated by the glTF 2.0 rules (`evaluate` below): CUBICSPLINE (the
  importer drops the tangents and uses automatic Bézier handles) and LINEAR rotations (the importer
  interpolates quaternion components, not a slerp). STEP and LINEAR translation/scale/weights are
  left to Blender. At the rendered frames the result is then exact.
- Animations are renamed `coverage_anim_<index>` so their NLA tracks can be found.
- The camera node to render through is renamed `coverage_camera`.
- Images and texture references are dropped (coverage needs geometry only; Node cannot decode
  images either, and external image paths would break in a temporary file).
"""
import base64
import json
import math
import os
import struct

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
FORMATS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
NORMALIZE = {5120: lambda v: max(v / 127.0, -1.0), 5121: lambda v: v / 255.0,
             5122: lambda v: max(v / 32767.0, -1.0), 5123: lambda v: v / 65535.0}
CAMERA_NODE_NAME = "coverage_camera"


class AssetError(Exception):
    pass


def align4(n):
    return (n + 3) & ~3


def load(path):
    """(json, [bytes of each buffer])"""
    with open(path, "rb") as f:
        data = f.read()
    bin_chunk = None
    if data[:4] == b"glTF":
        json_length = struct.unpack_from("<I", data, 12)[0]
        gltf = json.loads(data[20:20 + json_length].decode("utf-8"))
        at = 20 + align4(json_length)
        if at + 8 <= len(data) and struct.unpack_from("<I", data, at + 4)[0] == 0x004E4942:
            bin_chunk = data[at + 8:at + 8 + struct.unpack_from("<I", data, at)[0]]
    else:
        gltf = json.loads(data.decode("utf-8"))
    buffers = []
    for i, buffer in enumerate(gltf.get("buffers", [])):
        uri = buffer.get("uri")
        if uri is None:
            if bin_chunk is None:
                raise AssetError(f"{path}: /buffers/{i}: no uri and no GLB binary chunk")
            buffers.append(bin_chunk)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            from urllib.parse import unquote
            with open(os.path.join(os.path.dirname(path), unquote(uri)), "rb") as f:
                buffers.append(f.read())
    return gltf, buffers


def read_accessor(gltf, buffers, index):
    """Elements of accessor `index` as a list of tuples of floats (normalized, sparse applied)."""
    accessor = gltf["accessors"][index]
    n, count, ctype = COMPONENTS[accessor["type"]], accessor["count"], accessor["componentType"]
    fmt, size = FORMATS[ctype], struct.calcsize(FORMATS[ctype])
    values = [[0.0] * n for _ in range(count)]
    if "bufferView" in accessor:
        view = gltf["bufferViews"][accessor["bufferView"]]
        data = buffers[view["buffer"]]
        start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        stride = view.get("byteStride", n * size)
        for i in range(count):
            values[i] = list(struct.unpack_from("<" + fmt * n, data, start + i * stride))
    sparse = accessor.get("sparse")
    if sparse:
        def packed(part, fmt_one, width):
            view = gltf["bufferViews"][part["bufferView"]]
            at = view.get("byteOffset", 0) + part.get("byteOffset", 0)
            return struct.unpack_from("<" + fmt_one * (sparse["count"] * width), buffers[view["buffer"]], at)
        indices = packed(sparse["indices"], FORMATS[sparse["indices"]["componentType"]], 1)
        flat = packed(sparse["values"], fmt, n)
        for k, i in enumerate(indices):
            values[i] = list(flat[k * n:(k + 1) * n])
    if accessor.get("normalized"):
        values = [[NORMALIZE[ctype](v) for v in e] for e in values]
    return [tuple(float(v) for v in e) for e in values]


# ---- glTF 2.0 animation sampling ----
def _slerp(a, b, s):
    dot = sum(x * y for x, y in zip(a, b))
    if dot < 0:  # the shorter arc
        b, dot = [-x for x in b], -dot
    if dot > 0.9995:
        q = [x + s * (y - x) for x, y in zip(a, b)]
    else:
        theta = math.acos(min(1.0, dot))
        wa, wb = math.sin((1 - s) * theta) / math.sin(theta), math.sin(s * theta) / math.sin(theta)
        q = [wa * x + wb * y for x, y in zip(a, b)]
    norm = math.sqrt(sum(x * x for x in q))
    return [x / norm for x in q]


def evaluate(times, values, interpolation, path, t, width):
    """The sampler's value at time t (seconds), by the glTF 2.0 rules. values: output elements
    (tuples); for CUBICSPLINE [in, value, out] per key; for weights `width` scalars per key."""
    def key(k, part=1):  # part: 0 in-tangent, 1 value, 2 out-tangent (CUBICSPLINE)
        per = 3 if interpolation == "CUBICSPLINE" else 1
        base = (k * per + (part if per == 3 else 0)) * width
        return [c for e in values[base:base + width] for c in e]
    last = len(times) - 1
    if t <= times[0]:
        return key(0)
    if t >= times[last]:
        return key(last)
    k = max(i for i in range(last) if times[i] <= t)
    if interpolation == "STEP" or t == times[k]:
        return key(k)
    dt = times[k + 1] - times[k]
    s = (t - times[k]) / dt
    if interpolation == "LINEAR":
        a, b = key(k), key(k + 1)
        if path == "rotation":
            return _slerp(a, b, s)
        return [x + s * (y - x) for x, y in zip(a, b)]
    p0, m0, p1, m1 = key(k), key(k, 2), key(k + 1), key(k + 1, 0)
    h = (2 * s ** 3 - 3 * s ** 2 + 1, s ** 3 - 2 * s ** 2 + s, -2 * s ** 3 + 3 * s ** 2, s ** 3 - s ** 2)
    v = [h[0] * a + h[1] * dt * b + h[2] * c + h[3] * dt * d for a, b, c, d in zip(p0, m0, p1, m1)]
    if path == "rotation":
        norm = math.sqrt(sum(x * x for x in v))
        v = [x / norm for x in v]
    return v


def morph_target_count(gltf, node_index):
    mesh = gltf["meshes"][gltf["nodes"][node_index]["mesh"]]
    return len(mesh["primitives"][0].get("targets", []))


def node_names(gltf):
    """pace's names: the node name if unique and not empty, else name#index."""
    names = [n.get("name", "") for n in gltf.get("nodes", [])]
    return [n if n and names.count(n) == 1 else f"{n}#{i}" for i, n in enumerate(names)]


def scene_order(gltf):
    """Node indices of the default scene (else scene 0), depth first."""
    scenes = gltf.get("scenes", [])
    roots = scenes[gltf.get("scene", 0)].get("nodes", []) if scenes else []
    order = []

    def visit(i):
        order.append(i)
        for c in gltf["nodes"][i].get("children", []):
            visit(c)
    for r in roots:
        visit(r)
    return order


def find_camera_node(gltf, name=None):
    """The first camera node met depth first in the default scene, or the node (name as pace names
    nodes) / camera (its `name`) called `name`."""
    order = scene_order(gltf)
    cameras = [i for i in order if "camera" in gltf["nodes"][i]]
    if name is None:
        if not cameras:
            raise AssetError("the asset has no camera node in its default scene: pass --camera")
        return cameras[0]
    names = node_names(gltf)
    for i in cameras:
        if names[i] == name:
            return i
    for i in cameras:
        if gltf["cameras"][gltf["nodes"][i]["camera"]].get("name") == name:
            return i
    raise AssetError(f"no camera node or camera named {name!r}")


def prepare(gltf, buffers, times, camera_node, resample=True):
    """Rewrites gltf (in place) as described in the module docstring; returns the GLB bytes."""
    blob = bytearray()
    offsets = []
    for data in buffers:
        offsets.append(len(blob))
        blob += data + b"\0" * (align4(len(data)) - len(data))
    for view in gltf.get("bufferViews", []):
        view["byteOffset"] = view.get("byteOffset", 0) + offsets[view["buffer"]]
        view["buffer"] = 0
    merged = [bytes(blob)]  # the views now point into this

    def append_accessor(floats, type_name):
        at = len(blob)
        blob.extend(struct.pack("<" + "f" * len(floats), *floats))
        blob.extend(b"\0" * (align4(len(blob)) - len(blob)))
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": at, "byteLength": 4 * len(floats)})
        accessor = {"bufferView": len(gltf["bufferViews"]) - 1, "componentType": 5126,
                    "count": len(floats) // COMPONENTS[type_name], "type": type_name}
        if type_name == "SCALAR" and len(floats) == accessor["count"]:
            accessor["min"], accessor["max"] = [min(floats)], [max(floats)]
        gltf["accessors"].append(accessor)
        return len(gltf["accessors"]) - 1

    key_times = [struct.unpack("<f", struct.pack("<f", t))[0] for t in sorted(set(times))]
    for a, animation in enumerate(gltf.get("animations", [])):
        animation["name"] = f"coverage_anim_{a}"
        if not resample:
            continue
        for channel in animation["channels"]:
            sampler = animation["samplers"][channel["sampler"]]
            path = channel["target"]["path"]
            interpolation = sampler.get("interpolation", "LINEAR")
            if interpolation == "STEP" or (interpolation == "LINEAR" and path != "rotation"):
                continue
            width = morph_target_count(gltf, channel["target"]["node"]) if path == "weights" else 1
            input_times = [e[0] for e in read_accessor(gltf, merged, sampler["input"])]
            output = read_accessor(gltf, merged, sampler["output"])
            samples = [c for t in key_times for c in evaluate(input_times, output, interpolation, path, t, width)]
            type_name = {"translation": "VEC3", "scale": "VEC3", "rotation": "VEC4", "weights": "SCALAR"}[path]
            # a sampler of its own: others may share the original
            animation["samplers"].append({"input": append_accessor(key_times, "SCALAR"), "interpolation": "LINEAR",
                                          "output": append_accessor(samples, type_name)})
            channel["sampler"] = len(animation["samplers"]) - 1

    gltf["nodes"][camera_node]["name"] = CAMERA_NODE_NAME
    for other, node in enumerate(gltf["nodes"]):
        if other != camera_node and node.get("name") == CAMERA_NODE_NAME:
            node["name"] = CAMERA_NODE_NAME + "_"
    gltf.pop("images", None)
    gltf.pop("textures", None)
    gltf.pop("samplers", None)
    for material in gltf.get("materials", []):
        _drop_textures(material)
    gltf["buffers"] = [{"byteLength": len(blob)}]

    text = json.dumps(gltf).encode("utf-8")
    text += b" " * (align4(len(text)) - len(text))
    return (struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + 8 + len(blob)) +
            struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(blob), 0x004E4942) + bytes(blob))


def _drop_textures(value):
    if isinstance(value, dict):
        for k in [k for k in value if k.endswith("Texture")]:
            del value[k]
        for v in value.values():
            _drop_textures(v)
