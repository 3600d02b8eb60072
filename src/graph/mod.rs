//! The calculating graph: a hash-consed DAG of scalar operations over basic quantities (egg's flat `RecExpr`
//! shape: children are indices of earlier nodes). Building a node applies the customisation rules at once:
//! no operation on a zero, no multiplication by +-1, constants folded, identical nodes shared.
//!
//! One file past the usual size, because everything that builds, copies, evaluates, develops or
//! differentiates nodes must keep that invariant (hash-consed, children before parents), and only the
//! builders here may create nodes.

pub mod constant_sinking;
pub mod horner;
pub mod opt;
pub mod trig_plan;
pub mod value_numbering;

use crate::expr::fxhash::FxHashMap;

/// Points evaluated together by `Graph::eval_points`.
const EVAL_LANES: usize = 8;
use crate::expr::{Poly, Symbols, Var, VarId};
use crate::rules::cost::OpCounts;
use crate::rules::error::{Error, Result};
use crate::rules::limits::Limits;
use serde::Serialize;

pub type NodeId = u32;

#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub enum Node {
    Const(f64),
    Var(VarId),
    Add(NodeId, NodeId),
    Sub(NodeId, NodeId),
    Mul(NodeId, NodeId),
    /// a / b: only the forward dynamics' factorisation writes it (never developed: not a polynomial).
    Div(NodeId, NodeId),
    Neg(NodeId),
}

impl Node {
    /// The node with its children replaced by `f` of them, first child first (egg's `map_children`); a
    /// constant or variable as it is. With `Graph::insert` this is how every pass copies a node.
    pub fn map_children(self, mut f: impl FnMut(NodeId) -> NodeId) -> Node {
        match self {
            Node::Add(a, b) => Node::Add(f(a), f(b)),
            Node::Sub(a, b) => Node::Sub(f(a), f(b)),
            Node::Mul(a, b) => Node::Mul(f(a), f(b)),
            Node::Div(a, b) => Node::Div(f(a), f(b)),
            Node::Neg(a) => Node::Neg(f(a)),
            Node::Const(_) | Node::Var(_) => self,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Key {
    C(u64),
    V(u32),
    A(u32, u32),
    S(u32, u32),
    M(u32, u32),
    D(u32, u32),
    N(u32),
}

/// What a node depends on (the *type* of a graph variable).
pub mod deps {
    pub const Q: u8 = 1;
    pub const DQ: u8 = 2;
    pub const DDQ: u8 = 4;
    pub const PARAM: u8 = 8;
    pub const TAU: u8 = 16;
}

#[derive(Clone, Debug, Default, Serialize)]
pub struct Graph {
    pub nodes: Vec<Node>,
    #[serde(skip)]
    index: FxHashMap<Key, NodeId>,
    /// Level: longest path from the basic quantities (leaves are 0).
    pub level: Vec<u32>,
    /// Dependency bits (see `deps`).
    pub deps: Vec<u8>,
    /// Names of named intermediates (graph variables such as w2z, F3x).
    pub names: FxHashMap<NodeId, String>,
}

fn cbits(x: f64) -> u64 {
    if x == 0.0 {
        0
    } else {
        x.to_bits()
    }
}

impl Graph {
    pub fn new() -> Graph {
        Graph::default()
    }

    /// An empty graph with room for `n` nodes (a rebuild of an `n`-node graph grows no table on the way).
    pub fn with_capacity(n: usize) -> Graph {
        let mut g = Graph::default();
        g.reserve(n);
        g
    }

    /// Room for `n` more nodes.
    pub fn reserve(&mut self, n: usize) {
        self.nodes.reserve(n);
        self.index.reserve(n);
        self.level.reserve(n);
        self.deps.reserve(n);
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    fn push(&mut self, key: Key, node: Node, level: u32, deps: u8) -> NodeId {
        // one hash and one probe, found or new
        match self.index.entry(key) {
            std::collections::hash_map::Entry::Occupied(e) => *e.get(),
            std::collections::hash_map::Entry::Vacant(e) => {
                let id = self.nodes.len() as NodeId;
                e.insert(id);
                self.nodes.push(node);
                self.level.push(level);
                self.deps.push(deps);
                id
            }
        }
    }

    pub fn constant(&mut self, x: f64) -> NodeId {
        let x = if x == 0.0 { 0.0 } else { x };
        self.push(Key::C(cbits(x)), Node::Const(x), 0, 0)
    }

    pub fn var(&mut self, v: VarId, symbols: &Symbols) -> NodeId {
        let d = match symbols.var(v) {
            Var::Q(_) | Var::Sin(_) | Var::Cos(_) | Var::BaseRot(_) => deps::Q,
            Var::Dq(_) | Var::SgnDq(_) => deps::DQ,
            Var::Ddq(_) => deps::DDQ,
            Var::Param(_) => deps::PARAM,
            Var::Tau(_) => deps::TAU,
        };
        self.push(Key::V(v), Node::Var(v), 0, d)
    }

    pub fn as_const(&self, a: NodeId) -> Option<f64> {
        match self.nodes[a as usize] {
            Node::Const(x) => Some(x),
            _ => None,
        }
    }

    fn op_meta(&self, a: NodeId, b: NodeId) -> (u32, u8) {
        let (a, b) = (a as usize, b as usize);
        (
            1 + self.level[a].max(self.level[b]),
            self.deps[a] | self.deps[b],
        )
    }

    pub fn neg(&mut self, a: NodeId) -> NodeId {
        match self.nodes[a as usize] {
            Node::Const(x) => self.constant(-x),
            Node::Neg(x) => x,
            Node::Sub(x, y) => self.sub(y, x),
            _ => {
                let (l, d) = (self.level[a as usize], self.deps[a as usize]);
                self.push(Key::N(a), Node::Neg(a), l, d)
            }
        }
    }

    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (Node::Const(x), Node::Const(y)) => self.constant(x + y),
            (Node::Const(0.0), _) => b,
            (_, Node::Const(0.0)) => a,
            (_, Node::Neg(y)) => self.sub(a, y),
            (Node::Neg(x), _) => self.sub(b, x),
            // a + (p - a) = p: the U-matrix form writes such sums (w'x p + w x (w x p) share terms)
            (_, Node::Sub(p, q)) if q == a => p,
            (Node::Sub(p, q), _) if q == b => p,
            _ => {
                if let Some(r) = self.linear(a, b, 1.0) {
                    return r;
                }
                let (a, b) = if a <= b { (a, b) } else { (b, a) };
                let (l, d) = self.op_meta(a, b);
                self.push(Key::A(a, b), Node::Add(a, b), l, d)
            }
        }
    }

    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if a == b {
            return self.constant(0.0);
        }
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (Node::Const(x), Node::Const(y)) => self.constant(x - y),
            (_, Node::Const(0.0)) => a,
            (Node::Const(0.0), _) => self.neg(b),
            (_, Node::Neg(y)) => self.add(a, y),
            (Node::Neg(x), _) => {
                let s = self.add(x, b);
                self.neg(s)
            }
            // (p + q) - p = q, a - (a - q) = q, (p - q) - p = -q
            (Node::Add(p, q), _) if p == b => q,
            (Node::Add(p, q), _) if q == b => p,
            (_, Node::Sub(p, q)) if p == a => q,
            (Node::Sub(p, q), _) if p == b => self.neg(q),
            _ => {
                if let Some(r) = self.linear(a, b, -1.0) {
                    return r;
                }
                // a - b is -(b - a) when that is built: one subtraction for the pair (negation is free)
                if let Some(&r) = self.index.get(&Key::S(b, a)) {
                    let (l, d) = (self.level[r as usize], self.deps[r as usize]);
                    return self.push(Key::N(r), Node::Neg(r), l, d);
                }
                let (l, d) = self.op_meta(a, b);
                self.push(Key::S(a, b), Node::Sub(a, b), l, d)
            }
        }
    }

    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (Node::Const(x), Node::Const(y)) => self.constant(x * y),
            (Node::Const(0.0), _) | (_, Node::Const(0.0)) => self.constant(0.0),
            (Node::Const(1.0), _) => b,
            (_, Node::Const(1.0)) => a,
            (Node::Const(x), _) if x < 0.0 => {
                let c = self.constant(-x);
                let m = self.mul(c, b);
                self.neg(m)
            }
            (_, Node::Const(y)) if y < 0.0 => {
                let c = self.constant(-y);
                let m = self.mul(a, c);
                self.neg(m)
            }
            (Node::Neg(x), _) => {
                let m = self.mul(x, b);
                self.neg(m)
            }
            (_, Node::Neg(y)) => {
                let m = self.mul(a, y);
                self.neg(m)
            }
            // constants move to the top of a product: c (d y) = (cd) y, (c x) y = c (x y), so products of the
            // same variables share one node whatever constants scale them
            _ => match (self.scaled(a), self.scaled(b)) {
                (Some((c, x)), Some((d, y))) => {
                    let xy = self.mul(x, y);
                    let k = self.constant(c * d);
                    self.mul(k, xy)
                }
                (Some((c, x)), None) if self.as_const(b).is_none() => {
                    let xy = self.mul(x, b);
                    let k = self.constant(c);
                    self.mul(k, xy)
                }
                (None, Some((d, y))) if self.as_const(a).is_none() => {
                    let xy = self.mul(a, y);
                    let k = self.constant(d);
                    self.mul(k, xy)
                }
                (None, Some((d, y))) => {
                    let k = self.constant(self.as_const(a).unwrap_or(1.0) * d);
                    self.mul(k, y)
                }
                (Some((c, x)), None) => {
                    let k = self.constant(self.as_const(b).unwrap_or(1.0) * c);
                    self.mul(k, x)
                }
                (None, None) => {
                    let (a, b) = if a <= b { (a, b) } else { (b, a) };
                    let (l, d) = self.op_meta(a, b);
                    self.push(Key::M(a, b), Node::Mul(a, b), l, d)
                }
            },
        }
    }

    /// `a * b` kept as it is where `mul` would move a constant factor of `a` or `b` to the top (the rules
    /// for constants, zeros, ones and signs still apply): `constant_sinking` places constants on purpose.
    pub fn mul_in_place(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if self.as_const(a).is_some() || self.as_const(b).is_some() {
            return self.mul(a, b);
        }
        if matches!(self.nodes[a as usize], Node::Neg(_))
            || matches!(self.nodes[b as usize], Node::Neg(_))
        {
            return self.mul(a, b);
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        let (l, d) = self.op_meta(a, b);
        self.push(Key::M(a, b), Node::Mul(a, b), l, d)
    }

    /// `a / b` (constants folded, a zero numerator and a unit denominator taken away, signs taken out).
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (Node::Const(x), Node::Const(y)) if y != 0.0 => self.constant(x / y),
            (Node::Const(0.0), _) => self.constant(0.0),
            (_, Node::Const(1.0)) => a,
            (Node::Neg(x), _) => {
                let d = self.div(x, b);
                self.neg(d)
            }
            (_, Node::Neg(y)) => {
                let d = self.div(a, y);
                self.neg(d)
            }
            _ => {
                let (l, d) = self.op_meta(a, b);
                self.push(Key::D(a, b), Node::Div(a, b), l, d)
            }
        }
    }

    /// The operands of node `a` (none for a constant or a variable).
    pub fn children(&self, a: NodeId) -> smallvec::SmallVec<[NodeId; 2]> {
        match self.nodes[a as usize] {
            Node::Add(x, y) | Node::Sub(x, y) | Node::Mul(x, y) | Node::Div(x, y) => {
                smallvec::smallvec![x, y]
            }
            Node::Neg(x) => smallvec::smallvec![x],
            Node::Const(_) | Node::Var(_) => smallvec::SmallVec::new(),
        }
    }

    /// The binary operation of `like` (an Add, Sub or Mul of another graph) on `a` and `b`, by the rules.
    pub fn same_op(&mut self, like: Node, a: NodeId, b: NodeId) -> NodeId {
        match like {
            Node::Add(..) => self.add(a, b),
            Node::Sub(..) => self.sub(a, b),
            Node::Mul(..) => self.mul(a, b),
            Node::Div(..) => self.div(a, b),
            _ => unreachable!("same_op takes a binary operation"),
        }
    }

    /// `c * x` with c a constant: Some((c, x)).
    #[inline]
    pub(crate) fn scaled(&self, a: NodeId) -> Option<(f64, NodeId)> {
        match self.nodes[a as usize] {
            Node::Mul(x, y) => match (self.as_const(x), self.as_const(y)) {
                (Some(c), _) => Some((c, y)),
                (_, Some(c)) => Some((c, x)),
                _ => None,
            },
            _ => None,
        }
    }

    /// a + s b by the linear rules: c x + d x = (c + d) x, c x + c y = c (x + y); None when none applies.
    fn linear(&mut self, a: NodeId, b: NodeId, s: f64) -> Option<NodeId> {
        let (c, x) = self.scaled(a).unwrap_or((1.0, a));
        let (d, y) = self.scaled(b).unwrap_or((1.0, b));
        if x == y {
            let k = self.constant(c + s * d);
            return Some(self.mul(k, x));
        }
        if c == d && c != 1.0 {
            let inner = if s > 0.0 {
                self.add(x, y)
            } else {
                self.sub(x, y)
            };
            let k = self.constant(c);
            return Some(self.mul(k, inner));
        }
        None
    }

    /// Sum of many nodes.
    pub fn sum(&mut self, items: &[NodeId]) -> NodeId {
        let mut acc = self.constant(0.0);
        for &x in items {
            acc = self.add(acc, x);
        }
        acc
    }

    /// a + sign b: a subtraction when `sign` is negative, else an addition.
    pub fn add_signed(&mut self, a: NodeId, b: NodeId, sign: f64) -> NodeId {
        if sign < 0.0 {
            self.sub(a, b)
        } else {
            self.add(a, b)
        }
    }

    /// Sum of many nodes, each added or subtracted by its sign.
    pub fn signed_sum(&mut self, items: &[(NodeId, f64)]) -> NodeId {
        let mut acc = self.constant(0.0);
        for &(x, sign) in items {
            acc = self.add_signed(acc, x, sign);
        }
        acc
    }

    /// `node`, whose children are nodes of this graph, built by the customisation rules (and hash-consed).
    pub fn insert(&mut self, node: Node, symbols: &Symbols) -> NodeId {
        match node {
            Node::Const(c) => self.constant(c),
            Node::Var(v) => self.var(v, symbols),
            Node::Add(a, b) => self.add(a, b),
            Node::Sub(a, b) => self.sub(a, b),
            Node::Mul(a, b) => self.mul(a, b),
            Node::Div(a, b) => self.div(a, b),
            Node::Neg(a) => self.neg(a),
        }
    }

    /// Give `n`, the copy of node `a` of `old`, the name `a` has there (if any).
    pub fn copy_name(&mut self, old: &Graph, a: NodeId, n: NodeId) {
        if let Some(name) = old.names.get(&a) {
            self.name_with(n, || name.clone());
        }
    }

    /// The node-by-node copy of the part of this graph that computes `outputs` into `new`: in index order (so a
    /// node's children are copied before it), `each(new, i, copies)` builds node i's copy from the copies so
    /// far, and names go with the nodes. Returns the outputs' copies.
    pub fn copy_into(
        &self,
        new: &mut Graph,
        outputs: &[NodeId],
        mut each: impl FnMut(&mut Graph, usize, &[NodeId]) -> NodeId,
    ) -> Vec<NodeId> {
        let seen = self.reachable(outputs);
        new.reserve(seen.iter().filter(|&&s| s).count());
        let mut map = vec![0 as NodeId; self.nodes.len()];
        for i in 0..self.nodes.len() {
            if !seen[i] {
                continue;
            }
            let n = each(new, i, &map);
            new.copy_name(self, i as NodeId, n);
            map[i] = n;
        }
        outputs.iter().map(|&o| map[o as usize]).collect()
    }

    /// Give a node a display name (first name wins; leaves and constants keep their own notation).
    pub fn name(&mut self, a: NodeId, name: String) {
        self.name_with(a, || name);
    }

    /// `name`, the name made only when node `a` takes it (an operation not named yet): the recursions name
    /// every vector they form, and most of those names are already taken or fall on a leaf.
    pub fn name_with(&mut self, a: NodeId, name: impl FnOnce() -> String) {
        if matches!(
            self.nodes[a as usize],
            Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Div(..)
        ) {
            if let std::collections::hash_map::Entry::Vacant(e) = self.names.entry(a) {
                e.insert(name());
            }
        }
    }

    /// Nodes reachable from `outputs`, in index (= topological) order.
    pub fn reachable(&self, outputs: &[NodeId]) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = outputs.to_vec();
        while let Some(a) = stack.pop() {
            if std::mem::replace(&mut seen[a as usize], true) {
                continue;
            }
            match self.nodes[a as usize] {
                Node::Add(x, y) | Node::Sub(x, y) | Node::Mul(x, y) | Node::Div(x, y) => {
                    stack.extend([x, y])
                }
                Node::Neg(x) => stack.push(x),
                _ => {}
            }
        }
        seen
    }

    /// How many times each node is used by the part that computes `outputs` (parents, plus 1 per output).
    pub fn use_counts(&self, outputs: &[NodeId]) -> Vec<u32> {
        let seen = self.reachable(outputs);
        let mut uses = vec![0u32; self.nodes.len()];
        for (i, n) in self.nodes.iter().enumerate() {
            if !seen[i] {
                continue;
            }
            match *n {
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => {
                    uses[a as usize] += 1;
                    uses[b as usize] += 1;
                }
                Node::Neg(a) => uses[a as usize] += 1,
                _ => {}
            }
        }
        for &o in outputs {
            uses[o as usize] += 1;
        }
        uses
    }

    /// Operations needed to compute `outputs` (each node once): the counting rule (`rules::cost`).
    pub fn counts(&self, outputs: &[NodeId], symbols: &Symbols) -> OpCounts {
        let seen = self.reachable(outputs);
        let mut c = OpCounts::default();
        let mut trig: Vec<VarId> = Vec::new();
        for (i, n) in self.nodes.iter().enumerate() {
            if !seen[i] {
                continue;
            }
            match *n {
                Node::Add(..) | Node::Sub(..) => c.add += 1,
                // a division counts as a multiplication (the counting rule)
                Node::Mul(..) | Node::Div(..) => c.mul += 1,
                Node::Var(v) if symbols.trig_of(v).is_some() => trig.push(v),
                _ => {}
            }
        }
        // sines and cosines as the code computes them: evaluated, or formed by the sum formulas
        let t = symbols.trig_counts(&trig, || {
            crate::graph::trig_plan::plan(symbols, &trig).counts()
        });
        c.mul += t.mul;
        c.add += t.add;
        c.trig = t.trig;
        c
    }

    /// Number of nodes reachable from `outputs` that are operations.
    pub fn op_nodes(&self, outputs: &[NodeId]) -> usize {
        let seen = self.reachable(outputs);
        self.nodes
            .iter()
            .enumerate()
            .filter(|(i, n)| {
                seen[*i]
                    && matches!(
                        n,
                        Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Div(..)
                    )
            })
            .count()
    }

    /// Value of every node, given the value of every variable.
    pub fn eval_all(&self, values: &[f64]) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for n in &self.nodes {
            let x = match *n {
                Node::Const(c) => c,
                Node::Var(id) => values[id as usize],
                Node::Add(a, b) => v[a as usize] + v[b as usize],
                Node::Sub(a, b) => v[a as usize] - v[b as usize],
                Node::Mul(a, b) => v[a as usize] * v[b as usize],
                Node::Div(a, b) => v[a as usize] / v[b as usize],
                Node::Neg(a) => -v[a as usize],
            };
            v.push(x);
        }
        v
    }

    pub fn eval(&self, outputs: &[NodeId], values: &[f64]) -> Vec<f64> {
        let v = self.eval_all(values);
        outputs.iter().map(|&o| v[o as usize]).collect()
    }

    /// `eval` at many points (each point's values as `eval` takes them), the same results point by point:
    /// the points go through the graph in groups of `EVAL_LANES`, so that each node is looked at once per
    /// group rather than once per point.
    pub fn eval_points(&self, outputs: &[NodeId], points: &[Vec<f64>]) -> Vec<Vec<f64>> {
        const LANES: usize = EVAL_LANES;
        let mut out = Vec::with_capacity(points.len());
        let mut v: Vec<[f64; LANES]> = vec![[0.0; LANES]; self.nodes.len()];
        for group in points.chunks(LANES) {
            for (i, n) in self.nodes.iter().enumerate() {
                v[i] = match *n {
                    Node::Const(c) => [c; LANES],
                    Node::Var(id) => {
                        std::array::from_fn(|l| group.get(l).map_or(0.0, |p| p[id as usize]))
                    }
                    Node::Add(a, b) => {
                        let (a, b) = (v[a as usize], v[b as usize]);
                        std::array::from_fn(|l| a[l] + b[l])
                    }
                    Node::Sub(a, b) => {
                        let (a, b) = (v[a as usize], v[b as usize]);
                        std::array::from_fn(|l| a[l] - b[l])
                    }
                    Node::Mul(a, b) => {
                        let (a, b) = (v[a as usize], v[b as usize]);
                        std::array::from_fn(|l| a[l] * b[l])
                    }
                    Node::Div(a, b) => {
                        let (a, b) = (v[a as usize], v[b as usize]);
                        std::array::from_fn(|l| a[l] / b[l])
                    }
                    Node::Neg(a) => {
                        let a = v[a as usize];
                        std::array::from_fn(|l| -a[l])
                    }
                };
            }
            for l in 0..group.len() {
                out.push(outputs.iter().map(|&o| v[o as usize][l]).collect());
            }
        }
        out
    }

    /// `outputs` evaluated in absolute values (|a| + |b| for a sum or a difference, |a| |b| for a product) at
    /// the absolute `values`: a bound on the sum of the absolute values of the addends each output is made of,
    /// the scale its rounding error is relative to (a value far below it is zero to the model's precision).
    /// A quotient has no such bound (its divisor may be small): NaN, so nothing that depends on one is taken
    /// for a zero.
    pub fn eval_magnitude(&self, outputs: &[NodeId], values: &[f64]) -> Vec<f64> {
        let mut v: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for n in &self.nodes {
            let x = match *n {
                Node::Const(c) => c.abs(),
                Node::Var(id) => values[id as usize].abs(),
                Node::Add(a, b) | Node::Sub(a, b) => v[a as usize] + v[b as usize],
                Node::Mul(a, b) => v[a as usize] * v[b as usize],
                // no bound through a quotient: nothing depending on one is taken for a zero
                Node::Div(..) => f64::NAN,
                Node::Neg(a) => v[a as usize],
            };
            v.push(x);
        }
        outputs.iter().map(|&o| v[o as usize]).collect()
    }

    /// Fully develop `outputs` into polynomials over the basic quantities, under `limits` (every intermediate
    /// at most `max_addends` addends, at most `max_work` term products in all). `progress(done, total)` counts
    /// work (nodes developed plus term products, against the nodes plus the work limit), called every few
    /// hundred nodes and every few milliseconds inside a long product; it stops the work when it returns false. Returns the polynomials and
    /// the work spent; the error names the output (and the graph variable) that outgrew a limit.
    pub fn develop(
        &self,
        outputs: &[NodeId],
        labels: &[String],
        limits: &Limits,
        progress: &mut dyn FnMut(usize, usize) -> bool,
    ) -> Result<(Vec<Poly>, u64)> {
        let seen = self.reachable(outputs);
        let total = seen.iter().filter(|&&x| x).count();
        // remaining uses, so an intermediate polynomial is freed after its last consumer
        let mut uses = self.use_counts(outputs);
        // which output first needs each node, for the error message
        let mut owner = vec![usize::MAX; self.nodes.len()];
        for (k, &o) in outputs.iter().enumerate() {
            let r = self.reachable(&[o]);
            for (i, &x) in r.iter().enumerate() {
                if x && owner[i] == usize::MAX {
                    owner[i] = k;
                }
            }
        }
        let label = |i: usize| labels.get(owner[i]).cloned().unwrap_or_default();
        let mut polys: Vec<Option<Poly>> = vec![None; self.nodes.len()];
        let take = |polys: &mut Vec<Option<Poly>>, uses: &mut Vec<u32>, a: NodeId| -> Poly {
            let a = a as usize;
            uses[a] -= 1;
            if uses[a] == 0 {
                polys[a].take().unwrap_or_default()
            } else {
                polys[a].clone().unwrap_or_default()
            }
        };
        let mut work: u64 = 0;
        let mut done = 0;
        // progress in work units: nodes, plus term products scaled so the work limit spans 1000 x the nodes
        let scale = (limits.max_work / (1000 * total.max(1) as u64)).max(1);
        let units = |done: usize, work: u64| done * 1000 + (work / scale) as usize;
        let all = total * 1000 + (limits.max_work / scale) as usize;
        for (i, n) in self.nodes.iter().enumerate() {
            if !seen[i] {
                continue;
            }
            done += 1;
            if done % 256 == 0 && !progress(units(done, work), all) {
                return Err(Error::Cancelled(label(i)));
            }
            let past_deadline = || Error::Deadline {
                expression: self.node_label(i, label(i)),
                ms: limits.deadline_ms.unwrap_or(0),
            };
            if limits.past_deadline() {
                return Err(past_deadline());
            }
            let p = match *n {
                Node::Const(c) => Poly::constant(c),
                Node::Var(v) => Poly::var(v),
                Node::Add(a, b) => {
                    let (x, y) = (
                        take(&mut polys, &mut uses, a),
                        take(&mut polys, &mut uses, b),
                    );
                    work += (x.len() + y.len()) as u64;
                    x.add(&y)
                }
                Node::Sub(a, b) => {
                    let (x, y) = (
                        take(&mut polys, &mut uses, a),
                        take(&mut polys, &mut uses, b),
                    );
                    work += (x.len() + y.len()) as u64;
                    x.sub(&y)
                }
                Node::Mul(a, b) => {
                    let (x, y) = (
                        take(&mut polys, &mut uses, a),
                        take(&mut polys, &mut uses, b),
                    );
                    // degrees are packed in 8 bits
                    if x.max_degree() + y.max_degree() > crate::expr::poly::MAX_DEGREE {
                        return Err(Error::Degree {
                            expression: label(i),
                        });
                    }
                    // the work bound is checked before the product is formed (nothing is sized by it)
                    let products = (x.len() as u64).saturating_mul(y.len() as u64);
                    if work.saturating_add(products) > limits.max_work {
                        return Err(Error::WorkLimit {
                            expression: self.node_label(i, label(i)),
                            work: work.saturating_add(products),
                            limit: limits.max_work,
                        });
                    }
                    let before = work;
                    work += products;
                    let tick = &mut |d: u64| {
                        !limits.past_deadline() && progress(units(done, before + d), all)
                    };
                    match x.mul_ticking(&y, limits.max_addends, tick) {
                        Ok(p) => p,
                        Err(Some(size)) => {
                            return Err(Error::Budget {
                                expression: self.node_label(i, label(i)),
                                size,
                                budget: limits.max_addends,
                            })
                        }
                        Err(None) if limits.past_deadline() => return Err(past_deadline()),
                        Err(None) => return Err(Error::Cancelled(label(i))),
                    }
                }
                Node::Neg(a) => take(&mut polys, &mut uses, a).neg(),
                Node::Div(..) => {
                    return Err(Error::Argument(format!(
                        "{}: a quotient is not a polynomial and is not developed",
                        self.node_label(i, label(i))
                    )))
                }
            };
            if p.len() > limits.max_addends {
                return Err(Error::Budget {
                    expression: self.node_label(i, label(i)),
                    size: p.len(),
                    budget: limits.max_addends,
                });
            }
            polys[i] = Some(p);
        }
        progress(all, all);
        let out = outputs
            .iter()
            .map(|&o| polys[o as usize].clone().unwrap_or_default())
            .collect();
        Ok((out, work))
    }

    /// "P3 (graph variable w2z)": an output label with the name of the intermediate, when it has one.
    fn node_label(&self, node: usize, out: String) -> String {
        let out = if out.is_empty() {
            "an expression".to_string()
        } else {
            out
        };
        match self.names.get(&(node as NodeId)) {
            Some(n) => format!("{out} (graph variable {n})"),
            None => out,
        }
    }

    /// Forward-mode derivative of `outputs` with respect to the variable `v`, as new nodes of this graph
    /// (customisation rules applied, so the parts that do not depend on `v` cost nothing).
    pub fn derivative(&mut self, outputs: &[NodeId], v: VarId, symbols: &Symbols) -> Vec<NodeId> {
        let part = self.reachable(outputs);
        self.derivative_over(&part, outputs, v, symbols)
    }

    /// `derivative` with `part = self.reachable(outputs)` given: one part serves every direction of a sweep
    /// (the nodes the derivatives add are not in it).
    pub fn derivative_over(
        &mut self,
        part: &[bool],
        outputs: &[NodeId],
        v: VarId,
        symbols: &Symbols,
    ) -> Vec<NodeId> {
        let leaf = self.var(v, symbols);
        let class = self.deps[leaf as usize];
        let one = self.constant(1.0);
        self.derivative_within(part, outputs, &[(v, one)], class)
    }

    /// Forward-mode derivative of `outputs` along a direction: `seeds` give the derivative of each variable
    /// that has one (a node of this graph; every other variable's is zero), and `class` the dependency bits
    /// of those variables (nodes that depend on none of them are not visited). With q_j's seeds (1 for q_j,
    /// a_j cos and -a_j sin for the sines and cosines of angles with a_j q_j) this is the derivative by q_j.
    pub fn derivative_seeded(
        &mut self,
        outputs: &[NodeId],
        seeds: &[(VarId, NodeId)],
        class: u8,
    ) -> Vec<NodeId> {
        let seen = self.reachable(outputs);
        self.derivative_within(&seen, outputs, seeds, class)
    }

    /// `derivative_seeded` over the nodes `seen` marks (those `outputs` reach).
    fn derivative_within(
        &mut self,
        seen: &[bool],
        outputs: &[NodeId],
        seeds: &[(VarId, NodeId)],
        class: u8,
    ) -> Vec<NodeId> {
        let len = seen.len();
        let zero = self.constant(0.0);
        let mut d = vec![zero; len];
        for i in 0..len {
            if !seen[i] || self.deps[i] & class == 0 {
                continue;
            }
            // the rules give 0 for an operation whose operands' derivatives are 0 (and a product's one
            // term where the other's is 0): such nodes, most of them in one direction, are not formed
            d[i] = match self.nodes[i] {
                Node::Const(_) => zero,
                Node::Var(x) => seeds.iter().find(|s| s.0 == x).map_or(zero, |s| s.1),
                Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b)
                    if d[a as usize] == zero && d[b as usize] == zero =>
                {
                    zero
                }
                Node::Neg(a) if d[a as usize] == zero => zero,
                Node::Add(a, b) => self.add(d[a as usize], d[b as usize]),
                Node::Sub(a, b) => self.sub(d[a as usize], d[b as usize]),
                Node::Mul(a, b) => {
                    let (da, db) = (d[a as usize], d[b as usize]);
                    if db == zero {
                        self.mul(da, b)
                    } else if da == zero {
                        self.mul(a, db)
                    } else {
                        let x = self.mul(da, b);
                        let y = self.mul(a, db);
                        self.add(x, y)
                    }
                }
                Node::Div(a, b) => {
                    // (a / b)' = (a' - (a / b) b') / b
                    let (da, db) = (d[a as usize], d[b as usize]);
                    let t = self.mul(i as NodeId, db);
                    let num = self.sub(da, t);
                    self.div(num, b)
                }
                Node::Neg(a) => self.neg(d[a as usize]),
            };
        }
        outputs.iter().map(|&o| d[o as usize]).collect()
    }

    /// Reverse-mode derivative of one output: the adjoint d output / d x of every variable x that the output
    /// reaches through nodes whose dependency bits meet `class`, as new nodes of this graph. One sweep gives
    /// the derivatives by all those variables at once, where forward mode needs a sweep per direction.
    pub fn adjoints(&mut self, output: NodeId, class: u8) -> Vec<(VarId, NodeId)> {
        let zero = self.constant(0.0);
        let top = output as usize;
        let mut adj = vec![zero; top + 1];
        adj[top] = self.constant(1.0);
        let mut out = Vec::new();
        for i in (0..=top).rev() {
            let a = adj[i];
            if a == zero || self.deps[i] & class == 0 {
                continue;
            }
            // children that cannot depend on the variables take no adjoint
            let live = |g: &Graph, c: NodeId| g.deps[c as usize] & class != 0;
            match self.nodes[i] {
                Node::Const(_) => {}
                Node::Var(v) => out.push((v, a)),
                Node::Add(x, y) | Node::Sub(x, y) => {
                    let minus = matches!(self.nodes[i], Node::Sub(..));
                    if live(self, x) {
                        adj[x as usize] = self.add(adj[x as usize], a);
                    }
                    if live(self, y) {
                        adj[y as usize] = if minus {
                            self.sub(adj[y as usize], a)
                        } else {
                            self.add(adj[y as usize], a)
                        };
                    }
                }
                Node::Mul(x, y) => {
                    if live(self, x) {
                        let t = self.mul(a, y);
                        adj[x as usize] = self.add(adj[x as usize], t);
                    }
                    if live(self, y) {
                        let t = self.mul(a, x);
                        adj[y as usize] = self.add(adj[y as usize], t);
                    }
                }
                Node::Div(x, y) => {
                    // d(x / y) = dx / y - (x / y) dy / y
                    if live(self, x) {
                        let t = self.div(a, y);
                        adj[x as usize] = self.add(adj[x as usize], t);
                    }
                    if live(self, y) {
                        let t = self.mul(a, i as NodeId);
                        let t = self.div(t, y);
                        adj[y as usize] = self.sub(adj[y as usize], t);
                    }
                }
                Node::Neg(x) => {
                    if live(self, x) {
                        adj[x as usize] = self.sub(adj[x as usize], a);
                    }
                }
            }
        }
        out
    }

    /// A copy of the graph part that computes `outputs`, with some variables replaced by constants and the
    /// customisation rules applied again (how h_G, the Coriolis vector and columns of H are cut from P).
    pub fn specialise(
        &self,
        outputs: &[NodeId],
        symbols: &Symbols,
        value: impl Fn(VarId) -> Option<f64>,
    ) -> (Graph, Vec<NodeId>) {
        let mut g = Graph::new();
        let out = self.specialise_into(&mut g, outputs, symbols, value);
        (g, out)
    }

    /// `specialise` into an existing graph (several specialisations then share their common nodes).
    pub fn specialise_into(
        &self,
        g: &mut Graph,
        outputs: &[NodeId],
        symbols: &Symbols,
        value: impl Fn(VarId) -> Option<f64>,
    ) -> Vec<NodeId> {
        self.substitute_into(g, outputs, symbols, |g, v| value(v).map(|c| g.constant(c)))
    }

    /// The copy of what computes `outputs` into `g` with some variables replaced by nodes of `g`
    /// (`replace(g, v)`; the others stay variables).
    pub fn substitute_into(
        &self,
        g: &mut Graph,
        outputs: &[NodeId],
        symbols: &Symbols,
        replace: impl Fn(&mut Graph, VarId) -> Option<NodeId>,
    ) -> Vec<NodeId> {
        self.copy_into(g, outputs, |g, i, map| match self.nodes[i] {
            Node::Var(v) => replace(g, v).unwrap_or_else(|| g.var(v, symbols)),
            n => g.insert(n.map_children(|x| map[x as usize]), symbols),
        })
    }
}

/// The derivative tests' graph over x0..x3 and z: (x0 x1 + k x2)^2 / (1 + x3^2) - (x0 - x3) z + x0 x1, with
/// shared nodes, a square, a quotient and signs; returns x0 x1 and the whole.
#[cfg(test)]
pub(crate) fn derivative_test_graph(g: &mut Graph, x: &[NodeId], z: NodeId) -> (NodeId, NodeId) {
    let k = g.constant(1.7);
    let x01 = g.mul(x[0], x[1]);
    let kx2 = g.mul(k, x[2]);
    let s = g.add(x01, kx2);
    let s2 = g.mul(s, s);
    let one = g.constant(1.0);
    let x33 = g.mul(x[3], x[3]);
    let den = g.add(one, x33);
    let quot = g.div(s2, den);
    let d03 = g.sub(x[0], x[3]);
    let t = g.mul(d03, z);
    let nt = g.neg(t);
    let y = g.add(quot, nt);
    (x01, g.add(y, x01))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// s0 + c0 + s1 + c1 + sin(q0 + q1): the compound sine formed from the joints' (s0 c1 + c0 s1, 2 mul and
    /// 1 add, by hand) beside the four evaluated values and the sum's 4 adds; the same when asked again after
    /// the table has grown (what `Symbols::trig_counts` keeps stays right).
    #[test]
    fn trig_counts_stay_right_as_the_table_grows() {
        let mut symbols = Symbols::default();
        let angle = |terms: &[(u16, f64)]| crate::expr::Angle {
            terms: terms.to_vec(),
            offset: 0.0,
        };
        let trig = |symbols: &mut Symbols, a: crate::expr::Angle, sine: bool| {
            let t = if sine { symbols.sin(a) } else { symbols.cos(a) };
            match t {
                crate::expr::symbols::Trig::Var(_, v) => v,
                crate::expr::symbols::Trig::Const(_) => unreachable!("a joint angle"),
            }
        };
        let vars = [
            trig(&mut symbols, angle(&[(0, 1.0)]), true),
            trig(&mut symbols, angle(&[(0, 1.0)]), false),
            trig(&mut symbols, angle(&[(1, 1.0)]), true),
            trig(&mut symbols, angle(&[(1, 1.0)]), false),
            trig(&mut symbols, angle(&[(0, 1.0), (1, 1.0)]), true),
        ];
        let mut g = Graph::new();
        let mut sum = g.constant(0.0);
        for v in vars {
            let x = g.var(v, &symbols);
            sum = g.add(sum, x);
        }
        let want = OpCounts {
            mul: 2,
            add: 5,
            trig: 4,
        };
        assert_eq!(g.counts(&[sum], &symbols), want);
        trig(&mut symbols, angle(&[(0, 2.0), (1, -1.0)]), false);
        trig(&mut symbols, angle(&[(2, 1.0)]), true);
        assert_eq!(g.counts(&[sum], &symbols), want);
        assert_eq!(g.counts(&[sum], &symbols.clone()), want);
    }

    /// b - a built after a - b is the negation of a - b (no second subtraction), in either order of the
    /// products that read them, and it keeps its value: (a - b) y + (b - a) z is 2 mul and 2 add, not 3 add.
    #[test]
    fn a_reversed_difference_is_the_negation_of_the_one_built() {
        let mut symbols = Symbols::default();
        let mut g = Graph::new();
        let x: Vec<NodeId> = (0..4)
            .map(|i| {
                let v = symbols.intern(Var::Dq(i));
                g.var(v, &symbols)
            })
            .collect();
        let (a, b, y, z) = (x[0], x[1], x[2], x[3]);
        let ab = g.sub(a, b);
        let ba = g.sub(b, a);
        assert_eq!(g.nodes[ba as usize], Node::Neg(ab));
        let p = g.mul(ab, y);
        let q = g.mul(ba, z);
        let out = g.add(p, q);
        let c = g.counts(&[out], &symbols);
        assert_eq!((c.mul, c.add), (2, 2));
        let v = [0.3, -1.1, 2.0, 0.7];
        let want = (v[0] - v[1]) * v[2] + (v[1] - v[0]) * v[3];
        assert!((g.eval(&[out], &v)[0] - want).abs() < 1e-15);
        // negating a - b gives b - a back, the same node
        assert_eq!(g.neg(ab), ba);
    }

    /// Points in groups of lanes give each point's own evaluation, bit for bit, for a count of points that
    /// fills no whole group and one that fills several; a quotient by zero stays in its own lane.
    #[test]
    fn eval_points_is_eval_at_each_point() {
        let mut symbols = Symbols::default();
        let mut g = Graph::new();
        let ids: Vec<VarId> = (0..3).map(|i| symbols.intern(Var::Dq(i))).collect();
        let x: Vec<NodeId> = ids.iter().map(|&v| g.var(v, &symbols)).collect();
        let k = g.constant(-0.3);
        let a = g.mul(x[0], x[1]);
        let b = g.sub(a, x[2]);
        let c = g.div(b, x[2]);
        let d = g.neg(c);
        let e = g.add(d, k);
        let outputs = vec![e, b, x[1]];
        for count in [3usize, 8, 21] {
            let points: Vec<Vec<f64>> = (0..count)
                .map(|p| {
                    let t = p as f64;
                    vec![
                        0.7 * t - 2.0,
                        (1.3 * t).sin(),
                        if p == 4 { 0.0 } else { t - 5.5 },
                    ]
                })
                .collect();
            let all = g.eval_points(&outputs, &points);
            assert_eq!(all.len(), count);
            for (p, got) in points.iter().zip(&all) {
                let want = g.eval(&outputs, p);
                assert_eq!(
                    got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    want.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
                );
            }
        }
    }

    /// Every adjoint of a graph with shared nodes, squares, a quotient and signs is the central finite
    /// difference of the output's value by that variable; a variable of another class takes none.
    #[test]
    fn adjoints_are_the_finite_differences_of_the_output() {
        let mut symbols = Symbols::default();
        let mut g = Graph::new();
        let ids: Vec<VarId> = (0..4).map(|i| symbols.intern(Var::Dq(i))).collect();
        let lag = symbols.intern(Var::Ddq(0));
        let x: Vec<NodeId> = ids.iter().map(|&v| g.var(v, &symbols)).collect();
        let z = g.var(lag, &symbols);
        let (_, out) = derivative_test_graph(&mut g, &x, z);
        let adj = g.adjoints(out, deps::DQ);
        assert!(adj.iter().all(|a| a.0 != lag), "z is of another class");
        let mut rng = crate::rules::rng::SplitMix(11);
        for _ in 0..4 {
            let v: Vec<f64> = (0..symbols.len()).map(|_| rng.range(-2.0, 2.0)).collect();
            let all = g.eval_all(&v);
            for &id in &ids {
                let a = adj
                    .iter()
                    .find(|a| a.0 == id)
                    .map_or(0.0, |a| all[a.1 as usize]);
                let h = 1e-6;
                let at = |d: f64| {
                    let mut w = v.clone();
                    w[id as usize] += d;
                    g.eval(&[out], &w)[0]
                };
                let fd = (at(h) - at(-h)) / (2.0 * h);
                assert!(
                    (a - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                    "{a} against {fd}"
                );
            }
        }
    }
}
