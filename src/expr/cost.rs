//! The counting rule of `rules::cost` applied to polynomials as written (sums of products).

use crate::expr::{Poly, Symbols, VarId};
use crate::rules::cost::{Counts, OpCounts};
use std::collections::BTreeSet;

/// Cost of evaluating a polynomial as written (sum of products), and its trig variables.
pub fn flat_counts(p: &Poly, symbols: &Symbols, trig: &mut BTreeSet<VarId>) -> Counts {
    let mut c = Counts {
        addends: p.len(),
        ops: OpCounts {
            add: p.len().saturating_sub(1),
            ..OpCounts::default()
        },
    };
    for (m, k) in &p.terms {
        let d = m.degree() as usize;
        let coef = usize::from(k.abs() != 1.0 && d > 0);
        c.ops.mul += d.saturating_sub(1) + coef;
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
    c.ops.trig = trig.len();
    c
}

/// Flat cost of one polynomial.
pub fn flat(p: &Poly, symbols: &Symbols) -> Counts {
    flat_total([p], symbols)
}
