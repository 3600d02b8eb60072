//! The regressor's entries as expressions (issue 15, deliverable 1): each Y_ij = dP_i/dtheta_j fully developed
//! from the regressor graph and reduced by the trigonometric identities, like the model's own expressions, with
//! their counts (stats) and LaTeX. They are kept apart from `Model::expressions` (P, H, C, h_G, B): Y has 10 n^2
//! entries, is built only when identification is asked for, and its graph is identification's, not the
//! model's. Y_b's entries (dP_i/dtheta_b) are developed from its own graph for their totals: with the rules in
//! turned internal frames its columns are combinations of Y's.

use crate::expr::{Poly, Symbols};
use crate::identify::Identification;
use crate::model::stats::{self, Counts};
use crate::model::Model;
use crate::rules::error::Result;
use serde::Serialize;

/// Above this many DOF the entries are not developed (as for the C tensor, `rules::limits::C_TENSOR_DOF`).
pub const MAX_DOF: usize = crate::rules::limits::C_TENSOR_DOF;

/// One non-zero entry of Y.
#[derive(Clone, Debug)]
pub struct Entry {
    /// `Y2_ZZ3`: row (DOF, from 1) and standard parameter.
    pub name: String,
    pub row: usize,
    /// Index of the standard parameter (the column).
    pub param: usize,
    /// Whether a base parameter is named after the column's parameter (with the rank alone: the column is one
    /// of Y_b's).
    pub base: bool,
    pub developed: Poly,
    pub reduced: Poly,
}

/// The developed and reduced entries of Y, over symbols that extend the model's with the compound angles the
/// identities introduced.
#[derive(Clone, Debug)]
pub struct RegressorExpressions {
    pub symbols: Symbols,
    pub entries: Vec<Entry>,
    /// Entries identically zero after development.
    pub zero: usize,
    /// The non-zero entries of Y_b (dP/dtheta_b), developed and reduced, for its totals: with the rules in
    /// turned internal frames its columns are combinations of Y's, not columns of it.
    pub base_entries: Vec<(Poly, Poly)>,
    /// Why the entries were not developed (too many DOF, or a limit), when they were not.
    pub not_developed: Option<String>,
}

/// Totals and per-entry counts (what `stats --base-params --json` reports under `regressor`).
#[derive(Clone, Debug, Serialize)]
pub struct RegressorStats {
    pub entries: usize,
    pub non_zero: usize,
    pub developed: Counts,
    pub reduced: Counts,
    /// The same over the columns of Y_b.
    pub base_developed: Counts,
    pub base_reduced: Counts,
    pub not_developed: Option<String>,
    pub per_entry: Vec<EntryStats>,
}

#[derive(Clone, Debug, Serialize)]
pub struct EntryStats {
    pub name: String,
    pub base: bool,
    pub developed: Counts,
    pub reduced: Counts,
}

/// Develop (under the model's limits, all entries in one shared pass) and reduce every entry of Y.
pub fn develop(model: &Model, id: &Identification) -> Result<RegressorExpressions> {
    let n = model.dof();
    let np = id.params.len();
    let mut out = RegressorExpressions {
        symbols: model.symbols.clone(),
        entries: Vec::new(),
        zero: 0,
        base_entries: Vec::new(),
        not_developed: None,
    };
    if n > MAX_DOF {
        out.not_developed = Some(format!(
            "the regressor's {} entries are developed up to {MAX_DOF} DOF; this robot has {n}",
            n * np
        ));
        return Ok(out);
    }
    let kept: Vec<bool> = (0..np)
        .map(|j| id.base.iter().any(|b| b.keeps == j))
        .collect();
    let code = &id.regressor;
    let labels: Vec<String> = (0..n * np)
        .map(|x| format!("Y{}_{}", x / np + 1, id.params[x % np]))
        .collect();
    let limits = model.limits();
    let polys = match code
        .graph
        .develop(&code.nodes, &labels, &limits, &mut |_, _| true)
    {
        Ok((p, _work)) => p,
        Err(e) => {
            out.not_developed = Some(e.to_string());
            return Ok(out);
        }
    };
    let nb = id.base.len();
    let base_labels: Vec<String> = (0..n * nb)
        .map(|x| format!("Yb{}_{}", x / nb + 1, id.base[x % nb].name))
        .collect();
    let base_code = &id.base_regressor;
    match base_code
        .graph
        .develop(&base_code.nodes, &base_labels, &limits, &mut |_, _| true)
    {
        Ok((p, _work)) => {
            for p in p.into_iter().filter(|p| !p.is_zero()) {
                let (reduced, _) = crate::expr::trig::eliminate(&p, &mut out.symbols, &limits);
                out.base_entries.push((p, reduced));
            }
        }
        Err(e) => {
            out.not_developed = Some(e.to_string());
            return Ok(out);
        }
    }
    for (x, p) in polys.into_iter().enumerate() {
        if p.is_zero() {
            out.zero += 1;
            continue;
        }
        let (reduced, _) = crate::expr::trig::eliminate(&p, &mut out.symbols, &limits);
        out.entries.push(Entry {
            name: labels[x].clone(),
            row: x / np,
            param: x % np,
            base: kept[x % np],
            developed: p,
            reduced,
        });
    }
    Ok(out)
}

impl RegressorExpressions {
    pub fn stats(&self, id: &Identification, dof: usize) -> RegressorStats {
        let s = &self.symbols;
        let total = |reduced: bool| {
            stats::flat_total(
                self.entries
                    .iter()
                    .map(|e| if reduced { &e.reduced } else { &e.developed }),
                s,
            )
        };
        let base_total = |reduced: bool| {
            stats::flat_total(
                self.base_entries
                    .iter()
                    .map(|(d, r)| if reduced { r } else { d }),
                s,
            )
        };
        RegressorStats {
            entries: dof * id.params.len(),
            non_zero: self.entries.len(),
            developed: total(false),
            reduced: total(true),
            base_developed: base_total(false),
            base_reduced: base_total(true),
            not_developed: self.not_developed.clone(),
            per_entry: self
                .entries
                .iter()
                .map(|e| EntryStats {
                    name: e.name.clone(),
                    base: e.base,
                    developed: stats::flat(&e.developed, s),
                    reduced: stats::flat(&e.reduced, s),
                })
                .collect(),
        }
    }
}
