//! Phase 4: reduced polynomials stored back as a calculating graph. Each polynomial is factored by a greedy
//! multivariate Horner scheme (take out the common monomial and constant factor, split on the variable that
//! occurs in most addends, recurse); sub-polynomials equal up to a constant factor are built once (memo on
//! the normalised polynomial), and the graph's hash-consing shares every identical node across expressions.

use crate::expr::fxhash::FxHashMap;
use crate::expr::{Mono, Poly, Symbols, VarId};
use crate::graph::{Graph, NodeId};

/// Deepest nesting of the Horner scheme (wasm has a small stack).
const MAX_HORNER_DEPTH: usize = 256;
/// Most normalised sub-sums remembered (a memory bound; beyond it equal sub-sums still share nodes by
/// hash-consing).
const MAX_MEMO: usize = 1 << 20;

pub struct Factorer<'a> {
    pub graph: Graph,
    symbols: &'a Symbols,
    memo: FxHashMap<Vec<(Mono, u64)>, NodeId>,
    /// Depth of the Horner recursion now (guarded: deeper sums are built plainly).
    depth: usize,
}

fn key(p: &[(Mono, f64)]) -> Vec<(Mono, u64)> {
    p.iter()
        .map(|(m, k)| (m.clone(), if *k == 0.0 { 0 } else { k.to_bits() }))
        .collect()
}

impl<'a> Factorer<'a> {
    pub fn new(symbols: &'a Symbols) -> Self {
        Factorer {
            graph: Graph::new(),
            symbols,
            memo: FxHashMap::default(),
            depth: 0,
        }
    }

    fn power(&mut self, v: VarId, d: u32) -> NodeId {
        let x = self.graph.var(v, self.symbols);
        let mut acc = x;
        for _ in 1..d {
            acc = self.graph.mul(acc, x);
        }
        acc
    }

    fn monomial(&mut self, m: &Mono) -> NodeId {
        let mut acc = self.graph.constant(1.0);
        for (v, d) in m.factors() {
            let p = self.power(v, d);
            acc = self.graph.mul(acc, p);
        }
        acc
    }

    /// A node computing `p`.
    pub fn build(&mut self, p: &Poly) -> NodeId {
        self.build_terms(&p.terms)
    }

    fn build_terms(&mut self, terms: &[(Mono, f64)]) -> NodeId {
        match terms {
            [] => return self.graph.constant(0.0),
            [(m, k)] => {
                let c = self.graph.constant(*k);
                let x = self.monomial(m);
                return self.graph.mul(c, x);
            }
            _ => {}
        }
        // common monomial factor
        let mut common: Vec<(VarId, u32)> = terms[0].0.factors().collect();
        for (m, _) in &terms[1..] {
            common.retain_mut(|(v, d)| {
                let e = m.degree_of(*v);
                *d = (*d).min(e);
                e > 0
            });
            if common.is_empty() {
                break;
            }
        }
        // constant factor: normalise by the first coefficient so equal-up-to-factor sums share a node
        let k0 = terms[0].1;
        let mut rest: Vec<(Mono, f64)> = terms
            .iter()
            .map(|(m, k)| {
                let mut mm = m.clone();
                for &(v, d) in &common {
                    mm = mm.divide(v, d).unwrap_or(mm);
                }
                (mm, k / k0)
            })
            .collect();
        rest.sort_unstable_by(|a, b| a.0.cmp(&b.0));
        let core = self.core(rest);
        let c = self.graph.constant(k0);
        let scaled = self.graph.mul(c, core);
        let cm = self.monomial(&Mono::from_factors(common));
        self.graph.mul(cm, scaled)
    }

    /// A sum with no common factor and first coefficient 1.
    fn core(&mut self, terms: Vec<(Mono, f64)>) -> NodeId {
        let k = key(&terms);
        if let Some(&n) = self.memo.get(&k) {
            return n;
        }
        // the variable in most addends (ties: the smallest id, for determinism)
        let mut count: FxHashMap<VarId, usize> = FxHashMap::default();
        for (m, _) in &terms {
            for (v, _) in m.factors() {
                *count.entry(v).or_insert(0) += 1;
            }
        }
        let best = count
            .iter()
            .filter(|(_, &c)| c >= 2)
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(&v, _)| v);
        // the recursion nests once per variable taken out; past the guard the sum is built plainly
        let best = best.filter(|_| self.depth < MAX_HORNER_DEPTH);
        self.depth += 1;
        let node = match best {
            None => {
                // no variable shared by two addends: a plain sum of products
                let parts: Vec<NodeId> = terms
                    .iter()
                    .map(|t| self.build_terms(std::slice::from_ref(t)))
                    .collect();
                self.graph.sum(&parts)
            }
            Some(v) => {
                let (with, without): (Vec<_>, Vec<_>) =
                    terms.into_iter().partition(|(m, _)| m.degree_of(v) > 0);
                let quotient: Vec<(Mono, f64)> = with
                    .into_iter()
                    .map(|(m, k)| (m.divide(v, 1).unwrap_or(m), k))
                    .collect();
                let q = self.build_terms(&quotient);
                let x = self.graph.var(v, self.symbols);
                let vq = self.graph.mul(x, q);
                let r = self.build_terms(&without);
                self.graph.add(vq, r)
            }
        };
        self.depth -= 1;
        if self.memo.len() < MAX_MEMO {
            self.memo.insert(k, node);
        }
        node
    }
}
