//! A closed form whose entries share sub-sums, and its entries factored alone in the chain's order. Phase 4
//! factors each entry by itself within the graph of all expressions (`factor`), so terms that several entries
//! add alike (the PUMA's H22, H23 and H33 share four, H12 and H13 nine) are computed in each. Here the terms
//! equal up to sign across the output's entries are the parts of `pair_sums`, and the shared pairs are added
//! once. Up to four builds, each refactored by `graph_opt`: the entries alone in the chain's order
//! (`factor::chain_priority`), then, where they share pairs, every shared sum and every entry's rest factored
//! by the Horner rule in its counting order or in the chain's, or the pairs as plain additions (`graph_opt`
//! then takes the common factors out). They compete with phase 4's graphs, output by output
//! (`outputs::choose_all`).

use crate::expr::{Mono, Poly, Symbols};
use crate::graph::{Graph, NodeId};
use crate::reduce::factor::Factorer;
use crate::rules::limits::Limits;
use crate::rules::limits::{SHARED_MAX_ROUNDS, SHARED_MAX_WORK};

enum Part {
    Term(Mono, f64),
    Pair(usize, usize, f64),
}

/// The output's entries (`polys`, row-major) in every build (`chain`: `factor::chain_priority`): the chain's order alone only, when the entries
/// share no term or the work is past `SHARED_MAX_WORK`.
pub fn forms(
    polys: &[Poly],
    symbols: &Symbols,
    limits: &Limits,
    chain: &[usize],
) -> Vec<(Graph, Vec<NodeId>)> {
    // equal entries once (H's lower triangle is its upper one)
    let mut unique: Vec<&Poly> = Vec::new();
    let of: Vec<usize> = polys
        .iter()
        .map(|p| match unique.iter().position(|u| u.terms == p.terms) {
            Some(i) => i,
            None => {
                unique.push(p);
                unique.len() - 1
            }
        })
        .collect();
    let mut out = Vec::new();
    {
        let mut f = Factorer::new(symbols, limits);
        f.priority = Some(chain);
        let nodes: Vec<NodeId> = unique.iter().map(|p| f.build(p)).collect();
        out.push((f.graph, nodes));
    }
    let work: usize = unique.iter().map(|p| p.terms.len().pow(2)).sum();
    if work > SHARED_MAX_WORK {
        return finish(out, &of, symbols);
    }
    let mut parts: Vec<Part> = Vec::new();
    let mut ids: crate::expr::fxhash::FxHashMap<(Mono, u64), usize> = Default::default();
    let mut sums: Vec<Vec<(usize, f64)>> = unique
        .iter()
        .map(|p| {
            p.terms
                .iter()
                .map(|(m, k)| {
                    let id = *ids
                        .entry((m.clone(), k.abs().to_bits()))
                        .or_insert_with(|| {
                            parts.push(Part::Term(m.clone(), k.abs()));
                            parts.len() - 1
                        });
                    (id, k.signum())
                })
                .collect()
        })
        .collect();
    let pairs = crate::expr::pair_sums::take_pairs(&mut sums, parts.len(), SHARED_MAX_ROUNDS);
    if !pairs.is_empty() {
        parts.extend(pairs.into_iter().map(|(a, b, s)| Part::Pair(a, b, s)));
        out.push(horner_parts(&parts, &sums, symbols, limits, None));
        out.push(horner_parts(&parts, &sums, symbols, limits, Some(chain)));
        out.push(plain_pairs(&parts, &sums, symbols, limits));
    }
    finish(out, &of, symbols)
}

fn finish(
    builds: Vec<(Graph, Vec<NodeId>)>,
    of: &[usize],
    symbols: &Symbols,
) -> Vec<(Graph, Vec<NodeId>)> {
    builds
        .into_iter()
        .map(|(g, nodes)| {
            let nodes = of.iter().map(|&u| nodes[u]).collect();
            crate::graph::opt::optimise_candidate(g, nodes, symbols)
        })
        .collect()
}

/// The terms of part `i`, times `sign`.
fn flatten(parts: &[Part], i: usize, sign: f64, out: &mut Vec<(Mono, f64)>) {
    match &parts[i] {
        Part::Term(m, k) => out.push((m.clone(), sign * k)),
        &Part::Pair(a, b, s) => {
            flatten(parts, a, sign, out);
            flatten(parts, b, sign * s, out);
        }
    }
}

fn poly(mut terms: Vec<(Mono, f64)>) -> Poly {
    crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
    Poly { terms }
}

/// Each entry: its shared sums (each factored by the Horner rule, built once: the factorer's memo and the
/// graph's hash-consing) plus the rest of its terms, factored.
fn horner_parts(
    parts: &[Part],
    sums: &[Vec<(usize, f64)>],
    symbols: &Symbols,
    limits: &Limits,
    priority: Option<&[usize]>,
) -> (Graph, Vec<NodeId>) {
    let mut f = Factorer::new(symbols, limits);
    f.priority = priority;
    let mut nodes = Vec::with_capacity(sums.len());
    for sum in sums {
        let mut rest = Vec::new();
        let mut shared = Vec::new();
        for &(p, sign) in sum {
            match &parts[p] {
                Part::Term(m, k) => rest.push((m.clone(), sign * k)),
                Part::Pair(..) => {
                    let mut t = Vec::new();
                    flatten(parts, p, 1.0, &mut t);
                    let n = f.build(&poly(t));
                    shared.push(if sign < 0.0 { f.graph.neg(n) } else { n });
                }
            }
        }
        let r = f.build(&poly(rest));
        shared.push(r);
        nodes.push(f.graph.sum(&shared));
    }
    (f.graph, nodes)
}

/// Each pair one addition of its two parts, each term its coefficient times its monomial.
fn plain_pairs(
    parts: &[Part],
    sums: &[Vec<(usize, f64)>],
    symbols: &Symbols,
    limits: &Limits,
) -> (Graph, Vec<NodeId>) {
    let mut f = Factorer::new(symbols, limits);
    // parts in order: a pair's parts come before it
    let mut built: Vec<NodeId> = Vec::with_capacity(parts.len());
    for part in parts {
        let n = match part {
            Part::Term(m, k) => f.build(&Poly {
                terms: vec![(m.clone(), *k)],
            }),
            &Part::Pair(a, b, s) => f.graph.add_signed(built[a], built[b], s),
        };
        built.push(n);
    }
    let nodes = sums
        .iter()
        .map(|sum| {
            let terms: Vec<(NodeId, f64)> = sum.iter().map(|&(p, sign)| (built[p], sign)).collect();
            f.graph.signed_sum(&terms)
        })
        .collect();
    (f.graph, nodes)
}
