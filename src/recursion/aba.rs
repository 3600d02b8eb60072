//! The forward dynamics q'' = H^-1 (tau - h) by the articulated-body recursion (Featherstone, Rigid Body
//! Dynamics Algorithms, ch. 7) written on the calculating graph: velocities and bias accelerations from the
//! base, articulated inertias and bias forces from the leaves (one division per joint), accelerations from the
//! base again, gravity as the base's acceleration. It competes with the LTDL of H (`motion`) for `Output::FD`.
//! Spatial quantities are pairs of 3-vectors in body axes about the body's origin (angular first), so the same
//! joint transforms, inertial parameters (numeric, symbolic, base) and customisation as `newton_euler` and
//! `crba` apply. Open trees without mimic joints, on a fixed base or a floating one (its 6 x 6 articulated
//! inertia solved once, by its L D L^T): a mimic joint's body moves with another DOF, which the
//! one-joint-per-body recursion does not express, and those models keep the LTDL alone.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::kinematics::{gravity_index, param, Builder, V};
use crate::robot::{JointKind, Robot};

/// A 3 x 3 matrix of nodes, row-major.
pub(crate) type M3 = [V; 3];

/// A spatial inertia [A B; B^T C] (A, C symmetric): moment then force of a motion (angular, linear).
#[derive(Clone, Copy)]
pub(crate) struct Inertia6 {
    pub a: M3,
    pub b: M3,
    pub c: M3,
}

/// Whether the articulated-body recursion applies: no loops, every body driven by a DOF of its own with
/// multiplier 1 (after a floating base's six).
pub fn applies(robot: &Robot) -> bool {
    let base_dofs = if robot.floating.is_some() {
        crate::robot::BASE_DOFS
    } else {
        0
    };
    let mut seen = vec![false; robot.dofs.len()];
    robot.loops.is_empty()
        && robot.bodies.len() + base_dofs == robot.dofs.len()
        && robot.bodies.iter().all(|b| {
            let d = b.drive.dof;
            b.drive.multiplier == 1.0
                && d >= base_dofs
                && d < seen.len()
                && !std::mem::replace(&mut seen[d], true)
        })
}

/// The model an articulated-body recursion is built for: its framings, parameters and base parameters.
pub struct Tree<'a> {
    /// The robot in each framing the recursions compete in (its own first).
    pub robots: Vec<&'a Robot>,
    pub symbolic: bool,
    pub base: Option<&'a BaseSubstitution>,
}

/// q'' (one node per DOF) by the articulated-body recursion, with the motor inertias of the model's joint
/// terms (the inertia matrix the LTDL factors has them too), in the cheaper (`rules::cost::cheaper`, ties to
/// R M R^T) of the two ways of turning the articulated inertias (`build_with`), refactored; None where it does not apply (`applies`). With `nle`, the graph of h and its entries, the
/// recursion runs at rest without gravity on tau - h (q'' = H^-1 (tau - h) all the same): its first pass and
/// every bias term vanish, and h is whichever form of it is cheapest.
pub fn build(
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    nle: Option<(&Graph, &[NodeId])>,
    symbols: &mut Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    let (g, out) = build_cheaper(robot, symbolic, base, nle, symbols)?;
    Some(crate::graph::opt::optimise(g, out, symbols))
}

/// `build` before refactoring, which changes either form by a few operations only (so the cheaper as built
/// is the one refactored).
pub fn build_cheaper(
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    nle: Option<(&Graph, &[NodeId])>,
    symbols: &mut Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    let mut best: Option<((Graph, Vec<NodeId>), crate::rules::cost::OpCounts)> = None;
    for in_plane in [false, true] {
        let (g, out) = build_with(robot, symbolic, in_plane, base, nle, symbols)?;
        let c = g.counts(&out, symbols);
        if best
            .as_ref()
            .is_none_or(|(_, bc)| crate::rules::cost::cheaper(c, *bc))
        {
            best = Some(((g, out), c));
        }
    }
    let (g, out) = best?.0;
    Some(g.specialise(&out, symbols, |_| None))
}

/// q'' by the articulated-body recursion (on tau - h with `nle`), unrefactored. `in_plane`: an articulated
/// inertia turned about a coordinate axis is turned in the plane of the turn (`plane_turn`), not as R M R^T.
pub fn build_with(
    robot: &Robot,
    symbolic: bool,
    in_plane: bool,
    base: Option<&BaseSubstitution>,
    nle: Option<(&Graph, &[NodeId])>,
    symbols: &mut Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    if !applies(robot) {
        return None;
    }
    let n = robot.bodies.len();
    let nd = robot.dofs.len();
    let floating = robot.floating.as_ref();
    let mut g = Graph::new();
    let h = nle.map(|(ng, nn)| ng.specialise_into(&mut g, nn, symbols, |_| None));
    let mut b = Builder {
        g,
        s: symbols,
        base,
    };
    let mut values = Vec::new();
    let inertia = rigid_inertias(&mut b, robot, symbolic, &mut values);
    // a floating base's rigid inertia, after the bodies' (their parameters' order)
    let base_rigid = floating.map(|f| {
        let (j, ms, m) = b.base_inertia(f, symbolic, &mut values);
        rigid(&mut b, j, ms, m)
    });
    // the base's acceleration -g; a floating base's is its own less g, in its frame: the recursion runs on
    // accelerations less g's
    let mut a0: V = if h.is_some() {
        [b.c(0.0); 3]
    } else {
        minus_gravity(&mut b, robot, symbolic, &mut values)
    };
    if let (Some(f), None) = (floating, &h) {
        a0 = crate::recursion::newton_euler::in_base_frame(&mut b, f, a0);
    }
    // each DOF's motor inertia, on the diagonal of an nd x nd of zeros
    let zero = b.c(0.0);
    let mut armature = vec![zero; nd * nd];
    crate::recursion::joint_terms::add_armature(
        &mut b.g,
        b.s,
        &mut armature,
        robot,
        symbolic,
        base,
        &mut values,
    );

    // pass 1: transforms, velocities v_i = X_i v_parent + S_i q'_i, bias accelerations c_i = v_i x S_i q'_i,
    // bias forces p_i = v_i x* I_i v_i; a floating base's twist is its velocity coordinates (linear, angular)
    let base_vel: (V, V) = match (floating, &h) {
        (Some(_), None) => (
            [3, 4, 5].map(|i| b.var(Var::Dq(i))),
            [0, 1, 2].map(|i| b.var(Var::Dq(i))),
        ),
        _ => ([zero; 3], [zero; 3]),
    };
    let mut tf: Vec<(M3, V)> = Vec::with_capacity(n);
    let mut vel: Vec<(V, V)> = Vec::with_capacity(n);
    let mut bias_acc: Vec<(V, V)> = Vec::with_capacity(n);
    // the articulated inertias and bias forces of the bodies, then a floating base's (index n)
    let mut art = inertia.clone();
    let mut bias_force: Vec<(V, V)> = Vec::with_capacity(n + 1);
    for (k, body) in robot.bodies.iter().enumerate() {
        let (r, p) = b.joint_transform(body);
        let (wp, vp) = match body.parent {
            Some(i) => vel[i],
            None => base_vel,
        };
        let (wr, vr) = motion_to_child(&mut b, &r, p, (wp, vp));
        let axis = b.const_vec(body.axis);
        let dq = match h {
            Some(_) => zero,
            None => b.var(Var::Dq(body.drive.dof as u16)),
        };
        let sqd = b.vscale(axis, dq);
        let (w, v, c) = match body.kind {
            JointKind::Revolute => {
                let w = b.vadd(wr, sqd);
                let c = (b.cross(wr, sqd), b.cross(vr, sqd));
                (w, vr, c)
            }
            JointKind::Prismatic => {
                let v = b.vadd(vr, sqd);
                (wr, v, ([zero; 3], b.cross(wr, sqd)))
            }
        };
        bias_force.push(velocity_force(&mut b, &inertia[k], (w, v)));
        tf.push((r, p));
        vel.push((w, v));
        bias_acc.push(c);
    }

    if let Some(base) = base_rigid {
        art.push(base);
        bias_force.push(velocity_force(&mut b, &base, base_vel));
    }

    // pass 2, from the leaves: U_i = I^A_i S_i, D_i = S_i^T U_i (+ motor inertia), u_i = tau_i - S_i^T p^A_i;
    // the parent (or a floating base) gets X^T (I^A - U D^-1 U^T) X and X^* (p^A + I^a c + U D^-1 u)
    let mut joint: Vec<Option<(V, V, NodeId, NodeId)>> = vec![None; n];
    for k in (0..n).rev() {
        let body = &robot.bodies[k];
        let dof = body.drive.dof;
        let axis = b.const_vec(body.axis);
        let ia = art[k];
        let (u_ang, u_lin) = match body.kind {
            JointKind::Revolute => (b.rot(&ia.a, axis), b.rot_t(&ia.b, axis)),
            JointKind::Prismatic => (b.rot(&ia.b, axis), b.rot(&ia.c, axis)),
        };
        let (pn, pf) = bias_force[k];
        let (along_u, along_p) = match body.kind {
            JointKind::Revolute => (b.dot(axis, u_ang), b.dot(axis, pn)),
            JointKind::Prismatic => (b.dot(axis, u_lin), b.dot(axis, pf)),
        };
        let d = b.g.add(along_u, armature[dof * nd + dof]);
        let one = b.c(1.0);
        let d_inv = b.g.div(one, d);
        let mut tau = b.var(Var::Tau(dof as u16));
        if let Some(h) = &h {
            tau = b.g.sub(tau, h[dof]);
        }
        let u = b.g.sub(tau, along_p);
        joint[k] = Some((u_ang, u_lin, d_inv, u));
        let Some(parent) = body.parent.or(floating.map(|_| n)) else {
            continue;
        };
        // I^a = I^A - W U^T with W = U / D
        let w_ang = b.vscale(u_ang, d_inv);
        let w_lin = b.vscale(u_lin, d_inv);
        let mut next = ia;
        for i in 0..3 {
            for c in 0..3 {
                if c >= i {
                    let t = b.g.mul(w_ang[i], u_ang[c]);
                    next.a[i][c] = b.g.sub(ia.a[i][c], t);
                    next.a[c][i] = next.a[i][c];
                    let t = b.g.mul(w_lin[i], u_lin[c]);
                    next.c[i][c] = b.g.sub(ia.c[i][c], t);
                    next.c[c][i] = next.c[i][c];
                }
                let t = b.g.mul(w_ang[i], u_lin[c]);
                next.b[i][c] = b.g.sub(ia.b[i][c], t);
            }
        }
        // I^a S = U (1 - S^T U / D) = 0 exactly when D has no motor inertia: along a coordinate axis that row
        // and column are zeros the graph cannot see (D - D D / D)
        if let Some(e) = coordinate_axis(body.axis).filter(|_| armature[dof * nd + dof] == zero) {
            for i in 0..3 {
                match body.kind {
                    JointKind::Revolute => {
                        next.a[e][i] = zero;
                        next.a[i][e] = zero;
                        next.b[e][i] = zero;
                    }
                    JointKind::Prismatic => {
                        next.c[e][i] = zero;
                        next.c[i][e] = zero;
                        next.b[i][e] = zero;
                    }
                }
            }
        }
        // p^a = p^A + I^a c + U (u / D)
        let ud = b.g.mul(u, d_inv);
        let ic = inertia_times(&mut b, &next, bias_acc[k]);
        let uu_ang = b.vscale(u_ang, ud);
        let uu_lin = b.vscale(u_lin, ud);
        let t = b.vadd(pn, ic.0);
        let pa_ang = b.vadd(t, uu_ang);
        let t = b.vadd(pf, ic.1);
        let pa_lin = b.vadd(t, uu_lin);
        let (r, p) = tf[k];
        let (r0, turn) = joint_turn(&mut b, body, in_plane);
        let turn = turn.map(|(e, t)| (e, t, &r0));
        let moved = inertia_to_parent(&mut b, &r, p, turn, &next);
        art[parent] = add_inertia(&mut b, &art[parent], &moved);
        let (fn_, ff) = force_to_parent(&mut b, &r, p, (pa_ang, pa_lin));
        let (qn, qf) = bias_force[parent];
        bias_force[parent] = (b.vadd(qn, fn_), b.vadd(qf, ff));
    }

    // a floating base: I^A_0 a_0 = f_0 - p^A_0 (its wrench: force then moment), a_0 its acceleration less g's;
    // its velocity coordinates' rates are a_0 with g's acceleration back (linear, angular)
    let mut ddq = vec![zero; nd];
    let root_acc = match floating {
        None => ([zero; 3], a0),
        Some(_) => {
            let mut wrench: Vec<NodeId> = [3, 4, 5, 0, 1, 2]
                .iter()
                .map(|&i| {
                    let t = b.var(Var::Tau(i));
                    match &h {
                        Some(h) => b.g.sub(t, h[i as usize]),
                        None => t,
                    }
                })
                .collect();
            let (pn, pf) = bias_force[n];
            for (w, p) in wrench.iter_mut().zip(pn.iter().chain(&pf)) {
                *w = b.g.sub(*w, *p);
            }
            let x = solve6(&mut b, &art[n], &wrench);
            let ang = [x[0], x[1], x[2]];
            let lin = [x[3], x[4], x[5]];
            for i in 0..3 {
                ddq[i] = b.g.sub(lin[i], a0[i]);
                ddq[3 + i] = ang[i];
            }
            (ang, lin)
        }
    };

    // pass 3, from the base: a' = X a_parent + c, q'' = (u - U^T a') / D, a = a' + S q''
    let mut acc: Vec<(V, V)> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        let parent_acc = match body.parent {
            Some(i) => acc[i],
            None => root_acc,
        };
        let (r, p) = tf[k];
        let (ar, lr) = motion_to_child(&mut b, &r, p, parent_acc);
        let (ca, cl) = bias_acc[k];
        let a1 = (b.vadd(ar, ca), b.vadd(lr, cl));
        let (u_ang, u_lin, d_inv, u) = joint[k].expect("pass 2 reached every body");
        let ua = b.dot(u_ang, a1.0);
        let ul = b.dot(u_lin, a1.1);
        let t = b.g.sub(u, ua);
        let t = b.g.sub(t, ul);
        let qdd = b.g.mul(t, d_inv);
        let axis = b.const_vec(body.axis);
        let sq = b.vscale(axis, qdd);
        acc.push(match body.kind {
            JointKind::Revolute => (b.vadd(a1.0, sq), a1.1),
            JointKind::Prismatic => (a1.0, b.vadd(a1.1, sq)),
        });
        ddq[body.drive.dof] = qdd;
    }
    for (i, &x) in ddq.iter().enumerate() {
        b.g.name_with(x, || format!("ddq{}", i + 1));
    }
    Some((b.g, ddq))
}

/// Each body's rigid spatial inertia (`rigid`) from its inertial parameters (numeric, symbolic or base).
pub(crate) fn rigid_inertias(
    b: &mut Builder,
    robot: &Robot,
    symbolic: bool,
    values: &mut Vec<f64>,
) -> Vec<Inertia6> {
    robot
        .bodies
        .iter()
        .enumerate()
        .map(|(k, body)| {
            let (j, ms, m) = b.body_inertia(k, body, symbolic, values);
            rigid(b, j, ms, m)
        })
        .collect()
}

/// The root's acceleration -g in its frame, as `newton_euler` writes it: in a symbolic model g is a parameter
/// (after every body's inertial parameters and a floating base's) times the URDF gravity's direction.
pub(crate) fn minus_gravity(
    b: &mut Builder,
    robot: &Robot,
    symbolic: bool,
    values: &mut Vec<f64>,
) -> V {
    let gvec = robot.gravity;
    let gnorm = gvec.iter().map(|x| x * x).sum::<f64>().sqrt();
    if symbolic && gnorm > 0.0 {
        let bodies = robot.bodies.len() + usize::from(robot.floating.is_some());
        let gv = b.var(Var::Param(gravity_index(b.base, bodies)));
        param(b.s, values, "g".into(), gnorm);
        [0, 1, 2].map(|i| b.scale(-gvec[i] / gnorm, gv))
    } else {
        b.const_vec(gvec.map(|x| -x))
    }
}

/// v x* I v for a rigid body's I and twist v = (w, v): (w x J w + MS x (w x v), M (w x v) + w x (w x MS)) by
/// the Jacobi identity, with (J, MS, M) the body's (A = J, B = [MS]x, C = M 1).
fn velocity_force(b: &mut Builder, i: &Inertia6, (w, v): (V, V)) -> (V, V) {
    let (j, ms, m) = (i.a, mass_moment(i), i.c[0][0]);
    let jw = b.rot(&j, w);
    let gyro = b.cross(w, jw);
    let wv = b.cross(w, v);
    let msxwv = b.cross(ms, wv);
    let wms = b.cross(w, ms);
    let wwms = b.cross(w, wms);
    let mwv = b.vscale(wv, m);
    (b.vadd(gyro, msxwv), b.vadd(mwv, wwms))
}

/// x with I x = r for a spatial inertia I (6 x 6 symmetric positive definite, motion (angular, linear) to
/// force (moment, force)), by its L D L^T: the one dense solve of a floating base's recursion.
fn solve6(b: &mut Builder, i: &Inertia6, r: &[NodeId]) -> Vec<NodeId> {
    let at = |x: usize, y: usize| -> NodeId {
        match (x < 3, y < 3) {
            (true, true) => i.a[x][y],
            (true, false) => i.b[x][y - 3],
            (false, true) => i.b[y][x - 3],
            (false, false) => i.c[x - 3][y - 3],
        }
    };
    let one = b.c(1.0);
    // l[x][y] (y < x) and d[x], column by column
    let mut l = [[one; 6]; 6];
    let mut d = [one; 6];
    let mut inv = [one; 6];
    for y in 0..6 {
        let mut dy = at(y, y);
        for k in 0..y {
            let t = b.g.mul(l[y][k], l[y][k]);
            let t = b.g.mul(t, d[k]);
            dy = b.g.sub(dy, t);
        }
        d[y] = dy;
        inv[y] = b.g.div(one, dy);
        for x in y + 1..6 {
            let mut e = at(x, y);
            for k in 0..y {
                let t = b.g.mul(l[x][k], l[y][k]);
                let t = b.g.mul(t, d[k]);
                e = b.g.sub(e, t);
            }
            l[x][y] = b.g.mul(e, inv[y]);
        }
    }
    // L z = r, D w = z, L^T x = w
    let mut z = r.to_vec();
    for x in 0..6 {
        for k in 0..x {
            let t = b.g.mul(l[x][k], z[k]);
            z[x] = b.g.sub(z[x], t);
        }
    }
    let mut out: Vec<NodeId> = (0..6).map(|x| b.g.mul(z[x], inv[x])).collect();
    for x in (0..6).rev() {
        for k in x + 1..6 {
            let t = b.g.mul(l[k][x], out[k]);
            out[x] = b.g.sub(out[x], t);
        }
    }
    out
}

/// The joint's constant rotation R0 (R = R0 K) and, when `in_plane` and the joint is revolute about a
/// coordinate axis, that axis and its turn K (for `inertia_to_parent`).
pub(crate) fn joint_turn(
    b: &mut Builder,
    body: &crate::robot::Body,
    in_plane: bool,
) -> (M3, Option<(usize, Turn)>) {
    let axis_turn =
        coordinate_axis(body.axis).filter(|_| in_plane && body.kind == JointKind::Revolute);
    let r0: M3 = body.rot.map(|row| b.const_vec(row));
    let turn = axis_turn.map(|e| {
        let d = body.drive;
        let angle = crate::expr::Angle::joint(d.dof as u16, d.multiplier, d.offset);
        let (sin, cos) = (b.s.sin(angle.clone()), b.s.cos(angle));
        let (s0, c) = (b.trig(sin), b.trig(cos));
        let s = b.scale(body.axis[e], s0);
        let cc = b.g.mul(c, c);
        let sc = b.g.mul(s, c);
        (e, (c, s, cc, sc))
    });
    (r0, turn)
}

/// The rigid body's spatial inertia about its origin: A = J, B = [MS]x, C = M 1.
pub(crate) fn rigid(b: &mut Builder, j: M3, ms: V, m: NodeId) -> Inertia6 {
    let zero = b.c(0.0);
    Inertia6 {
        a: j,
        b: skew(b, ms),
        c: [0, 1, 2].map(|i| [0, 1, 2].map(|c| if i == c { m } else { zero })),
    }
}

/// MS back from B = [MS]x.
fn mass_moment(i: &Inertia6) -> V {
    [i.b[2][1], i.b[0][2], i.b[1][0]]
}

/// [x]x, the cross product as a matrix.
pub(crate) fn skew(b: &mut Builder, x: V) -> M3 {
    let zero = b.c(0.0);
    let n = x.map(|e| b.g.neg(e));
    [[zero, n[2], x[1]], [x[2], zero, n[0]], [n[1], x[0], zero]]
}

/// The index of a unit coordinate axis (either sign).
pub(crate) fn coordinate_axis(axis: [f64; 3]) -> Option<usize> {
    let k = (0..3).find(|&k| axis[k].abs() == 1.0)?;
    (0..3).all(|i| i == k || axis[i] == 0.0).then_some(k)
}

pub(crate) fn mat_mul(b: &mut Builder, x: &M3, y: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|c| b.dot(x[i], [y[0][c], y[1][c], y[2][c]])))
}

pub(crate) fn transpose(x: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|c| x[c][i]))
}

/// R X R^T of a general X.
fn similar(b: &mut Builder, r: &M3, x: &M3) -> M3 {
    let rx = mat_mul(b, r, x);
    mat_mul(b, &rx, &transpose(r))
}

/// A motion of the parent (angular, linear about its origin, its axes) in the child's frame at (R, p):
/// (R^T w, R^T (v + w x p)).
pub(crate) fn motion_to_child(b: &mut Builder, r: &M3, p: V, (w, v): (V, V)) -> (V, V) {
    let wr = b.rot_t(r, w);
    let wp = b.cross(w, p);
    let t = b.vadd(v, wp);
    (wr, b.rot_t(r, t))
}

/// A force of the child (moment about its origin, force) in the parent's frame: (R n + p x R f, R f).
pub(crate) fn force_to_parent(b: &mut Builder, r: &M3, p: V, (n, f): (V, V)) -> (V, V) {
    let rf = b.rot(r, f);
    let rn = b.rot(r, n);
    let pxrf = b.cross(p, rf);
    (b.vadd(rn, pxrf), rf)
}

/// I m = (A w + B v, B^T w + C v).
pub(crate) fn inertia_times(b: &mut Builder, i: &Inertia6, (w, v): (V, V)) -> (V, V) {
    let aw = b.rot(&i.a, w);
    let bv = b.rot(&i.b, v);
    let btw = b.rot_t(&i.b, w);
    let cv = b.rot(&i.c, v);
    (b.vadd(aw, bv), b.vadd(btw, cv))
}

/// K M K^T for K the turn about coordinate axis k by the angle whose cosine and (signed) sine are c, s, with
/// (i, l, k) cyclic, p, q, r, t = M_ii, M_il, M_li, M_ll and c^2 + s^2 = 1:
///   M'_ii = t + (p - t) c^2 - (q + r) s c,   M'_ll = p + t - M'_ii,
///   M'_il = (p - t) s c + (q + r) c^2 - r,   M'_li = M'_il - (q - r),
/// the k column and row turned as vectors, M'_kk = M_kk: 4 multiplications for the plane's block instead of
/// about 16 by R M R^T (`crba::plane_turn` does the same for a symmetric J).
fn plane_turn(b: &mut Builder, k: usize, (c, s, cc, sc): Turn, m: &M3) -> M3 {
    let (i, l) = ((k + 1) % 3, (k + 2) % 3);
    let (p, q, r, t) = (m[i][i], m[i][l], m[l][i], m[l][l]);
    let dd = b.g.sub(p, t);
    let qr = b.g.add(q, r);
    let x = b.g.mul(dd, cc);
    let y = b.g.mul(qr, sc);
    let z = b.g.add(t, x);
    let mii = b.g.sub(z, y);
    let sum = b.g.add(p, t);
    let mll = b.g.sub(sum, mii);
    let x = b.g.mul(dd, sc);
    let y = b.g.mul(qr, cc);
    let z = b.g.add(x, y);
    let mil = b.g.sub(z, r);
    let mli = if q == r {
        mil
    } else {
        let d = b.g.sub(q, r);
        b.g.sub(mil, d)
    };
    let turn = |b: &mut Builder, x: NodeId, y: NodeId| {
        // (c x - s y, s x + c y)
        let cx = b.g.mul(c, x);
        let sy = b.g.mul(s, y);
        let sx = b.g.mul(s, x);
        let cy = b.g.mul(c, y);
        (b.g.sub(cx, sy), b.g.add(sx, cy))
    };
    let (mik, mlk) = turn(b, m[i][k], m[l][k]);
    let (mki, mkl) = if m[k][i] == m[i][k] && m[k][l] == m[l][k] {
        (mik, mlk)
    } else {
        turn(b, m[k][i], m[k][l])
    };
    let mut out = *m;
    out[i][i] = mii;
    out[l][l] = mll;
    out[i][l] = mil;
    out[l][i] = mli;
    out[i][k] = mik;
    out[l][k] = mlk;
    out[k][i] = mki;
    out[k][l] = mkl;
    out
}

/// A joint's turn: cos, signed sin, cos^2 and sin cos (shared by the three blocks).
pub(crate) type Turn = (NodeId, NodeId, NodeId, NodeId);

/// R M R^T for the joint's R = R0 K: K M K^T in the plane of the turn when the joint is revolute about a
/// coordinate axis and `in_plane`, then by the constant R0; otherwise by R.
pub(crate) fn turned(
    b: &mut Builder,
    r: &M3,
    turn: Option<(usize, Turn, &M3)>,
    m: &M3,
    symmetric: bool,
) -> M3 {
    let (r, m) = match turn {
        Some((k, t, r0)) => (r0, plane_turn(b, k, t, m)),
        None => (r, *m),
    };
    if symmetric {
        crate::recursion::crba::congruence(b, r, &m)
    } else {
        similar(b, r, &m)
    }
}

/// X^T I X for the child's frame at (R, p): the blocks turned (R A R^T, R B R^T, R C R^T), then moved by
/// P = [p]x: A + P B^T + (P B^T)^T - P C P, B + P C, C.
pub(crate) fn inertia_to_parent(
    b: &mut Builder,
    r: &M3,
    p: V,
    turn: Option<(usize, Turn, &M3)>,
    i: &Inertia6,
) -> Inertia6 {
    let a = turned(b, r, turn, &i.a, true);
    let bb = turned(b, r, turn, &i.b, false);
    let c = turned(b, r, turn, &i.c, true);
    let px = skew(b, p);
    let pbt = mat_mul(b, &px, &transpose(&bb));
    let pc = mat_mul(b, &px, &c);
    let mut out = Inertia6 { a, b: bb, c };
    for x in 0..3 {
        for y in 0..3 {
            out.b[x][y] = b.g.add(bb[x][y], pc[x][y]);
            if y >= x {
                let pcp: Vec<NodeId> = (0..3).map(|k| b.g.mul(pc[x][k], px[k][y])).collect();
                let pcp = b.g.sum(&pcp);
                let t = b.g.add(a[x][y], pbt[x][y]);
                let t = b.g.add(t, pbt[y][x]);
                out.a[x][y] = b.g.sub(t, pcp);
                out.a[y][x] = out.a[x][y];
            }
        }
    }
    out
}

pub(crate) fn add_inertia(b: &mut Builder, x: &Inertia6, y: &Inertia6) -> Inertia6 {
    let add = |b: &mut Builder, p: &M3, q: &M3| -> M3 {
        [0, 1, 2].map(|i| [0, 1, 2].map(|c| b.g.add(p[i][c], q[i][c])))
    };
    Inertia6 {
        a: add(b, &x.a, &y.a),
        b: add(b, &x.b, &y.b),
        c: add(b, &x.c, &y.c),
    }
}
