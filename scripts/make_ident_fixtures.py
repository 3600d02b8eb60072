#!/usr/bin/env python3
"""Synthetic identification recordings from Pinocchio: joint torques of a known robot along a Fourier
trajectory, with known motor inertia and friction added to Pinocchio's rnea and Gaussian noise.

    PY=$(bash scripts/pyenv.sh | tail -n 1)
    "$PY" scripts/make_ident_fixtures.py          # writes the committed fixtures in tests/data/identify/
    "$PY" scripts/make_ident_fixtures.py --urdf tests/data/reference/urdf/panda_arm.urdf --samples 20000 \
        --out /tmp/bench --name panda_arm        # one recording NAME_train.csv (no test file, no truth), for benches

Torque of DOF j at a sample (Pinocchio's rnea with armature 0, then the joint terms):

    tau_j = rnea(q, dq, ddq)_j + Ia_j ddq_j + Fv_j dq_j + Fc_j sign(dq_j) + Fo_j + e_j,   e_j ~ N(0, sigma_j^2)

The trajectory: per joint q = q0 + sum_k a_k/(w k) sin(w k t) - b_k/(w k) cos(w k t) (5 harmonics, period 10 s,
coefficients uniform in [-1, 1] scaled to |q - q0| <= 1.2 rad, |dq| <= 2 rad/s, |ddq| <= 6 rad/s^2), sampled at
random instants over one period; the test recording uses other coefficients. NAME_truth.json holds the joint
terms, the noise levels and the seed. Needs pin 4.1.0 and numpy.
"""
import argparse
import json
import math
import os

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

HARMONICS = 5
PERIOD = 10.0
BOUNDS = (1.2, 2.0, 6.0)  # |q - q0|, |dq|, |ddq|


def trajectory(rng, n, samples):
    w = 2 * math.pi / PERIOD
    k = np.arange(1, HARMONICS + 1)
    a = rng.uniform(-1, 1, (n, HARMONICS))
    b = rng.uniform(-1, 1, (n, HARMONICS))
    amp = np.hypot(a, b)
    ext = np.stack([(amp / (w * k)).sum(1), amp.sum(1), (amp * w * k).sum(1)], 1)
    scale = np.min(np.array(BOUNDS)[None, :] / ext, 1)
    a *= scale[:, None]
    b *= scale[:, None]
    q0 = rng.uniform(-0.5, 0.5, n)
    t = np.sort(rng.uniform(0, PERIOD, samples))
    wt = w * k[None, :] * t[:, None]  # samples x harmonics
    s, c = np.sin(wt), np.cos(wt)
    q = q0[None, :] + s @ (a / (w * k)).T - c @ (b / (w * k)).T
    dq = c @ a.T + s @ b.T
    ddq = -(s * (w * k)) @ a.T + (c * (w * k)) @ b.T
    return q, dq, ddq


def torques(model, data, q, dq, ddq, truth, sigma, rng):
    ia, fv, fc, fo = (np.array(truth[x]) for x in ("Ia", "Fv", "Fc", "Fo"))
    tau = np.empty_like(q)
    for m in range(q.shape[0]):
        tau[m] = pin.rnea(model, data, q[m], dq[m], ddq[m])
    tau += ia * ddq + fv * dq + fc * np.sign(dq) + fo
    tau += rng.normal(0.0, 1.0, tau.shape) * sigma
    return tau


def write_csv(path, names, q, dq, ddq, tau):
    cols = [f"{kind}_{j}" for kind in ("q", "dq", "ddq", "tau") for j in names]
    with open(path, "w") as f:
        f.write(",".join(["t_index"] + cols) + "\n")
        for m in range(q.shape[0]):
            row = [str(m)] + [repr(float(x)) for x in np.concatenate([q[m], dq[m], ddq[m], tau[m]])]
            f.write(",".join(row) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdf", default=os.path.join(ROOT, "tests/data/reference/urdf/ur5.urdf"))
    ap.add_argument("--name", default="ur5")
    ap.add_argument("--samples", type=int, default=1500)
    ap.add_argument("--test-samples", type=int, default=400)
    ap.add_argument("--seed", type=int, default=20261223)
    ap.add_argument("--out", default=os.path.join(ROOT, "tests/data/identify"))
    args = ap.parse_args()

    model = pin.buildModelFromUrdf(args.urdf)
    assert model.nq == model.nv, "revolute and prismatic joints only"
    model.armature[:] = 0.0
    data = model.createData()
    n = model.nv
    names = [model.names[i] for i in range(1, model.njoints)]
    rng = np.random.default_rng(args.seed)
    # joint terms: decreasing along the chain, like the motors of an arm
    size = np.linspace(1.0, 0.2, n)
    truth = {
        "Ia": list(np.round(0.4 * size, 6)),
        "Fv": list(np.round(2.0 * size, 6)),
        "Fc": list(np.round(1.5 * size, 6)),
        "Fo": list(np.round(0.3 * size * np.where(np.arange(n) % 2 == 0, 1, -1), 6)),
    }
    sigma = np.round(0.05 + 0.25 * size, 6)
    os.makedirs(args.out, exist_ok=True)
    q, dq, ddq = trajectory(rng, n, args.samples)
    tau = torques(model, data, q, dq, ddq, truth, sigma, rng)
    write_csv(os.path.join(args.out, f"{args.name}_train.csv"), names, q, dq, ddq, tau)
    if args.test_samples > 0:
        q, dq, ddq = trajectory(rng, n, args.test_samples)
        tau = torques(model, data, q, dq, ddq, truth, sigma, rng)
        write_csv(os.path.join(args.out, f"{args.name}_test.csv"), names, q, dq, ddq, tau)
        doc = {
            "doc": "Written by scripts/make_ident_fixtures.py (pin " + pin.__version__ + "): tau = rnea + Ia ddq + "
            "Fv dq + Fc sign(dq) + Fo + N(0, sigma^2) per DOF; joints in Pinocchio's order",
            "urdf": os.path.relpath(args.urdf, ROOT),
            "joints": names,
            "sigma": list(sigma),
            "seed": args.seed,
            "samples": args.samples,
            "test_samples": args.test_samples,
            **truth,
        }
        with open(os.path.join(args.out, f"{args.name}_truth.json"), "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
