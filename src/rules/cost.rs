//! The counting rule, in one place: a multiplication or division is 1 mul, an addition or subtraction 1 add,
//! multiplying by +-1 and negation are free, x^k costs k-1 mul, sin and cos apart (each distinct one once);
//! and the one comparison of two forms by it (`cheaper`).

use serde::Serialize;

/// Cost of a computation (a graph, a function, a sum) by the counting rule: the one counts type.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct OpCounts {
    pub mul: usize,
    pub add: usize,
    pub trig: usize,
}

impl OpCounts {
    pub fn total(&self) -> usize {
        self.mul + self.add
    }

    pub fn plus(self, o: OpCounts) -> OpCounts {
        OpCounts {
            mul: self.mul + o.mul,
            add: self.add + o.add,
            trig: self.trig + o.trig,
        }
    }
}

/// Size and cost of an expression or a group of them: its addends and the cost of evaluating it (serialised
/// flat, `{addends, mul, add, trig}`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    pub addends: usize,
    #[serde(flatten)]
    pub ops: OpCounts,
}

impl Counts {
    pub fn plus(self, o: Counts) -> Counts {
        Counts {
            addends: self.addends + o.addends,
            ops: self.ops.plus(o.ops),
        }
    }
}

/// The one rule by which two forms are compared: mul + add, then mul (a multiplication costs more than an
/// addition); on a tie the first (closed, or the direct formulation) is kept.
pub fn cheaper(a: OpCounts, b: OpCounts) -> bool {
    (a.total(), a.mul) <= (b.total(), b.mul)
}
