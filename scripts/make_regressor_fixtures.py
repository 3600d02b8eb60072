#!/usr/bin/env python3
"""Pinocchio joint-torque regressor fixtures (issue 15), independent reference data for symdyn's regressor.

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    "$PY" scripts/make_regressor_fixtures.py        # writes tests/data/fixtures/regressor/NAME.json

Needs pin 4.1.0 and numpy. For planar2r, puma560, ur5 and panda_arm: 4 seeded states with q, dq, ddq (Pinocchio's
DOF order, checked equal to symdyn's), Y = pin.computeJointTorqueRegressor (rows = DOF, 10 columns per joint in
Pinocchio's parameter order) and tau = rnea; the parameter vectors in both conventions (theta_pinocchio from
model.inertias[j].toDynamicParameters(), theta_symdyn computed by hand from the URDF's <inertial> blocks), the
10 x 10 map P with Y_symdyn = Y_pinocchio P (block-diagonal per body), and the numerical rank of the regressor
stacked over 200 random states (the base-parameter count). Every check below must pass or the script exits 1.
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
import make_fixtures as mf  # noqa: E402  (parse_urdf_joints, to_pin_q; same sampling as the other fixtures)

SEED = 12345          # same seed and sampling as scripts/make_fixtures.py: the 4 states are the first 4 there
NSTATES = 4
RANK_SEED = 54321
RANK_NSTATES = 200
RANK_RTOL = 1e-8
TOL_TAU = 1e-10
TOL_THETA = 1e-12

ROBOTS = [
    ("planar2r", "robots/planar2r.urdf", "planar 2R in a vertical plane (joint axes along world -y)"),
    ("puma560", "robots/puma560.urdf", "PUMA 560 (Corke), 6 revolute, modified-DH URDF"),
    ("ur5", "tests/data/reference/urdf/ur5.urdf", "Universal Robots UR5, 6 revolute, 4 fixed"),
    ("panda_arm", "tests/data/reference/urdf/panda_arm.urdf", "Franka Panda arm, 7 revolute, hand and fingers "
                                                              "fixed (merged into link7)"),
]
# existing Pinocchio fixtures of the same URDFs, same seed: tau of the first 4 states must agree
OTHER_FIXTURES = {"planar2r": "tests/data/fixtures/planar2r.json", "puma560": "tests/data/fixtures/puma560.json",
                  "ur5": "tests/data/reference/fixtures/ur5.json",
                  "panda_arm": "tests/data/reference/fixtures/panda_arm.json"}

PIN_ORDER = ["m", "mc_x", "mc_y", "mc_z", "I_xx", "I_xy", "I_yy", "I_xz", "I_yz", "I_zz"]
SYM_ORDER = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"]
# symdyn parameter j (per body) is Pinocchio parameter SYM_TO_PIN[j] of the same body (no sign changes: both use
# the tensor entries, I_xy = XY = -integral of x y dm, like URDF's ixy)
SYM_TO_PIN = [4, 5, 7, 6, 8, 9, 1, 2, 3, 0]
P10 = np.zeros((10, 10))
for _j, _i in enumerate(SYM_TO_PIN):
    P10[_i, _j] = 1.0

DOC = {
    "conventions": "Fixed base (URDF root = world), gravity [0,0,-9.81] in the world frame unless stated, fixed "
                   "URDF joints merged into their parent body, no friction/armature. tau = rnea(q,dq,ddq) = "
                   "Y(q,dq,ddq) theta. States: q, dq, ddq in the DOF order dof_names (Pinocchio's velocity order; "
                   "equal to symdyn's DOF order for these robots, checked: checks.dof_order_equals_symdyn). All "
                   "joints are 1-DOF revolute here, so q is Pinocchio's configuration as is (nq = nv).",
    "Y": "Y = pin.computeJointTorqueRegressor(model, data, q, dq, ddq): nv rows (one per DOF, dof_names order), "
         "10*nv columns, column 10*k + i = Pinocchio parameter pinocchio_param_order[i] of the body of DOF k "
         "(Pinocchio joint k+1). Row-major list of rows.",
    "pinocchio_params": "theta_pinocchio = stacked model.inertias[k+1].toDynamicParameters() = [m, m c_x, m c_y, "
                        "m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz] per joint, c the centre of mass and I = I_C + "
                        "m S(c)^T S(c) = I_C + m(|c|^2 1 - c c^T) the rotational inertia ABOUT THE JOINT FRAME "
                        "ORIGIN, EXPRESSED IN THE JOINT FRAME (= the URDF child-link frame), not about the centre "
                        "of mass (checked by hand from the URDF: checks.max_abs_theta_symdyn_vs_mapped_pinocchio, "
                        "and on a synthetic inertia with distinct entries: pinocchio_order_check). I_xy etc. are "
                        "tensor entries (same sign as URDF ixy), not products of inertia with a minus sign.",
    "symdyn_params": "theta_symdyn per moving body k (DOF order): XXk, XYk, XZk, YYk, YZk, ZZk (inertia tensor "
                     "entries about the body-frame origin, in the body frame = the URDF joint frame of the body's "
                     "joint), MXk, MYk, MZk (= mass * centre of mass), Mk; links attached by fixed joints are merged "
                     "into the body (their inertia moved to the body frame with the fixed joints' origins). "
                     "Computed here from the URDF by hand (numpy, URDF rpy = Rz(y) Ry(p) Rx(r)), not from Pinocchio. "
                     "Parameter names with body index: symdyn_param_names.",
    "map": "map = P (10 x 10, rows = pinocchio_param_order, columns = symdyn_param_order): P[i][j] = 1 iff "
           "Pinocchio parameter i is symdyn parameter j; a pure permutation, no signs. For the whole robot "
           "P_full = blockdiag(P, ..., P) (one block per body, bodies in DOF order): Y_symdyn = Y_pinocchio "
           "P_full, theta_pinocchio = P_full theta_symdyn, theta_symdyn = P_full^T theta_pinocchio. "
           "Equivalently Y_symdyn[:, 10k + j] = Y_pinocchio[:, 10k + symdyn_to_pinocchio_index[j]].",
    "base_rank": "numerical rank of the regressor stacked over 200 random states (rng seed rank_seed, same "
                 "sampling as the states), SVD, singular values > 1e-8 * sigma_max counted: the number of base "
                 "parameters (what SymPyBotics computes). base_rank_sigma gives sigma_r/sigma_max and "
                 "sigma_(r+1)/sigma_max around the cut (the gap).",
    "sampling": "numpy.random.default_rng(seed); per state in this order: q=uniform(lo,hi) (nv), "
                "dq=uniform(-2,2,nv), ddq=uniform(-2,2,nv); lo/hi = URDF limits ([-pi,pi] if continuous or "
                "unusable), as scripts/make_fixtures.py: the 4 states are the first 4 states of the other "
                "Pinocchio fixture of the same URDF (checks.max_abs_tau_q_vs_other_fixture).",
    "numerics_note": "symdyn's numeric mode snaps sin/cos of rpy angles within 1e-9 of a multiple of pi/2 (ur5's "
                     "1.57079632679 is 4.9e-12 off pi/2); Pinocchio and this script use the angles as written, so "
                     "values from symdyn's numeric parameters may differ from these at the ~1e-11 level.",
    "precision": "float64; JSON numbers are Python repr() of the doubles (exact round trip).",
}


# ------------------------------------------------------------------------------------------------------
def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def origin_of(el):
    o = el.find("origin") if el is not None else None
    xyz = [float(v) for v in o.get("xyz", "0 0 0").split()] if o is not None else [0.0, 0.0, 0.0]
    rpy = [float(v) for v in o.get("rpy", "0 0 0").split()] if o is not None else [0.0, 0.0, 0.0]
    return np.array(xyz), rpy_matrix(*rpy)


def urdf_tree(path):
    """Links' inertials (in the link frame) and the joints (declaration order) of a URDF, by hand."""
    root = ET.parse(path).getroot()
    links = {}
    for ln in root.findall("link"):
        ine = ln.find("inertial")
        if ine is None:
            links[ln.get("name")] = None
            continue
        p, R = origin_of(ine)
        m = float(ine.find("mass").get("value"))
        a = {k: float(ine.find("inertia").get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        Ii = np.array([[a["ixx"], a["ixy"], a["ixz"]], [a["ixy"], a["iyy"], a["iyz"]],
                       [a["ixz"], a["iyz"], a["izz"]]])
        links[ln.get("name")] = (m, p, R @ Ii @ R.T)   # mass, COM, inertia about the COM, all in link axes
    joints = []
    for j in root.findall("joint"):
        p, R = origin_of(j)
        joints.append({"name": j.get("name"), "type": j.get("type"), "parent": j.find("parent").get("link"),
                       "child": j.find("child").get("link"), "p": p, "R": R})
    return links, joints


def symdyn_bodies(path):
    """symdyn's moving bodies by hand: DOF order (depth-first, children in URDF declaration order) and the 10
    parameters of each (fixed children merged), about the body-frame origin in the body (joint) frame."""
    links, joints = urdf_tree(path)
    children = {}
    for j in joints:
        children.setdefault(j["parent"], []).append(j)
    childset = {j["child"] for j in joints}
    roots = [ln for ln in links if ln not in childset]
    assert len(roots) == 1, roots
    order, params = [], []

    def contribution(link, p, R):
        """10 symdyn parameters of `link` whose frame is at (p, R) in the body frame."""
        if links[link] is None:
            return np.zeros(10)
        m, c0, Ic0 = links[link]
        c = p + R @ c0
        Ic = R @ Ic0 @ R.T
        J = Ic + m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))   # parallel axis theorem
        return np.array([J[0, 0], J[0, 1], J[0, 2], J[1, 1], J[1, 2], J[2, 2], m * c[0], m * c[1], m * c[2], m])

    def merged(link, p, R):
        """link plus everything welded to it by fixed joints, in the frame where link sits at (p, R)."""
        th = contribution(link, p, R)
        for j in children.get(link, []):
            if j["type"] == "fixed":
                th = th + merged(j["child"], p + R @ j["p"], R @ j["R"])
        return th

    def visit(link):
        for j in children.get(link, []):
            if j["type"] in ("revolute", "continuous", "prismatic"):
                order.append(j["name"])
                params.append(merged(j["child"], np.zeros(3), np.eye(3)))
            visit(j["child"])

    visit(roots[0])
    return order, params


def sample_limits(model, path):
    _, ujoints = mf.parse_urdf_joints(path)
    by_name = {j["name"]: j for j in ujoints}
    lo, hi = np.zeros(model.nv), np.zeros(model.nv)
    for j in range(1, model.njoints):
        jm = model.joints[j]
        uj = by_name[model.names[j]]
        if uj["type"] == "continuous" or uj["lower"] is None or not uj["lower"] < uj["upper"]:
            lo[jm.idx_v], hi[jm.idx_v] = -math.pi, math.pi
        else:
            lo[jm.idx_v], hi[jm.idx_v] = uj["lower"], uj["upper"]
    return lo, hi


def regressor(model, q, dq, ddq):
    d = model.createData()
    qp = mf.to_pin_q(model, q)
    Y = pin.computeJointTorqueRegressor(model, d, qp, dq, ddq).copy()
    tau = pin.rnea(model, model.createData(), qp, dq, ddq).copy()
    return Y, tau


def unit_column_check(model, q, dq, ddq, Y, theta):
    """Each regressor column recomputed from rnea alone: rnea is linear in the parameters, so column c equals
    rnea(theta + e_c) - rnea(theta) (theta = the model's own parameters, body mass set to 1 if it is 0; a
    mass-0 parameter vector cannot be an Inertia, so unit vectors alone are not used). Independent of the regressor routine. NaN counts as a failure."""
    m1 = model.copy()
    qp = mf.to_pin_q(model, q)
    worst = 0.0
    for j in range(1, model.njoints):
        th = theta[10 * (j - 1):10 * j].copy()
        if th[0] <= 0.0:        # PUMA 560 link 1 has mass 0 (Corke): shift the base point of the difference
            th[0] = 1.0
        m1.inertias[j] = pin.Inertia.FromDynamicParameters(th)
        tau0 = pin.rnea(m1, m1.createData(), qp, dq, ddq).copy()
        for i in range(10):
            e = np.zeros(10)
            e[i] = 1.0
            m1.inertias[j] = pin.Inertia.FromDynamicParameters(th + e)
            col = pin.rnea(m1, m1.createData(), qp, dq, ddq) - tau0
            err = np.abs(col - Y[:, 10 * (j - 1) + i])
            worst = float("inf") if not np.all(np.isfinite(err)) else max(worst, float(np.max(err)))
        m1.inertias[j] = model.inertias[j]
    return worst


def base_rank(model, lo, hi, seed=RANK_SEED):
    rng = np.random.default_rng(seed)
    nv = model.nv
    rows = []
    for _ in range(RANK_NSTATES):
        q = rng.uniform(lo, hi)
        dq = rng.uniform(-2, 2, nv)
        ddq = rng.uniform(-2, 2, nv)
        rows.append(regressor(model, q, dq, ddq)[0])
    W = np.vstack(rows)
    s = np.linalg.svd(W, compute_uv=False)
    r = int(np.sum(s > RANK_RTOL * s[0]))
    gap = {"sigma_max": float(s[0]), "sigma_r_over_max": float(s[r - 1] / s[0]),
           "sigma_r_plus_1_over_max": float(s[r] / s[0]) if r < len(s) else 0.0}
    return r, gap, W


def pinocchio_order_check():
    """toDynamicParameters on a synthetic inertia with distinct entries: order, signs and reference point."""
    m, c = 2.0, np.array([0.1, -0.2, 0.3])
    Ic = np.array([[0.5, 0.01, 0.02], [0.01, 0.6, 0.03], [0.02, 0.03, 0.7]])
    v = pin.Inertia(m, c, Ic).toDynamicParameters()
    J = Ic + m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
    hand = np.array([m, *(m * c), J[0, 0], J[0, 1], J[1, 1], J[0, 2], J[1, 2], J[2, 2]])
    err = float(np.max(np.abs(v - hand)))
    about_com = np.array([m, *(m * c), Ic[0, 0], Ic[0, 1], Ic[1, 1], Ic[0, 2], Ic[1, 2], Ic[2, 2]])
    return {"input": {"mass": m, "com": c.tolist(), "I_about_com": Ic.tolist()},
            "toDynamicParameters": v.tolist(),
            "hand_about_origin": hand.tolist(),
            "max_abs_diff_vs_hand_about_origin": err,
            "max_abs_diff_vs_inertia_about_com": float(np.max(np.abs(v - about_com))),
            "note": "pin.Inertia(m, c, I_C) (I_C about the centre of mass): toDynamicParameters equals "
                    "[m, m c, J_xx, J_xy, J_yy, J_xz, J_yz, J_zz] with J = I_C + m(|c|^2 1 - c c^T) about the "
                    "frame origin (diff ~0), not I_C (diff = the parallel-axis terms)."}, err


def planar2r_grouping(Ws_plane, Ws_normal):
    """Hand-derived base parameters of the planar 2R (a1 = 0.5, parallel z axes, symdyn/URDF joint frames):
    checks Y_symdyn = Y_b B on the 200 stacked states, B the 6 x 20 (or 4 x 20) grouping matrix."""
    idx = {n: 10 * (k - 1) + SYM_ORDER.index(n[:-1]) for k in (1, 2) for n in [p + str(k) for p in SYM_ORDER]}
    a1 = 0.5
    cases = {
        "gravity_in_plane": (Ws_plane, [("ZZ1R", {"ZZ1": 1, "M2": a1 ** 2}), ("MX1R", {"MX1": 1, "M2": a1}),
                                        ("MY1", {"MY1": 1}), ("ZZ2", {"ZZ2": 1}), ("MX2", {"MX2": 1}),
                                        ("MY2", {"MY2": 1})]),
        "gravity_normal": (Ws_normal, [("ZZ1R", {"ZZ1": 1, "M2": a1 ** 2}), ("ZZ2", {"ZZ2": 1}),
                                       ("MX2", {"MX2": 1}), ("MY2", {"MY2": 1})]),
    }
    out = {"note": "Y_b = the symdyn columns of the base parameters' leading standard parameter (ZZ1, MX1, MY1, ZZ2, "
                   "MX2, MY2); B[b][p] = coefficient of standard parameter p in base parameter b; checked: "
                   "max |Y_symdyn - Y_b B| over the 200 stacked states (all 20 standard parameters, so every "
                   "other parameter has no effect)."}
    for case, (W, base) in cases.items():
        B = np.zeros((len(base), 20))
        for b, (_, comb) in enumerate(base):
            for n, c in comb.items():
                B[b, idx[n]] = c
        Yb = W[:, [idx[list(comb)[0]] for _, comb in base]]
        out[case] = {"base_parameters": ["%s = %s" % (n, " + ".join(("%r*%s" % (c, p)) if c != 1 else p
                                                                     for p, c in comb.items()))
                                         for n, comb in base],
                     "count": len(base), "max_abs_Ysymdyn_minus_Yb_B": float(np.max(np.abs(W - Yb @ B)))}
    return out


def L(x):
    return np.asarray(x).tolist()


def make(name, urdf_rel, description):
    path = os.path.join(ROOT, urdf_rel)
    model = pin.buildModelFromUrdf(path)
    nv = model.nv
    assert model.nq == nv and all(model.joints[j].nv == 1 for j in range(1, model.njoints))
    assert all(model.joints[j].idx_v == j - 1 for j in range(1, model.njoints))
    dof_names = [model.names[j] for j in range(1, model.njoints)]
    sym_order, sym_params = symdyn_bodies(path)
    dof_same = sym_order == dof_names
    lo, hi = sample_limits(model, path)

    theta_pin = np.concatenate([model.inertias[j].toDynamicParameters() for j in range(1, model.njoints)])
    theta_sym = np.concatenate(sym_params)
    Pfull = np.kron(np.eye(nv), P10)
    theta_err = float(np.max(np.abs(theta_sym - Pfull.T @ theta_pin)))
    # the same comparison the other way round and per body, relative to the parameter size
    theta_err_fwd = float(np.max(np.abs(Pfull @ theta_sym - theta_pin)))

    rng = np.random.default_rng(SEED)
    states = []
    ck = {"ytau": 0.0, "ytaurel": 0.0, "ysym": 0.0, "unit": 0.0, "other": 0.0}
    other = json.load(open(os.path.join(ROOT, OTHER_FIXTURES[name])))
    assert other["dof_names"] == dof_names
    for s in range(NSTATES):
        q = rng.uniform(lo, hi)
        dq = rng.uniform(-2, 2, nv)
        ddq = rng.uniform(-2, 2, nv)
        Y, tau = regressor(model, q, dq, ddq)
        r = float(np.max(np.abs(Y @ theta_pin - tau)))
        ck["ytau"] = max(ck["ytau"], r)
        ck["ytaurel"] = max(ck["ytaurel"], r / max(1.0, float(np.max(np.abs(tau)))))
        ck["ysym"] = max(ck["ysym"], float(np.max(np.abs((Y @ Pfull) @ theta_sym - tau))))
        ck["unit"] = max(ck["unit"], unit_column_check(model, q, dq, ddq, Y, theta_pin))
        ost = other["states"][s]
        ck["other"] = max(ck["other"], float(np.max(np.abs(np.array(ost["tau"]) - tau))),
                          float(np.max(np.abs(np.array(ost["q"]) - q))))
        states.append({"q": L(q), "dq": L(dq), "ddq": L(ddq), "tau": L(tau), "Y": L(Y)})

    rank, gap, W = base_rank(model, lo, hi)
    shape = W.shape
    fx = {
        "name": name, "description": description, "urdf": urdf_rel,
        "generator": "Pinocchio (pin %s) computeJointTorqueRegressor and rnea on the fixed-base model; "
                     "scripts/make_regressor_fixtures.py" % pin.__version__,
        "pinocchio_version": pin.__version__, "numpy_version": np.__version__, "base": "fixed",
        "gravity": L(model.gravity.linear), "seed": SEED, "rank_seed": RANK_SEED,
        "nv": nv, "dof_names": dof_names, "symdyn_dof_order_by_hand": sym_order,
        "n_params": 10 * nv,
        "pinocchio_param_order": PIN_ORDER,
        "symdyn_param_order": SYM_ORDER,
        "symdyn_param_names": ["%s%d" % (p, k + 1) for k in range(nv) for p in SYM_ORDER],
        "map": L(P10),
        "symdyn_to_pinocchio_index": SYM_TO_PIN,
        "theta_pinocchio": L(theta_pin),
        "theta_symdyn": L(theta_sym),
        "base_rank": rank,
        "base_rank_sigma": gap,
        "base_rank_stacked_shape": list(shape),
    }
    if name == "planar2r":
        # gravity along the joint axes (normal to the plane of motion): joint axes are base z = world -y
        axis_world = pin.SE3(model.jointPlacements[1]).rotation @ np.array([0.0, 0.0, 1.0])
        mn = model.copy()
        axis_world[np.abs(axis_world) < 1e-12] = 0.0   # Rx(pi/2) z = (0, -1, 6e-17): exactly world -y
        mn.gravity = pin.Motion(9.81 * axis_world, np.zeros(3))
        rank_n, gap_n, Wn = base_rank(mn, lo, hi)
        fx["base_grouping_check"] = planar2r_grouping(W @ Pfull, Wn @ Pfull)
        ok_group = all(v["max_abs_Ysymdyn_minus_Yb_B"] < 1e-12 for v in fx["base_grouping_check"].values()
                       if isinstance(v, dict))
        fx["base_rank_gravity_in_plane"] = rank
        fx["base_rank_gravity_normal"] = rank_n
        fx["base_rank_gravity_normal_sigma"] = gap_n
        fx["gravity_normal"] = L(mn.gravity.linear)
        fx["base_rank_note"] = ("base_rank = base_rank_gravity_in_plane: the robot as given (world gravity "
                                "[0,0,-9.81], joint axes along world -y, so gravity lies in the plane of motion); "
                                "base_rank_gravity_normal: model.gravity set to gravity_normal (9.81 along the "
                                "joint axes), where the first moments of link 1 drop out. Expected by hand: "
                                "in plane 6 (ZZ1R, MX1R, MY1, ZZ2, MX2, MY2 with ZZ1R = ZZ1 + 0.5^2 M2, "
                                "MX1R = MX1 + 0.5 M2), normal 4 (ZZ1R, ZZ2, MX2, MY2); checked in base_grouping_check.")
        fx["symdyn_hand_example"] = {
            "body": "link1 of planar2r", "urdf_inertial": {"mass": 1.2, "com": [0.25, 0, 0],
                                                            "I_about_com_diag": [0.0005, 0.025, 0.025]},
            "about_joint_origin": "XX = 0.0005, YY = 0.025 + 1.2*0.25^2 = 0.1, ZZ = 0.1, MX = 0.3, M = 1.2",
            "theta_symdyn_body1": L(theta_sym[:10]), "theta_pinocchio_body1": L(theta_pin[:10])}
    order_check, order_err = pinocchio_order_check()
    checks = {
        "dof_order_equals_symdyn": bool(dof_same),
        "max_abs_Y_theta_minus_tau": ck["ytau"], "max_rel_Y_theta_minus_tau": ck["ytaurel"],
        "max_abs_Y_P_theta_symdyn_minus_tau": ck["ysym"],
        "max_abs_theta_symdyn_vs_mapped_pinocchio": theta_err,
        "max_abs_P_theta_symdyn_vs_theta_pinocchio": theta_err_fwd,
        "max_abs_Y_column_vs_rnea_unit_parameter": ck["unit"],
        "max_abs_tau_q_vs_other_fixture": ck["other"], "other_fixture": OTHER_FIXTURES[name],
        "pinocchio_order_check_max_abs": order_err,
        "tolerances": {"Y_theta_minus_tau": TOL_TAU, "theta": TOL_THETA, "Y_column": 1e-12,
                       "other_fixture": 1e-12, "Y_column_note": "rnea(theta + e_c) - rnea(theta): rounding of tau"},
    }
    ok = (dof_same and ck["ytau"] < TOL_TAU and ck["ysym"] < TOL_TAU and theta_err < TOL_THETA
          and theta_err_fwd < TOL_THETA and ck["unit"] < 1e-12 and ck["other"] < 1e-12 and order_err < 1e-15)
    if name == "planar2r":
        checks["planar2r_grouping_ok"] = bool(ok_group)
        ok = ok and ok_group
    checks["passed"] = bool(ok)
    fx["pinocchio_order_check"] = order_check
    fx["doc"] = DOC
    fx["checks"] = checks
    fx["states"] = states
    return fx


def main():
    outdir = os.path.join(ROOT, "tests", "data", "fixtures", "regressor")
    os.makedirs(outdir, exist_ok=True)
    failed = []
    for name, urdf, desc in ROBOTS:
        fx = make(name, urdf, desc)
        path = os.path.join(outdir, name + ".json")
        with open(path, "w") as fh:
            json.dump(fx, fh, indent=1)
            fh.write("\n")
        c = fx["checks"]
        extra = ""
        if name == "planar2r":
            extra = " (gravity in plane %d, normal %d)" % (fx["base_rank_gravity_in_plane"],
                                                           fx["base_rank_gravity_normal"])
        print(f"wrote {path}: passed={c['passed']} dof_same={c['dof_order_equals_symdyn']} "
              f"|Y th - tau|={c['max_abs_Y_theta_minus_tau']:.2e} "
              f"|Y P ths - tau|={c['max_abs_Y_P_theta_symdyn_minus_tau']:.2e} "
              f"|ths - P^T thp|={c['max_abs_theta_symdyn_vs_mapped_pinocchio']:.2e} "
              f"|Ycol - rnea(e)|={c['max_abs_Y_column_vs_rnea_unit_parameter']:.2e} "
              f"other={c['max_abs_tau_q_vs_other_fixture']:.2e} "
              f"rank={fx['base_rank']}{extra} gap={fx['base_rank_sigma']} {os.path.getsize(path)} bytes")
        if not c["passed"]:
            failed.append(name)
    if failed:
        print("FAILED:", failed)
        sys.exit(1)


if __name__ == "__main__":
    main()
