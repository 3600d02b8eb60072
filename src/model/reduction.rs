//! The result of phases 3 and 4 as the model keeps it (`crate::model::Model::reduction`), and the options
//! that asked for it.

use crate::graph::{Graph, NodeId};
use crate::model::Selection;
use crate::rules::cost::{Counts, OpCounts};
use serde::Serialize;

/// Which steps `reduce` runs (all by default), so a page can show before and after each.
#[derive(Clone, Debug, Serialize)]
pub struct ReduceOptions {
    /// Eliminate trigonometric identities. (Identical expressions and sub-sums are always computed once:
    /// the phase-4 graph shares equal nodes by construction, so there is no switch for it.)
    pub trig: bool,
    /// Which expressions to develop first (those not developed yet, each under the model's limits).
    pub develop: Selection,
}

impl Default for ReduceOptions {
    fn default() -> Self {
        ReduceOptions {
            trig: true,
            develop: Selection::Default,
        }
    }
}

/// Totals of one phase over all model expressions.
#[derive(Clone, Debug, Serialize)]
pub struct PhaseCounts {
    pub phase: &'static str,
    pub label: &'static str,
    pub counts: Counts,
}

/// An expression whose reduction a limit cut short (`trig::TrigStats::limited`): still right, less reduced.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Limited {
    pub name: String,
    /// "rounds", "angles" or "deadline".
    pub limit: &'static str,
}

#[derive(Clone, Debug, Serialize)]
pub struct Reduction {
    pub options: ReduceOptions,
    /// developed -> trig -> identical -> graph.
    pub phases: Vec<PhaseCounts>,
    /// Identities applied in all.
    pub identities: usize,
    /// Expressions equal (up to a constant factor) to an earlier one.
    pub identical_expressions: usize,
    /// Expressions whose identities stopped short of their fixed point, and the limit that stopped them.
    pub limited: Vec<Limited>,
    /// Phase 4: every reduced expression in one graph; `nodes[i]` computes expression i.
    pub graph: Graph,
    pub nodes: Vec<NodeId>,
    /// Cost of the Newton-Euler graph of P (phase 1) by the same rule.
    pub newton_euler: OpCounts,
}
