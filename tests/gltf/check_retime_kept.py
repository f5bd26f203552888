#!/usr/bin/env python3
"""What `pace retime` must keep: everything in the glTF JSON but the animation samplers it rewrote
and the accessors, buffer views and buffers holding them; and the bytes of every image and of every
accessor that anything other than an animation sampler uses (meshes, skins, sparse data).

    check_retime_kept.py ORIGINAL RETIMED      (.glb or .gltf; buffers in the file, a .bin beside it
                                                or data: URIs)
Exit 0 when kept, 1 with each difference listed.
"""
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
    original_path, retimed_path = sys.argv[1:3]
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
    animations_a, animations_b = original.get("animations", []), retimed.get("animations", [])
    if len(animations_a) != len(animations_b):
        differences.append("the number of animations differs")
    for n, (a, b) in enumerate(zip(animations_a, animations_b)):
        if a.get("name") != b.get("name") or [c["target"] for c in a["channels"]] != [c["target"] for c in b["channels"]]:
            differences.append(f"/animations/{n}: names or channel targets differ")
    for line in differences:
        print(f"check_retime_kept: {retimed_path}: {line}")
    if not differences:
        print(f"check_retime_kept: {retimed_path} keeps what {original_path} holds "
              f"({len(used)} accessors, {len(original.get('images', []))} images)")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
