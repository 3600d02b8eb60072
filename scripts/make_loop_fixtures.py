#!/usr/bin/env python3
"""Pinocchio reference data for symdyn's closed kinematic chains (issue 11).

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    "$PY" scripts/make_loop_fixtures.py            # writes tests/data/fixtures/loops/NAME.json
    "$PY" scripts/make_loop_fixtures.py fourbar    # only the named mechanisms
    "$PY" scripts/make_loop_fixtures.py --check    # regenerates in memory, compares with the files (exit 1 if
                                                   # they differ beyond 1e-12 or a check fails)

Needs pin 4.1.0 and numpy. The mechanisms are tests/data/loops/NAME.urdf: a spanning tree in plain URDF plus
loop-closing elements (Isaac Sim's <loop_joint>, Drake's <drake:ball_constraint>) and ROS <transmission>s
naming the driven joints. This script reads those elements itself (xml.etree; Pinocchio's URDF parser sees only
the tree), builds the fixed-base tree model with pin.buildModelFromUrdf, one RigidConstraintModel per loop
(CONTACT_3D on the two anchor points; see DOC), and for each of NSTATES random states:

  1. q: the driven joints sampled, the passive ones solved on the closure by Gauss-Newton (to 1e-14), by
     continuation from a nominal closed configuration so every state is in the same assembly mode;
  2. dq: driven velocities sampled, passive ones from J_p dq_p = -J_a dq_a;
  3. ddq: driven torques sampled (passive torques 0), pin.constraintDynamics; checked against an independent
     KKT solve in world-frame rows, the acceleration constraint J ddq + Jdot dq = 0, and
     tau = rnea(q, dq, ddq) - J^T lambda = (tau_a at driven joints, 0 at passive ones);
  4. q_guess: q with every passive joint perturbed by 2-5 degrees (2-5 mm for prismatic ones), checked to
     converge back to q by the same Newton iteration with the driven joints held.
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
URDF_DIR = "tests/data/loops"
OUT_DIR = "tests/data/fixtures/loops"

SEED = 20240611
NSTATES = 5
DRAKE_NS = "http://drake.mit.edu"

# tolerances the fixtures are checked against (the brief of issue 11's reference data)
TOL_CLOSURE = 1e-12      # closure residual at q (every row, axis rows of revolute loops included)
TOL_NEWTON = 1e-14       # Newton stops when the max-norm of the retained residual rows is below this
TOL_VEL = 1e-12          # J dq
TOL_ACC = 1e-9           # J ddq + Jdot dq
TOL_TAU = 1e-9           # rnea - J^T lambda vs (tau_a, 0)
TOL_POWER = 1e-11        # tau_a . dq_a vs dq . (M ddq + C dq + g)
TOL_DDQ = 1e-9           # Pinocchio's ddq vs the independent KKT solve
TOL_GUESS = 1e-10        # Newton from q_guess returns to q
MIN_SIGMA = 1e-2         # smallest singular value of J_passive accepted at a state (non-singular states)

# Mechanisms: the driven joints' nominal values and sampling half-widths, and a rough guess of the passive
# joints at the nominal point (Newton closes it; the result fixes the assembly mode of every state).
MECHANISMS = {
    "fourbar": dict(
        description="planar four-bar (crank-rocker) in the x-z plane, joints about +y; tree base->crank->"
                    "coupler(->coupler_tip, fixed) and base->rocker; revolute loop 'close' coupler_tip-rocker",
        nominal={"crank": 0.0},
        half_width={"crank": math.pi},  # the crank turns fully (Grashof)
        passive_guess={"coupler": -1.2, "rocker": -1.9},
        tau_scale=0.5,
    ),
    "slider_crank": dict(
        description="offset slider-crank on a slide inclined 0.2 rad, x-z plane, joints about +y; tree "
                    "base->crank->rod and base->slider (prismatic); revolute loop 'close' rod-slider",
        nominal={"crank": 0.0},
        half_width={"crank": math.pi},
        passive_guess={"rod": 0.0, "slider": 0.33},
        tau_scale=0.3,
    ),
    "spatial": dict(
        description="two 3R arms (yaw z, shoulder y, elbow y; arm B's yaw axis tilted 0.2 rad about x) whose "
                    "tips are joined by the spherical loop 'ball'",
        nominal={"a_yaw": 0.45, "a_shoulder": -0.9, "b_yaw": -0.45},
        half_width={"a_yaw": 0.25, "a_shoulder": 0.25, "b_yaw": 0.25},
        passive_guess={"a_elbow": 1.5, "b_shoulder": -0.9, "b_elbow": 1.5},
        tau_scale=2.0,
    ),
    "delta": dict(
        description="Delta-like 3-RRS parallel mechanism: three legs (shoulder, elbow) 120 degrees apart, leg 1 "
                    "carries the platform through a 3R wrist and a fixed mount, legs 2 and 3 closed by ball "
                    "joints (loop_joint 'leg_2', drake:ball_constraint 'ball_constraint_1')",
        nominal={"shoulder_1": 0.5, "shoulder_2": 0.5, "shoulder_3": 0.5},
        half_width={"shoulder_1": 0.25, "shoulder_2": 0.25, "shoulder_3": 0.25},
        passive_guess={"elbow_1": 1.7, "wrist_y": 0.0, "wrist_x": 0.0, "wrist_z": 0.0,
                       "elbow_2": 1.7, "elbow_3": 1.7},
        tau_scale=2.0,
    ),
}

DOC = {
    "conventions": "Fixed base: the URDF root link is the world frame (gravity [0,0,-9.81] in it). Tree "
                   "dynamics as Pinocchio builds it from the URDF (fixed joints merged into their parent body, "
                   "no damping/friction/armature). Every per-joint quantity is an object keyed by joint name "
                   "(order does not matter); 'tree_joints' lists the moving tree joints in Pinocchio's DOF order "
                   "(depth-first, children in URDF declaration order), which is symdyn's DOF order. All joints "
                   "are revolute (rad) or prismatic (m); Pinocchio's nq = nv.",
    "loops": "A loop joint joins anchor frame 1 (pose 'xyz1','rpy1' in link1's URDF link frame) and anchor "
             "frame 2 (on link2). spherical: the anchor points coincide (3 rows); revolute: also the axis "
             "(in anchor frame 1, the same local axis in anchor frame 2) agrees (5 rows); fixed: the frames "
             "agree (6 rows). drake:ball_constraint is spherical with link1 = body_A, xyz1 = p_AP, link2 = "
             "body_B, xyz2 = p_BQ, rpy 0, named ball_constraint_K (K = 1, 2, ... in document order, as "
             "symdyn's reader names them). Rows here are WORLD-frame components of p1 - p2 (p_i the anchor "
             "point of link i): NAME.x, NAME.y, NAME.z; rows that vanish identically (checked on random tree "
             "configurations, closed or not) are dropped, so the planar loops keep NAME.x and NAME.z (their "
             "y row and their two axis rows are identically zero). 'loops[].rows' are the rows kept.",
    "lambda": "tau = rnea(q, dq, ddq) - J^T lambda, J = d(p1 - p2)/dq in world components over the kept rows; "
              "tau is tau_active at the driven joints and 0 at the passive ones. So lambda is the force the "
              "loop exerts on link1 at its anchor point (and -lambda on link2), world components. It is "
              "obtained by least squares from Pinocchio's ddq (J^T has full column rank at every state; "
              "checks.tau_residual is that fit's residual) and cross-checked against the KKT solve and "
              "Pinocchio's own multipliers (data.lambda_c, which are the same force in the anchor-1 frame: "
              "R1 lambda_c = lambda, stored as 'lambda_pinocchio_local' per loop, and R1 lambda_c itself over the kept "
              "rows as 'lambda_pinocchio_world').",
    "pinocchio": "pin.buildModelFromUrdf(path) (fixed base); per loop RigidConstraintModel(CONTACT_3D, model, "
                 "joint1, placement1, joint2, placement2, LOCAL) with joint_i = parent joint of link_i's "
                 "body frame and placement_i = model.frames[link_i].placement * SE3(rpy_i, xyz_i) (so links "
                 "merged by fixed joints are handled); for the planar revolute loops the 3D point contact is "
                 "equivalent to the revolute loop (the axis rows vanish) but its y row is identically zero, so "
                 "the constraint Jacobian is rank deficient: constraintDynamics is called with "
                 "ProximalSettings(1e-14, mu, 200) (mu below), which converges to the unique ddq. "
                 "initConstraintDynamics, then constraintDynamics(model, data, q, dq, tau, cmodels, cdatas, "
                 "prox). Baumgarte gains are Pinocchio's defaults (0), irrelevant at consistent states. "
                 "Quirks (pin 4.1.0): initConstraintDynamics takes the constraint datas too (4 arguments); "
                 "constraintDynamics without ProximalSettings, or with mu = 0, returns NaN for the planar "
                 "loops (rank-deficient CONTACT_3D) without raising; data.lambda_c is per loop the force on "
                 "link1 in the anchor-1 frame, with M ddq + h = tau + Jc^T lambda_c.",
    "states": "q: driven joints uniform in nominal +- half_width (within the URDF limits), passive joints by "
              "Gauss-Newton on the kept closure rows (lstsq steps, stop at max |residual| < 1e-14) along a "
              "20-step continuation from the nominal closed configuration (same assembly mode for all states); "
              "passive values are checked to lie within their URDF limits and J_passive (square) to have its "
              "smallest singular value above 1e-2. q_guess: q with every passive joint moved by 2-5 degrees "
              "(2-5 mm if prismatic), random sign; driven joints unchanged; Newton from it with the driven "
              "joints held returns q (checks.q_guess_newton_error). dq: driven uniform(-2, 2) rad/s "
              "(uniform(-0.2, 0.2) m/s if prismatic), passive from J_p dq_p = -J_a dq_a. tau_active: "
              "tau_scale * uniform(-1, 1) N m (N if prismatic; tau_scale below).",
    "checks": "per state: jacobian_vs_finite_difference, jdot_dq_vs_finite_difference = max |J - central "
              "differences of the residual (h = 1e-6)|, max |Jdot dq - central differences of J dq along dq|; "
              "anchor_fk_vs_urdf = max |anchor point from Pinocchio's frames - the same point "
              "from an independent product of the URDF's joint transforms| at q and q_guess; residual_max = max |closure residual| at q over every row (dropped rows and the "
              "axis rows of revolute loops included); velocity_residual = max |J dq|; "
              "acceleration_residual = max |J ddq + Jdot dq| (Jdot dq = difference of the anchor points' "
              "classical accelerations at ddq = 0, world frame, computed independently of the constraint "
              "models); tau_residual = max |rnea(q,dq,ddq) - J^T lambda - (tau_a, 0)|; ddq_vs_kkt = max "
              "|ddq - ddq_kkt| with ddq_kkt from [[M, -J^T], [J, 0]] [ddq; lambda] = [(tau_a,0) - h; "
              "-Jdot dq] (h = rnea(q,dq,0)); lambda_vs_kkt, lambda_vs_pinocchio likewise; power_balance: "
              "tau_a . dq_a vs dq . (M ddq + C dq + g) with M = crba, C = computeCoriolisMatrix, g = "
              "computeGeneralizedGravity (equal because J dq = 0).",
    "precision": "float64; JSON numbers are Python repr() of the doubles (they round-trip exactly).",
}


# ------------------------------------------------------------------------------------------------------
# the loop elements and transmissions


def _vec3(s, what):
    if s is None:
        return [0.0, 0.0, 0.0]
    xs = [float(t) for t in s.split()]
    if len(xs) != 3 or not all(math.isfinite(x) for x in xs):
        raise ValueError(f"{what}: three finite numbers expected, got {s!r}")
    return xs


def read_loop_elements(path):
    """Loops (document order) and driven joints (document order) of a URDF with loop-closing elements."""
    root = ET.parse(path).getroot()
    loops, active = [], []
    n_ball = 0
    for e in root:
        tag = e.tag
        if tag == "loop_joint":
            name = e.get("name")
            kind = e.get("type")
            if kind not in ("spherical", "revolute", "fixed"):
                raise ValueError(f"loop_joint {name}: unsupported type {kind!r}")
            l1, l2 = e.find("link1"), e.find("link2")
            ax = e.find("axis")
            loops.append(dict(
                name=name, type=kind, element="loop_joint",
                link1=l1.get("link"), xyz1=_vec3(l1.get("xyz"), name), rpy1=_vec3(l1.get("rpy"), name),
                link2=l2.get("link"), xyz2=_vec3(l2.get("xyz"), name), rpy2=_vec3(l2.get("rpy"), name),
                axis=_vec3(ax.get("xyz"), name) if (kind == "revolute") else None,
            ))
        elif tag in (f"{{{DRAKE_NS}}}ball_constraint", "drake:ball_constraint"):
            n_ball += 1
            name = f"ball_constraint_{n_ball}"

            def child(t):
                for c in e:
                    if c.tag in (f"{{{DRAKE_NS}}}ball_constraint_{t}", f"drake:ball_constraint_{t}"):
                        return c
                raise ValueError(f"drake:ball_constraint {n_ball}: no ball_constraint_{t}")

            loops.append(dict(
                name=name, type="spherical", element="drake:ball_constraint",
                link1=child("body_A").get("name"), xyz1=_vec3(child("p_AP").get("value"), name),
                rpy1=[0.0, 0.0, 0.0],
                link2=child("body_B").get("name"), xyz2=_vec3(child("p_BQ").get("value"), name),
                rpy2=[0.0, 0.0, 0.0], axis=None,
            ))
        elif tag == "transmission":
            for j in e.findall("joint"):
                if j.get("name") not in active:
                    active.append(j.get("name"))
    return loops, active


def urdf_anchor_fk(path, loops):
    """Independent forward kinematics from the URDF text: q (dict by joint name) -> world position of every
    loop's two anchor points, by the product of the joints' origin transforms and motions (fixed joints too)."""
    root = ET.parse(path).getroot()
    joints = {}
    for j in root.findall("joint"):
        o = j.find("origin")
        a = j.find("axis")
        T = np.eye(4)
        if o is not None:
            T[:3, :3] = pin.rpy.rpyToMatrix(np.array(_vec3(o.get("rpy"), "origin"), dtype=float))
            T[:3, 3] = _vec3(o.get("xyz"), "origin")
        ax = np.array(_vec3(a.get("xyz"), "axis") if a is not None else [1.0, 0.0, 0.0])
        joints[j.find("child").get("link")] = (j.get("name"), j.get("type"), j.find("parent").get("link"), T,
                                               ax / np.linalg.norm(ax))

    def pose(link, q):
        if link not in joints:
            return np.eye(4)  # the root link is the world
        name, typ, parent, T, ax = joints[link]
        X = np.eye(4)
        if typ in ("revolute", "continuous"):
            X[:3, :3] = pin.exp3(ax * q[name])
        elif typ == "prismatic":
            X[:3, 3] = ax * q[name]
        return pose(parent, q) @ T @ X

    def fk(q):
        out = {}
        for lp in loops:
            for k in ("1", "2"):
                P = pose(lp["link" + k], q)
                out[(lp["name"], k)] = P[:3, :3] @ np.array(lp["xyz" + k]) + P[:3, 3]
        return out

    return fk


def check_urdf(path):
    """Sanity of a mechanism file: every link's inertia positive definite with the triangle inequality,
    positive masses, limits on every moving joint."""
    root = ET.parse(path).getroot()
    for link in root.findall("link"):
        i = link.find("inertial")
        assert i is not None, f"{path}: link {link.get('name')} has no inertial"
        assert float(i.find("mass").get("value")) > 0
        t = {k: float(v) for k, v in i.find("inertia").attrib.items()}
        I = np.array([[t["ixx"], t["ixy"], t["ixz"]], [t["ixy"], t["iyy"], t["iyz"]], [t["ixz"], t["iyz"], t["izz"]]])
        ev = np.linalg.eigvalsh(I)
        assert ev[0] > 0, f"{link.get('name')}: inertia not positive definite"
        assert ev[2] <= ev[0] + ev[1], f"{link.get('name')}: triangle inequality"
    for j in root.findall("joint"):
        if j.get("type") != "fixed":
            lim = j.find("limit")
            assert lim is not None and float(lim.get("lower")) < float(lim.get("upper")), j.get("name")


# ------------------------------------------------------------------------------------------------------
# model, anchors, residual and Jacobians


def se3(xyz, rpy):
    return pin.SE3(pin.rpy.rpyToMatrix(np.array(rpy, dtype=float)), np.array(xyz, dtype=float))


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


class Mechanism:
    def __init__(self, name):
        self.name = name
        self.spec = MECHANISMS[name]
        self.urdf_rel = f"{URDF_DIR}/{name}.urdf"
        self.urdf = os.path.join(ROOT, self.urdf_rel)
        self.loops, self.active = read_loop_elements(self.urdf)
        check_urdf(self.urdf)
        model = pin.buildModelFromUrdf(self.urdf)
        assert model.nq == model.nv, "only revolute/prismatic joints expected"
        self.joints = list(model.names)[1:]
        self.jtype = {}
        for j in self.joints:
            sn = model.joints[model.getJointId(j)].shortname()
            self.jtype[j] = "prismatic" if "JointModelP" in sn else "revolute"
            assert ("JointModelR" in sn) or ("JointModelP" in sn), sn
        self.idx = {j: model.joints[model.getJointId(j)].idx_q for j in self.joints}
        self.lower = {j: float(model.lowerPositionLimit[self.idx[j]]) for j in self.joints}
        self.upper = {j: float(model.upperPositionLimit[self.idx[j]]) for j in self.joints}
        for a in self.active:
            assert a in self.joints, f"transmission names unknown joint {a}"
        self.passive = [j for j in self.joints if j not in self.active]
        self.ia = [self.idx[j] for j in self.active]
        self.ip = [self.idx[j] for j in self.passive]
        # anchors: operational frames added to the model; the same placements go into the constraint models
        self.cmodels = pin.StdVec_RigidConstraintModel()
        for lp in self.loops:
            anchors = []
            for k in ("1", "2"):
                link = lp["link" + k]
                fid = model.getFrameId(link, pin.BODY)
                if fid >= model.nframes:
                    raise ValueError(f"loop {lp['name']}: unknown link {link}")
                f = model.frames[fid]
                placement = f.placement * se3(lp["xyz" + k], lp["rpy" + k])
                anchors.append((int(f.parentJoint), placement))
                new = pin.Frame(f"{lp['name']}__anchor{k}", f.parentJoint, fid, placement, pin.FrameType.OP_FRAME)
                lp["frame" + k] = model.addFrame(new)
            assert anchors[0][0] != anchors[1][0], f"loop {lp['name']}: both anchors on one body"
            lp["joint1"], lp["placement1"] = anchors[0]
            lp["joint2"], lp["placement2"] = anchors[1]
            if lp["type"] == "fixed":
                raise NotImplementedError("fixed loops (CONTACT_6D) are not used by these mechanisms")
            cm = pin.RigidConstraintModel(pin.ContactType.CONTACT_3D, model, anchors[0][0], anchors[0][1],
                                          anchors[1][0], anchors[1][1], pin.ReferenceFrame.LOCAL)
            cm.name = lp["name"]
            self.cmodels.append(cm)
        self.model = model
        self.data = model.createData()
        self.kept = self._kept_rows()
        self.urdf_fk = urdf_anchor_fk(self.urdf, self.loops)

    def anchor_fk_error(self, q):
        """max |anchor point from Pinocchio - anchor point from the URDF text| (world)."""
        self.kinematics(q)
        ref = self.urdf_fk(self.named(q))
        return max(float(np.max(np.abs(self.data.oMf[lp["frame" + k]].translation - ref[(lp["name"], k)])))
                   for lp in self.loops for k in ("1", "2"))

    # all rows: per loop 3 position rows (world p1 - p2), plus 3 axis rows (a1 x a2, world) if revolute
    def all_rows(self):
        rows = []
        for lp in self.loops:
            rows += [f"{lp['name']}.{c}" for c in "xyz"]
            if lp["type"] == "revolute":
                rows += [f"{lp['name']}.axis_{c}" for c in "xyz"]
        return rows

    def kinematics(self, q, dq=None):
        m, d = self.model, self.data
        pin.computeJointJacobians(m, d, q)
        if dq is None:
            pin.forwardKinematics(m, d, q)
        else:
            pin.forwardKinematics(m, d, q, dq, np.zeros(m.nv))
        pin.updateFramePlacements(m, d)

    def residual_jacobian(self, q, dq=None):
        """All rows: residual r(q), Jacobian J (rows x nv), and (if dq) Jdot dq, world frame."""
        m, d = self.model, self.data
        self.kinematics(q, dq)
        r, J, g = [], [], []
        for lp in self.loops:
            f1, f2 = lp["frame1"], lp["frame2"]
            M1, M2 = d.oMf[f1], d.oMf[f2]
            J1 = pin.getFrameJacobian(m, d, f1, pin.LOCAL_WORLD_ALIGNED)
            J2 = pin.getFrameJacobian(m, d, f2, pin.LOCAL_WORLD_ALIGNED)
            r.append(M1.translation - M2.translation)
            J.append(J1[:3] - J2[:3])
            if dq is not None:
                a1 = pin.getFrameClassicalAcceleration(m, d, f1, pin.LOCAL_WORLD_ALIGNED).linear
                a2 = pin.getFrameClassicalAcceleration(m, d, f2, pin.LOCAL_WORLD_ALIGNED).linear
                g.append(a1 - a2)
            if lp["type"] == "revolute":
                ax = np.array(lp["axis"], dtype=float)
                ax = ax / np.linalg.norm(ax)
                u1, u2 = M1.rotation @ ax, M2.rotation @ ax
                r.append(np.cross(u1, u2))
                # d(u1 x u2) = skew(u2) skew(u1) w1 - skew(u1) skew(u2) w2
                J.append(skew(u2) @ skew(u1) @ J1[3:] - skew(u1) @ skew(u2) @ J2[3:])
                if dq is not None:
                    w1, w2 = J1[3:] @ dq, J2[3:] @ dq
                    # second derivative at ddq = 0 (w constant along the motion is not assumed):
                    # d/dt (u1' x u2 + u1 x u2') with u' = w x u, dw/dt|_{ddq=0} = Jdot_w dq
                    ww1 = pin.getFrameAcceleration(m, d, f1, pin.LOCAL_WORLD_ALIGNED).angular
                    ww2 = pin.getFrameAcceleration(m, d, f2, pin.LOCAL_WORLD_ALIGNED).angular
                    du1, du2 = np.cross(w1, u1), np.cross(w2, u2)
                    ddu1 = np.cross(ww1, u1) + np.cross(w1, du1)
                    ddu2 = np.cross(ww2, u2) + np.cross(w2, du2)
                    g.append(np.cross(ddu1, u2) + 2 * np.cross(du1, du2) + np.cross(u1, ddu2))
        r = np.concatenate(r)
        J = np.vstack(J)
        return (r, J, np.concatenate(g)) if dq is not None else (r, J)

    def _kept_rows(self):
        """Rows that do not vanish identically (checked on random tree configurations)."""
        rng = np.random.default_rng(1)
        rows = self.all_rows()
        mx = np.zeros(len(rows))
        for _ in range(20):
            q = np.array([rng.uniform(max(self.lower[j], -3.0), min(self.upper[j], 3.0)) for j in self.joints])
            r, J = self.residual_jacobian(q)
            mx = np.maximum(mx, np.abs(r))
            mx = np.maximum(mx, np.abs(J).max(axis=1))
        kept = [i for i, x in enumerate(mx) if x > 1e-13]
        for i, x in enumerate(mx):
            assert x > 1e-6 or x < 1e-13, (rows[i], x)
        return kept

    def kept_names(self):
        rows = self.all_rows()
        return [rows[i] for i in self.kept]

    def rows_of(self, lp):
        return [n for n in self.kept_names() if n.split(".")[0] == lp["name"]]

    def close(self, q, max_iter=60):
        """Gauss-Newton on the kept rows over the passive joints; returns (q, iterations)."""
        q = q.copy()
        for it in range(max_iter):
            r, J = self.residual_jacobian(q)
            rk, Jp = r[self.kept], J[np.ix_(self.kept, self.ip)]
            if np.max(np.abs(rk)) < TOL_NEWTON:
                return q, it
            step = np.linalg.lstsq(Jp, -rk, rcond=None)[0]
            q[self.ip] += step
        r, _ = self.residual_jacobian(q)
        if np.max(np.abs(r[self.kept])) < 2 * TOL_NEWTON:
            return q, max_iter
        raise RuntimeError(f"{self.name}: closure did not converge, residual {np.max(np.abs(r[self.kept]))}")

    def vec(self, d):
        return np.array([d[j] for j in self.joints], dtype=float)

    def named(self, x, names=None):
        names = self.joints if names is None else names
        return {j: float(x[self.idx[j]]) for j in names}


# ------------------------------------------------------------------------------------------------------
# one state


def make_state(mech, q_nominal, rng, mu):
    m, d = mech.model, mech.data
    spec = mech.spec
    # 1. configuration
    for attempt in range(100):
        target = {a: spec["nominal"][a] + rng.uniform(-1, 1) * spec["half_width"][a] for a in mech.active}
        for a in mech.active:
            target[a] = min(max(target[a], mech.lower[a]), mech.upper[a])
        q = q_nominal.copy()
        start = q[mech.ia].copy()
        goal = np.array([target[a] for a in mech.active])
        try:
            for s in np.linspace(0, 1, 21)[1:]:
                q[mech.ia] = start + s * (goal - start)
                q, _ = mech.close(q)
        except RuntimeError:
            continue
        _, J = mech.residual_jacobian(q)
        Jp = J[np.ix_(mech.kept, mech.ip)]
        sig = np.linalg.svd(Jp, compute_uv=False)
        in_limits = all(mech.lower[j] <= q[mech.idx[j]] <= mech.upper[j] for j in mech.joints)
        if in_limits and sig[-1] > MIN_SIGMA:
            break
    else:
        raise RuntimeError(f"{mech.name}: no admissible state")
    r, J = mech.residual_jacobian(q)
    residual_max = float(np.max(np.abs(r)))
    Jk = J[mech.kept]
    Ja, Jp = Jk[:, mech.ia], Jk[:, mech.ip]
    assert Jp.shape[0] == Jp.shape[1], "J_passive should be square for these mechanisms"
    # 2. velocities
    dq = np.zeros(m.nv)
    for j in mech.active:
        dq[mech.idx[j]] = rng.uniform(-0.2, 0.2) if mech.jtype[j] == "prismatic" else rng.uniform(-2, 2)
    dq[mech.ip] = np.linalg.solve(Jp, -Ja @ dq[mech.ia])
    velocity_residual = float(np.max(np.abs(J @ dq)))  # every row (dropped ones included)
    # 3. torques and Pinocchio's constrained forward dynamics
    tau = np.zeros(m.nv)
    for j in mech.active:
        tau[mech.idx[j]] = spec["tau_scale"] * rng.uniform(-1, 1)
    cdatas = pin.StdVec_RigidConstraintData()
    for cm in mech.cmodels:
        cdatas.append(cm.createData())
    pin.initConstraintDynamics(m, d, mech.cmodels, cdatas)  # pin 4.1: the datas too
    prox = pin.ProximalSettings(1e-14, mu, 200)
    ddq = pin.constraintDynamics(m, d, q, dq, tau, mech.cmodels, cdatas, prox).copy()
    prox_iter = int(prox.iter)
    lambda_c = d.lambda_c.copy()
    # Pinocchio's own equation: M ddq + h = tau + Jc^T lambda_c
    Jc = pin.getConstraintsJacobian(m, d, mech.cmodels, cdatas)
    # independent: world-frame rows, Jdot dq from the anchor points' classical accelerations
    r, J, gam = mech.residual_jacobian(q, dq)
    Jk, gk = J[mech.kept], gam[mech.kept]
    acceleration_residual = float(np.max(np.abs(J @ ddq + gam)))  # every row
    M = pin.crba(m, d, q)
    M = np.triu(M) + np.triu(M, 1).T
    h = pin.rnea(m, d, q, dq, np.zeros(m.nv))
    nk = len(mech.kept)
    K = np.block([[M, -Jk.T], [Jk, np.zeros((nk, nk))]])
    sol = np.linalg.solve(K, np.concatenate([tau - h, -gk]))
    ddq_kkt, lam_kkt = sol[:m.nv], sol[m.nv:]
    # lambda by least squares from Pinocchio's ddq
    rn = pin.rnea(m, d, q, dq, ddq)
    lam = np.linalg.lstsq(Jk.T, rn - tau, rcond=None)[0]
    tau_rec = rn - Jk.T @ lam
    tau_residual = float(np.max(np.abs(tau_rec - tau)))
    pin_eq_residual = float(np.max(np.abs(M @ ddq + h - tau - Jc.T @ lambda_c)))
    # Pinocchio's multipliers (anchor-1 frame, 3 per loop) to world: R1 lambda_c
    mech.kinematics(q)
    lam_pin_world = {}
    lam_pin_local = {}
    for k, lp in enumerate(mech.loops):
        R1 = d.oMf[lp["frame1"]].rotation
        lc = lambda_c[3 * k:3 * k + 3]
        lam_pin_local[lp["name"]] = [float(x) for x in lc]
        for c, v in zip("xyz", R1 @ lc):
            lam_pin_world[f"{lp['name']}.{c}"] = float(v)
    names = mech.kept_names()
    lam_d = {n: float(v) for n, v in zip(names, lam)}
    lambda_vs_kkt = float(np.max(np.abs(lam - lam_kkt)))
    lambda_vs_pinocchio = float(max(abs(lam_d[n] - lam_pin_world[n]) for n in names))
    # rows dropped must carry no Pinocchio force component worth mentioning (they are null rows of J)
    dropped_force = float(max([abs(v) for n, v in lam_pin_world.items() if n not in lam_d] + [0.0]))
    # power balance
    C = pin.computeCoriolisMatrix(m, d, q, dq)
    g = pin.computeGeneralizedGravity(m, d, q)
    p_act = float(tau[mech.ia] @ dq[mech.ia])
    p_dyn = float(dq @ (M @ ddq + C @ dq + g))
    # 4. q_guess and Newton back
    q_guess = q.copy()
    for j in mech.passive:
        mag = rng.uniform(0.002, 0.005) if mech.jtype[j] == "prismatic" else math.radians(rng.uniform(2, 5))
        q_guess[mech.idx[j]] += mag * (1 if rng.uniform() < 0.5 else -1)
    q_back, newton_iter = mech.close(q_guess)
    q_guess_err = float(np.max(np.abs(q_back - q)))
    # finite-difference cross-checks of J and Jdot dq (central differences, every row)
    hs = 1e-6
    J_fd = np.column_stack([(mech.residual_jacobian(q + hs * e)[0] - mech.residual_jacobian(q - hs * e)[0]) / (2 * hs)
                            for e in np.eye(m.nv)])
    Jdot_fd = (mech.residual_jacobian(q + hs * dq)[1] @ dq - mech.residual_jacobian(q - hs * dq)[1] @ dq) / (2 * hs)
    checks = dict(
        jacobian_vs_finite_difference=float(np.max(np.abs(J_fd - J))),
        jdot_dq_vs_finite_difference=float(np.max(np.abs(Jdot_fd - gam))),
        residual_max=residual_max,
        anchor_fk_vs_urdf=max(mech.anchor_fk_error(q), mech.anchor_fk_error(q_guess)),
        velocity_residual=velocity_residual,
        acceleration_residual=acceleration_residual,
        tau_residual=tau_residual,
        ddq_vs_kkt=float(np.max(np.abs(ddq - ddq_kkt))),
        lambda_vs_kkt=lambda_vs_kkt,
        lambda_vs_pinocchio=lambda_vs_pinocchio,
        pinocchio_lambda_in_dropped_rows=dropped_force,
        pinocchio_equation_residual=pin_eq_residual,
        power_difference=abs(p_act - p_dyn),
        q_guess_newton_error=q_guess_err,
        q_guess_newton_iterations=newton_iter,
        proximal_iterations=prox_iter,
        sigma_min_J_passive=float(np.linalg.svd(Jk[:, mech.ip], compute_uv=False)[-1]),
        cond_J_passive=float(np.linalg.cond(Jk[:, mech.ip])),
    )
    state = dict(
        q=mech.named(q),
        q_guess=mech.named(q_guess),
        dq=mech.named(dq),
        ddq=mech.named(ddq),
        tau_active=mech.named(tau, mech.active),
        tau=mech.named(tau),
        **{"lambda": lam_d},
        lambda_pinocchio_local=lam_pin_local,
        lambda_pinocchio_world={n: lam_pin_world[n] for n in names},
        residual_max=residual_max,
        power_balance=dict(tau_a_dot_dq_a=p_act, dq_dot_M_ddq_C_dq_g=p_dyn, difference=abs(p_act - p_dyn)),
        checks=checks,
    )
    return state, checks


def verify(name, checks):
    bad = []
    lim = dict(jacobian_vs_finite_difference=1e-8, jdot_dq_vs_finite_difference=1e-6, residual_max=TOL_CLOSURE, anchor_fk_vs_urdf=1e-14, velocity_residual=TOL_VEL, acceleration_residual=TOL_ACC,
               tau_residual=TOL_TAU, ddq_vs_kkt=TOL_DDQ, lambda_vs_kkt=1e-7, lambda_vs_pinocchio=1e-7,
               pinocchio_lambda_in_dropped_rows=1e-7, pinocchio_equation_residual=1e-9,
               power_difference=TOL_POWER, q_guess_newton_error=TOL_GUESS)
    for k, tol in lim.items():
        if not checks[k] < tol:
            bad.append(f"{name}: {k} = {checks[k]:.3e} (limit {tol:g})")
    if checks["sigma_min_J_passive"] < MIN_SIGMA:
        bad.append(f"{name}: sigma_min_J_passive = {checks['sigma_min_J_passive']}")
    return bad


def fixture(name):
    mech = Mechanism(name)
    m = mech.model
    spec = mech.spec
    rng = np.random.default_rng([SEED, sorted(MECHANISMS).index(name)])
    # planar loops in 3D: rank-deficient constraint Jacobian, proximal mu; others: tiny mu
    rank_deficient = len(mech.kept) < 3 * len(mech.loops)
    mu = 1e-8 if rank_deficient else 1e-12
    q0 = np.zeros(m.nv)
    for j in mech.joints:
        q0[mech.idx[j]] = spec["nominal"].get(j, spec["passive_guess"].get(j, 0.0))
    q0, _ = mech.close(q0)
    states, problems = [], []
    for k in range(NSTATES):
        st, ch = make_state(mech, q0, rng, mu)
        states.append(st)
        problems += verify(f"{name} state {k}", ch)
    worst = {}
    for st in states:
        for key, v in st["checks"].items():
            if key.startswith(("sigma_min",)):
                worst[key] = min(worst.get(key, math.inf), v)
            else:
                worst[key] = max(worst.get(key, 0), v)
    loops = []
    for lp in mech.loops:
        loops.append(dict(
            name=lp["name"], type=lp["type"], element=lp["element"],
            link1=lp["link1"], xyz1=lp["xyz1"], rpy1=lp["rpy1"],
            link2=lp["link2"], xyz2=lp["xyz2"], rpy2=lp["rpy2"],
            axis=lp["axis"],
            rows=mech.rows_of(lp),
            rows_before_dropping={"spherical": 3, "revolute": 5, "fixed": 6}[lp["type"]],
            pinocchio=dict(contact_type="CONTACT_3D", reference_frame="LOCAL",
                           joint1=m.names[lp["joint1"]], joint2=m.names[lp["joint2"]],
                           placement1=[[float(x) for x in row] for row in lp["placement1"].homogeneous],
                           placement2=[[float(x) for x in row] for row in lp["placement2"].homogeneous]),
        ))
    doc = dict(DOC, versions=f"pin (Pinocchio) {pin.__version__}, numpy {np.__version__}, Python "
                            f"{sys.version.split()[0]}; seed {SEED}, {NSTATES} states")
    out = dict(
        name=name,
        description=spec["description"],
        urdf=mech.urdf_rel,
        generator="scripts/make_loop_fixtures.py: Pinocchio constraintDynamics (RigidConstraintModel CONTACT_3D) "
                  "on the fixed-base tree, states closed by Newton, independent KKT and RNEA checks",
        pinocchio_version=pin.__version__,
        numpy_version=np.__version__,
        seed=SEED,
        doc=doc,
        gravity=[float(x) for x in m.gravity.linear],
        tree_joints=mech.joints,
        joint_types=mech.jtype,
        limits={j: [mech.lower[j], mech.upper[j]] for j in mech.joints},
        active=mech.active,
        passive=mech.passive,
        loops=loops,
        constraint_rows=mech.kept_names(),
        dof=m.nv - len(mech.kept),
        proximal_settings=dict(absolute_accuracy=1e-14, mu=mu, max_iter=200),
        sampling=dict(nominal=spec["nominal"], half_width=spec["half_width"], tau_scale=spec["tau_scale"]),
        nominal_q=mech.named(q0),
        worst=worst,
        states=states,
    )
    return out, problems


def compare(a, b, path=""):
    """Differences between two JSON values beyond 1e-12 (numbers) or structurally."""
    diffs = []
    if isinstance(a, dict) and isinstance(b, dict):
        for k in set(a) | set(b):
            if k in ("pinocchio_version", "numpy_version", "versions"):
                continue
            if k not in a or k not in b:
                diffs.append(f"{path}/{k}: missing on one side")
            else:
                diffs += compare(a[k], b[k], f"{path}/{k}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{path}: length {len(a)} vs {len(b)}")
        else:
            for i, (x, y) in enumerate(zip(a, b)):
                diffs += compare(x, y, f"{path}/{i}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if path.split("/")[-1] in ("proximal_iterations", "q_guess_newton_iterations"):
            return diffs
        scale = max(1.0, abs(a), abs(b))
        # residual-type numbers are at rounding level: compare them loosely
        if abs(a - b) > 1e-12 * scale and not (abs(a) < 1e-8 and abs(b) < 1e-8):
            diffs.append(f"{path}: {a!r} vs {b!r}")
    elif a != b:
        diffs.append(f"{path}: {a!r} vs {b!r}")
    return diffs


def main(argv):
    check = "--check" in argv
    names = [a for a in argv if not a.startswith("--")] or list(MECHANISMS)
    assert pin.__version__ == "4.1.0", pin.__version__
    os.makedirs(os.path.join(ROOT, OUT_DIR), exist_ok=True)
    failed = False
    for name in names:
        out, problems = fixture(name)
        w = out["worst"]
        print(f"{name}: nv {len(out['tree_joints'])}, active {out['active']}, rows {out['constraint_rows']}, "
              f"dof {out['dof']}; worst: closure {w['residual_max']:.1e}, J dq {w['velocity_residual']:.1e}, "
              f"J ddq + Jdot dq {w['acceleration_residual']:.1e}, tau {w['tau_residual']:.1e}, "
              f"ddq vs KKT {w['ddq_vs_kkt']:.1e}, lambda vs KKT {w['lambda_vs_kkt']:.1e}, "
              f"lambda vs Pinocchio {w['lambda_vs_pinocchio']:.1e}, power {w['power_difference']:.1e}, "
              f"guess->q {w['q_guess_newton_error']:.1e} ({w['q_guess_newton_iterations']} it), "
              f"sigma_min(J_p) {w['sigma_min_J_passive']:.3f}, prox it {w['proximal_iterations']}")
        for p in problems:
            print("  CHECK FAILED:", p)
            failed = True
        path = os.path.join(ROOT, OUT_DIR, f"{name}.json")
        if check:
            with open(path) as fh:
                old = json.load(fh)
            diffs = compare(old, json.loads(json.dumps(out)))
            for dd in diffs[:20]:
                print("  DIFFERS:", dd)
            failed |= bool(diffs)
        else:
            with open(path, "w") as fh:
                json.dump(out, fh, indent=1)
                fh.write("\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
