# How a Maya user's BVH import script reads a file, for tests: a re-implementation, without
# Maya, of mayaImporterBVH 1.0.1 (bvh_importer.py by Jeroen Hoolmans, the community script most
# Maya users run, and the model of its forks) run with its default settings:
#   python3 maya_script_bvh.py FILE.bvh EXPECTED.json
# EXPECTED.json: {"height": h, "joints": [{"name": n, "bone": b, "at": "head" | "tail"}, ...],
#                 "frames": {"<file frame>": [[x, y, z], ...]}}, positions in the file's units
#                 (Maya's centimetres). "at": "tail" marks a joint written as its parent's End Site.
# What the script does, line by line, and this reader with it:
#   - the first line must start with HIERARCHY; tabs become spaces; every test is a substring
#     test on the line ("JOINT" in line, "}" in line, ...), a ROOT line must start at column 0;
#   - each ROOT / JOINT becomes a Maya joint under the current selection with translate = OFFSET,
#     jointOrient 0 and the one rotation order of the dialog's menu (default xyz: R = Rz Ry Rx),
#     whatever order the file's CHANNELS list; its name must be a valid Maya name;
#   - an End Site's OFFSET is set as the translate of the joint that holds it (that joint
#     "exists" already): the last joint of each chain ends up at its End Site, not where the file
#     puts it. Those joints are reported, not compared (no file can avoid it);
#   - CHANNELS lines (split on single spaces) bind attributes in order: Xposition -> translateX,
#     Zrotation -> rotateZ, ...; position channels replace the OFFSET;
#   - after MOTION, each line without "Frame" is split on single spaces and all fields but the
#     last (it expects the newline there) are keyed in order, at frames 0, 1, 2, ... (the scene's
#     frame rate; Frame Time is ignored).
# Exits 1 when the script would fail or the joint positions differ from EXPECTED beyond 1e-4 of
# the height; prints "maya_script_bvh: ok {...}" with the worst difference otherwise.
import json
import math
import re
import sys

TRANSLATION = {"Xposition": "translateX", "Yposition": "translateY", "Zposition": "translateZ",
               "Xrotation": "rotateX", "Yrotation": "rotateY", "Zrotation": "rotateZ"}
MAYA_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


class ScriptError(Exception):
    pass


class Joint:
    def __init__(self, name, parent):
        self.name = name
        self.parent = parent
        self.path = (parent.path + "|" if parent else "") + name
        self.attrs = {a: 0.0 for a in TRANSLATION.values()}
        self.translate_sets = 0


class TinyDAG:
    def __init__(self, obj, parent=None):
        self.obj = obj
        self.parent = parent

    def full_path(self):
        return (self.parent.full_path() + "|" if self.parent else "") + self.obj


def read_like_the_script(path):
    nodes = {}  # full path -> Joint ("|" paths as Maya's, under the script's group)
    group = Joint("_mocap_grp", None)
    nodes[group.path] = group
    selection = group
    channels = []
    keys = []  # per data line, the values keyed on each channel
    safe_close = False
    motion = False
    with open(path) as f:
        if not next(f).startswith("HIERARCHY"):
            raise ScriptError("No valid .bvh file selected.")
        parent = TinyDAG(group.name, None)
        for number, line in enumerate(f, start=2):
            line = line.replace("\t", " ")
            if not motion:
                if line.startswith("ROOT"):
                    parent = TinyDAG(line[5:].rstrip(), parent)
                if "JOINT" in line:
                    parent = TinyDAG(line.split(" ")[-1].rstrip(), parent)
                if "End Site" in line:
                    safe_close = True
                if "}" in line:
                    if safe_close:
                        safe_close = False
                        continue
                    if parent is not None:
                        parent = parent.parent
                        if parent is not None:
                            selection = nodes.get(parent.full_path())
                            if selection is None:
                                raise ScriptError("line %d: select: no object %s" % (number, parent.full_path()))
                if "CHANNELS" in line:
                    chan = line.strip().split(" ")
                    for i in range(int(chan[1])):
                        if chan[2 + i] not in TRANSLATION:
                            raise ScriptError("line %d: KeyError %r" % (number, chan[2 + i]))
                        channels.append((parent.full_path(), TRANSLATION[chan[2 + i]]))
                if "OFFSET" in line:
                    offset = line.strip().split(" ")
                    try:
                        translate = [float(offset[1]), float(offset[2]), float(offset[3])]
                    except (IndexError, ValueError):
                        raise ScriptError("line %d: cannot read OFFSET %r" % (number, line.strip()))
                    existing = nodes.get(parent.full_path())
                    if existing is not None:  # "skip if exists": an End Site lands here
                        joint = existing
                    else:
                        name = str(parent.obj) + ("_tip" if safe_close else "")
                        if not MAYA_NAME.match(name):
                            raise ScriptError("line %d: Maya refuses the joint name %r" % (number, name))
                        joint = Joint(name, selection)
                        if joint.path != parent.full_path():
                            raise ScriptError("line %d: joint %s made at %s" % (number, parent.full_path(), joint.path))
                        nodes[joint.path] = joint
                        selection = joint
                    joint.attrs["translateX"], joint.attrs["translateY"], joint.attrs["translateZ"] = translate
                    joint.translate_sets += 1
                if "MOTION" in line:
                    motion = True
            elif "Frame" not in line:
                data = line.split(" ")
                if len(data) > 0 and data[0] == "":
                    data.pop(0)
                values = []
                for x in range(0, len(data) - 1):
                    if x >= len(channels):
                        raise ScriptError("line %d: IndexError: more values than channels" % number)
                    try:
                        values.append(float(data[x]))
                    except ValueError:
                        raise ScriptError("line %d: ValueError: float(%r)" % (number, data[x]))
                keys.append(values)
    for path, _ in channels:
        if path not in nodes:
            raise ScriptError("setKeyframe: no object %s" % path)
    return nodes, channels, keys


def rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def world_positions(nodes, order="xyz"):
    """Maya joint: world = parent world . T(translate) . R(rotate in `order`), jointOrient 0."""
    world = {}
    for path in sorted(nodes, key=lambda p: p.count("|")):
        joint = nodes[path]
        r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
        for axis in order:  # xyz: X first, so R = Rz . Ry . Rx
            r = matmul(rotation(axis, joint.attrs["rotate" + axis.upper()]), r)
        t = [joint.attrs["translate" + a] for a in "XYZ"]
        if joint.parent is None:
            world[path] = (r, t)
            continue
        pr, pt = world[joint.parent.path]
        p = apply(pr, t)
        world[path] = (matmul(pr, r), [pt[i] + p[i] for i in range(3)])
    return {path: w[1] for path, w in world.items()}


def main():
    args = sys.argv[1:]
    bvh_path, expected_path = args[0], args[1]
    with open(expected_path) as f:
        expected = json.load(f)
    try:
        nodes, channels, keys = read_like_the_script(bvh_path)
    except ScriptError as e:
        print("maya_script_bvh: the script fails: %s" % e)
        return 1
    by_name = {}
    for joint in nodes.values():
        by_name.setdefault(joint.name, []).append(joint)
    chain_ends = sorted(j.name for j in nodes.values() if j.translate_sets > 1)
    tolerance = 1e-4 * expected["height"]
    worst, checked, skipped = 0.0, 0, set()
    for frame, positions in expected["frames"].items():
        f = int(frame)
        if f >= len(keys):
            print("maya_script_bvh: frame %d missing: the file has %d data lines" % (f, len(keys)))
            return 1
        if len(keys[f]) != len(channels):
            print("maya_script_bvh: data line %d sets %d of %d channels" % (f, len(keys[f]), len(channels)))
            return 1
        for (path, attr), value in zip(channels, keys[f]):
            nodes[path].attrs[attr] = value
        world = world_positions(nodes)
        for joint, p in zip(expected["joints"], positions):
            if joint["at"] != "head" or joint["bone"] in chain_ends:
                skipped.add(joint["name"])
                continue
            found = by_name.get(joint["bone"], [])
            if len(found) != 1:
                print("maya_script_bvh: %d Maya joints named %s" % (len(found), joint["bone"]))
                return 1
            got = world[found[0].path]
            err = max(abs(got[i] - p[i]) for i in range(3))
            worst = max(worst, err)
            checked += 1
            if err > tolerance:
                print("maya_script_bvh: frame %s joint %s at %s, expected %s (error %g > %g)"
                      % (frame, joint["name"], got, p, err, tolerance))
                return 1
    ends = sum(1 for j in expected["joints"] if j["at"] == "tail")
    if len(chain_ends) > ends:
        print("maya_script_bvh: %d joints moved to an End Site, but the file has %d chain ends"
              % (len(chain_ends), ends))
        return 1
    print("maya_script_bvh: ok " + json.dumps({"joints": len(nodes) - 1, "checked": checked,
                                               "chain_ends_not_compared": chain_ends,
                                               "max_error": worst, "relative": worst / expected["height"]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
