#!/usr/bin/env python3
"""Writes jump-strokes.linea: the example jump as lines of action drawn from the side.

Each keyframe holds a head-to-right-foot line of action and a secondary stroke for the left
leg, quadratic curves in the character's side plane projected to pixels as docs/conventions.md
defines it. `linea-cli solve` then poses every keyframe from its strokes, exactly as drawing
them in the app would:

    python3 resources/examples/make_jump.py > /tmp/jump-strokes.linea
    build/app/linea-cli solve /tmp/jump-strokes.linea -o resources/examples/jump.linea
"""
import json
import math

EYE, TARGET, UP, FOV, VIEW = (4.0, 1.0, 0.0), (0.0, 1.0, 0.0), (0.0, 1.0, 0.0), 40.0, (1280, 720)

# (frame, head, bend, foot): points (z, y) in metres in the side plane; z is where the character faces.
KEYS = [
    (0, (0.30, 1.22), (-0.40, 0.70), (0.05, 0.00)),   # crouch: anticipation
    (8, (-0.10, 1.88), (0.20, 1.00), (-0.25, 0.06)),  # take-off: the body arches, arms back
    (16, (0.28, 1.82), (-0.45, 1.40), (0.22, 0.72)),  # air: a tight tuck at the top
    (26, (0.28, 1.25), (-0.38, 0.72), (0.02, 0.00)),  # landing: the crouch absorbs it
    (40, (0.04, 1.74), (-0.06, 0.90), (0.00, 0.00)),  # stand up again
]


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(dot(a, a))
    return tuple(x / n for x in a)


def project(p):
    f = unit(sub(TARGET, EYE))
    r = unit(cross(f, UP))
    u = cross(r, f)
    d = sub(p, EYE)
    x, y, z = dot(d, r), dot(d, u), dot(d, f)
    t = math.tan(math.radians(FOV) / 2)
    aspect = VIEW[0] / VIEW[1]
    nx, ny = x / (z * t * aspect), y / (z * t)
    return [round((nx + 1) / 2 * VIEW[0], 1), round((1 - ny) / 2 * VIEW[1], 1)]


def stroke(head, bend, foot, n=24, start=0.0, kind="line_of_action", body_line="head-right_foot"):
    points = []
    for i in range(n):
        s = start + (1 - start) * i / (n - 1)
        z = (1 - s) ** 2 * head[0] + 2 * s * (1 - s) * bend[0] + s * s * foot[0]
        y = (1 - s) ** 2 * head[1] + 2 * s * (1 - s) * bend[1] + s * s * foot[1]
        points.append(project((0.0, y, z)))
    camera = {"eye": list(EYE), "target": list(TARGET), "up": list(UP), "fov_deg": FOV}
    return {"kind": kind, "body_line": body_line, "viewport": list(VIEW), "camera": camera,
            "points": points}


def legs(head, bend, foot):
    """The other leg follows the same line from the hips down: a secondary stroke."""
    return stroke(head, bend, foot, n=14, start=0.5, kind="secondary", body_line="head-left_foot")


project_json = {
    "format": "linea-project", "version": 1, "character": "builtin:mannequin", "fps": 24, "length": 48,
    "keyframes": [{"frame": f, "interpolation": "smooth", "strokes": [stroke(h, b, t), legs(h, b, t)]} for f, h, b, t in KEYS],
}
print(json.dumps(project_json, indent=2))
