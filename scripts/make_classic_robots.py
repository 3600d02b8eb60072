#!/usr/bin/env python3
"""Write the classic robots of symdyn as URDF files into robots/.

    python3 scripts/make_classic_robots.py [OUTDIR]      (default: robots/ next to this script's parent)

Plain Python 3 (no numpy, no Pinocchio). The numbers are embedded below, each table with its source; they
were taken from the project's classic-robot data set (shared reference data `classic_robots.json`, entries
puma560, puma560_mdh, stanford, rx90, planar2r), which in turn cites:
  * PUMA 560: P. Corke, Robotics Toolbox `mdl_puma560` link data, as used in SymPyBotics
    `sympybotics/tests/test_results.py` (test_puma_dh_num_geo_kin_dyn: DH table and dynparm_test).
  * Stanford arm: petercorke/robotics-toolbox-python roboticstoolbox/models/DH/Stanford.py (commit 1bfad9de);
    d6 = 0 there (the older MATLAB mdl_stanford has d6 = 0.263); COM values as published.
  * Staubli RX-90: W. Khalil and E. Dombre, "Modeling, Identification and Control of Robots" (the SYMORO
    example robot), modified DH (Khalil-Kleinfinger) with D3 = RL4 = 0.45 m.
  * planar 2R: made up for this study (rod-like links).

Conventions
  Standard DH (distal): T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); link frame i at the distal end of link i.
  Modified DH (Craig):  T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i); link frame i on joint i's axis.
  A modified-DH row maps exactly to a URDF joint:
      origin xyz = (a_{i-1}, -d_i sin(alpha_{i-1}), d_i cos(alpha_{i-1})), rpy = (alpha_{i-1}, 0, 0), axis z.
  A standard-DH robot is written with URDF link frame L_i = (std frame i-1) * Rz(q_i) (revolute) or * Tz(q_i)
  (prismatic), so the joint i+1 origin is the constant part F_i = Rz(theta0_i) Tz(d0_i) Tx(a_i) Rx(alpha_i):
      origin xyz = (a_i cos theta0_i, a_i sin theta0_i, d0_i), rpy = (alpha_i, 0, theta0_i), axis z,
  and the std link frame i = L_i * F_i (inertials are moved from std frame i into L_i with F_i).
  URDF rpy = (r, p, y) means R = Rz(y) Ry(p) Rx(r). pi/2 is written 1.5707963267948966.

Inertials are written in the URDF link frame with <inertial><origin rpy="0 0 0"> (COM position) and the
inertia tensor about the COM in link axes; rotations by multiples of pi/2 are applied exactly (0, +-1).
"""
import math
import os
import sys

PI = math.pi
PI2 = 1.5707963267948966  # pi/2 as written in the URDFs
DEG = PI / 180.0

# --------------------------------------------------------------------------------------------------------
# exact small helpers
# --------------------------------------------------------------------------------------------------------


def sincos(x):
    """sin and cos, exact (0, +-1) within 1e-12 of a multiple of pi/2."""
    k = x / PI2
    if abs(k - round(k)) < 1e-12:
        return [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][int(round(k)) % 4]
    return math.sin(x), math.cos(x)


def rotx(a):
    s, c = sincos(a)
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]


def rotz(a):
    s, c = sincos(a)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(A, v):
    return [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


def clean(x):
    """Round away float noise from sums like -0.3638 + 0.4318 (12 significant digits); -0.0 -> 0.0."""
    y = float(f"{x:.12g}")
    return 0.0 if y == 0.0 else y


def fmt(x):
    """Shortest round-trip decimal (Python repr); integers without '.0'; +-pi/2 as 1.5707963267948966."""
    x = float(x)
    if x == 0.0:
        return "0"
    if x == PI2:
        return "1.5707963267948966"
    if x == -PI2:
        return "-1.5707963267948966"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def v3(v):
    return " ".join(fmt(x) for x in v)


def inertia_matrix(d):
    return [[d["Ixx"], d["Ixy"], d["Ixz"]], [d["Ixy"], d["Iyy"], d["Iyz"]], [d["Ixz"], d["Iyz"], d["Izz"]]]


def transform_inertial(R, p, com, I):
    """Body data given in frame B, with frame B = (R, p) in frame A: returns COM and inertia in frame A axes."""
    com_a = [p[i] + matvec(R, com)[i] for i in range(3)]
    I_a = matmul(matmul(R, I), transpose(R))
    return com_a, I_a


# --------------------------------------------------------------------------------------------------------
# data (embedded; see module docstring for sources)
# --------------------------------------------------------------------------------------------------------

# PUMA 560, standard DH (Corke mdl_puma560 / SymPyBotics test_results.py): (alpha, a, d), theta = q.
PUMA_STD_DH = [
    (PI2, 0.0, 0.0),
    (0.0, 0.4318, 0.0),
    (-PI2, 0.0203, 0.15005),
    (PI2, 0.0, 0.4318),
    (-PI2, 0.0, 0.0),
    (0.0, 0.0, 0.0),
]
# PUMA 560 link data in the STANDARD-DH link frames (Corke mdl_puma560): mass, COM, inertia about COM
# (principal, link axes). Link 1 has mass 0 and only Iyy = 0.35 (about its joint axis, which is y of the
# std frame 1): Corke lumps link 1 into a pure rotational inertia.
PUMA_STD_LINKS = [
    (0.0, (0.0, 0.0, 0.0), (0.0, 0.35, 0.0)),
    (17.4, (-0.3638, 0.006, 0.2275), (0.13, 0.524, 0.539)),
    (4.8, (-0.0203, -0.0141, 0.07), (0.066, 0.086, 0.0125)),
    (0.82, (0.0, 0.019, 0.0), (0.0018, 0.0013, 0.0018)),
    (0.34, (0.0, 0.0, 0.0), (0.0003, 0.0004, 0.0003)),
    (0.09, (0.0, 0.0, 0.032), (0.00015, 0.00015, 0.00004)),
]
# PUMA 560 modified DH (classic_robots.json puma560_mdh): (alpha_{i-1}, a_{i-1}, d_i), theta_i = q_i.
PUMA_MDH = [
    (0.0, 0.0, 0.0),
    (PI2, 0.0, 0.0),
    (0.0, 0.4318, 0.15005),
    (-PI2, 0.0203, 0.4318),
    (PI2, 0.0, 0.0),
    (-PI2, 0.0, 0.0),
]
# Expected COM / principal inertia of the same bodies in the MDH frames (classic_robots.json puma560_mdh),
# used only as a cross-check of the transformation below.
PUMA_MDH_EXPECTED = [
    ((0.0, 0.0, 0.0), (0.0, 0.0, 0.35)),
    ((0.068, 0.006, 0.2275), (0.13, 0.524, 0.539)),
    ((0.0, 0.07, 0.0141), (0.066, 0.0125, 0.086)),
    ((0.0, 0.0, 0.019), (0.0018, 0.0018, 0.0013)),
    ((0.0, 0.0, 0.0), (0.0003, 0.0003, 0.0004)),
    ((0.0, 0.0, 0.032), (0.00015, 0.00015, 0.00004)),
]
# Corke mdl_puma560 qlim (degrees)
PUMA_QLIM_DEG = [(-160, 160), (-45, 225), (-225, 45), (-110, 170), (-100, 100), (-266, 266)]

# Stanford arm, standard DH (RTB-python Stanford.py): (alpha, a, d0, theta0, type); revolute: theta = q +
# theta0; prismatic: d = q + d0, theta = theta0.
STANFORD_STD_DH = [
    (-PI2, 0.0, 0.412, 0.0, "revolute"),
    (PI2, 0.0, 0.154, 0.0, "revolute"),
    (0.0, 0.0203, 0.0, -PI2, "prismatic"),
    (-PI2, 0.0, 0.0, 0.0, "revolute"),
    (PI2, 0.0, 0.0, 0.0, "revolute"),
    (0.0, 0.0, 0.0, 0.0, "revolute"),
]
# Stanford link data in the standard-DH frames (RTB-python Stanford.py, as published). NOTE: the published
# numbers are odd (COM of link 3 at z = -6.447 m, link 2 at y = -1.054 m; link 5 inertia (0.003, 0.0004, 0)
# violates the triangle inequality, i.e. is not a physical rigid body). They are kept as published because
# symdyn is compared with other tools on exactly these numbers; M(q) is still positive definite.
STANFORD_STD_LINKS = [
    (9.29, (0.0, 0.0175, -0.1105), (0.276, 0.255, 0.071)),
    (5.01, (0.0, -1.054, 0.0), (0.108, 0.018, 0.1)),
    (4.25, (0.0, 0.0, -6.447), (2.51, 2.51, 0.006)),
    (1.08, (0.0, 0.092, -0.054), (0.002, 0.001, 0.001)),
    (0.63, (0.0, 0.566, 0.003), (0.003, 0.0004, 0.0)),
    (0.51, (0.0, 0.0, 1.554), (0.013, 0.013, 0.0003)),
]
# Joint limits modelled on RTB's qlim (illustrative): revolute +-170 deg (joint 5: +-90 deg), prismatic
# 12 .. 50 inch.
STANFORD_QLIM = [(-170 * DEG, 170 * DEG), (-170 * DEG, 170 * DEG), (0.3048, 1.27),
                 (-170 * DEG, 170 * DEG), (-90 * DEG, 90 * DEG), (-170 * DEG, 170 * DEG)]

# Staubli RX-90, modified DH (Khalil & Dombre; SYMORO example): (alpha_{j}, d_{j}, r_{j}) in Khalil's names,
# i.e. (alpha_{i-1}, a_{i-1}, d_i) in Craig's; D3 = RL4 = 0.45 m.
RX90_D3 = 0.45
RX90_RL4 = 0.45
RX90_MDH = [
    (0.0, 0.0, 0.0),
    (PI2, 0.0, 0.0),
    (0.0, RX90_D3, 0.0),
    (-PI2, 0.0, RX90_RL4),
    (PI2, 0.0, 0.0),
    (-PI2, 0.0, 0.0),
]
# RX-90 inertials: ILLUSTRATIVE values (the source keeps the 10 standard parameters per link symbolic).
# Chosen to be plausible for a ~100 kg 6-axis arm: mass (kg), COM in the MDH link frame (m), principal
# inertia about the COM in link axes (kg m^2), from solid-cylinder / rod formulas rounded.
RX90_LINKS = [
    (25.0, (0.0, 0.0, -0.15), (0.45, 0.45, 0.35)),       # shoulder turret (only Izz matters for joint 1)
    (15.0, (0.225, 0.0, 0.12), (0.06, 0.32, 0.3)),        # upper arm, 0.45 m along x2, offset along z2
    (9.0, (0.0, -0.15, 0.03), (0.12, 0.03, 0.11)),        # forearm housing, towards joint 4 along -y3
    (3.5, (0.0, 0.0, -0.12), (0.03, 0.03, 0.01)),         # forearm tube (frame 4 at the wrist centre)
    (1.2, (0.0, 0.0, 0.0), (0.002, 0.002, 0.0015)),       # wrist
    (0.5, (0.0, 0.0, 0.05), (0.0006, 0.0006, 0.0004)),    # flange + light tool
]
# Staubli RX90 data sheet working ranges (degrees, rounded)
RX90_QLIM_DEG = [(-160, 160), (-137.5, 137.5), (-142.5, 142.5), (-270, 270), (-105, 120.5), (-270, 270)]

# planar 2R, standard DH (made up for this study): (alpha, a, d0, theta0, type)
PLANAR2R_STD_DH = [
    (0.0, 0.5, 0.0, 0.0, "revolute"),
    (0.0, 0.4, 0.0, 0.0, "revolute"),
]
PLANAR2R_STD_LINKS = [
    (1.2, (-0.25, 0.0, 0.0), (0.0005, 0.025, 0.025)),
    (0.8, (-0.2, 0.0, 0.0), (0.0004, 0.0107, 0.0107)),
]
PLANAR2R_QLIM = [(-PI, PI), (-PI, PI)]

# --------------------------------------------------------------------------------------------------------
# URDF writing
# --------------------------------------------------------------------------------------------------------


class Urdf:
    def __init__(self, name, header):
        self.name = name
        self.header = header
        self.parts = []

    def link(self, name, inertial=None, visuals=(), comment=None):
        out = []
        if comment:
            out.append(f"  <!-- {comment} -->")
        out.append(f'  <link name="{name}">')
        if inertial is not None:
            mass, com, I = inertial
            out += [
                "    <inertial>",
                f'      <origin xyz="{v3(com)}" rpy="0 0 0"/>',
                f'      <mass value="{fmt(mass)}"/>',
                f'      <inertia ixx="{fmt(I[0][0])}" ixy="{fmt(I[0][1])}" ixz="{fmt(I[0][2])}" '
                f'iyy="{fmt(I[1][1])}" iyz="{fmt(I[1][2])}" izz="{fmt(I[2][2])}"/>',
                "    </inertial>",
            ]
        for xyz, rpy, geom in visuals:
            out += [
                "    <visual>",
                f'      <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>',
                f"      <geometry>{geom}</geometry>",
                '      <material name="grey"/>' if "cylinder" in geom else '      <material name="orange"/>',
                "    </visual>",
            ]
        out.append("  </link>")
        self.parts.append("\n".join(out))

    def joint(self, name, jtype, parent, child, xyz, rpy, axis=None, limit=None):
        out = [f'  <joint name="{name}" type="{jtype}">',
               f'    <parent link="{parent}"/>',
               f'    <child link="{child}"/>',
               f'    <origin xyz="{v3(xyz)}" rpy="{v3(rpy)}"/>']
        if axis is not None:
            out.append(f'    <axis xyz="{v3(axis)}"/>')
        if limit is not None:
            lo, hi, effort, vel = limit
            out.append(f'    <limit lower="{fmt(lo)}" upper="{fmt(hi)}" effort="{fmt(effort)}" '
                       f'velocity="{fmt(vel)}"/>')
        out.append("  </joint>")
        self.parts.append("\n".join(out))

    def text(self):
        return "\n".join([
            '<?xml version="1.0"?>',
            "<!--",
            self.header.rstrip(),
            "-->",
            f'<robot name="{self.name}">',
            '  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>',
            '  <material name="orange"><color rgba="0.95 0.55 0.15 1"/></material>',
            *self.parts,
            "</robot>",
            "",
        ])


def cyl(r, l):
    return f'<cylinder radius="{fmt(r)}" length="{fmt(l)}"/>'


def box(x, y, z):
    return f'<box size="{fmt(x)} {fmt(y)} {fmt(z)}"/>'


def segment_visuals_mdh(a_next, alpha_next, d_next, r):
    """Visuals from the link-i origin to the joint i+1 origin (a_i along x, then d_{i+1} along Rx(alpha_i) z)."""
    vis = []
    if a_next != 0.0:
        vis.append(((a_next / 2, 0.0, 0.0), (0.0, PI2, 0.0), cyl(r, abs(a_next))))
    if d_next != 0.0:
        s, c = sincos(alpha_next)
        vis.append(((a_next, -d_next * s / 2, d_next * c / 2), (alpha_next, 0.0, 0.0), cyl(r, abs(d_next))))
    return vis


def segment_visuals_std(a, d0, theta0, r):
    """Visuals from L_i's origin to the joint i+1 origin: d0 along z, then a along (cos theta0, sin theta0, 0)."""
    vis = []
    if d0 != 0.0:
        vis.append(((0.0, 0.0, d0 / 2), (0.0, 0.0, 0.0), cyl(r, abs(d0))))
    if a != 0.0:
        s, c = sincos(theta0)
        vis.append(((a * c / 2, a * s / 2, d0), (0.0, PI2, theta0), cyl(r, abs(a))))
    return vis


def dh_table_text(title, cols, rows):
    lines = [title, "  " + " | ".join(f"{c:>10}" for c in cols)]
    for row in rows:
        lines.append("  " + " | ".join(f"{x:>10}" for x in row))
    return "\n".join(lines)


def angle_txt(x):
    k = x / PI2
    if abs(k - round(k)) < 1e-12:
        return {0: "0", 1: "pi/2", -1: "-pi/2", 2: "pi", -2: "-pi"}[int(round(k))]
    return repr(x)


def mdh_inertials_from_std(std_dh, std_links):
    """Move link data from standard-DH frames into modified-DH frames of the same bodies.

    With MDH rows (alpha_{i-1}, a_{i-1}, d_i) = (std alpha_{i-1}, std a_{i-1}, std d_i) the MDH frame i is
    (std frame i-1) * Rz(q_i) * Tz(d_i) and std frame i = (MDH frame i) * Tx(a_i) * Rx(alpha_i)."""
    out = []
    for (alpha, a, _d), (m, com, Ip) in zip(std_dh, std_links):
        R = rotx(alpha)
        p = [a, 0.0, 0.0]
        I = [[Ip[0], 0.0, 0.0], [0.0, Ip[1], 0.0], [0.0, 0.0, Ip[2]]]
        com_m, I_m = transform_inertial(R, p, list(com), I)
        out.append((m, [clean(x) for x in com_m], [[clean(x) for x in row] for row in I_m]))
    return out


def write_mdh_robot(name, header, mdh, inertials, qlim, effort, velocity, radius, base_height):
    u = Urdf(name, header)
    u.link("world", comment="root: the world (fixed base)")
    u.link("base_link", visuals=[((0.0, 0.0, -base_height / 2), (0.0, 0.0, 0.0), cyl(radius * 1.6, base_height))],
           comment="base = MDH frame 0, welded to the world")
    u.joint("base_joint", "fixed", "world", "base_link", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    n = len(mdh)
    parent = "base_link"
    for i in range(n):
        alpha, a, d = mdh[i]
        s, c = sincos(alpha)
        child = f"link{i + 1}"
        lo, hi = qlim[i]
        u.joint(f"joint{i + 1}", "revolute", parent, child, (a, -d * s, d * c), (alpha, 0.0, 0.0), (0.0, 0.0, 1.0),
                (lo, hi, effort[i], velocity[i]))
        vis = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), cyl(radius, radius * 2.5))]
        if i + 1 < n:
            an, aa, dn = mdh[i + 1][1], mdh[i + 1][0], mdh[i + 1][2]
            vis += segment_visuals_mdh(an, aa, dn, radius * 0.7)
        else:
            vis.append(((0.0, 0.0, 0.03), (0.0, 0.0, 0.0), box(0.04, 0.04, 0.06)))
        m, com, I = inertials[i]
        u.link(child, inertial=(m, com, I), visuals=vis, comment=f"MDH frame {i + 1} (on joint {i + 1} axis)")
        parent = child
    return u.text()


def write_std_robot(name, header, std_dh, std_links, qlim, effort, velocity, radius, base_rpy=(0.0, 0.0, 0.0)):
    u = Urdf(name, header)
    u.link("world", comment="root: the world (fixed base)")
    u.link("base_link", visuals=[((0.0, 0.0, -0.05), (0.0, 0.0, 0.0), box(radius * 4, radius * 4, 0.1))],
           comment="base = standard-DH frame 0, welded to the world")
    u.joint("base_joint", "fixed", "world", "base_link", (0.0, 0.0, 0.0), base_rpy)
    parent = "base_link"
    F_prev = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    for i, (alpha, a, d0, theta0, jtype) in enumerate(std_dh):
        child = f"link{i + 1}"
        lo, hi = qlim[i]
        u.joint(f"joint{i + 1}", jtype, parent, child, F_prev[0], F_prev[1], (0.0, 0.0, 1.0),
                (lo, hi, effort[i], velocity[i]))
        # F_i = Rz(theta0) Tz(d0) Tx(a) Rx(alpha)
        s, c = sincos(theta0)
        F_p = (a * c, a * s, d0)
        F_R = matmul(rotz(theta0), rotx(alpha))
        m, com, Ip = std_links[i]
        I = [[Ip[0], 0.0, 0.0], [0.0, Ip[1], 0.0], [0.0, 0.0, Ip[2]]]
        com_l, I_l = transform_inertial(F_R, list(F_p), list(com), I)
        com_l = [clean(x) for x in com_l]
        I_l = [[clean(x) for x in row] for row in I_l]
        if jtype == "prismatic":
            vis = [((0.0, 0.0, -0.4), (0.0, 0.0, 0.0), box(radius * 1.2, radius * 1.2, 0.8))]
        else:
            vis = [((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), cyl(radius, radius * 2.5))]
        vis += segment_visuals_std(a, d0, theta0, radius * 0.7)
        if i + 1 == len(std_dh):
            vis.append(((0.0, 0.0, 0.03), (0.0, 0.0, 0.0), box(0.04, 0.04, 0.06)))
        u.link(child, inertial=(m, com_l, I_l), visuals=vis,
               comment=f"L{i + 1} = std frame {i} * {'Tz' if jtype == 'prismatic' else 'Rz'}(q{i + 1}); "
                       f"std frame {i + 1} = L{i + 1} * F{i + 1}")
        parent = child
        F_prev = (F_p, (alpha, 0.0, theta0))
    return u.text()


def puma560():
    inertials = mdh_inertials_from_std(PUMA_STD_DH, PUMA_STD_LINKS)
    for i, ((m, com, I), (ecom, eI)) in enumerate(zip(inertials, PUMA_MDH_EXPECTED)):
        assert all(abs(com[k] - ecom[k]) < 1e-12 for k in range(3)), (i, com, ecom)
        assert all(abs(I[k][k] - eI[k]) < 1e-12 for k in range(3)), (i, I, eI)
        assert all(abs(I[r][c]) < 1e-15 for r in range(3) for c in range(3) if r != c)
    rows = [(angle_txt(al), fmt(a), fmt(d), f"q{i + 1}") for i, (al, a, d) in enumerate(PUMA_MDH)]
    std_rows = [(angle_txt(al), fmt(a), fmt(d), f"q{i + 1}") for i, (al, a, d) in enumerate(PUMA_STD_DH)]
    header = f"""  PUMA 560, 6 revolute joints, fixed base, gravity -z (0, 0, -9.81).
  Generated by scripts/make_classic_robots.py; do not edit by hand.
  Source: P. Corke, Robotics Toolbox mdl_puma560 (kinematics and link dynamics, as in SymPyBotics
  sympybotics/tests/test_results.py test_puma_dh_num_geo_kin_dyn); joint limits = Corke's qlim.
  Written in MODIFIED DH (Craig): T_i = Rx(alpha_{{i-1}}) Tx(a_{{i-1}}) Rz(theta_i) Tz(d_i); link i frame on
  joint i axis. URDF joint i: origin xyz = (a_{{i-1}}, -d_i sin alpha_{{i-1}}, d_i cos alpha_{{i-1}}),
  rpy = (alpha_{{i-1}}, 0, 0), axis z.
{dh_table_text("  modified DH:", ["alpha_i-1", "a_i-1", "d_i", "theta_i"], rows)}
  Same bodies and joint variables as Corke's standard DH table
{dh_table_text("  standard DH:", ["alpha_i", "a_i", "d_i", "theta_i"], std_rows)}
  Link inertials: Corke's values (standard-DH link frames) moved into the MDH frames
  (std frame i = MDH frame i * Tx(a_i) Rx(alpha_i)); checked with Pinocchio (scripts/make_fixtures.py:
  same tau as a standard-DH model). Link 1 has mass 0 and an inertia about its joint axis only (Corke).
  No friction, no motor inertia."""
    effort = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
    velocity = [8.0, 10.0, 10.0, 5.0, 5.0, 5.0]
    qlim = [(lo * DEG, hi * DEG) for lo, hi in PUMA_QLIM_DEG]
    return write_mdh_robot("puma560", header, PUMA_MDH, inertials, qlim, effort, velocity, 0.06, 0.66)


def rx90():
    inertials = [(m, list(com), [[Ip[0], 0.0, 0.0], [0.0, Ip[1], 0.0], [0.0, 0.0, Ip[2]]])
                 for m, com, Ip in RX90_LINKS]
    rows = [(angle_txt(al), "D3" if a else "0", "RL4" if d else "0", f"q{i + 1}")
            for i, (al, a, d) in enumerate(RX90_MDH)]
    header = f"""  Staubli RX-90, 6 revolute joints, fixed base, gravity -z (0, 0, -9.81).
  Generated by scripts/make_classic_robots.py; do not edit by hand.
  Source (geometry): W. Khalil, E. Dombre, "Modeling, Identification and Control of Robots" (SYMORO example
  robot), modified DH (Khalil-Kleinfinger, T_j = Rx(alpha_j) Tx(d_j) Rz(theta_j) Tz(r_j)), D3 = RL4 = 0.45 m.
  URDF joint j: origin xyz = (d_j, -r_j sin alpha_j, r_j cos alpha_j), rpy = (alpha_j, 0, 0), axis z.
{dh_table_text("  Khalil MDH:", ["alpha_j", "d_j", "r_j", "theta_j"], rows)}
  INERTIALS ARE ILLUSTRATIVE: the source keeps the 10 standard parameters per link symbolic; the masses,
  COMs and inertias here are plausible made-up values for a ~100 kg arm (see the script), not Staubli data.
  Joint limits: Staubli RX90 data-sheet working ranges (rounded). No friction, no motor inertia."""
    effort = [150.0, 150.0, 100.0, 30.0, 30.0, 20.0]
    velocity = [6.0, 6.0, 6.0, 8.0, 8.0, 10.0]
    qlim = [(lo * DEG, hi * DEG) for lo, hi in RX90_QLIM_DEG]
    return write_mdh_robot("rx90", header, RX90_MDH, inertials, qlim, effort, velocity, 0.07, 0.5)


def stanford():
    rows = []
    for i, (al, a, d0, th0, jt) in enumerate(STANFORD_STD_DH):
        if jt == "prismatic":
            rows.append((angle_txt(al), fmt(a), f"q{i + 1}", angle_txt(th0)))
        else:
            rows.append((angle_txt(al), fmt(a), fmt(d0), f"q{i + 1}"))
    header = f"""  Stanford arm (Scheinman), 5 revolute + 1 prismatic joint (joint 3), fixed base, gravity -z (0, 0, -9.81).
  Generated by scripts/make_classic_robots.py; do not edit by hand.
  Source: petercorke/robotics-toolbox-python roboticstoolbox/models/DH/Stanford.py (commit 1bfad9de);
  kinematics from Stanford AIM-177, dynamics from Paul 1981. d6 = 0 there (older MATLAB mdl_stanford: 0.263).
  COM values as published (link 3 COM at z = -6.447 m; link 5 inertia (0.003, 0.0004, 0) is not physical).
  Standard DH: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
{dh_table_text("  standard DH:", ["alpha_i", "a_i", "d_i", "theta_i"], rows)}
  URDF link i frame L_i = (std frame i-1) * Rz(q_i) (revolute) or * Tz(q_i) (prismatic); joint i+1 origin =
  Rz(theta0_i) Tz(d0_i) Tx(a_i) Rx(alpha_i): xyz = (a_i cos theta0_i, a_i sin theta0_i, d0_i),
  rpy = (alpha_i, 0, theta0_i). Inertials moved from std frame i into L_i.
  Joint limits: illustrative, modelled on RTB qlim (prismatic 12..50 inch). No friction, no motor inertia."""
    effort = [100.0, 100.0, 200.0, 20.0, 20.0, 20.0]
    velocity = [3.0, 3.0, 1.0, 5.0, 5.0, 5.0]
    return write_std_robot("stanford", header, STANFORD_STD_DH, STANFORD_STD_LINKS, STANFORD_QLIM, effort,
                           velocity, 0.06)


def planar2r():
    rows = [(angle_txt(al), fmt(a), fmt(d0), f"q{i + 1}") for i, (al, a, d0, th0, jt) in enumerate(PLANAR2R_STD_DH)]
    header = f"""  Planar 2R arm (rod-like links, made up for this study), 2 revolute joints, fixed base.
  Generated by scripts/make_classic_robots.py; do not edit by hand.
  Source: symdyn classic robot data set (planar2r), standard DH, gravity (0, -9.81, 0) in the DH base frame.
{dh_table_text("  standard DH:", ["alpha_i", "a_i", "d_i", "theta_i"], rows)}
  URDF gravity is -z of the world, so the arm is laid in a VERTICAL plane: the fixed joint world -> base_link
  has rpy = (pi/2, 0, 0), which maps the DH base y axis to world +z (up) and the DH base z axis (the joint
  axes) to world -y. In the base frame gravity is then (0, -9.81, 0), exactly as in the source.
  URDF link i frame L_i = (std frame i-1) * Rz(q_i); joint 2 origin = Tx(a_1); inertials moved from std
  frame i into L_i (COM at the middle of each rod)."""
    return write_std_robot("planar2r", header, PLANAR2R_STD_DH, PLANAR2R_STD_LINKS, PLANAR2R_QLIM, [50.0, 30.0],
                           [5.0, 5.0], 0.03, base_rpy=(PI2, 0.0, 0.0))


ROBOTS = {"puma560": puma560, "stanford": stanford, "rx90": rx90, "planar2r": planar2r}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    outdir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(here), "robots")
    os.makedirs(outdir, exist_ok=True)
    for name, fn in ROBOTS.items():
        path = os.path.join(outdir, name + ".urdf")
        with open(path, "w") as f:
            f.write(fn())
        print("wrote", path)


if __name__ == "__main__":
    main()
