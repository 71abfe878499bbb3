# Makes rigs nobody here drew, with Blender's own Rigify add-on, as a Blender user would:
#   blender -b --factory-startup --python-exit-code 1 -P make_rigs.py -- OUTDIR [NAME ...]
# For each metarig (Add > Armature > Human, Basic Human, Animals): a fresh empty scene, the
# metarig, a body of one capped cylinder per deforming bone parented to it with automatic
# weights, then File > Export > FBX and glTF 2.0 with every option at its default. Writes
# OUTDIR/rigify_<name>.fbx and .glb for the humans, .glb for the animals (issue 26's zoo,
# issue 30's animals). Nothing is random: the same script writes the same .glb files; the FBX
# exporter stamps its creation time, and makes its object ids from Python's hash() of names,
# which is salted per process unless PYTHONHASHSEED is set (make_rigs.cmake sets it to 0).
# Prints one "make_rigs: ..." line a rig.
import math
import os
import sys
import time

import numpy

if "bool" not in vars(numpy):
    numpy.bool = bool  # Blender 3.4's glTF add-on still uses numpy.bool, removed in numpy 1.24
import addon_utils
import bmesh
import bpy
from mathutils import Vector

# name, the metarig's add operator (rigify/metarig_menu.py makes one per metarig module), formats
RIGS = [
    ("human", "armature_human_metarig_add", ("fbx", "glb")),
    ("basic_human", "armature_basic_human_metarig_add", ("fbx", "glb")),
    ("wolf", "armature_wolf_metarig_add", ("glb",)),
    ("cat", "armature_cat_metarig_add", ("glb",)),
    ("horse", "armature_horse_metarig_add", ("glb",)),
]
SIDES = 8     # around each cylinder
SEGMENTS = 4  # along it: rings at the ends and between, so a bend at a joint bends the skin


def fresh_scene():
    """An empty scene: what the one before left (or the start-up cube, camera, light) removed."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for blocks in (bpy.data.meshes, bpy.data.armatures, bpy.data.cameras, bpy.data.lights,
                   bpy.data.materials):
        for block in list(blocks):
            blocks.remove(block)


def add_cylinder(bm, group, head, tail, x_axis, z_axis, radius, deform):
    """A capped cylinder from head to tail; its vertices go to vertex group `group`."""
    rings = []
    for s in range(SEGMENTS + 1):
        centre = head.lerp(tail, s / SEGMENTS)
        ring = []
        for k in range(SIDES):
            a = 2.0 * math.pi * k / SIDES
            v = bm.verts.new(centre + radius * (math.cos(a) * x_axis + math.sin(a) * z_axis))
            v[deform][group] = 1.0
            ring.append(v)
        rings.append(ring)
    for lower, upper in zip(rings, rings[1:]):
        for k in range(SIDES):
            n = (k + 1) % SIDES
            bm.faces.new((lower[k], lower[n], upper[n], upper[k]))
    bm.faces.new(tuple(reversed(rings[0])))
    bm.faces.new(tuple(rings[-1]))


def make_body(rig):
    """One mesh, one cylinder a deforming bone, radius a fifth of the bone (0.4 to 6 cm)."""
    bones = [b for b in rig.data.bones if b.use_deform]
    mesh = bpy.data.meshes.new("body")
    body = bpy.data.objects.new("body", mesh)
    bpy.context.scene.collection.objects.link(body)
    bm = bmesh.new()
    deform = bm.verts.layers.deform.verify()
    for i, bone in enumerate(bones):
        body.vertex_groups.new(name=bone.name)
        m = rig.matrix_world @ bone.matrix_local
        x_axis = m.to_3x3() @ Vector((1, 0, 0))
        z_axis = m.to_3x3() @ Vector((0, 0, 1))
        head = rig.matrix_world @ bone.head_local
        tail = rig.matrix_world @ bone.tail_local
        radius = min(max(0.2 * bone.length, 0.004), 0.06)
        add_cylinder(bm, i, head, tail, x_axis.normalized(), z_axis.normalized(), radius, deform)
    bm.normal_update()
    bm.to_mesh(mesh)
    bm.free()
    # Shade Smooth, as a body is: one normal a vertex, so the exporters do not split them by face.
    mesh.polygons.foreach_set("use_smooth", [True] * len(mesh.polygons))
    return body, len(bones)


def skin(rig, body):
    """Parent with automatic weights (Ctrl+P > With Automatic Weights)."""
    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.ops.object.select_all(action="DESELECT")
    body.select_set(True)
    rig.select_set(True)
    bpy.context.view_layer.objects.active = rig
    # Heat weighting of a cylinder the bone's own heat misses leaves it bare; the group
    # weights written with the mesh are kept where it gives nothing (below).
    bpy.ops.object.parent_set(type="ARMATURE_AUTO")
    bare = [v.index for v in body.data.vertices if not any(g.weight > 0 for g in v.groups)]
    return len(body.data.vertices), bare


def export(rig_name, formats, outdir):
    written = []
    for fmt in formats:
        path = os.path.join(outdir, "rigify_%s.%s" % (rig_name, fmt))
        if fmt == "fbx":
            bpy.ops.export_scene.fbx(filepath=path)
        else:
            bpy.ops.export_scene.gltf(filepath=path)
        written.append(path)
    return written


def make_rig(name, operator, formats, outdir):
    start = time.monotonic()
    fresh_scene()
    getattr(bpy.ops.object, operator)()
    rig = bpy.context.active_object
    bpy.ops.object.mode_set(mode="OBJECT")
    body, deforming = make_body(rig)
    vertices, bare = skin(rig, body)
    if bare:
        # Heat weighting found no bone for these: keep their own cylinder's weight as added.
        print("make_rigs: %s: %d vertices kept their own bone's weight" % (name, len(bare)))
    corners = [body.matrix_world @ Vector(c) for c in body.bound_box]
    low = min(c.z for c in corners)
    high = max(c.z for c in corners)
    written = export(name, formats, outdir)
    print("make_rigs: %s: %d bones (%d deforming), %d vertices, body z %.4f to %.4f m, %.1f s: %s"
          % (name, len(rig.data.bones), deforming, vertices, low, high, time.monotonic() - start,
             " ".join(os.path.basename(p) for p in written)))


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if not args:
        print("usage: blender -b --factory-startup -P make_rigs.py -- OUTDIR [NAME ...]")
        sys.exit(2)
    outdir, wanted = args[0], set(args[1:])
    os.makedirs(outdir, exist_ok=True)
    # Enabled once: enabling it again in the same session fails to register its classes.
    addon_utils.enable("rigify", default_set=True, persistent=True)
    for name, operator, formats in RIGS:
        if not wanted or name in wanted:
            make_rig(name, operator, formats, outdir)
    print("make_rigs: ok")


main()
