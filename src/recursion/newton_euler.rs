//! Phase 1: the Newton-Euler recursion written as a calculating graph (forward: angular velocity and
//! acceleration, linear acceleration of each body frame; backward: total forces and moments, joint forces).
//!
//! Inertial parameters are taken about the body-frame origin (Khalil's form), so the same recursion serves the
//! numeric model (parameters are constants) and the symbolic one (parameters are variables XX1 ... M_n, g).

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, Node, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::kinematics::{param, Builder, V};
use crate::robot::{JointKind, Robot};
use crate::rules::cost::OpCounts;

/// The graph of the recursion and where its results are.
pub struct NewtonEuler {
    pub graph: Graph,
    /// Joint force P_i of each DOF.
    pub tau: Vec<NodeId>,
    /// URDF values of the symbolic parameters (empty in numeric mode), in parameter order.
    pub param_values: Vec<f64>,
}

/// The nodes a recursion is given room for, per body.
const NODES_PER_BODY: usize = 256;

/// Build the recursion for `robot`. `symbolic`: inertial parameters and g are variables. `gravity`: false
/// leaves gravity out (for the Coriolis vector and the columns of H).
pub fn build(
    robot: &Robot,
    symbolic: bool,
    gravity: bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> NewtonEuler {
    build_variant(
        robot,
        symbolic,
        gravity,
        Formulation::DIRECT,
        &|_| false,
        base,
        symbols,
    )
}

/// How the recursion writes its products (every formulation computes the same values; the cheapest is kept
/// per output).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Formulation {
    /// w' x p + w x (w x p) as U p with Khalil's U = [w']x + [w]x [w]x (products of w shared by a body's
    /// force and its children's accelerations).
    pub u_form: bool,
    /// How each body's J w' + w x (J w) is written.
    pub moment: Moment,
}

/// The form of a body's moment J w' + w x (J w).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Moment {
    /// J w' and J w, then a cross product.
    Classic,
    /// Linear in J's entries over U's entries and products of w (`Builder::euler_linear`): 15 multiplications
    /// instead of 24 for a full J, the same additions.
    Linear,
    /// Per body, the cheaper of the two (mul + add, then mul) given what the recursion computes anyway (where J
    /// is sparse or w has zeros, the classic form can be cheaper).
    PerBody,
}

impl Formulation {
    pub const DIRECT: Formulation = Formulation {
        u_form: false,
        moment: Moment::Classic,
    };
    /// The formulations that compete, the direct one first (it wins ties). Each body's moment is chosen in
    /// the build (`Moment::PerBody`), never worse than the classic form there, so the classic formulations need
    /// not be built (on the PUMA 560, Stanford arm, RX-90, ur5, panda_arm and iiwa they never won).
    pub const ALL: [Formulation; 2] = [
        Formulation {
            u_form: false,
            moment: Moment::PerBody,
        },
        Formulation {
            u_form: true,
            moment: Moment::PerBody,
        },
    ];

    /// Every formulation there is, the ones that no longer compete included (tests and `ops_by_stage`).
    pub fn every() -> impl Iterator<Item = Formulation> {
        [false, true].into_iter().flat_map(|u_form| {
            [Moment::Classic, Moment::Linear, Moment::PerBody]
                .map(|moment| Formulation { u_form, moment })
        })
    }
}

/// `build` in a chosen formulation, with the joint rates `is_zero` says are zero left out (h_G at q' = q'' = 0,
/// n and h at q'' = 0), so the choices of `Moment::PerBody` are made on the graph the output needs.
pub fn build_variant(
    robot: &Robot,
    symbolic: bool,
    gravity: bool,
    form: Formulation,
    is_zero: &dyn Fn(&Var) -> bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
) -> NewtonEuler {
    let u_form = form.u_form;
    let n = robot.bodies.len();
    let mut b = Builder {
        // room for what the recursion builds on the robots measured (at most about 250 nodes a body), so that
        // its table is not grown and rehashed on the way
        g: Graph::with_capacity(NODES_PER_BODY * (n + 1)),
        s: symbols,
        base,
    };
    let mut param_values = Vec::new();

    // gravity: v'_0 = -g (in symbolic mode g is a symbol times the direction of the URDF's gravity); for a
    // floating base, in the base frame: -R^T g over the orientation's entries
    let gvec = if gravity { robot.gravity } else { [0.0; 3] };
    let gnorm = gvec.iter().map(|x| x * x).sum::<f64>().sqrt();
    let floating = robot.floating.as_ref();
    let mut vd0: V = if symbolic && gnorm > 0.0 {
        // g comes after the inertial parameters of every body (and the base's)
        let gid =
            crate::recursion::kinematics::gravity_index(base, n + usize::from(floating.is_some()));
        let gv = b.var(Var::Param(gid));
        [0, 1, 2].map(|i| {
            let k = -gvec[i] / gnorm;
            b.scale(k, gv)
        })
    } else {
        b.const_vec(gvec.map(|x| -x))
    };
    if let Some(f) = floating {
        vd0 = in_base_frame(&mut b, f, vd0);
    }

    // parameters of each body, then the floating base's
    let mut inertia: Vec<([V; 3], V, NodeId)> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        inertia.push(b.body_inertia(k, body, symbolic, &mut param_values));
    }
    let base_inertia = floating.map(|f| b.base_inertia(f, symbolic, &mut param_values));
    if symbolic && gnorm > 0.0 {
        param(b.s, &mut param_values, "g".into(), gnorm);
    }

    // forward recursion
    let zero = b.c(0.0);
    // a floating base's twist and acceleration (base frame, linear then angular): v'_0 = a + w x v - R^T g
    let (w0, wd0) = match floating {
        Some(_) => {
            let rate = |b: &mut Builder, v: Var| if is_zero(&v) { zero } else { b.var(v) };
            let v: V = [0, 1, 2].map(|i| rate(&mut b, Var::Dq(i)));
            let w: V = [3, 4, 5].map(|i| rate(&mut b, Var::Dq(i)));
            let a: V = [0, 1, 2].map(|i| rate(&mut b, Var::Ddq(i)));
            let wd: V = [3, 4, 5].map(|i| rate(&mut b, Var::Ddq(i)));
            let wxv = b.cross(w, v);
            let t = b.vadd(a, wxv);
            vd0 = b.vadd(t, vd0);
            b.name_vec(w, |axis| format!("w0{axis}"));
            b.name_vec(wd, |axis| format!("wd0{axis}"));
            b.name_vec(vd0, |axis| format!("vd0{axis}"));
            (w, wd)
        }
        None => ([zero; 3], [zero; 3]),
    };
    let mut rots: Vec<[V; 3]> = Vec::with_capacity(n);
    let mut poss: Vec<V> = Vec::with_capacity(n);
    let mut w: Vec<V> = Vec::with_capacity(n);
    let mut wd: Vec<V> = Vec::with_capacity(n);
    let mut vd: Vec<V> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        let d = body.drive;
        let rate = |b: &mut Builder, v: Var| if is_zero(&v) { zero } else { b.var(v) };
        let dq = rate(&mut b, Var::Dq(d.dof as u16));
        let ddq = rate(&mut b, Var::Ddq(d.dof as u16));
        let qd = b.scale(d.multiplier, dq);
        let qdd = b.scale(d.multiplier, ddq);
        let axis = b.const_vec(body.axis);
        let (r, p) = b.joint_transform(body);
        let (wp, wdp, vdp) = match body.parent {
            Some(pi) => (w[pi], wd[pi], vd[pi]),
            None => (w0, wd0, vd0),
        };
        // v'_k = R^T (v'_p + w'_p x p + w_p x (w_p x p))
        let up = b.u_times(u_form, wp, wdp, p);
        let acc = b.vadd(vdp, up);
        let mut vdk = b.rot_t(&r, acc);
        let wi = b.rot_t(&r, wp);
        let wdi = b.rot_t(&r, wdp);
        let (wk, wdk) = match body.kind {
            JointKind::Revolute => {
                let aqd = b.vscale(axis, qd);
                let aqdd = b.vscale(axis, qdd);
                let wk = b.vadd(wi, aqd);
                let cor = b.cross(wi, aqd);
                let wdk = b.vadd(wdi, aqdd);
                (wk, b.vadd(wdk, cor))
            }
            JointKind::Prismatic => {
                let aqd = b.vscale(axis, qd);
                let aqdd = b.vscale(axis, qdd);
                let two = b.c(2.0);
                let cor = b.cross(wi, aqd);
                let cor2 = b.vscale(cor, two);
                vdk = b.vadd(vdk, cor2);
                vdk = b.vadd(vdk, aqdd);
                (wi, wdi)
            }
        };
        let id = k + 1;
        b.name_vec(wk, |axis| format!("w{id}{axis}"));
        b.name_vec(wdk, |axis| format!("wd{id}{axis}"));
        b.name_vec(vdk, |axis| format!("vd{id}{axis}"));
        rots.push(r);
        poss.push(p);
        w.push(wk);
        wd.push(wdk);
        vd.push(vdk);
    }

    // backward recursion: F = M v' + w' x MS + w x (w x MS);  N = J w' + w x (J w) + MS x v'
    let mut f: Vec<V> = vec![[zero; 3]; n];
    let mut m: Vec<V> = vec![[zero; 3]; n];
    for k in 0..n {
        let (_, ms, mass) = inertia[k];
        let fa = b.vscale(vd[k], mass);
        let ums = b.u_times(u_form, w[k], wd[k], ms);
        f[k] = b.vadd(fa, ums);
    }
    let force_used = forces_used(robot);
    let mut known = Known::default();
    if form.moment == Moment::PerBody {
        let forces = (0..n).filter(|&i| force_used[i]).map(|i| &f[i]);
        let roots: Vec<NodeId> = [&w[..], &wd[..], &vd[..]]
            .into_iter()
            .flatten()
            .chain(forces)
            .flatten()
            .copied()
            .collect();
        known.mark(&b.g, &roots);
    }
    for k in 0..n {
        let (j, ms, _) = inertia[k];
        let classic = |b: &mut Builder| {
            let jwd = b.rot(&j, wd[k]);
            let jw = b.rot(&j, w[k]);
            let gyro = b.cross(w[k], jw);
            b.vadd(jwd, gyro)
        };
        let nsum = match form.moment {
            Moment::Classic => classic(&mut b),
            Moment::Linear => b.euler_linear(w[k], wd[k], &j),
            Moment::PerBody => {
                // what each form adds to the nodes the joint forces need anyway (the rejected form stays
                // unreachable); the cheaper by the one rule, ties to the classic one
                let a = classic(&mut b);
                let l = b.euler_linear(w[k], wd[k], &j);
                let (ca, cl) = (known.added(&b.g, &a), known.added(&b.g, &l));
                let pick = if !crate::rules::cost::cheaper(ca, cl) {
                    l
                } else {
                    a
                };
                known.mark(&b.g, &pick);
                pick
            }
        };
        let msv = b.cross(ms, vd[k]);
        let nk = b.vadd(nsum, msv);
        b.name_vec(f[k], |axis| format!("F{}{axis}", k + 1));
        b.name_vec(nk, |axis| format!("N{}{axis}", k + 1));
        m[k] = nk;
    }
    let mut tau_body = vec![zero; n];
    // the floating base's own force and moment, about its origin
    let mut base_force = base_inertia.map(|(j, ms, mass)| {
        let fa = b.vscale(vd0, mass);
        let ums = b.u_times(u_form, w0, wd0, ms);
        let f = b.vadd(fa, ums);
        let jwd = b.rot(&j, wd0);
        let jw = b.rot(&j, w0);
        let gyro = b.cross(w0, jw);
        let t = b.vadd(jwd, gyro);
        let msv = b.cross(ms, vd0);
        (f, b.vadd(t, msv))
    });
    for k in (0..n).rev() {
        let (fk, mk) = (f[k], m[k]);
        b.name_vec(fk, |axis| format!("f{}{axis}", k + 1));
        b.name_vec(mk, |axis| format!("n{}{axis}", k + 1));
        let axis = b.const_vec(robot.bodies[k].axis);
        tau_body[k] = match robot.bodies[k].kind {
            JointKind::Revolute => b.dot(axis, mk),
            JointKind::Prismatic => b.dot(axis, fk),
        };
        if let Some(p) = robot.bodies[k].parent {
            // f_p += R f_k;  n_p += R n_k + p x (R f_k)
            let rf = b.rot(&rots[k], fk);
            let rn = b.rot(&rots[k], mk);
            let pxrf = b.cross(poss[k], rf);
            f[p] = b.vadd(f[p], rf);
            let t = b.vadd(m[p], rn);
            m[p] = b.vadd(t, pxrf);
        } else if let Some((bf, bm)) = base_force.as_mut() {
            let rf = b.rot(&rots[k], fk);
            let rn = b.rot(&rots[k], mk);
            let pxrf = b.cross(poss[k], rf);
            *bf = b.vadd(*bf, rf);
            let t = b.vadd(*bm, rn);
            *bm = b.vadd(t, pxrf);
        }
    }
    let mut tau = vec![zero; robot.dofs.len()];
    // the wrench on a floating base: force then moment, in the base frame
    if let Some((bf, bm)) = base_force {
        tau[..3].copy_from_slice(&bf);
        tau[3..6].copy_from_slice(&bm);
    }
    for (k, body) in robot.bodies.iter().enumerate() {
        let d = body.drive;
        let t = b.scale(d.multiplier, tau_body[k]);
        tau[d.dof] = b.g.add(tau[d.dof], t);
    }
    for (i, &t) in tau.iter().enumerate() {
        b.g.name_with(t, || format!("P{}", i + 1));
    }
    NewtonEuler {
        graph: b.g,
        tau,
        param_values,
    }
}

/// Which bodies' total forces f the joint forces depend on: a prismatic joint's own, and every force that reaches
/// its parent's moment through a non-zero joint offset (p x R f) or its parent's force when that is used (a
/// floating base's force is a result: every force reaches it).
fn forces_used(robot: &Robot) -> Vec<bool> {
    let mut used: Vec<bool> = Vec::with_capacity(robot.bodies.len());
    // children come after their parents, so a parent's answer is known first
    for body in &robot.bodies {
        let through_parent = match body.parent {
            Some(p) => body.pos != [0.0; 3] || used[p],
            None => robot.floating.is_some(),
        };
        used.push(body.kind == JointKind::Prismatic || through_parent);
    }
    used
}

/// A world vector in the floating base's frame: (R_0 R)^T x, with R the orientation's entries (variables) and
/// R_0 the free joint's constant placement.
pub(crate) fn in_base_frame(b: &mut Builder, f: &crate::robot::FloatingBase, x: V) -> V {
    let r0: [V; 3] = f.rot.map(|row| b.const_vec(row));
    let placed = b.rot_t(&r0, x);
    let r: [V; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|j| b.var(Var::BaseRot((3 * i + j) as u8))));
    b.rot_t(&r, placed)
}

/// The nodes a recursion computes anyway, grown as its parts are chosen, so the cost of a candidate part is
/// what it adds (linear in the part's new nodes, not in the graph).
#[derive(Default)]
struct Known {
    seen: Vec<bool>,
}

impl Known {
    fn grow(&mut self, g: &Graph) {
        self.seen.resize(g.len(), false);
    }

    /// Marks `roots` and everything they depend on as computed.
    fn mark(&mut self, g: &Graph, roots: &[NodeId]) {
        self.grow(g);
        let mut stack = roots.to_vec();
        while let Some(a) = stack.pop() {
            if std::mem::replace(&mut self.seen[a as usize], true) {
                continue;
            }
            stack.extend(g.children(a));
        }
    }

    /// Multiplications and additions `roots` need beyond the computed nodes (sines and cosines are leaves
    /// both forms share).
    fn added(&mut self, g: &Graph, roots: &[NodeId]) -> OpCounts {
        self.grow(g);
        let mut visited: Vec<NodeId> = Vec::new();
        let mut stack = roots.to_vec();
        let mut c = OpCounts::default();
        while let Some(a) = stack.pop() {
            if std::mem::replace(&mut self.seen[a as usize], true) {
                continue;
            }
            visited.push(a);
            match g.nodes[a as usize] {
                Node::Add(..) | Node::Sub(..) => c.add += 1,
                Node::Mul(..) => c.mul += 1,
                _ => {}
            }
            stack.extend(g.children(a));
        }
        // back to what was known before
        for a in visited {
            self.seen[a as usize] = false;
        }
        c
    }
}
