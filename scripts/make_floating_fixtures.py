#!/usr/bin/env python3
"""Pinocchio fixtures of floating-base robots (free-flyer root), for tests/floating_base.rs.

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    "$PY" scripts/make_floating_fixtures.py      # writes tests/data/fixtures/floating/NAME.json

Each robot is built with pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer()) (mimic joints are independent
DOFs, symdyn's --no-mimic). Per state, in Pinocchio's conventions: q (nq = 7 + n: base position, quaternion
x y z w, joints), v and a (6 + n: base twist in the base frame, linear then angular, joints), tau = rnea(q, v,
a) (the base wrench first: force then moment, base frame), M = crba (symmetrised), g = computeGeneralizedGravity,
n = rnea(q, v, 0) - g, C = dn/dv / 2 by central differences of Pinocchio's n (n is quadratic in v, so the
differences are exact to rounding; this C is the one with C v = n that symdyn's C = (1/2) dn/dv is), Ag =
computeCentroidalMap, mass = total mass, vcom = the centre of mass's velocity in the world. Quaternions are
random unit ones, joints uniform in [-1, 1] rad, velocities and accelerations in [-1, 1].
"""
import json
import os
import sys

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
OUT = os.path.join(ROOT, "tests", "data", "fixtures", "floating")
SEED = 2026
NSTATES = 3

ROBOTS = [
    # name, urdf (repo-relative)
    ("solo12", "tests/data/reference/urdf/solo12.urdf"),
    ("g1", "tests/data/reference/urdf/g1.urdf"),
    ("talos", "tests/data/reference/urdf/talos_reduced.urdf"),
]


def fixture(name, rel, rng):
    model = pin.buildModelFromUrdf(os.path.join(ROOT, rel), pin.JointModelFreeFlyer())
    data = model.createData()
    # revolute and prismatic joints only: one q per DOF after the free-flyer
    assert model.nq == model.nv + 1, f"{name}: a joint with nq != nv"
    names = ["base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"] + [
        model.names[j] for j in range(2, model.njoints)
    ]
    states = []
    for _ in range(NSTATES):
        q = np.zeros(model.nq)
        q[:3] = rng.uniform(-1, 1, 3)
        quat = rng.normal(size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        q[7:] = rng.uniform(-1, 1, model.nq - 7)
        v = rng.uniform(-1, 1, model.nv)
        a = rng.uniform(-1, 1, model.nv)
        tau = pin.rnea(model, data, q, v, a).copy()
        M = pin.crba(model, data, q).copy()
        M = np.triu(M) + np.triu(M, 1).T
        g = pin.computeGeneralizedGravity(model, data, q).copy()
        zero = np.zeros(model.nv)
        nle = lambda vv: pin.rnea(model, data, q, vv, zero) - g
        n = nle(v)
        h = 1e-3
        C = np.zeros((model.nv, model.nv))
        for j in range(model.nv):
            e = np.zeros(model.nv)
            e[j] = h
            C[:, j] = (nle(v + e) - nle(v - e)) / (2 * h) / 2
        Ag = pin.computeCentroidalMap(model, data, q).copy()
        pin.centerOfMass(model, data, q, v)
        states.append({
            "q": q.tolist(), "v": v.tolist(), "a": a.tolist(), "tau": tau.tolist(), "M": M.tolist(),
            "g": g.tolist(), "n": n.tolist(), "C": C.tolist(), "Ag": Ag.tolist(),
            "vcom": data.vcom[0].tolist(),
        })
    mass = float(sum(model.inertias[j].mass for j in range(model.njoints)))
    return {
        "name": name, "urdf": rel, "generator": "scripts/make_floating_fixtures.py",
        "pinocchio_version": pin.__version__, "numpy_version": np.__version__, "seed": SEED,
        "nq": model.nq, "nv": model.nv, "dof_names": names, "gravity": model.gravity.linear.tolist(),
        "mass": mass, "states": states,
    }


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = np.random.default_rng(SEED)
    for name, rel in ROBOTS:
        fx = fixture(name, rel, rng)
        with open(os.path.join(OUT, f"{name}.json"), "w") as f:
            json.dump(fx, f, indent=1)
        print(f"{name}: nq {fx['nq']}, nv {fx['nv']}, mass {fx['mass']:.3f} kg")


if __name__ == "__main__":
    sys.exit(main())
