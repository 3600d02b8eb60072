//! The closed-vs-recursive choice per entry of an output: some entries of H are cheaper from their reduced
//! closed form, the others from the CRBA (PUMA 560: H15 and H16 closed, the rest by the recursion). A greedy
//! search flips one entry at a time, from either pure form, while the two graphs' costs (each counted on the
//! entries it computes) go down; the entries are then copied into one graph and refactored, and the mixed form
//! is kept only where that graph is cheaper than both pure forms by the one rule.

use crate::expr::Symbols;
use crate::graph::{Graph, NodeId};
use crate::recursion::forms::Output;
use crate::recursion::recursive::needed;
use crate::rules::cost::cheaper;
use crate::rules::cost::OpCounts;
use crate::rules::limits::MIX_ROUNDS;

/// An output computed entry by entry from both forms.
pub struct MixedForm {
    pub graph: Graph,
    pub nodes: Vec<NodeId>,
    pub counts: OpCounts,
    /// The entries (indices into `nodes`, row-major) taken from the closed form.
    pub closed_entries: Vec<usize>,
}

/// Index in `needed(out, ..)` of each entry of the output (H is symmetric: its lower entries are the upper's).
fn needed_index(out: Output, len: usize, n: usize) -> Vec<usize> {
    if out != Output::H {
        return (0..len).collect();
    }
    // position of each upper entry in `needed`'s order (row-major over the upper triangle)
    let mut at = vec![0; n * n];
    for (k, u) in (0..n * n).filter(|x| x / n <= x % n).enumerate() {
        at[u] = k;
    }
    (0..len)
        .map(|x| {
            let (i, j) = (x / n, x % n);
            at[i.min(j) * n + i.max(j)]
        })
        .collect()
}

/// The cheaper mixed form of `out`, if one beats both pure forms (`recursion` and `closed`, entries alike).
pub fn mix(
    out: Output,
    n: usize,
    recursion: (&Graph, &[NodeId]),
    closed: (&Graph, &[NodeId]),
    symbols: &Symbols,
) -> Option<MixedForm> {
    let (rg, rn) = recursion;
    let (cg, cn) = closed;
    if rn.len() != cn.len() || rn.len() < 2 {
        return None;
    }
    let (rneed, cneed) = (needed(out, rn, n), needed(out, cn, n));
    let m = rneed.len();
    // from_closed[i]: needed entry i comes from the closed form
    let cost = |from_closed: &[bool]| {
        let pick = |want: bool, nodes: &[NodeId]| -> Vec<NodeId> {
            (0..m)
                .filter(|&i| from_closed[i] == want)
                .map(|i| nodes[i])
                .collect()
        };
        let r = rg.counts(&pick(false, &rneed), symbols);
        let c = cg.counts(&pick(true, &cneed), symbols);
        OpCounts {
            mul: r.mul + c.mul,
            add: r.add + c.add,
            trig: r.trig.max(c.trig),
        }
    };
    // the searches start from the pure forms: the recursion (no entry closed), then the closed form
    let mut pure: Vec<OpCounts> = Vec::new();
    let mut best: Option<(OpCounts, Vec<bool>)> = None;
    for start in [false, true] {
        let mut mask = vec![start; m];
        let mut here = cost(&mask);
        pure.push(here);
        for _ in 0..MIX_ROUNDS {
            let mut improved = false;
            for i in 0..m {
                mask[i] = !mask[i];
                let c = cost(&mask);
                if !cheaper(here, c) {
                    here = c;
                    improved = true;
                } else {
                    mask[i] = !mask[i];
                }
            }
            if !improved {
                break;
            }
        }
        if best.as_ref().is_none_or(|(b, _)| !cheaper(*b, here)) {
            best = Some((here, mask));
        }
    }
    let best_pure = if cheaper(pure[1], pure[0]) {
        pure[1]
    } else {
        pure[0]
    };
    // a pure mask costs its pure form, so it never passes this
    let (estimate, mask) = best?;
    if cheaper(best_pure, estimate) {
        return None;
    }
    // one graph: the recursion's entries, then the closed form's, refactored together
    let index = needed_index(out, rn.len(), n);
    let from_closed = |x: usize| mask[index[x]];
    let mut g = Graph::new();
    let rsel: Vec<NodeId> = (0..rn.len())
        .filter(|&x| !from_closed(x))
        .map(|x| rn[x])
        .collect();
    let csel: Vec<NodeId> = (0..cn.len())
        .filter(|&x| from_closed(x))
        .map(|x| cn[x])
        .collect();
    let rnew = rg.specialise_into(&mut g, &rsel, symbols, |_| None);
    let cnew = cg.specialise_into(&mut g, &csel, symbols, |_| None);
    let (mut ri, mut ci) = (rnew.into_iter(), cnew.into_iter());
    let nodes: Vec<NodeId> = (0..rn.len())
        .map(|x| if from_closed(x) { ci.next() } else { ri.next() }.expect("one node per entry"))
        .collect();
    let (graph, nodes) = crate::graph::opt::optimise(g, nodes, symbols);
    let counts = graph.counts(&needed(out, &nodes, n), symbols);
    if cheaper(best_pure, counts) {
        return None;
    }
    // H's lower entries are its upper ones
    let closed_entries = (0..rn.len())
        .filter(|&x| from_closed(x) && (out != Output::H || x / n <= x % n))
        .collect();
    Some(MixedForm {
        graph,
        nodes,
        counts,
        closed_entries,
    })
}
