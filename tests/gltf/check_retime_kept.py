#!/usr/bin/env python3
"""What `pace retime` must keep: everything in the glTF JSON but the animation samplers it rewrote
and the accessors, buffer views and buffers holding them; the bytes of every image and of every
accessor that anything other than an animation sampler uses (meshes, skins, sparse data); and, for
every channel that does not target a retimed node, its sampler as it was: interpolation, and the
elements of its input and output accessors byte for byte (a sampler or time accessor shared with a
retimed channel included).

    check_retime_kept.py ORIGINAL RETIMED --node NAME [--with-children]
        (.glb or .gltf; buffers in the file, a .bin beside it or data: URIs; NAME the node retimed,
        with its descendants when --with-children)
Exit 0 when kept, 1 with each difference listed.
"""
import argparse
import base64
import json
import os
import struct
import sys


def load(path):
    raw = open(path, "rb").read()
    bin_chunk = None
    if raw[:4] == b"glTF":
        json_length = struct.unpack("<I", raw[12:16])[0]
        document = json.loads(raw[20:20 + json_length])
        start = 20 + ((json_length + 3) & ~3)
        if start + 8 <= len(raw):
            bin_chunk = raw[start + 8:start + 8 + struct.unpack("<I", raw[start:start + 4])[0]]
    else:
        document = json.loads(raw)
    buffers = []
    for buffer in document.get("buffers", []):
        uri = buffer.get("uri")
        if uri is None:
            buffers.append(bin_chunk)
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[1]))
        else:
            buffers.append(open(os.path.join(os.path.dirname(path), uri), "rb").read())
    return document, buffers


def view_bytes(document, buffers, index):
    view = document["bufferViews"][index]
    start = view.get("byteOffset", 0)
    return buffers[view["buffer"]][start:start + view["byteLength"]]


def accessor_bytes(document, buffers, index):
    """The accessor's bufferView bytes from its offset, and its sparse parts: what defines its data."""
    accessor = document["accessors"][index]
    parts = [{k: v for k, v in accessor.items() if k not in ("bufferView", "byteOffset", "sparse")}]
    if "bufferView" in accessor:
        parts.append(view_bytes(document, buffers, accessor["bufferView"])[accessor.get("byteOffset", 0):])
    sparse = accessor.get("sparse")
    if sparse:
        for part in (sparse["indices"], sparse["values"]):
            parts.append(view_bytes(document, buffers, part["bufferView"])[part.get("byteOffset", 0):])
    return parts


COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
ROWS_COLUMNS = {"SCALAR": (1, 1), "VEC2": (2, 1), "VEC3": (3, 1), "VEC4": (4, 1), "MAT2": (2, 2), "MAT3": (3, 3),
                "MAT4": (4, 4)}


def accessor_elements(document, buffers, index):
    """The accessor's type and count, and its elements' bytes packed (byteStride undone, sparse
    substitutions applied, zeros without a bufferView): what a reader sees, however it is stored."""
    accessor = document["accessors"][index]
    size = COMPONENT_BYTES[accessor["componentType"]]
    rows, columns = ROWS_COLUMNS[accessor["type"]]
    column = rows * size if columns == 1 else (rows * size + 3) // 4 * 4  # matrix columns: 4-byte aligned
    element = column * columns
    count = accessor["count"]
    packed = bytearray(count * element)
    if "bufferView" in accessor:
        view = document["bufferViews"][accessor["bufferView"]]
        data = view_bytes(document, buffers, accessor["bufferView"])
        stride = view.get("byteStride", element)
        offset = accessor.get("byteOffset", 0)
        for i in range(count):
            packed[i * element:(i + 1) * element] = data[offset + i * stride:offset + i * stride + element]
    sparse = accessor.get("sparse")
    if sparse:
        indices = sparse["indices"]
        index_size = COMPONENT_BYTES[indices["componentType"]]
        index_data = view_bytes(document, buffers, indices["bufferView"])[indices.get("byteOffset", 0):]
        values = view_bytes(document, buffers, sparse["values"]["bufferView"])[sparse["values"].get("byteOffset", 0):]
        for k in range(sparse["count"]):
            i = int.from_bytes(index_data[k * index_size:(k + 1) * index_size], "little")
            packed[i * element:(i + 1) * element] = values[k * element:(k + 1) * element]
    described = {k: accessor.get(k) for k in ("type", "componentType", "normalized", "count", "min", "max")}
    return described, bytes(packed)


def retimed_nodes(document, name, with_children):
    nodes = document.get("nodes", [])
    found = [i for i, node in enumerate(nodes) if node.get("name") == name]
    if len(found) != 1:
        sys.exit(f"check_retime_kept: expected one node named {name!r} in the original, found {len(found)}")
    targets, stack = set(found), list(found)
    while with_children and stack:
        for child in nodes[stack.pop()].get("children", []):
            targets.add(child)
            stack.append(child)
    return targets


def image_bytes(document, buffers, path, index):
    image = document["images"][index]
    if "bufferView" in image:
        return view_bytes(document, buffers, image["bufferView"])
    uri = image["uri"]
    if uri.startswith("data:"):
        return base64.b64decode(uri.split(",", 1)[1])
    return open(os.path.join(os.path.dirname(path), uri), "rb").read()


def used_accessors(document):
    """Accessors used by anything but animation samplers, with where."""
    used = {}
    for m, mesh in enumerate(document.get("meshes", [])):
        for p, primitive in enumerate(mesh["primitives"]):
            for name, a in primitive.get("attributes", {}).items():
                used[a] = f"/meshes/{m}/primitives/{p}/attributes/{name}"
            if "indices" in primitive:
                used[primitive["indices"]] = f"/meshes/{m}/primitives/{p}/indices"
            for t, target in enumerate(primitive.get("targets", [])):
                for name, a in target.items():
                    used[a] = f"/meshes/{m}/primitives/{p}/targets/{t}/{name}"
    for s, skin in enumerate(document.get("skins", [])):
        if "inverseBindMatrices" in skin:
            used[skin["inverseBindMatrices"]] = f"/skins/{s}/inverseBindMatrices"
    return used


def with_defaults(document):
    """Writers may spell out a default (tinygltf writes a primitive's mode 4, TRIANGLES): the same file."""
    for mesh in document.get("meshes", []):
        for primitive in mesh["primitives"]:
            primitive.setdefault("mode", 4)
    return document


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("original")
    parser.add_argument("retimed")
    parser.add_argument("--node", required=True)
    parser.add_argument("--with-children", action="store_true")
    args = parser.parse_args()
    original_path, retimed_path = args.original, args.retimed
    original, original_buffers = load(original_path)
    retimed, retimed_buffers = load(retimed_path)
    with_defaults(original)
    with_defaults(retimed)
    differences = []
    # Images move into buffer views (the output is one file): their JSON is compared without where.
    where = ("uri", "bufferView", "mimeType")
    for key in sorted(set(original) | set(retimed)):
        if key in ("accessors", "bufferViews", "buffers", "animations"):
            continue
        a, b = original.get(key), retimed.get(key)
        if key == "images":
            a = [{k: v for k, v in i.items() if k not in where} for i in a]
            b = [{k: v for k, v in i.items() if k not in where} for i in b]
        if a != b:
            differences.append(f"/{key} differs")
    for i in range(len(original.get("images", []))):
        if image_bytes(original, original_buffers, original_path, i) != image_bytes(retimed, retimed_buffers,
                                                                                   retimed_path, i):
            differences.append(f"/images/{i}: the image's bytes differ")
    used = used_accessors(original)
    if used != used_accessors(retimed):
        differences.append("meshes or skins use other accessors")
    for a, place in sorted(used.items()):
        if accessor_bytes(original, original_buffers, a) != accessor_bytes(retimed, retimed_buffers, a):
            differences.append(f"/accessors/{a} ({place}): its data differ")
    targets = retimed_nodes(original, args.node, args.with_children)
    kept_channels = 0
    animations_a, animations_b = original.get("animations", []), retimed.get("animations", [])
    if len(animations_a) != len(animations_b):
        differences.append("the number of animations differs")
    for n, (a, b) in enumerate(zip(animations_a, animations_b)):
        if a.get("name") != b.get("name") or [c["target"] for c in a["channels"]] != [c["target"] for c in b["channels"]]:
            differences.append(f"/animations/{n}: names or channel targets differ")
            continue
        for c, (channel_a, channel_b) in enumerate(zip(a["channels"], b["channels"])):
            if channel_a["target"].get("node") in targets:
                continue
            sampler_a, sampler_b = a["samplers"][channel_a["sampler"]], b["samplers"][channel_b["sampler"]]
            place = f"/animations/{n}/channels/{c} (node {channel_a['target'].get('node')} {channel_a['target']['path']})"
            if sampler_a.get("interpolation", "LINEAR") != sampler_b.get("interpolation", "LINEAR"):
                differences.append(f"{place}: its sampler's interpolation differs")
            for part in ("input", "output"):
                if accessor_elements(original, original_buffers, sampler_a[part]) != accessor_elements(
                        retimed, retimed_buffers, sampler_b[part]):
                    differences.append(f"{place}: its sampler's {part} differs")
            kept_channels += 1
    for line in differences:
        print(f"check_retime_kept: {retimed_path}: {line}")
    if not differences:
        print(f"check_retime_kept: {retimed_path} keeps what {original_path} holds "
              f"({len(used)} accessors, {len(original.get('images', []))} images, the samplers of {kept_channels} "
              f"channels of other nodes)")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
