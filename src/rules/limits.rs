//! Every bound on symdyn's rewriting loops, in one value (egg-style): full development (each expression under
//! `max_addends` and `max_work`, all developments of one model together under `total_work` and
//! `total_addends`, the memory bound), the identities (rounds, angle-table growth), phase 4 (memo size, Horner
//! depth) and an optional wall-clock deadline over all of them. The counted limits give the same result on
//! every machine and in wasm; the deadline is the one that depends on the machine, so there is none unless
//! asked for (`--deadline`, `deadlineMs`).

use serde::Serialize;

/// The addend budget of `Options::default()`.
pub const DEFAULT_BUDGET: usize = 500_000;

/// Limits of the rewriting loops of one model.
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
    /// Most alternations of the exact and the unequal-coefficient identity stages on one expression.
    pub max_rounds: usize,
    /// Most angles (joint and compound) the model's angle table may hold: an identity that would create an
    /// angle past it is not applied.
    pub max_angles: usize,
    /// Most normalised sub-sums phase 4 remembers (past it equal sub-sums still share nodes by hash-consing).
    pub max_memo: usize,
    /// Deepest nesting of the Horner rule (wasm has a small stack; deeper sums are built plainly).
    pub max_depth: usize,
    /// Wall-clock time one call (generate's developments, reduce, one expression's development) may spend
    /// developing and reducing, in ms; None: no deadline (the default).
    pub deadline_ms: Option<u64>,
    /// When this call's deadline passes (set when the call starts).
    #[serde(skip)]
    pub deadline: Option<Deadline>,
}

/// Term products allowed per addend of the budget (one product of two 500-addend sums is 250,000).
const WORK_PER_ADDEND: u64 = 64;
/// Expressions' worth of work one model may spend in all.
const TOTAL_WORK_FACTOR: u64 = 3;
/// Budgets' worth of addends one model may hold in all.
const TOTAL_ADDENDS_FACTOR: usize = 3;
/// Identity rounds: every rewrite removes factors, so the loop ends long before (egg-style bound anyway).
const MAX_ROUNDS: usize = 10_000;
/// Angles: 2^16, far beyond any robot's (the PUMA 560 creates a few dozen).
const MAX_ANGLES: usize = 1 << 16;
/// Memo entries of phase 4 (a memory bound).
const MAX_MEMO: usize = 1 << 20;
/// Reduced addends (all closed forms together) up to which phase 4 also tries its second order of the Horner
/// rule and refactors each output's closed form on its own (each costs about one more phase 4; above this the
/// closed forms are far dearer than the recursion anyway: the Panda arm's P is 56 times its recursion).
pub const MAX_ALTERNATIVE_ADDENDS: usize = 60_000;
/// Horner nesting (also the default of a factoring that has no `Limits`, `horner::Sum::max_depth`).
pub const MAX_DEPTH: usize = 256;

impl Default for Limits {
    fn default() -> Self {
        Limits::from_budget(DEFAULT_BUDGET)
    }
}

impl Limits {
    /// The limits that follow from a per-expression addend budget (`--max-addends`, `maxAddends`).
    pub fn from_budget(max_addends: usize) -> Limits {
        let max_work = (max_addends as u64).saturating_mul(WORK_PER_ADDEND);
        Limits {
            max_addends,
            max_work,
            total_work: max_work.saturating_mul(TOTAL_WORK_FACTOR),
            total_addends: max_addends.saturating_mul(TOTAL_ADDENDS_FACTOR),
            max_rounds: MAX_ROUNDS,
            max_angles: MAX_ANGLES,
            max_memo: MAX_MEMO,
            max_depth: MAX_DEPTH,
            deadline_ms: None,
            deadline: None,
        }
    }

    /// Whether the deadline (if any) has passed.
    pub fn past_deadline(&self) -> bool {
        self.deadline.is_some_and(|d| d.passed())
    }
}

/// The moment a call's time is up, on a monotonic clock in ms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Deadline {
    at_ms: u64,
}

impl Deadline {
    /// `ms` from now.
    pub fn after(ms: u64) -> Deadline {
        Deadline {
            at_ms: now_ms().saturating_add(ms),
        }
    }

    pub fn passed(&self) -> bool {
        now_ms() >= self.at_ms
    }
}

/// Milliseconds on a monotonic clock. `std::time::Instant::now()` panics on wasm32-unknown-unknown, so there
/// the clock is JavaScript's `Date.now()`.
#[cfg(all(target_family = "wasm", target_os = "unknown"))]
fn now_ms() -> u64 {
    js_sys::Date::now() as u64
}

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
fn now_ms() -> u64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_millis() as u64
}

/// Work spent and addends held so far by one model's developments (the shared part of the limits).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Spent {
    pub work: u64,
    pub addends: usize,
}

/// The C tensor (n^2 (n + 1) / 2 expressions) is developed without being asked for up to this many DOF.
pub const C_TENSOR_DOF: usize = 12;
