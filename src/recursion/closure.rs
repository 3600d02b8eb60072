//! Closed kinematic chains: the loop-closure constraints of a mechanism given as its spanning tree plus loop
//! joints, as a calculating graph over the tree coordinates, and the closed-chain model built on them:
//! P = H q'' + q'^T C q' + h_G + B sigma with P = 0 at the passive joints and B = -J^T.
//!
//! Rows, in the world frame: the anchor points coincide (x, y, z); a revolute loop's axes agree (u, v: the
//! rotation rows about two directions normal to the axis); a fixed loop's frames agree (rx, ry, rz, in the
//! anchor-a frame). Each row has a residual phi(q), its Jacobian row J (q' -> relative velocity) and the bias
//! J' q' (relative acceleration at q'' = 0); J is the derivative of phi wherever phi = 0, which is all Newton
//! needs. Rows whose Jacobian vanishes identically (the out-of-plane rows of a planar loop) are dropped after
//! developing and reducing them, as SYMORO does.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::kinematics::{Builder, V};
use crate::robot::{Anchor, JointKind, LoopKind, Robot};
use crate::rules::error::{quoted_list, Error, Result};
use crate::rules::limits::{Limits, VANISH_BUDGET, VANISH_STATES};
use crate::rules::numeric::{CONSTANT_ROW_TOL, VANISH_TOL};
use serde::Serialize;

/// One constraint row.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// `loop.x`, `loop.u`, `loop.rx`, ...
    pub name: String,
    /// Index of its loop in `Robot::loops`.
    pub loop_index: usize,
}

/// The closure constraints of a mechanism and its driven joints.
#[derive(Clone, Debug, Serialize)]
pub struct Closure {
    /// Driven (active) DOFs, in DOF order; the others are passive (P = 0 there).
    pub active: Vec<usize>,
    pub passive: Vec<usize>,
    /// The rows kept (identically vanishing ones dropped).
    pub rows: Vec<Row>,
    /// Rows dropped as identically zero (names).
    pub dropped: Vec<String>,
    /// residual[r], jacobian[r * n + j], bias[r] (= J' q').
    pub graph: Graph,
    pub residual: Vec<NodeId>,
    pub jacobian: Vec<NodeId>,
    pub bias: Vec<NodeId>,
}

/// World-frame motion of a frame: rotation, position, angular and linear velocity and acceleration.
#[derive(Clone, Copy)]
struct Motion {
    r: [V; 3],
    p: V,
    w: V,
    v: V,
    al: V,
    a: V,
}

fn matmul(b: &mut Builder, x: &[V; 3], y: &[V; 3]) -> [V; 3] {
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let col = [y[0][j], y[1][j], y[2][j]];
            b.dot(x[i], col)
        })
    })
}

fn vsub(b: &mut Builder, x: V, y: V) -> V {
    [0, 1, 2].map(|i| b.g.sub(x[i], y[i]))
}

/// Every body's world motion (a parent before its children).
fn motions(b: &mut Builder, robot: &Robot) -> Vec<Motion> {
    let mut out: Vec<Motion> = Vec::with_capacity(robot.bodies.len());
    let zero = b.c(0.0);
    let z3 = [zero; 3];
    // the root frame, in the URDF's root link frame (where loop rows and world anchors are)
    let world = Motion {
        r: robot.base_rot.map(|row| b.const_vec(row)),
        p: z3,
        w: z3,
        v: z3,
        al: z3,
        a: z3,
    };
    for body in &robot.bodies {
        let m = body.parent.map_or(world, |p| out[p]);
        let (rj, pj) = b.joint_transform(body);
        let d = body.drive;
        let dq = b.var(Var::Dq(d.dof as u16));
        let ddq = b.var(Var::Ddq(d.dof as u16));
        let qd = b.scale(d.multiplier, dq);
        let qdd = b.scale(d.multiplier, ddq);
        let r = matmul(b, &m.r, &rj);
        let off = b.rot(&m.r, pj);
        let p = b.vadd(m.p, off);
        let axis = b.const_vec(body.axis);
        let z = b.rot(&r, axis);
        let zqd = b.vscale(z, qd);
        let zqdd = b.vscale(z, qdd);
        // v = v_p + w_p x d; a = a_p + al_p x d + w_p x (w_p x d)
        let wxd = b.cross(m.w, off);
        let mut v = b.vadd(m.v, wxd);
        let alxd = b.cross(m.al, off);
        let wwxd = b.cross(m.w, wxd);
        let t = b.vadd(m.a, alxd);
        let mut a = b.vadd(t, wwxd);
        let (w, al) = match body.kind {
            JointKind::Revolute => {
                let w = b.vadd(m.w, zqd);
                let cor = b.cross(m.w, zqd);
                let t = b.vadd(m.al, cor);
                (w, b.vadd(t, zqdd))
            }
            JointKind::Prismatic => {
                v = b.vadd(v, zqd);
                let cor = b.cross(m.w, zqd);
                let two = b.c(2.0);
                let cor2 = b.vscale(cor, two);
                a = b.vadd(a, cor2);
                a = b.vadd(a, zqdd);
                (m.w, m.al)
            }
        };
        out.push(Motion { r, p, w, v, al, a });
    }
    out
}

/// The motion of an anchor frame.
fn anchor_motion(b: &mut Builder, bodies: &[Motion], an: &Anchor) -> Motion {
    let zero = b.c(0.0);
    let m = match an.body {
        Some(k) => bodies[k],
        None => Motion {
            r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|row| b.const_vec(row)),
            p: [zero; 3],
            w: [zero; 3],
            v: [zero; 3],
            al: [zero; 3],
            a: [zero; 3],
        },
    };
    let rot = an.rot.map(|row| b.const_vec(row));
    let local = b.const_vec(an.pos);
    let r = b.rot(&m.r, local);
    let p = b.vadd(m.p, r);
    let wxr = b.cross(m.w, r);
    let v = b.vadd(m.v, wxr);
    let alxr = b.cross(m.al, r);
    let wwxr = b.cross(m.w, wxr);
    let t = b.vadd(m.a, alxr);
    let a = b.vadd(t, wwxr);
    Motion {
        r: matmul(b, &m.r, &rot),
        p,
        w: m.w,
        v,
        al: m.al,
        a,
    }
}

/// Two unit vectors normal to `a` and to each other, with u x v = a.
fn normals(a: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let e = if a[0].abs() <= a[1].abs() && a[0].abs() <= a[2].abs() {
        [1.0, 0.0, 0.0]
    } else if a[1].abs() <= a[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let cross = |x: [f64; 3], y: [f64; 3]| {
        [
            x[1] * y[2] - x[2] * y[1],
            x[2] * y[0] - x[0] * y[2],
            x[0] * y[1] - x[1] * y[0],
        ]
    };
    let u = cross(a, e);
    let n = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    let u = u.map(|x| x / n);
    (u, cross(a, u))
}

/// (residual, velocity row, acceleration row) of every row of every loop, with names.
type RawRow = (String, usize, NodeId, NodeId, NodeId);

fn raw_rows(b: &mut Builder, robot: &Robot) -> Vec<RawRow> {
    let bodies = motions(b, robot);
    let mut rows = Vec::new();
    for (li, l) in robot.loops.iter().enumerate() {
        let ma = anchor_motion(b, &bodies, &l.a);
        let mb = anchor_motion(b, &bodies, &l.b);
        let dp = vsub(b, ma.p, mb.p);
        let dv = vsub(b, ma.v, mb.v);
        let da = vsub(b, ma.a, mb.a);
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            rows.push((format!("{}.{axis}", l.name), li, dp[k], dv[k], da[k]));
        }
        let dw = vsub(b, mb.w, ma.w);
        let dal = vsub(b, mb.al, ma.al);
        // d/dt of e . dw for a vector e turning with frame a: (w_a x e) . dw + e . dal
        let turning = |b: &mut Builder, e: V| {
            let we = b.cross(ma.w, e);
            let x = b.dot(we, dw);
            let y = b.dot(e, dal);
            b.g.add(x, y)
        };
        match l.kind {
            LoopKind::Spherical => {}
            LoopKind::Revolute => {
                let (u, v) = normals(l.axis);
                let (u, v, ax) = (b.const_vec(u), b.const_vec(v), b.const_vec(l.axis));
                let uw = b.rot(&ma.r, u);
                let vw = b.rot(&ma.r, v);
                let bw = b.rot(&mb.r, ax);
                // residual u.b, v.b; rows v.dw and -u.dw (their derivatives where b = a)
                let ru = b.dot(uw, bw);
                let rv = b.dot(vw, bw);
                let ju = b.dot(vw, dw);
                let jv0 = b.dot(uw, dw);
                let jv = b.g.neg(jv0);
                let au = turning(b, vw);
                let av0 = turning(b, uw);
                let av = b.g.neg(av0);
                rows.push((format!("{}.u", l.name), li, ru, ju, au));
                rows.push((format!("{}.v", l.name), li, rv, jv, av));
            }
            LoopKind::Fixed => {
                // R_rel = R_a^T R_b; residual vee(R_rel - R_rel^T) / 2; rows R_a^T dw (columns of R_a)
                let col = |r: &[V; 3], j: usize| [r[0][j], r[1][j], r[2][j]];
                let rel = [0, 1, 2].map(|i| {
                    [0, 1, 2].map(|j| {
                        let (x, y) = (col(&ma.r, i), col(&mb.r, j));
                        b.dot(x, y)
                    })
                });
                let half = b.c(0.5);
                for (k, (i, j)) in [(2, 1), (0, 2), (1, 0)].into_iter().enumerate() {
                    let d = b.g.sub(rel[i][j], rel[j][i]);
                    let res = b.g.mul(half, d);
                    let e = col(&ma.r, k);
                    let jr = b.dot(e, dw);
                    let ar = turning(b, e);
                    rows.push((
                        format!("{}.r{}", l.name, ["x", "y", "z"][k]),
                        li,
                        res,
                        jr,
                        ar,
                    ));
                }
            }
        }
    }
    rows
}

/// Whether a graph node is identically zero: developed and reduced (symbolically); when that is over the
/// small budget, at random states (numerically).
fn vanishes(g: &Graph, node: NodeId, symbols: &mut Symbols, n: usize) -> bool {
    if g.as_const(node) == Some(0.0) {
        return true;
    }
    let limits = Limits::from_budget(VANISH_BUDGET);
    if let Ok((p, _)) = g.develop(&[node], &[String::new()], &limits, &mut |_, _| true) {
        let (r, _) = crate::expr::trig::eliminate(&p[0], symbols, &limits);
        return r.terms.iter().all(|(_, k)| k.abs() < VANISH_TOL);
    }
    let mut rng = crate::rules::rng::SplitMix(0x9e37_79b9_7f4a_7c15);
    (0..VANISH_STATES).all(|_| {
        let (q, dq): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|_| (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)))
            .unzip();
        let vals = symbols.values(&q, &dq, &vec![0.0; n], &[], &[]);
        g.eval(&[node], &vals)[0].abs() < VANISH_TOL
    })
}

/// The driven joints: `active` (names, overriding) or the URDF's transmissions.
fn driven(robot: &Robot, active: Option<&[String]>) -> Result<Vec<usize>> {
    let (names, source): (Vec<String>, &str) = match active {
        Some(a) => (a.to_vec(), "--active / active"),
        None => (robot.transmissions.clone(), "<transmission>"),
    };
    if names.is_empty() {
        let loops: Vec<&str> = robot.loops.iter().map(|l| l.name.as_str()).collect();
        return Err(Error::Argument(format!(
            "robot \"{}\" is a closed chain (loops {}) but no joint is driven: name the driven joints with \
             <transmission> elements in the URDF, or with --active NAME,NAME (JS option active: [names])",
            robot.name,
            quoted_list(&loops)
        )));
    }
    let mut out = Vec::new();
    for n in &names {
        let i = robot.dof_index(n).ok_or_else(|| {
            Error::Argument(format!(
                "{source} names \"{n}\", which is not a moving joint of robot \"{}\" (DOFs: {})",
                robot.name,
                quoted_list(&robot.dof_names())
            ))
        })?;
        if !out.contains(&i) {
            out.push(i);
        }
    }
    crate::rules::sort::sort(&mut out);
    Ok(out)
}

/// The closure of a mechanism (None for a tree). `active` overrides the URDF's transmissions.
pub fn build(
    robot: &Robot,
    active: Option<&[String]>,
    symbols: &mut Symbols,
) -> Result<Option<Closure>> {
    if robot.loops.is_empty() {
        if let Some(a) = active.filter(|a| !a.is_empty()) {
            return Err(Error::Argument(format!(
                "active joints ({}) are for closed chains, and robot \"{}\" has no loop_joint",
                quoted_list(a),
                robot.name
            )));
        }
        return Ok(None);
    }
    let n = robot.dofs.len();
    let active = driven(robot, active)?;
    let mut b = Builder {
        g: Graph::new(),
        s: symbols,
        base: None,
    };
    let raw = raw_rows(&mut b, robot);
    let mut g = b.g;
    let dq: Vec<u32> = (0..n).map(|j| symbols.intern(Var::Dq(j as u16))).collect();
    let ddq: Vec<u32> = (0..n).map(|j| symbols.intern(Var::Ddq(j as u16))).collect();
    let mut rows = Vec::new();
    let (mut residual, mut jacobian, mut bias, mut dropped) = (vec![], vec![], vec![], vec![]);
    for (name, li, res, vel, acc) in raw {
        let row: Vec<NodeId> = dq
            .iter()
            .map(|&v| g.derivative(&[vel], v, symbols)[0])
            .collect();
        if row.iter().all(|&x| vanishes(&g, x, symbols, n)) {
            // the residual of a row that cannot move is a constant: it must be zero
            let vals = symbols.values(&vec![0.3; n], &vec![0.0; n], &vec![0.0; n], &[], &[]);
            let c = g.eval(&[res], &vals)[0];
            if c.abs() > CONSTANT_ROW_TOL {
                return Err(Error::Topology(format!(
                    "loop \"{}\": row {name} is the constant {c:e}, so the loop can never close (check the anchors)",
                    robot.loops[li].name
                )));
            }
            dropped.push(name);
            continue;
        }
        rows.push(Row {
            name,
            loop_index: li,
        });
        residual.push(res);
        jacobian.extend(row);
        bias.push(acc);
    }
    // one pruned graph: residuals, Jacobian, and J' q' = the relative acceleration at q'' = 0
    let mut out = Graph::new();
    let residual = g.specialise_into(&mut out, &residual, symbols, |_| None);
    let jacobian = g.specialise_into(&mut out, &jacobian, symbols, |_| None);
    let bias = g.specialise_into(&mut out, &bias, symbols, |v| {
        ddq.contains(&v).then_some(0.0)
    });
    let m = rows.len();
    let passive: Vec<usize> = (0..n).filter(|i| !active.contains(i)).collect();
    if passive.len() != m {
        let names: Vec<String> = active
            .iter()
            .map(|&i| robot.dofs[i].joint.clone())
            .collect();
        return Err(Error::Argument(format!(
            "closed chain \"{}\": {n} tree DOF and {m} independent constraint rows leave {} DOF, so {} joints \
             must be driven; {} are ({})",
            robot.name,
            n.saturating_sub(m),
            n.saturating_sub(m),
            active.len(),
            quoted_list(&names)
        )));
    }
    Ok(Some(Closure {
        active,
        passive,
        rows,
        dropped,
        graph: out,
        residual,
        jacobian,
        bias,
    }))
}
