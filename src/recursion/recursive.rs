//! The customised recursion of every output (what `generate` builds, linear in the number of bodies but for C):
//! h_G = P(q, 0, 0); H by the composite-rigid-body algorithm; n = P without gravity at q'' = 0; h = P(q, q', 0);
//! C = (1/2) dn/dq' (or, up to `C_TENSOR_DOF` DOF, by polarisation of n when that is cheaper). Each in the cheaper
//! of the recursion's two formulations, refactored by `graph_opt`.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::forms::{Choice, Output, OutputCode};
use crate::recursion::newton_euler;
use crate::robot::frames::Frames;
use crate::robot::{Body, Mat3, Robot};
use crate::rules::cost::cheaper;
use crate::rules::cost::OpCounts;
use crate::rules::limits::POLARISATION_REACH;
pub use crate::rules::limits::{BASE_COMPETE_BODIES, FRAME_SEARCH_BODIES};

/// What the recursions are built from.
pub struct Source<'a> {
    pub robot: &'a Robot,
    pub symbolic: bool,
    /// The base parameters the recursions read the inertial parameters through (None: the standard ones).
    pub base: Option<&'a BaseSubstitution>,
    pub symbols: &'a mut Symbols,
}

impl Source<'_> {
    fn dof(&self) -> usize {
        self.robot.dofs.len()
    }
}

/// A framing the frame search costed: its bodies and root turn, what was costed (P, H) and the cost.
type Costed = (Vec<Body>, Mat3, (bool, bool), usize);

/// The robot in the body frames asked for — the URDF's, symdyn's internal frames (their choices
/// searched for the cheapest P and H up to `FRAME_SEARCH_BODIES` bodies), or the cheaper of the two — and, for
/// `Frames::Auto` on a small tree, other framings whose recursions compete output by output
/// (`Model::recursive_forms`): joint-space outputs do not depend on the frames they are computed in.
pub fn framed(
    robot: Robot,
    frames_asked: Frames,
    symbolic: bool,
    internal_parameters: bool,
) -> (Robot, Vec<Robot>) {
    use crate::robot::frames;
    let keep = !internal_parameters;
    let small = robot.bodies.len() <= FRAME_SEARCH_BODIES;
    // trials that place every body alike (a centre of mass on a joint axis makes some choices equal) are
    // costed once; the rest of the robot is the same in every trial
    let costed: std::cell::RefCell<Vec<Costed>> = Default::default();
    let cost = |r: &Robot, p: bool, h: bool| {
        let known = costed
            .borrow()
            .iter()
            .find(|e| e.2 == (p, h) && e.1 == r.base_rot && e.0 == r.bodies)
            .map(|e| e.3);
        known.unwrap_or_else(|| {
            let c = frame_cost(r, symbolic, p, h);
            costed
                .borrow_mut()
                .push((r.bodies.clone(), r.base_rot, (p, h), c));
            c
        })
    };
    let search = |r: &Robot, p: bool, h: bool| {
        if small {
            frames::internal_cheapest(r, keep, |x| cost(x, p, h))
        } else {
            frames::internal(r, keep)
        }
    };
    match frames_asked {
        Frames::Urdf => (robot, Vec::new()),
        Frames::Internal => (search(&robot, true, true), Vec::new()),
        Frames::Auto => {
            let both = |r: &Robot| cost(r, true, true);
            // the parameters of other framings mean the same only when they are the URDF's
            if !small || !robot.loops.is_empty() || (symbolic && internal_parameters) {
                let own = search(&robot, true, true);
                return if both(&own) <= both(&robot) {
                    (own, Vec::new())
                } else {
                    (robot, Vec::new())
                };
            }
            // internal frames searched for P and for H, and the URDF's: the cheapest in P + H builds the
            // graph, the others compete output by output
            let mut all = vec![
                search(&robot, true, false),
                search(&robot, false, true),
                robot,
            ];
            let costs: Vec<usize> = all.iter().map(both).collect();
            let best = (0..all.len()).min_by_key(|&i| (costs[i], i)).unwrap_or(0);
            let main = all.swap_remove(best);
            (main, all)
        }
    }
}

/// What a choice of frames costs: mul + add of the recursions of P (direct formulation) and/or H.
pub fn frame_cost(robot: &Robot, symbolic: bool, with_p: bool, with_h: bool) -> usize {
    // a trial: what its graphs approximate is not the model's
    crate::rules::numeric::tallied(|| frame_cost_untallied(robot, symbolic, with_p, with_h)).0
}

fn frame_cost_untallied(robot: &Robot, symbolic: bool, with_p: bool, with_h: bool) -> usize {
    let mut s = Symbols::default();
    let mut total = 0;
    if with_p {
        let ne = newton_euler::build(robot, symbolic, true, None, &mut s);
        total += ne.graph.counts(&ne.tau, &s).total();
    }
    if with_h {
        // the plain CRBA (R J R^T): costed with the plane turn too, the search picks frames no cheaper in the
        // end on any measured robot, for two CRBA builds per trial (design notes)
        let (g, h) = crate::recursion::crba::build_with(robot, symbolic, false, None, &mut s);
        total += g
            .counts(&needed(Output::H, &h, robot.dofs.len()), &s)
            .total();
    }
    total
}

/// Nodes that must be computed (a symmetric matrix's upper triangle suffices).
pub fn needed(out: Output, nodes: &[NodeId], n: usize) -> Vec<NodeId> {
    if out == Output::H {
        (0..n * n)
            .filter(|x| x / n <= x % n)
            .map(|x| nodes[x])
            .collect()
    } else {
        nodes.to_vec()
    }
}

fn recursive_form(model: &mut Source, out: Output) -> Option<(Graph, Vec<NodeId>)> {
    let n = model.dof();
    match out {
        // the closure's outputs come from its own graph (`closure_codes`)
        Output::B
        | Output::Phi
        | Output::J
        | Output::Pc
        | Output::Y
        | Output::Yb
        | Output::Theta
        | Output::Ag
        | Output::DP
        | Output::FD => None,
        Output::P | Output::HG => {
            let rates_zero = out == Output::HG;
            let (mut g, mut tau) = best_recursion(model, true, move |v: &Var| {
                rates_zero && matches!(v, Var::Dq(_) | Var::Ddq(_))
            });
            if out == Output::P {
                let mut values = Vec::new();
                crate::recursion::joint_terms::add(
                    &mut g,
                    model.symbols,
                    &mut tau,
                    model.robot,
                    model.symbolic,
                    model.base,
                    &mut values,
                );
            }
            Some((g, tau))
        }
        Output::H => {
            let (mut g, mut h) = crate::recursion::crba::build(
                model.robot,
                model.symbolic,
                model.base,
                model.symbols,
            );
            let mut values = Vec::new();
            crate::recursion::joint_terms::add_armature(
                &mut g,
                model.symbols,
                &mut h,
                model.robot,
                model.symbolic,
                model.base,
                &mut values,
            );
            Some((g, h))
        }
        Output::N | Output::Nle => {
            // P at q'' = 0, without gravity (n) or with it (n + h_G)
            Some(best_recursion(model, out == Output::Nle, |v: &Var| {
                matches!(v, Var::Ddq(_))
            }))
        }
        Output::C if n > crate::rules::limits::C_TENSOR_DOF => None,
        Output::C => {
            // Christoffel symbols by polarisation of n(q') = P without gravity at q'' = 0:
            // c_ijk = (n(e_j + e_k) - n(e_j) - n(e_k)) / 2, C_ij = sum_k c_ijk q'_k
            let ne = newton_euler::build(
                model.robot,
                model.symbolic,
                false,
                model.base,
                model.symbols,
            );
            let s = model.symbols.clone();
            let mut g = Graph::new();
            let at = |g: &mut Graph, j: usize, k: usize| {
                ne.graph
                    .specialise_into(g, &ne.tau, &s, |v| match *s.var(v) {
                        Var::Ddq(_) => Some(0.0),
                        Var::Dq(l) => Some(if l as usize == j || l as usize == k {
                            1.0
                        } else {
                            0.0
                        }),
                        _ => None,
                    })
            };
            let diag: Vec<Vec<NodeId>> = (0..n).map(|j| at(&mut g, j, j)).collect();
            let half = g.constant(0.5);
            let zero = g.constant(0.0);
            let mut c = vec![zero; n * n];
            for j in 0..n {
                for k in j..n {
                    let gamma: Vec<NodeId> = if j == k {
                        diag[j].clone()
                    } else {
                        let both = at(&mut g, j, k);
                        (0..n)
                            .map(|i| {
                                let d = g.sub(both[i], diag[j][i]);
                                let d = g.sub(d, diag[k][i]);
                                g.mul(half, d)
                            })
                            .collect()
                    };
                    for i in 0..n {
                        let dqk = g.var(s.intern_lookup(Var::Dq(k as u16))?, &s);
                        let t = g.mul(gamma[i], dqk);
                        c[i * n + j] = g.add(c[i * n + j], t);
                        if j != k {
                            let dqj = g.var(s.intern_lookup(Var::Dq(j as u16))?, &s);
                            let t = g.mul(gamma[i], dqj);
                            c[i * n + k] = g.add(c[i * n + k], t);
                        }
                    }
                }
            }
            Some((g, c))
        }
    }
}

/// The recursion (with or without gravity, the variables `zero` set to 0) in the cheapest of its
/// formulations (`newton_euler::Formulation::ALL`; the first wins ties).
fn best_recursion(
    model: &mut Source,
    gravity: bool,
    zero: impl Fn(&Var) -> bool,
) -> (Graph, Vec<NodeId>) {
    let mut best: Option<((Graph, Vec<NodeId>), OpCounts)> = None;
    for form in newton_euler::Formulation::ALL {
        let ne = newton_euler::build_variant(
            model.robot,
            model.symbolic,
            gravity,
            form,
            &zero,
            model.base,
            model.symbols,
        );
        let s = &*model.symbols;
        let g = ne
            .graph
            .specialise(&ne.tau, s, |v| zero(s.var(v)).then_some(0.0));
        let c = g.0.counts(&g.1, s);
        if best.as_ref().is_none_or(|(_, bc)| !cheaper(*bc, c)) {
            best = Some((g, c));
        }
    }
    best.expect("at least one formulation").0
}

/// C = (1/2) dn/dq' from the graph of n (n is quadratic in q', so C q' = n and C_ij = sum_k c_ijk q'_k with the
/// Christoffel symbols c_ijk): one forward derivative per q'_j, each touching only what depends on q'_j.
fn christoffel_by_derivative(
    model: &Source,
    n_graph: &(Graph, Vec<NodeId>),
) -> (Graph, Vec<NodeId>) {
    let n = model.dof();
    let s = &*model.symbols;
    let (mut g, nodes) = n_graph.clone();
    // each direction's derivative adds up to about the graph again
    g.reserve(g.len() * n);
    let half = g.constant(0.5);
    let mut c = vec![half; n * n];
    let part = g.reachable(&nodes);
    for j in 0..n {
        let Some(v) = s.intern_lookup(Var::Dq(j as u16)) else {
            continue;
        };
        let d = g.derivative_over(&part, &nodes, v, s);
        for i in 0..n {
            c[i * n + j] = g.mul(half, d[i]);
        }
    }
    (g, c)
}

/// Every output's customised recursion (what `generate` builds; linear in the number of bodies except C).
pub fn recursive_all(model: &mut Source) -> Vec<OutputCode> {
    recursive_all_memo(model, &mut crate::graph::opt::Memo::for_framings(1))
}

/// `recursive_all`, each output's graph refactored through `memo` (framings that build the same graph share it).
pub fn recursive_all_memo(
    model: &mut Source,
    memo: &mut crate::graph::opt::Memo,
) -> Vec<OutputCode> {
    let mut res: Vec<OutputCode> = Vec::new();
    for out in Output::ALL {
        let form = match out {
            Output::C => {
                let n_graph = res
                    .iter()
                    .find(|o| o.output == Output::N)
                    .map(|o| (o.graph.clone(), o.nodes.clone()))
                    .expect("n comes before C");
                let by_derivative = christoffel_by_derivative(model, &n_graph);
                let d = memo.optimise(by_derivative.0, by_derivative.1, &*model.symbols);
                let d_counts = d.0.counts(&d.1, &*model.symbols);
                // the polarisation is refactored only while refactoring could still make it the cheaper
                let within_reach = |g: &Graph, nodes: &[NodeId], s: &Symbols| {
                    g.counts(nodes, s).total()
                        <= d_counts.total().saturating_mul(POLARISATION_REACH)
                };
                match recursive_form(model, out)
                    .filter(|(g, nodes)| within_reach(g, nodes, &*model.symbols))
                    .map(|(g, nodes)| memo.optimise(g, nodes, &*model.symbols))
                {
                    Some(p) if !cheaper(d_counts, p.0.counts(&p.1, &*model.symbols)) => p,
                    _ => d,
                }
            }
            _ => {
                let (g, nodes) =
                    recursive_form(model, out).expect("every output but C has a recursion");
                memo.optimise(g, nodes, &*model.symbols)
            }
        };
        let counts = form
            .0
            .counts(&needed(out, &form.1, model.dof()), &*model.symbols);
        res.push(OutputCode {
            output: out,
            chosen: Choice::Recursive,
            closed: None,
            recursive: Some(counts),
            graph: form.0,
            nodes: form.1,
            recursion: None,
            mixed: None,
            in_base_parameters: false,
        });
    }
    res
}

/// The closure outputs of a closed chain, from its constraint graph: B = -J^T, phi, J (Pc is emitted from P
/// and J by the export).
pub fn closure_codes(
    c: &crate::recursion::closure::Closure,
    n: usize,
    symbols: &Symbols,
) -> Vec<OutputCode> {
    let m = c.rows.len();
    let mut g = c.graph.clone();
    let b: Vec<NodeId> = (0..n * m)
        .map(|x| g.neg(c.jacobian[(x % m) * n + x / m]))
        .collect();
    [
        (Output::B, b),
        (Output::Phi, c.residual.clone()),
        (Output::J, c.jacobian.clone()),
    ]
    .into_iter()
    .map(|(out, nodes)| recursive_code(out, &g, &nodes, symbols))
    .collect()
}

/// An output function in its recursive form: the part of `g` computing `nodes`, refactored by `graph_opt`.
pub fn recursive_code(out: Output, g: &Graph, nodes: &[NodeId], symbols: &Symbols) -> OutputCode {
    let (graph, nodes) = g.specialise(nodes, symbols, |_| None);
    let (graph, nodes) = crate::graph::opt::optimise(graph, nodes, symbols);
    let counts = graph.counts(&nodes, symbols);
    OutputCode {
        output: out,
        chosen: Choice::Recursive,
        closed: None,
        recursive: Some(counts),
        graph,
        nodes,
        recursion: None,
        mixed: None,
        in_base_parameters: false,
    }
}
