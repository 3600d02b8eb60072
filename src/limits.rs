//! The bounds on full development, in one value: every expression is developed under `max_addends` (no
//! intermediate larger) and `max_work` (term products computed), and all developments of one model together
//! under `total_work` and `total_addends` (the memory bound). Work is counted, not timed, so a limit gives the
//! same result on every machine and in wasm (which has no clock).

use serde::Serialize;

/// Limits of phase 2 (full development).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Limits {
    /// Largest number of addends any developed expression or intermediate may reach.
    pub max_addends: usize,
    /// Most term products (addend times addend) the development of one expression may compute.
    pub max_work: u64,
    /// Most term products all developments of one model may compute together.
    pub total_work: u64,
    /// Most addends the developed expressions of one model may hold together.
    pub total_addends: usize,
}

/// Term products allowed per addend of the budget (one product of two 500-addend sums is 250,000).
const WORK_PER_ADDEND: u64 = 64;
/// Expressions' worth of work one model may spend in all.
const TOTAL_WORK_FACTOR: u64 = 3;
/// Budgets' worth of addends one model may hold in all.
const TOTAL_ADDENDS_FACTOR: usize = 3;

impl Limits {
    /// The limits that follow from a per-expression addend budget (`--max-addends`, `maxAddends`).
    pub fn from_budget(max_addends: usize) -> Limits {
        let max_work = (max_addends as u64).saturating_mul(WORK_PER_ADDEND);
        Limits {
            max_addends,
            max_work,
            total_work: max_work.saturating_mul(TOTAL_WORK_FACTOR),
            total_addends: max_addends.saturating_mul(TOTAL_ADDENDS_FACTOR),
        }
    }
}

/// Work spent and addends held so far by one model's developments (the shared part of the limits).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Spent {
    pub work: u64,
    pub addends: usize,
}
