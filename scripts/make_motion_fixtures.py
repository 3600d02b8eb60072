#!/usr/bin/env python3
"""Pinocchio fixtures for the derivatives of the inverse dynamics and the forward dynamics.

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    "$PY" scripts/make_motion_fixtures.py        # writes tests/data/fixtures/motion/NAME.json

Needs pin 4.1.0 and numpy. For each robot, the first 3 states of its existing Pinocchio fixture (same q, dq,
ddq, DOF order dof_names; continuous joints mapped to Pinocchio's (cos, sin) by make_fixtures.to_pin_q):
  * dtau_dq, dtau_dv = pin.computeRNEADerivatives(model, data, q, dq, ddq) (nv x nv, row-major lists of rows,
    entry [i][j] = d tau_i / d x_j, x = q (tangent: the joint angle for a continuous joint) or dq);
  * tau_fd = numpy.random.default_rng(SEED + k) normal(0, 5, nv) for state k, ddq_fd = pin.aba(model, data, q,
    dq, tau_fd).
Checks (the script exits 1 if one fails): rnea(q, dq, ddq_fd) == tau_fd, the derivatives against central finite
differences of rnea (step 1e-6), and tau equal to the source fixture's.

Floating bases (NAME_floating.json, from tests/data/fixtures/floating/NAME.json: q of 7 + n with the quaternion
x y z w, v and a of 6 + n in the base frame): the model built with pin.JointModelFreeFlyer(); dtau_dq is with
respect to the tangent of q (pin.integrate(q, dx): the base's translation and rotation in its own frame, then
the joints), tau_fd's base wrench is zero (the base is not driven), ddq_fd = aba (the base's acceleration in the
free-flyer's velocity convention first).
"""
import json
import math
import os
import sys

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import make_fixtures as mf  # noqa: E402  (to_pin_q)

SEED = 2929
NSTATES = 3
FD_STEP = 1e-6
TOL_TAU = 1e-9
TOL_FD = 1e-5

# name, urdf, the fixture whose states are taken
ROBOTS = [
    ("planar2r", "robots/planar2r.urdf", "tests/data/fixtures/planar2r.json"),
    ("puma560", "robots/puma560.urdf", "tests/data/fixtures/puma560.json"),
    ("stanford", "robots/stanford.urdf", "tests/data/fixtures/stanford.json"),
    ("stress", "tests/data/stress.urdf", "tests/data/fixtures/stress.json"),
] + [
    (n, "tests/data/reference/urdf/%s.urdf" % n, "tests/data/reference/fixtures/%s.json" % n)
    for n in ["double_pendulum_continuous", "twodofs", "ur5", "panda_arm", "iiwa", "solo12", "g1"]
]

DOC = {
    "conventions": "As the source fixture (`source`): fixed base, gravity [0,0,-9.81] in the world frame, fixed "
                   "joints merged, no friction or armature; vectors and matrices in the DOF order dof_names.",
    "dtau_dq": "pin.computeRNEADerivatives(model, data, q_pinocchio, dq, ddq)[0]: d tau_i / d q_j, row-major "
               "list of rows; for a continuous joint q_j is its angle (Pinocchio's tangent coordinate).",
    "dtau_dv": "pin.computeRNEADerivatives(...)[1]: d tau_i / d dq_j.",
    "tau_fd": "joint forces drawn by numpy.random.default_rng(seed + k).normal(0, 5, nv) for state k.",
    "ddq_fd": "pin.aba(model, data, q_pinocchio, dq, tau_fd): the forward dynamics at (q, dq).",
    "precision": "float64; JSON numbers are Python repr() of the doubles (exact round trip).",
}


def rnea_at(model, data, q, dq, ddq):
    return pin.rnea(model, data, mf.to_pin_q(model, q), np.array(dq), np.array(ddq)).copy()


FLOATING = [("solo12", "tests/data/reference/urdf/solo12.urdf"), ("g1", "tests/data/reference/urdf/g1.urdf")]


def make_floating(name, urdf_rel):
    source_rel = "tests/data/fixtures/floating/%s.json" % name
    src = json.load(open(os.path.join(ROOT, source_rel)))
    model = pin.buildModelFromUrdf(os.path.join(ROOT, urdf_rel), pin.JointModelFreeFlyer())
    data = model.createData()
    nv = model.nv
    states, worst = [], {"rnea_of_aba": 0.0, "fd_dq": 0.0, "fd_dv": 0.0, "tau_vs_source": 0.0}
    for k, s in enumerate(src["states"][:NSTATES]):
        q, v, a = (np.array(s[x], dtype=float) for x in ("q", "v", "a"))
        tau = pin.rnea(model, data, q, v, a).copy()
        worst["tau_vs_source"] = max(worst["tau_vs_source"], float(np.max(np.abs(tau - np.array(s["tau"])))))
        dtau_dq, dtau_dv, _ = pin.computeRNEADerivatives(model, data, q, v, a)
        dtau_dq, dtau_dv = np.array(dtau_dq), np.array(dtau_dv)
        scale = 1.0 + np.max(np.abs(tau))
        for j in range(nv):
            e = np.zeros(nv)
            e[j] = FD_STEP
            fq = (pin.rnea(model, data, pin.integrate(model, q, e), v, a)
                  - pin.rnea(model, data, pin.integrate(model, q, -e), v, a)) / (2 * FD_STEP)
            fv = (pin.rnea(model, data, q, v + e, a) - pin.rnea(model, data, q, v - e, a)) / (2 * FD_STEP)
            worst["fd_dq"] = max(worst["fd_dq"], float(np.max(np.abs(fq - dtau_dq[:, j]))) / scale)
            worst["fd_dv"] = max(worst["fd_dv"], float(np.max(np.abs(fv - dtau_dv[:, j]))) / scale)
        tau_fd = np.random.default_rng(SEED + k).normal(0.0, 5.0, nv)
        tau_fd[:6] = 0.0
        ddq_fd = pin.aba(model, data, q, v, tau_fd).copy()
        worst["rnea_of_aba"] = max(worst["rnea_of_aba"],
                                   float(np.max(np.abs(pin.rnea(model, data, q, v, ddq_fd) - tau_fd))))
        states.append({
            "q": q.tolist(), "dq": v.tolist(), "ddq": a.tolist(), "tau": tau.tolist(),
            "dtau_dq": dtau_dq.tolist(), "dtau_dv": dtau_dv.tolist(),
            "tau_fd": tau_fd.tolist(), "ddq_fd": ddq_fd.tolist(),
        })
    if not (worst["rnea_of_aba"] < TOL_TAU * (1 + nv) and worst["fd_dq"] < TOL_FD and worst["fd_dv"] < TOL_FD
            and worst["tau_vs_source"] < 1e-8):
        raise SystemExit("%s floating: a check failed: %r" % (name, worst))
    return {
        "name": name + "_floating", "urdf": urdf_rel, "source": source_rel,
        "generator": "scripts/make_motion_fixtures.py", "pinocchio_version": pin.__version__,
        "numpy_version": np.__version__, "seed": SEED, "nv": nv, "dof_names": src["dof_names"], "doc": DOC,
        "checks": worst, "states": states,
    }


def make(name, urdf_rel, source_rel):
    src = json.load(open(os.path.join(ROOT, source_rel)))
    model = pin.buildModelFromUrdf(os.path.join(ROOT, urdf_rel))
    data = model.createData()
    nv = model.nv
    names = [None] * nv
    for j in range(1, model.njoints):
        if model.joints[j].nv > 0:
            names[model.joints[j].idx_v] = model.names[j]
    if names != src["dof_names"]:
        raise SystemExit("%s: DOF order differs from %s" % (name, source_rel))
    states, worst = [], {"rnea_of_aba": 0.0, "fd_dq": 0.0, "fd_dv": 0.0, "tau_vs_source": 0.0}
    for k, s in enumerate(src["states"][:NSTATES]):
        q, dq, ddq = (np.array(s[x], dtype=float) for x in ("q", "dq", "ddq"))
        qp = mf.to_pin_q(model, q)
        tau = pin.rnea(model, data, qp, dq, ddq).copy()
        worst["tau_vs_source"] = max(worst["tau_vs_source"], float(np.max(np.abs(tau - np.array(s["tau"])))))
        dtau_dq, dtau_dv, _ = pin.computeRNEADerivatives(model, data, qp, dq, ddq)
        dtau_dq, dtau_dv = np.array(dtau_dq), np.array(dtau_dv)
        for j in range(nv):
            e = np.zeros(nv)
            e[j] = FD_STEP
            fq = (rnea_at(model, data, q + e, dq, ddq) - rnea_at(model, data, q - e, dq, ddq)) / (2 * FD_STEP)
            fv = (rnea_at(model, data, q, dq + e, ddq) - rnea_at(model, data, q, dq - e, ddq)) / (2 * FD_STEP)
            scale = 1.0 + np.max(np.abs(tau))
            worst["fd_dq"] = max(worst["fd_dq"], float(np.max(np.abs(fq - dtau_dq[:, j]))) / scale)
            worst["fd_dv"] = max(worst["fd_dv"], float(np.max(np.abs(fv - dtau_dv[:, j]))) / scale)
        tau_fd = np.random.default_rng(SEED + k).normal(0.0, 5.0, nv)
        ddq_fd = pin.aba(model, data, qp, dq, tau_fd).copy()
        back = pin.rnea(model, data, qp, dq, ddq_fd)
        worst["rnea_of_aba"] = max(worst["rnea_of_aba"], float(np.max(np.abs(back - tau_fd))))
        states.append({
            "q": q.tolist(), "dq": dq.tolist(), "ddq": ddq.tolist(), "tau": tau.tolist(),
            "dtau_dq": dtau_dq.tolist(), "dtau_dv": dtau_dv.tolist(),
            "tau_fd": tau_fd.tolist(), "ddq_fd": ddq_fd.tolist(),
        })
    ok = (worst["rnea_of_aba"] < TOL_TAU * (1 + nv) and worst["fd_dq"] < TOL_FD and worst["fd_dv"] < TOL_FD
          and worst["tau_vs_source"] < 1e-8)
    if not ok:
        raise SystemExit("%s: a check failed: %r" % (name, worst))
    return {
        "name": name, "urdf": urdf_rel, "source": source_rel,
        "generator": "scripts/make_motion_fixtures.py", "pinocchio_version": pin.__version__,
        "numpy_version": np.__version__, "seed": SEED, "nv": nv, "dof_names": names, "doc": DOC,
        "checks": worst, "states": states,
    }


def main():
    out_dir = os.path.join(ROOT, "tests/data/fixtures/motion")
    os.makedirs(out_dir, exist_ok=True)
    only = sys.argv[1:]
    jobs = [(n, lambda n=n, u=u, s=s: make(n, u, s)) for n, u, s in ROBOTS]
    jobs += [(n + "_floating", lambda n=n, u=u: make_floating(n, u)) for n, u in FLOATING]
    for name, job in jobs:
        if only and name not in only:
            continue
        fx = job()
        with open(os.path.join(out_dir, name + ".json"), "w") as f:
            json.dump(fx, f, indent=1)
            f.write("\n")
        print("%s: %d DOF, checks %s" % (name, fx["nv"], {k: "%.1e" % v for k, v in fx["checks"].items()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
