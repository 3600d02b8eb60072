//! Polynomials in fully developed form: sum_i k_i * prod_j x_j^e_ij, like addends united as they are formed.
//!
//! Coefficients are f64. Floating-point cancellation is the enemy of full development, so whenever like
//! addends are united the result is dropped if it is below `CANCEL_TOL` times the largest contribution
//! (a relative test per addend: what is left is rounding noise of the contributions, not a real term).
//! Each drop is counted where it happens (`numeric::note_dropped`; and `numeric::Rule::Cancelled` when the
//! residue was not an exact 0), so a shared intermediate's drops count once.

use super::fxhash::FxHashMap;
use super::symbols::VarId;
use crate::rules::numeric::Rule;
use serde::Serialize;
use smallvec::SmallVec;

/// Largest degree of one variable in a monomial (degrees are packed in 8 bits).
pub const MAX_DEGREE: u32 = 255;

use crate::rules::limits::PROGRESS_TICK;
/// Relative tolerance of cancellation when like addends are united (one place for the whole crate).
pub use crate::rules::numeric::CANCEL_TOL;

/// Factors held inline; longer monomials spill to the heap (allocation was most of the time of reduction).
type Factors = SmallVec<[u32; 10]>;

/// A monomial: sorted (variable, degree) pairs packed as `var << 8 | degree`.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize)]
pub struct Mono(pub Factors);

impl Mono {
    pub fn one() -> Mono {
        Mono(Factors::new())
    }

    pub fn var(v: VarId, deg: u32) -> Mono {
        Mono(smallvec::smallvec![(v << 8) | deg])
    }

    pub fn from_factors(mut f: Vec<(VarId, u32)>) -> Mono {
        crate::rules::sort::sort(&mut f);
        let mut out = Factors::new();
        for (v, d) in f {
            if d == 0 {
                continue;
            }
            match out.last_mut() {
                Some(last) if *last >> 8 == v => *last += d,
                _ => out.push((v << 8) | d),
            }
        }
        Mono(out)
    }

    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    /// (variable, degree) pairs in variable order.
    pub fn factors(&self) -> impl Iterator<Item = (VarId, u32)> + '_ {
        self.0.iter().map(|&p| (p >> 8, p & 0xff))
    }

    /// Total degree (number of factors counted with multiplicity).
    pub fn degree(&self) -> u32 {
        self.0.iter().map(|&p| p & 0xff).sum()
    }

    pub fn degree_of(&self, v: VarId) -> u32 {
        self.factors().find(|&(w, _)| w == v).map_or(0, |(_, d)| d)
    }

    pub fn mul(&self, other: &Mono) -> Mono {
        let (a, b) = (&self.0[..], &other.0[..]);
        // merged into a plain buffer and copied once: pushing onto the small vector checks its storage every
        // time
        const STACK: usize = 24;
        if a.len() + b.len() <= STACK {
            let mut buf = [0u32; STACK];
            let n = merge(a, b, &mut buf);
            Mono(Factors::from_slice(&buf[..n]))
        } else {
            let mut buf = vec![0u32; a.len() + b.len()];
            let n = merge(a, b, &mut buf);
            buf.truncate(n);
            Mono(Factors::from_vec(buf))
        }
    }

    /// self with the degree of `v` lowered by `by`; None when the degree is too small.
    pub fn divide(&self, v: VarId, by: u32) -> Option<Mono> {
        let Some(k) = self.0.iter().position(|&p| p >> 8 == v) else {
            return (by == 0).then(|| self.clone());
        };
        let d = self.0[k] & 0xff;
        if d < by {
            return None;
        }
        // the factors before `v` and after it are copied as slices
        let mut out = Factors::with_capacity(self.0.len());
        out.extend_from_slice(&self.0[..k]);
        if d > by {
            out.push((v << 8) | (d - by));
        }
        out.extend_from_slice(&self.0[k + 1..]);
        Some(Mono(out))
    }

    /// self divided by the `lower` factors and multiplied by the `raise` ones in one pass, as the chain of
    /// `divide` and `mul` would give it (a partner probed by its monomial is most often absent: no
    /// intermediate monomials). None when a degree is too small or a lowered variable is absent.
    pub fn exchange(&self, lower: &[(VarId, u32)], raise: &[(VarId, u32)]) -> Option<Mono> {
        let mut f = self.0.clone();
        for &(v, by) in lower {
            let k = f.iter().position(|&p| p >> 8 == v)?;
            let d = f[k] & 0xff;
            if d < by {
                return None;
            }
            if d == by {
                f.remove(k);
            } else {
                f[k] -= by;
            }
        }
        for &(v, by) in raise {
            match f.binary_search_by_key(&v, |&p| p >> 8) {
                Ok(k) => f[k] += by,
                Err(k) => f.insert(k, (v << 8) | by),
            }
        }
        Some(Mono(f))
    }

    pub fn eval(&self, values: &[f64]) -> f64 {
        self.factors()
            .map(|(v, d)| values[v as usize].powi(d as i32))
            .product()
    }
}

/// Two sorted factor lists merged into `out` (degrees of a common variable added); returns the length.
fn merge(a: &[u32], b: &[u32], out: &mut [u32]) -> usize {
    let (mut i, mut j, mut n) = (0, 0, 0);
    while i < a.len() && j < b.len() {
        let (va, vb) = (a[i] >> 8, b[j] >> 8);
        out[n] = if va < vb {
            i += 1;
            a[i - 1]
        } else if vb < va {
            j += 1;
            b[j - 1]
        } else {
            i += 1;
            j += 1;
            a[i - 1] + (b[j - 1] & 0xff)
        };
        n += 1;
    }
    for &x in a[i..].iter().chain(&b[j..]) {
        out[n] = x;
        n += 1;
    }
    n
}

/// A polynomial: addends with distinct monomials, sorted by monomial.
#[derive(Clone, Debug, PartialEq, Default, Serialize)]
pub struct Poly {
    pub terms: Vec<(Mono, f64)>,
}

/// Unites like addends, remembering the largest contribution of each to judge cancellation.
#[derive(Default)]
pub struct Accumulator {
    map: FxHashMap<Mono, (f64, f64)>,
}

impl Accumulator {
    pub fn with_capacity(n: usize) -> Self {
        let mut map = FxHashMap::default();
        map.reserve(n);
        Accumulator { map }
    }

    #[inline]
    pub fn add(&mut self, m: Mono, k: f64) {
        let e = self.map.entry(m).or_insert((0.0, 0.0));
        e.0 += k;
        e.1 = e.1.max(k.abs());
    }

    pub fn len(&self) -> usize {
        self.map.len()
    }

    pub fn is_empty(&self) -> bool {
        self.map.is_empty()
    }

    pub fn finish(self) -> Poly {
        let (mut dropped, mut residue) = (0, 0);
        let mut terms: Vec<(Mono, f64)> = Vec::with_capacity(self.map.len());
        for (m, (k, big)) in self.map {
            if k == 0.0 || k.abs() <= CANCEL_TOL * big {
                if big != 0.0 {
                    dropped += 1;
                    residue += usize::from(k != 0.0);
                }
            } else {
                terms.push((m, k));
            }
        }
        crate::rules::numeric::note_dropped(dropped);
        crate::rules::numeric::note(Rule::Cancelled, residue);
        crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
        Poly { terms }
    }
}

impl Poly {
    pub fn zero() -> Poly {
        Poly::default()
    }

    pub fn constant(k: f64) -> Poly {
        if k == 0.0 {
            Poly::zero()
        } else {
            Poly {
                terms: vec![(Mono::one(), k)],
            }
        }
    }

    pub fn var(v: VarId) -> Poly {
        Poly {
            terms: vec![(Mono::var(v, 1), 1.0)],
        }
    }

    pub fn from_terms(terms: impl IntoIterator<Item = (Mono, f64)>) -> Poly {
        let mut acc = Accumulator::default();
        for (m, k) in terms {
            acc.add(m, k);
        }
        acc.finish()
    }

    pub fn len(&self) -> usize {
        self.terms.len()
    }

    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The constant value, if the polynomial is a constant.
    pub fn as_constant(&self) -> Option<f64> {
        match self.terms.as_slice() {
            [] => Some(0.0),
            [(m, k)] if m.is_one() => Some(*k),
            _ => None,
        }
    }

    pub fn scale(&self, s: f64) -> Poly {
        if s == 0.0 {
            return Poly::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(m, k)| (m.clone(), k * s)).collect(),
        }
    }

    pub fn neg(&self) -> Poly {
        self.scale(-1.0)
    }

    /// self + s * other, merging sorted addends.
    pub fn add_scaled(&self, other: &Poly, s: f64) -> Poly {
        let (a, b) = (&self.terms, &other.terms);
        let mut terms = Vec::with_capacity(a.len() + b.len());
        let (mut dropped, mut residue) = (0, 0);
        let (mut i, mut j) = (0, 0);
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    terms.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    terms.push((b[j].0.clone(), s * b[j].1));
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let (x, y) = (a[i].1, s * b[j].1);
                    let k = x + y;
                    if k.abs() > CANCEL_TOL * x.abs().max(y.abs()) {
                        terms.push((a[i].0.clone(), k));
                    } else {
                        dropped += 1;
                        residue += usize::from(k != 0.0);
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        terms.extend(a[i..].iter().cloned());
        terms.extend(b[j..].iter().map(|(m, k)| (m.clone(), s * k)));
        crate::rules::numeric::note_dropped(dropped);
        crate::rules::numeric::note(Rule::Cancelled, residue);
        Poly { terms }
    }

    pub fn add(&self, other: &Poly) -> Poly {
        self.add_scaled(other, 1.0)
    }

    pub fn sub(&self, other: &Poly) -> Poly {
        self.add_scaled(other, -1.0)
    }

    pub fn mul(&self, other: &Poly) -> Poly {
        // with no limit the product always completes
        self.mul_limited(other, usize::MAX).unwrap_or_default()
    }

    /// The product, or `Err(size)` as soon as it holds more than `max_len` addends (the accumulator never
    /// reserves more than the limit, whatever the operands' sizes).
    pub fn mul_limited(&self, other: &Poly, max_len: usize) -> std::result::Result<Poly, usize> {
        self.mul_ticking(other, max_len, &mut |_| true)
            .map_err(|e| e.unwrap_or(0))
    }

    /// `mul_limited` that calls `tick(products done)` every `PROGRESS_TICK` term products; `Err(None)` when a tick
    /// returns false (cancelled), `Err(Some(size))` over `max_len`.
    pub fn mul_ticking(
        &self,
        other: &Poly,
        max_len: usize,
        tick: &mut dyn FnMut(u64) -> bool,
    ) -> std::result::Result<Poly, Option<usize>> {
        if let Some(k) = self.as_constant() {
            return Ok(other.scale(k));
        }
        if let Some(k) = other.as_constant() {
            return Ok(self.scale(k));
        }
        let reserve = self
            .len()
            .saturating_mul(other.len())
            .min(max_len)
            .min(1 << 16);
        let mut acc = Accumulator::with_capacity(reserve);
        let (mut done, mut next) = (0u64, PROGRESS_TICK);
        for (ma, ka) in &self.terms {
            for (mb, kb) in &other.terms {
                acc.add(ma.mul(mb), ka * kb);
            }
            if acc.len() > max_len {
                return Err(Some(acc.len()));
            }
            done += other.len() as u64;
            if done >= next {
                next = done + PROGRESS_TICK;
                if !tick(done) {
                    return Err(None);
                }
            }
        }
        Ok(acc.finish())
    }

    pub fn eval(&self, values: &[f64]) -> f64 {
        self.terms.iter().map(|(m, k)| k * m.eval(values)).sum()
    }

    /// The largest degree of any one variable in any addend.
    pub fn max_degree(&self) -> u32 {
        self.terms
            .iter()
            .flat_map(|(m, _)| m.factors().map(|(_, d)| d))
            .max()
            .unwrap_or(0)
    }

    /// Number of factors summed over addends (with multiplicity).
    pub fn factor_count(&self) -> usize {
        self.terms.iter().map(|(m, _)| m.degree() as usize).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `exchange` against the chain of `divide` and `mul` it stands for, over small random monomials.
    #[test]
    fn exchange_is_divide_then_mul() {
        let mut s: u64 = 0x2545_f491_4f6c_dd1d;
        let mut next = |n: u32| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s % u64::from(n)) as u32
        };
        for _ in 0..5000 {
            let m = Mono::from_factors((0..next(6)).map(|_| (next(8), 1 + next(3))).collect());
            let lower: Vec<(VarId, u32)> =
                (0..1 + next(2)).map(|_| (next(8), 1 + next(2))).collect();
            let raise: Vec<(VarId, u32)> =
                (0..1 + next(2)).map(|_| (next(8), 1 + next(2))).collect();
            // distinct lowered variables, as the identities use it
            if lower.len() == 2 && lower[0].0 == lower[1].0 {
                continue;
            }
            let mut chain = Some(m.clone());
            for &(v, by) in &lower {
                chain =
                    chain.and_then(|c| (c.degree_of(v) >= 1).then(|| c.divide(v, by)).flatten());
            }
            let chain = chain.map(|c| raise.iter().fold(c, |c, &(v, by)| c.mul(&Mono::var(v, by))));
            assert_eq!(
                m.exchange(&lower, &raise),
                chain,
                "{m:?} / {lower:?} * {raise:?}"
            );
        }
    }
}
