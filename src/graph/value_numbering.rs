//! Equal nodes found by their values. Hash-consing shares nodes built the same way; this finds nodes that are
//! the same polynomial built differently: a rotation keeps lengths, so a body's w_x^2 + w_y^2 is its parent's
//! w_x^2 + w_y^2 (or w_x^2 + w_z^2), s^2 + c^2 is 1, a sum of the recursion may equal one of another branch.
//! Every node is evaluated at a few random states (sines and cosines of one angle consistent, parameters
//! random); two polynomials that agree at random points are equal (Schwartz-Zippel), so a node whose values
//! are those of an earlier node becomes that node (its negative: the negation, free), one whose values do not
//! change is a constant. Nothing is added: each replacement is computed before the node it replaces.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, Node, NodeId};
use crate::rules::limits::{VALUE_MAX_CANDIDATES, VALUE_MAX_SCAN, VALUE_POINTS};
use crate::rules::numeric::VALUE_EQ_TOL;

/// The values of every node the outputs reach at `VALUE_POINTS` states (0 for the others), and the size of
/// what was summed to reach them (the scale of their rounding: the same expression evaluated with absolute
/// values).
struct Values {
    v: Vec<[f64; VALUE_POINTS]>,
    scale: Vec<[f64; VALUE_POINTS]>,
}

fn evaluate(g: &Graph, seen: &[bool], symbols: &Symbols) -> Values {
    let mut rng = crate::rules::rng::SplitMix(0x5eed_5eed_5eed);
    // sizes of the state vectors: the highest DOF and parameter any variable names
    let (mut dofs, mut params) = (0, 0);
    for v in 0..symbols.len() as u32 {
        match *symbols.var(v) {
            Var::Q(i) | Var::Dq(i) | Var::Ddq(i) | Var::SgnDq(i) | Var::Tau(i) => {
                dofs = dofs.max(i as usize + 1)
            }
            Var::Sin(n) | Var::Cos(n) => {
                for &(d, _) in &symbols.angle(n).terms {
                    dofs = dofs.max(d as usize + 1);
                }
            }
            Var::Param(p) => params = params.max(p as usize + 1),
            Var::BaseRot(_) => {}
        }
    }
    let mut vars = vec![[0.0; VALUE_POINTS]; symbols.len()];
    // the sign of a rate takes three values, so at a few points it is often the same at all of them: it is
    // drawn as a variable of its own (what P is a polynomial in), from its own sequence
    let mut signs = crate::rules::rng::SplitMix(0x5167_5167_5167);
    for p in 0..VALUE_POINTS {
        let mut draw = |n: usize, a: f64| (0..n).map(|_| rng.range(-a, a)).collect::<Vec<f64>>();
        let (q, dq, ddq, theta) = (
            draw(dofs, 3.0),
            draw(dofs, 2.0),
            draw(dofs, 2.0),
            draw(params, 2.0),
        );
        let rot = draw(9, 1.0);
        let tau = draw(dofs, 2.0);
        for (slot, x) in vars
            .iter_mut()
            .zip(symbols.values_with_tau(&q, &dq, &ddq, &tau, &theta, &rot))
        {
            slot[p] = x;
        }
        for (v, slot) in vars.iter_mut().enumerate() {
            if matches!(symbols.var(v as u32), Var::SgnDq(_)) {
                slot[p] = signs.range(-2.0, 2.0);
            }
        }
    }
    type Points = [f64; VALUE_POINTS];
    let mut v: Vec<Points> = Vec::with_capacity(g.len());
    let mut scale: Vec<Points> = Vec::with_capacity(g.len());
    fn each(f: impl Fn(usize) -> (f64, f64)) -> (Points, Points) {
        let (mut x, mut s) = ([0.0; VALUE_POINTS], [0.0; VALUE_POINTS]);
        for p in 0..VALUE_POINTS {
            (x[p], s[p]) = f(p);
        }
        (x, s)
    }
    for (i, n) in g.nodes.iter().enumerate() {
        // nodes the outputs do not reach are never read (a reached node's operands are reached)
        let (x, s) = if !seen[i] {
            ([0.0; VALUE_POINTS], [0.0; VALUE_POINTS])
        } else {
            match *n {
                Node::Const(c) => each(|_| (c, c.abs())),
                Node::Var(id) => {
                    let x = &vars[id as usize];
                    each(|p| (x[p], x[p].abs()))
                }
                Node::Add(a, b) => {
                    let (a, b) = (a as usize, b as usize);
                    each(|p| (v[a][p] + v[b][p], scale[a][p] + scale[b][p]))
                }
                Node::Sub(a, b) => {
                    let (a, b) = (a as usize, b as usize);
                    each(|p| (v[a][p] - v[b][p], scale[a][p] + scale[b][p]))
                }
                Node::Mul(a, b) => {
                    let (a, b) = (a as usize, b as usize);
                    each(|p| (v[a][p] * v[b][p], scale[a][p] * scale[b][p]))
                }
                Node::Div(a, b) => {
                    let (a, b) = (a as usize, b as usize);
                    each(|p| (v[a][p] / v[b][p], scale[a][p] / v[b][p].abs()))
                }
                Node::Neg(a) => {
                    let a = a as usize;
                    each(|p| (-v[a][p], scale[a][p]))
                }
            }
        };
        v.push(x);
        scale.push(s);
    }
    Values { v, scale }
}

/// What a node is replaced by.
#[derive(Clone, Copy)]
enum Same {
    Itself,
    Node(NodeId, bool),
    Const(f64),
}

/// A key ordering non-negative numbers as their bit patterns do.
fn key(x: f64) -> u64 {
    x.abs().to_bits()
}

fn classify(g: &Graph, seen: &[bool], vals: &Values) -> Vec<Same> {
    let mut same = vec![Same::Itself; g.len()];
    let near = |a: f64, b: f64, s: f64| (a - b).abs() <= VALUE_EQ_TOL * s;
    // a quotient's rounding is not bounded by its parts' sizes (a small divisor at one random state): what
    // depends on one is left as it is, and is no candidate either
    let mut quotient = vec![false; g.len()];
    for i in 0..g.len() {
        quotient[i] = matches!(g.nodes[i], Node::Div(..))
            || g.children(i as NodeId)
                .iter()
                .any(|&c| quotient[c as usize]);
    }
    // the candidates a node can become: earlier nodes kept as they are, by |value| at the first point and then
    // by position. Every node that may be kept is sorted in once; one becomes a candidate when it is kept, and
    // the nodes after the one looked at are not kept yet
    let mut by_value: Vec<(u64, NodeId)> = (0..g.len())
        .filter(|&i| seen[i] && !quotient[i])
        .map(|i| (key(vals.v[i][0]), i as NodeId))
        .collect();
    crate::rules::sort::sort(&mut by_value);
    let mut kept = vec![false; g.len()];
    for i in 0..g.len() {
        if !seen[i] || quotient[i] {
            continue;
        }
        let (x, s) = (&vals.v[i], &vals.scale[i]);
        let op = matches!(g.nodes[i], Node::Add(..) | Node::Sub(..) | Node::Mul(..));
        if op && x.iter().zip(s).all(|(&y, &t)| near(y, x[0], t.max(s[0]))) {
            let c = x.iter().sum::<f64>() / VALUE_POINTS as f64;
            let r = c.round();
            same[i] = Same::Const(if near(c, r, s[0]) { r } else { c });
            continue;
        }
        if op {
            let (a, width) = (x[0].abs(), VALUE_EQ_TOL * s[0]);
            let from = if a > width { key(a - width) } else { 0 };
            let to = key(a + width);
            let start = by_value.partition_point(|&(k, _)| k < from);
            let found = by_value[start..]
                .iter()
                .take(VALUE_MAX_SCAN)
                .take_while(|&&(k, _)| k <= to)
                .map(|&(_, j)| j)
                .filter(|&j| kept[j as usize])
                .take(VALUE_MAX_CANDIDATES)
                .find_map(|j| {
                    let (y, t) = (&vals.v[j as usize], &vals.scale[j as usize]);
                    let sign = if (x[0] >= 0.0) == (y[0] >= 0.0) {
                        1.0
                    } else {
                        -1.0
                    };
                    (0..VALUE_POINTS)
                        .all(|p| near(x[p], sign * y[p], s[p].max(t[p])))
                        .then_some((j, sign < 0.0))
                });
            if let Some((j, neg)) = found {
                same[i] = Same::Node(j, neg);
                continue;
            }
        }
        kept[i] = true;
    }
    same
}

/// The graph computing `outputs` with nodes of equal value made one (see the module's comment).
pub fn unite(g: &Graph, outputs: &[NodeId], symbols: &Symbols) -> (Graph, Vec<NodeId>) {
    let seen = g.reachable(outputs);
    let vals = evaluate(g, &seen, symbols);
    let same = classify(g, &seen, &vals);
    let mut new = Graph::new();
    let outs = g.copy_into(&mut new, outputs, |new, i, map| match same[i] {
        Same::Const(c) => new.constant(c),
        Same::Node(j, false) => map[j as usize],
        Same::Node(j, true) => new.neg(map[j as usize]),
        Same::Itself => new.insert(g.nodes[i].map_children(|x| map[x as usize]), symbols),
    });
    (new, outs)
}
