//! Operation counts by the one rule of DESIGN.md: a multiplication or division is 1 mul, an addition or
//! subtraction 1 add, multiplying by +-1 and negation are free, x^k costs k-1 mul, sin and cos apart (each
//! distinct one once).

use crate::expr::{Poly, Symbols, VarId};
use serde::Serialize;
use std::collections::BTreeSet;

/// Size and cost of an expression or a group of them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    pub addends: usize,
    pub mul: usize,
    pub add: usize,
    pub trig: usize,
}

impl Counts {
    pub fn plus(self, o: Counts) -> Counts {
        Counts {
            addends: self.addends + o.addends,
            mul: self.mul + o.mul,
            add: self.add + o.add,
            trig: self.trig + o.trig,
        }
    }
}

/// Cost of evaluating a polynomial as written (sum of products), and its trig variables.
pub fn flat_counts(p: &Poly, symbols: &Symbols, trig: &mut BTreeSet<VarId>) -> Counts {
    let mut c = Counts {
        addends: p.len(),
        add: p.len().saturating_sub(1),
        ..Counts::default()
    };
    for (m, k) in &p.terms {
        let d = m.degree() as usize;
        let coef = usize::from(k.abs() != 1.0 && d > 0);
        c.mul += d.saturating_sub(1) + coef;
        for (v, _) in m.factors() {
            if symbols.trig_of(v).is_some() {
                trig.insert(v);
            }
        }
    }
    c
}

/// Flat cost of several polynomials together (trig variables counted once across them).
pub fn flat_total<'a>(polys: impl IntoIterator<Item = &'a Poly>, symbols: &Symbols) -> Counts {
    let mut trig = BTreeSet::new();
    let mut c = Counts::default();
    for p in polys {
        c = c.plus(flat_counts(p, symbols, &mut trig));
    }
    c.trig = trig.len();
    c
}

/// Flat cost of one polynomial.
pub fn flat(p: &Poly, symbols: &Symbols) -> Counts {
    flat_total([p], symbols)
}

/// The model's statistics as one JSON value (what `symdyn stats --json` prints and the page shows): phases,
/// the Newton-Euler graph, each output's forms and choice, and per expression whether it is developed and
/// why not.
pub fn report(m: &crate::Model) -> serde_json::Value {
    use crate::analytic::{self, ExprKind};
    use serde_json::json;
    let red = m.reduction.as_ref();
    let ne = m.graph.counts(&m.tau, &m.symbols);
    let developed: Vec<_> = m
        .expressions
        .iter()
        .map(|e| {
            json!({
                "name": e.name, "status": "developed",
                "developed": flat(&e.developed, &m.symbols),
                "reduced": e.reduced.as_ref().map(|p| flat(p, &m.symbols)),
            })
        })
        .collect();
    let undeveloped: Vec<_> = m
        .undeveloped
        .iter()
        .map(|u| {
            json!({
                "name": u.name, "status": "not developed", "reason": u.reason,
                "message": u.message, "size_at_least": u.size,
            })
        })
        .collect();
    // kinds nobody asked to develop (the C tensor of a big robot): counted, not listed
    let not_requested: Vec<_> = [ExprKind::P, ExprKind::H, ExprKind::C, ExprKind::HG]
        .into_iter()
        .filter_map(|k| {
            let total = analytic::count(k, m.dof());
            let seen = m.expressions.iter().filter(|e| e.kind == k).count()
                + m
                    .undeveloped
                    .iter()
                    .filter(|u| analytic::parse_name(&u.name, m.dof()).is_some_and(|p| p.0 == k))
                    .count();
            (seen < total).then(|| {
                json!({
                    "kind": k.prefix(), "count": total - seen,
                    "reason": if k == ExprKind::C && m.dof() > crate::develop::C_TENSOR_DOF {
                        format!(
                            "not requested: above {} DOF the C tensor is developed only when asked for \
                             (--develop C, --develop all or by name)",
                            crate::develop::C_TENSOR_DOF
                        )
                    } else {
                        "not requested (--develop default, all, an output or names)".to_string()
                    },
                })
            })
        })
        .collect();
    json!({
        "robot": m.robot.name,
        "dof": m.dof(),
        "dof_names": m.dof_names(),
        "symbolic": m.options.symbolic,
        "limits": m.limits(),
        "spent": m.spent,
        "phases": red.map(|r| &r.phases),
        "identities": red.map_or(0, |r| r.identities),
        "identical_expressions": red.map_or(0, |r| r.identical_expressions),
        "newton_euler": json!({"nodes": m.graph.op_nodes(&m.tau), "mul": ne.mul, "add": ne.add, "trig": ne.trig}),
        "dropped_addends": m.dropped_addends(),
        "approximations": m.tally.approximations,
        "outputs": m.outputs.iter().map(|o| json!({
            "output": o.output, "chosen": o.chosen, "closed": o.closed, "recursive": o.recursive,
        })).collect::<Vec<_>>(),
        "expressions": developed.into_iter().chain(undeveloped).collect::<Vec<_>>(),
        "not_requested": not_requested,
        "near_right_angles": m.robot.near_right_angles,
        "inertia_warnings": m.robot.inertia_warnings,
    })
}
