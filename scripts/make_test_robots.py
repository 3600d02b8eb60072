#!/usr/bin/env python3
"""Write symdyn's synthetic test robots (plain Python 3, no dependencies):

    tests/data/stress.urdf          tree, 2 branches, 6 moving joints (revolute, continuous, prismatic), skew
                                    axes, arbitrary rpy, full inertia tensors, mid-chain and leaf fixed joints
    tests/data/stress_mimic.urdf    the same plus one mimic revolute joint (multiplier 0.5, offset 0.1)
    tests/data/hostile_names.urdf   VALID 3-revolute robot whose names are hostile text (HTML, comment
                                    terminators, quotes, newlines, C keywords)
    tests/data/bad/*.urdf           one invalid input per case, first comment says what is wrong
    tests/data/bad/README.md        each file and the element its error message must name

    python3 scripts/make_test_robots.py [TESTS_DATA_DIR]
"""
import math
import os
import sys


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def f(x):
    x = float(x)
    if x == 0.0:
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def v3(v):
    return " ".join(f(x) for x in v)


def rot_rpy(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def inertia_from_principal(principal, rpy, digits=6):
    """R diag(principal) R^T rounded to `digits` decimals; checks it is still a physical rigid-body inertia."""
    R = rot_rpy(*rpy)
    I = [[sum(R[i][k] * principal[k] * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    I = [[round(I[i][j], digits) for j in range(3)] for i in range(3)]
    I = [[(I[i][j] + I[j][i]) / 2 for j in range(3)] for i in range(3)]
    # physical: positive definite and every principal moment <= sum of the other two (eigenvalues via the
    # characteristic polynomial, trigonometric solution for symmetric 3x3)
    a, b, c = I[0][0], I[1][1], I[2][2]
    d, e, g = I[0][1], I[1][2], I[0][2]
    q = (a + b + c) / 3
    p1 = d * d + e * e + g * g
    p2 = (a - q) ** 2 + (b - q) ** 2 + (c - q) ** 2 + 2 * p1
    p = math.sqrt(p2 / 6)
    B = [[(I[i][j] - (q if i == j else 0)) / p for j in range(3)] for i in range(3)]
    detB = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0])
            + B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]))
    phi = math.acos(max(-1.0, min(1.0, detB / 2))) / 3
    e1 = q + 2 * p * math.cos(phi)
    e3 = q + 2 * p * math.cos(phi + 2 * math.pi / 3)
    e2 = 3 * q - e1 - e3
    ev = sorted([e1, e2, e3])
    assert ev[0] > 0 and ev[2] <= ev[0] + ev[1], (principal, ev)
    return {"ixx": I[0][0], "ixy": I[0][1], "ixz": I[0][2], "iyy": I[1][1], "iyz": I[1][2], "izz": I[2][2]}


def esc(s):
    """XML attribute escaping; newline kept as a character reference (a literal one would become a space)."""
    return (s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")
            .replace("'", "&apos;").replace("\n", "&#10;"))


def inertial_xml(mass, xyz, rpy, I, ind="    "):
    return (f"{ind}<inertial>\n"
            f'{ind}  <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>\n'
            f'{ind}  <mass value="{f(mass)}"/>\n'
            f'{ind}  <inertia ixx="{f(I["ixx"])}" ixy="{f(I["ixy"])}" ixz="{f(I["ixz"])}" iyy="{f(I["iyy"])}" '
            f'iyz="{f(I["iyz"])}" izz="{f(I["izz"])}"/>\n'
            f"{ind}</inertial>\n")


def link_xml(name, inertial=None, visual=None, comment=None):
    s = f"  <!-- {comment} -->\n" if comment else ""
    s += f'  <link name="{esc(name)}">\n'
    if inertial:
        s += inertial_xml(*inertial)
    if visual:
        xyz, rpy, geom = visual
        s += (f'    <visual>\n      <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>\n'
              f"      <geometry>{geom}</geometry>\n    </visual>\n")
    s += "  </link>\n"
    return s


def joint_xml(name, jtype, parent, child, xyz, rpy, axis=None, limit=None, mimic=None, comment=None):
    s = f"  <!-- {comment} -->\n" if comment else ""
    s += f'  <joint name="{esc(name)}" type="{jtype}">\n'
    s += f'    <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>\n'
    s += f'    <parent link="{esc(parent)}"/>\n    <child link="{esc(child)}"/>\n'
    if axis is not None:
        s += f'    <axis xyz="{v3(axis)}"/>\n'
    if limit is not None:
        s += f'    <limit lower="{f(limit[0])}" upper="{f(limit[1])}" effort="50" velocity="5"/>\n'
    if mimic is not None:
        s += f'    <mimic joint="{esc(mimic[0])}" multiplier="{f(mimic[1])}" offset="{f(mimic[2])}"/>\n'
    s += "  </joint>\n"
    return s


# ------------------------------------------------------------------------------------------------------
# stress robot
# ------------------------------------------------------------------------------------------------------
#
#   world --mount(fixed)--> base --j1(revolute)--> a1 --j2(continuous)--> a2 --a_mid(fixed)--> a2x
#                                                   |                                            |
#                                                   |                               j3(prismatic)-> a3 --a_tool(fixed)--> tool
#                                                   +--j4(revolute)--> b1 --j5(continuous)--> b2 --j6(revolute)--> b3
#   stress_mimic adds: b3 --j7(revolute, mimic j1 * 0.5 + 0.1)--> c1
#
# Declaration order is scrambled on purpose (children before parents, j4 declared before j3), so the URDF
# order of the moving joints (j1 j2 j4 j3 j5 j6) differs from Pinocchio's depth-first order (j1 j2 j3 j4 j5 j6).

AX1 = unit([1.0, 2.0, -0.5])
AX2 = unit([-0.3, 0.8, 0.52])
AX3 = unit([0.2, -0.5, 0.84])
AX4 = unit([0.0, 0.6, 0.8])      # = (0, 0.6, 0.8) up to rounding, a 3-4-5 axis
AX5 = unit([1.0, -1.0, 1.0])
AX6 = unit([-0.7, 0.1, -0.2])
AX7 = unit([0.4, 0.4, -0.9])


def stress_parts(with_mimic):
    L = {}
    J = {}
    L["world"] = link_xml("world", comment="root: the world (no inertial)")
    L["base"] = link_xml("base", (5.0, [0.01, -0.02, 0.05], [0.0, 0.0, 0.0],
                                  inertia_from_principal([0.05, 0.06, 0.04], [0.0, 0.0, 0.0])),
                         ((0, 0, 0.025), (0, 0, 0), '<box size="0.2 0.2 0.05"/>'),
                         comment="welded to the world: its mass has no effect on the dynamics")
    L["a1"] = link_xml("a1", (2.3, [0.05, 0.11, 0.32], [0.3, -0.2, 0.7],
                              inertia_from_principal([0.041, 0.036, 0.012], [0.4, 0.3, -0.6])),
                       ((0.03, 0.06, 0.2), (0.2, 0.1, 0), '<cylinder radius="0.05" length="0.4"/>'))
    L["a2"] = link_xml("a2", (1.7, [0.21, -0.04, 0.06], [-0.5, 0.25, 1.1],
                              inertia_from_principal([0.008, 0.027, 0.031], [1.0, -0.4, 0.2])),
                       ((0.15, 0, 0), (0, 1.5707963267948966, 0), '<cylinder radius="0.04" length="0.3"/>'))
    L["a2x"] = link_xml("a2x", (0.6, [0.03, 0.02, -0.015], [0.9, 0.1, -0.3],
                                inertia_from_principal([0.0011, 0.0015, 0.0009], [-0.2, 0.7, 0.5])),
                        ((0, 0, 0), (0, 0, 0), '<box size="0.06 0.06 0.06"/>'),
                        comment="behind the mid-chain fixed joint a_mid: merged into a2")
    L["a3"] = link_xml("a3", (0.9, [-0.02, 0.01, 0.12], [0.15, 0.35, -0.45],
                              inertia_from_principal([0.0042, 0.0047, 0.0009], [0.3, 0.2, 0.1])),
                       ((0, 0, 0.1), (0, 0, 0), '<box size="0.04 0.04 0.2"/>'),
                       comment="moved by the prismatic joint j3")
    L["tool"] = link_xml("tool", (0.35, [0.0, 0.015, 0.02], [0.0, 0.6, 0.2],
                                 inertia_from_principal([0.0003, 0.0002, 0.00025], [0.5, -0.5, 0.5])),
                         ((0, 0, 0.02), (0, 0, 0), '<cylinder radius="0.02" length="0.04"/>'),
                         comment="leaf behind the fixed joint a_tool: merged into a3")
    L["b1"] = link_xml("b1", (1.4, [0.12, 0.05, -0.03], [0.7, 0.0, -0.9],
                              inertia_from_principal([0.019, 0.007, 0.017], [0.1, 0.9, -0.3])),
                       ((0.12, 0, 0), (0, 1.5707963267948966, 0), '<cylinder radius="0.035" length="0.25"/>'))
    L["b2"] = link_xml("b2", (0.8, [0.0, 0.09, 0.04], [-0.3, 0.45, 0.0],
                              inertia_from_principal([0.006, 0.0021, 0.0054], [-0.6, 0.2, 0.8])),
                       ((0, 0.09, 0), (1.5707963267948966, 0, 0), '<cylinder radius="0.03" length="0.18"/>'))
    L["b3"] = link_xml("b3", (0.45, [0.03, -0.02, 0.05], [0.25, -0.75, 0.4],
                              inertia_from_principal([0.0014, 0.0011, 0.0006], [0.7, 0.7, -0.2])),
                       ((0, 0, 0.05), (0, 0, 0), '<box size="0.05 0.03 0.1"/>'))
    if with_mimic:
        L["c1"] = link_xml("c1", (0.3, [0.04, 0.0, 0.02], [0.0, 0.3, -0.2],
                                  inertia_from_principal([0.0005, 0.0007, 0.0004], [0.2, -0.1, 0.9])),
                           ((0.04, 0, 0), (0, 1.5707963267948966, 0), '<cylinder radius="0.015" length="0.08"/>'),
                           comment="moved by the mimic joint j7")

    J["mount"] = joint_xml("mount", "fixed", "world", "base", [0.1, -0.2, 0.05], [0.0, 0.0, 0.35],
                           comment="root fixed joint with a yaw")
    J["j1"] = joint_xml("j1", "revolute", "base", "a1", [0.02, 0.03, 0.11], [0.12, -0.27, 0.33], AX1,
                        (-2.6, 2.4), comment="axis = (1, 2, -0.5) normalised")
    J["j2"] = joint_xml("j2", "continuous", "a1", "a2", [0.07, 0.19, 0.41], [-0.4, 0.2, 0.9], AX2)
    J["a_mid"] = joint_xml("a_mid", "fixed", "a2", "a2x", [0.31, 0.02, -0.05], [0.3, 0.5, -0.2],
                           comment="fixed joint in the middle of the chain (j2 -> a_mid -> j3)")
    J["j3"] = joint_xml("j3", "prismatic", "a2x", "a3", [0.04, -0.03, 0.02], [0.6, -0.1, 0.25], AX3,
                        (-0.1, 0.25), comment="prismatic, skew axis")
    J["a_tool"] = joint_xml("a_tool", "fixed", "a3", "tool", [0.0, 0.02, 0.22], [-0.7, 0.3, 1.2],
                            comment="fixed joint at a leaf, child has mass")
    J["j4"] = joint_xml("j4", "revolute", "a1", "b1", [-0.06, 0.08, 0.27], [1.1, 0.2, -0.5], AX4,
                        (-1.9, 2.2), comment="second branch, starts at the moving body a1")
    J["j5"] = joint_xml("j5", "continuous", "b1", "b2", [0.24, 0.01, -0.02], [0.0, -0.8, 0.4], AX5)
    J["j6"] = joint_xml("j6", "revolute", "b2", "b3", [0.01, 0.17, 0.06], [2.3, -0.6, 0.1], AX6, (-2.0, 2.0))
    if with_mimic:
        J["j7"] = joint_xml("j7", "revolute", "b3", "c1", [0.02, -0.01, 0.1], [-0.3, 0.8, 0.6], AX7, (-3.0, 3.0),
                            mimic=("j1", 0.5, 0.1), comment="MIMIC: q_j7 = 0.5 * q_j1 + 0.1 (no DOF of its own)")
    order = [J["mount"], L["tool"], J["j1"], L["a3"], L["world"], J["j2"], J["j4"], L["a1"], J["a_mid"],
             L["base"], J["j3"], L["a2"], J["a_tool"], L["a2x"], J["j5"], L["b2"], L["b1"], J["j6"], L["b3"]]
    if with_mimic:
        order += [J["j7"], L["c1"]]
    return order


def stress(with_mimic):
    name = "stress_mimic" if with_mimic else "stress"
    head = f"""<?xml version="1.0"?>
<!--
  symdyn synthetic stress robot{" WITH A MIMIC JOINT" if with_mimic else ""}. Generated by scripts/make_test_robots.py; do not edit.
  Tree with two branches from the moving body a1; moving joints j1 (revolute), j2 (continuous),
  j3 (prismatic), j4 (revolute), j5 (continuous), j6 (revolute){", plus j7 (revolute, mimic of j1: 0.5 q_j1 + 0.1)" if with_mimic else ""};
  fixed joints: mount (root), a_mid (mid-chain, a2 -> a2x, a2x carries j3), a_tool (leaf, massive).
  Joint axes are unit vectors in non-axis directions; origins have non-zero xyz and rpy; inertial
  origins have their own rpy and full inertia tensors (physical: positive definite, triangle inequality).
  Elements are declared in scrambled order: URDF order of moving joints j1 j2 j4 j3 j5 j6, depth-first
  order j1 j2 j3 j4 j5 j6.

    world -mount-> base -j1-> a1 -j2-> a2 -a_mid-> a2x -j3-> a3 -a_tool-> tool
                               a1 -j4-> b1 -j5-> b2 -j6-> b3{" -j7(mimic)-> c1" if with_mimic else ""}
-->
<robot name="{name}">
"""
    return head + "".join(stress_parts(with_mimic)) + "</robot>\n"


# ------------------------------------------------------------------------------------------------------
# hostile names (valid robot)
# ------------------------------------------------------------------------------------------------------

HOSTILE_ROBOT = '</title><script>alert("robot")</script>'
HOSTILE_LINKS = ["world", "<img src=x onerror=alert(1)>", '*/ int main() { return 0; } /*', "it's \"quoted\"\nline 2"]
HOSTILE_JOINTS = ["int", "return", "*/ <b>bold</b> \" ' \n -- \\ ${x} `y` %s"]


def hostile():
    s = f"""<?xml version="1.0"?>
<!--
  VALID robot with hostile names. Generated by scripts/make_test_robots.py; do not edit.
  Names contain HTML (<img ... onerror=...>, <script>), C/JS comment terminators, quotes, a newline
  (written as the character reference &#10; so XML keeps it), C keywords (int, return), backslash, ${{}},
  backticks, printf formats and XML comment dashes. symdyn must parse it, generate the model, and export
  code that compiles and HTML/LaTeX that shows the names as text (identifiers sanitised, comments and
  HTML escaped). 3 revolute joints, every moving link has mass.
-->
<robot name="{esc(HOSTILE_ROBOT)}">
"""
    L = HOSTILE_LINKS
    s += link_xml(L[0])
    s += joint_xml(HOSTILE_JOINTS[0], "revolute", L[0], L[1], [0, 0, 0.1], [0, 0, 0], [0, 0, 1], (-3, 3))
    s += link_xml(L[1], (1.5, [0, 0, 0.15], [0, 0, 0], {"ixx": 0.012, "ixy": 0, "ixz": 0, "iyy": 0.012, "iyz": 0,
                                                         "izz": 0.002}),
                  ((0, 0, 0.15), (0, 0, 0), '<cylinder radius="0.04" length="0.3"/>'))
    s += joint_xml(HOSTILE_JOINTS[1], "revolute", L[1], L[2], [0, 0, 0.3], [0, 0, 0], [0, 1, 0], (-2, 2))
    s += link_xml(L[2], (1.0, [0.12, 0, 0], [0, 0, 0], {"ixx": 0.001, "ixy": 0, "ixz": 0, "iyy": 0.006, "iyz": 0,
                                                         "izz": 0.006}),
                  ((0.12, 0, 0), (0, 1.5707963267948966, 0), '<cylinder radius="0.03" length="0.25"/>'))
    s += joint_xml(HOSTILE_JOINTS[2], "revolute", L[2], L[3], [0.25, 0, 0], [0, 0, 0], [0, 1, 0], (-2, 2))
    s += link_xml(L[3], (0.5, [0.08, 0, 0], [0, 0, 0], {"ixx": 0.0004, "ixy": 0, "ixz": 0, "iyy": 0.0015, "iyz": 0,
                                                         "izz": 0.0015}),
                  ((0.08, 0, 0), (0, 1.5707963267948966, 0), '<cylinder radius="0.02" length="0.16"/>'))
    return s + "</robot>\n"


# ------------------------------------------------------------------------------------------------------
# bad inputs
# ------------------------------------------------------------------------------------------------------

INERT = '<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
LIM = '<limit lower="-3" upper="3" effort="10" velocity="2"/>'


def lk(name, massive=True):
    return f'  <link name="{name}">{INERT if massive else ""}</link>\n'


def jt(name, parent, child, jtype="revolute", xyz="0 0 0.1", axis="0 0 1", extra=""):
    lim = LIM if jtype in ("revolute", "prismatic") else ""
    ax = f'<axis xyz="{axis}"/>' if axis is not None else ""
    return (f'  <joint name="{name}" type="{jtype}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}" rpy="0 0 0"/>{ax}{lim}{extra}</joint>\n')


def robot(comment, body, name="bad"):
    return f'<?xml version="1.0"?>\n<!-- {comment} -->\n<robot name="{name}">\n{body}</robot>\n'


BAD = [
    ("malformed_xml.urdf",
     robot("BAD: malformed XML: the <link name=\"arm\"> element (line 5) is never closed; parsers report the mismatch at `</robot>`, line 8.",
           lk("world", False) + '  <link name="arm">\n    <inertial><mass value="1"/></inertial>\n'
           + jt("shoulder", "world", "arm")),
     'XML syntax error with its line (the unclosed `<link name="arm">`, opened at line 5, mismatch reported at line 8)'),
    ("dup_link.urdf",
     robot('BAD: duplicate link name: link "arm" is defined twice.',
           lk("world", False) + lk("arm") + lk("arm") + jt("shoulder", "world", "arm")),
     'link "arm" (duplicate)'),
    ("dup_joint.urdf",
     robot('BAD: duplicate joint name: joint "elbow" is defined twice.',
           lk("world", False) + lk("upper") + lk("fore") + lk("hand")
           + jt("elbow", "world", "upper") + jt("shoulder", "upper", "fore") + jt("elbow", "fore", "hand")),
     'joint "elbow" (duplicate)'),
    ("two_roots.urdf",
     robot('BAD: two roots: links "world" and "island" have no parent joint.',
           lk("world", False) + lk("arm") + lk("island") + lk("island_arm")
           + jt("shoulder", "world", "arm") + jt("island_joint", "island", "island_arm")),
     'links "world" and "island" (both roots)'),
    ("cycle.urdf",
     robot('BAD: kinematic cycle: joint "c_to_a" makes link "a" (an ancestor of "c") the child of "c": '
           'a -> b -> c -> a, unreachable from the root "world".',
           lk("world", False) + lk("base") + lk("a") + lk("b") + lk("c")
           + jt("mount", "world", "base", "fixed") + jt("a_to_b", "a", "b") + jt("b_to_c", "b", "c")
           + jt("c_to_a", "c", "a")),
     'the cycle: links "a", "b", "c" (joints "a_to_b", "b_to_c", "c_to_a"); any one of them may be named first'),
    ("two_parents.urdf",
     robot('BAD: link "b" is the child of two joints ("a_to_b" and "base_to_b") - not a tree.',
           lk("world", False) + lk("a") + lk("b")
           + jt("world_to_a", "world", "a") + jt("a_to_b", "a", "b") + jt("base_to_b", "world", "b")),
     'link "b" (two parents: joints "a_to_b", "base_to_b")'),
    ("missing_parent.urdf",
     robot('BAD: joint "elbow" names parent link "ghost", which does not exist.',
           lk("world", False) + lk("upper") + lk("fore")
           + jt("shoulder", "world", "upper") + jt("elbow", "ghost", "fore")),
     'joint "elbow", parent link "ghost"'),
    ("missing_child.urdf",
     robot('BAD: joint "elbow" names child link "ghost", which does not exist.',
           lk("world", False) + lk("upper")
           + jt("shoulder", "world", "upper") + jt("elbow", "upper", "ghost")),
     'joint "elbow", child link "ghost"'),
    ("nan_number.urdf",
     robot('BAD: non-finite number: joint "shoulder" origin xyz="nan 0 0".',
           lk("world", False) + lk("arm") + jt("shoulder", "world", "arm", xyz="nan 0 0")),
     'joint "shoulder", origin xyz (non-finite: nan)'),
    ("inf_mass.urdf",
     robot('BAD: non-finite number: link "arm" mass value="inf".',
           lk("world", False)
           + '  <link name="arm"><inertial><mass value="inf"/>'
             '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>\n'
           + jt("shoulder", "world", "arm")),
     'link "arm", mass (non-finite: inf)'),
    ("bad_number.urdf",
     robot('BAD: malformed number: joint "shoulder" origin xyz="1 abc 0".',
           lk("world", False) + lk("arm") + jt("shoulder", "world", "arm", xyz="1 abc 0")),
     'joint "shoulder", origin xyz ("abc" is not a number)'),
    ("zero_axis.urdf",
     robot('BAD: zero joint axis: joint "shoulder" axis xyz="0 0 0".',
           lk("world", False) + lk("arm") + jt("shoulder", "world", "arm", axis="0 0 0")),
     'joint "shoulder", axis (zero vector)'),
    ("massless_subtree.urdf",
     robot('BAD: moving subtree without mass: joint "wrist" moves links "hand" and "finger", none of which '
           'has an inertial (mass) - its row of M would be zero (singular M).',
           lk("world", False) + lk("arm") + lk("hand", False) + lk("finger", False)
           + jt("shoulder", "world", "arm") + jt("wrist", "arm", "hand", axis="1 0 0")
           + jt("finger_fix", "hand", "finger", "fixed")),
     'joint "wrist" (the links it moves, "hand" and "finger", have no mass)'),
    ("floating_joint.urdf",
     robot('BAD: unsupported joint type: joint "free" is type="floating" (only revolute, continuous, '
           'prismatic, fixed are supported).',
           lk("world", False) + lk("body") + jt("free", "world", "body", "floating", axis=None)),
     'joint "free", type "floating" (unsupported)'),
    ("planar_joint.urdf",
     robot('BAD: unsupported joint type: joint "slide" is type="planar".',
           lk("world", False) + lk("puck") + jt("slide", "world", "puck", "planar")),
     'joint "slide", type "planar" (unsupported)'),
    ("unknown_joint_type.urdf",
     robot('BAD: unknown joint type: joint "hinge" has type="hinge".',
           lk("world", False) + lk("door") + jt("hinge", "world", "door", "hinge")),
     'joint "hinge", type "hinge" (unknown)'),
    ("no_links.urdf",
     robot("BAD: the robot has no links at all.", ""),
     "the robot (no links / no root)"),
    ("negative_mass.urdf",
     robot('BAD: physically invalid inertial: link "arm" has mass value="-1".',
           lk("world", False)
           + '  <link name="arm"><inertial><mass value="-1"/>'
             '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>\n'
           + jt("shoulder", "world", "arm")),
     'link "arm", mass (negative)'),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(here), "tests", "data")
    bad = os.path.join(data, "bad")
    os.makedirs(bad, exist_ok=True)
    files = {os.path.join(data, "stress.urdf"): stress(False),
             os.path.join(data, "stress_mimic.urdf"): stress(True),
             os.path.join(data, "hostile_names.urdf"): hostile()}
    for fname, text, _ in BAD:
        files[os.path.join(bad, fname)] = text
    readme = ["# Bad inputs", "",
              "Generated by `scripts/make_test_robots.py`; do not edit by hand. Each file is one invalid URDF;",
              "its first XML comment says what is wrong. symdyn must reject each with an `Error` (never a panic)",
              "whose message names the element below (which link, which joint, which attribute).", "",
              "| file | what is wrong | the error message must name |", "|---|---|---|"]
    for fname, text, must in BAD:
        what = text.split("<!-- ", 1)[1].split(" -->", 1)[0].replace("BAD: ", "").replace("|", "\\|").replace("<", "&lt;")
        readme.append(f"| `{fname}` | {what} | {must} |")
    readme += ["", "The VALID robot with hostile names is `../hostile_names.urdf` (not here): it must generate, "
               "export code that compiles, and show its names escaped.", ""]
    files[os.path.join(bad, "README.md")] = "\n".join(readme)
    for path, text in files.items():
        with open(path, "w") as fh:
            fh.write(text)
        print("wrote", path)


if __name__ == "__main__":
    main()
