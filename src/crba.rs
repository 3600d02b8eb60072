//! The inertia matrix H(q) by the composite rigid body algorithm, as a calculating graph (the recursive form
//! of H: composite inertias of the subtrees backward, then the force of a unit acceleration of each joint
//! carried up to the root). Same frames, parameters and customisation as `newton_euler`.

use crate::expr::Symbols;
use crate::graph::{Graph, NodeId};
use crate::kinematics::{Builder, V};
use crate::robot::{JointKind, Robot};

/// H as graph nodes, row-major n x n over the DOFs (symmetric entries share nodes).
pub fn build(robot: &Robot, symbolic: bool, symbols: &mut Symbols) -> (Graph, Vec<NodeId>) {
    let n = robot.bodies.len();
    let mut b = Builder {
        g: Graph::new(),
        s: symbols,
    };
    let mut scratch = Vec::new();
    let mut tf = Vec::with_capacity(n);
    let mut comp = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        tf.push(b.joint_transform(body));
        comp.push(b.body_inertia(k, body, symbolic, &mut scratch));
    }
    // composite inertias: add each subtree into its parent, expressed about the parent's origin
    for k in (0..n).rev() {
        let Some(p) = robot.bodies[k].parent else {
            continue;
        };
        let (r, pos) = tf[k];
        let (j, ms, m) = comp[k];
        let rms = b.rot(&r, ms);
        // R J R^T
        let rj: [V; 3] = [0, 1, 2].map(|i| {
            let row = [r[i][0], r[i][1], r[i][2]];
            [0, 1, 2].map(|c| {
                let col = [j[0][c], j[1][c], j[2][c]];
                b.dot(row, col)
            })
        });
        let ap = b.dot(rms, pos);
        let two = b.c(2.0);
        let two_ap = b.g.mul(two, ap);
        let pp = b.dot(pos, pos);
        let mpp = b.g.mul(m, pp);
        let diag = b.g.add(two_ap, mpp);
        let mut jn = [[0 as NodeId; 3]; 3];
        for i in 0..3 {
            for c in i..3 {
                let row = [rj[i][0], rj[i][1], rj[i][2]];
                let rcol = [r[c][0], r[c][1], r[c][2]];
                let rjr = b.dot(row, rcol);
                // - (a p^T + p a^T) - M p p^T, plus the diagonal (2 a.p + M |p|^2)
                let t1 = b.g.mul(rms[i], pos[c]);
                let t2 = b.g.mul(pos[i], rms[c]);
                let pc = b.g.mul(pos[i], pos[c]);
                let t3 = b.g.mul(m, pc);
                let s1 = b.g.add(t1, t2);
                let s2 = b.g.add(s1, t3);
                let mut e = b.g.sub(rjr, s2);
                if i == c {
                    e = b.g.add(e, diag);
                }
                jn[i][c] = e;
                jn[c][i] = e;
            }
        }
        let mp = b.vscale(pos, m);
        let msn = b.vadd(rms, mp);
        let (pj, pms, pm) = comp[p];
        let mut sum = [[0 as NodeId; 3]; 3];
        for i in 0..3 {
            for c in i..3 {
                let e = b.g.add(pj[i][c], jn[i][c]);
                sum[i][c] = e;
                sum[c][i] = e;
            }
        }
        let ms2 = b.vadd(pms, msn);
        let m2 = b.g.add(pm, m);
        comp[p] = (sum, ms2, m2);
    }
    // the force of a unit acceleration of joint k, carried up to every ancestor
    let zero = b.c(0.0);
    let mut hb = vec![vec![zero; n]; n];
    for k in 0..n {
        let axis = b.const_vec(robot.bodies[k].axis);
        let (j, ms, m) = comp[k];
        let (mut f, mut t) = match robot.bodies[k].kind {
            JointKind::Revolute => (b.cross(axis, ms), b.rot(&j, axis)),
            JointKind::Prismatic => (b.vscale(axis, m), b.cross(ms, axis)),
        };
        let mut i = k;
        loop {
            let ai = b.const_vec(robot.bodies[i].axis);
            let h = match robot.bodies[i].kind {
                JointKind::Revolute => b.dot(ai, t),
                JointKind::Prismatic => b.dot(ai, f),
            };
            hb[i][k] = h;
            hb[k][i] = h;
            let Some(p) = robot.bodies[i].parent else {
                break;
            };
            let (r, pos) = tf[i];
            let rf = b.rot(&r, f);
            let rt = b.rot(&r, t);
            let pxf = b.cross(pos, rf);
            f = rf;
            t = b.vadd(rt, pxf);
            i = p;
        }
    }
    // bodies -> DOFs (a mimic joint adds its multiplier)
    let nd = robot.dofs.len();
    let mut h = vec![zero; nd * nd];
    for (i, bi) in robot.bodies.iter().enumerate() {
        for (k, bk) in robot.bodies.iter().enumerate() {
            if hb[i][k] == zero {
                continue;
            }
            let (di, dk) = (bi.drive.dof, bk.drive.dof);
            let w = b.scale(bi.drive.multiplier * bk.drive.multiplier, hb[i][k]);
            h[di * nd + dk] = b.g.add(h[di * nd + dk], w);
        }
    }
    for di in 0..nd {
        for dk in 0..di {
            h[di * nd + dk] = h[dk * nd + di];
        }
    }
    (b.g, h)
}
