//! Phase 3: trigonometric identities eliminated on a fully developed polynomial.
//!
//! For two addends k1 M f1 f2 and k2 M g1 g2 with the same remaining factors M:
//!   k M sin²x + k M cos²x            -> k M
//!   k M sin x cos y + k M cos x sin y  -> k M sin(x+y)     (k2 = -k1: sin(x-y))
//!   k M cos x cos y - k M sin x sin y  -> k M cos(x+y)     (k2 = +k1: cos(x-y))
//! Angles created this way are new variables, so the identities apply again to them. The partner of an addend
//! is found by building its monomial and looking it up (hashing), never by comparing all pairs. A first stage
//! applies only the exact forms (one addend disappears) to a fixed point; a second stage also rewrites pairs
//! whose coefficients differ (k1 s² + k2 c² = k2 + (k1-k2) s², and the sum/difference split), which keeps
//! the number of addends and removes two factors; then the first stage runs again. Every rewrite removes
//! factors, so the process ends. Iteration is over sorted monomials, so the result is deterministic.

use crate::expr::fxhash::FxHashMap;
use crate::expr::poly::CANCEL_TOL;
use crate::expr::symbols::Trig;
use crate::expr::{Mono, Poly, Symbols, VarId};
use crate::rules::limits::Limits;
use crate::rules::numeric::Rule;
use smallvec::SmallVec;
use std::collections::VecDeque;

pub use crate::rules::limits::MAX_TRACE;
use crate::rules::limits::{COLLAPSE_ROUNDS, DEADLINE_EVERY};
pub use crate::rules::numeric::COEF_EQ_TOL;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= COEF_EQ_TOL * a.abs().max(b.abs())
}

/// (x, y, plus, sine): sin or cos of x +- y.
type ComboKey = (u32, u32, bool, bool);

/// What an identity does to a pair: the two addends go, these come.
struct Rewrite {
    identity: &'static str,
    remove: [Mono; 2],
    add: Vec<(Mono, f64)>,
    /// Unequal coefficients it took as equal or opposite, or parts it dropped as negligible (`COEF_EQ_TOL`).
    equated: usize,
}

/// One identity application, for the trace of an elimination.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// Which identity: `sin^2 + cos^2 = 1`, `k1 sin^2 + k2 cos^2`, `sin(x+y)`, `sin(x-y)`, `cos(x+y)`,
    /// `cos(x-y)`, `sin sum/difference split`, `cos sum/difference split`, `sin^2 - 1 = -cos^2` (`UNIT_SIN`),
    /// `cos^2 - 1 = -sin^2` (`UNIT_COS`), `product to sum` (`COLLAPSE`).
    pub identity: &'static str,
    /// The two addends compared (and removed).
    pub pair: [(Mono, f64); 2],
    /// The addends the identity produced.
    pub produced: Vec<(Mono, f64)>,
    /// Produced addends united with one already present: (monomial, coefficient after; 0 when cancelled).
    pub united: Vec<(Mono, f64)>,
    /// The further addends a product-to-sum collapse took with the two of `pair` (empty for the others).
    pub also: Vec<(Mono, f64)>,
}

/// The name of a product-to-sum collapse in a trace.
pub const COLLAPSE: &str = "product to sum";
/// k M sin²x − k M = −k M cos²x in a trace.
pub const UNIT_SIN: &str = "sin^2 - 1 = -cos^2";
/// k M cos²x − k M = −k M sin²x in a trace.
pub const UNIT_COS: &str = "cos^2 - 1 = -sin^2";

impl Step {
    fn collapse(c: super::fourier::Collapse) -> Step {
        let mut taken = c.taken.into_iter();
        let first = taken.next().expect("a collapse takes at least two addends");
        let second = taken.next().expect("a collapse takes at least two addends");
        Step {
            identity: COLLAPSE,
            pair: [first, second],
            produced: c.produced,
            united: Vec::new(),
            also: taken.collect(),
        }
    }
}

/// The working set: monomial -> coefficient.
struct Work<'a> {
    map: FxHashMap<Mono, f64>,
    symbols: &'a mut Symbols,
    applied: usize,
    /// How many addends share each group key (see `group_key`).
    groups: FxHashMap<GroupKey, u32>,
    /// Addends to look at in the exact stage.
    queue: VecDeque<Mono>,
    cache: FxHashMap<(u32, bool), VarId>,
    combo_cache: FxHashMap<ComboKey, (f64, Option<VarId>)>,
    /// The steps, when traced.
    trace: Option<Vec<Step>>,
    /// `Rewrite::equated` of the rewrite being formed.
    equated: usize,
    /// Rounds, angle-table size and deadline (`Limits`).
    limits: Limits,
    /// An identity was not applied because its angle would outgrow the angle table.
    refused: bool,
    /// The deadline passed: no more rewrites (what is done stays, every rewrite keeps the value).
    stopped: bool,
    /// The square's unit rule (`unit_square`) joins the exact stage once the first unequal pass has run:
    /// before it, it takes pairs the sum formulas pair better (measured on the PUMA).
    unit_in_exact: bool,
}

/// A group key held inline (it is built for every look-up; a monomial has few factors).
type GroupKey = SmallVec<[u32; 12]>;

/// The factors an identity leaves alone (non-trigonometric ones) and the angles with their total degree: the
/// two addends of every identity share it, so an addend alone in its group has no partner.
fn group_key(m: &Mono, symbols: &Symbols) -> GroupKey {
    let mut base = GroupKey::new();
    let mut angles: SmallVec<[u32; 8]> = SmallVec::new();
    for (v, d) in m.factors() {
        match symbols.trig_of(v) {
            Some((a, _)) => match angles.iter_mut().find(|x| **x >> 8 == a) {
                Some(x) => *x += d,
                None => angles.push((a << 8) | d),
            },
            None => base.push((v << 8) | d),
        }
    }
    crate::rules::sort::sort(&mut angles);
    base.push(u32::MAX);
    base.extend_from_slice(&angles);
    base
}

/// A trig factor of a monomial: (var, angle number, is sine).
fn trig_factors(m: &Mono, symbols: &Symbols) -> SmallVec<[(VarId, u32, bool); 8]> {
    m.factors()
        .filter_map(|(v, _)| symbols.trig_of(v).map(|(a, s)| (v, a, s)))
        .collect()
}

impl Work<'_> {
    fn sin_cos_var(&mut self, angle: u32, sine: bool) -> VarId {
        if let Some(&v) = self.cache.get(&(angle, sine)) {
            return v;
        }
        let a = self.symbols.angle(angle).clone();
        let t = if sine {
            self.symbols.sin(a)
        } else {
            self.symbols.cos(a)
        };
        let v = match t {
            Trig::Var(_, id) => id,
            Trig::Const(_) => unreachable!("an interned angle has a joint term"),
        };
        self.cache.insert((angle, sine), v);
        v
    }

    /// sin or cos of x + sign*y: (sign of the canonical form, its variable) or (the constant value, None).
    fn trig_of_combination(
        &mut self,
        x: u32,
        y: u32,
        sign: f64,
        sine: bool,
    ) -> Option<(f64, Option<VarId>)> {
        let key = (x, y, sign > 0.0, sine);
        if let Some(&r) = self.combo_cache.get(&key) {
            return Some(r);
        }
        let (a, gridded) = self.symbols.angle(x).combine(self.symbols.angle(y), sign);
        let new = !a.is_constant() && !self.symbols.knows_angle(&a.clone().canonical().0);
        if new && self.symbols.angle_count() >= self.limits.max_angles {
            self.refused = true;
            return None;
        }
        // an angle moved onto the grid is counted once, when it first becomes a variable
        if gridded > 0 && (a.is_constant() || new) {
            crate::rules::numeric::note(crate::rules::numeric::Rule::Gridded, gridded);
        }
        let t = if sine {
            self.symbols.sin(a)
        } else {
            self.symbols.cos(a)
        };
        let r = match t {
            Trig::Var(s, id) => (s, Some(id)),
            Trig::Const(c) => (c, None),
        };
        self.combo_cache.insert(key, r);
        Some(r)
    }

    /// k1 sin²x + k2 cos²x (times rest).
    fn squares(
        &mut self,
        rest: &Mono,
        x: u32,
        ks: f64,
        kc: f64,
        exact: bool,
    ) -> Option<Vec<(Mono, f64)>> {
        if same(ks, kc) {
            self.equated += usize::from(ks != kc);
            return Some(vec![(rest.clone(), ks)]);
        }
        if exact {
            return None;
        }
        // k1 s² + k2 c² = k2 + (k1 - k2) s²
        let s = self.sin_cos_var(x, true);
        Some(vec![
            (rest.clone(), kc),
            (rest.mul(&Mono::var(s, 2)), ks - kc),
        ])
    }

    /// a * f(x + y) + b * f(x - y) (times rest), f = sin or cos; None when an angle would outgrow the table.
    #[allow(clippy::too_many_arguments)]
    fn sum_difference(
        &mut self,
        rest: &Mono,
        x: u32,
        y: u32,
        a: f64,
        b: f64,
        sine: bool,
        scale: f64,
    ) -> Option<Vec<(Mono, f64)>> {
        let mut add = Vec::new();
        for (coef, sign) in [(a, 1.0), (b, -1.0)] {
            if coef.abs() <= COEF_EQ_TOL * scale {
                self.equated += usize::from(coef != 0.0);
                continue;
            }
            let Some((s, var)) = self.trig_of_combination(x, y, sign, sine) else {
                self.equated = 0;
                return None;
            };
            match var {
                Some(v) => add.push((rest.mul(&Mono::var(v, 1)), s * coef)),
                None if s != 0.0 => add.push((rest.clone(), s * coef)),
                None => {}
            }
        }
        Some(add)
    }

    /// The identity that applies to addend `m` (coefficient k) and some partner; `exact`: only the forms where
    /// one addend disappears.
    fn rewrite_for(&mut self, m: &Mono, k: f64, exact: bool) -> Option<Rewrite> {
        if let Some(r) = self.pair_rewrite(m, k, exact) {
            return Some(r);
        }
        if exact && !self.unit_in_exact {
            return None;
        }
        self.unit_square(m, k)
    }

    /// k M sin²x - k M -> -k M cos²x, and k M cos²x - k M -> -k M sin²x: one addend disappears (found from
    /// the side of the square; the sorted pass of every round looks at every addend again). The pairwise
    /// rules pair addends of equal degree only; without this, the product-to-sum collapse found these, at
    /// many times the cost. In the second stage, and in the first from its second round on.
    fn unit_square(&mut self, m: &Mono, k: f64) -> Option<Rewrite> {
        for (v, a, sine) in trig_factors(m, self.symbols) {
            if m.degree_of(v) < 2 {
                continue;
            }
            let rest = m.divide(v, 2)?;
            let Some(&k2) = self.map.get(&rest) else {
                continue;
            };
            if !same(k, -k2) {
                continue;
            }
            let other = self.sin_cos_var(a, !sine);
            return Some(Rewrite {
                identity: if sine { UNIT_SIN } else { UNIT_COS },
                add: vec![(rest.mul(&Mono::var(other, 2)), -k)],
                remove: [m.clone(), rest],
                equated: usize::from(k != -k2),
            });
        }
        None
    }

    /// The two-addend identities of equal degree (sum formulas and sin² + cos²) that apply to addend `m`
    /// (coefficient k) and some partner, from either side of the pair.
    fn pair_rewrite(&mut self, m: &Mono, k: f64, exact: bool) -> Option<Rewrite> {
        // a partner has the same group (same other factors, same angles): alone in its group, nothing applies
        if self
            .groups
            .get(&group_key(m, self.symbols))
            .copied()
            .unwrap_or(0)
            < 2
        {
            return None;
        }
        let tf = trig_factors(m, self.symbols);
        for i in 0..tf.len() {
            for j in i..tf.len() {
                let (v1, a1, s1) = tf[i];
                let (v2, a2, s2) = tf[j];
                if i == j && m.degree_of(v1) < 2 {
                    continue;
                }
                // the partner is probed without forming the other factors first: most probes miss
                let (pair, single) = ([(v1, 1), (v2, 1)], [(v1, 2)]);
                let lower: &[(VarId, u32)] = if i == j { &single } else { &pair };
                if a1 == a2 {
                    if s1 != s2 {
                        continue; // sin x cos x: no pair identity
                    }
                    let other = self.sin_cos_var(a1, !s1);
                    let partner = m.exchange(lower, &[(other, 2)])?;
                    let Some(&k2) = self.map.get(&partner) else {
                        continue;
                    };
                    let rest = m.exchange(lower, &[])?;
                    let (ks, kc) = if s1 { (k, k2) } else { (k2, k) };
                    let identity = if same(ks, kc) {
                        "sin^2 + cos^2 = 1"
                    } else {
                        "k1 sin^2 + k2 cos^2"
                    };
                    if let Some(add) = self.squares(&rest, a1, ks, kc, exact) {
                        return Some(Rewrite {
                            identity,
                            remove: [m.clone(), partner],
                            add,
                            equated: std::mem::take(&mut self.equated),
                        });
                    }
                    continue;
                }
                let scale = k.abs();
                match (s1, s2) {
                    (true, false) | (false, true) => {
                        // this addend is sin x cos y; the partner is cos x sin y
                        let (x, y) = if s1 { (a1, a2) } else { (a2, a1) };
                        let cx = self.sin_cos_var(x, false);
                        let sy = self.sin_cos_var(y, true);
                        let partner = m.exchange(lower, &[(cx, 1), (sy, 1)])?;
                        let Some(&k2) = self.map.get(&partner) else {
                            continue;
                        };
                        let rest = m.exchange(lower, &[])?;
                        if exact && !(same(k, k2) || same(k, -k2)) {
                            continue;
                        }
                        // k1 sx cy + k2 cx sy = (k1+k2)/2 sin(x+y) + (k1-k2)/2 sin(x-y)
                        let identity = if same(k, k2) {
                            "sin(x+y)"
                        } else if same(k, -k2) {
                            "sin(x-y)"
                        } else {
                            "sin sum/difference split"
                        };
                        let Some(add) = self.sum_difference(
                            &rest,
                            x,
                            y,
                            (k + k2) / 2.0,
                            (k - k2) / 2.0,
                            true,
                            scale.max(k2.abs()),
                        ) else {
                            continue;
                        };
                        return Some(Rewrite {
                            identity,
                            remove: [m.clone(), partner],
                            add,
                            equated: std::mem::take(&mut self.equated),
                        });
                    }
                    (cos_pair, _) => {
                        // cos x cos y with partner sin x sin y, or the other way round
                        let cos_pair = !cos_pair;
                        let (ox, oy) = (
                            self.sin_cos_var(a1, cos_pair),
                            self.sin_cos_var(a2, cos_pair),
                        );
                        let partner = m.exchange(lower, &[(ox, 1), (oy, 1)])?;
                        let Some(&k2) = self.map.get(&partner) else {
                            continue;
                        };
                        let rest = m.exchange(lower, &[])?;
                        if exact && !(same(k, k2) || same(k, -k2)) {
                            continue;
                        }
                        let (kcc, kss) = if cos_pair { (k, k2) } else { (k2, k) };
                        // kcc cx cy + kss sx sy = (kcc-kss)/2 cos(x+y) + (kcc+kss)/2 cos(x-y)
                        let identity = if same(kss, -kcc) {
                            "cos(x+y)"
                        } else if same(kss, kcc) {
                            "cos(x-y)"
                        } else {
                            "cos sum/difference split"
                        };
                        let Some(add) = self.sum_difference(
                            &rest,
                            a1,
                            a2,
                            (kcc - kss) / 2.0,
                            (kcc + kss) / 2.0,
                            false,
                            scale.max(k2.abs()),
                        ) else {
                            continue;
                        };
                        return Some(Rewrite {
                            identity,
                            remove: [m.clone(), partner],
                            add,
                            equated: std::mem::take(&mut self.equated),
                        });
                    }
                }
            }
        }
        None
    }

    /// Apply a rewrite; the addends it creates or changes are queued for another look.
    fn apply(&mut self, r: Rewrite) {
        let big = r
            .remove
            .iter()
            .map(|m| self.map.get(m).copied().unwrap_or(0.0).abs())
            .fold(0.0, f64::max);
        let mut step = self
            .trace
            .as_ref()
            .filter(|t| t.len() < MAX_TRACE)
            .map(|_| Step {
                identity: r.identity,
                pair: r.remove.clone().map(|m| {
                    let k = self.map.get(&m).copied().unwrap_or(0.0);
                    (m, k)
                }),
                produced: r.add.clone(),
                united: Vec::new(),
                also: Vec::new(),
            });
        crate::rules::numeric::note(Rule::Equated, r.equated);
        for m in &r.remove {
            self.remove(m);
        }
        for (m, k) in r.add {
            let before = match self.map.get_mut(&m) {
                Some(e) => {
                    let b = *e;
                    *e += k;
                    b
                }
                None => {
                    self.map.insert(m.clone(), k);
                    *self.groups.entry(group_key(&m, self.symbols)).or_insert(0) += 1;
                    0.0
                }
            };
            let now = self.map[&m];
            let cancelled =
                now.abs() <= CANCEL_TOL * before.abs().max(k.abs()).max(big * COEF_EQ_TOL);
            if let Some(st) = step.as_mut().filter(|_| before != 0.0) {
                st.united
                    .push((m.clone(), if cancelled { 0.0 } else { now }));
            }
            if cancelled {
                crate::rules::numeric::note(Rule::Cancelled, usize::from(now != 0.0));
                self.remove(&m);
            } else {
                self.queue.push_back(m);
            }
        }
        if let (Some(st), Some(t)) = (step, self.trace.as_mut()) {
            t.push(st);
        }
        self.applied += 1;
    }

    /// Exact identities until none applies (every pair is found from either addend, so only addends created
    /// since need another look).
    fn run_exact(&mut self) {
        let mut looked = 0usize;
        while let Some(m) = self.queue.pop_front() {
            looked += 1;
            if looked.is_multiple_of(DEADLINE_EVERY) && self.limits.past_deadline() {
                self.stopped = true;
                return;
            }
            let Some(&k) = self.map.get(&m) else { continue };
            if let Some(r) = self.rewrite_for(&m, k, true) {
                self.apply(r);
            }
        }
    }

    /// One sorted pass of the unequal-coefficient rewrites; true when any applied.
    fn run_unequal(&mut self) -> bool {
        let mut keys: Vec<Mono> = self.map.keys().cloned().collect();
        crate::rules::sort::sort(&mut keys);
        let mut any = false;
        for (looked, m) in keys.into_iter().enumerate() {
            if looked % DEADLINE_EVERY == DEADLINE_EVERY - 1 && self.limits.past_deadline() {
                self.stopped = true;
                return false;
            }
            let Some(&k) = self.map.get(&m) else { continue };
            if let Some(r) = self.rewrite_for(&m, k, false) {
                self.apply(r);
                any = true;
            }
        }
        any
    }

    fn remove(&mut self, m: &Mono) {
        if self.map.remove(m).is_some() {
            let g = group_key(m, self.symbols);
            if let Some(c) = self.groups.get_mut(&g) {
                *c -= 1;
                if *c == 0 {
                    self.groups.remove(&g);
                }
            }
        }
    }

    fn new<'s>(p: &Poly, symbols: &'s mut Symbols, limits: &Limits) -> Work<'s> {
        let mut keys: Vec<Mono> = p.terms.iter().map(|t| t.0.clone()).collect();
        crate::rules::sort::sort(&mut keys);
        let mut groups: FxHashMap<GroupKey, u32> = FxHashMap::default();
        for m in &keys {
            *groups.entry(group_key(m, symbols)).or_insert(0) += 1;
        }
        Work {
            map: p.terms.iter().cloned().collect(),
            groups,
            symbols,
            applied: 0,
            queue: keys.into(),
            cache: FxHashMap::default(),
            combo_cache: FxHashMap::default(),
            trace: None,
            equated: 0,
            limits: *limits,
            refused: false,
            stopped: false,
            unit_in_exact: false,
        }
    }
}

/// Statistics of one elimination.
#[derive(Clone, Copy, Debug, Default)]
pub struct TrigStats {
    pub identities: usize,
    /// The limit that kept the elimination from its fixed point: "rounds" (`Limits::max_rounds`), "angles"
    /// (an identity not applied, `Limits::max_angles`) or "deadline"; None when it reached it. The result is
    /// right either way (every rewrite keeps the value), only possibly less reduced.
    pub limited: Option<&'static str>,
}

/// Eliminate the identities from `p` to a fixed point, under `limits` (rounds, angle table, deadline).
pub fn eliminate(p: &Poly, symbols: &mut Symbols, limits: &Limits) -> (Poly, TrigStats) {
    let (r, s, _) = run(p, symbols, limits, false);
    (r, s)
}

/// `eliminate` with the sequence of identity applications (at most `MAX_TRACE` kept).
pub fn eliminate_traced(
    p: &Poly,
    symbols: &mut Symbols,
    limits: &Limits,
) -> (Poly, TrigStats, Vec<Step>) {
    run(p, symbols, limits, true)
}

/// The pairwise identities to a fixed point, then the product-to-sum collapse and the identities again while
/// it finds anything (at most `COLLAPSE_ROUNDS` times).
fn run(
    p: &Poly,
    symbols: &mut Symbols,
    limits: &Limits,
    traced: bool,
) -> (Poly, TrigStats, Vec<Step>) {
    let (mut current, mut stats, mut trace) = run_pairwise(p, symbols, limits, traced);
    for _ in 0..COLLAPSE_ROUNDS {
        if stats.limited.is_some() {
            break;
        }
        let (collapsed, done) = super::fourier::collapse(&current, symbols, limits);
        if done.is_empty() {
            break;
        }
        stats.identities += done.len();
        if traced {
            trace.extend(done.into_iter().map(Step::collapse));
        }
        let (r, st, steps) = run_pairwise(&collapsed, symbols, limits, traced);
        current = r;
        stats.identities += st.identities;
        stats.limited = st.limited;
        trace.extend(steps);
    }
    trace.truncate(MAX_TRACE);
    (current, stats, trace)
}

fn run_pairwise(
    p: &Poly,
    symbols: &mut Symbols,
    limits: &Limits,
    traced: bool,
) -> (Poly, TrigStats, Vec<Step>) {
    let mut w = Work::new(p, symbols, limits);
    if traced {
        w.trace = Some(Vec::new());
    }
    // every rewrite removes factors, so the loop ends; the rounds are bounded anyway (egg-style limits)
    let mut fixed = false;
    for _ in 0..limits.max_rounds {
        w.run_exact();
        if w.stopped || !w.run_unequal() {
            fixed = !w.stopped;
            break;
        }
        w.unit_in_exact = true;
    }
    let limited = if w.stopped {
        Some("deadline")
    } else if !fixed {
        Some("rounds")
    } else if w.refused {
        Some("angles")
    } else {
        None
    };
    let applied = w.applied;
    let trace = w.trace.take().unwrap_or_default();
    let mut terms: Vec<(Mono, f64)> = w.map.into_iter().collect();
    crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
    (
        Poly { terms },
        TrigStats {
            identities: applied,
            limited,
        },
        trace,
    )
}

/// A pair of addends that an identity above still matches (any coefficients), if there is one.
pub fn applicable(p: &Poly, symbols: &mut Symbols) -> Option<String> {
    let mut w = Work::new(p, symbols, &Limits::default());
    let mut keys: Vec<Mono> = w.map.keys().cloned().collect();
    crate::rules::sort::sort(&mut keys);
    for m in keys {
        let k = w.map[&m];
        if let Some(r) = w.rewrite_for(&m, k, false) {
            return Some(format!("{:?} and {:?}", r.remove[0], r.remove[1]));
        }
    }
    None
}
