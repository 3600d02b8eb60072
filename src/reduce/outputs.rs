//! The closed forms of the outputs (P, H, h_G, the Coriolis vector n, the Christoffel matrix C, h = n + h_G): their
//! entries as polynomials of the reduced expressions, and the choice, per output, between the closed form (in the
//! phase-4 graph) and the customised recursion built by `generate`.

use crate::expr::analytic::ExprKind;
use crate::expr::{Mono, Poly, Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::model::Model;
use crate::recursion::forms::{Choice, Output};
use crate::recursion::recursive::needed;
use crate::rules::cost::cheaper;
use crate::rules::cost::OpCounts;
use crate::rules::error::Result;

fn dq_mono(symbols: &mut Symbols, j: usize, k: usize) -> Mono {
    let a = symbols.intern(Var::Dq(j as u16));
    let b = symbols.intern(Var::Dq(k as u16));
    Mono::from_factors(vec![(a, 1), (b, 1)])
}

/// The closed-form polynomials of an output (entries row-major).
pub(crate) fn closed_polys(model: &mut Model, out: Output) -> Vec<Poly> {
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
    let m = model.closure.as_ref().map_or(0, |c| c.rows.len());
    match out {
        Output::B => (0..n * m)
            .map(|x| get(model, ExprKind::B, &[x / m, x % m]))
            .collect(),
        Output::J => (0..m * n)
            .map(|x| get(model, ExprKind::B, &[x % n, x / n]).neg())
            .collect(),
        Output::Phi
        | Output::Pc
        | Output::Y
        | Output::Yb
        | Output::Theta
        | Output::Ag
        | Output::DP
        | Output::FD => Vec::new(),
        Output::P => {
            let rigid: Vec<Poly> = (0..n).map(|i| get(model, ExprKind::P, &[i])).collect();
            let symbolic = model.options.symbolic;
            let base = model.base.clone();
            match crate::recursion::joint_terms::polys(
                &model.robot,
                &mut model.symbols,
                symbolic,
                base.as_deref(),
                false,
            ) {
                Some(joint) => rigid.iter().zip(&joint).map(|(p, j)| p.add(j)).collect(),
                None => rigid,
            }
        }
        Output::HG => (0..n).map(|i| get(model, ExprKind::HG, &[i])).collect(),
        Output::H => {
            let mut h: Vec<Poly> = (0..n * n)
                .map(|x| {
                    get(
                        model,
                        ExprKind::H,
                        &[(x / n).min(x % n), (x / n).max(x % n)],
                    )
                })
                .collect();
            let symbolic = model.options.symbolic;
            let base = model.base.clone();
            if let Some(ia) = crate::recursion::joint_terms::polys(
                &model.robot,
                &mut model.symbols,
                symbolic,
                base.as_deref(),
                true,
            ) {
                for (j, a) in ia.iter().enumerate() {
                    h[j * n + j] = h[j * n + j].add(a);
                }
            }
            h
        }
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
                    }));
                }
                acc
            })
            .collect(),
    }
}

/// Whether the closed form of `out` can be built (every expression it needs is developed).
pub fn closed_available(model: &Model, out: Output) -> bool {
    match out {
        Output::P => model.has_all(ExprKind::P),
        Output::H => model.has_all(ExprKind::H),
        Output::HG => model.has_all(ExprKind::HG),
        Output::N | Output::C => model.has_all(ExprKind::C),
        Output::Nle => model.has_all(ExprKind::C) && model.has_all(ExprKind::HG),
        // J = -B^T: the same developed expressions
        Output::B | Output::J => model.closure.is_some() && model.has_all(ExprKind::B),
        Output::Phi
        | Output::Pc
        | Output::Y
        | Output::Yb
        | Output::Theta
        | Output::Ag
        | Output::DP
        | Output::FD => false,
    }
}

/// The closed form's entries of each output in one phase-4 graph.
pub type Entries = Vec<(Output, Vec<NodeId>)>;

/// Every output in its chosen form: the closed form (its entries in each candidate phase-4 graph, as they
/// are there and, if `alone`, refactored on their own; the cheapest kept) competes where its expressions are developed;
/// the recursion (already in `model.outputs`) stands otherwise.
pub fn choose_all(model: &mut Model, phase4: &[(&Graph, &Entries)], alone: bool) -> Result<()> {
    let n = model.dof();
    let mut outputs = std::mem::take(&mut model.outputs);
    for code in &mut outputs {
        let out = code.output;
        let start = crate::rules::limits::seconds();
        // back to the recursion first, so choosing again starts from both forms
        if let Some((g, nodes)) = code.recursion.take() {
            code.graph = g;
            code.nodes = nodes;
            code.chosen = Choice::Recursive;
        }
        code.closed = None;
        code.mixed = None;
        let mut best: Option<(OpCounts, Graph, Vec<NodeId>)> = None;
        // the part of each graph this output needs, as its own graph; refactored on its own, what the other
        // outputs shared is not shared any more, which can be cheaper or dearer
        let parts: Vec<(Graph, Vec<NodeId>, OpCounts)> = phase4
            .iter()
            .filter_map(|(graph, closed)| {
                let (_, entries) = closed.iter().find(|(o, _)| *o == out)?;
                let (g, nodes) = graph.specialise(entries, &model.symbols, |_| None);
                let counts = g.counts(&needed(out, &nodes, n), &model.symbols);
                Some((g, nodes, counts))
            })
            .collect();
        let least = parts.iter().map(|p| p.2.total()).min().unwrap_or(0);
        for (cg, cn, part_counts) in parts {
            let mut forms = vec![(cg, cn)];
            // a part far dearer than the cheapest is not refactored again nor its constants sunk: those
            // steps save a few percent, never enough to make it the cheapest
            if part_counts.total().saturating_mul(100)
                <= least.saturating_mul(crate::rules::limits::CLOSED_CANDIDATE_REACH_PERCENT)
            {
                if alone {
                    let (g, nodes) = &forms[0];
                    forms.push(crate::graph::opt::optimise_candidate(
                        g.clone(),
                        nodes.clone(),
                        &model.symbols,
                    ));
                }
                // each also with its constants taken down where that saves their products (closed forms
                // only: in the recursion's C it saved 2 of 178 mul on the PUMA's P and cost 8 % in time)
                let sunk: Vec<(Graph, Vec<NodeId>)> = forms
                    .iter()
                    .filter_map(|(g, nodes)| {
                        crate::graph::constant_sinking::sink(g, nodes, &model.symbols)
                    })
                    .collect();
                forms.extend(sunk);
            }
            for (k, (g, nodes)) in forms.into_iter().enumerate() {
                // the part itself was counted above
                let counts = if k == 0 {
                    part_counts
                } else {
                    g.counts(&needed(out, &nodes, n), &model.symbols)
                };
                if best
                    .as_ref()
                    .is_none_or(|b| cheaper(counts, b.0) && counts != b.0)
                {
                    best = Some((counts, g, nodes));
                }
            }
        }
        let Some((_, cg, cn)) = best else {
            continue;
        };
        // the cheapest candidate refactored in full (each was refactored once)
        let (cg, cn) = crate::graph::opt::optimise(cg, cn, &model.symbols);
        let counts = cg.counts(&needed(out, &cn, n), &model.symbols);
        let done = |m: &mut Model| m.add_seconds(out, crate::rules::limits::seconds() - start);
        code.closed = Some(counts);
        let mixed = super::mixed::mix(
            out,
            n,
            (&code.graph, &code.nodes),
            (&cg, &cn),
            &model.symbols,
        );
        let rec = code.recursive.unwrap_or_default();
        if let Some(m) = mixed {
            let g = std::mem::replace(&mut code.graph, m.graph);
            let nodes = std::mem::replace(&mut code.nodes, m.nodes);
            code.recursion = Some((g, nodes));
            code.mixed = Some((m.counts, m.closed_entries));
            code.chosen = Choice::Mixed;
        } else if cheaper(counts, rec) {
            let g = std::mem::replace(&mut code.graph, cg);
            let nodes = std::mem::replace(&mut code.nodes, cn);
            code.recursion = Some((g, nodes));
            code.chosen = Choice::Closed;
        }
        done(model);
    }
    model.outputs = outputs;
    Ok(())
}
