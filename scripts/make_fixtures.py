#!/usr/bin/env python3
"""Pinocchio fixtures for symdyn's own robots, in the format of tests/data/reference/fixtures/*.json.

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    python3 scripts/make_classic_robots.py && python3 scripts/make_test_robots.py
    "$PY" scripts/make_fixtures.py                 # writes tests/data/fixtures/NAME.json
    "$PY" scripts/make_fixtures.py --check-reference   # regenerates the reference fixtures in memory and
                                                       # compares them with tests/data/reference/fixtures
    "$PY" scripts/make_fixtures.py --write-reference g1 tiago_dual
                                # (re)writes tests/data/reference/fixtures/NAME.json from urdf/NAME.urdf for
                                # the named REFERENCE robots that have a description below (the eight older
                                # reference fixtures came from the shared reference set and are only checked)

Needs pin 4.1.0 and numpy. Conventions (DOF order, continuous joints, mimic projection, C, Mdot) are the
reference fixtures' `doc` block, copied verbatim. Extra checks per robot:
  * puma560: tau of robots/puma560.urdf (modified DH) == tau of a standard-DH Pinocchio model built directly
    from Corke's table and link data (scripts/make_classic_robots.py), checks.max_abs_tau_vs_standard_dh_model
  * classic robots: forward kinematics of the URDF == product of the DH transforms, checks.max_abs_fk_vs_dh
  * stress_mimic: tau, M, g, n vs the projection of the non-mimic model, checks.max_abs_*_vs_projected_full_model
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import make_classic_robots as mcr  # noqa: E402

SEED = 12345
NSTATES = 5
TOL = 1e-9

DOC = {
    "conventions": "Fixed base: the URDF root link is rigidly attached to the world (no free-flyer). Gravity is the linear acceleration [0,0,-9.81] in the world frame. Dynamics: tau = M(q) ddq + C(q,dq) dq + g(q). Fixed URDF joints are merged into their parent body (Pinocchio frames). Joint <dynamics> damping/friction, <limit effort/velocity>, transmissions and rotor inertia are NOT part of the model (armature = 0).",
    "dof_order": "All per-DOF vectors/matrices (q, dq, ddq, tau, g, n, rows/cols of M and C) use Pinocchio's velocity order 'dof_names' (depth-first traversal of the kinematic tree; this is NOT necessarily the URDF declaration order). 'urdf_dof_order' lists the movable, non-mimic joints in URDF declaration order and 'urdf_to_dof_index[k]' is the position of urdf_dof_order[k] in dof_names, i.e. x_urdf = x[urdf_to_dof_index].",
    "q_mapping": "'q' has one ANGLE (rad) or DISPLACEMENT (m) per DOF (length nv). Pinocchio's own configuration vector is 'q_pinocchio' (length nq): for revolute/prismatic joints q_pinocchio[idx_q] = q[idx_v]; for URDF 'continuous' joints Pinocchio uses an unbounded revolute joint (JointModelRUB*) with nq=2: q_pinocchio[idx_q:idx_q+2] = [cos(theta), sin(theta)] with theta = q[idx_v], and its velocity is dtheta/dt. For mimic joints (only in *_mimic fixtures) the mimic joint has no DOF: its value is multiplier * q[mimicked] + offset, and tau for the mimicked DOF is the generalized force of the reduced (constrained) system, i.e. tau_red = G^T tau_full with q_full = G q_red + offset.",
    "quantities": "tau = rnea(q,dq,ddq); M = crba(q) symmetrised from its upper triangle; g = computeGeneralizedGravity(q); C = computeCoriolisMatrix(q,dq) (Pinocchio; satisfies C dq = n and dM/dt = C + C^T); n = rnea(q,dq,0) - g (Coriolis/centrifugal vector); C_christoffel[i][j] = sum_k 0.5*(dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) dq_k from analytic dM/dq (only stored when it differs from C by more than 1e-10 anywhere; see checks.max_abs_C_minus_Christoffel). For mimic models dM/dq comes from the non-mimic model of the same URDF projected with q_full = G q + off (Pinocchio's RNEA derivatives do not support mimic joints); checks.max_abs_tau_vs_projected_full_model compares tau with G^T rnea_full(G q + off, G dq, G ddq). MIMIC CAVEAT: pin 4.1.0 computeCoriolisMatrix returns wrong entries in the row/column of a mimicked DOF (C dq != n); for mimic models 'C' is therefore G^T C_full(G q + off, G dq) G (exact for constant G, equal to the Christoffel matrix of the reduced model) and Pinocchio's raw output is kept as 'C_pinocchio_mimic_raw'. rnea, crba, computeGeneralizedGravity and nonLinearEffects ARE correct with mimic joints (checked against the projection). Mdot = dM/dt = sum_k dM/dq_k dq_k. All matrices are row-major lists of rows.",
    "precision": "float64; JSON numbers are Python repr() of the doubles, i.e. they round-trip exactly.",
}

ROBOTS = [
    # name, urdf (repo-relative), description, mimic
    ("puma560", "robots/puma560.urdf", "PUMA 560 (Corke), 6 revolute, modified-DH URDF", False),
    ("stanford", "robots/stanford.urdf", "Stanford arm (Corke RTB-python), 5 revolute + 1 prismatic", False),
    ("rx90", "robots/rx90.urdf", "Staubli RX-90 (Khalil & Dombre MDH), 6 revolute, illustrative inertials", False),
    ("planar2r", "robots/planar2r.urdf", "planar 2R in a vertical plane (joint axes along world -y)", False),
    ("stress", "tests/data/stress.urdf",
     "synthetic stress tree: 2 branches, revolute/continuous/prismatic, skew axes, fixed joints merged", False),
    ("stress_mimic", "tests/data/stress_mimic.urdf",
     "stress tree + mimic revolute j7 = 0.5 j1 + 0.1 (Pinocchio mimic=True; 6 DOF)", True),
]

REFERENCE = [
    ("double_pendulum", "2-link pendulum, 2 revolute"),
    ("double_pendulum_continuous", "same pendulum with 2 continuous joints (Pinocchio nq=4, nv=2)"),
    ("twodofs", "qbmove 2-DOF arm (asr_twodof), 2 revolute"),
    ("ur5", "Universal Robots UR5, 6 revolute"),
    ("panda_arm", ""), ("panda", ""), ("solo12", ""), ("iiwa", ""),
    # written by --write-reference (the URDFs are verbatim copies from example-robot-data 6.0.0)
    ("g1", "Unitree G1 humanoid, 29-DOF variant (g1_29dof_rev_1_0.urdf), base (pelvis) fixed: tree of 29 "
           "revolute (legs 2 x 6, waist 3, arms 2 x 7), 9 fixed; no <mimic> elements, so symdyn's default "
           "(mimic honoured) and --no-mimic give the same model"),
    ("tiago_dual", "PAL TIAGo dual (tiago_dual.urdf), base_footprint fixed: tree of 88 revolute + 10 continuous "
                   "(2 wheels, 8 caster joints; Pinocchio nq=111, nv=101) + 3 prismatic (2 wheel suspensions, "
                   "torso lift), 28 fixed: mobile base, torso, head, 2 x 7-DOF arms, 2 x 36-joint Hey5 hands; no "
                   "<mimic> elements (the hands' coupling is only in Gazebo plugins and transmissions), so symdyn's default "
                   "and --no-mimic give the same model; DOF order is Pinocchio's (children visited by joint "
                   "name), not the URDF declaration order; 3 states only (file size)"),
]
# states per reference fixture (NSTATES unless listed)
REFERENCE_NSTATES = {"tiago_dual": 3}


# ------------------------------------------------------------------------------------------------------
def parse_urdf_joints(path):
    root = ET.parse(path).getroot()
    joints = []
    for j in root.findall("joint"):
        axis = j.find("axis")
        lim = j.find("limit")
        mim = j.find("mimic")
        joints.append({
            "name": j.get("name"), "type": j.get("type"),
            "axis": [float(x) for x in axis.get("xyz").split()] if axis is not None else [1.0, 0.0, 0.0],
            "lower": float(lim.get("lower", "0")) if lim is not None else None,
            "upper": float(lim.get("upper", "0")) if lim is not None else None,
            "mimic": None if mim is None else (mim.get("joint"), float(mim.get("multiplier", "1")),
                                                float(mim.get("offset", "0"))),
        })
    return root.get("name"), joints


def to_pin_q(model, q):
    """q (one coordinate per DOF, length nv) -> Pinocchio configuration (length nq)."""
    qp = np.zeros(model.nq)
    for j in range(1, model.njoints):
        jm = model.joints[j]
        if jm.nv == 0:
            continue
        iq, iv = jm.idx_q, jm.idx_v
        if jm.nq == 2:
            qp[iq], qp[iq + 1] = math.cos(q[iv]), math.sin(q[iv])
        else:
            qp[iq] = q[iv]
    return qp


def dM_dq(model, q, nv):
    """dM/dq_k (k = tangent direction) from RNEA derivatives with zero gravity: d(M e_j)/dq."""
    m0 = model.copy()
    m0.gravity = pin.Motion.Zero()
    d = m0.createData()
    qp = to_pin_q(m0, q)
    out = np.zeros((nv, nv, nv))  # out[k][:, j] = dM[:, j]/dq_k
    for j in range(nv):
        e = np.zeros(nv)
        e[j] = 1.0
        pin.computeRNEADerivatives(m0, d, qp, np.zeros(nv), e)
        for k in range(nv):
            out[k][:, j] = d.dtau_dq[:, k]
    return out


def christoffel(dM, dq):
    nv = len(dq)
    C = np.zeros((nv, nv))
    for i in range(nv):
        for j in range(nv):
            C[i, j] = sum(0.5 * (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) * dq[k] for k in range(nv))
    return C


def dynamics(model, q, dq, ddq):
    d = model.createData()
    qp = to_pin_q(model, q)
    tau = pin.rnea(model, d, qp, dq, ddq).copy()
    Mraw = pin.crba(model, d, qp).copy()
    M = np.triu(Mraw) + np.triu(Mraw, 1).T
    g = pin.computeGeneralizedGravity(model, d, qp).copy()
    C = pin.computeCoriolisMatrix(model, d, qp, dq).copy()
    n = pin.rnea(model, d, qp, dq, np.zeros(model.nv)).copy() - g
    asym = float(np.max(np.abs(np.tril(Mraw, -1) - np.triu(Mraw, 1).T))) if model.nv > 1 else 0.0
    return qp, tau, M, g, C, n, asym


def fk_vs_dh(model, name, rng_states):
    """Max |position/rotation difference| of the last link frame vs the DH product (classic robots)."""
    def T(R, p):
        X = np.eye(4)
        X[:3, :3] = R
        X[:3, 3] = p
        return X

    def rz(t):
        return T(pin.utils.rotate("z", t), np.zeros(3))

    def rx(t):
        return T(pin.utils.rotate("x", t), np.zeros(3))

    def tx(a):
        return T(np.eye(3), [a, 0, 0])

    def tz(a):
        return T(np.eye(3), [0, 0, a])

    d = model.createData()
    worst = 0.0
    for q in rng_states:
        pin.forwardKinematics(model, d, to_pin_q(model, q))
        X = np.eye(4)
        if name in ("puma560", "rx90"):
            rows = mcr.PUMA_MDH if name == "puma560" else mcr.RX90_MDH
            for i, (al, a, dd) in enumerate(rows):
                X = X @ rx(al) @ tx(a) @ rz(q[i]) @ tz(dd)
        else:
            rows = mcr.STANFORD_STD_DH if name == "stanford" else mcr.PLANAR2R_STD_DH
            if name == "planar2r":
                X = rx(mcr.PI2)
            for i, (al, a, d0, th0, jt) in enumerate(rows):
                if jt == "prismatic":
                    X = X @ rz(th0) @ tz(d0 + q[i]) @ tx(a) @ rx(al)
                else:
                    X = X @ rz(q[i] + th0) @ tz(d0) @ tx(a) @ rx(al)
            # compare the joint-6 frame times F_6 (= std frame n) ...
            al, a, d0, th0, jt = rows[-1]
            Xl = d.oMi[model.njoints - 1].homogeneous @ rz(th0) @ tz(d0) @ tx(a) @ rx(al)
            worst = max(worst, float(np.max(np.abs(Xl - X))))
            continue
        worst = max(worst, float(np.max(np.abs(d.oMi[model.njoints - 1].homogeneous - X))))
    return worst


def puma_std_dh_model():
    """PUMA 560 straight from Corke's standard-DH table, built in Pinocchio without any URDF."""
    model = pin.Model()
    parent = 0
    placement = pin.SE3.Identity()
    for i, ((al, a, d), (m, com, Ip)) in enumerate(zip(mcr.PUMA_STD_DH, mcr.PUMA_STD_LINKS)):
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        # body frame = std frame i = joint frame * Tz(d) Tx(a) Rx(alpha)
        X = pin.SE3(pin.utils.rotate("x", al), np.array([a, 0.0, d]))
        model.appendBodyToJoint(jid, pin.Inertia(m, np.array(com), np.diag(Ip)), X)
        parent, placement = jid, X
    return model


# ------------------------------------------------------------------------------------------------------
def make_fixture(name, urdf_rel, description, mimic, urdf_abs=None, nstates=NSTATES):
    urdf_abs = urdf_abs or os.path.join(ROOT, urdf_rel)
    robot_name, ujoints = parse_urdf_joints(urdf_abs)
    model = pin.buildModelFromUrdf(urdf_abs, mimic=True) if mimic else pin.buildModelFromUrdf(urdf_abs)
    nv = model.nv
    by_name = {j["name"]: j for j in ujoints}
    moving = [j for j in range(1, model.njoints) if model.joints[j].nv > 0]
    dof_names = [None] * nv
    for j in moving:
        dof_names[model.joints[j].idx_v] = model.names[j]
    urdf_dof_order = [j["name"] for j in ujoints if j["type"] in ("revolute", "continuous", "prismatic")
                      and j["mimic"] is None] if mimic else \
        [j["name"] for j in ujoints if j["type"] in ("revolute", "continuous", "prismatic")]
    urdf_to_dof_index = [dof_names.index(n) for n in urdf_dof_order]

    joints_info, lo, hi = [], np.zeros(nv), np.zeros(nv)
    for j in range(1, model.njoints):
        jm = model.joints[j]
        uj = by_name[model.names[j]]
        info = {"name": model.names[j], "pinocchio_type": jm.shortname(), "urdf_type": uj["type"],
                "idx_q": jm.idx_q, "idx_v": jm.idx_v, "nq": jm.nq, "nv": jm.nv,
                "parent": model.names[model.parents[j]], "axis_urdf": uj["axis"]}
        if jm.nv == 0:
            mj, mult, off = uj["mimic"]
            info.update({"mimic_of": mj, "multiplier": mult, "offset": off})
            del info["idx_q"], info["idx_v"]
        elif uj["type"] == "continuous":
            info["sample_range"] = [-math.pi, math.pi]
            info["sample_range_source"] = "continuous joint: angle in [-pi,pi]"
            lo[jm.idx_v], hi[jm.idx_v] = -math.pi, math.pi
        elif uj["lower"] is None or not uj["lower"] < uj["upper"]:
            info["sample_range"] = [-math.pi, math.pi]
            info["sample_range_source"] = "default [-pi,pi] (urdf limits [%r, %r] not usable)" % (
                uj["lower"], uj["upper"])
            lo[jm.idx_v], hi[jm.idx_v] = -math.pi, math.pi
        else:
            info["sample_range"] = [uj["lower"], uj["upper"]]
            info["sample_range_source"] = "urdf limits"
            lo[jm.idx_v], hi[jm.idx_v] = uj["lower"], uj["upper"]
        joints_info.append(info)

    full = None
    if mimic:
        full = pin.buildModelFromUrdf(urdf_abs)
        nvf = full.nv
        G = np.zeros((nvf, nv))
        off = np.zeros(nvf)
        for j in range(1, full.njoints):
            nm = full.names[j]
            iv = full.joints[j].idx_v
            uj = by_name[nm]
            if uj["mimic"] is None:
                G[iv, dof_names.index(nm)] = 1.0
            else:
                mj, mult, o = uj["mimic"]
                G[iv, dof_names.index(mj)] = mult
                off[iv] = o
        full_dof_names = [None] * nvf
        for j in range(1, full.njoints):
            full_dof_names[full.joints[j].idx_v] = full.names[j]

    rng = np.random.default_rng(SEED)
    states = []
    ck = {"tau": 0.0, "taurel": 0.0, "Cdq": 0.0, "Mdot": 0.0, "Cchr": 0.0, "chrdq": 0.0, "asym": 0.0,
          "mineig": float("inf"), "proj_tau": 0.0, "proj_M": 0.0, "proj_g": 0.0, "proj_n": 0.0, "rawC": 0.0}
    qs = []
    for _ in range(nstates):
        q = rng.uniform(lo, hi)
        dq = rng.uniform(-2, 2, nv)
        ddq = rng.uniform(-2, 2, nv)
        qs.append(q)
        qp, tau, M, g, C, n, asym = dynamics(model, q, dq, ddq)
        st = {"q": q, "dq": dq, "ddq": ddq, "q_pinocchio": qp, "tau": tau, "M": M, "g": g}
        if mimic:
            qf, dqf, ddqf = G @ q + off, G @ dq, G @ ddq
            _, tauf, Mf, gf, Cf, nf, _ = dynamics(full, qf, dqf, ddqf)
            Craw = C
            C = G.T @ Cf @ G
            dMf = dM_dq(full, qf, full.nv)
            dM = [sum(G.T @ dMf[kf] @ G * G[kf, k] for kf in range(full.nv)) for k in range(nv)]
            ck["proj_tau"] = max(ck["proj_tau"], float(np.max(np.abs(tau - G.T @ tauf))))
            ck["proj_M"] = max(ck["proj_M"], float(np.max(np.abs(M - G.T @ Mf @ G))))
            ck["proj_g"] = max(ck["proj_g"], float(np.max(np.abs(g - G.T @ gf))))
            ck["proj_n"] = max(ck["proj_n"], float(np.max(np.abs(n - G.T @ nf))))
            ck["rawC"] = max(ck["rawC"], float(np.max(np.abs(Craw @ dq - n))))
        else:
            dM = dM_dq(model, q, nv)
        Mdot = sum(dM[k] * dq[k] for k in range(nv))
        Cc = christoffel(dM, dq)
        st.update({"C": C, "n": n, "Mdot": Mdot})
        if mimic:
            st["C_pinocchio_mimic_raw"] = Craw
        res = float(np.max(np.abs(M @ ddq + C @ dq + g - tau)))
        ck["tau"] = max(ck["tau"], res)
        ck["taurel"] = max(ck["taurel"], res / max(1.0, float(np.max(np.abs(tau)))))
        ck["Cdq"] = max(ck["Cdq"], float(np.max(np.abs(C @ dq - n))))
        ck["Mdot"] = max(ck["Mdot"], float(np.max(np.abs(Mdot - C - C.T))))
        ck["Cchr"] = max(ck["Cchr"], float(np.max(np.abs(C - Cc))))
        ck["chrdq"] = max(ck["chrdq"], float(np.max(np.abs(Cc @ dq - n))))
        ck["asym"] = max(ck["asym"], asym)
        ck["mineig"] = min(ck["mineig"], float(np.min(np.linalg.eigvalsh(M))))
        st["_Cc"] = Cc
        states.append(st)

    stored = ck["Cchr"] > 1e-10
    checks = {"max_abs_tau_residual": ck["tau"], "max_rel_tau_residual": ck["taurel"],
              "max_abs_Cdq_minus_n": ck["Cdq"], "max_abs_Mdot_minus_C_plus_CT": ck["Mdot"],
              "max_abs_C_minus_Christoffel": ck["Cchr"], "max_abs_Christoffel_dq_minus_n": ck["chrdq"],
              "max_abs_M_asym_raw_lower": ck["asym"], "min_eig_M": ck["mineig"], "tolerance": TOL}
    ok = (ck["tau"] < TOL and ck["Cdq"] < TOL and ck["Mdot"] < TOL and ck["chrdq"] < TOL and ck["mineig"] > 0)
    if mimic:
        checks.update({"max_abs_tau_vs_projected_full_model": ck["proj_tau"],
                       "max_abs_M_vs_projected_full_model": ck["proj_M"],
                       "max_abs_g_vs_projected_full_model": ck["proj_g"],
                       "max_abs_n_vs_projected_full_model": ck["proj_n"],
                       "max_abs_Cdq_minus_n_pinocchio_mimic_raw": ck["rawC"]})
        ok = ok and max(ck["proj_tau"], ck["proj_M"], ck["proj_g"], ck["proj_n"]) < TOL
    if name == "puma560":
        std = puma_std_dh_model()
        worst = 0.0
        for st in states:
            d = std.createData()
            t2 = pin.rnea(std, d, st["q"], st["dq"], st["ddq"])
            worst = max(worst, float(np.max(np.abs(t2 - st["tau"]))))
            M2 = pin.crba(std, d, st["q"])
            worst = max(worst, float(np.max(np.abs(np.triu(M2) + np.triu(M2, 1).T - st["M"]))))
        checks["max_abs_tau_vs_standard_dh_model"] = worst
        checks["standard_dh_model_note"] = ("tau and M of this URDF (modified DH) vs a Pinocchio model built "
                                            "directly from Corke's standard-DH table and link data")
        ok = ok and worst < TOL
    if name in ("puma560", "stanford", "rx90", "planar2r"):
        checks["max_abs_fk_vs_dh"] = fk_vs_dh(model, name, qs)
        ok = ok and checks["max_abs_fk_vs_dh"] < TOL
    checks["passed"] = bool(ok)
    checks["C_christoffel_stored"] = bool(stored)

    def L(x):
        return np.asarray(x).tolist()

    out_states = []
    for st in states:
        o = {k: L(st[k]) for k in ("q", "dq", "ddq", "q_pinocchio", "tau", "M", "g", "C", "n", "Mdot")}
        if mimic:
            o["C_pinocchio_mimic_raw"] = L(st["C_pinocchio_mimic_raw"])
        if stored:
            o["C_christoffel"] = L(st["_Cc"])
        out_states.append(o)

    moving_mass = float(sum(model.inertias[j].mass for j in range(1, model.njoints)))
    fx = {
        "name": name, "description": description, "urdf": urdf_rel, "robot_name_in_urdf": robot_name,
        "generator": "Pinocchio (pin %s) rnea, crba, computeGeneralizedGravity, computeCoriolisMatrix on the "
                     "fixed-base model" % pin.__version__,
        "pinocchio_version": pin.__version__, "numpy_version": np.__version__, "base": "fixed",
        "mimic_joints_honoured": bool(mimic), "gravity": L(model.gravity.linear), "seed": SEED,
        "sampling": "numpy.random.default_rng(seed); per state in this order: q=uniform(lo,hi) (nv), "
                    "dq=uniform(-2,2,nv), ddq=uniform(-2,2,nv)",
        "nq": model.nq, "nv": nv, "dof_names": dof_names, "urdf_dof_order": urdf_dof_order,
        "urdf_to_dof_index": urdf_to_dof_index, "joints": joints_info,
        "n_bodies_pinocchio": model.nbodies, "moving_mass": moving_mass,
        "moving_mass_note": "sum of masses carried by the joints (links welded to the world by fixed joints are "
                            "excluded)",
    }
    if mimic:
        fx["mimic"] = {
            "full_dof_names": full_dof_names,
            "G": L(G), "offset": L(off),
            "note": "q_full = G q + offset (q_full in the DOF order full_dof_names of the same URDF read without "
                    "mimic); tau = G^T tau_full(q_full, G dq, G ddq), M = G^T M_full G, g = G^T g_full, "
                    "C = G^T C_full G. Pinocchio 4.1 buildModelFromUrdf(path, mimic=True) builds the mimic joint "
                    "as JointModelMimic with nq = nv = 0."}
    fx["doc"] = DOC
    fx["checks"] = checks
    fx["states"] = out_states
    return fx


def dump(fx, path):
    with open(path, "w") as fh:
        json.dump(fx, fh, indent=1)
        fh.write("\n")


def check_reference():
    refdir = os.path.join(ROOT, "tests", "data", "reference")
    worst_all = 0.0
    for name, _ in REFERENCE:
        ref = json.load(open(os.path.join(refdir, "fixtures", name + ".json")))
        nstates = REFERENCE_NSTATES.get(name, NSTATES)
        fx = make_fixture(name, ref["urdf"], ref["description"], False,
                          os.path.join(refdir, ref["urdf"]), nstates)
        fx = json.loads(json.dumps(fx))
        worst = 0.0 if len(ref["states"]) == nstates else float("inf")
        for a, b in zip(fx["states"], ref["states"]):
            for k in ("q", "dq", "ddq", "tau", "M", "g", "C", "n", "Mdot"):
                worst = max(worst, float(np.max(np.abs(np.array(a[k]) - np.array(b[k])))))
        same_keys = list(fx.keys()) == list(ref.keys())
        meta = all(fx[k] == ref[k] for k in ("dof_names", "urdf_dof_order", "urdf_to_dof_index", "nq", "nv",
                                              "n_bodies_pinocchio", "doc"))
        print(f"reference {name}: max |diff| {worst:.3e}, same keys {same_keys}, same dof/doc {meta}")
        worst_all = max(worst_all, worst)
    return worst_all


def write_reference(names):
    """Writes tests/data/reference/fixtures/NAME.json for REFERENCE robots that have a description here."""
    refdir = os.path.join(ROOT, "tests", "data", "reference")
    descriptions = dict(REFERENCE)
    failed = []
    for name in names:
        if not descriptions.get(name):
            sys.exit(f"{name}: not a REFERENCE robot with a description in make_fixtures.py")
        urdf_rel = "urdf/" + name + ".urdf"
        fx = make_fixture(name, urdf_rel, descriptions[name], False, os.path.join(refdir, urdf_rel),
                          REFERENCE_NSTATES.get(name, NSTATES))
        path = os.path.join(refdir, "fixtures", name + ".json")
        dump(fx, path)
        c = fx["checks"]
        print(f"wrote {path}: nv={fx['nv']} states={len(fx['states'])} passed={c['passed']} "
              f"tau_res={c['max_abs_tau_residual']:.2e} Cdq-n={c['max_abs_Cdq_minus_n']:.2e} "
              f"Mdot-(C+CT)={c['max_abs_Mdot_minus_C_plus_CT']:.2e} min_eig_M={c['min_eig_M']:.3e} "
              f"{os.path.getsize(path)} bytes")
        if not c["passed"]:
            failed.append(name)
    if failed:
        print("FAILED:", failed)
        sys.exit(1)


def main():
    if "--check-reference" in sys.argv:
        w = check_reference()
        sys.exit(0 if w < 1e-12 else 1)
    if "--write-reference" in sys.argv:
        write_reference(sys.argv[sys.argv.index("--write-reference") + 1:])
        return
    outdir = os.path.join(ROOT, "tests", "data", "fixtures")
    os.makedirs(outdir, exist_ok=True)
    failed = []
    for name, urdf, desc, mimic in ROBOTS:
        fx = make_fixture(name, urdf, desc, mimic)
        path = os.path.join(outdir, name + ".json")
        dump(fx, path)
        c = fx["checks"]
        extra = {k: v for k, v in c.items() if k.endswith("model") or k.endswith("_dh") or "projected" in k
                 or "raw" in k}
        print(f"wrote {path}: passed={c['passed']} tau_res={c['max_abs_tau_residual']:.2e} "
              f"Cdq-n={c['max_abs_Cdq_minus_n']:.2e} Mdot-(C+CT)={c['max_abs_Mdot_minus_C_plus_CT']:.2e} "
              f"min_eig_M={c['min_eig_M']:.3e} {extra}")
        if not c["passed"]:
            failed.append(name)
    if failed:
        print("FAILED:", failed)
        sys.exit(1)


if __name__ == "__main__":
    main()
