#!/usr/bin/env python3
"""A .glb as a .gltf with its buffer in a .bin beside it and every image as a data: URI (the other
layouts pace retime must read and keep):  unpack_glb.py IN.glb OUT.gltf"""
import base64
import json
import os
import struct
import sys

raw = open(sys.argv[1], "rb").read()
json_length = struct.unpack("<I", raw[12:16])[0]
document = json.loads(raw[20:20 + json_length])
start = 20 + ((json_length + 3) & ~3)
binary = raw[start + 8:start + 8 + struct.unpack("<I", raw[start:start + 4])[0]]
for image in document.get("images", []):
    view = document["bufferViews"][image.pop("bufferView")]
    data = binary[view.get("byteOffset", 0):view.get("byteOffset", 0) + view["byteLength"]]
    image["uri"] = f"data:{image.pop('mimeType')};base64,{base64.b64encode(data).decode()}"
out = sys.argv[2]
name = os.path.splitext(os.path.basename(out))[0] + ".bin"
document["buffers"][0]["uri"] = name
open(os.path.join(os.path.dirname(out), name), "wb").write(binary)
open(out, "w").write(json.dumps(document))
