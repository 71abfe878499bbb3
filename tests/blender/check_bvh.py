# Blender headless check of a Linea BVH export:
#   blender -b --factory-startup --python-exit-code 1 -P check_bvh.py -- FILE.bvh EXPECTED.json
# EXPECTED.json: {"height": h, "joints": [{"name": n, "bone": b, "at": "head" | "tail"}, ...],
#                 "frames": {"<file frame>": [[x, y, z], ...]}, "import_scale": s} with the world joint
#                 positions Blender should show (Y up) when it imports with Scale = s (default 1: a
#                 file in cm is imported at 0.01 to give metres, as a Blender user sets it).
# A joint is the head of its bone; a leaf we write as an End Site is the tail of its parent's bone.
# Blender maps BVH (x, y, z) to (x, -z, y) and file frame 0 to scene frame 1. Exits 1 on any
# mismatch beyond 1e-4 of the height.
import builtins
import json
import sys

import bpy
import io_anim_bvh.import_bvh as ib

# Debian's Blender 3.4 importer opens files with mode 'rU', which Python 3.11 rejects.
ib.open = lambda f, m="r", *a, **k: builtins.open(f, m.replace("U", ""), *a, **k)

args = sys.argv[sys.argv.index("--") + 1:]
path, expected_path = args[0], args[1]
with open(expected_path) as f:
    expected = json.load(f)

result = bpy.ops.import_anim.bvh(filepath=path, rotate_mode="NATIVE", use_fps_scale=False,
                                 global_scale=expected.get("import_scale", 1.0),
                                 frame_start=1, update_scene_fps=True, update_scene_duration=True)
if "FINISHED" not in result:
    print("check_bvh: import failed: %s" % result)
    sys.exit(1)
armatures = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    print("check_bvh: expected one armature, found %d" % len(armatures))
    sys.exit(1)
arm = armatures[0]
scene = bpy.context.scene
bones = arm.pose.bones
names = [b.name for b in bones]
missing = sorted({j["bone"] for j in expected["joints"] if j["bone"] not in names})
if missing:
    print("check_bvh: bones missing from the armature: %s" % missing)
    sys.exit(1)

tolerance = 1e-4 * expected["height"]
worst = 0.0
checked = 0
for frame, positions in expected["frames"].items():
    scene.frame_set(int(frame) + 1)
    bpy.context.view_layer.update()
    for joint, p in zip(expected["joints"], positions):
        bone = bones[joint["bone"]]
        got = arm.matrix_world @ (bone.head if joint["at"] == "head" else bone.tail)
        want = (p[0], -p[2], p[1])
        err = max(abs(got[i] - want[i]) for i in range(3))
        worst = max(worst, err)
        checked += 1
        if err > tolerance:
            print("check_bvh: frame %s joint %s at %s, expected %s (error %g > %g)"
                  % (frame, joint["name"], tuple(got), want, err, tolerance))
            sys.exit(1)

print("check_bvh: ok " + json.dumps({"bones": len(names), "checked": checked, "fps": scene.render.fps,
                                     "frame_end": scene.frame_end, "max_error": worst}))
