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

    /// The output of a name, exactly as written (`h` and `H` are different outputs).
    pub fn parse(s: &str) -> Option<Output> {
        Output::ALL.into_iter().find(|o| o.name() == s)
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
    /// Cost of the closed form, when its expressions are developed.
    pub closed: Option<OpCounts>,
    /// Cost of the customised recursion (every output has one).
    pub recursive: Option<OpCounts>,
    /// The chosen form: `nodes` are the entries (vector, or matrix row-major).
    pub graph: Graph,
    pub nodes: Vec<NodeId>,
    /// The recursion, kept when the closed form is chosen (so the choice can be made again).
    #[serde(skip)]
    pub recursion: Option<(Graph, Vec<NodeId>)>,
}

impl OutputCode {
    /// The recursive form of the output (graph and entries).
    pub fn recursive_form(&self) -> (&Graph, &[NodeId]) {
        match (&self.recursion, self.chosen) {
            (Some((g, n)), _) => (g, n),
            _ => (&self.graph, &self.nodes),
        }
    }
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
        Output::C if n > crate::develop::C_TENSOR_DOF => None,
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

/// C = (1/2) dn/dq' from the graph of n (n is quadratic in q', so C q' = n and C_ij = sum_k c_ijk q'_k with the
/// Christoffel symbols c_ijk): one forward derivative per q'_j, each touching only what depends on q'_j.
fn christoffel_by_derivative(
    model: &Model,
    n_graph: &(Graph, Vec<NodeId>),
) -> (Graph, Vec<NodeId>) {
    let n = model.dof();
    let s = &model.symbols;
    let (mut g, nodes) = n_graph.clone();
    let half = g.constant(0.5);
    let mut c = vec![half; n * n];
    for j in 0..n {
        let Some(v) = s.intern_lookup(Var::Dq(j as u16)) else {
            continue;
        };
        let d = g.derivative(&nodes, v, s);
        for i in 0..n {
            c[i * n + j] = g.mul(half, d[i]);
        }
    }
    (g, c)
}

/// Every output's customised recursion (what `generate` builds; linear in the number of bodies except C).
pub fn recursive_all(model: &mut Model) -> Vec<OutputCode> {
    let mut res: Vec<OutputCode> = Vec::new();
    for out in Output::ALL {
        let form = match out {
            Output::C => {
                let n_graph = res
                    .iter()
                    .find(|o| o.output == Output::N)
                    .map(|o| (o.graph.clone(), o.nodes.clone()))
                    .expect("n comes before C");
                let by_derivative = christoffel_by_derivative(model, &n_graph);
                let d =
                    crate::graph_opt::optimise(by_derivative.0, by_derivative.1, &model.symbols);
                match recursive_form(model, out)
                    .map(|(g, nodes)| crate::graph_opt::optimise(g, nodes, &model.symbols))
                {
                    Some(p)
                        if cost(&p.0, &p.1, &model.symbols) < cost(&d.0, &d.1, &model.symbols) =>
                    {
                        p
                    }
                    _ => d,
                }
            }
            _ => {
                let (g, nodes) =
                    recursive_form(model, out).expect("every output but C has a recursion");
                crate::graph_opt::optimise(g, nodes, &model.symbols)
            }
        };
        let counts = form
            .0
            .counts(&needed(out, &form.1, model.dof()), &model.symbols);
        res.push(OutputCode {
            output: out,
            chosen: Choice::Recursive,
            closed: None,
            recursive: Some(counts),
            graph: form.0,
            nodes: form.1,
            recursion: None,
        });
    }
    res
}

/// Whether the closed form of `out` can be built (every expression it needs is developed).
pub fn closed_available(model: &Model, out: Output) -> bool {
    match out {
        Output::P => model.has_all(ExprKind::P),
        Output::H => model.has_all(ExprKind::H),
        Output::HG => model.has_all(ExprKind::HG),
        Output::N | Output::C => model.has_all(ExprKind::C),
        Output::Nle => model.has_all(ExprKind::C) && model.has_all(ExprKind::HG),
    }
}

/// Every output in its chosen form: the closed form competes where its expressions are developed (and
/// reduced), the recursion (already in `model.outputs`) otherwise stands.
pub fn choose_all(model: &mut Model) -> Result<()> {
    let mut outputs = std::mem::take(&mut model.outputs);
    for code in &mut outputs {
        let out = code.output;
        // back to the recursion first, so choosing again starts from both forms
        if let Some((g, nodes)) = code.recursion.take() {
            code.graph = g;
            code.nodes = nodes;
            code.chosen = Choice::Recursive;
        }
        code.closed = None;
        if !closed_available(model, out) {
            continue;
        }
        let (cg, cn) = closed_form(model, out);
        let (cg, cn) = crate::graph_opt::optimise(cg, cn, &model.symbols);
        let closed = cg.counts(&needed(out, &cn, model.dof()), &model.symbols);
        code.closed = Some(closed);
        let rec = code.recursive.unwrap_or_default();
        if closed.total() <= rec.total() {
            let g = std::mem::replace(&mut code.graph, cg);
            let nodes = std::mem::replace(&mut code.nodes, cn);
            code.recursion = Some((g, nodes));
            code.chosen = Choice::Closed;
        }
    }
    model.outputs = outputs;
    Ok(())
}
