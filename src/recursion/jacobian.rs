//! The Jacobian of a graph's outputs by vertex elimination on its linearised graph (Griewank and Walther's
//! cross-country accumulation). Every node that depends on the directions is a vertex with an edge from each
//! such child, weighted by the local partial derivative (a node of the graph); each direction is an input
//! vertex with an edge to every variable it moves, weighted by that variable's seed; each output feeds a sink.
//! Eliminating a vertex joins each of its predecessors to each of its successors (the product of the two
//! weights added to their edge). When only inputs and sinks are left, the sinks' edges are the entries.
//! Forward mode and reverse mode are two orders of elimination; the Markowitz order (the vertex with the
//! fewest products first) shares partial products that neither of them shares.

use crate::expr::VarId;
use crate::graph::{Graph, Node, NodeId};

/// Which of the vertices with the fewest products is eliminated first: elimination is sensitive to it (a
/// 7-DOF arm's dP differs by a fifth between two of these), so the caller tries them and keeps the cheapest.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Tie {
    /// The first in the graph's order (the side of forward mode).
    First,
    /// The last (the side of reverse mode).
    Last,
    /// The one nearest the basic quantities (lowest level), then the first.
    Shallow,
}

/// `d outputs / d direction` for each direction (rows: outputs, columns: directions), as nodes of `g`. A
/// direction is given by its seeds (variable, derivative of that variable along it); `class` holds the
/// dependency bits of every variable that some direction moves.
pub fn by_elimination(
    g: &mut Graph,
    outputs: &[NodeId],
    directions: &[Vec<(VarId, NodeId)>],
    class: u8,
    tie: Tie,
) -> Vec<Vec<NodeId>> {
    let base = g.len();
    let (inputs, sinks) = (base, base + directions.len());
    let total = sinks + outputs.len();
    let seen = g.reachable(outputs);
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let minus = g.constant(-1.0);
    let mut preds: Vec<Vec<(u32, NodeId)>> = vec![Vec::new(); total];
    for i in 0..base {
        if !seen[i] || g.deps[i] & class == 0 {
            continue;
        }
        let mut edges: Vec<(u32, NodeId)> = Vec::new();
        match g.nodes[i] {
            Node::Const(_) => {}
            Node::Var(v) => {
                for (j, seeds) in directions.iter().enumerate() {
                    if let Some(&(_, d)) = seeds.iter().find(|s| s.0 == v) {
                        edges.push(((inputs + j) as u32, d));
                    }
                }
            }
            Node::Add(a, b) => edges.extend([(a, one), (b, one)]),
            Node::Sub(a, b) => edges.extend([(a, one), (b, minus)]),
            Node::Mul(a, b) => edges.extend([(a, b), (b, a)]),
            Node::Neg(a) => edges.push((a, minus)),
            Node::Div(a, b) => {
                // d(a / b) = da / b - (a / b) db / b
                let inv = g.div(one, b);
                let t = g.mul(i as NodeId, inv);
                let t = g.neg(t);
                edges.extend([(a, inv), (b, t)]);
            }
        }
        let mut merged: Vec<(u32, NodeId)> = Vec::new();
        for (c, w) in edges {
            // a child that does not depend on the directions is a constant of the linearisation
            if (c as usize) < base && g.deps[c as usize] & class == 0 {
                continue;
            }
            match merged.iter_mut().find(|e| e.0 == c) {
                Some(e) => e.1 = g.add(e.1, w),
                None => merged.push((c, w)),
            }
        }
        merged.retain(|e| e.1 != zero);
        preds[i] = merged;
    }
    for (k, &o) in outputs.iter().enumerate() {
        if g.deps[o as usize] & class != 0 {
            preds[sinks + k] = vec![(o, one)];
        }
    }
    let mut succs: Vec<Vec<u32>> = vec![Vec::new(); total];
    for (v, e) in preds.iter().enumerate() {
        for &(u, _) in e {
            succs[u as usize].push(v as u32);
        }
    }
    let mut alive: Vec<bool> = (0..base)
        .map(|i| !preds[i].is_empty() || !succs[i].is_empty())
        .collect();
    let mut left = alive.iter().filter(|&&a| a).count();
    // the Markowitz degree of each vertex, recomputed when its neighbourhood changes
    let mut degree: Vec<Option<usize>> = vec![None; base];
    let rank: Vec<(u32, i64)> = (0..base)
        .map(|i| match tie {
            Tie::First => (0, i as i64),
            Tie::Last => (0, -(i as i64)),
            Tie::Shallow => (g.level[i], i as i64),
        })
        .collect();
    while left > 0 {
        let mut best = ((usize::MAX, (u32::MAX, i64::MAX)), 0);
        for i in 0..base {
            if !alive[i] {
                continue;
            }
            let d = *degree[i].get_or_insert(preds[i].len() * succs[i].len());
            let key = (d, rank[i]);
            if key < best.0 {
                best = (key, i);
            }
        }
        let v = best.1;
        alive[v] = false;
        left -= 1;
        let ins = std::mem::take(&mut preds[v]);
        let outs = std::mem::take(&mut succs[v]);
        for &(u, _) in &ins {
            succs[u as usize].retain(|&s| s as usize != v);
            if (u as usize) < base {
                degree[u as usize] = None;
            }
        }
        for &s in &outs {
            let s = s as usize;
            if s < base {
                degree[s] = None;
            }
            let at = preds[s]
                .iter()
                .position(|e| e.0 as usize == v)
                .expect("a successor has its edge");
            let (_, w_sv) = preds[s].swap_remove(at);
            for &(u, w_vu) in &ins {
                let t = g.mul(w_sv, w_vu);
                match preds[s].iter().position(|e| e.0 == u) {
                    Some(k) => preds[s][k].1 = g.add(preds[s][k].1, t),
                    None => {
                        preds[s].push((u, t));
                        succs[u as usize].push(s as u32);
                        if (u as usize) < base {
                            degree[u as usize] = None;
                        }
                    }
                }
            }
        }
    }
    (0..outputs.len())
        .map(|k| {
            let mut row = vec![zero; directions.len()];
            for &(u, w) in &preds[sinks + k] {
                row[u as usize - inputs] = w;
            }
            row
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Symbols, Var};
    use crate::graph::deps;

    /// With every tie-break, the Jacobian of two outputs (shared nodes, a square, a quotient, signs, a
    /// direction that moves two variables at once, a variable of another class) is the central finite
    /// difference of the outputs' values along each direction.
    #[test]
    fn elimination_gives_the_finite_differences_of_the_outputs() {
        let mut symbols = Symbols::default();
        let ids: Vec<VarId> = (0..4).map(|i| symbols.intern(Var::Dq(i))).collect();
        let lag = symbols.intern(Var::Ddq(0));
        for tie in [Tie::First, Tie::Last, Tie::Shallow] {
            let mut g = Graph::new();
            let x: Vec<NodeId> = ids.iter().map(|&v| g.var(v, &symbols)).collect();
            let z = g.var(lag, &symbols);
            // y0 = the derivative tests' graph, y1 = -(x0 x1) x2 + z x3
            let (x01, y0) = crate::graph::derivative_test_graph(&mut g, &x, z);
            let one = g.constant(1.0);
            let m = g.mul(x01, x[2]);
            let zx3 = g.mul(z, x[3]);
            let y1 = g.sub(zx3, m);
            // directions: x0; x1 + 2 x3 together; x2; none
            let two = g.constant(2.0);
            let dirs = vec![
                vec![(ids[0], one)],
                vec![(ids[1], one), (ids[3], two)],
                vec![(ids[2], one)],
                vec![],
            ];
            let along: [[f64; 4]; 4] = [
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 2.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0; 4],
            ];
            let jac = by_elimination(&mut g, &[y0, y1], &dirs, deps::DQ, tie);
            let mut rng = crate::rules::rng::SplitMix(7);
            for _ in 0..4 {
                let v: Vec<f64> = (0..symbols.len()).map(|_| rng.range(-2.0, 2.0)).collect();
                let all = g.eval_all(&v);
                for (d, dir) in along.iter().enumerate() {
                    let h = 1e-6;
                    let at = |e: f64| {
                        let mut w = v.clone();
                        for (i, &id) in ids.iter().enumerate() {
                            w[id as usize] += e * dir[i];
                        }
                        g.eval(&[y0, y1], &w)
                    };
                    let (p, m) = (at(h), at(-h));
                    for o in 0..2 {
                        let fd = (p[o] - m[o]) / (2.0 * h);
                        let got = all[jac[o][d] as usize];
                        assert!(
                            (got - fd).abs() <= 1e-6 * fd.abs().max(1.0),
                            "{tie:?}: d y{o} along {d}: {got} against {fd}"
                        );
                    }
                }
            }
        }
    }
}
