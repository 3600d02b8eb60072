//! The greedy multivariate Horner rule, written once for both places that factor sums: phase 4 (sums of
//! monomials over basic quantities, `reduce::factor`) and the rebuilding pass over a graph (sums of products
//! of shared nodes, `graph_opt`). Take out the atom that occurs in most addends (x y + x z -> x (y + z), one
//! multiplication less each time) and recurse on the quotient and the rest; ties go to the smallest atom, so
//! the result is deterministic.

use crate::graph::{Graph, NodeId};

/// A sum to factor: how its addends are read and how its parts are built.
pub trait Sum {
    /// A factor that can be taken out (a variable, a shared node).
    type Atom: Copy + Ord;
    /// An addend: coefficient and factors.
    type Term;
    /// Each distinct atom of an addend, once.
    fn atoms(t: &Self::Term, each: impl FnMut(Self::Atom));
    /// The addend with one factor `a` taken out when `a` occurs in it, else the addend unchanged.
    fn take_out(t: Self::Term, a: Self::Atom) -> Result<Self::Term, Self::Term>;
    fn graph(&mut self) -> &mut Graph;
    /// The node of an atom.
    fn atom(&mut self, a: Self::Atom) -> NodeId;
    /// A sum in which no atom occurs in two addends (or one past the depth guard), as written.
    fn plain(&mut self, terms: Vec<Self::Term>) -> NodeId;

    /// How strongly an atom that occurs in `count` addends is preferred (its count by default).
    fn rank(&self, _a: Self::Atom, count: usize) -> u64 {
        count as u64
    }
    /// Deepest nesting of the rule (wasm has a small stack): deeper sums are built plainly.
    fn max_depth(&self) -> usize {
        crate::rules::limits::MAX_DEPTH
    }
    /// A part left after an atom is taken out, `depth` rules deep: the rule again by default (phase 4
    /// normalises and memoises first).
    fn part(&mut self, terms: Vec<Self::Term>, depth: usize) -> NodeId
    where
        Self: Sized,
    {
        horner(self, terms, depth)
    }
}

/// The node of the sum `terms`, factored by the rule; `depth` counts the rules already nested around it.
pub fn horner<S: Sum>(s: &mut S, terms: Vec<S::Term>, depth: usize) -> NodeId {
    // each atom's number of addends: every occurrence, sorted, counted run by run (no map per sum)
    let mut all: smallvec::SmallVec<[S::Atom; 32]> = smallvec::SmallVec::new();
    for t in &terms {
        S::atoms(t, |a| all.push(a));
    }
    crate::rules::sort::sort(&mut all);
    let mut best: Option<(S::Atom, u64)> = None;
    let mut i = 0;
    while i < all.len() {
        let a = all[i];
        let run = all[i..].iter().take_while(|&&b| b == a).count();
        i += run;
        if run < 2 {
            continue;
        }
        // the highest rank, the smallest atom among equals (atoms come in ascending order)
        let r = s.rank(a, run);
        if best.is_none_or(|(_, br)| r > br) {
            best = Some((a, r));
        }
    }
    let best = best.map(|(a, _)| a);
    let Some(x) = best.filter(|_| depth < s.max_depth()) else {
        return s.plain(terms);
    };
    let (mut with, mut without) = (Vec::new(), Vec::new());
    for t in terms {
        match S::take_out(t, x) {
            Ok(q) => with.push(q),
            Err(t) => without.push(t),
        }
    }
    let inner = s.part(with, depth + 1);
    let xn = s.atom(x);
    let head = s.graph().mul(xn, inner);
    if without.is_empty() {
        return head;
    }
    let rest = s.part(without, depth + 1);
    s.graph().add(head, rest)
}
