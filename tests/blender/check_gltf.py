# Blender headless check of a Linea .glb export:
#   blender -b --factory-startup --python-exit-code 1 -P check_gltf.py -- FILE.glb EXPECTED.json
# EXPECTED.json as for check_fbx.py. glTF is Y up like us; Blender maps (x, y, z) to (x, -z, y).
# Key times are seconds: with the scene at the file's fps, our frame f is scene frame f.
import json
import sys

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Blender 3.4's glTF importer still uses numpy.bool, removed in numpy 1.24
import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, expected_path = args[0], args[1]
expected = json.load(open(expected_path))
scene = bpy.context.scene
scene.render.fps = int(round(expected["fps"]))
scene.render.fps_base = 1.0

bpy.ops.import_scene.gltf(filepath=path)
armatures = [o for o in scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    print("check_gltf: expected one armature, found %d" % len(armatures))
    sys.exit(1)
arm = armatures[0]
bones = arm.pose.bones
missing = [n for n in expected["joints"] if n not in bones]
if missing:
    print("check_gltf: joints missing from the armature: %s" % missing)
    sys.exit(1)
offset = int(expected.get("blender_frame_offset", 0))
tolerance = 1e-4 * expected["height"]
worst = 0.0
for frame, positions in expected["frames"].items():
    scene.frame_set(int(frame) + offset)
    bpy.context.view_layer.update()
    for name, p in zip(expected["joints"], positions):
        head = arm.matrix_world @ bones[name].head
        want = (p[0], -p[2], p[1])
        err = max(abs(head[i] - want[i]) for i in range(3))
        worst = max(worst, err)
        if err > tolerance:
            print("check_gltf: frame %s joint %s at %s, expected %s" % (frame, name, tuple(head), want))
            sys.exit(1)
skinned = [o for o in scene.objects if o.type == "MESH" and any(m.type == "ARMATURE" for m in o.modifiers)]
print("check_gltf: ok " + json.dumps({"bones": len(bones), "skinned_meshes": len(skinned), "max_error": worst}))
if expected.get("skinned", False) and not skinned:
    print("check_gltf: the mesh is not skinned to the armature")
    sys.exit(1)
