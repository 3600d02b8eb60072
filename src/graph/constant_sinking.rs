//! A constant factor taken down into what only it uses, to a leaf the graph already scales by it: the iiwa's
//! closed h_G6 is 0.3078 (s2 (c6 s5 s3 - ...) + c2 (c6 c5 s4 - s6 c4)) while 0.3078 c6 and 0.3078 s6 are
//! computed for the other entries; with them in place of c6 and s6 the outer product goes (one multiplication
//! less: 37/19 -> 36/19 mul/add, at its recursion's 36/20; the PUMA's closed H 92/61 -> 87/61). Every node of
//! the region is used only on the way to the constant (inside it, as c6 c5 is by two of its products), so each
//! is replaced, not copied; the rewrite is kept only where the whole graph costs less. The products it builds
//! are kept as placed (`Graph::mul_in_place`: the graph's rule moves constants to the top of a product, for
//! sharing), so it is the last step a closed form takes (`reduce::outputs::choose_all`). Not for the recursion:
//! there it saved 2 of the PUMA's 178 multiplications in P and made its C 8 % slower (longer chains).

use crate::expr::fxhash::{FxBuild, FxHashMap};
use crate::expr::Symbols;
use crate::graph::{Graph, Node, NodeId};
use crate::rules::limits::{SINK_MAX_DEPTH, SINK_MAX_REGION};

type FxHashSet<T> = std::collections::HashSet<T, FxBuild>;

struct Sinker<'a> {
    old: &'a Graph,
    uses: Vec<u32>,
    /// (constant's bits, node) -> the node computing their product.
    scaled: FxHashMap<(u64, NodeId), NodeId>,
    map: Vec<Option<NodeId>>,
    new: Graph,
    symbols: &'a Symbols,
    /// Of the product being rewritten: the nodes below it used only inside its region, what `can` found and
    /// the scaled nodes built (a node two products of the region share is scaled once).
    private: FxHashSet<NodeId>,
    can_memo: FxHashMap<NodeId, bool>,
    built: FxHashMap<NodeId, NodeId>,
}

impl Sinker<'_> {
    /// Whether k x can be had without a multiplication of its own: a product already in the graph (not
    /// `root` itself), a constant, or a private sub-tree whose factors or addends can.
    fn can(&mut self, k: f64, x: NodeId, root: NodeId, depth: u32) -> bool {
        if let Some(&c) = self.can_memo.get(&x) {
            return c;
        }
        let c = self.can_here(k, x, root, depth);
        self.can_memo.insert(x, c);
        c
    }

    fn can_here(&mut self, k: f64, x: NodeId, root: NodeId, depth: u32) -> bool {
        if let Some(&s) = self.scaled.get(&(k.to_bits(), x)) {
            if s != root {
                return true;
            }
        }
        if depth == 0 || !self.private.contains(&x) {
            return matches!(self.old.nodes[x as usize], Node::Const(_));
        }
        match self.old.nodes[x as usize] {
            Node::Const(_) => true,
            Node::Mul(a, b) => self.can(k, a, root, depth - 1) || self.can(k, b, root, depth - 1),
            Node::Div(a, _) => self.can(k, a, root, depth - 1),
            Node::Add(a, b) | Node::Sub(a, b) => {
                self.can(k, a, root, depth - 1) && self.can(k, b, root, depth - 1)
            }
            Node::Neg(a) => self.can(k, a, root, depth - 1),
            Node::Var(_) => false,
        }
    }

    /// k x in the new graph, as `can` found it possible.
    fn times(&mut self, k: f64, x: NodeId, root: NodeId, depth: u32) -> NodeId {
        if let Some(&n) = self.built.get(&x) {
            return n;
        }
        let n = self.times_here(k, x, root, depth);
        self.built.insert(x, n);
        n
    }

    fn times_here(&mut self, k: f64, x: NodeId, root: NodeId, depth: u32) -> NodeId {
        if let Some(&s) = self.scaled.get(&(k.to_bits(), x)) {
            if s != root {
                return self.build(s);
            }
        }
        match self.old.nodes[x as usize] {
            Node::Const(c) => self.new.constant(k * c),
            Node::Mul(a, b) => {
                if self.can(k, a, root, depth - 1) {
                    let (p, q) = (self.times(k, a, root, depth - 1), self.build(b));
                    self.new.mul_in_place(p, q)
                } else {
                    let (p, q) = (self.build(a), self.times(k, b, root, depth - 1));
                    self.new.mul_in_place(p, q)
                }
            }
            Node::Div(a, b) => {
                let (p, q) = (self.times(k, a, root, depth - 1), self.build(b));
                self.new.div(p, q)
            }
            node @ (Node::Add(a, b) | Node::Sub(a, b)) => {
                let (p, q) = (
                    self.times(k, a, root, depth - 1),
                    self.times(k, b, root, depth - 1),
                );
                self.new.same_op(node, p, q)
            }
            Node::Neg(a) => {
                let p = self.times(k, a, root, depth - 1);
                self.new.neg(p)
            }
            // (`can` takes a variable only through a product in the graph; this keeps the value regardless)
            Node::Var(_) => {
                let (c, v) = (self.new.constant(k), self.build(x));
                self.new.mul(c, v)
            }
        }
    }

    /// Whether the product `a` = k x can take k into x: the region below it first (nodes used only inside it).
    fn sinkable(&mut self, a: NodeId, k: f64, x: NodeId) -> bool {
        // the nodes below x (ids are topological: a user has a larger id than what it uses)
        let mut below: Vec<NodeId> = vec![x];
        let mut seen: FxHashSet<NodeId> = [x].into_iter().collect();
        let mut i = 0;
        while i < below.len() && below.len() < SINK_MAX_REGION {
            for c in self.old.children(below[i]) {
                if seen.insert(c) {
                    below.push(c);
                }
            }
            i += 1;
        }
        crate::rules::sort::sort_by(&mut below, |p, q| q.cmp(p));
        // a node is private when every one of its uses comes from the product or a private node
        let mut inside: FxHashMap<NodeId, u32> = FxHashMap::default();
        inside.insert(x, 1);
        for &n in &below {
            if inside.get(&n).copied().unwrap_or(0) != self.uses[n as usize] {
                continue;
            }
            self.private.insert(n);
            for c in self.old.children(n) {
                *inside.entry(c).or_insert(0) += 1;
            }
        }
        self.can(k, x, a, SINK_MAX_DEPTH)
    }

    /// The product `a` with its constant taken down, if it can be (a product met while building another
    /// one's region has its own region: the outer one's is kept aside meanwhile).
    fn sunk(&mut self, a: NodeId) -> Option<NodeId> {
        let (k, x) = self.old.scaled(a)?;
        let saved = (
            std::mem::take(&mut self.private),
            std::mem::take(&mut self.can_memo),
            std::mem::take(&mut self.built),
        );
        let n = self
            .sinkable(a, k, x)
            .then(|| self.times(k, x, a, SINK_MAX_DEPTH));
        (self.private, self.can_memo, self.built) = saved;
        n
    }

    fn build(&mut self, a: NodeId) -> NodeId {
        if let Some(n) = self.map[a as usize] {
            return n;
        }
        let n = match self.sunk(a) {
            Some(n) => n,
            None => {
                let node = self.old.nodes[a as usize];
                let node = node.map_children(|x| self.build(x));
                self.new.insert(node, self.symbols)
            }
        };
        self.new.copy_name(self.old, a, n);
        self.map[a as usize] = Some(n);
        n
    }
}

/// The graph with constants taken down where that saves their multiplication, if it saves any.
pub fn sink(g: &Graph, outputs: &[NodeId], symbols: &Symbols) -> Option<(Graph, Vec<NodeId>)> {
    let uses = g.use_counts(outputs);
    let mut scaled = FxHashMap::default();
    for a in 0..g.len() as NodeId {
        if uses[a as usize] > 0 {
            if let Some((k, x)) = g.scaled(a) {
                scaled.entry((k.to_bits(), x)).or_insert(a);
            }
        }
    }
    if scaled.is_empty() {
        return None;
    }
    let mut s = Sinker {
        old: g,
        uses,
        scaled,
        map: vec![None; g.len()],
        new: Graph::new(),
        symbols,
        private: FxHashSet::default(),
        can_memo: FxHashMap::default(),
        built: FxHashMap::default(),
    };
    let outs: Vec<NodeId> = outputs.iter().map(|&o| s.build(o)).collect();
    let (before, after) = (g.counts(outputs, symbols), s.new.counts(&outs, symbols));
    (after.mul + after.add < before.mul + before.add).then_some((s.new, outs))
}

/// Products k (x y_1), k (x y_2), ... of one constant and a shared factor (each x y used only there) written
/// (k x) y_1, (k x) y_2, ...: one multiplication by k for all of them instead of one each. The graph's rule
/// moves constants to the top of a product, so a row scaled by a constant (an LTDL's row over a constant
/// pivot: every update and solve step reads L_ki = H_ki / D_k) pays the constant in every product; the
/// factors are taken greedily, the most shared first. The products are kept as placed
/// (`Graph::mul_in_place`): the last step a graph takes. None when it saves nothing.
pub fn onto_shared_factors(
    g: &Graph,
    outputs: &[NodeId],
    symbols: &Symbols,
) -> Option<(Graph, Vec<NodeId>)> {
    let uses = g.use_counts(outputs);
    // the products k (x y) and the scaled nodes k x already computed
    let mut products: Vec<(NodeId, f64, NodeId, NodeId)> = Vec::new();
    let mut present: FxHashSet<(u64, NodeId)> = FxHashSet::default();
    for a in 0..g.len() as NodeId {
        if uses[a as usize] == 0 {
            continue;
        }
        let Some((k, m)) = g.scaled(a) else { continue };
        present.insert((k.to_bits(), m));
        if let Node::Mul(x, y) = g.nodes[m as usize] {
            if uses[m as usize] == 1 && g.as_const(x).is_none() && g.as_const(y).is_none() {
                products.push((a, k, x, y));
            }
        }
    }
    // each (k, factor) with the products it is a factor of
    let mut by_factor: FxHashMap<(u64, NodeId), Vec<usize>> = FxHashMap::default();
    for (i, &(_, k, x, y)) in products.iter().enumerate() {
        by_factor.entry((k.to_bits(), x)).or_default().push(i);
        if y != x {
            by_factor.entry((k.to_bits(), y)).or_default().push(i);
        }
    }
    let mut keys: Vec<((u64, NodeId), Vec<usize>)> = by_factor.into_iter().collect();
    // the most shared first (ties by the factor, for the same result on every run)
    crate::rules::sort::sort_by(&mut keys, |a, b| {
        b.1.len().cmp(&a.1.len()).then(a.0.cmp(&b.0))
    });
    // rewrite[a] = (k, the factor k goes onto, the other factor)
    let mut rewrite: FxHashMap<NodeId, (f64, NodeId, NodeId)> = FxHashMap::default();
    let mut taken = vec![false; products.len()];
    for ((kbits, f), list) in keys {
        let free: Vec<usize> = list.into_iter().filter(|&i| !taken[i]).collect();
        // k f costs one multiplication unless the graph has it
        let cost = usize::from(!present.contains(&(kbits, f)));
        if free.len() <= cost {
            continue;
        }
        for i in free {
            taken[i] = true;
            let (a, k, x, y) = products[i];
            rewrite.insert(a, (k, f, if f == x { y } else { x }));
        }
    }
    if rewrite.is_empty() {
        return None;
    }
    // what the rewritten graph needs (a rewritten product reads its two factors, not k and x y)
    let mut need = vec![false; g.len()];
    let mut stack: Vec<NodeId> = outputs.to_vec();
    while let Some(a) = stack.pop() {
        if std::mem::replace(&mut need[a as usize], true) {
            continue;
        }
        match rewrite.get(&a) {
            Some(&(_, f, o)) => stack.extend([f, o]),
            None => stack.extend(g.children(a)),
        }
    }
    let mut new = Graph::with_capacity(g.len());
    let mut map = vec![0 as NodeId; g.len()];
    for i in 0..g.len() {
        if !need[i] {
            continue;
        }
        let a = i as NodeId;
        let n = match rewrite.get(&a) {
            Some(&(k, f, o)) => {
                let c = new.constant(k);
                let kf = new.mul(c, map[f as usize]);
                new.mul_in_place(kf, map[o as usize])
            }
            None => new.insert(g.nodes[i].map_children(|x| map[x as usize]), symbols),
        };
        new.copy_name(g, a, n);
        map[i] = n;
    }
    let outs: Vec<NodeId> = outputs.iter().map(|&o| map[o as usize]).collect();
    let (before, after) = (g.counts(outputs, symbols), new.counts(&outs, symbols));
    (after.mul + after.add < before.mul + before.add).then_some((new, outs))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;

    /// k (s2 (c6 s5) + c2 x) beside k c6 and k x (the iiwa's h_G6, by hand): 6 mul and 1 add as written; with
    /// k taken down to k c6 and k x, s2 ((k c6) s5) + c2 (k x) is 5 mul and 1 add, and every output keeps its
    /// value (the graph as written, evaluated, is the truth).
    #[test]
    fn a_constant_goes_down_to_the_leaves_it_already_scales() {
        let mut symbols = Symbols::default();
        let mut g = Graph::new();
        let mut var = |g: &mut Graph, i: u16| {
            let v = symbols.intern(Var::Dq(i));
            g.var(v, &symbols)
        };
        let (s2, c2, c6, s5, x) = (
            var(&mut g, 0),
            var(&mut g, 1),
            var(&mut g, 2),
            var(&mut g, 3),
            var(&mut g, 4),
        );
        let k = g.constant(0.3078);
        let kc6 = g.mul(k, c6);
        let kx = g.mul(k, x);
        let c6s5 = g.mul_in_place(c6, s5);
        let left = g.mul_in_place(s2, c6s5);
        let right = g.mul_in_place(c2, x);
        let sum = g.add(left, right);
        let h6 = g.mul(k, sum);
        let outputs = vec![kc6, kx, h6];
        let before = g.counts(&outputs, &symbols);
        assert_eq!((before.mul, before.add), (6, 1));
        let (sunk, outs) = sink(&g, &outputs, &symbols).expect("cheaper");
        let after = sunk.counts(&outs, &symbols);
        assert_eq!((after.mul, after.add), (5, 1));
        let mut rng = crate::rules::rng::SplitMix(3);
        for _ in 0..4 {
            let v: Vec<f64> = (0..symbols.len()).map(|_| rng.range(-2.0, 2.0)).collect();
            for (a, b) in g.eval(&outputs, &v).iter().zip(sunk.eval(&outs, &v)) {
                assert!((a - b).abs() <= 1e-15 * a.abs().max(1.0), "{a} against {b}");
            }
        }
        // nothing to take down: no rewrite
        assert!(sink(&sunk, &outs, &symbols).is_none());
    }

    /// An LTDL's row over a constant pivot, by hand: k (x y_1), k (x y_2), k (x y_3) and k (y_1 y_2) are 8 mul
    /// as the graph's rule writes them; with k x computed once, (k x) y_1, (k x) y_2, (k x) y_3 and k (y_1 y_2)
    /// are 6 (x is the most shared factor; y_1 y_2 has no factor shared with k twice left, so it stays). Every
    /// output keeps its value, and a second pass finds nothing.
    #[test]
    fn a_constant_goes_onto_the_factor_its_products_share() {
        let mut symbols = Symbols::default();
        let mut g = Graph::new();
        let v: Vec<NodeId> = (0..4)
            .map(|i| {
                let id = symbols.intern(Var::Dq(i));
                g.var(id, &symbols)
            })
            .collect();
        let (x, y) = (v[0], &v[1..]);
        let k = g.constant(149.6);
        let mut outputs = Vec::new();
        for &yi in y {
            let kx = g.mul(k, x);
            outputs.push(g.mul(kx, yi));
        }
        let ky1 = g.mul(k, y[0]);
        outputs.push(g.mul(ky1, y[1]));
        let before = g.counts(&outputs, &symbols);
        assert_eq!(before.mul, 8);
        let (new, outs) = onto_shared_factors(&g, &outputs, &symbols).expect("cheaper");
        assert_eq!(new.counts(&outs, &symbols).mul, 6);
        let mut rng = crate::rules::rng::SplitMix(5);
        for _ in 0..4 {
            let val: Vec<f64> = (0..symbols.len()).map(|_| rng.range(-2.0, 2.0)).collect();
            for (a, b) in g.eval(&outputs, &val).iter().zip(new.eval(&outs, &val)) {
                assert!((a - b).abs() <= 1e-13 * a.abs().max(1.0), "{a} against {b}");
            }
        }
        assert!(onto_shared_factors(&new, &outs, &symbols).is_none());
    }
}
