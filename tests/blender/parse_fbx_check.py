# Structural check of a binary FBX with Blender's own parser (io_scene_fbx/parse_fbx.py), under
# plain python3, without Blender:  python3 parse_fbx_check.py ADDON_DIR FILE.fbx
# Prints the top-level sections and object counts; exits 1 when the parser rejects the file.
import collections
import sys
import types

addon_dir, path = sys.argv[1], sys.argv[2]
package = types.ModuleType("fbxaddon")  # the add-on's __init__ needs bpy; load its modules bare
package.__path__ = [addon_dir]
sys.modules["fbxaddon"] = package
from fbxaddon import parse_fbx  # noqa: E402

root, version = parse_fbx.parse(path)
top = [e.id.decode() for e in root.elems]
objects = next(e for e in root.elems if e.id == b"Objects")
counts = collections.Counter(e.id.decode() for e in objects.elems)
print("version", version)
print("top", " ".join(top))
for name, count in sorted(counts.items()):
    print("objects", name, count)
required = ["FBXHeaderExtension", "GlobalSettings", "Documents", "References", "Definitions", "Objects",
            "Connections", "Takes"]
missing = [r for r in required if r not in top]
if missing:
    print("missing sections:", missing)
    sys.exit(1)
