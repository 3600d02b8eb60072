//! A rebuilding pass over a calculating graph: every sum whose parts are used nowhere else is read as a sum of
//! products of *atoms* (nodes that are shared, or leaves) and factored by phase 4's greedy Horner rule
//! (`horner`: x y + x z -> x (y + z)). Rebuilding goes through the customisation rules
//! and hash-consing of the graph; `optimise` keeps the original when the result is not cheaper.

use crate::expr::fxhash::FxHashMap;
use crate::expr::Symbols;
use crate::graph::horner::{horner, Sum};
use crate::graph::{Graph, Node, NodeId};
use crate::rules::limits::{OPT_LARGE_NODES, OPT_MAX_DEPTH, OPT_MIN_SAVING, OPT_ROUNDS};
use smallvec::{smallvec, SmallVec};

/// Up to this many addends a sum's like addends are found by comparing each with those before it (cheaper
/// than hashing them; the result is the same).
const UNITE_BY_SCAN: usize = 8;

/// An addend's atoms, inline: most products have a few (allocation was much of a pass's time).
type Atoms = SmallVec<[NodeId; 6]>;

struct Pass<'a> {
    old: &'a Graph,
    uses: Vec<u32>,
    map: Vec<Option<NodeId>>,
    new: Graph,
    symbols: &'a Symbols,
}

impl Pass<'_> {
    /// The signed addends of the sum at `a`, descending through sums used only here.
    fn addends(&self, a: NodeId) -> Vec<(f64, NodeId)> {
        let mut out = Vec::new();
        let mut stack: SmallVec<[(f64, NodeId, bool); 16]> = smallvec![(1.0, a, true)];
        while let Some((sign, x, root)) = stack.pop() {
            let private = root || self.uses[x as usize] == 1;
            match self.old.nodes[x as usize] {
                Node::Add(p, q) if private => stack.extend([(sign, q, false), (sign, p, false)]),
                Node::Sub(p, q) if private => stack.extend([(-sign, q, false), (sign, p, false)]),
                Node::Neg(p) if private => stack.push((-sign, p, false)),
                _ => out.push((sign, x)),
            }
        }
        out
    }

    /// An addend as coefficient times atoms, descending through products used only here.
    fn product(&self, sign: f64, a: NodeId) -> (f64, Atoms) {
        let mut coef = sign;
        let mut atoms = Atoms::new();
        let mut stack: SmallVec<[(NodeId, bool); 16]> = smallvec![(a, true)];
        while let Some((x, root)) = stack.pop() {
            let private = root || self.uses[x as usize] == 1;
            match self.old.nodes[x as usize] {
                Node::Const(c) => coef *= c,
                Node::Mul(p, q) if private => stack.extend([(q, false), (p, false)]),
                Node::Neg(p) if private => {
                    coef = -coef;
                    stack.push((p, false));
                }
                _ => atoms.push(x),
            }
        }
        crate::rules::sort::sort(&mut atoms);
        (coef, atoms)
    }

    fn sum(&mut self, a: NodeId) -> NodeId {
        let terms: Vec<(f64, Atoms)> = self
            .addends(a)
            .into_iter()
            .map(|(s, x)| self.product(s, x))
            .collect();
        // like addends united (constants of a chain of sums become one; c x - c x disappears)
        // (in their order: the order of a plain sum decides which partial sums are shared)
        let mut united: Vec<(f64, Atoms)> = Vec::with_capacity(terms.len());
        if terms.len() <= UNITE_BY_SCAN {
            for (c, atoms) in terms {
                match united.iter_mut().find(|u| u.1 == atoms) {
                    Some(u) => u.0 += c,
                    None => united.push((c, atoms)),
                }
            }
        } else {
            let mut first: FxHashMap<Atoms, usize> = FxHashMap::default();
            for (c, atoms) in terms {
                match first.get(&atoms) {
                    Some(&i) => united[i].0 += c,
                    None => {
                        first.insert(atoms.clone(), united.len());
                        united.push((c, atoms));
                    }
                }
            }
        }
        united.retain(|t| t.0 != 0.0);
        let terms = united;
        horner(self, terms, 0)
    }

    fn build(&mut self, a: NodeId) -> NodeId {
        if let Some(n) = self.map[a as usize] {
            return n;
        }
        let n = match self.old.nodes[a as usize] {
            Node::Add(..) | Node::Sub(..) => self.sum(a),
            node => {
                let node = node.map_children(|x| self.build(x));
                self.new.insert(node, self.symbols)
            }
        };
        self.new.copy_name(self.old, a, n);
        self.map[a as usize] = Some(n);
        n
    }
}

impl Sum for Pass<'_> {
    type Atom = NodeId;
    type Term = (f64, Atoms);

    fn atoms(t: &Self::Term, mut each: impl FnMut(NodeId)) {
        let mut prev = None;
        for &x in &t.1 {
            if prev != Some(x) {
                each(x);
            }
            prev = Some(x);
        }
    }

    fn take_out(mut t: Self::Term, x: NodeId) -> Result<Self::Term, Self::Term> {
        match t.1.iter().position(|&a| a == x) {
            Some(i) => {
                t.1.remove(i);
                Ok(t)
            }
            None => Err(t),
        }
    }

    fn graph(&mut self) -> &mut Graph {
        &mut self.new
    }

    fn atom(&mut self, x: NodeId) -> NodeId {
        self.build(x)
    }

    fn plain(&mut self, terms: Vec<Self::Term>) -> NodeId {
        let mut acc = self.new.constant(0.0);
        for (coef, atoms) in terms {
            let mut p = self.new.constant(coef);
            for a in atoms {
                let n = self.build(a);
                p = self.new.mul(p, n);
            }
            acc = self.new.add(acc, p);
        }
        acc
    }
}

/// Why `optimise_stopped` stopped rebuilding (as egg's Runner reports its stop reason).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// A round was not cheaper than the graph it rebuilt: the graph kept is the last cheaper one.
    Saturated,
    /// Every one of the `OPT_ROUNDS` rounds was cheaper: more rounds might have saved more.
    RoundLimit,
    /// A round on a graph of more than `OPT_LARGE_NODES` nodes saved less than one operation in
    /// `OPT_MIN_SAVING`: its graph is kept, and no more is tried.
    SmallSaving,
    /// The graph is deeper than `OPT_MAX_DEPTH`: it is kept as it is, not rebuilt.
    TooDeep,
}

/// The graph rebuilt with common factors taken out, repeated while it gets cheaper (at most `OPT_ROUNDS`).
pub fn optimise(g: Graph, outputs: Vec<NodeId>, symbols: &Symbols) -> (Graph, Vec<NodeId>) {
    let (g, outputs, _) = optimise_stopped(g, outputs, symbols);
    (g, outputs)
}

/// `optimise` with one rewriting round: the cost of a form that competes with others. Most of a form's saving is
/// in its first round, and a second round is needed to find that a graph is saturated, so refactoring every
/// candidate in full about doubles the work; the form chosen is refactored further with `optimise`.
pub fn optimise_candidate(
    g: Graph,
    outputs: Vec<NodeId>,
    symbols: &Symbols,
) -> (Graph, Vec<NodeId>) {
    let (g, outputs, _) = optimise_rounds(g, outputs, symbols, 1);
    (g, outputs)
}

/// Refactored forms by the graph they were refactored from. The framings a model's recursions are built in
/// may give identical graphs for some outputs (a convention's frames that differ from another framing's only
/// in rounding, or in parameters the base substitution replaces): each such graph is refactored once.
/// `optimise` is a function of the graph, its outputs and names, and the symbols (which only ever grow, so
/// their counts stand for them).
pub struct Memo {
    /// None: nothing is kept (a single framing repeats nothing, and keeping costs a copy of each form).
    done: Option<FxHashMap<MemoKey, (Graph, Vec<NodeId>)>>,
}

/// A graph as `Memo` tells graphs apart: its nodes and outputs word by word, the symbol counts, and its names
/// by a 64-bit hash of the set (copying and sorting every name cost more than the memo saved).
#[derive(PartialEq, Eq, Hash)]
struct MemoKey {
    words: Vec<u64>,
    names: u64,
}

impl MemoKey {
    fn of(g: &Graph, outputs: &[NodeId], symbols: &Symbols) -> MemoKey {
        // each node as its kind and its value or children (two ids in one word)
        let pair = |a: NodeId, b: NodeId| u64::from(a) << 32 | u64::from(b);
        let mut words = Vec::with_capacity(2 * g.nodes.len() + outputs.len() + 2);
        for node in &g.nodes {
            match *node {
                Node::Const(c) => words.extend([0, c.to_bits()]),
                Node::Var(v) => words.extend([1, u64::from(v)]),
                Node::Add(a, b) => words.extend([2, pair(a, b)]),
                Node::Sub(a, b) => words.extend([3, pair(a, b)]),
                Node::Mul(a, b) => words.extend([4, pair(a, b)]),
                Node::Div(a, b) => words.extend([5, pair(a, b)]),
                Node::Neg(a) => words.extend([6, u64::from(a)]),
            }
        }
        words.extend(outputs.iter().map(|&o| u64::from(o)));
        words.extend([symbols.len() as u64, symbols.angle_count() as u64]);
        // a sum of each name's hash: the same for the same set in any order
        let names = g.names.iter().fold(0u64, |sum, name| {
            use std::hash::{Hash, Hasher};
            let mut h = std::collections::hash_map::DefaultHasher::new();
            name.hash(&mut h);
            sum.wrapping_add(h.finish())
        });
        MemoKey { words, names }
    }
}

impl Memo {
    /// A memo for `framings` builds of the same outputs: kept only when there are several.
    pub fn for_framings(framings: usize) -> Memo {
        Memo {
            done: (framings > 1).then(FxHashMap::default),
        }
    }

    /// `optimise(g, outputs, symbols)`, computed once per distinct graph.
    pub fn optimise(
        &mut self,
        g: Graph,
        outputs: Vec<NodeId>,
        symbols: &Symbols,
    ) -> (Graph, Vec<NodeId>) {
        let Some(done) = self.done.as_mut() else {
            return optimise(g, outputs, symbols);
        };
        let key = MemoKey::of(&g, &outputs, symbols);
        if let Some(form) = done.get(&key) {
            return form.clone();
        }
        let form = optimise(g, outputs, symbols);
        done.insert(key, form.clone());
        form
    }
}

/// `optimise`, and why it stopped.
pub fn optimise_stopped(
    g: Graph,
    outputs: Vec<NodeId>,
    symbols: &Symbols,
) -> (Graph, Vec<NodeId>, Stop) {
    optimise_rounds(g, outputs, symbols, OPT_ROUNDS)
}

fn optimise_rounds(
    g: Graph,
    outputs: Vec<NodeId>,
    symbols: &Symbols,
    rounds: usize,
) -> (Graph, Vec<NodeId>, Stop) {
    // the rebuild recurses along paths; very deep graphs (long plain sums) are left as they are
    if outputs.iter().any(|&o| g.level[o as usize] > OPT_MAX_DEPTH) {
        return (g, outputs, Stop::TooDeep);
    }
    // nodes equal by value first (never dearer: each is replaced by one computed before it)
    let united = crate::graph::value_numbering::unite(&g, &outputs, symbols);
    let united_cost = united.0.counts(&united.1, symbols).total();
    let own_cost = g.counts(&outputs, symbols).total();
    let (mut best, mut cost) = if united_cost <= own_cost {
        (united, united_cost)
    } else {
        ((g, outputs), own_cost)
    };
    for _ in 0..rounds {
        let uses = best.0.use_counts(&best.1);
        let used = uses.iter().filter(|&&u| u > 0).count();
        let mut pass = Pass {
            old: &best.0,
            uses,
            map: vec![None; best.0.len()],
            // the rule's tries leave nodes beside those used: room for half as many again
            new: Graph::with_capacity(used + used / 2),
            symbols,
        };
        let outs: Vec<NodeId> = best.1.iter().map(|&o| pass.build(o)).collect();
        let new = pass.new;
        let new_cost = new.counts(&outs, symbols).total();
        if new_cost >= cost {
            return (best.0, best.1, Stop::Saturated);
        }
        // the rounds save less and less: on a large graph, one that saved next to nothing is the last worth
        // its time
        let small =
            new.len() > OPT_LARGE_NODES && (cost - new_cost).saturating_mul(OPT_MIN_SAVING) < cost;
        best = (new, outs);
        cost = new_cost;
        if small {
            return (best.0, best.1, Stop::SmallSaving);
        }
    }
    (best.0, best.1, Stop::RoundLimit)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;

    /// x y + x z + w, with the sum named `name`: one multiplication for Horner's rule to take out.
    fn graph(symbols: &mut Symbols, name: &str) -> (Graph, Vec<NodeId>) {
        let mut g = Graph::new();
        let [x, y, z, w] = [0, 1, 2, 3].map(|i| {
            let v = symbols.intern(Var::Dq(i));
            g.var(v, symbols)
        });
        let (xy, xz) = (g.mul(x, y), g.mul(x, z));
        let s = g.add(xy, xz);
        let s = g.add(s, w);
        g.name(s, name.into());
        (g, vec![s])
    }

    /// The memo gives what `optimise` gives, for a graph seen again as for one seen first, and tells apart
    /// graphs that differ only in a name (the exported code's variable names).
    #[test]
    fn a_memo_gives_optimise_s_form_and_keeps_names_apart() {
        let mut symbols = Symbols::default();
        let (g, out) = graph(&mut symbols, "a");
        let (want, want_out) = optimise(g.clone(), out.clone(), &symbols);
        assert!(
            want.counts(&want_out, &symbols).mul < g.counts(&out, &symbols).mul,
            "the example must be one the rule refactors"
        );
        let mut memo = Memo::for_framings(2);
        for _ in 0..2 {
            let (got, got_out) = memo.optimise(g.clone(), out.clone(), &symbols);
            assert_eq!(got.nodes, want.nodes);
            assert_eq!(got_out, want_out);
            assert_eq!(got.names.get(&got_out[0]).map(String::as_str), Some("a"));
        }
        let (b, b_out) = graph(&mut symbols, "b");
        assert_eq!(b.nodes, g.nodes, "the same nodes, another name");
        let (got, got_out) = memo.optimise(b, b_out, &symbols);
        assert_eq!(got.names.get(&got_out[0]).map(String::as_str), Some("b"));
    }
}
