#!/usr/bin/env python3
"""Write re-framed copies of robots: the same mechanism with every moving link's frame turned about its joint
axis by a random angle and shifted along it (inertial, visual and collision origins and the origins of the
joints the link carries moved to match), so every joint-space quantity is unchanged while the URDF's frames are
no longer the convenient ones. Issue 13's test and bench use them (tests/data/reframed/).

Plain Python (no numpy), fixed seed, numbers written with 17 significant digits.

    python3 scripts/make_reframed_robots.py
"""
import math
import os
import random
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCES = {
    "puma560": "robots/puma560.urdf",
    "ur5": "tests/data/reference/urdf/ur5.urdf",
    "panda_arm": "tests/data/reference/urdf/panda_arm.urdf",
    "iiwa": "tests/data/reference/urdf/iiwa.urdf",
}
OUT = "tests/data/reframed"
MOVING = {"revolute", "continuous", "prismatic"}


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def matrix_rpy(m):
    p = math.atan2(-m[2][0], math.hypot(m[0][0], m[1][0]))
    if math.cos(p) < 1e-9:  # gimbal lock: yaw 0, roll carries the rest
        return math.atan2(-m[1][2], m[1][1]), p, 0.0
    return math.atan2(m[2][1], m[2][2]), p, math.atan2(m[1][0], m[0][0])


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def tr(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def axis_rotation(a, t):
    """Rodrigues: rotation by t about unit axis a."""
    c, s = math.cos(t), math.sin(t)
    x, y, z = a
    return [
        [c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
        [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s],
        [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)],
    ]


def numbers(text, default):
    return [float(x) for x in text.split()] if text else default


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def snap(x):
    # symdyn reads an rpy angle within 1e-9 of a multiple of pi/2 as that multiple (1.57079632679 is pi/2):
    # the re-framed robot is the mechanism symdyn reads from the original
    k = round(x / (math.pi / 2))
    return k * math.pi / 2 if abs(x - k * math.pi / 2) <= 1e-9 else x


def origin(el):
    o = el.find("origin")
    if o is None:
        o = ET.SubElement(el, "origin")
    xyz = numbers(o.get("xyz"), [0.0, 0.0, 0.0])
    rpy = [snap(x) for x in numbers(o.get("rpy"), [0.0, 0.0, 0.0])]
    return o, rpy_matrix(*rpy), xyz


def set_origin(o, rot, pos):
    o.set("xyz", fmt(pos))
    o.set("rpy", fmt(matrix_rpy(rot)))


def premultiply(el, srot, spos):
    """origin <- S^-1 origin, S = (srot, spos)."""
    o, rot, pos = origin(el)
    st = tr(srot)
    set_origin(o, mul(st, rot), mv(st, [pos[i] - spos[i] for i in range(3)]))


def reframe(tree, rng):
    robot = tree.getroot()
    links = {l.get("name"): l for l in robot.findall("link")}
    joints = robot.findall("joint")
    for j in joints:
        if j.get("type") not in MOVING:
            continue
        ax = j.find("axis")
        a = numbers(ax.get("xyz") if ax is not None else None, [1.0, 0.0, 0.0])
        n = math.sqrt(sum(x * x for x in a))
        a = [x / n for x in a]
        phi = rng.uniform(-math.pi, math.pi)
        delta = rng.uniform(-0.2, 0.2)
        srot, spos = axis_rotation(a, phi), [delta * x for x in a]
        # joint origin <- origin S (the axis, in the new joint frame, is unchanged: S turns about it)
        o, rot, pos = origin(j)
        set_origin(o, mul(rot, srot), [pos[i] + mv(rot, spos)[i] for i in range(3)])
        child = j.find("child").get("link")
        link = links[child]
        for tag in ("inertial", "visual", "collision"):
            for el in link.findall(tag):
                premultiply(el, srot, spos)
        for k in joints:
            if k.find("parent").get("link") == child:
                premultiply(k, srot, spos)


def main():
    rng = random.Random(20261216)
    os.makedirs(os.path.join(ROOT, OUT), exist_ok=True)
    for name, src in SOURCES.items():
        tree = ET.parse(os.path.join(ROOT, src))
        reframe(tree, rng)
        path = os.path.join(ROOT, OUT, name + ".urdf")
        tree.write(path, encoding="unicode")
        with open(path, "a") as f:
            f.write("\n<!-- re-framed from %s by scripts/make_reframed_robots.py -->\n" % src)
        print("wrote", os.path.relpath(path, ROOT), file=sys.stderr)


if __name__ == "__main__":
    main()
