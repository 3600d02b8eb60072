//! Phase 4: reduced polynomials stored back as a calculating graph. Each polynomial is factored by the greedy
//! multivariate Horner rule (`horner`: split on the variable that occurs in most addends, recurse), each part
//! first cleared of its common monomial and constant factor; sub-polynomials equal up to a constant factor are built once (memo on
//! the normalised polynomial), and the graph's hash-consing shares every identical node across expressions.
//! A coefficient that several addends share is taken out like a variable (the base parameters of a numeric
//! model are such coefficients, and their small multiples).

use crate::expr::fxhash::FxHashMap;
use crate::expr::{Mono, Poly, Symbols, Var, VarId};
use crate::graph::horner::{horner, Sum};
use crate::graph::{Graph, NodeId};
use crate::rules::limits::Limits;

pub struct Factorer<'a> {
    pub graph: Graph,
    symbols: &'a Symbols,
    memo: FxHashMap<Vec<(Mono, u64)>, NodeId>,
    /// `Limits::max_memo` (past it equal sub-sums still share nodes by hash-consing) and `max_depth`.
    max_memo: usize,
    max_depth: usize,
    /// Shared coefficients are taken out before variables that occur as often (they count double): the other
    /// order of the rule, which wins on some outputs (`reduce` builds both and keeps the cheaper).
    pub coefficients_first: bool,
    /// A priority per variable, before the count (`rank`; `chain_priority`).
    pub priority: Option<&'a [usize]>,
}

fn key(p: &[(Mono, f64)]) -> Vec<(Mono, u64)> {
    p.iter()
        .map(|(m, k)| (m.clone(), if *k == 0.0 { 0 } else { k.to_bits() }))
        .collect()
}

impl<'a> Factorer<'a> {
    pub fn new(symbols: &'a Symbols, limits: &Limits) -> Self {
        Factorer {
            graph: Graph::new(),
            symbols,
            memo: FxHashMap::default(),
            max_memo: limits.max_memo,
            max_depth: limits.max_depth,
            coefficients_first: false,
            priority: None,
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

    /// A node computing the monomial `m` (x^d as d - 1 multiplications).
    pub fn monomial(&mut self, m: &Mono) -> NodeId {
        let mut acc = self.graph.constant(1.0);
        for (v, d) in m.factors() {
            let p = self.power(v, d);
            acc = self.graph.mul(acc, p);
        }
        acc
    }

    /// A node computing `p`.
    pub fn build(&mut self, p: &Poly) -> NodeId {
        self.build_terms(&p.terms, 0)
    }

    /// A node computing the sum `terms`, `depth` Horner rules deep.
    fn build_terms(&mut self, terms: &[(Mono, f64)], depth: usize) -> NodeId {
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
        crate::rules::sort::sort_by(&mut rest, |a, b| a.0.cmp(&b.0));
        let core = self.core(rest, depth);
        let c = self.graph.constant(k0);
        let scaled = self.graph.mul(c, core);
        let cm = self.monomial(&Mono::from_factors(common));
        self.graph.mul(cm, scaled)
    }

    /// A sum with no common factor and first coefficient 1.
    fn core(&mut self, terms: Vec<(Mono, f64)>, depth: usize) -> NodeId {
        let k = key(&terms);
        if let Some(&n) = self.memo.get(&k) {
            return n;
        }
        let node = horner(self, terms, depth);
        if self.memo.len() < self.max_memo {
            self.memo.insert(k, node);
        }
        node
    }
}

/// The chain's order for the Horner rule, a priority per variable: joint rates (q', q'') before positions, the
/// rates of the joints farthest from the base first, the sines, cosines and displacements of the joints
/// nearest the base first; parameters by their count after all of them (taken first or between rates and
/// positions, the PUMA's symbolic closed P is 1918/1322 or 2663/1630 instead of 816/613). A torque then nests
/// as Σ q''_j H_ij + Σ q'_j q'_k C_ijk and each coefficient as the chain does, sharing the sums of the bodies
/// beyond a joint (the PUMA 560's closed P 654/391 → 457/276 mul/add, C 477/277 → 336/184; the count alone
/// splits on whatever variable is commonest first).
pub fn chain_priority(symbols: &Symbols, dof: usize) -> Vec<usize> {
    (0..symbols.len() as VarId)
        .map(|v| match *symbols.var(v) {
            Var::Dq(j) | Var::Ddq(j) | Var::SgnDq(j) | Var::Tau(j) => 2 * dof + 2 + j as usize,
            Var::Q(j) => 1 + dof - (j as usize).min(dof),
            // a floating base's orientation: the outermost position
            Var::BaseRot(_) => 1 + dof,
            Var::Sin(a) | Var::Cos(a) => {
                // a compound angle with its last joint (s23 after s2 and c2)
                let last = symbols.angle(a).terms.iter().map(|t| t.0 as usize).max();
                last.map_or(0, |j| 1 + dof - j.min(dof))
            }
            Var::Param(_) => 0,
        })
        .collect()
}

/// What phase 4's Horner rule can take out of a sum: a variable, or a coefficient (its magnitude's bits) that
/// several addends share (`k m1 - k m2 -> k (m1 - m2)`, one multiplication less each time, as for a variable).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Factor {
    Var(VarId),
    Coef(u64),
}

impl Sum for Factorer<'_> {
    type Atom = Factor;
    type Term = (Mono, f64);

    fn atoms(t: &Self::Term, mut each: impl FnMut(Factor)) {
        t.0.factors().for_each(|(v, _)| each(Factor::Var(v)));
        if t.1.abs() != 1.0 && t.1 != 0.0 {
            each(Factor::Coef(t.1.abs().to_bits()));
        }
    }

    fn take_out(t: Self::Term, a: Factor) -> Result<Self::Term, Self::Term> {
        match a {
            Factor::Var(v) => match t.0.divide(v, 1) {
                Some(m) => Ok((m, t.1)),
                None => Err(t),
            },
            Factor::Coef(b) if t.1.abs().to_bits() == b => Ok((t.0, t.1.signum())),
            Factor::Coef(_) => Err(t),
        }
    }

    fn graph(&mut self) -> &mut Graph {
        &mut self.graph
    }

    fn atom(&mut self, a: Factor) -> NodeId {
        match a {
            Factor::Var(v) => self.graph.var(v, self.symbols),
            Factor::Coef(b) => self.graph.constant(f64::from_bits(b)),
        }
    }

    fn plain(&mut self, terms: Vec<Self::Term>) -> NodeId {
        let parts: Vec<NodeId> = terms
            .iter()
            .map(|t| self.build_terms(std::slice::from_ref(t), 0))
            .collect();
        self.graph.sum(&parts)
    }

    fn max_depth(&self) -> usize {
        self.max_depth
    }

    fn rank(&self, a: Factor, count: usize) -> u64 {
        // the priority first, then the count (below 2^33)
        let p = match (a, &self.priority) {
            (Factor::Var(v), Some(p)) => p.get(v as usize).map_or(0, |&p| p as u64),
            _ => 0,
        };
        let c = match a {
            Factor::Coef(_) if self.coefficients_first => 2 * count,
            _ => count,
        };
        (p << 34) | c as u64
    }

    fn part(&mut self, terms: Vec<Self::Term>, depth: usize) -> NodeId {
        self.build_terms(&terms, depth)
    }
}
