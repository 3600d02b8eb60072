//! The joint-space terms of each DOF's force, outside the rigid-body recursion: motor (rotor) inertia and
//! friction, P_j += Ia_j q''_j + Fv_j q'_j + Fc_j sgn(q'_j) + Fo_j. Their parameters come after g in a symbolic
//! model (Ia1, Fv1, Fc1, Fo1, Ia2, ...); in a model in base parameters they are read through the substitution,
//! at the slots after the inertial ones (10 per body), so that a motor inertia grouped into a body's ZZ is zero.

use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::recursion::base_params::BaseSubstitution;
use crate::recursion::kinematics::{param, Builder};
use crate::robot::Robot;

/// Registers the joint parameters a symbolic model has (after g) and the rates they multiply, so that every
/// recursion built later over the same symbols finds them in the same place.
pub fn register(
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    symbols: &mut Symbols,
    values: &mut Vec<f64>,
) {
    let mut g = Graph::new();
    let mut tau = vec![g.constant(0.0); robot.dofs.len()];
    add(&mut g, symbols, &mut tau, robot, symbolic, base, values);
}

/// Adds each DOF's joint terms to `tau` (nodes of `g`). `symbolic`: their coefficients are parameters, else
/// the robot's values (or the base values).
pub fn add(
    g: &mut Graph,
    symbols: &mut Symbols,
    tau: &mut [NodeId],
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    values: &mut Vec<f64>,
) {
    add_terms(g, symbols, tau, robot, symbolic, base, values, Terms::All);
}

/// Adds each DOF's motor inertia to the diagonal of `h` (n x n nodes of `g`, row-major): the inertia matrix of
/// the model whose P has them.
pub fn add_armature(
    g: &mut Graph,
    symbols: &mut Symbols,
    h: &mut [NodeId],
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    values: &mut Vec<f64>,
) {
    add_terms(
        g,
        symbols,
        h,
        robot,
        symbolic,
        base,
        values,
        Terms::Armature,
    );
}

/// Which of the joint terms `add_terms` adds.
#[derive(Clone, Copy, PartialEq)]
enum Terms {
    /// every term, to each DOF's force
    All,
    /// the motor inertias, to H's diagonal
    Armature,
    /// the friction terms, to each DOF's force (what the forward dynamics subtracts from tau)
    Friction,
}

#[allow(clippy::too_many_arguments)]
fn add_terms(
    g: &mut Graph,
    symbols: &mut Symbols,
    out: &mut [NodeId],
    robot: &Robot,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    values: &mut Vec<f64>,
    which: Terms,
) {
    let params = robot.joint_params();
    let n = robot.dofs.len();
    if params.is_empty() {
        return;
    }
    let mut b = Builder {
        g: std::mem::take(g),
        s: symbols,
        base,
    };
    let first_slot = 10 * robot.bodies.len();
    for (t, p) in params.iter().enumerate() {
        // (name, value, factor) of what stands in this parameter's place; None: grouped into another one
        let own: Option<(String, f64, f64)> = match base {
            None => Some((p.name.clone(), p.value, 1.0)),
            Some(sub) => sub
                .slot
                .get(first_slot + t)
                .copied()
                .flatten()
                .map(|(j, f)| (sub.base[j].name.clone(), sub.values[j], f)),
        };
        let Some((name, value, f)) = own else {
            continue;
        };
        let wanted = match which {
            Terms::All => true,
            Terms::Armature => p.kind == 0,
            Terms::Friction => p.kind != 0,
        };
        if !wanted {
            continue;
        }
        let coef = match (symbolic, base.and_then(|s| Some((s, s.computed.clone()?)))) {
            (true, Some((sub, plan))) => {
                let j = sub.slot[first_slot + t].expect("checked above").0;
                let v = b.base_sum(sub, &plan, j, values);
                b.scale(f, v)
            }
            (true, None) => {
                let idx = param(b.s, values, name, value);
                let v = b.var(Var::Param(idx));
                b.scale(f, v)
            }
            (false, _) => b.c(f * value),
        };
        if which == Terms::Armature {
            let d = p.dof * n + p.dof;
            out[d] = b.g.add(out[d], coef);
            continue;
        }
        let dof = p.dof as u16;
        let rate = match p.kind {
            0 => Some(b.var(Var::Ddq(dof))),
            1 => Some(b.var(Var::Dq(dof))),
            2 => Some(b.var(Var::SgnDq(dof))),
            _ => None,
        };
        let term = match rate {
            Some(r) => b.g.mul(coef, r),
            None => coef,
        };
        out[p.dof] = b.g.add(out[p.dof], term);
    }
    *g = b.g;
}

/// The joint terms alone, as a graph: each DOF's force terms (`armature` false) or its motor inertia
/// (`armature` true), one node per DOF.
fn terms_graph(
    robot: &Robot,
    symbols: &mut Symbols,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    armature: bool,
) -> (Graph, Vec<NodeId>) {
    let n = robot.dofs.len();
    let mut g = Graph::new();
    let zero = g.constant(0.0);
    let mut vals = Vec::new();
    if armature {
        let mut h = vec![zero; n * n];
        add_armature(&mut g, symbols, &mut h, robot, symbolic, base, &mut vals);
        let diag = (0..n).map(|j| h[j * n + j]).collect();
        (g, diag)
    } else {
        let mut tau = vec![zero; n];
        add(&mut g, symbols, &mut tau, robot, symbolic, base, &mut vals);
        (g, tau)
    }
}

/// The friction terms alone (viscous, Coulomb, offset: every joint term but the motor inertia), one node per
/// DOF, as a graph over `symbols`; None when the robot has none. The forward dynamics subtracts them from tau.
pub fn friction(
    robot: &Robot,
    symbols: &mut Symbols,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
) -> Option<(Graph, Vec<NodeId>)> {
    if !robot.joint_params().iter().any(|p| p.kind != 0) {
        return None;
    }
    let mut g = Graph::new();
    let mut tau = vec![g.constant(0.0); robot.dofs.len()];
    let mut vals = Vec::new();
    add_terms(
        &mut g,
        symbols,
        &mut tau,
        robot,
        symbolic,
        base,
        &mut vals,
        Terms::Friction,
    );
    Some((g, tau))
}

/// The joint terms at a state, numerically (what the evaluation adds to the rigid-body P, and with `armature`
/// to the diagonal of H), from the model's variable values; None without joint terms, or when they would
/// need a variable the model's symbols do not have.
pub fn eval(
    robot: &Robot,
    symbols: &Symbols,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    values: &[f64],
    armature: bool,
) -> Option<Vec<f64>> {
    if robot.joint_terms.is_empty() {
        return None;
    }
    let mut s = symbols.clone();
    let (g, nodes) = terms_graph(robot, &mut s, symbolic, base, armature);
    // every variable is the model's own (`register` interned them when the model was built)
    if s.len() != symbols.len() || s.param_names.len() != symbols.param_names.len() {
        return None;
    }
    Some(g.eval(&nodes, values))
}

/// The joint terms as polynomials over the basic quantities (what a closed form of P, or with `armature` of
/// H's diagonal, adds to the rigid-body expressions), one per DOF; None without joint terms.
pub fn polys(
    robot: &Robot,
    symbols: &mut Symbols,
    symbolic: bool,
    base: Option<&BaseSubstitution>,
    armature: bool,
) -> Option<Vec<crate::expr::Poly>> {
    if robot.joint_terms.is_empty() {
        return None;
    }
    let (g, nodes) = terms_graph(robot, symbols, symbolic, base, armature);
    let labels: Vec<String> = (1..=nodes.len()).map(|j| format!("P{j}")).collect();
    // a sum of at most four products per DOF (or a base parameter's definition): far inside any limit
    g.develop(
        &nodes,
        &labels,
        &crate::rules::limits::Limits::default(),
        &mut |_, _| true,
    )
    .ok()
    .map(|(p, _)| p)
}
