//! How an expression was reduced: phase 3 replayed with its sequence of identity applications (which two
//! addends were compared, which identity fired, the addends produced, those united with existing ones), each
//! addend as KaTeX-ready LaTeX. What the page's `#trace` and `symdyn trace` show.

use super::latex::{addends, LatexOptions};
use crate::expr::trig;
use crate::expr::{Mono, Poly};
use crate::model::Model;
use crate::rules::error::{Error, Result};
use serde::Serialize;
use std::collections::BTreeMap;

#[derive(Clone, Debug, Serialize)]
pub struct TraceStep {
    pub identity: &'static str,
    pub compared: [String; 2],
    /// The further addends a product-to-sum collapse took with the two compared (empty for the others).
    pub also: Vec<String>,
    pub produced: Vec<String>,
    /// Produced addends united with one already there (its coefficient after; `0` when they cancelled).
    pub united: Vec<String>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Trace {
    pub name: String,
    pub steps: Vec<TraceStep>,
    /// Applications of each identity.
    pub counts: BTreeMap<&'static str, usize>,
    pub developed_addends: usize,
    pub reduced_addends: usize,
    /// More steps than `trig::MAX_TRACE` were applied; the list holds the first ones (counts are complete).
    pub truncated: bool,
    pub identities: usize,
}

fn one(model: &Model, m: &Mono, k: f64) -> String {
    let p = Poly {
        terms: vec![(m.clone(), k)],
    };
    addends(model, &p, &LatexOptions::default())
        .pop()
        .unwrap_or_default()
}

/// The trace of expression `name` (developed first if needed, under the model's limits).
pub fn trace(model: &mut Model, name: &str) -> Result<Trace> {
    model.develop_expression(name, &mut |_, _, _| true)?;
    let e = model
        .expression(name)
        .ok_or_else(|| Error::UnknownExpression(name.to_string()))?;
    let developed = e.developed.clone();
    let limits = model.limits();
    let (reduced, stats, steps) = trig::eliminate_traced(&developed, &mut model.symbols, &limits);
    let mut counts: BTreeMap<&'static str, usize> = BTreeMap::new();
    let m: &Model = model;
    let steps: Vec<TraceStep> = steps
        .iter()
        .map(|s| {
            *counts.entry(s.identity).or_insert(0) += 1;
            TraceStep {
                identity: s.identity,
                compared: [
                    one(m, &s.pair[0].0, s.pair[0].1),
                    one(m, &s.pair[1].0, s.pair[1].1),
                ],
                also: s.also.iter().map(|(x, k)| one(m, x, *k)).collect(),
                produced: s.produced.iter().map(|(x, k)| one(m, x, *k)).collect(),
                united: s
                    .united
                    .iter()
                    .map(|(x, k)| {
                        if *k == 0.0 {
                            format!("{} \\to 0", one(m, x, 1.0))
                        } else {
                            one(m, x, *k)
                        }
                    })
                    .collect(),
            }
        })
        .collect();
    Ok(Trace {
        name: name.to_string(),
        truncated: stats.identities > steps.len(),
        identities: stats.identities,
        counts,
        developed_addends: developed.len(),
        reduced_addends: reduced.len(),
        steps,
    })
}
