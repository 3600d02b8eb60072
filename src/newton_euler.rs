//! Phase 1: the Newton-Euler recursion written as a calculating graph (forward: angular velocity and
//! acceleration, linear acceleration of each body frame; backward: total forces and moments, joint forces).
//!
//! Inertial parameters are taken about the body-frame origin (Khalil's form), so the same recursion serves the
//! numeric model (parameters are constants) and the symbolic one (parameters are variables XX1 ... M_n, g).

use crate::expr::symbols::Trig;
use crate::expr::{Angle, Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::robot::inertia::PARAM_NAMES;
use crate::robot::{JointKind, Mat3, Robot};

pub(crate) type V = [NodeId; 3];

/// The graph of the recursion and where its results are.
pub struct NewtonEuler {
    pub graph: Graph,
    /// Joint force P_i of each DOF.
    pub tau: Vec<NodeId>,
    /// URDF values of the symbolic parameters (empty in numeric mode), in parameter order.
    pub param_values: Vec<f64>,
}

/// Numbers this small in a constant rotation matrix are rounding residue of exact zeros.
const ROUND_ZERO: f64 = 1e-15;

fn clean(x: f64) -> f64 {
    if x.abs() < ROUND_ZERO {
        0.0
    } else {
        x
    }
}

pub(crate) struct Builder<'a> {
    pub g: Graph,
    pub s: &'a mut Symbols,
}

impl Builder<'_> {
    pub(crate) fn c(&mut self, x: f64) -> NodeId {
        self.g.constant(clean(x))
    }

    pub(crate) fn var(&mut self, v: Var) -> NodeId {
        let id = self.s.intern(v);
        self.g.var(id, self.s)
    }

    pub(crate) fn trig(&mut self, t: Trig) -> NodeId {
        match t {
            Trig::Const(x) => self.c(x),
            Trig::Var(sign, id) => {
                let v = self.g.var(id, self.s);
                if sign < 0.0 {
                    self.g.neg(v)
                } else {
                    v
                }
            }
        }
    }

    pub(crate) fn scale(&mut self, k: f64, x: NodeId) -> NodeId {
        let c = self.c(k);
        self.g.mul(c, x)
    }

    pub(crate) fn vadd(&mut self, a: V, b: V) -> V {
        [0, 1, 2].map(|i| self.g.add(a[i], b[i]))
    }

    pub(crate) fn vscale(&mut self, a: V, k: NodeId) -> V {
        a.map(|x| self.g.mul(x, k))
    }

    pub(crate) fn cross(&mut self, a: V, b: V) -> V {
        [0, 1, 2].map(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let p = self.g.mul(a[j], b[k]);
            let q = self.g.mul(a[k], b[j]);
            self.g.sub(p, q)
        })
    }

    pub(crate) fn dot(&mut self, a: V, b: V) -> NodeId {
        let t: Vec<NodeId> = (0..3).map(|i| self.g.mul(a[i], b[i])).collect();
        self.g.sum(&t)
    }

    /// R x
    pub(crate) fn rot(&mut self, r: &[V; 3], x: V) -> V {
        [0, 1, 2].map(|i| self.dot(r[i], x))
    }

    /// R^T x
    pub(crate) fn rot_t(&mut self, r: &[V; 3], x: V) -> V {
        [0, 1, 2].map(|j| {
            let col = [r[0][j], r[1][j], r[2][j]];
            self.dot(col, x)
        })
    }

    pub(crate) fn const_vec(&mut self, v: [f64; 3]) -> V {
        v.map(|x| self.c(x))
    }

    pub(crate) fn name_vec(&mut self, v: V, prefix: &str) {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            self.g.name(v[k], format!("{prefix}{axis}"));
        }
    }

    /// w' x x + w x (w x x), directly or as U x.
    pub(crate) fn u_times(&mut self, u_form: bool, w: V, wd: V, x: V) -> V {
        if !u_form {
            let t1 = self.cross(wd, x);
            let t2 = self.cross(w, x);
            let t3 = self.cross(w, t2);
            return self.vadd(t1, t3);
        }
        let sq = w.map(|a| self.g.mul(a, a));
        let p = |b: &mut Self, i: usize, j: usize| b.g.mul(w[i], w[j]);
        let (xy, xz, yz) = (p(self, 0, 1), p(self, 0, 2), p(self, 1, 2));
        let d0 = self.g.add(sq[1], sq[2]);
        let d1 = self.g.add(sq[0], sq[2]);
        let d2 = self.g.add(sq[0], sq[1]);
        let u = [
            [self.g.neg(d0), self.g.sub(xy, wd[2]), self.g.add(xz, wd[1])],
            [self.g.add(xy, wd[2]), self.g.neg(d1), self.g.sub(yz, wd[0])],
            [self.g.sub(xz, wd[1]), self.g.add(yz, wd[0]), self.g.neg(d2)],
        ];
        self.rot(&u, x)
    }

    /// Rotation (as graph nodes) and position of a body's frame in its parent body's frame.
    pub(crate) fn joint_transform(&mut self, body: &crate::robot::Body) -> ([V; 3], V) {
        let b = self;
        let d = body.drive;
        match body.kind {
            JointKind::Revolute => {
                let angle = Angle::joint(d.dof as u16, d.multiplier, d.offset);
                let sin = b.s.sin(angle.clone());
                let cos = b.s.cos(angle);
                let (s, c) = (b.trig(sin), b.trig(cos));
                let (k0, kc, ks) = axis_rotation_parts(body.axis);
                let r: [V; 3] = [0, 1, 2].map(|i| {
                    [0, 1, 2].map(|j| {
                        let sum = |m: &Mat3| (0..3).map(|l| body.rot[i][l] * m[l][j]).sum::<f64>();
                        let (a0, ac, as_) = (b.c(sum(&k0)), sum(&kc), sum(&ks));
                        let tc = b.scale(ac, c);
                        let ts = b.scale(as_, s);
                        let t = b.g.add(a0, tc);
                        b.g.add(t, ts)
                    })
                });
                (r, b.const_vec(body.pos))
            }
            JointKind::Prismatic => {
                let r: [V; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|j| b.c(body.rot[i][j])));
                let q = b.var(Var::Q(d.dof as u16));
                let mq = b.scale(d.multiplier, q);
                let off = b.c(d.offset);
                let dist = b.g.add(mq, off);
                let ra = crate::robot::urdf::mat_vec(&body.rot, &body.axis);
                let p: V = [0, 1, 2].map(|i| {
                    let base = b.c(body.pos[i]);
                    let t = b.scale(ra[i], dist);
                    b.g.add(base, t)
                });
                (r, p)
            }
        }
    }

    /// (J about the origin, MS, M) of body k: constants, or the parameters XXk..Mk (indices 10k..10k+9).
    pub(crate) fn body_inertia(
        &mut self,
        k: usize,
        body: &crate::robot::Body,
        symbolic: bool,
        values: &mut Vec<f64>,
    ) -> ([V; 3], V, NodeId) {
        let vals = body.inertia.as_array();
        let p: Vec<NodeId> = if symbolic {
            (0..10)
                .map(|i| {
                    let idx = param(
                        self.s,
                        values,
                        format!("{}{}", PARAM_NAMES[i], k + 1),
                        vals[i],
                    );
                    self.var(Var::Param(idx))
                })
                .collect()
        } else {
            vals.iter().map(|&x| self.c(x)).collect()
        };
        let j = [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]];
        (j, [p[6], p[7], p[8]], p[9])
    }
}

/// Rotation by `angle` about unit axis a: a a^T + (1 - a a^T) c + [a]x s, as three constant matrices.
fn axis_rotation_parts(a: [f64; 3]) -> (Mat3, Mat3, Mat3) {
    let mut k0 = [[0.0; 3]; 3];
    let mut kc = [[0.0; 3]; 3];
    let ks = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
    for i in 0..3 {
        for j in 0..3 {
            k0[i][j] = a[i] * a[j];
            kc[i][j] = if i == j { 1.0 } else { 0.0 } - a[i] * a[j];
        }
    }
    (k0, kc, ks)
}

/// The index of parameter `name`, registered on first use (so a second recursion over the same symbols, e.g.
/// without gravity, names the same parameters).
fn param(symbols: &mut Symbols, values: &mut Vec<f64>, name: String, value: f64) -> u32 {
    if let Some(i) = symbols.param_names.iter().position(|n| *n == name) {
        return i as u32;
    }
    symbols.param_names.push(name);
    values.push(value);
    (symbols.param_names.len() - 1) as u32
}

/// Build the recursion for `robot`. `symbolic`: inertial parameters and g are variables. `gravity`: false
/// leaves gravity out (for the Coriolis vector and the columns of H).
pub fn build(robot: &Robot, symbolic: bool, gravity: bool, symbols: &mut Symbols) -> NewtonEuler {
    build_variant(robot, symbolic, gravity, false, symbols)
}

/// `build` with a choice of formulation: `u_form` computes w' x p + w x (w x p) as U p with Khalil's
/// U = [w']x + [w]x [w]x (products of w shared by a body's force and its children's accelerations).
pub fn build_variant(
    robot: &Robot,
    symbolic: bool,
    gravity: bool,
    u_form: bool,
    symbols: &mut Symbols,
) -> NewtonEuler {
    let n = robot.bodies.len();
    let mut b = Builder {
        g: Graph::new(),
        s: symbols,
    };
    let mut param_values = Vec::new();

    // gravity: v'_0 = -g (in symbolic mode g is a symbol times the direction of the URDF's gravity)
    let gvec = if gravity { robot.gravity } else { [0.0; 3] };
    let gnorm = gvec.iter().map(|x| x * x).sum::<f64>().sqrt();
    let vd0: V = if symbolic && gnorm > 0.0 {
        // g comes after the 10 parameters of every body
        let gid = 10 * n as u32;
        let gv = b.var(Var::Param(gid));
        [0, 1, 2].map(|i| {
            let k = -gvec[i] / gnorm;
            b.scale(k, gv)
        })
    } else {
        b.const_vec(gvec.map(|x| -x))
    };

    // parameters of each body
    let mut inertia: Vec<([V; 3], V, NodeId)> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        inertia.push(b.body_inertia(k, body, symbolic, &mut param_values));
    }
    if symbolic && gnorm > 0.0 {
        param(b.s, &mut param_values, "g".into(), gnorm);
    }

    // forward recursion
    let zero = b.c(0.0);
    let mut rots: Vec<[V; 3]> = Vec::with_capacity(n);
    let mut poss: Vec<V> = Vec::with_capacity(n);
    let mut w: Vec<V> = Vec::with_capacity(n);
    let mut wd: Vec<V> = Vec::with_capacity(n);
    let mut vd: Vec<V> = Vec::with_capacity(n);
    for (k, body) in robot.bodies.iter().enumerate() {
        let d = body.drive;
        let dq = b.var(Var::Dq(d.dof as u16));
        let ddq = b.var(Var::Ddq(d.dof as u16));
        let qd = b.scale(d.multiplier, dq);
        let qdd = b.scale(d.multiplier, ddq);
        let axis = b.const_vec(body.axis);
        let (r, p) = b.joint_transform(body);
        let (wp, wdp, vdp) = match body.parent {
            Some(pi) => (w[pi], wd[pi], vd[pi]),
            None => ([zero; 3], [zero; 3], vd0),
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
        b.name_vec(wk, &format!("w{id}"));
        b.name_vec(wdk, &format!("wd{id}"));
        b.name_vec(vdk, &format!("vd{id}"));
        rots.push(r);
        poss.push(p);
        w.push(wk);
        wd.push(wdk);
        vd.push(vdk);
    }

    // backward recursion
    let mut f: Vec<V> = vec![[zero; 3]; n];
    let mut m: Vec<V> = vec![[zero; 3]; n];
    for k in 0..n {
        let (j, ms, mass) = inertia[k];
        // F = M v' + w' x MS + w x (w x MS);  N = J w' + w x (J w) + MS x v'
        let fa = b.vscale(vd[k], mass);
        let ums = b.u_times(u_form, w[k], wd[k], ms);
        let fk = b.vadd(fa, ums);
        let jwd = b.rot(&j, wd[k]);
        let jw = b.rot(&j, w[k]);
        let gyro = b.cross(w[k], jw);
        let msv = b.cross(ms, vd[k]);
        let nsum = b.vadd(jwd, gyro);
        let nk = b.vadd(nsum, msv);
        b.name_vec(fk, &format!("F{}", k + 1));
        b.name_vec(nk, &format!("N{}", k + 1));
        f[k] = fk;
        m[k] = nk;
    }
    let mut tau_body = vec![zero; n];
    for k in (0..n).rev() {
        let (fk, mk) = (f[k], m[k]);
        b.name_vec(fk, &format!("f{}", k + 1));
        b.name_vec(mk, &format!("n{}", k + 1));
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
        }
    }
    let mut tau = vec![zero; robot.dofs.len()];
    for (k, body) in robot.bodies.iter().enumerate() {
        let d = body.drive;
        let t = b.scale(d.multiplier, tau_body[k]);
        tau[d.dof] = b.g.add(tau[d.dof], t);
    }
    for (i, &t) in tau.iter().enumerate() {
        b.g.name(t, format!("P{}", i + 1));
    }
    NewtonEuler {
        graph: b.g,
        tau,
        param_values,
    }
}
