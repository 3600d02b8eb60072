//! dP = (dP/dq, dP/dq') by the analytic derivatives of the Newton-Euler recursion (Carpentier & Mansard
//! 2018; the dot-product form of Singh, Russell & Wensing 2022) written on the calculating graph in body
//! frames, for the open trees on a fixed base the articulated-body recursion takes (`applies`). It
//! competes with the derivatives of P's graph (`motion::derivatives_code`).
//!
//! Moving q_j turns the subtree of joint j about S_j, and every world quantity of that subtree with it; what
//! is left are the motions of j's parent, which do not turn. With psi'_j = v_parent x S_j and
//! psi''_j = a_parent x S_j + v_parent x psi'_j (j's frame, parent's motions seen there), the composite
//! inertia I^C_d of d's subtree, its time derivative Idot^C_d (symmetric, [[A, [h]x], [-[h]x, 0]] with h the
//! linear part of the subtree's momentum) and its momentum h^C_d, for an ancestor a of d (a = d included):
//!   dP_d/dq_a  = y1_d . psi''_a + y2_d . psi'_a,     dP_d/dq'_a = 2 y1_d . psi'_a + y2_d . S_a,
//!   y1_d = I^C_d S_d,   y2_d = Idot^C_d S_d - S_d x* h^C_d;
//! and for a strict ancestor a of d, with F_d the subtree's force,
//!   dP_a/dq_d  = S_a . (S_d x* F_d + I^C_d psi''_d + Idot^C_d psi'_d + psi'_d x* h^C_d),
//!   dP_a/dq'_d = S_a . (2 I^C_d psi'_d + Idot^C_d S_d + S_d x* h^C_d).
//! Every quantity is a pair of 3-vectors in its body's axes (angular first, about the body's origin), so the
//! inertias are the constant (or symbolic, or base) parameters and the joint axes constant unit vectors; a
//! pair's products are formed in one of the two frames, what the other body contributes carried there by
//! the joint transforms (`Meeting`), the cheaper kept.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::aba::{self, Inertia6, M3};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::kinematics::{Builder, V};
use crate::robot::{JointKind, Robot};
use crate::rules::cost::{cheaper, OpCounts};

/// A spatial vector: (angular, linear) of a motion, (moment, force) of a force.
type Sv = (V, V);

/// Where a pair (ancestor a, descendant d) forms its four entries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Meeting {
    /// In a's frame: d's four covectors carried up (`force_to_parent`).
    Ancestor,
    /// In d's frame: a's S, psi', psi'' carried down (`motion_to_child`).
    Descendant,
    /// a's row in d's frame (S_a carried down), d's row in a's frame (y1_d, y2_d carried up).
    Split,
}

/// Whether the analytic derivatives apply: the articulated-body recursion's trees (`aba::applies`) on a
/// fixed base (a floating base keeps the derivatives of P's graph).
pub fn applies(robot: &Robot) -> bool {
    robot.floating.is_none() && aba::applies(robot)
}

/// The ways of building it that compete.
pub const MEETINGS: [Meeting; 3] = [Meeting::Ancestor, Meeting::Descendant, Meeting::Split];

/// dP (2 n^2 entries, dP/dq then dP/dq', each [i*n + j] = dP_i/dx_j in DOF order) in the cheapest
/// (`rules::cost::cheaper`) of the meetings and the two ways of turning the composite inertias, refactored;
/// None where it does not apply (`applies`).
pub fn build(
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    let mut best: Option<((Graph, Vec<NodeId>), OpCounts)> = None;
    for meeting in MEETINGS {
        for in_plane in [false, true] {
            let (g, out) = build_with(robot, symbolic, in_plane, meeting, base, symbols)?;
            let (g, out) = g.specialise(&out, symbols, |_| None);
            let c = g.counts(&out, symbols);
            if best.as_ref().is_none_or(|(_, bc)| cheaper(c, *bc)) {
                best = Some(((g, out), c));
            }
        }
    }
    let (g, out) = best?.0;
    Some(crate::graph::opt::optimise(g, out, symbols))
}

/// dP by the analytic recursion in one way of building it, unrefactored. `in_plane`: composite inertias
/// turned in the plane of a coordinate-axis joint's turn (`aba::inertia_to_parent`).
pub fn build_with(
    robot: &Robot,
    symbolic: bool,
    in_plane: bool,
    meeting: Meeting,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    if !applies(robot) {
        return None;
    }
    let n = robot.bodies.len();
    let mut b = Builder {
        g: Graph::new(),
        s: symbols,
        base,
    };
    let mut values = Vec::new();
    let inertia = aba::rigid_inertias(&mut b, robot, symbolic, &mut values);
    // the base's acceleration -g
    let a0 = aba::minus_gravity(&mut b, robot, symbolic, &mut values);
    let zero = b.c(0.0);
    let zv = [zero; 3];
    // the joint terms' share of dP/dq': each DOF's viscous coefficient (sgn q' has derivative 0 where it
    // has one, and the motor inertia multiplies q'')
    let mut terms = vec![zero; n];
    crate::recursion::joint_terms::add(
        &mut b.g,
        b.s,
        &mut terms,
        robot,
        symbolic,
        base,
        &mut values,
    );
    let viscous: Vec<NodeId> = (0..n)
        .map(|j| match b.s.intern_lookup(Var::Dq(j as u16)) {
            Some(v) if terms[j] != zero => b.g.derivative(&terms[j..=j], v, b.s)[0],
            _ => zero,
        })
        .collect();

    // forward pass: transforms, velocities, accelerations (gravity as the base's), each joint's S, psi',
    // psi'', and each body's momentum h = I v, force f = I a + v x* h and Idot = v x* I - I v x
    let mut tf: Vec<(M3, V)> = Vec::with_capacity(n);
    let mut vel: Vec<Sv> = Vec::with_capacity(n);
    let mut acc: Vec<Sv> = Vec::with_capacity(n);
    let mut axes: Vec<Sv> = Vec::with_capacity(n);
    let mut psi1: Vec<Sv> = Vec::with_capacity(n);
    let mut psi2: Vec<Sv> = Vec::with_capacity(n);
    let mut force: Vec<Sv> = Vec::with_capacity(n);
    let mut momentum: Vec<Sv> = Vec::with_capacity(n);
    let mut idot: Vec<(M3, V)> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        let (r, p) = b.joint_transform(body);
        let (vp, ap) = match body.parent {
            Some(i) => (vel[i], acc[i]),
            None => ((zv, zv), (zv, a0)),
        };
        let vr = aba::motion_to_child(&mut b, &r, p, vp);
        let ar = aba::motion_to_child(&mut b, &r, p, ap);
        let axis = b.const_vec(body.axis);
        let s: Sv = match body.kind {
            JointKind::Revolute => (axis, zv),
            JointKind::Prismatic => (zv, axis),
        };
        let dof = body.drive.dof as u16;
        let dq = b.var(Var::Dq(dof));
        let ddq = b.var(Var::Ddq(dof));
        let sdq = scale6(&mut b, s, dq);
        let v = add6(&mut b, vr, sdq);
        let sddq = scale6(&mut b, s, ddq);
        let t = add6(&mut b, ar, sddq);
        let c = cross_motion(&mut b, v, sdq);
        let a = add6(&mut b, t, c);
        let p1 = cross_motion(&mut b, vr, s);
        let t = cross_motion(&mut b, ar, s);
        let t2 = cross_motion(&mut b, vr, p1);
        let p2 = add6(&mut b, t, t2);
        let h = aba::inertia_times(&mut b, &inertia[k], v);
        let ia = aba::inertia_times(&mut b, &inertia[k], a);
        let vh = cross_force(&mut b, v, h);
        let f = add6(&mut b, ia, vh);
        idot.push(body_idot(&mut b, &inertia[k], v, h.1));
        tf.push((r, p));
        vel.push(v);
        acc.push(a);
        axes.push(s);
        psi1.push(p1);
        psi2.push(p2);
        force.push(f);
        momentum.push(h);
    }

    // backward pass: the subtrees' force, inertia, its time derivative and momentum, in each body's frame
    let mut inertia_c = inertia.clone();
    for k in (0..n).rev() {
        let Some(parent) = robot.bodies[k].parent else {
            continue;
        };
        let (r, p) = tf[k];
        let f = aba::force_to_parent(&mut b, &r, p, force[k]);
        force[parent] = add6(&mut b, force[parent], f);
        let h = aba::force_to_parent(&mut b, &r, p, momentum[k]);
        momentum[parent] = add6(&mut b, momentum[parent], h);
        let (r0, turn) = aba::joint_turn(&mut b, &robot.bodies[k], in_plane);
        let turn = turn.map(|(e, t)| (e, t, &r0));
        let moved = aba::inertia_to_parent(&mut b, &r, p, turn, &inertia_c[k]);
        inertia_c[parent] = aba::add_inertia(&mut b, &inertia_c[parent], &moved);
        let moved = idot_to_parent(&mut b, &r, p, turn, &idot[k]);
        let (ap, up) = idot[parent];
        idot[parent] = (
            [0, 1, 2].map(|i| [0, 1, 2].map(|c| b.g.add(ap[i][c], moved.0[i][c]))),
            b.vadd(up, moved.1),
        );
    }

    // each joint's covectors: y1, y2 (its row), w, z (its column above the diagonal)
    let two = b.c(2.0);
    let mut rows: Vec<[Sv; 4]> = Vec::with_capacity(n);
    for k in 0..n {
        let (s, p1, p2) = (axes[k], psi1[k], psi2[k]);
        let ic = &inertia_c[k];
        let id = &idot[k];
        let hc = momentum[k];
        let y1 = aba::inertia_times(&mut b, ic, s);
        let ids = idot_times(&mut b, id, s);
        let sh = cross_force(&mut b, s, hc);
        let y2 = sub6(&mut b, ids, sh);
        let sf = cross_force(&mut b, s, force[k]);
        let t = aba::inertia_times(&mut b, ic, p2);
        let w = add6(&mut b, sf, t);
        let t = idot_times(&mut b, id, p1);
        let w = add6(&mut b, w, t);
        let t = cross_force(&mut b, p1, hc);
        let w = add6(&mut b, w, t);
        let t = aba::inertia_times(&mut b, ic, p1);
        let t = scale6(&mut b, t, two);
        let z = add6(&mut b, t, ids);
        let z = add6(&mut b, z, sh);
        rows.push([y1, y2, w, z]);
    }

    let mut out = vec![zero; 2 * n * n];
    let dof: Vec<usize> = robot.bodies.iter().map(|x| x.drive.dof).collect();
    // d's row at ancestor a (a = d included): dP_d/dq_a and dP_d/dq'_a, both in one frame
    let row = |b: &mut Builder, out: &mut [NodeId], d: usize, a: usize, y: [Sv; 2], m: [Sv; 3]| {
        let [s, p1, p2] = m;
        let x = dot6(b, y[0], p2);
        let t = dot6(b, y[1], p1);
        out[dof[d] * n + dof[a]] = b.g.add(x, t);
        let x = dot6(b, y[0], p1);
        let x = b.g.mul(two, x);
        let t = dot6(b, y[1], s);
        let e = b.g.add(x, t);
        out[n * n + dof[d] * n + dof[a]] = if a == d {
            b.g.add(e, viscous[dof[d]])
        } else {
            e
        };
    };
    // a's row at the strict descendant d: dP_a/dq_d and dP_a/dq'_d
    let column = |b: &mut Builder, out: &mut [NodeId], d: usize, a: usize, wz: [Sv; 2], s: Sv| {
        out[dof[a] * n + dof[d]] = dot6(b, wz[0], s);
        out[n * n + dof[a] * n + dof[d]] = dot6(b, wz[1], s);
    };
    for d in 0..n {
        let [y1, y2, ..] = rows[d];
        row(
            &mut b,
            &mut out,
            d,
            d,
            [y1, y2],
            [axes[d], psi1[d], psi2[d]],
        );
        match meeting {
            Meeting::Ancestor | Meeting::Split => {
                // d's covectors carried up to each ancestor (for Split only its row's)
                let mut cur = rows[d];
                let mut k = d;
                while let Some(a) = robot.bodies[k].parent {
                    let (r, p) = tf[k];
                    let carried = if meeting == Meeting::Ancestor { 4 } else { 2 };
                    for x in cur.iter_mut().take(carried) {
                        *x = aba::force_to_parent(&mut b, &r, p, *x);
                    }
                    row(
                        &mut b,
                        &mut out,
                        d,
                        a,
                        [cur[0], cur[1]],
                        [axes[a], psi1[a], psi2[a]],
                    );
                    if meeting == Meeting::Ancestor {
                        column(&mut b, &mut out, d, a, [cur[2], cur[3]], axes[a]);
                    }
                    k = a;
                }
            }
            Meeting::Descendant => {}
        }
    }
    if meeting != Meeting::Ancestor {
        // each ancestor's motions carried down its subtree (for Split only S)
        for a in 0..n {
            let mut carried: Vec<Option<[Sv; 3]>> = vec![None; n];
            carried[a] = Some([axes[a], psi1[a], psi2[a]]);
            for d in a + 1..n {
                let Some(m) = robot.bodies[d].parent.and_then(|p| carried[p]) else {
                    continue;
                };
                let (r, p) = tf[d];
                let kept = if meeting == Meeting::Descendant { 3 } else { 1 };
                let mut here = m;
                for x in here.iter_mut().take(kept) {
                    *x = aba::motion_to_child(&mut b, &r, p, *x);
                }
                carried[d] = Some(here);
                let [y1, y2, w, z] = rows[d];
                if meeting == Meeting::Descendant {
                    row(&mut b, &mut out, d, a, [y1, y2], here);
                }
                column(&mut b, &mut out, d, a, [w, z], here[0]);
            }
        }
    }
    for (e, &x) in out.iter().enumerate() {
        let (half, i, j) = (e / (n * n), e % (n * n) / n, e % n);
        let what = if half == 0 { "dq" } else { "ddq" };
        b.g.name_with(x, || format!("dP{}_d{what}{}", i + 1, j + 1));
    }
    Some((b.g, out))
}

/// Idot = v x* I - I v x of a rigid body, [[w^ J - J w^ - c u^T - u c^T + 2 (u . c) 1, [h]x], [-[h]x, 0]]
/// for v = (w, u), I = (J, c = MS, M) and h = M u + w x c (the linear part of its momentum): (A, h).
fn body_idot(b: &mut Builder, i: &Inertia6, (w, u): Sv, h: V) -> (M3, V) {
    let c = [i.b[2][1], i.b[0][2], i.b[1][0]];
    // w^ J column by column
    let cols: [V; 3] = [0, 1, 2].map(|k| b.cross(w, [i.a[0][k], i.a[1][k], i.a[2][k]]));
    let uc = b.dot(u, c);
    let uc2 = b.scale(2.0, uc);
    let mut a = [[b.c(0.0); 3]; 3];
    for r in 0..3 {
        for k in r..3 {
            // (w^ J)_rk + (w^ J)_kr
            let t = b.g.add(cols[k][r], cols[r][k]);
            let x = b.g.mul(c[r], u[k]);
            let y = b.g.mul(u[r], c[k]);
            let t = b.g.sub(t, x);
            let t = b.g.sub(t, y);
            a[r][k] = if r == k { b.g.add(t, uc2) } else { t };
            a[k][r] = a[r][k];
        }
    }
    (a, h)
}

/// A child's Idot = (A, h) in its parent's frame at (R, p): h' = R h,
/// A' = R A R^T - h' p^T - p h'^T + 2 (p . h') 1.
fn idot_to_parent(
    b: &mut Builder,
    r: &M3,
    p: V,
    turn: Option<(usize, aba::Turn, &M3)>,
    (a, h): &(M3, V),
) -> (M3, V) {
    let turned = aba::turned(b, r, turn, a, true);
    let hp = b.rot(r, *h);
    let ph = b.dot(p, hp);
    let ph2 = b.scale(2.0, ph);
    let mut out = turned;
    for x in 0..3 {
        for y in x..3 {
            let s = b.g.mul(hp[x], p[y]);
            let t = b.g.mul(p[x], hp[y]);
            let e = b.g.sub(turned[x][y], s);
            let e = b.g.sub(e, t);
            out[x][y] = if x == y { b.g.add(e, ph2) } else { e };
            out[y][x] = out[x][y];
        }
    }
    (out, hp)
}

/// Idot (w, u) = (A w + h x u, w x h).
fn idot_times(b: &mut Builder, (a, h): &(M3, V), (w, u): Sv) -> Sv {
    let aw = b.rot(a, w);
    let hu = b.cross(*h, u);
    (b.vadd(aw, hu), b.cross(w, *h))
}

/// The motion cross product (w, u) x (x, y) = (w x x, w x y + u x x).
fn cross_motion(b: &mut Builder, (w, u): Sv, (x, y): Sv) -> Sv {
    let a = b.cross(w, x);
    let l1 = b.cross(w, y);
    let l2 = b.cross(u, x);
    (a, b.vadd(l1, l2))
}

/// The force cross product (w, u) x* (n, f) = (w x n + u x f, w x f).
fn cross_force(b: &mut Builder, (w, u): Sv, (n, f): Sv) -> Sv {
    let a1 = b.cross(w, n);
    let a2 = b.cross(u, f);
    (b.vadd(a1, a2), b.cross(w, f))
}

fn add6(b: &mut Builder, x: Sv, y: Sv) -> Sv {
    (b.vadd(x.0, y.0), b.vadd(x.1, y.1))
}

fn sub6(b: &mut Builder, x: Sv, y: Sv) -> Sv {
    let s = |b: &mut Builder, p: V, q: V| [0, 1, 2].map(|i| b.g.sub(p[i], q[i]));
    (s(b, x.0, y.0), s(b, x.1, y.1))
}

fn scale6(b: &mut Builder, x: Sv, k: NodeId) -> Sv {
    (b.vscale(x.0, k), b.vscale(x.1, k))
}

/// A force (or covector) on a motion: n . w + f . u.
fn dot6(b: &mut Builder, x: Sv, y: Sv) -> NodeId {
    let t: Vec<NodeId> = (0..3)
        .flat_map(|i| [(x.0[i], y.0[i]), (x.1[i], y.1[i])])
        .map(|(p, q)| b.g.mul(p, q))
        .collect();
    b.g.sum(&t)
}
