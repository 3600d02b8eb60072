//! Every bound on symdyn's rewriting loops, in one value (egg-style): full development (each expression under
//! `max_addends` and `max_work`, all developments of one model together under `total_work` and
//! `total_addends`, the memory bound), the identities (rounds, angle-table growth), phase 4 (memo size, Horner
//! depth) and an optional wall-clock deadline over all of them; then, as named constants, the bounds of the
//! library's other loops and searches (graph rebuilding, reductions, closed chains, identification). The
//! counted limits give the same result on every machine and in wasm; the deadline is the one that depends on
//! the machine, so there is none unless asked for (`--deadline`, `deadlineMs`).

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

/// Rounds of common-factor rebuilding of a calculating graph (`graph::opt`); the loop also stops as soon as a
/// round is not cheaper, which is what usually ends it (`graph::opt::Stop`).
pub const OPT_ROUNDS: usize = 4;
/// A rewriting round of `graph::opt` on a graph of more than `OPT_LARGE_NODES` nodes that saves less than one
/// operation in `OPT_MIN_SAVING` is its last.
pub const OPT_MIN_SAVING: usize = 200;
pub const OPT_LARGE_NODES: usize = 20_000;
/// Deepest graph (levels) that rebuilding accepts: it recurses along paths and wasm has a small stack. It is
/// above `MAX_DEPTH` because a graph level is one operation, a Horner level several.
pub const OPT_MAX_DEPTH: u32 = 400;

/// Levels a constant is taken down at most below one product (`graph::constant_sinking`): bounds the search.
pub const SINK_MAX_DEPTH: u32 = 24;
/// Nodes looked at below one product when finding the region a constant may be taken into: bounds the work
/// per product (a larger region is cut there, which only loses sinkings).
pub const SINK_MAX_REGION: usize = 512;

/// Random states the nodes of a graph are compared at (`graph::value_numbering`): enough that two different
/// polynomials agreeing at all of them is not to be expected.
pub const VALUE_POINTS: usize = 4;
/// Candidates of nearly the same first value looked at per node (more are not needed).
pub const VALUE_MAX_CANDIDATES: usize = 32;
/// Nodes of nearly the same first value passed over per node, candidates or not (a bound on the work where
/// many nodes share a value).
pub const VALUE_MAX_SCAN: usize = 1024;

/// Addend budget of the symbolic test whether a loop's constraint entry vanishes (`recursion::closure`):
/// small, since over it the test is numerical at random states instead.
pub const VANISH_BUDGET: usize = 20_000;
/// Random states of that numerical test.
pub const VANISH_STATES: usize = 6;

/// Newton iterations allowed for the closure of a closed chain at a state: it converges quadratically from a
/// nearby q, so more would only follow a q that does not close.
pub const MAX_NEWTON: usize = 50;
/// Halvings of a Newton step of the loops' closure that does not lower the residual (past them the last is
/// taken).
pub const MAX_STEP_HALVINGS: usize = 8;

/// Budget of a competing closed form, per operation of the recursion it competes with (`develop`).
pub const COMPETITIVE_FACTOR: usize = 16;
/// The smallest such budget (addends).
pub const COMPETITIVE_MIN: usize = 2000;
/// Term products per addend of that budget (a competing form that needs more work is far from winning).
pub const COMPETITIVE_WORK: u64 = 4;
/// Largest developed size of one expression of a competing closed form, in multiples of its even share of the
/// output's budget: the closed forms that win stay well within it, and on a large tree the first (largest)
/// expression would otherwise fill the whole budget before the form is given up (docs/benchmarks.md).
pub const COMPETITIVE_SHARE: usize = 16;
/// Term products of one such expression per addend it may reach.
pub const COMPETITIVE_SHARE_WORK: u64 = 64;

/// Most steps a trace of the identities keeps (the elimination goes on; the trace says it was cut).
pub const MAX_TRACE: usize = 20_000;
/// Addends the identities look at between two looks at the clock (the deadline is checked this often).
pub const DEADLINE_EVERY: usize = 1024;
/// Rounds of product-to-sum collapse (`expr::fourier`) between fixed points of the pairwise identities.
pub const COLLAPSE_ROUNDS: usize = 2;
/// Term products between two progress ticks of a long multiplication (where the work bounds and the
/// deadline are looked at).
pub const PROGRESS_TICK: u64 = 1 << 17;

/// Pairs of parts the base parameters' definitions take out at most (`expr::base_sums`): far more than any
/// robot's definitions need.
pub const BASE_SUM_ROUNDS: usize = 256;
/// Most product-to-sum terms of one addend (2^(k-1) for k trigonometric factors, `expr::fourier`).
pub const FOURIER_MAX_TERMS: usize = 256;
/// Most joint sets the product-to-sum collapse tries on one expression (all joints always among them, last).
pub const FOURIER_MAX_SETS: usize = 32;

/// Above this many terms in an output the level-by-level elimination (`reduce::levels`) is not tried: its
/// cost grows with the basis times the coefficients.
pub const LEVELS_MAX_TERMS: usize = 10_000;
/// Builds the level-by-level elimination keeps for the output's choice, the cheapest by its own count (the
/// choice refactors each again and may order them otherwise).
pub const LEVELS_KEPT: usize = 2;
/// Basis rows kept at most per level (a bound on the elimination's work).
pub const LEVELS_MAX_BASIS: usize = 4000;
/// Largest |multiplier| of a joint in an angle that is expanded over single angles (`reduce::single_angles`;
/// cos 4q has 5 terms over s and c, higher multiples grow the expression more than they save).
pub const MAX_EXPANDED_MULTIPLE: f64 = 4.0;
/// Rounds of the greedy search of mixed forms (`reduce::mixed`; each tries every entry once).
pub const MIX_ROUNDS: usize = 4;
/// Counting shared pairs once costs the sum of the squares of the entries' lengths (`reduce::shared`): above
/// this no pairs are taken.
pub const SHARED_MAX_WORK: usize = 200_000;
/// Shared pairs taken out at most.
pub const SHARED_MAX_ROUNDS: usize = 4096;

/// Bodies up to which the internal frames' choices are searched for the cheapest (each try builds P and H).
pub const FRAME_SEARCH_BODIES: usize = 16;
/// Bodies up to which a numeric model's recursions in base parameters compete with its own (finding the
/// grouping costs regressors and a rank, and large robots' groupings are rarely exact enough to be used).
pub const BASE_COMPETE_BODIES: usize = 16;
/// Random states the regressor is stacked over for the rank (`identify`): many more than there are columns,
/// so columns independent as functions are independent over the stacked states.
pub const RANK_STATES: usize = 200;
/// The base-parameter substitution a numeric model's recursions compete through is found over fewer states:
/// this many stacked rows of the regressor per parameter column, between `COMPETE_MIN_STATES` and
/// `RANK_STATES` states.
pub const COMPETE_ROWS_PER_COLUMN: usize = 4;
/// The fewest states that substitution is found over.
pub const COMPETE_MIN_STATES: usize = 20;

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

/// Seconds on a monotonic clock (for reporting time spent; differences only).
pub fn seconds() -> f64 {
    now_micros() as f64 * 1e-6
}

fn now_ms() -> u64 {
    now_micros() / 1000
}

/// Microseconds on a monotonic clock. `std::time::Instant::now()` panics on wasm32-unknown-unknown, so there
/// the clock is JavaScript's `Date.now()`.
#[cfg(all(target_family = "wasm", target_os = "unknown"))]
fn now_micros() -> u64 {
    (js_sys::Date::now() * 1000.0) as u64
}

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
fn now_micros() -> u64 {
    use std::sync::OnceLock;
    use std::time::Instant;
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_micros() as u64
}

/// Work spent and addends held so far by one model's developments (the shared part of the limits).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Spent {
    pub work: u64,
    pub addends: usize,
}

/// The Christoffel symbols by polarisation compete with C = (1/2) dn/dq' only while their unrefactored graph is
/// at most this many times the derivative's refactored one: beyond, refactoring (`graph::opt`) would have to
/// save more than half of the polarisation's operations for it to win, more than it saved on any recursion
/// measured (docs/benchmarks.md); the refactoring is the polarisation's dearest step.
pub const POLARISATION_REACH: usize = 2;

/// A closed form's candidate graph (`reduce::outputs::choose_all`) is refactored on its own and its constants
/// sunk only while its part costs at most this percentage of the cheapest candidate's part: those two steps
/// saved at most 8 % of a part on the robots measured.
pub const CLOSED_CANDIDATE_REACH_PERCENT: usize = 125;

/// The C tensor (n^2 (n + 1) / 2 expressions) is developed without being asked for up to this many DOF.
pub const C_TENSOR_DOF: usize = 12;

/// dP by vertex elimination (`recursion::jacobian`) only from graphs of P of at most this many nodes: its
/// Markowitz order scans every vertex at each step, quadratic in the graph (the 6- and 7-DOF arms' P have 300
/// to 700 nodes and take milliseconds; the G1's 3,700 take a second, and elimination does not win there).
pub const ELIMINATION_MAX_VERTICES: usize = 1_500;

/// Deepest element nesting a URDF may have (real ones nest under 10 levels). The XML parsers recurse once per
/// level, so a deeper input could overflow the stack (wasm's is small); it is refused before parsing.
pub const MAX_XML_DEPTH: usize = 64;
/// Most XML elements a URDF may hold (the largest real ones hold a few thousand; a robot of `MAX_BODIES`
/// bodies with visuals, collisions and transmissions about 150,000). Bounds the parsers' time and memory.
pub const MAX_XML_ELEMENTS: usize = 250_000;
/// Most characters of one user value (a name, an attribute) an error message quotes; longer ones are cut.
pub const MAX_QUOTED_CHARS: usize = 80;
/// The longest stretch of a message outside quotes shown whole (a message's own words are far shorter; a
/// user value with a quote of its own can land there).
pub const MAX_UNQUOTED_CHARS: usize = 400;
/// Names a message lists (the DOFs of a robot, driven joints) before it says how many there are in all.
pub const MAX_LISTED_NAMES: usize = 12;

/// Largest URDF accepted (bytes): real robots are well under 1 MB; this keeps a hostile input from exhausting memory.
pub const MAX_URDF_BYTES: usize = 16 << 20;

/// Most moving joints accepted (DOF indices are 16-bit in the expression algebra).
pub const MAX_BODIES: usize = 4096;
