# Blender headless check of a Linea FBX export:
#   blender -b --factory-startup --python-exit-code 1 -P check_fbx.py -- FILE.fbx EXPECTED.json
# EXPECTED.json: {"height": h, "fps": f, "joints": [names], "frames": {"<frame>": [[x, y, z], ...]}}
# with our world joint positions (Y up). Blender's importer maps (x, y, z) to (x, -z, y) and shifts
# file frame 0 to scene frame 1 (its default animation offset). Exits 1 on any mismatch.
import json
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, expected_path = args[0], args[1]
expected = json.load(open(expected_path))

bpy.ops.import_scene.fbx(filepath=path)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    print("check_fbx: expected one armature, found %d" % len(armatures))
    sys.exit(1)
arm = armatures[0]
scene = bpy.context.scene
bones = arm.pose.bones
names = [b.name for b in bones]
missing = [n for n in expected["joints"] if n not in names]
if missing:
    print("check_fbx: joints missing from the armature: %s" % missing)
    sys.exit(1)

tolerance = 1e-4 * expected["height"]
worst = 0.0
for frame, positions in expected["frames"].items():
    scene.frame_set(int(frame) + 1)
    bpy.context.view_layer.update()
    for name, p in zip(expected["joints"], positions):
        head = arm.matrix_world @ bones[name].head
        want = (p[0], -p[2], p[1])
        err = max(abs(head[i] - want[i]) for i in range(3))
        worst = max(worst, err)
        if err > tolerance:
            print("check_fbx: frame %s joint %s at %s, expected %s" % (frame, name, tuple(head), want))
            sys.exit(1)

report = {"bones": len(names), "fps": scene.render.fps, "frame_end": scene.frame_end, "max_error": worst}
print("check_fbx: ok " + json.dumps(report))
if abs(scene.render.fps - round(expected["fps"])) > 0:
    print("check_fbx: scene fps %s, expected %s" % (scene.render.fps, expected["fps"]))
    sys.exit(1)
