//! From the model to motion: the derivatives of P (dP/dq and dP/dq' of P's graph in forward mode, a sweep per
//! coordinate, or in reverse mode, a sweep per P_i; the sines and cosines of each angle through the chain rule;
//! for an open tree also the analytic derivatives of the recursion, `rnea_derivatives`; the cheapest kept) and the forward dynamics q'' = H^-1 (tau - h) as
//! straight-line code: Featherstone's LTDL factorisation H = L^T D L written on the graph, whose customisation
//! drops every product with an entry the tree makes zero (no fill-in when parents come before children), then
//! the two triangular solves. A closed chain adds its constraints: J q'' = -J'q' with the reactions from the
//! m x m system J H^-1 J^T (symmetric positive definite, factored the same way). Each is built over every
//! available form of what it reads (P's, H's and h's recursion and chosen form) and the cheapest is kept. The
//! forward dynamics' last step puts a constant pivot's 1 / D_k on the row entries its products share
//! (`constant_sinking::onto_shared_factors`): the graph's rule would pay it in every update and solve step.

use crate::expr::{Symbols, Var, VarId};
use crate::graph::{deps, Graph, NodeId};
use crate::recursion::aba::{self, Tree};
use crate::recursion::closure::Closure;
use crate::recursion::forms::{Choice, Output, OutputCode};
use crate::recursion::jacobian::{by_elimination, Tie};
use crate::recursion::rnea_derivatives;
use crate::rules::cost::{cheaper, OpCounts};

/// A graph and the entries it computes.
type Form = (Graph, Vec<NodeId>);

/// The forms of an output's graph that may be built on: its recursion, and its chosen form when that is not
/// the recursion (with whether it is).
fn forms(code: &OutputCode) -> Vec<(bool, Graph, Vec<NodeId>)> {
    let (g, n) = code.recursive_form();
    let mut out = vec![(true, g.clone(), n.to_vec())];
    if code.chosen != Choice::Recursive && code.recursion.is_some() {
        out.push((false, code.graph.clone(), code.nodes.clone()));
    }
    out
}

/// The seeds of d/dq_j: 1 for q_j itself, and for the sine and cosine of every angle with a_j q_j in it,
/// a_j cos and -a_j sin (interned in `symbols` when the graph did not have them yet). A floating base's
/// rotation j = 3 + k (about its own axis k, the free-flyer's tangent: R -> R exp([e_k]x)) moves its
/// orientation's entries by R [e_k]x; its translation moves nothing P reads.
fn position_seeds(
    g: &mut Graph,
    symbols: &mut Symbols,
    j: usize,
    floating: bool,
) -> Vec<(VarId, NodeId)> {
    let mut seeds = Vec::new();
    if floating && j < crate::robot::BASE_DOFS {
        if j < 3 {
            return seeds;
        }
        let k = j - 3;
        // ([e_k]x)_lc = epsilon_lkc
        let eps = |a: usize, b: usize, c: usize| -> f64 {
            if a == b || b == c || a == c {
                0.0
            } else if (a, b, c) == (0, 1, 2) || (a, b, c) == (1, 2, 0) || (a, b, c) == (2, 0, 1) {
                1.0
            } else {
                -1.0
            }
        };
        for r in 0..3 {
            for c in 0..3 {
                let Some(v) = symbols.intern_lookup(Var::BaseRot((3 * r + c) as u8)) else {
                    continue;
                };
                let mut d = g.constant(0.0);
                for l in 0..3 {
                    let e = eps(l, k, c);
                    if e != 0.0 {
                        let rl = symbols.intern(Var::BaseRot((3 * r + l) as u8));
                        let x = g.var(rl, symbols);
                        d = g.add_signed(d, x, e);
                    }
                }
                seeds.push((v, d));
            }
        }
        return seeds;
    }
    if let Some(v) = symbols.intern_lookup(Var::Q(j as u16)) {
        seeds.push((v, g.constant(1.0)));
    }
    for v in 0..symbols.len() as VarId {
        let Some((a, sine)) = symbols.trig_of(v) else {
            continue;
        };
        let Some(&(_, coef)) = symbols.angle(a).terms.iter().find(|t| t.0 as usize == j) else {
            continue;
        };
        // d sin(x) = cos(x) dx, d cos(x) = -sin(x) dx
        let other = symbols.intern(if sine { Var::Cos(a) } else { Var::Sin(a) });
        let o = g.var(other, symbols);
        let k = g.constant(if sine { coef } else { -coef });
        seeds.push((v, g.mul(k, o)));
    }
    seeds
}

/// How dP is accumulated from a graph of P.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Forward mode: a sweep per q_j (along its seeds) and per q'_j, each giving column j of its half.
    Forward,
    /// Reverse mode: one adjoint sweep per P_i, giving row i of both halves (the cheaper where P_i's
    /// adjoints share more than the columns' tangents do: the longer arms and the trees).
    Reverse,
    /// Vertex elimination in the Markowitz order, its ties broken as given (`recursion::jacobian`).
    Elimination(Tie),
}

/// dP/dq and dP/dq' of the graph `(g, p)` of P: 2 n^2 entries, the first n^2 [i*n + j] = dP_i/dq_j, then
/// [n^2 + i*n + j] = dP_i/dq'_j, refactored.
fn derivatives_of(
    g: &Graph,
    p: &[NodeId],
    symbols: &mut Symbols,
    n: usize,
    floating: bool,
    mode: Mode,
) -> Form {
    let (mut g, p) = g.specialise(p, symbols, |_| None);
    let zero = g.constant(0.0);
    let mut out = vec![zero; 2 * n * n];
    // the directions: q_j along its seeds, then q'_j (none when P does not read it)
    let mut directions: Vec<Vec<(VarId, NodeId)>> = (0..n)
        .map(|j| position_seeds(&mut g, symbols, j, floating))
        .collect();
    for j in 0..n {
        let rate = symbols.intern_lookup(Var::Dq(j as u16));
        let one = g.constant(1.0);
        directions.push(rate.map(|v| (v, one)).into_iter().collect());
    }
    // entry of P_i by direction d: the half d / n, column d % n
    let at = |i: usize, d: usize| (d / n) * n * n + i * n + d % n;
    let class = deps::Q | deps::DQ;
    match mode {
        Mode::Forward => {
            for (d, seeds) in directions.iter().enumerate() {
                if seeds.is_empty() {
                    continue;
                }
                let moved = if d < n { deps::Q } else { deps::DQ };
                let t = g.derivative_seeded(&p, seeds, moved);
                for i in 0..n {
                    out[at(i, d)] = t[i];
                }
            }
        }
        Mode::Reverse => {
            for i in 0..n {
                let adj: crate::expr::fxhash::FxHashMap<VarId, NodeId> =
                    g.adjoints(p[i], class).into_iter().collect();
                for (d, seeds) in directions.iter().enumerate() {
                    // dP_i/dx = sum over the variables v that x moves of (dP_i/dv) (dv/dx)
                    let terms: Vec<NodeId> = seeds
                        .iter()
                        .filter_map(|&(v, s)| adj.get(&v).map(|&a| g.mul(a, s)))
                        .collect();
                    out[at(i, d)] = g.sum(&terms);
                }
            }
        }
        Mode::Elimination(tie) => {
            let rows = by_elimination(&mut g, &p, &directions, class, tie);
            for (i, row) in rows.iter().enumerate() {
                for (d, &e) in row.iter().enumerate() {
                    out[at(i, d)] = e;
                }
            }
        }
    }
    let (g, nodes) = g.specialise(&out, symbols, |_| None);
    crate::graph::opt::optimise(g, nodes, symbols)
}

/// The output's code from its candidates (built on the recursion or not, graph and entries): the cheapest
/// of each kind, the cheaper of the two chosen; with the index among `candidates` of the form chosen.
fn choose_indexed(
    out: Output,
    candidates: Vec<(bool, (Graph, Vec<NodeId>))>,
    symbols: &Symbols,
) -> (OutputCode, usize) {
    let mut best: [Option<(Form, OpCounts)>; 2] = [None, None];
    let mut index = [0; 2];
    for (at, (recursive, form)) in candidates.into_iter().enumerate() {
        let c = form.0.counts(&form.1, symbols);
        let slot = &mut best[usize::from(recursive)];
        if slot.as_ref().is_none_or(|(_, bc)| cheaper(c, *bc)) {
            *slot = Some((form, c));
            index[usize::from(recursive)] = at;
        }
    }
    let [closed, recursion] = best;
    let closed_wins = match (&closed, &recursion) {
        (Some((_, c)), Some((_, r))) => cheaper(*c, *r),
        (Some(_), None) => true,
        _ => false,
    };
    let (closed_counts, recursive_counts) = (
        closed.as_ref().map(|x| x.1),
        recursion.as_ref().map(|x| x.1),
    );
    let (chosen, (graph, nodes), kept) = if closed_wins {
        let c = closed.expect("closed candidate").0;
        (Choice::Closed, c, recursion.map(|r| r.0))
    } else {
        let r = recursion.expect("a candidate on the recursion").0;
        (Choice::Recursive, r, None)
    };
    let winner = index[usize::from(chosen == Choice::Recursive)];
    let code = OutputCode {
        output: out,
        chosen,
        closed: closed_counts,
        recursive: recursive_counts,
        graph,
        nodes,
        recursion: kept,
        mixed: None,
        in_base_parameters: false,
    };
    (code, winner)
}

/// The derivatives of P (`Output::DP`) from the model's P in its forms (a floating base's by its tangent:
/// translation and rotation in its own frame); None without P. Each form is differentiated in forward mode,
/// in reverse mode and, when its graph is small enough for the Markowitz order's scan, by elimination with
/// each way of breaking ties (which order wins differs from robot to robot); the analytic derivatives of the
/// recursion compete in each framing of each of `trees` (with whether it reads base parameters the model is
/// not in); the cheapest is kept.
pub fn derivatives_code(
    codes: &[OutputCode],
    trees: &[(&Tree, bool)],
    symbols: &mut Symbols,
    n: usize,
    floating: bool,
) -> Option<OutputCode> {
    let p = codes.iter().find(|c| c.output == Output::P)?;
    let mut candidates = Vec::new();
    for (recursive, g, nodes) in forms(p) {
        let mut modes = vec![Mode::Forward, Mode::Reverse];
        if g.len() <= crate::rules::limits::ELIMINATION_MAX_VERTICES {
            modes.extend([Tie::First, Tie::Last, Tie::Shallow].map(Mode::Elimination));
        }
        for mode in modes {
            let form = derivatives_of(&g, &nodes, symbols, n, floating, mode);
            candidates.push((recursive, form));
        }
    }
    let mut in_base = vec![p.in_base_parameters; candidates.len()];
    // the analytic derivatives of the recursion (`recursion::rnea_derivatives`) in each framing of each
    // tree (with whether it reads base parameters the model is not in)
    for (t, base) in trees {
        for robot in &t.robots {
            if let Some(form) = rnea_derivatives::build(robot, t.symbolic, t.base, symbols) {
                candidates.push((true, form));
                in_base.push(*base);
            }
        }
    }
    let (mut code, winner) = choose_indexed(Output::DP, candidates, symbols);
    code.in_base_parameters = in_base[winner];
    Some(code)
}

/// `H = L^T D L` in place (Featherstone's LTDL, from the last DOF to the first): `h[i][j]` (j <= i) becomes
/// L's entries below the diagonal and D on it. Returns 1 / D_k.
fn ltdl(g: &mut Graph, h: &mut [Vec<NodeId>]) -> Vec<NodeId> {
    let n = h.len();
    let one = g.constant(1.0);
    let mut inv = vec![one; n];
    for k in (0..n).rev() {
        inv[k] = g.div(one, h[k][k]);
        for i in (0..k).rev() {
            // zero for a DOF that is not an ancestor of k: the customisation drops the rest of the row
            let a = g.mul(h[k][i], inv[k]);
            for j in 0..=i {
                let t = g.mul(h[k][j], a);
                h[i][j] = g.sub(h[i][j], t);
            }
            h[k][i] = a;
        }
    }
    inv
}

/// x with L^T D L x = b, from `ltdl`'s factors.
fn ltdl_solve(g: &mut Graph, l: &[Vec<NodeId>], inv: &[NodeId], b: &[NodeId]) -> Vec<NodeId> {
    let n = b.len();
    let mut y = b.to_vec();
    for i in (0..n).rev() {
        for k in i + 1..n {
            let t = g.mul(l[k][i], y[k]);
            y[i] = g.sub(y[i], t);
        }
    }
    let mut x: Vec<NodeId> = (0..n).map(|i| g.mul(y[i], inv[i])).collect();
    for i in 0..n {
        for j in 0..i {
            let t = g.mul(l[i][j], x[j]);
            x[i] = g.sub(x[i], t);
        }
    }
    x
}

/// The forward dynamics `out` of a model without friction made that of the model with it: each tau_i read as
/// tau_i - f_i (the friction terms `friction`, a graph over the same symbols), every candidate paying the same.
fn minus_friction(g: &Graph, out: &[NodeId], friction: &Form, symbols: &mut Symbols) -> Form {
    let mut new = Graph::with_capacity(g.len() + friction.0.len());
    let f = friction
        .0
        .specialise_into(&mut new, &friction.1, symbols, |_| None);
    let effective: Vec<(VarId, NodeId)> = f
        .iter()
        .enumerate()
        .map(|(i, &fi)| {
            let v = symbols.intern(Var::Tau(i as u16));
            let t = new.var(v, symbols);
            (v, new.sub(t, fi))
        })
        .collect();
    let out = g.substitute_into(&mut new, out, symbols, |_, v| {
        effective.iter().find(|(t, _)| *t == v).map(|&(_, e)| e)
    });
    (new, out)
}

/// The forward dynamics on one graph holding H (n^2 entries, row-major) and h: q'' = H^-1 (tau - h), and for
/// a closed chain (J, bias J'q' given, tau read at the driven joints only) with the reactions sigma from
/// (J H^-1 J^T) sigma = -J'q' - J H^-1 (tau - h), q'' = H^-1 (tau - h + J^T sigma).
fn forward_on(
    g: &mut Graph,
    h_entries: &[NodeId],
    nle: &[NodeId],
    constraints: Option<(&[NodeId], &[NodeId], &[usize])>,
    symbols: &mut Symbols,
) -> Vec<NodeId> {
    let n = nle.len();
    let mut l: Vec<Vec<NodeId>> = (0..n)
        .map(|i| (0..=i).map(|j| h_entries[j * n + i]).collect())
        .collect();
    let inv = ltdl(g, &mut l);
    let rhs: Vec<NodeId> = (0..n)
        .map(|i| {
            let driven = constraints.is_none_or(|(_, _, active)| active.contains(&i));
            if driven {
                let v = symbols.intern(Var::Tau(i as u16));
                let t = g.var(v, symbols);
                g.sub(t, nle[i])
            } else {
                g.neg(nle[i])
            }
        })
        .collect();
    let u = ltdl_solve(g, &l, &inv, &rhs);
    let Some((jac, bias, _)) = constraints else {
        return u;
    };
    let m = bias.len();
    // W = H^-1 J^T, column by column; S = J W
    let w: Vec<Vec<NodeId>> = (0..m)
        .map(|r| ltdl_solve(g, &l, &inv, &jac[r * n..(r + 1) * n]))
        .collect();
    let dot = |g: &mut Graph, a: &[NodeId], b: &[NodeId]| -> NodeId {
        let mut acc = g.constant(0.0);
        for (&x, &y) in a.iter().zip(b) {
            let t = g.mul(x, y);
            acc = g.add(acc, t);
        }
        acc
    };
    let mut s: Vec<Vec<NodeId>> = (0..m)
        .map(|r| {
            (0..=r)
                .map(|c| dot(g, &jac[r * n..(r + 1) * n], &w[c]))
                .collect()
        })
        .collect();
    let sinv = ltdl(g, &mut s);
    let b: Vec<NodeId> = (0..m)
        .map(|r| {
            let ju = dot(g, &jac[r * n..(r + 1) * n], &u);
            let t = g.add(bias[r], ju);
            g.neg(t)
        })
        .collect();
    let sigma = ltdl_solve(g, &s, &sinv, &b);
    (0..n)
        .map(|i| {
            let mut x = u[i];
            for r in 0..m {
                let t = g.mul(w[r][i], sigma[r]);
                x = g.add(x, t);
            }
            x
        })
        .collect()
}

/// The forward dynamics (`Output::FD`) over every pair of forms of H and h (for a closed chain, with its
/// constraints), and for an open tree the articulated-body recursion (`recursion::aba`) in each framing of
/// `tree`, alone and on each form of h; None without H and h.
pub fn forward_dynamics_code(
    codes: &[OutputCode],
    closure: Option<&Closure>,
    tree: Option<&Tree>,
    friction: Option<&Form>,
    symbols: &mut Symbols,
) -> Option<OutputCode> {
    let h = codes.iter().find(|c| c.output == Output::H)?;
    let nle = codes.iter().find(|c| c.output == Output::Nle)?;
    let mut candidates = Vec::new();
    // h's forms, copied once for every form of H and every framing of the articulated-body recursion
    let nle_forms = forms(nle);
    for (h_rec, hg, hn) in forms(h) {
        for (n_rec, ng, nn) in &nle_forms {
            let mut g = Graph::new();
            let h_entries = hg.specialise_into(&mut g, &hn, symbols, |_| None);
            let nle_entries = ng.specialise_into(&mut g, nn, symbols, |_| None);
            let cons = closure.map(|c| {
                let jac = c
                    .graph
                    .specialise_into(&mut g, &c.jacobian, symbols, |_| None);
                let bias = c.graph.specialise_into(&mut g, &c.bias, symbols, |_| None);
                (jac, bias, c.active.clone())
            });
            let cons_ref = cons
                .as_ref()
                .map(|(j, b, a)| (j.as_slice(), b.as_slice(), a.as_slice()));
            let out = forward_on(&mut g, &h_entries, &nle_entries, cons_ref, symbols);
            let (g, out) = match friction {
                Some(f) => minus_friction(&g, &out, f, symbols),
                None => g.specialise(&out, symbols, |_| None),
            };
            let form = crate::graph::opt::optimise(g, out, symbols);
            let form =
                crate::graph::constant_sinking::onto_shared_factors(&form.0, &form.1, symbols)
                    .unwrap_or(form);
            candidates.push((h_rec && *n_rec, form));
        }
    }
    // whether each candidate reads base parameters (what the export's header says)
    let mut in_base = vec![h.in_base_parameters || nle.in_base_parameters; candidates.len()];
    // the articulated-body recursion is a recursion of its own (on h, h's form is the one it reads); its
    // forms differ by far more than refactoring changes them, so only the cheapest as built is refactored
    let mut articulated: Option<(bool, Form, bool, OpCounts)> = None;
    if let Some(t) = tree {
        for robot in &t.robots {
            let mut built = vec![(
                true,
                aba::build_cheaper(robot, t.symbolic, t.base, None, symbols),
                false,
            )];
            for (n_rec, ng, nn) in &nle_forms {
                let on_h = aba::build_cheaper(robot, t.symbolic, t.base, Some((ng, nn)), symbols);
                built.push((*n_rec, on_h, nle.in_base_parameters));
            }
            for (on_rec, form, base) in built {
                let Some(form) = form else { continue };
                let c = form.0.counts(&form.1, symbols);
                if articulated.as_ref().is_none_or(|a| cheaper(c, a.3)) {
                    articulated = Some((on_rec, form, base, c));
                }
            }
        }
    }
    if let Some((on_rec, (g, out), base, _)) = articulated {
        let (g, out) = match friction {
            Some(f) => minus_friction(&g, &out, f, symbols),
            None => (g, out),
        };
        let form = crate::graph::opt::optimise(g, out, symbols);
        let form = crate::graph::constant_sinking::onto_shared_factors(&form.0, &form.1, symbols)
            .unwrap_or(form);
        candidates.push((on_rec, form));
        in_base.push(base);
    }
    let (mut code, winner) = choose_indexed(Output::FD, candidates, symbols);
    code.in_base_parameters = in_base[winner];
    Some(code)
}
