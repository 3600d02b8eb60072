//! The functions export emits (P, H, h_G, the Coriolis vector n, the Christoffel matrix C), each built in two
//! forms where both exist: *closed* (the reduced expressions, factored into a graph) and *recursive* (the
//! customised Newton-Euler graph, specialised: h_G = P(q, 0, 0); columns of H = P without gravity at q' = 0,
//! q'' = e_j; n = P without gravity at q'' = 0). The cheaper by mul + add is chosen.

use super::factor::Factorer;
use crate::analytic::ExprKind;
use crate::error::Result;
use crate::expr::{Mono, Poly, Symbols, Var};
use crate::graph::{Graph, NodeId, OpCounts};
use crate::model::Model;
use crate::newton_euler;
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Output {
    /// Inverse dynamics P(q, q', q'') (vector).
    P,
    /// Inertia matrix H(q) (matrix, row-major; symmetric).
    H,
    /// Gravity vector h_G(q).
    #[serde(rename = "hG")]
    HG,
    /// Coriolis/centrifugal vector n(q, q') = C(q, q') q'.
    #[serde(rename = "n")]
    N,
    /// Christoffel matrix C(q, q') (row-major).
    C,
    /// Nonlinear effects h(q, q') = n + h_G (P at q'' = 0).
    #[serde(rename = "h")]
    Nle,
}

impl Output {
    pub const ALL: [Output; 6] = [
        Output::P,
        Output::H,
        Output::HG,
        Output::N,
        Output::C,
        Output::Nle,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Output::P => "P",
            Output::H => "H",
            Output::HG => "hG",
            Output::N => "n",
            Output::C => "C",
            Output::Nle => "h",
        }
    }

    pub fn parse(s: &str) -> Option<Output> {
        Output::ALL
            .into_iter()
            .find(|o| o.name().eq_ignore_ascii_case(s))
    }

    pub fn is_matrix(self) -> bool {
        matches!(self, Output::H | Output::C)
    }

    pub fn uses_dq(self) -> bool {
        matches!(self, Output::P | Output::N | Output::C | Output::Nle)
    }

    pub fn uses_ddq(self) -> bool {
        self == Output::P
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Choice {
    Closed,
    Recursive,
}

/// One output function in its chosen form.
#[derive(Clone, Debug, Serialize)]
pub struct OutputCode {
    pub output: Output,
    pub chosen: Choice,
    pub closed: OpCounts,
    pub recursive: Option<OpCounts>,
    /// The chosen form: `nodes` are the entries (vector, or matrix row-major).
    pub graph: Graph,
    pub nodes: Vec<NodeId>,
}

fn dq_mono(symbols: &mut Symbols, j: usize, k: usize) -> Mono {
    let a = symbols.intern(Var::Dq(j as u16));
    let b = symbols.intern(Var::Dq(k as u16));
    Mono::from_factors(vec![(a, 1), (b, 1)])
}

/// The closed-form polynomials of an output (entries row-major).
fn closed_polys(model: &mut Model, out: Output) -> Vec<Poly> {
    let n = model.dof();
    // expressions by (kind, index), so the loops below are not quadratic in the number of expressions
    let index: std::collections::HashMap<(ExprKind, Vec<usize>), usize> = model
        .expressions
        .iter()
        .enumerate()
        .map(|(i, e)| ((e.kind, e.index.clone()), i))
        .collect();
    let get = |m: &Model, kind: ExprKind, ix: &[usize]| -> Poly {
        index
            .get(&(kind, ix.to_vec()))
            .map(|&i| m.expressions[i].best().clone())
            .unwrap_or_default()
    };
    match out {
        Output::P => (0..n).map(|i| get(model, ExprKind::P, &[i])).collect(),
        Output::HG => (0..n).map(|i| get(model, ExprKind::HG, &[i])).collect(),
        Output::H => (0..n * n)
            .map(|x| {
                get(
                    model,
                    ExprKind::H,
                    &[(x / n).min(x % n), (x / n).max(x % n)],
                )
            })
            .collect(),
        Output::N | Output::Nle => (0..n)
            .map(|i| {
                let mut acc = if out == Output::Nle {
                    get(model, ExprKind::HG, &[i])
                } else {
                    Poly::zero()
                };
                for j in 0..n {
                    for k in j..n {
                        let c = get(model, ExprKind::C, &[i, j, k]);
                        if !c.is_zero() {
                            let m = dq_mono(&mut model.symbols, j, k);
                            acc = acc.add(&c.mul(&Poly {
                                terms: vec![(m, 1.0)],
                                dropped: 0,
                            }));
                        }
                    }
                }
                acc
            })
            .collect(),
        Output::C => (0..n * n)
            .map(|x| {
                let (i, j) = (x / n, x % n);
                // C_ij = sum_k c_ijk q'_k with c_ijk = C_ijk (j = k) or C_i(jk)/2
                let mut acc = Poly::zero();
                for k in 0..n {
                    let (a, b) = (j.min(k), j.max(k));
                    let c = get(model, ExprKind::C, &[i, a, b]);
                    if c.is_zero() {
                        continue;
                    }
                    let dq = model.symbols.intern(Var::Dq(k as u16));
                    let half = if j == k { 1.0 } else { 0.5 };
                    acc = acc.add(&c.mul(&Poly {
                        terms: vec![(Mono::var(dq, 1), half)],
                        dropped: 0,
                    }));
                }
                acc
            })
            .collect(),
    }
}

fn closed_form(model: &mut Model, out: Output) -> (Graph, Vec<NodeId>) {
    let polys = closed_polys(model, out);
    let mut f = Factorer::new(&model.symbols);
    let nodes = polys.iter().map(|p| f.build(p)).collect();
    (f.graph, nodes)
}

/// Nodes that must be computed (a symmetric matrix's upper triangle suffices).
fn needed(out: Output, nodes: &[NodeId], n: usize) -> Vec<NodeId> {
    if out == Output::H {
        (0..n * n)
            .filter(|x| x / n <= x % n)
            .map(|x| nodes[x])
            .collect()
    } else {
        nodes.to_vec()
    }
}

fn recursive_form(model: &mut Model, out: Output) -> Option<(Graph, Vec<NodeId>)> {
    let n = model.dof();
    match out {
        Output::P | Output::HG => {
            let rates_zero = out == Output::HG;
            Some(best_recursion(model, true, move |v: &Var| {
                rates_zero && matches!(v, Var::Dq(_) | Var::Ddq(_))
            }))
        }
        Output::H => Some(crate::crba::build(
            &model.robot,
            model.options.symbolic,
            &mut model.symbols,
        )),
        Output::N | Output::Nle => {
            // P at q'' = 0, without gravity (n) or with it (n + h_G)
            Some(best_recursion(model, out == Output::Nle, |v: &Var| {
                matches!(v, Var::Ddq(_))
            }))
        }
        Output::C => {
            // Christoffel symbols by polarisation of n(q') = P without gravity at q'' = 0:
            // c_ijk = (n(e_j + e_k) - n(e_j) - n(e_k)) / 2, C_ij = sum_k c_ijk q'_k
            let ne = newton_euler::build(
                &model.robot,
                model.options.symbolic,
                false,
                &mut model.symbols,
            );
            let s = model.symbols.clone();
            let mut g = Graph::new();
            let at = |g: &mut Graph, j: usize, k: usize| {
                ne.graph
                    .specialise_into(g, &ne.tau, &s, |v| match *s.var(v) {
                        Var::Ddq(_) => Some(0.0),
                        Var::Dq(l) => Some(if l as usize == j || l as usize == k {
                            1.0
                        } else {
                            0.0
                        }),
                        _ => None,
                    })
            };
            let diag: Vec<Vec<NodeId>> = (0..n).map(|j| at(&mut g, j, j)).collect();
            let half = g.constant(0.5);
            let zero = g.constant(0.0);
            let mut c = vec![zero; n * n];
            for j in 0..n {
                for k in j..n {
                    let gamma: Vec<NodeId> = if j == k {
                        diag[j].clone()
                    } else {
                        let both = at(&mut g, j, k);
                        (0..n)
                            .map(|i| {
                                let d = g.sub(both[i], diag[j][i]);
                                let d = g.sub(d, diag[k][i]);
                                g.mul(half, d)
                            })
                            .collect()
                    };
                    for i in 0..n {
                        let dqk = g.var(s.intern_lookup(Var::Dq(k as u16))?, &s);
                        let t = g.mul(gamma[i], dqk);
                        c[i * n + j] = g.add(c[i * n + j], t);
                        if j != k {
                            let dqj = g.var(s.intern_lookup(Var::Dq(j as u16))?, &s);
                            let t = g.mul(gamma[i], dqj);
                            c[i * n + k] = g.add(c[i * n + k], t);
                        }
                    }
                }
            }
            Some((g, c))
        }
    }
}

/// mul + add, then mul (a multiplication costs more than an addition): the order in which forms are compared.
fn cost(g: &Graph, nodes: &[NodeId], s: &Symbols) -> (usize, usize) {
    let c = g.counts(nodes, s);
    (c.total(), c.mul)
}

/// The recursion (with or without gravity, the variables `zero` set to 0) in the cheaper of its two
/// formulations (direct, or with the U matrix).
fn best_recursion(
    model: &mut Model,
    gravity: bool,
    zero: impl Fn(&Var) -> bool,
) -> (Graph, Vec<NodeId>) {
    let mut forms = [false, true].map(|u_form| {
        let ne = newton_euler::build_variant(
            &model.robot,
            model.options.symbolic,
            gravity,
            u_form,
            &mut model.symbols,
        );
        let s = &model.symbols;
        let g = ne
            .graph
            .specialise(&ne.tau, s, |v| zero(s.var(v)).then_some(0.0));
        let c = cost(&g.0, &g.1, s);
        (g, c)
    });
    forms.sort_by_key(|f| f.1);
    let [(best, _), _] = forms;
    best
}

/// Every output in its chosen form.
pub fn build_all(model: &mut Model) -> Result<Vec<OutputCode>> {
    let mut res = Vec::new();
    for out in Output::ALL {
        let (cg, cn) = closed_form(model, out);
        let (cg, cn) = crate::graph_opt::optimise(cg, cn, &model.symbols);
        let closed = cg.counts(&needed(out, &cn, model.dof()), &model.symbols);
        let rec = recursive_form(model, out)
            .map(|(g, nodes)| crate::graph_opt::optimise(g, nodes, &model.symbols));
        let recursive = rec
            .as_ref()
            .map(|(g, nodes)| g.counts(&needed(out, nodes, model.dof()), &model.symbols));
        let use_rec = recursive.is_some_and(|r| r.total() < closed.total());
        let (graph, nodes, chosen) = match (use_rec, rec) {
            (true, Some((g, nodes))) => (g, nodes, Choice::Recursive),
            _ => (cg, cn, Choice::Closed),
        };
        res.push(OutputCode {
            output: out,
            chosen,
            closed,
            recursive,
            graph,
            nodes,
        });
    }
    Ok(res)
}
