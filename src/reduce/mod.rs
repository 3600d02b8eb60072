//! Phases 3 and 4: trigonometric identities eliminated, like addends united, identical expressions eliminated,
//! and the result stored back as a calculating graph; then, for each output the export emits (P, H, h_G, the
//! Coriolis vector n, the Christoffel matrix C), the cheaper of the closed form and the customised
//! Newton-Euler recursion is chosen.

pub mod factor;
pub mod levels;
pub mod mixed;
pub mod outputs;
pub mod shared;
pub mod single_angles;

use crate::develop::Progress;
use crate::expr::analytic::ExprKind;
use crate::expr::fxhash::FxHashMap;
use crate::expr::{trig, Poly};
use crate::graph::{Graph, NodeId};
pub use crate::model::reduction::{Limited, PhaseCounts, ReduceOptions, Reduction};
use crate::model::stats::{self, Counts};
use crate::model::Model;
pub use crate::recursion::forms::{Choice, Output, OutputCode};
use crate::rules::error::{Error, Result};

fn normal_key(p: &Poly) -> Option<Vec<(crate::expr::Mono, u64)>> {
    let k0 = p.terms.first()?.1;
    Some(
        p.terms
            .iter()
            .map(|(m, k)| (m.clone(), (k / k0).to_bits()))
            .collect(),
    )
}

/// Develop one more expression of a model (`Model::develop_expression`); on a reduced model it is reduced too
/// (its trigonometric identities), so that every developed expression of a reduced model has its reduced form.
pub fn develop_expression(m: &mut Model, name: &str, progress: Progress) -> Result<()> {
    let (kind, index) = {
        let e = m.develop_expression(name, progress)?;
        (e.kind, e.index.clone())
    };
    if m.reduction.is_some() {
        if let Some(i) = m.developed_index(kind, &index) {
            if m.expressions[i].reduced.is_none() {
                let p = m.expressions[i].developed.clone();
                let limits = m.limits();
                let (r, _) = trig::eliminate(&p, &mut m.symbols, &limits);
                m.expressions[i].reduced = Some(r);
            }
        }
    }
    Ok(())
}

/// Reduce a developed model (phases 3 and 4) with progress reports (phase, done, total). What its developments
/// approximate they count themselves; the rest of the tally (identities, angles) is the reduction's.
pub fn reduce_with_progress(model: &Model, o: &ReduceOptions, progress: Progress) -> Result<Model> {
    let (m, tally) = crate::rules::numeric::tallied(|| reduce_untallied(model, o, progress));
    m.map(|m| Model {
        tally: m.tally.plus(tally),
        ..m
    })
}

fn reduce_untallied(model: &Model, o: &ReduceOptions, progress: Progress) -> Result<Model> {
    let mut m = model.clone();
    m.timed(|m| reduce_timed(m, o, progress))?;
    Ok(m)
}

/// The reduction of `m` in place, under its limits and this call's deadline.
fn reduce_timed(m: &mut Model, o: &ReduceOptions, progress: Progress) -> Result<()> {
    m.develop_selection(&o.develop, &mut |what, d, t| progress(what, d, t))?;
    let developed = stats::flat_total(m.expressions.iter().map(|e| &e.developed), &m.symbols);
    let total = m.expressions.len();
    let mut identities = 0;
    let mut limited = Vec::new();
    let limits = m.limits();
    for i in 0..total {
        if !progress("trig", i, total) {
            return Err(Error::Cancelled(m.expressions[i].name.clone()));
        }
        let start = crate::rules::limits::seconds();
        let (p, st) = if o.trig && !limits.past_deadline() {
            trig::eliminate(&m.expressions[i].developed, &mut m.symbols, &limits)
        } else if o.trig {
            let st = trig::TrigStats {
                limited: Some("deadline"),
                ..Default::default()
            };
            (m.expressions[i].developed.clone(), st)
        } else {
            (m.expressions[i].developed.clone(), Default::default())
        };
        identities += st.identities;
        if let Some(limit) = st.limited {
            limited.push(Limited {
                name: m.expressions[i].name.clone(),
                limit,
            });
        }
        m.expressions[i].reduced = Some(p);
        let out = match m.expressions[i].kind {
            ExprKind::P => Output::P,
            ExprKind::H => Output::H,
            ExprKind::C => Output::C,
            ExprKind::HG => Output::HG,
            ExprKind::B => Output::B,
            ExprKind::DPDq | ExprKind::DPDdq => Output::DP,
        };
        m.add_seconds(out, crate::rules::limits::seconds() - start);
    }
    progress("trig", total, total);
    let after_trig = stats::flat_total(m.expressions.iter().map(|e| e.best()), &m.symbols);

    // identical expressions (up to a constant factor): a copy costs one multiplication (none for +-1)
    let mut first: FxHashMap<Vec<(crate::expr::Mono, u64)>, usize> = FxHashMap::default();
    let mut identical = 0;
    let mut unique_polys = Vec::new();
    let mut copies = Counts::default();
    for (i, e) in m.expressions.iter().enumerate() {
        let p = e.best();
        match normal_key(p) {
            Some(k) => match first.get(&k) {
                Some(&j) if j != i => {
                    identical += 1;
                    let ratio = p.terms[0].1 / m.expressions[j].best().terms[0].1;
                    copies.ops.mul += usize::from(ratio.abs() != 1.0);
                }
                _ => {
                    first.insert(k, i);
                    unique_polys.push(p);
                }
            },
            None => unique_polys.push(p),
        }
    }
    let mut after_identical =
        stats::flat_total(unique_polys.iter().copied(), &m.symbols).plus(copies);
    after_identical.ops.trig = after_trig.ops.trig;

    progress("graph", 0, 1);
    // phase 4: one graph for the reduced expressions and the closed form of every output whose expressions
    // are all developed (their entries are those expressions, or sums of them times rates)
    // past the deadline phase 4 builds only the graph of the expressions, in the first order and refactored no
    // further (what is left unreduced is large): no closed form competes, the outputs keep their recursions
    let late = limits.past_deadline();
    let mut closed: Vec<(Output, Vec<Poly>)> = Vec::new();
    for o in Output::ALL.into_iter().chain(Output::CLOSURE) {
        if !late && outputs::closed_available(m, o) {
            closed.push((o, outputs::closed_polys(m, o)));
        }
    }
    // three orders of the Horner rule (variables first, shared coefficients first, the chain's order), each
    // in its own graph refactored as a whole: the expressions keep the cheapest graph, and each output's
    // closed form chooses among them for itself (`choose_all`); above MAX_ALTERNATIVE_ADDENDS only the first
    let mut built: Vec<(Graph, Vec<NodeId>, outputs::Entries)> = Vec::new();
    let closed_addends: usize = closed
        .iter()
        .flat_map(|(_, ps)| ps)
        .map(|p| p.terms.len())
        .sum();
    let alternatives = !late && closed_addends <= crate::rules::limits::MAX_ALTERNATIVE_ADDENDS;
    let chain_order = factor::chain_priority(&m.symbols, m.dof());
    for (coefficients_first, chain) in [(false, false), (true, false), (false, true)] {
        if (coefficients_first || chain) && !alternatives {
            break;
        }
        let mut f = factor::Factorer::new(&m.symbols, &limits);
        f.coefficients_first = coefficients_first;
        if chain {
            f.priority = Some(&chain_order);
        }
        let mut roots: Vec<NodeId> = m.expressions.iter().map(|e| f.build(e.best())).collect();
        let n_expr = roots.len();
        for (_, polys) in &closed {
            roots.extend(polys.iter().map(|p| f.build(p)));
        }
        let (graph, roots) = if late {
            (f.graph, roots)
        } else {
            crate::graph::opt::optimise_candidate(f.graph, roots, &m.symbols)
        };
        let mut at = n_expr;
        let closed_nodes: Vec<(Output, Vec<NodeId>)> = closed
            .iter()
            .map(|(o, polys)| {
                let entries = roots[at..at + polys.len()].to_vec();
                at += polys.len();
                (*o, entries)
            })
            .collect();
        built.push((graph, roots[..n_expr].to_vec(), closed_nodes));
    }
    // each output's entries in graphs of their own: sharing their sub-sums (`shared`), level by level (`levels`)
    let mut shared: Vec<(Graph, outputs::Entries)> = Vec::new();
    for (o, polys) in &closed {
        if alternatives {
            for (g, nodes) in shared::forms(polys, &m.symbols, &limits, &chain_order) {
                shared.push((g, vec![(*o, nodes)]));
            }
        }
        // level by level under its own limit per output (the panda's H and h_G, beside its large P and C)
        for (g, nodes) in levels::forms(polys, &m.symbols, &limits, &chain_order, m.dof()) {
            shared.push((g, vec![(*o, nodes)]));
        }
    }
    let candidates: Vec<(&Graph, &outputs::Entries)> = built
        .iter()
        .map(|(g, _, c)| (g, c))
        .chain(shared.iter().map(|(g, c)| (g, c)))
        .collect();
    outputs::choose_all(m, &candidates, alternatives)?;
    let (graph, nodes) = built
        .into_iter()
        .map(|(g, nodes, _)| (g, nodes))
        .min_by_key(|(g, nodes)| {
            let c = g.counts(nodes, &m.symbols);
            (c.total(), c.mul)
        })
        .expect("the first order is always built");
    let (graph, nodes) = if late {
        (graph, nodes)
    } else {
        crate::graph::opt::optimise(graph, nodes, &m.symbols)
    };
    let gc = graph.counts(&nodes, &m.symbols);
    let graph_counts = Counts {
        addends: after_identical.addends,
        ops: gc,
    };
    progress("graph", 1, 1);
    let newton_euler = m.graph.counts(&m.tau, &m.symbols);
    m.reduction = Some(Reduction {
        options: o.clone(),
        phases: vec![
            PhaseCounts {
                phase: "developed",
                label: "fully developed",
                counts: developed,
            },
            PhaseCounts {
                phase: "trig",
                label: "trigonometric identities eliminated",
                counts: after_trig,
            },
            PhaseCounts {
                phase: "identical",
                label: "identical expressions eliminated",
                counts: after_identical,
            },
            PhaseCounts {
                phase: "graph",
                label: "reduced calculating graph",
                counts: graph_counts,
            },
        ],
        identities,
        identical_expressions: identical,
        limited,
        graph,
        nodes,
        newton_euler,
    });
    Ok(())
}

/// Reduce a model: `reduce(&Model, &ReduceOptions) -> Result<Model>`.
pub fn reduce(model: &Model, o: &ReduceOptions) -> Result<Model> {
    reduce_with_progress(model, o, &mut |_, _, _| true)
}
