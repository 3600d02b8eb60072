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
