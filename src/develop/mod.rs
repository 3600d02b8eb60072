//! Phase 2 on demand: full development of the model expressions, each under the limits, lazily.
//!
//! The unit of work is one expression, developed from the Newton-Euler graph specialised to it: h_G,i is P_i at
//! q' = q'' = 0; H_ij is the coefficient of q''_j in P_i without gravity, with every other rate zero; C_ijk that
//! of q'_j q'_k with only q'_j and q'_k kept. Setting variables to constants commutes with developing, so these
//! are the same polynomials as the parts of the developed P_i. P_i is assembled from its parts when they all
//! exist, else developed itself. A small model whose every expression is wanted is developed in one pass that
//! shares intermediates across all P_i (then split by degree, as Racković's phase 2 does).
//!
//! A failure (size budget, work limit, degree, the model's bound) is recorded for that expression only; its
//! graph form stands in and the rest of the model is unaffected.

use crate::expr::analytic::{self, expr_name, ExprKind, Expression};
use crate::expr::{Poly, Var};
use crate::graph::{Graph, NodeId};
use crate::model::Model;
use crate::recursion::forms::Output;
use crate::rules::error::{Error, Result};
use crate::rules::limits::{
    Limits, COMPETITIVE_FACTOR, COMPETITIVE_MIN, COMPETITIVE_SHARE, COMPETITIVE_SHARE_WORK,
    COMPETITIVE_WORK, C_TENSOR_DOF,
};

fn kinds_of(o: Output) -> &'static [ExprKind] {
    match o {
        Output::P => &[ExprKind::P],
        Output::H => &[ExprKind::H],
        Output::HG => &[ExprKind::HG],
        Output::N | Output::C => &[ExprKind::C],
        Output::Nle => &[ExprKind::C, ExprKind::HG],
        Output::B => &[ExprKind::B],
        Output::Phi
        | Output::J
        | Output::Pc
        | Output::Y
        | Output::Yb
        | Output::Theta
        | Output::Ag
        | Output::FD => &[],
        Output::DP => &ExprKind::DERIVATIVES,
    }
}

/// Every (kind, index) of a kind, in the model's order.
fn keys(kind: ExprKind, n: usize, rows: usize) -> Vec<Vec<usize>> {
    match kind {
        ExprKind::B => (0..n)
            .flat_map(|i| (0..rows).map(move |r| vec![i, r]))
            .collect(),
        ExprKind::P | ExprKind::HG => (0..n).map(|i| vec![i]).collect(),
        ExprKind::H => (0..n)
            .flat_map(|i| (i..n).map(move |j| vec![i, j]))
            .collect(),
        ExprKind::C => (0..n)
            .flat_map(|i| (0..n).flat_map(move |j| (j..n).map(move |k| vec![i, j, k])))
            .collect(),
        ExprKind::DPDq | ExprKind::DPDdq => (0..n)
            .flat_map(|i| (0..n).map(move |j| vec![i, j]))
            .collect(),
    }
}

fn rank(kind: ExprKind) -> u8 {
    match kind {
        ExprKind::P => 0,
        ExprKind::H => 1,
        ExprKind::C => 2,
        ExprKind::HG => 3,
        ExprKind::B => 4,
        ExprKind::DPDq => 5,
        ExprKind::DPDdq => 6,
    }
}

/// The model's order of expressions: P, H, C, h_G, B, dP/dq, dP/dq', each by index.
pub fn order(kind: ExprKind, index: &[usize]) -> (u8, &[usize]) {
    (rank(kind), index)
}

fn reason(e: &Error) -> (&'static str, Option<usize>) {
    match e {
        Error::Budget { size, .. } => ("budget", Some(*size)),
        Error::WorkLimit { .. } => ("work", None),
        Error::Degree { .. } => ("degree", None),
        Error::Cancelled(_) => ("cancelled", None),
        Error::Deadline { .. } => ("deadline", None),
        _ => ("error", None),
    }
}

pub use crate::model::{NotDeveloped, Progress, Selection};

impl Model {
    /// Phase 2 in full, in one pass over the graph: every expression developed, or the limit it outgrew as the
    /// error (`develop_selection` develops what it can instead).
    pub fn develop(&mut self) -> Result<()> {
        if self.is_developed() {
            return Ok(());
        }
        self.timed(|m| m.develop_shared(&mut |_, _, _| true))
    }

    /// The (kind, index) pairs a selection names; an unknown name is an error.
    pub fn selected(&self, sel: &Selection) -> Result<Vec<(ExprKind, Vec<usize>)>> {
        let n = self.dof();
        let rows = self.closure.as_ref().map_or(0, |c| c.rows.len());
        let of_kinds = |kinds: &[ExprKind]| -> Vec<(ExprKind, Vec<usize>)> {
            ExprKind::ALL
                .into_iter()
                .chain(ExprKind::DERIVATIVES)
                .filter(|k| kinds.contains(k))
                .flat_map(|k| keys(k, n, rows).into_iter().map(move |ix| (k, ix)))
                .collect()
        };
        Ok(match sel {
            Selection::None => Vec::new(),
            Selection::All => of_kinds(&[
                ExprKind::P,
                ExprKind::H,
                ExprKind::C,
                ExprKind::HG,
                ExprKind::B,
            ]),
            // above C_TENSOR_DOF, P_i is about as large as the C row it contains: developed when asked for
            Selection::Default => {
                if n <= C_TENSOR_DOF {
                    of_kinds(&[
                        ExprKind::P,
                        ExprKind::H,
                        ExprKind::C,
                        ExprKind::HG,
                        ExprKind::B,
                    ])
                } else {
                    of_kinds(&[ExprKind::H, ExprKind::HG, ExprKind::B])
                }
            }
            Selection::Outputs(outs) => {
                let kinds: Vec<ExprKind> =
                    outs.iter().flat_map(|o| kinds_of(*o)).copied().collect();
                of_kinds(&kinds)
            }
            Selection::Names(names) => names
                .iter()
                .map(|name| {
                    analytic::parse_name(name, n)
                        .filter(|(k, ix)| *k != ExprKind::B || ix[1] < rows)
                        .ok_or_else(|| Error::UnknownExpression(name.clone()))
                })
                .collect::<Result<_>>()?,
        })
    }

    /// Index into `expressions` of a developed expression.
    pub fn developed_index(&self, kind: ExprKind, index: &[usize]) -> Option<usize> {
        self.expressions
            .binary_search_by(|e| order(e.kind, &e.index).cmp(&order(kind, index)))
            .ok()
    }

    /// Why an expression is not developed, when its development was tried.
    pub fn not_developed(&self, name: &str) -> Option<&NotDeveloped> {
        self.undeveloped.iter().find(|u| u.name == name)
    }

    fn insert(&mut self, e: Expression) {
        self.undeveloped.retain(|u| u.name != e.name);
        self.spent.addends += e.developed.len();
        match self
            .expressions
            .binary_search_by(|x| order(x.kind, &x.index).cmp(&order(e.kind, &e.index)))
        {
            Ok(i) => self.expressions[i] = e,
            Err(i) => self.expressions.insert(i, e),
        }
    }

    fn record(&mut self, name: String, e: &Error) {
        let (reason, size) = reason(e);
        self.undeveloped.retain(|u| u.name != name);
        self.undeveloped.push(NotDeveloped {
            name,
            reason,
            message: e.to_string(),
            size,
        });
    }

    /// Develop every expression of `sel` that is not developed yet, each under the limits; failures are
    /// recorded in `undeveloped` (an error is returned only for a selection naming no expression, or when
    /// `progress` cancels).
    pub fn develop_selection(&mut self, sel: &Selection, progress: Progress) -> Result<()> {
        self.timed(|m| m.develop_selection_untimed(sel, progress))
    }

    fn develop_selection_untimed(&mut self, sel: &Selection, progress: Progress) -> Result<()> {
        let mut want: Vec<(ExprKind, Vec<usize>)> = self
            .selected(sel)?
            .into_iter()
            .filter(|(k, ix)| self.developed_index(*k, ix).is_none())
            .collect();
        if want.is_empty() {
            return Ok(());
        }
        let n = self.dof();
        let everything = !want.iter().any(|(k, _)| ExprKind::DERIVATIVES.contains(k))
            && want.len()
                == [
                    ExprKind::P,
                    ExprKind::H,
                    ExprKind::C,
                    ExprKind::HG,
                    ExprKind::B,
                ]
                .iter()
                .map(|&k| self.count(k))
                .sum::<usize>();
        // under a deadline one by one, cheap first, so that the time runs out on the large ones only
        if everything && self.spent.work == 0 && self.deadline.is_none() {
            match self.develop_shared(progress) {
                Ok(()) if self.closure.is_none() => return Ok(()),
                Ok(()) => {
                    want.retain(|(k, ix)| self.developed_index(*k, ix).is_none());
                }
                Err(e @ Error::Cancelled(_)) => return Err(e),
                Err(_) => {} // one expression outgrew a limit: develop them one by one
            }
        }
        // cheap first (gravity, then inertia, Coriolis, then P; distal joints first), so a bound reached
        // leaves the large ones undeveloped
        crate::rules::sort::sort_by_key(&mut want, |(k, ix)| {
            let r = match k {
                ExprKind::HG | ExprKind::B => 0,
                ExprKind::H => 1,
                ExprKind::C => 2,
                ExprKind::P => 3,
                // read off P_i, developed first
                ExprKind::DPDq | ExprKind::DPDdq => 4,
            };
            (r, std::cmp::Reverse(ix.clone()))
        });
        let total = want.len();
        for (done, (kind, index)) in want.into_iter().enumerate() {
            let name = expr_name(kind, &index, n);
            if !progress(&name, done, total) {
                return Err(Error::Cancelled(name));
            }
            if self.developed_index(kind, &index).is_some() {
                continue; // came with a P row developed whole
            }
            if let Err(e) = self.develop_one(kind, &index, &mut |_, _, _| true) {
                if matches!(e, Error::Cancelled(_)) {
                    return Err(e);
                }
                self.record(name, &e);
            }
        }
        progress("", total, total);
        Ok(())
    }

    /// Develop the expressions of `outputs` whose closed forms could compete with the recursion (what export
    /// does by default): all of an output's expressions together under a budget of `COMPETITIVE_FACTOR` times
    /// the addends-equivalent of the recursion's operation count (a developed sum that large stays more
    /// expensive after reduction), each expression under `COMPETITIVE_SHARE` times its even share of it, the
    /// proximal ones first. An output is given up at its first failure or as
    /// soon as what it developed exceeds that budget (its closed form cannot win then), and what it developed
    /// is dropped, so that no later phase works on it.
    pub fn develop_competitive(&mut self, outputs: &[Output], progress: Progress) -> Result<()> {
        self.timed(|m| m.develop_competitive_untimed(outputs, progress))
    }

    fn develop_competitive_untimed(
        &mut self,
        outputs: &[Output],
        progress: Progress,
    ) -> Result<()> {
        let saved = self.options.max_addends;
        let r = self.develop_competitive_outputs(outputs, progress);
        self.options.max_addends = saved;
        self.work_cap = None;
        r
    }

    fn develop_competitive_outputs(
        &mut self,
        outputs: &[Output],
        progress: Progress,
    ) -> Result<()> {
        let saved = self.options.max_addends;
        // the rows of joints that move the most bodies are the largest: tried first, they fail fast
        let moved = self.robot.moved_bodies();
        for &out in outputs {
            let Some(rec) = self
                .outputs
                .iter()
                .find(|o| o.output == out)
                .and_then(|o| o.recursive)
            else {
                continue;
            };
            let start = crate::rules::limits::seconds();
            let budget = rec
                .total()
                .saturating_mul(COMPETITIVE_FACTOR)
                .max(COMPETITIVE_MIN);
            let mut want = self.selected(&Selection::Outputs(vec![out]))?;
            crate::rules::sort::sort_by_key(&mut want, |(_, ix)| std::cmp::Reverse(moved[ix[0]]));
            let total = want.len();
            // one expression may take a multiple of its even share of the budget, no more
            let one = budget
                .div_ceil(total.max(1))
                .saturating_mul(COMPETITIVE_SHARE);
            self.work_cap = Some(
                (budget as u64)
                    .saturating_mul(COMPETITIVE_WORK)
                    .min((one as u64).saturating_mul(COMPETITIVE_SHARE_WORK)),
            );
            let mut used = 0usize;
            let mut fresh = Vec::new();
            let mut given_up = false;
            for (done, (kind, index)) in want.into_iter().enumerate() {
                let name = expr_name(kind, &index, self.dof());
                if !progress(&name, done, total) {
                    return Err(Error::Cancelled(name));
                }
                if let Some(i) = self.developed_index(kind, &index) {
                    used += self.expressions[i].developed.len();
                    continue;
                }
                if used >= budget {
                    self.record(
                        name.clone(),
                        &Error::Budget {
                            expression: name,
                            size: used,
                            budget,
                        },
                    );
                    given_up = true;
                    break;
                }
                self.options.max_addends = saved.min(budget - used).min(one);
                if let Err(e) = self.develop_one(kind, &index, &mut |_, _, _| true) {
                    self.record(name, &e);
                    given_up = true;
                    break;
                }
                match self.developed_index(kind, &index) {
                    Some(i) => {
                        used += self.expressions[i].developed.len();
                        fresh.push((kind, index));
                    }
                    None => {
                        given_up = true; // the model's bound or the deadline
                        break;
                    }
                }
            }
            if given_up {
                self.expressions
                    .retain(|e| !fresh.iter().any(|(k, ix)| *k == e.kind && *ix == e.index));
            }
            self.add_seconds(out, crate::rules::limits::seconds() - start);
        }
        Ok(())
    }

    /// Time spent on an output's closed form (reported by `stats`).
    pub(crate) fn add_seconds(&mut self, out: Output, s: f64) {
        match self.seconds.iter_mut().find(|(o, _)| *o == out) {
            Some((_, t)) => *t += s,
            None => self.seconds.push((out, s)),
        }
    }

    /// Develop one expression by name (already developed: nothing to do), reporting node progress.
    pub fn develop_expression(&mut self, name: &str, progress: Progress) -> Result<&Expression> {
        let (kind, index) = analytic::parse_name(name, self.dof())
            .ok_or_else(|| Error::UnknownExpression(name.to_string()))?;
        if self.developed_index(kind, &index).is_none() {
            if let Err(e) = self.timed(|m| m.develop_one(kind, &index, progress)) {
                self.record(name.to_string(), &e);
                return Err(e);
            }
        }
        let i = self
            .developed_index(kind, &index)
            .ok_or_else(|| Error::UnknownExpression(name.to_string()))?;
        Ok(&self.expressions[i])
    }

    /// The limits left for one more development (the model's totals taken into account).
    fn remaining(&self, name: &str) -> Result<Limits> {
        let l = self.limits();
        if l.past_deadline() {
            return Err(Error::Deadline {
                expression: name.to_string(),
                ms: l.deadline_ms.unwrap_or(0),
            });
        }
        if self.spent.work >= l.total_work || self.spent.addends >= l.total_addends {
            return Err(Error::Argument(format!(
                "the model's development bound is reached ({} term products of {}, {} addends held of {}); \
                 the graph form stands in (raise --max-addends or the option maxAddends)",
                self.spent.work, l.total_work, self.spent.addends, l.total_addends
            )));
        }
        Ok(Limits {
            max_work: l
                .max_work
                .min(l.total_work - self.spent.work)
                .min(self.work_cap.unwrap_or(u64::MAX)),
            max_addends: l.max_addends.min(l.total_addends - self.spent.addends),
            ..l
        })
    }

    /// Every P_i developed in one pass over the graph (shared intermediates), then split by degree; what it
    /// dropped and approximated is the model's when it succeeds.
    pub(crate) fn develop_shared(&mut self, progress: Progress) -> Result<()> {
        let (r, tally) = crate::rules::numeric::tallied(|| self.develop_shared_untallied(progress));
        if r.is_ok() {
            self.tally = self.tally.plus(tally);
        }
        r
    }

    fn develop_shared_untallied(&mut self, progress: Progress) -> Result<()> {
        let limits = self.remaining("P")?;
        let labels: Vec<String> = (0..self.dof())
            .map(|i| expr_name(ExprKind::P, &[i], self.dof()))
            .collect();
        let (p, work) = self
            .graph
            .develop(&self.tau, &labels, &limits, &mut |d, t| progress("P", d, t))?;
        self.spent.work += work;
        for e in analytic::split(p, &self.symbols) {
            self.insert(e);
        }
        Ok(())
    }

    /// One expression developed (`develop_one_untallied`), its tally the model's when it succeeds.
    fn develop_one(&mut self, kind: ExprKind, index: &[usize], progress: Progress) -> Result<()> {
        let (r, tally) =
            crate::rules::numeric::tallied(|| self.develop_one_untallied(kind, index, progress));
        if r.is_ok() {
            self.tally = self.tally.plus(tally);
        }
        r
    }

    fn develop_one_untallied(
        &mut self,
        kind: ExprKind,
        index: &[usize],
        progress: Progress,
    ) -> Result<()> {
        let n = self.dof();
        let name = expr_name(kind, index, n);
        let limits = match self.remaining(&name) {
            Ok(l) => l,
            Err(e) => {
                self.undeveloped.retain(|u| u.name != name);
                self.undeveloped.push(NotDeveloped {
                    name,
                    reason: if matches!(e, Error::Deadline { .. }) {
                        "deadline"
                    } else {
                        "bound"
                    },
                    message: e.to_string(),
                    size: None,
                });
                return Ok(());
            }
        };
        if kind == ExprKind::P {
            if let Some(p) = self.assemble_p(index[0]) {
                self.insert(Expression {
                    name,
                    kind,
                    index: index.to_vec(),
                    developed: p,
                    reduced: None,
                });
                return Ok(());
            }
        }
        if kind == ExprKind::B {
            return self.develop_b(index, &name, &limits, progress);
        }
        if let Some(x) = index.get(1).and_then(|&j| kind.wrt(j)) {
            return self.develop_derivative(kind, index, x, &name, &limits, progress);
        }
        let i = index[0];
        let s = &self.symbols;
        // the graph of the expression: P_i with the rates that do not occur in it set to zero
        let (graph, out) = match kind {
            ExprKind::P => (None, self.tau[i]),
            ExprKind::HG => {
                let (g, o) = self.graph.specialise(&[self.tau[i]], s, |v| {
                    matches!(s.var(v), Var::Dq(_) | Var::Ddq(_)).then_some(0.0)
                });
                (Some(g), o[0])
            }
            ExprKind::H => {
                let j = index[1] as u16;
                let (g, o) =
                    self.graph_nog
                        .specialise(&[self.tau_nog[i]], s, |v| match *s.var(v) {
                            Var::Dq(_) => Some(0.0),
                            Var::Ddq(l) if l != j => Some(0.0),
                            _ => None,
                        });
                (Some(g), o[0])
            }
            ExprKind::B | ExprKind::DPDq | ExprKind::DPDdq => unreachable!("developed above"),
            ExprKind::C => {
                let (j, k) = (index[1] as u16, index[2] as u16);
                let (g, o) =
                    self.graph_nog
                        .specialise(&[self.tau_nog[i]], s, |v| match *s.var(v) {
                            Var::Ddq(_) => Some(0.0),
                            Var::Dq(l) if l != j && l != k => Some(0.0),
                            _ => None,
                        });
                (Some(g), o[0])
            }
        };
        let g: &Graph = graph.as_ref().unwrap_or(&self.graph);
        let (mut p, work) = develop_node(g, out, &name, &limits, progress)?;
        self.spent.work += work;
        if kind == ExprKind::P {
            // the row's parts come with it (its C row only where the C tensor is materialised)
            for e in analytic::split_row(i, p.pop().unwrap_or_default(), n, &self.symbols) {
                let wanted = e.kind != ExprKind::C || n <= C_TENSOR_DOF;
                if wanted && self.developed_index(e.kind, &e.index).is_none() {
                    self.insert(e);
                }
            }
            return Ok(());
        }
        let p = p.pop().unwrap_or_default();
        let developed = match kind {
            ExprKind::H => analytic::rate_part(&p, &self.symbols, Some(index[1]), &[]),
            ExprKind::C => {
                let dq: Vec<(usize, u32)> = if index[1] == index[2] {
                    vec![(index[1], 2)]
                } else {
                    vec![(index[1], 1), (index[2], 1)]
                };
                analytic::rate_part(&p, &self.symbols, None, &dq)
            }
            _ => p,
        };
        self.insert(Expression {
            name,
            kind,
            index: index.to_vec(),
            developed,
            reduced: None,
        });
        Ok(())
    }

    /// dP_i/dx (x = q_j or q'_j): the developed P_i (developed first when it is not) differentiated as a
    /// polynomial, so the entry is the derivative of the same expression the model lists, whatever graph
    /// computes dP in code; its size is under the budget like any development's. P_i past a limit leaves the
    /// entry not developed for the same reason.
    fn develop_derivative(
        &mut self,
        kind: ExprKind,
        index: &[usize],
        x: Var,
        name: &str,
        limits: &Limits,
        progress: Progress,
    ) -> Result<()> {
        if self.robot.floating.is_some() {
            return Err(Error::Argument(format!(
                "{name}: the derivative entries are developed for a fixed base (a floating base's orientation is no coordinate of the developed expressions); the output dP computes them as code"
            )));
        }
        let i = index[0];
        if self.developed_index(ExprKind::P, &[i]).is_none() {
            self.develop_one_untallied(ExprKind::P, &[i], progress)?;
        }
        let p_name = expr_name(ExprKind::P, &[i], self.dof());
        let Some(at) = self.developed_index(ExprKind::P, &[i]) else {
            // P_i met the model's bound or the deadline: recorded under its name, and so under this one
            let (reason, message) = self
                .not_developed(&p_name)
                .map(|u| (u.reason, u.message.clone()))
                .unwrap_or(("bound", format!("{p_name} is not developed")));
            self.undeveloped.retain(|u| u.name != name);
            self.undeveloped.push(NotDeveloped {
                name: name.to_string(),
                reason,
                message: format!(
                    "{p_name}, which it is the derivative of, is not developed: {message}"
                ),
                size: None,
            });
            return Ok(());
        };
        let p = self.expressions[at].developed.clone();
        // one term product per factor of each addend
        let work = p.factor_count() as u64;
        if work > limits.max_work {
            return Err(Error::WorkLimit {
                expression: name.to_string(),
                work,
                limit: limits.max_work,
            });
        }
        let developed =
            analytic::partial(&p, &mut self.symbols, x, limits.max_addends).map_err(|size| {
                Error::Budget {
                    expression: name.to_string(),
                    size,
                    budget: limits.max_addends,
                }
            })?;
        self.spent.work += work;
        self.insert(Expression {
            name: name.to_string(),
            kind,
            index: index.to_vec(),
            developed,
            reduced: None,
        });
        Ok(())
    }

    /// B_ir = -J_ri from the closure graph.
    fn develop_b(
        &mut self,
        index: &[usize],
        name: &str,
        limits: &Limits,
        progress: Progress,
    ) -> Result<()> {
        let c = self
            .closure
            .as_ref()
            .ok_or_else(|| Error::UnknownExpression(name.to_string()))?;
        let (i, r) = (index[0], index[1]);
        if r >= c.rows.len() {
            return Err(Error::UnknownExpression(name.to_string()));
        }
        let node = c.jacobian[r * self.dof() + i];
        let (mut p, work) = develop_node(&c.graph, node, name, limits, progress)?;
        self.spent.work += work;
        let developed = p.pop().unwrap_or_default().neg();
        self.insert(Expression {
            name: name.to_string(),
            kind: ExprKind::B,
            index: index.to_vec(),
            developed,
            reduced: None,
        });
        Ok(())
    }

    /// P_i = sum_j H_ij q''_j + sum_{j<=k} C_ijk q'_j q'_k + h_G,i from its developed parts, if they all exist.
    fn assemble_p(&mut self, i: usize) -> Option<Poly> {
        let n = self.dof();
        let mut parts: Vec<(Poly, Vec<Var>)> = Vec::new();
        for j in 0..n {
            let h = &self.expressions[self.developed_index(ExprKind::H, &[i.min(j), i.max(j)])?];
            parts.push((h.developed.clone(), vec![Var::Ddq(j as u16)]));
        }
        for j in 0..n {
            for k in j..n {
                let c = &self.expressions[self.developed_index(ExprKind::C, &[i, j, k])?];
                parts.push((
                    c.developed.clone(),
                    vec![Var::Dq(j as u16), Var::Dq(k as u16)],
                ));
            }
        }
        let g = &self.expressions[self.developed_index(ExprKind::HG, &[i])?];
        parts.push((g.developed.clone(), Vec::new()));
        let mut acc = Poly::zero();
        for (p, vars) in parts {
            if p.is_zero() {
                continue;
            }
            let mut factor = Poly::constant(1.0);
            for v in vars {
                factor = factor.mul(&Poly::var(self.symbols.intern(v)));
            }
            acc = acc.add(&p.mul(&factor));
        }
        Some(acc)
    }
}

/// Develop one node of a graph under the limits.
fn develop_node(
    g: &Graph,
    out: NodeId,
    name: &str,
    limits: &Limits,
    progress: Progress,
) -> Result<(Vec<Poly>, u64)> {
    g.develop(&[out], &[name.to_string()], limits, &mut |d, t| {
        progress(name, d, t)
    })
}
