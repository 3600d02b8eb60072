//! The order a large C function's statements are written in. Compilers that keep the written order until
//! register allocation (gcc at -O2 on x86-64 schedules only afterwards) spill what the order keeps live, and
//! the graph's order (each value where its recursion first forms it) keeps many values live across a function
//! of thousands of intermediates. Here such a function is reordered greedily to keep few values live, each
//! result entry stored as soon as its value is known, the statements renumbered in the new order.
//!
//! Only functions of at least `MIN_STMTS` statements and without a division: a division's latency lies on
//! the forward dynamics' critical path, which the graph's order interleaves with other work and the greedy
//! order does not.

use super::emit::{Func, Op, Operand, Stmt};
use std::collections::BTreeSet;

/// The size from which a function is reordered.
pub const MIN_STMTS: usize = 1000;

/// A function in its new order, and where its entries are stored.
pub struct Ordered {
    /// The same function, statements reordered and renumbered (operands and entries follow).
    pub func: Func,
    /// For each statement of `func`, the entries (indices into `func.entries`) stored right after it.
    pub stored_after: Vec<Vec<usize>>,
    /// The entries that are not a statement's value (constants, inputs, sines), stored at the end.
    pub stored_last: Vec<usize>,
}

/// The statements an operand names (an intermediate), once each.
fn temporaries(s: &Stmt) -> Vec<usize> {
    let tmp = |o: &Operand| match o {
        Operand::Tmp(k) => Some(*k),
        _ => None,
    };
    match s {
        Stmt::Bin(_, a, b) => {
            let (a, b) = (tmp(a), tmp(b));
            match (a, b) {
                (Some(x), Some(y)) if x == y => vec![x],
                _ => a.into_iter().chain(b).collect(),
            }
        }
        Stmt::Neg(a) => tmp(a).into_iter().collect(),
    }
}

/// The greedy order: among the statements whose operands are computed, the one that adds the fewest live
/// values (its own value, if anything uses it, less the operands it uses last), the earliest of the graph's
/// order on a tie. Returns the statements' indices in their new order.
fn greedy(stmts: &[Stmt]) -> Vec<usize> {
    let n = stmts.len();
    let operands: Vec<Vec<usize>> = stmts.iter().map(temporaries).collect();
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, ops) in operands.iter().enumerate() {
        for &v in ops {
            users[v].push(i);
        }
    }
    let mut remaining: Vec<usize> = users.iter().map(Vec::len).collect();
    let mut waiting: Vec<usize> = operands.iter().map(Vec::len).collect();
    let mut done = vec![false; n];
    // a statement's change of the live count is -2..=1: bucket delta + 2
    let mut buckets: [BTreeSet<usize>; 4] = Default::default();
    let mut bucket_of = vec![usize::MAX; n];
    let delta = |i: usize, remaining: &[usize]| {
        let defines = usize::from(remaining[i] > 0);
        let frees = operands[i].iter().filter(|&&v| remaining[v] == 1).count();
        defines + 2 - frees
    };
    for i in (0..n).filter(|&i| waiting[i] == 0) {
        let b = delta(i, &remaining);
        buckets[b].insert(i);
        bucket_of[i] = b;
    }
    let mut order = Vec::with_capacity(n);
    while let Some(i) = buckets.iter_mut().find_map(|b| b.pop_first()) {
        done[i] = true;
        order.push(i);
        for &v in &operands[i] {
            remaining[v] -= 1;
            if remaining[v] == 1 {
                // the last user left now frees v: a better choice if it is ready
                if let Some(&u) = users[v].iter().find(|&&u| !done[u]) {
                    if waiting[u] == 0 {
                        buckets[bucket_of[u]].remove(&u);
                        let b = delta(u, &remaining);
                        buckets[b].insert(u);
                        bucket_of[u] = b;
                    }
                }
            }
        }
        for &u in &users[i] {
            waiting[u] -= 1;
            if waiting[u] == 0 {
                let b = delta(u, &remaining);
                buckets[b].insert(u);
                bucket_of[u] = b;
            }
        }
    }
    debug_assert_eq!(order.len(), n, "the statements form a DAG");
    order
}

/// `f` reordered (see the module's doc), or None where it stays as it is.
pub fn ordered(f: &Func) -> Option<Ordered> {
    let divides = f
        .stmts
        .iter()
        .any(|s| matches!(s, Stmt::Bin(Op::Div, _, _)));
    if f.stmts.len() < MIN_STMTS || divides {
        return None;
    }
    let order = greedy(&f.stmts);
    let mut position = vec![0; order.len()];
    for (p, &i) in order.iter().enumerate() {
        position[i] = p;
    }
    let moved = |o: &Operand| match o {
        Operand::Tmp(k) => Operand::Tmp(position[*k]),
        o => o.clone(),
    };
    let stmts = order
        .iter()
        .map(|&i| match &f.stmts[i] {
            Stmt::Bin(op, a, b) => Stmt::Bin(*op, moved(a), moved(b)),
            Stmt::Neg(a) => Stmt::Neg(moved(a)),
        })
        .collect();
    let entries: Vec<Operand> = f.entries.iter().map(moved).collect();
    let mut stored_after = vec![Vec::new(); order.len()];
    let mut stored_last = Vec::new();
    for (k, e) in entries.iter().enumerate() {
        match e {
            Operand::Tmp(p) => stored_after[*p].push(k),
            _ => stored_last.push(k),
        }
    }
    Some(Ordered {
        func: Func {
            stmts,
            entries,
            ..f.clone()
        },
        stored_after,
        stored_last,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bin(op: Op, a: Operand, b: Operand) -> Stmt {
        Stmt::Bin(op, a, b)
    }

    /// The live values after each statement, the entries counted as used when stored right after it.
    fn peak_live(stmts: &[Stmt], order: &[usize]) -> usize {
        let mut last_use = vec![None; stmts.len()];
        for (p, &i) in order.iter().enumerate() {
            for v in temporaries(&stmts[i]) {
                last_use[v] = Some(p);
            }
        }
        let (mut live, mut peak) = (0usize, 0usize);
        for (p, &i) in order.iter().enumerate() {
            if last_use[i].is_some() {
                live += 1;
            }
            peak = peak.max(live);
            live -= temporaries(&stmts[i])
                .iter()
                .filter(|&&v| last_use[v] == Some(p))
                .count();
        }
        peak
    }

    /// Eight independent chains x_k = (q_k * 2) * 3 ... interleaved stage by stage, as a recursion forms
    /// them: the graph's order keeps all eight live, the greedy one finishes each chain first.
    #[test]
    fn interleaved_chains_are_finished_one_by_one() {
        let (chains, depth) = (8, 6);
        let mut stmts = Vec::new();
        let mut last: Vec<Operand> = (0..chains).map(Operand::Q).collect();
        for d in 0..depth {
            for l in last.iter_mut() {
                stmts.push(bin(Op::Mul, Operand::Const(d as f64 + 2.0), l.clone()));
                *l = Operand::Tmp(stmts.len() - 1);
            }
        }
        let order = greedy(&stmts);
        // a topological order of every statement
        let mut at = vec![usize::MAX; stmts.len()];
        for (p, &i) in order.iter().enumerate() {
            at[i] = p;
        }
        assert!(at.iter().all(|&p| p != usize::MAX));
        for (i, s) in stmts.iter().enumerate() {
            assert!(temporaries(s).iter().all(|&v| at[v] < at[i]));
        }
        let graph_order: Vec<usize> = (0..stmts.len()).collect();
        // a statement's value is live with its operands: the graph's order peaks at one more than the chains
        assert_eq!(peak_live(&stmts, &graph_order), chains + 1);
        assert!(peak_live(&stmts, &order) <= 2, "{order:?}");
    }

    /// A function's values by its statements in their order (the inputs: q_i = 1 + i/100, q'_i = 1 + i/1000).
    fn values(f: &Func) -> Vec<f64> {
        let mut tmp: Vec<f64> = Vec::new();
        let val = |o: &Operand, tmp: &[f64]| match o {
            Operand::Q(i) => 1.0 + *i as f64 / 100.0,
            Operand::Dq(i) => 1.0 + *i as f64 / 1000.0,
            Operand::Const(c) => *c,
            Operand::Tmp(k) => tmp[*k],
            o => panic!("not in these tests: {o:?}"),
        };
        for s in &f.stmts {
            let v = match s {
                Stmt::Bin(op, a, b) => {
                    let (a, b) = (val(a, &tmp), val(b, &tmp));
                    match op {
                        Op::Add => a + b,
                        Op::Sub => a - b,
                        Op::Mul => a * b,
                        Op::Div => a / b,
                    }
                }
                Stmt::Neg(a) => -val(a, &tmp),
            };
            tmp.push(v);
        }
        f.entries.iter().map(|e| val(e, &tmp)).collect()
    }

    /// A function past `MIN_STMTS` (eight chains interleaved as a recursion forms them, each step scaling by a
    /// rate, adding a position or subtracting the chain before it; the chains' ends, an input, a constant and
    /// one value twice as its entries), reordered: every statement after its operands, each entry stored once,
    /// right after the statement that is its value or at the end if it is none, every entry's value the same
    /// bit for bit. A division keeps the graph's order.
    #[test]
    fn a_reordered_function_computes_the_same_entries() {
        let (chains, depth) = (8, 130);
        let mut stmts = Vec::new();
        let mut last: Vec<Operand> = (0..chains).map(Operand::Q).collect();
        for d in 0..depth {
            for (c, l) in last.iter_mut().enumerate() {
                let s = match (d % 3, c) {
                    (0, _) => bin(Op::Mul, l.clone(), Operand::Dq(c)),
                    (1, 0) | (2, _) => bin(Op::Add, l.clone(), Operand::Q(c)),
                    (1, _) => bin(Op::Sub, l.clone(), Operand::Tmp(stmts.len() - 1)),
                    _ => unreachable!(),
                };
                stmts.push(s);
                *l = Operand::Tmp(stmts.len() - 1);
            }
        }
        assert!(stmts.len() >= MIN_STMTS);
        let mut entries = last.clone();
        entries.extend([Operand::Q(3), Operand::Const(0.5), last[2].clone()]);
        let f = Func {
            output: crate::recursion::forms::Output::H,
            inputs: Vec::new(),
            angles: Vec::new(),
            trig: Vec::new(),
            formed: Vec::new(),
            stmts,
            entries,
            counts: Default::default(),
            chosen: crate::recursion::forms::Choice::Recursive,
            alternatives: Vec::new(),
            closed_entries: Vec::new(),
            in_base_parameters: false,
            rows: 11,
            cols: 1,
        };
        let o = ordered(&f).expect("large and without a division");
        for (i, s) in o.func.stmts.iter().enumerate() {
            assert!(
                temporaries(s).iter().all(|&v| v < i),
                "statement {i} before its operands"
            );
        }
        let mut stored = vec![0; o.func.entries.len()];
        for (p, after) in o.stored_after.iter().enumerate() {
            for &k in after {
                assert!(
                    matches!(o.func.entries[k], Operand::Tmp(t) if t == p),
                    "entry {k} after {p}"
                );
                stored[k] += 1;
            }
        }
        for &k in &o.stored_last {
            assert!(
                !matches!(o.func.entries[k], Operand::Tmp(_)),
                "entry {k} is a statement's value"
            );
            stored[k] += 1;
        }
        assert!(
            stored.iter().all(|&n| n == 1),
            "each entry stored once: {stored:?}"
        );
        let (want, got) = (values(&f), values(&o.func));
        assert!(want.iter().all(|v| v.is_finite() && *v != 0.0));
        assert_eq!(
            want.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            got.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        // not the graph's order, where every chain ends in the last eight statements: an entry is stored before
        let n = o.func.stmts.len();
        assert!(o.stored_after[..n - chains].iter().any(|a| !a.is_empty()));
        let mut with_division = f.clone();
        with_division.stmts[0] = bin(Op::Div, Operand::Q(0), Operand::Dq(0));
        assert!(ordered(&with_division).is_none());
    }

    /// A value used twice by one statement (x * x) is freed by it, and dies once: the square, which adds no
    /// live value, goes before the independent q2 * 2 that the graph's order puts first.
    #[test]
    fn a_square_frees_its_operand() {
        let stmts = vec![
            bin(Op::Add, Operand::Q(0), Operand::Q(1)),
            bin(Op::Mul, Operand::Q(2), Operand::Const(2.0)),
            bin(Op::Mul, Operand::Tmp(0), Operand::Tmp(0)),
            bin(Op::Add, Operand::Tmp(2), Operand::Tmp(1)),
        ];
        let order = greedy(&stmts);
        assert_eq!(order, vec![0, 2, 1, 3]);
        assert_eq!(peak_live(&stmts, &order), 2);
    }
}
