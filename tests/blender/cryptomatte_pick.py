"""Blender's compositor picks one object's matte from an EXR with Cryptomatte: the Cryptomatte node
(CompositorNodeCryptomatteV2) reading the image, its matte written as a 32-bit EXR. Run by
tests/blender/blender.sh: --python cryptomatte_pick.py -- IN.exr NAME OUT.exr WIDTH HEIGHT [LAYER]
(LAYER: CryptoObject unless given, or CryptoMaterial)."""
import sys

import bpy

arguments = sys.argv[sys.argv.index("--") + 1:]
source, name, output = arguments[0], arguments[1], arguments[2]
width, height = int(arguments[3]), int(arguments[4])
layer = arguments[5] if len(arguments) > 5 else "CryptoObject"
scene = bpy.context.scene
scene.render.engine = "BLENDER_WORKBENCH"  # the 3D scene is not used: the cheapest engine
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
scene.use_nodes = True
tree = scene.node_tree
for node in list(tree.nodes):
    tree.nodes.remove(node)
crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
crypto.source = "IMAGE"
crypto.image = bpy.data.images.load(source)
crypto.layer_name = layer
crypto.matte_id = name
composite = tree.nodes.new("CompositorNodeComposite")
tree.links.new(crypto.outputs["Matte"], composite.inputs["Image"])
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.render.filepath = output
bpy.ops.render.render(write_still=True)
