//! The model's summary: the size and cost of every form (graph, recursions, developed and reduced
//! expressions), what was approximated and what was not developed, by the counting rule of `rules::cost`.

pub use crate::expr::cost::{flat, flat_counts, flat_total};
use crate::model::reduction::{Limited, PhaseCounts};
use crate::model::Model;
use crate::recursion::forms::{Choice, Output};
use crate::robot::NearRightAngle;
pub use crate::rules::cost::{Counts, OpCounts};
use crate::rules::limits::{Limits, Spent};
use crate::rules::numeric::Approximations;
use serde::Serialize;

/// The Newton-Euler calculating graph of P (phase 1): operation nodes and their cost.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct GraphCounts {
    pub nodes: usize,
    #[serde(flatten)]
    pub ops: OpCounts,
}

/// One output function: the form export emits and the cost of both forms.
#[derive(Clone, Debug, Serialize)]
pub struct OutputStats {
    pub output: Output,
    pub chosen: Choice,
    /// Closed form's cost, when its expressions are developed.
    pub closed: Option<OpCounts>,
    pub recursive: Option<OpCounts>,
    /// The mixed form's cost, when it is chosen (some entries closed, the others recursive).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mixed: Option<OpCounts>,
    /// The recursion is the model's in base parameters (`OutputCode::in_base_parameters`).
    pub in_base_parameters: bool,
    /// Wall-clock seconds spent on its closed form (`Model::seconds`); the machine's, not a count.
    pub seconds: f64,
}

/// One model expression: developed (with its counts before and after reduction) or not, and why.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum ExprStats {
    Developed {
        name: String,
        status: &'static str,
        developed: Counts,
        reduced: Option<Counts>,
    },
    NotDeveloped {
        name: String,
        status: &'static str,
        reason: &'static str,
        message: String,
        size_at_least: Option<usize>,
    },
}

/// Expressions of a kind nobody asked to develop (the C tensor of a big robot): counted, not listed.
#[derive(Clone, Debug, Serialize)]
pub struct NotRequested {
    pub kind: &'static str,
    pub count: usize,
    pub reason: String,
}

/// The model's statistics, assembled once: what `symdyn stats` prints (as text, and as JSON with these field
/// names) and what the page's `stats()` returns (a camelCase view of the same value).
#[derive(Clone, Debug, Serialize)]
pub struct Stats {
    pub robot: String,
    pub dof: usize,
    pub dof_names: Vec<String>,
    /// "floating base (free-flyer root)" or "fixed base".
    pub base_model: &'static str,
    pub symbolic: bool,
    pub limits: Limits,
    pub spent: Spent,
    /// Totals over the developed expressions per phase (only "developed" before `reduce`).
    pub phases: Vec<PhaseCounts>,
    pub identities: usize,
    pub identical_expressions: usize,
    /// Expressions whose identities a limit cut short (`Reduction::limited`).
    pub reduction_limited: Vec<Limited>,
    pub newton_euler: GraphCounts,
    /// Addends that cancelled while developing (each once, where it cancelled).
    pub dropped_addends: usize,
    pub approximations: Approximations,
    pub outputs: Vec<OutputStats>,
    /// The developed expressions, then those whose development was tried and failed.
    pub expressions: Vec<ExprStats>,
    pub not_requested: Vec<NotRequested>,
    pub near_right_angles: Vec<NearRightAngle>,
    pub inertia_warnings: Vec<String>,
}

impl Stats {
    pub fn of(m: &Model) -> Stats {
        let red = m.reduction.as_ref();
        let developed = m.expressions.iter().map(|e| ExprStats::Developed {
            name: e.name.clone(),
            status: "developed",
            developed: flat(&e.developed, &m.symbols),
            reduced: e.reduced.as_ref().map(|p| flat(p, &m.symbols)),
        });
        let undeveloped = m.undeveloped.iter().map(|u| ExprStats::NotDeveloped {
            name: u.name.clone(),
            status: "not developed",
            reason: u.reason,
            message: u.message.clone(),
            size_at_least: u.size,
        });
        Stats {
            robot: m.robot.name.clone(),
            dof: m.dof(),
            dof_names: m.dof_names(),
            base_model: m.robot.base_model(),
            symbolic: m.options.symbolic,
            limits: m.limits(),
            spent: m.spent,
            phases: red.map(|r| r.phases.clone()).unwrap_or_else(|| {
                vec![PhaseCounts {
                    phase: "developed",
                    label: "fully developed",
                    counts: flat_total(m.expressions.iter().map(|e| &e.developed), &m.symbols),
                }]
            }),
            identities: red.map_or(0, |r| r.identities),
            identical_expressions: red.map_or(0, |r| r.identical_expressions),
            reduction_limited: red.map(|r| r.limited.clone()).unwrap_or_default(),
            newton_euler: GraphCounts {
                nodes: m.graph.op_nodes(&m.tau),
                ops: m.graph.counts(&m.tau, &m.symbols),
            },
            dropped_addends: m.dropped_addends(),
            approximations: m.tally.approximations,
            outputs: m
                .outputs
                .iter()
                .map(|o| OutputStats {
                    output: o.output,
                    chosen: o.chosen,
                    closed: o.closed,
                    recursive: o.recursive,
                    mixed: o.mixed.as_ref().map(|m| m.0),
                    in_base_parameters: o.in_base_parameters,
                    seconds: m
                        .seconds
                        .iter()
                        .filter(|(out, _)| *out == o.output)
                        .map(|(_, t)| t)
                        .sum(),
                })
                .collect(),
            expressions: developed.chain(undeveloped).collect(),
            not_requested: not_requested(m),
            near_right_angles: m.robot.near_right_angles.clone(),
            inertia_warnings: m.robot.inertia_warnings.clone(),
        }
    }
}

fn not_requested(m: &Model) -> Vec<NotRequested> {
    use crate::expr::analytic::{self, ExprKind};
    [ExprKind::P, ExprKind::H, ExprKind::C, ExprKind::HG]
        .into_iter()
        .filter_map(|k| {
            let total = analytic::count(k, m.dof());
            let seen = m.expressions.iter().filter(|e| e.kind == k).count()
                + m.undeveloped
                    .iter()
                    .filter(|u| analytic::parse_name(&u.name, m.dof()).is_some_and(|p| p.0 == k))
                    .count();
            (seen < total).then(|| NotRequested {
                kind: k.prefix(),
                count: total - seen,
                reason: if k == ExprKind::C && m.dof() > crate::rules::limits::C_TENSOR_DOF {
                    format!(
                        "not requested: above {} DOF the C tensor is developed only when asked for \
                         (--develop C, --develop all or by name)",
                        crate::rules::limits::C_TENSOR_DOF
                    )
                } else {
                    "not requested (--develop default, all, an output or names)".to_string()
                },
            })
        })
        .collect()
}

/// The model's statistics as one JSON value (what `symdyn stats --json` prints).
pub fn report(m: &Model) -> serde_json::Value {
    serde_json::to_value(Stats::of(m)).unwrap_or_default()
}
