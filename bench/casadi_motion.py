#!/usr/bin/env python3
"""CasADi side of scripts/bench_motion.sh: urdf2casadi's RNEA of a serial chain (root link to the last moving
link) and its Jacobian with respect to (q, dq), as C by CasADi's code generator.

    casadi_motion.py URDF NAME OUT_DIR     writes OUT_DIR/NAME_casadi.c with NAME_crnea(q, dq, ddq) -> tau and
                                           NAME_cjac(q, dq, ddq) -> [dtau/dq dtau/ddq] (n x 2n, dense,
                                           column-major as CasADi stores it); prints the DOF order

urdf2casadi builds chains only (no trees): a URDF whose moving joints branch is refused (exit 3).
"""
import os
import sys
import xml.etree.ElementTree as ET

import casadi as cs
from urdf2casadi import urdfparser as u2c


def chain(path):
    root = ET.parse(path).getroot()
    joints = root.findall("joint")
    children = {j.find("child").get("link") for j in joints}
    links = [l.get("name") for l in root.findall("link")]
    base = [l for l in links if l not in children][0]
    by_parent = {}
    for j in joints:
        by_parent.setdefault(j.find("parent").get("link"), []).append(j)
    tip, link, names = base, base, []
    while link in by_parent:
        moving = [j for j in by_parent[link] if j.get("type") in ("revolute", "continuous", "prismatic")]
        nxt = by_parent[link]
        if len(moving) > 1:
            sys.exit(3)
        # follow the moving joint (else the only fixed one)
        j = moving[0] if moving else (nxt[0] if len(nxt) == 1 else None)
        if j is None:
            break
        link = j.find("child").get("link")
        if j.get("type") in ("revolute", "continuous", "prismatic"):
            names.append(j.get("name"))
            tip = link
    return base, tip, names


def main():
    urdf, name, out = sys.argv[1], sys.argv[2], sys.argv[3]
    base, tip, names = chain(urdf)
    p = u2c.URDFparser()
    with open(os.devnull, "w") as devnull:
        old = os.dup(2)
        os.dup2(devnull.fileno(), 2)  # urdf_parser_py's warnings about unknown attributes
        try:
            p.from_file(urdf)
            rnea = p.get_inverse_dynamics_rnea(base, tip, gravity=[0.0, 0.0, -9.81])
        finally:
            os.dup2(old, 2)
    n = rnea.size1_in(0)
    q, dq, ddq = cs.SX.sym("q", n), cs.SX.sym("dq", n), cs.SX.sym("ddq", n)
    tau = rnea(q, dq, ddq)
    f = cs.Function(name + "_crnea", [q, dq, ddq], [tau])
    jac = cs.Function(name + "_cjac", [q, dq, ddq], [cs.densify(cs.jacobian(tau, cs.vertcat(q, dq)))])
    gen = cs.CodeGenerator(name + "_casadi.c", {"with_header": True})
    gen.add(f)
    gen.add(jac)
    cwd = os.getcwd()
    os.chdir(out)
    try:
        gen.generate()
    finally:
        os.chdir(cwd)
    print("casadi_dofs: " + " ".join(names))
    print("casadi_ops: rnea %d jac %d" % (f.n_instructions(), jac.n_instructions()))


if __name__ == "__main__":
    main()
