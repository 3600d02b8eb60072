//! Rigid-body kinematics shared by the recursions: `Builder`, which writes vector and frame operations as calculating-graph nodes (joint
//! transforms, inertial parameters, w' x p + w x (w x p)) for `newton_euler` and `crba`.

use crate::expr::symbols::Trig;
use crate::expr::{Angle, Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::robot::inertia::PARAM_NAMES;
use crate::robot::mat3::mat_vec;
use crate::robot::{JointKind, Mat3};

/// A 3-vector of graph nodes.
pub(crate) type V = [NodeId; 3];

// Numbers this small in a constant rotation matrix are rounding residue of exact zeros.
use crate::rules::numeric::ROUND_ZERO;

fn clean(x: f64) -> f64 {
    if x.abs() < ROUND_ZERO {
        if x != 0.0 {
            crate::rules::numeric::note(crate::rules::numeric::Rule::Rounded, 1);
        }
        0.0
    } else {
        x
    }
}

pub(crate) struct Builder<'a> {
    pub g: Graph,
    pub s: &'a mut Symbols,
    /// The model's base parameters standing in for the standard ones (None: the standard parameters).
    pub base: Option<&'a BaseSubstitution>,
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
        let t: [NodeId; 3] = [0, 1, 2].map(|i| self.g.mul(a[i], b[i]));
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

    /// Names the entries of `v` `name("x")`, `name("y")`, `name("z")` (made only where taken).
    pub(crate) fn name_vec(&mut self, v: V, name: impl Fn(&str) -> String) {
        for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
            self.g.name_with(v[k], || name(axis));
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
        let u = self.u_matrix(w, wd);
        self.rot(&u, x)
    }

    /// Khalil's U = [w']x + [w]x [w]x: U_ij = w_i w_j - d_ij |w|^2 + [w']x_ij.
    pub(crate) fn u_matrix(&mut self, w: V, wd: V) -> [V; 3] {
        let sq = w.map(|a| self.g.mul(a, a));
        let p = |b: &mut Self, i: usize, j: usize| b.g.mul(w[i], w[j]);
        let (xy, xz, yz) = (p(self, 0, 1), p(self, 0, 2), p(self, 1, 2));
        let d0 = self.g.add(sq[1], sq[2]);
        let d1 = self.g.add(sq[0], sq[2]);
        let d2 = self.g.add(sq[0], sq[1]);
        [
            [self.g.neg(d0), self.g.sub(xy, wd[2]), self.g.add(xz, wd[1])],
            [self.g.add(xy, wd[2]), self.g.neg(d1), self.g.sub(yz, wd[0])],
            [self.g.sub(xz, wd[1]), self.g.add(yz, wd[0]), self.g.neg(d2)],
        ]
    }

    /// J w' + w x (J w) written linear in J's entries (i, j, k cyclic):
    /// N_i = J_ii w'_i - J_ij U_ki + J_ik U_ji + J_jk (w_j^2 - w_k^2) + (J_kk - J_jj) w_j w_k,
    /// over the entries of U (shared with the body's force and its children's accelerations) and products of w.
    /// For a full symbolic J: 15 multiplications and 18 additions instead of 24 and 18.
    pub(crate) fn euler_linear(&mut self, w: V, wd: V, j: &[V; 3]) -> V {
        let u = self.u_matrix(w, wd);
        [0, 1, 2].map(|i| {
            let (jj, k) = ((i + 1) % 3, (i + 2) % 3);
            let t0 = self.g.mul(j[i][i], wd[i]);
            let t1 = self.g.mul(j[i][jj], u[k][i]);
            let t2 = self.g.mul(j[i][k], u[jj][i]);
            let sj = self.g.mul(w[jj], w[jj]);
            let sk = self.g.mul(w[k], w[k]);
            let dsq = self.g.sub(sj, sk);
            let t3 = self.g.mul(j[jj][k], dsq);
            let dj = self.g.sub(j[k][k], j[jj][jj]);
            let wjk = self.g.mul(w[jj], w[k]);
            let t4 = self.g.mul(dj, wjk);
            let a = self.g.sub(t0, t1);
            let a = self.g.add(a, t2);
            let a = self.g.add(a, t3);
            self.g.add(a, t4)
        })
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
                let ra = mat_vec(&body.rot, &body.axis);
                let p: V = [0, 1, 2].map(|i| {
                    let base = b.c(body.pos[i]);
                    let t = b.scale(ra[i], dist);
                    b.g.add(base, t)
                });
                (r, p)
            }
        }
    }

    /// (J about the origin, MS, M) of body k: constants, or the parameters XXk..Mk (indices 10k..10k+9); in a
    /// model in base parameters, the base parameter that keeps each standard one (a parameter of its own, or
    /// with `BaseSubstitution::computed` its definition over the standard parameters), and zero for the others.
    pub(crate) fn body_inertia(
        &mut self,
        k: usize,
        body: &crate::robot::Body,
        symbolic: bool,
        values: &mut Vec<f64>,
    ) -> ([V; 3], V, NodeId) {
        let base = self.base;
        let p: Vec<NodeId> = if !symbolic && base.is_none() {
            body.inertia.as_array().iter().map(|&x| self.c(x)).collect()
        } else {
            // the parameters the model's symbols stand for (the URDF frame's unless the model asked for the
            // internal frames'); in a model in base parameters, the base parameter that keeps each one, and
            // zero for the others
            let vals = body.parameters().as_array();
            // (name, value, the factor the slot takes it with)
            let own: Vec<Option<(String, f64, f64)>> = (0..10)
                .map(|i| match &base {
                    None => Some((format!("{}{}", PARAM_NAMES[i], k + 1), vals[i], 1.0)),
                    // a numeric model takes only the values
                    Some(b) => b.slot.get(10 * k + i).copied().flatten().map(|(j, f)| {
                        let name = if symbolic {
                            b.base[j].name.clone()
                        } else {
                            String::new()
                        };
                        (name, b.values[j], f)
                    }),
                })
                .collect();
            // base parameters in the slots of another frame's parameters (the grouping rules' frames) are
            // moved from that frame; the standard ones from the URDF frame's
            let about = base
                .as_ref()
                .and_then(|b| b.about.get(k).copied().flatten());
            let map = match (about, &body.frame) {
                (Some(about), _) => crate::robot::frames::map_from(&about, body),
                (None, Some(change)) if change.urdf_parameters => Some(change.parameter_map()),
                _ => None,
            };
            if symbolic {
                let computed = base.as_ref().and_then(|b| Some((b, b.computed.clone()?)));
                let vars: Vec<NodeId> = match computed {
                    // each base parameter computed from the standard ones, the model's parameters
                    Some((b, plan)) => (0..10)
                        .map(|i| match b.slot.get(10 * k + i).copied().flatten() {
                            Some((j, f)) => {
                                let v = self.base_sum(b, &plan, j, values);
                                self.scale(f, v)
                            }
                            None => self.c(0.0),
                        })
                        .collect(),
                    None => own
                        .into_iter()
                        .map(|o| match o {
                            Some((name, value, f)) => {
                                let idx = param(self.s, values, name, value);
                                let v = self.var(Var::Param(idx));
                                self.scale(f, v)
                            }
                            None => self.c(0.0),
                        })
                        .collect(),
                };
                match map {
                    // the URDF frame's parameters, moved into the internal frame (a constant linear map)
                    Some(map) => map
                        .iter()
                        .map(|row| {
                            let terms: Vec<NodeId> = (0..10)
                                .filter(|&t| row[t] != 0.0)
                                .map(|t| self.scale(row[t], vars[t]))
                                .collect();
                            self.g.sum(&terms)
                        })
                        .collect(),
                    None => vars,
                }
            } else {
                // numeric in base parameters: the base values (zero where grouped), moved into the body frame
                let v: Vec<f64> = own
                    .iter()
                    .map(|o| o.as_ref().map_or(0.0, |x| x.2 * x.1))
                    .collect();
                let moved: [f64; 10] = std::array::from_fn(|s| match &map {
                    Some(m) => (0..10).map(|t| m[s][t] * v[t]).sum(),
                    None => v[s],
                });
                crate::robot::frames::snap_parameters(moved)
                    .iter()
                    .map(|&x| self.c(x))
                    .collect()
            }
        };
        let j = [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]];
        (j, [p[6], p[7], p[8]], p[9])
    }

    /// (J about the origin, MS, M) of a floating base: constants, or the parameters XX0..M0 (Khalil's body 0),
    /// registered after every body's.
    pub(crate) fn base_inertia(
        &mut self,
        f: &crate::robot::FloatingBase,
        symbolic: bool,
        values: &mut Vec<f64>,
    ) -> ([V; 3], V, NodeId) {
        let vals = f.inertia.as_array();
        let p: Vec<NodeId> = (0..10)
            .map(|i| {
                if symbolic {
                    let idx = param(self.s, values, format!("{}0", PARAM_NAMES[i]), vals[i]);
                    self.var(Var::Param(idx))
                } else {
                    self.c(vals[i])
                }
            })
            .collect();
        let j = [[p[0], p[1], p[2]], [p[1], p[3], p[4]], [p[2], p[4], p[5]]];
        (j, [p[6], p[7], p[8]], p[9])
    }

    /// Base parameter `d` as its definition's sum over the standard parameters (symbols of the model), in the
    /// parts the definitions share (`base_sums`; the graph's hash-consing builds each part once).
    pub(crate) fn base_sum(
        &mut self,
        b: &BaseSubstitution,
        plan: &crate::expr::base_sums::Plan,
        d: usize,
        values: &mut Vec<f64>,
    ) -> NodeId {
        let parts: Vec<(NodeId, f64)> = plan.sums[d]
            .iter()
            .map(|&(part, sign)| (self.base_part(b, plan, part, values), sign))
            .collect();
        self.g.signed_sum(&parts)
    }

    fn base_part(
        &mut self,
        b: &BaseSubstitution,
        plan: &crate::expr::base_sums::Plan,
        part: usize,
        values: &mut Vec<f64>,
    ) -> NodeId {
        use crate::expr::base_sums::Part;
        let mut standard = |me: &mut Self, t: usize| {
            let value = b.standard_values.get(t).copied().unwrap_or(0.0);
            let idx = param(me.s, values, b.standard[t].clone(), value);
            me.var(Var::Param(idx))
        };
        match &plan.parts[part] {
            Part::Param(t) => standard(self, *t),
            Part::Scaled(k, ts) => {
                let terms: Vec<(NodeId, f64)> = ts
                    .iter()
                    .map(|&(t, sign)| (standard(self, t), sign))
                    .collect();
                let sum = self.g.signed_sum(&terms);
                self.scale(*k, sum)
            }
            &Part::Pair(x, y, sign) => {
                let a = self.base_part(b, plan, x, values);
                let c = self.base_part(b, plan, y, values);
                self.g.add_signed(a, c, sign)
            }
        }
    }
}

/// The index of the symbolic parameter g: after the inertial ones (10 per body, or the base parameters when
/// they are the model's; the joint parameters' come after g).
pub(crate) fn gravity_index(base: Option<&BaseSubstitution>, bodies: usize) -> u32 {
    base.filter(|b| b.computed.is_none())
        .map_or(10 * bodies, |b| {
            b.base.iter().filter(|p| p.keeps < 10 * bodies).count()
        }) as u32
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
pub(crate) fn param(symbols: &mut Symbols, values: &mut Vec<f64>, name: String, value: f64) -> u32 {
    if let Some(i) = symbols.param_names.iter().position(|n| *n == name) {
        return i as u32;
    }
    symbols.param_names.push(name);
    values.push(value);
    (symbols.param_names.len() - 1) as u32
}
