#!/usr/bin/env python3
"""A .glb as a .gltf with its buffer in a .bin beside it and every image as a data: URI (the other
layouts pace retime must read and keep):  unpack_glb.py IN.glb OUT.gltf"""
import base64
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_retime_kept import load, view_bytes  # noqa: E402  (the GLB reader the checks use)

document, buffers = load(sys.argv[1])
for image in document.get("images", []):
    data = view_bytes(document, buffers, image.pop("bufferView"))
    image["uri"] = f"data:{image.pop('mimeType')};base64,{base64.b64encode(data).decode()}"
out = sys.argv[2]
name = os.path.splitext(os.path.basename(out))[0] + ".bin"
document["buffers"][0]["uri"] = name
open(os.path.join(os.path.dirname(out), name), "wb").write(buffers[0])
open(out, "w").write(json.dumps(document))
