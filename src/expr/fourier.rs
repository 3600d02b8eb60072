//! Phase 3, second look: addends collapsed through their product-to-sum form.
//!
//! The pairwise identities of `trig` stop where a simpler value needs three or more addends at once: the
//! PUMA's h_G,2 kept 21.99 c2 + 20.33 c2 s3² + 10.17 c3 cos(q2 − q3) + 5.08 cos(q2 + 2 q3), which is
//! 37.23 c2. A trigonometric polynomial written as a sum of sines and cosines of integer
//! combinations of its angles (product to sum, cos a cos b = (cos(a − b) + cos(a + b)) / 2, ...) is
//! canonical, so linearising the addends that share their other factors finds every such sum at once.
//!
//! For a set L of joints, the factors of an addend split into the inner ones (sines and cosines of angles
//! over joints of L only) and the outer ones (the rest). The addends with the same outer factors are
//! linearised in their inner ones and summed. The sum is written back in products where the model has the
//! angles (sin a ± sin b and cos a ± cos b of equal coefficients as products of the half sum and the half
//! difference, cos 2x as 1 − 2 sin² x, sin 2x as 2 sin x cos x); when that leaves fewer addends than it took
//! and needs no sine or cosine the model does not have (a new one would cost its sum formulas wherever it
//! is used, measured dearer than the addend it saves), the addends are replaced. The sets tried are the
//! joints of each compound angle, each pair of joints met in one addend, and all joints, smallest first
//! (measured cheaper than largest first), at most `FOURIER_MAX_SETS` of them; an addend of more than `FOURIER_MAX_TERMS`
//! product-to-sum terms is left alone. The pairwise identities then run again on the result (`trig::run`).

use crate::expr::angle::{Angle, AngleKey};
use crate::expr::fxhash::FxHashMap;
use crate::expr::symbols::{exact_cos, exact_sin, Trig};
use crate::expr::{Mono, Poly, Symbols, VarId};
use crate::rules::limits::Limits;
use crate::rules::limits::{FOURIER_MAX_SETS, FOURIER_MAX_TERMS};
use crate::rules::numeric::{Rule, CANCEL_TOL, COEF_EQ_TOL};

/// An inner factor: sin (true) or cos of angle number n, to a degree.
type Inner = (u32, bool, u32);

/// An addend of a part: its monomial, its coefficient and its inner factors.
type Taken = (Mono, f64, Vec<Inner>);

/// A product-to-sum sum being formed: (angle's key, sine) -> (angle, coefficient, largest contribution).
type Sum<'a> = FxHashMap<&'a (AngleKey, bool), (&'a Angle, f64, f64)>;

/// A product-to-sum term: sin (true) or cos of a canonical angle, and its coefficient.
type Term = (Angle, bool, f64);

/// What one collapse did, for the trace: the addends taken and those that replaced them.
#[derive(Clone, Debug, PartialEq)]
pub struct Collapse {
    pub taken: Vec<(Mono, f64)>,
    pub produced: Vec<(Mono, f64)>,
}

fn unit() -> Angle {
    Angle {
        terms: Vec::new(),
        offset: 0.0,
    }
}

/// The joints an angle depends on, sorted.
fn joints(a: &Angle) -> Vec<u16> {
    a.terms.iter().map(|t| t.0).collect()
}

/// Whether every joint of angle `a` is in the sorted set `of` (no allocation: `split` asks it of every
/// factor of every addend for every set).
fn within(a: &Angle, of: &[u16]) -> bool {
    a.terms.iter().all(|t| of.binary_search(&t.0).is_ok())
}

/// Adds sin/cos(angle) * k to `out`, canonical: sin(-x) = -sin x, and a constant angle's value folded into
/// the unit term.
fn push(out: &mut Vec<Term>, angle: Angle, sine: bool, k: f64) {
    let (a, sign) = angle.canonical();
    let k = if sine { k * sign } else { k };
    if a.is_constant() {
        let v = if sine {
            exact_sin(a.offset)
        } else {
            exact_cos(a.offset)
        };
        if v != 0.0 {
            out.push((unit(), false, k * v));
        }
    } else {
        out.push((a, sine, k));
    }
}

/// `terms` times sin/cos(b), product to sum (no angle it forms becomes a variable unless the model has it,
/// so no number moved onto the angle grid is counted here).
fn times(terms: &[Term], b: &Angle, sb: bool) -> Vec<Term> {
    let mut out = Vec::with_capacity(2 * terms.len());
    for (a, sa, k) in terms {
        if a.is_constant() {
            push(&mut out, b.clone(), sb, *k);
            continue;
        }
        let (sum, _) = a.combine(b, 1.0);
        let (diff, _) = a.combine(b, -1.0);
        let h = 0.5 * k;
        match (sa, sb) {
            (false, false) => {
                push(&mut out, diff, false, h);
                push(&mut out, sum, false, h);
            }
            (true, false) => {
                push(&mut out, sum, true, h);
                push(&mut out, diff, true, h);
            }
            (false, true) => {
                push(&mut out, sum, true, h);
                push(&mut out, diff, true, -h);
            }
            (true, true) => {
                push(&mut out, diff, false, h);
                push(&mut out, sum, false, -h);
            }
        }
    }
    merge(out)
}

/// Like terms united (no cancellation test: that is done once, on the whole sum).
fn merge(terms: Vec<Term>) -> Vec<Term> {
    let mut index: FxHashMap<(AngleKey, bool), usize> =
        FxHashMap::with_capacity_and_hasher(terms.len(), Default::default());
    let mut out: Vec<Term> = Vec::with_capacity(terms.len());
    for (a, s, k) in terms {
        match index.entry((a.key(), s)) {
            std::collections::hash_map::Entry::Occupied(e) => out[*e.get()].2 += k,
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(out.len());
                out.push((a, s, k));
            }
        }
    }
    out
}

/// The joint sets to try on `p`, largest first.
fn candidate_sets(p: &Poly, symbols: &Symbols) -> Vec<Vec<u16>> {
    let mut sets: Vec<Vec<u16>> = Vec::new();
    let mut all: Vec<u16> = Vec::new();
    for (m, _) in &p.terms {
        let mut here: Vec<u16> = Vec::new();
        for (v, _) in m.factors() {
            if let Some((n, _)) = symbols.trig_of(v) {
                let j = joints(symbols.angle(n));
                here.extend(&j);
                if j.len() >= 2 {
                    sets.push(j);
                }
            }
        }
        crate::rules::sort::sort(&mut here);
        here.dedup();
        for (i, &a) in here.iter().enumerate() {
            for &b in &here[i + 1..] {
                sets.push(vec![a, b]);
            }
        }
        all.extend(here);
    }
    crate::rules::sort::sort(&mut all);
    all.dedup();
    crate::rules::sort::sort_by(&mut sets, |a, b| {
        a.len().cmp(&b.len()).then_with(|| a.cmp(b))
    });
    sets.dedup();
    sets.retain(|s| s.len() >= 2 && *s != all);
    sets.truncate(FOURIER_MAX_SETS - 1);
    if all.len() >= 2 {
        sets.push(all);
    }
    sets
}

/// One addend split for the joint set `l`: its outer factors and its inner trigonometric factors
/// (angle number, sine, degree).
fn split(m: &Mono, l: &[u16], symbols: &Symbols) -> (Mono, Vec<Inner>) {
    let mut outer: Vec<(VarId, u32)> = Vec::with_capacity(m.0.len());
    let mut inner = Vec::with_capacity(m.0.len());
    for (v, d) in m.factors() {
        match symbols.trig_of(v) {
            Some((n, s)) if within(symbols.angle(n), l) => inner.push((n, s, d)),
            _ => outer.push((v, d)),
        }
    }
    (Mono::from_factors(outer), inner)
}

/// The product-to-sum form of k times the inner factors, or None beyond `FOURIER_MAX_TERMS`.
fn linearise(k: f64, inner: &[Inner], symbols: &Symbols) -> Option<Vec<Term>> {
    let degree: u32 = inner.iter().map(|f| f.2).sum();
    if degree > 1 + FOURIER_MAX_TERMS.trailing_zeros() {
        return None;
    }
    let mut terms = vec![(unit(), false, k)];
    for &(n, s, d) in inner {
        for _ in 0..d {
            terms = times(&terms, symbols.angle(n), s);
        }
    }
    Some(terms)
}

/// A product-to-sum term with its key.
type Keyed = ((AngleKey, bool), Term);

/// Product-to-sum forms of unit coefficient by inner factors, with their terms' keys: one expression's
/// parts and joint sets share many.
#[derive(Default)]
struct Linearised {
    memo: FxHashMap<Vec<Inner>, Option<Vec<Keyed>>>,
}

impl Linearised {
    /// Forms the product-to-sum form of `inner` if it is not known yet; false beyond `FOURIER_MAX_TERMS`.
    fn fill(&mut self, inner: &[Inner], symbols: &Symbols) -> bool {
        if !self.memo.contains_key(inner) {
            let terms = linearise(1.0, inner, symbols)
                .map(|t| t.into_iter().map(|t| ((t.0.key(), t.1), t)).collect());
            self.memo.insert(inner.to_vec(), terms);
        }
        self.memo[inner].is_some()
    }

    /// The product-to-sum form of `inner`, filled before.
    fn terms(&self, inner: &[Inner]) -> &[Keyed] {
        self.memo[inner].as_deref().unwrap_or_default()
    }
}

/// The addends of one part (same outer factors) summed in product-to-sum form, if that leaves fewer.
fn collapse_part(
    outer: &Mono,
    addends: &[Taken],
    symbols: &mut Symbols,
    memo: &mut Linearised,
) -> Option<Vec<(Mono, f64)>> {
    for (_, _, inner) in addends {
        if !memo.fill(inner, symbols) {
            return None;
        }
    }
    // the sum borrows the memo's terms: most parts do not collapse, and their angles need no copy
    let memo = &*memo;
    let mut sum: Sum = FxHashMap::default();
    for (_, k, inner) in addends {
        for (key, (a, _, c)) in memo.terms(inner) {
            let c = k * c;
            let e = sum.entry(key).or_insert((a, 0.0, 0.0));
            e.1 += c;
            e.2 = e.2.max(c.abs());
        }
    }
    // whether a summed term stays, not cancelled (a NaN stays)
    let survives = |c: f64, big: f64| {
        let cancelled = c.abs() <= CANCEL_TOL * big;
        !cancelled
    };
    // every shape but the constant takes at most two terms and is a monomial of its own, so this many terms
    // cannot come back as fewer addends than the part has; unless two angles differ by a constant only, whose
    // pair may be written over a half angle's known value and meet another shape's monomial. Decided before
    // the terms are sorted: most parts stop here
    let angles: Vec<&Angle> = sum
        .values()
        .filter(|e| survives(e.1, e.2))
        .map(|e| e.0)
        .collect();
    if angles.len() >= 2 * addends.len() && !offsets_differ(&angles) {
        return None;
    }
    let mut residue = 0;
    let mut sum: Vec<_> = sum.into_iter().collect();
    crate::rules::sort::sort_by(&mut sum, |x, y| x.0.cmp(y.0));
    let mut kept: Vec<(&Angle, bool, f64)> = Vec::new();
    for (&(_, s), (a, c, big)) in sum {
        if survives(c, big) {
            kept.push((a, s, c));
        } else {
            residue += usize::from(c != 0.0);
        }
    }
    let kept: Vec<Term> = kept
        .into_iter()
        .map(|(a, s, c)| (a.clone(), s, c))
        .collect();
    let (shapes, equated) = shapes(kept, symbols);
    if shapes
        .iter()
        .any(|s| matches!(s, Shape::Atom(a, sine, _) if !symbols.knows_trig(a, *sine)))
    {
        return None;
    }
    let mut acc: FxHashMap<Mono, (f64, f64)> = FxHashMap::default();
    for shape in shapes {
        for (m, c) in shape.addends(symbols) {
            let e = acc.entry(outer.mul(&m)).or_insert((0.0, 0.0));
            e.0 += c;
            e.1 = e.1.max(c.abs());
        }
    }
    let mut out: Vec<(Mono, f64)> = Vec::with_capacity(acc.len());
    for (m, (c, big)) in acc {
        if c.abs() <= CANCEL_TOL * big {
            residue += usize::from(c != 0.0);
        } else {
            out.push((m, c));
        }
    }
    if out.len() >= addends.len() {
        return None;
    }
    crate::rules::sort::sort_by(&mut out, |a, b| a.0.cmp(&b.0));
    crate::rules::numeric::note(Rule::Cancelled, residue);
    crate::rules::numeric::note(Rule::Equated, equated);
    Some(out)
}

/// Whether two of the angles have the same joint coefficients and different offsets (in any order).
fn offsets_differ(angles: &[&Angle]) -> bool {
    let mut angles: Vec<&Angle> = angles
        .iter()
        .copied()
        .filter(|a| !a.is_constant())
        .collect();
    crate::rules::sort::sort_by(&mut angles, |a, b| {
        a.terms
            .partial_cmp(&b.terms)
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    angles
        .windows(2)
        .any(|w| w[0].terms == w[1].terms && w[0].offset != w[1].offset)
}

/// How a product-to-sum term is written back.
enum Shape {
    /// A constant.
    Unit(f64),
    /// k sin/cos of an angle (a variable of its own).
    Atom(Angle, bool, f64),
    /// k sin 2x = 2k sin x cos x.
    SinDouble(Angle, f64),
    /// k cos 2x = k - 2k sin² x, or (true) 2k cos² x - k.
    CosDouble(Angle, f64, bool),
    /// k f(x) g(y), f and g sine (true) or cosine.
    Product(Angle, bool, Angle, bool, f64),
}

/// The terms' shapes: pairs sin a ± sin b and cos a ± cos b of equal coefficients as products of their half
/// sum and half difference, and double angles through their halves, wherever those are angles the model
/// has, so that no new angle is needed (and the constant of 1 − 2 sin² x or 2 cos² x − 1 joins the sum's).
/// Also how many of the pairs had coefficients equal only to `COEF_EQ_TOL`.
fn shapes(kept: Vec<Term>, symbols: &Symbols) -> (Vec<Shape>, usize) {
    let mut left: Vec<Option<Term>> = kept.into_iter().map(Some).collect();
    let mut out = Vec::with_capacity(left.len());
    let mut equated = 0;
    for i in 0..left.len() {
        for j in i + 1..left.len() {
            let (Some(a), Some(b)) = (&left[i], &left[j]) else {
                continue;
            };
            if let Some(p) = sum_to_product(a, b, symbols) {
                equated += usize::from(a.2.abs() != b.2.abs());
                out.push(p);
                left[i] = None;
                left[j] = None;
                break;
            }
        }
    }
    // the constant so far: cos 2x takes the form (1 − 2 sin² x or 2 cos² x − 1) whose constant cancels it
    let mut constant: f64 = left
        .iter()
        .flatten()
        .filter(|t| t.0.is_constant())
        .map(|t| t.2)
        .sum();
    out.extend(left.into_iter().flatten().map(|(a, s, k)| {
        if a.is_constant() {
            return Shape::Unit(k);
        }
        // through the half even where the model has the angle itself: measured as cheap or cheaper (the PUMA's
        // H 116/74 mul/add when the model's cos 2x was kept, 115/73 through 1 - 2 sin² x)
        match known_half(&a, symbols) {
            Some((x, sign)) if s => Shape::SinDouble(x, k * sign),
            Some((x, _)) => {
                let cosine = (constant - k).abs() <= CANCEL_TOL * constant.abs().max(k.abs());
                constant += if cosine { -k } else { k };
                Shape::CosDouble(x, k, cosine)
            }
            _ => Shape::Atom(a, s, k),
        }
    }));
    (out, equated)
}

/// The half of an angle (offset and mimic multipliers halved too), canonical, with the sign its sine takes,
/// if the model has it.
fn known_half(a: &Angle, symbols: &Symbols) -> Option<(Angle, f64)> {
    let h = Angle {
        terms: a.terms.iter().map(|&(d, c)| (d, c / 2.0)).collect(),
        offset: a.offset / 2.0,
    };
    let (h, sign) = h.canonical();
    (!h.is_constant() && symbols.knows_angle(&h)).then_some((h, sign))
}

/// False when a + b has an odd integer coefficient, so that (a ± b)/2 is no angle of integer coefficients (the
/// angles a model has, but for mimic multipliers): most pairs are ruled out without forming an angle.
fn halves_may_be_integral(a: &Angle, b: &Angle) -> bool {
    let (mut i, mut j) = (0, 0);
    while i < a.terms.len() || j < b.terms.len() {
        let c = match (a.terms.get(i), b.terms.get(j)) {
            (Some(x), Some(y)) if x.0 == y.0 => {
                i += 1;
                j += 1;
                x.1 + y.1
            }
            (Some(x), Some(y)) if x.0 < y.0 => {
                i += 1;
                x.1
            }
            (Some(x), None) => {
                i += 1;
                x.1
            }
            (_, Some(y)) => {
                j += 1;
                y.1
            }
            (None, None) => unreachable!("the loop's condition"),
        };
        if c.fract() == 0.0 && (c / 2.0).fract() != 0.0 {
            return false;
        }
    }
    true
}

/// k1 f(a) + k2 f(b) with f both sines or both cosines and k2 = ±k1 (to `COEF_EQ_TOL`): one product of
/// the half sum and the half difference, when the model has both angles.
fn sum_to_product(a: &Term, b: &Term, symbols: &Symbols) -> Option<Shape> {
    let ((x, sx, k), (y, sy, kb)) = (a, b);
    let equal = (k.abs() - kb.abs()).abs() <= COEF_EQ_TOL * k.abs().max(kb.abs());
    if sx != sy || x.is_constant() || y.is_constant() || !equal || !halves_may_be_integral(x, y) {
        return None;
    }
    let (hs, ss) = known_half(&x.combine(y, 1.0).0, symbols)?;
    let (hd, sd) = known_half(&x.combine(y, -1.0).0, symbols)?;
    let plus = k.signum() == kb.signum();
    // sin a + sin b = 2 sin hs cos hd, sin a - sin b = 2 cos hs sin hd,
    // cos a + cos b = 2 cos hs cos hd, cos a - cos b = -2 sin hs sin hd
    let (fs, fd, k) = match (sx, plus) {
        (true, true) => (true, false, 2.0 * k * ss),
        (true, false) => (false, true, 2.0 * k * sd),
        (false, true) => (false, false, 2.0 * k),
        (false, false) => (true, true, -2.0 * k * ss * sd),
    };
    Some(Shape::Product(hs, fs, hd, fd, k))
}

impl Shape {
    /// The addends (inner monomial, coefficient) of this shape.
    fn addends(self, symbols: &mut Symbols) -> Vec<(Mono, f64)> {
        let var = |t: Trig| match t {
            Trig::Var(sign, v) => (sign, Some(v)),
            Trig::Const(x) => (x, None),
        };
        let times = |(k, v): (f64, Option<VarId>), d: u32| match v {
            Some(v) => (Mono::var(v, d), k.powi(d as i32)),
            None => (Mono::one(), k.powi(d as i32)),
        };
        match self {
            Shape::Unit(k) => vec![(Mono::one(), k)],
            Shape::Atom(a, s, k) => {
                let (m, c) = times(var(if s { symbols.sin(a) } else { symbols.cos(a) }), 1);
                vec![(m, k * c)]
            }
            Shape::SinDouble(x, k) => {
                let (ms, cs) = times(var(symbols.sin(x.clone())), 1);
                let (mc, cc) = times(var(symbols.cos(x)), 1);
                vec![(ms.mul(&mc), 2.0 * k * cs * cc)]
            }
            Shape::Product(x, fx, y, fy, k) => {
                let tx = if fx { symbols.sin(x) } else { symbols.cos(x) };
                let ty = if fy { symbols.sin(y) } else { symbols.cos(y) };
                let (mx, cx) = times(var(tx), 1);
                let (my, cy) = times(var(ty), 1);
                vec![(mx.mul(&my), k * cx * cy)]
            }
            Shape::CosDouble(x, k, false) => {
                let (m, c) = times(var(symbols.sin(x)), 2);
                vec![(Mono::one(), k), (m, -2.0 * k * c)]
            }
            Shape::CosDouble(x, k, true) => {
                let (m, c) = times(var(symbols.cos(x)), 2);
                vec![(Mono::one(), -k), (m, 2.0 * k * c)]
            }
        }
    }
}

/// `p` with every part that collapses replaced, and what collapsed (in order).
pub fn collapse(p: &Poly, symbols: &mut Symbols, limits: &Limits) -> (Poly, Vec<Collapse>) {
    let mut terms = p.terms.clone();
    let mut done = Vec::new();
    let mut memo = Linearised::default();
    for l in candidate_sets(p, symbols) {
        if limits.past_deadline() {
            break;
        }
        let mut parts: FxHashMap<Mono, Vec<Taken>> = FxHashMap::default();
        let mut order: Vec<Mono> = Vec::new();
        for (m, k) in &terms {
            let (outer, inner) = split(m, &l, symbols);
            let part = parts.entry(outer.clone()).or_default();
            if part.is_empty() {
                order.push(outer);
            }
            part.push((m.clone(), *k, inner));
        }
        let mut next: Vec<(Mono, f64)> = Vec::with_capacity(terms.len());
        for outer in order {
            let part = &parts[&outer];
            let collapsed = if part.len() >= 2 {
                collapse_part(&outer, part, symbols, &mut memo)
            } else {
                None
            };
            match collapsed {
                Some(new) => {
                    done.push(Collapse {
                        taken: part.iter().map(|(m, k, _)| (m.clone(), *k)).collect(),
                        produced: new.clone(),
                    });
                    next.extend(new);
                }
                None => next.extend(part.iter().map(|(m, k, _)| (m.clone(), *k))),
            }
        }
        terms = next;
    }
    crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
    (Poly { terms }, done)
}
