//! Polynomials over the sines and cosines of compound angles rewritten over each joint's own sine and cosine, a
//! cosine to degree at most 1 (c^2 = 1 - s^2): one way of writing each trigonometric polynomial. Phase 3 writes
//! products as sums of compound angles (c3 c5 - s3 s5 is c35), which ties joints together: at joint 3's level
//! of `reduce::levels` a coefficient holding c35 still depends on q3, and the basis of that level misses what
//! the recursion shares. An angle sum_j m_j q_j + delta is written over theta_j = q_j + offset_j, the model's
//! single angle of joint j, by the sum formulas; an angle with a multiplier that is not a small integer, or a
//! joint without a single angle among the model's variables, stays a variable of its own. Exact algebra: like
//! terms are united, and a sum that cancels to rounding (`CANCEL_TOL` of its largest contribution) is dropped;
//! neither that nor a right angle snapped is tallied (the result is a candidate form, checked at random states
//! before it competes).

use crate::expr::fxhash::FxHashMap;
use crate::expr::symbols::exact_cos;
use crate::expr::symbols::exact_sin;
use crate::expr::{Mono, Poly, Symbols, Var, VarId};
use crate::rules::limits::MAX_EXPANDED_MULTIPLE;
use crate::rules::numeric::CANCEL_TOL;

/// Terms of a polynomial being formed, in any order.
type Sum = Vec<(Mono, f64)>;

/// Terms as a map while they are formed.
type Terms = FxHashMap<Mono, (f64, f64)>;

/// Each joint's single angle: its sine and cosine variables and its offset, by DOF.
struct Singles {
    by_dof: FxHashMap<u16, (VarId, VarId, f64)>,
    /// the cosine variable of each single angle and its sine
    cos_to_sin: FxHashMap<VarId, VarId>,
    /// the sine and cosine variables of the single angles
    vars: FxHashMap<VarId, ()>,
}

fn singles(symbols: &Symbols) -> Singles {
    let mut sin_of: FxHashMap<u32, VarId> = FxHashMap::default();
    let mut cos_of: FxHashMap<u32, VarId> = FxHashMap::default();
    for v in 0..symbols.len() as VarId {
        match *symbols.var(v) {
            Var::Sin(a) => {
                sin_of.insert(a, v);
            }
            Var::Cos(a) => {
                cos_of.insert(a, v);
            }
            _ => {}
        }
    }
    let mut by_dof = FxHashMap::default();
    let mut cos_to_sin = FxHashMap::default();
    let mut vars = FxHashMap::default();
    let mut angles: Vec<u32> = sin_of.keys().copied().collect();
    crate::rules::sort::sort(&mut angles);
    for a in angles {
        let angle = symbols.angle(a);
        let (Some(&s), Some(&c)) = (sin_of.get(&a), cos_of.get(&a)) else {
            continue;
        };
        if let [(dof, 1.0)] = angle.terms[..] {
            if let std::collections::hash_map::Entry::Vacant(e) = by_dof.entry(dof) {
                e.insert((s, c, angle.offset));
                cos_to_sin.insert(c, s);
                vars.insert(s, ());
                vars.insert(c, ());
            }
        }
    }
    Singles {
        by_dof,
        cos_to_sin,
        vars,
    }
}

/// The polynomials over the single angles, or `None` when nothing would change or the result would have more
/// than `max_terms` terms.
pub fn rewrite(
    polys: &[Poly],
    symbols: &Symbols,
    max_terms: usize,
    keep_chains: bool,
) -> Option<Vec<Poly>> {
    let singles = singles(symbols);
    // each compound sine and cosine variable that can be written over the single angles
    let mut expansion: FxHashMap<VarId, Sum> = FxHashMap::default();
    for v in 0..symbols.len() as VarId {
        let Some((a, sine)) = symbols.trig_of(v) else {
            continue;
        };
        if singles.vars.contains_key(&v) || (keep_chains && is_chain(symbols, a)) {
            continue;
        }
        if let Some((s, c)) = sum_formula(symbols, a, &singles) {
            expansion.insert(v, if sine { s } else { c });
        }
    }
    let changes = polys.iter().any(|p| {
        p.terms.iter().any(|(m, _)| {
            m.factors().any(|(v, d)| {
                expansion.contains_key(&v) || (d >= 2 && singles.cos_to_sin.contains_key(&v))
            })
        })
    });
    if !changes {
        return None;
    }
    let mut total = 0;
    let mut out = Vec::with_capacity(polys.len());
    for p in polys {
        let mut acc: Terms = FxHashMap::default();
        for (m, k) in &p.terms {
            let mut prod: Sum = vec![(Mono::one(), *k)];
            for (v, d) in m.factors() {
                let factor: Sum = match expansion.get(&v) {
                    Some(e) => e.clone(),
                    None => vec![(Mono::var(v, 1), 1.0)],
                };
                for _ in 0..d {
                    prod = canonical(&multiply(&prod, &factor), &singles);
                }
                if prod.len() > max_terms {
                    return None;
                }
            }
            for (pm, pk) in prod {
                add(&mut acc, pm, pk);
            }
            if acc.len() > max_terms {
                return None;
            }
        }
        let poly = finish(acc);
        total += poly.terms.len();
        if total > max_terms {
            return None;
        }
        out.push(poly);
    }
    Some(out)
}

/// Whether angle `a` is q_j + q_(j+1) + ... (a sum of consecutive joints, as parallel axes make: the PUMA's q2 +
/// q3 is the orientation of its third body).
fn is_chain(symbols: &Symbols, a: u32) -> bool {
    let t = &symbols.angle(a).terms;
    t.len() >= 2 && t.iter().all(|&(_, m)| m == 1.0) && t.windows(2).all(|w| w[1].0 == w[0].0 + 1)
}

/// sin and cos of angle `a` over the single angles, or `None` where it cannot be written so.
fn sum_formula(symbols: &Symbols, a: u32, singles: &Singles) -> Option<(Sum, Sum)> {
    let angle = symbols.angle(a);
    // the angle is sum_j m_j theta_j + delta with theta_j = q_j + offset_j
    let mut delta = angle.offset;
    let mut parts = Vec::new();
    for &(dof, m) in &angle.terms {
        let &(s, c, off) = singles.by_dof.get(&dof)?;
        if m.fract() != 0.0 || m.abs() > MAX_EXPANDED_MULTIPLE {
            return None;
        }
        delta -= m * off;
        parts.push((s, c, m as i64));
    }
    // delta is rounding away from a right angle where the offsets are right angles: exact_sin snaps it, and
    // counts that; a candidate form's snaps are not the model's (the form is checked at random states)
    let ((sd, cd), _) = crate::rules::numeric::tallied(|| (exact_sin(delta), exact_cos(delta)));
    let mut sin: Sum = constant(sd);
    let mut cos: Sum = constant(cd);
    for (s, c, m) in parts {
        let (sm, cm) = multiple(s, c, m, singles);
        let new_sin = sum(&multiply(&sin, &cm), &multiply(&cos, &sm), 1.0);
        let new_cos = sum(&multiply(&cos, &cm), &multiply(&sin, &sm), -1.0);
        sin = canonical(&new_sin, singles);
        cos = canonical(&new_cos, singles);
    }
    Some((sin, cos))
}

/// sin(m theta), cos(m theta) over s = sin theta, c = cos theta.
fn multiple(s: VarId, c: VarId, m: i64, singles: &Singles) -> (Sum, Sum) {
    let one_s = vec![(Mono::var(s, 1), 1.0)];
    let one_c = vec![(Mono::var(c, 1), 1.0)];
    let (mut sk, mut ck) = (constant(0.0), constant(1.0));
    for _ in 0..m.unsigned_abs() {
        let ns = sum(&multiply(&sk, &one_c), &multiply(&ck, &one_s), 1.0);
        let nc = sum(&multiply(&ck, &one_c), &multiply(&sk, &one_s), -1.0);
        sk = canonical(&ns, singles);
        ck = canonical(&nc, singles);
    }
    if m < 0 {
        sk = sk.into_iter().map(|(mm, k)| (mm, -k)).collect();
    }
    (sk, ck)
}

fn constant(k: f64) -> Sum {
    if k == 0.0 {
        Vec::new()
    } else {
        vec![(Mono::one(), k)]
    }
}

fn add(acc: &mut Terms, m: Mono, k: f64) {
    let e = acc.entry(m).or_insert((0.0, 0.0));
    e.0 += k;
    e.1 = e.1.max(k.abs());
}

fn finish(acc: Terms) -> Poly {
    let mut terms: Sum = acc
        .into_iter()
        .filter(|(_, (k, big))| *k != 0.0 && k.abs() > CANCEL_TOL * big)
        .map(|(m, (k, _))| (m, k))
        .collect();
    crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
    Poly { terms }
}

fn multiply(a: &[(Mono, f64)], b: &[(Mono, f64)]) -> Sum {
    let mut acc: Terms = FxHashMap::default();
    for (ma, ka) in a {
        for (mb, kb) in b {
            add(&mut acc, ma.mul(mb), ka * kb);
        }
    }
    finish(acc).terms
}

fn sum(a: &[(Mono, f64)], b: &[(Mono, f64)], sign: f64) -> Sum {
    let mut acc: Terms = FxHashMap::default();
    for (m, k) in a {
        add(&mut acc, m.clone(), *k);
    }
    for (m, k) in b {
        add(&mut acc, m.clone(), sign * k);
    }
    finish(acc).terms
}

/// Every single cosine to degree at most 1: c^(2i + r) = c^r (1 - s^2)^i.
fn canonical(terms: &[(Mono, f64)], singles: &Singles) -> Sum {
    let mut acc: Terms = FxHashMap::default();
    for (m, k) in terms {
        if !m
            .factors()
            .any(|(v, d)| d >= 2 && singles.cos_to_sin.contains_key(&v))
        {
            add(&mut acc, m.clone(), *k);
            continue;
        }
        let mut prod: Sum = vec![(Mono::one(), *k)];
        for (v, d) in m.factors() {
            match singles.cos_to_sin.get(&v) {
                Some(&s) if d >= 2 => {
                    let one_minus_s2 = vec![(Mono::one(), 1.0), (Mono::var(s, 2), -1.0)];
                    for _ in 0..d / 2 {
                        prod = multiply(&prod, &one_minus_s2);
                    }
                    if d % 2 == 1 {
                        prod = multiply(&prod, &[(Mono::var(v, 1), 1.0)]);
                    }
                }
                _ => prod = multiply(&prod, &[(Mono::var(v, d), 1.0)]),
            }
        }
        for (pm, pk) in prod {
            add(&mut acc, pm, pk);
        }
    }
    finish(acc).terms
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::symbols::Trig;
    use crate::expr::Angle;

    fn var(t: Trig) -> Poly {
        match t {
            Trig::Var(sign, v) => Poly::var(v).scale(sign),
            Trig::Const(k) => Poly::constant(k),
        }
    }

    /// By the sum formulas and s^2 + c^2 = 1, each of these is zero: cos(q3 + q5) - (c3 c5 - s3 s5),
    /// sin(2 q1 - q2 + 0.3) against its expansion over theta2 = q2 + 0.2 (the model's single angle of joint 2
    /// has an offset), s3^2 + c3^2 - 1; a sum of consecutive joints stays a variable when chains are kept.
    #[test]
    fn compound_angles_are_written_over_each_joints_own_angle() {
        let mut sy = Symbols::default();
        let mut single = |dof: u16, offset: f64| {
            let a = Angle::joint(dof, 1.0, offset);
            (var(sy.sin(a.clone())), var(sy.cos(a)))
        };
        let (s1, c1) = single(1, 0.0);
        let (s2, c2) = single(2, 0.2);
        let (s3, c3) = single(3, 0.0);
        let (s5, c5) = single(5, 0.0);
        let c35 = var(sy.cos(Angle {
            terms: vec![(3, 1.0), (5, 1.0)],
            offset: 0.0,
        }));
        let mixed = var(sy.sin(Angle {
            terms: vec![(1, 2.0), (2, -1.0)],
            offset: 0.3,
        }));
        let s23 = var(sy.sin(Angle {
            terms: vec![(2, 1.0), (3, 1.0)],
            offset: 0.0,
        }));
        // sin(2 q1 - theta2 + 0.5) with sin 2q1 = 2 s1 c1, cos 2q1 = 1 - 2 s1^2
        let (s2q1, c2q1) = (
            s1.mul(&c1).scale(2.0),
            Poly::constant(1.0).sub(&s1.mul(&s1).scale(2.0)),
        );
        let (sd, cd) = (0.5f64.sin(), 0.5f64.cos());
        let a_sin = s2q1.mul(&c2).sub(&c2q1.mul(&s2)); // sin(2q1 - theta2)
        let a_cos = c2q1.mul(&c2).add(&s2q1.mul(&s2));
        let expanded = a_sin.scale(cd).add(&a_cos.scale(sd));
        let zeros = [
            c35.sub(&c3.mul(&c5).sub(&s3.mul(&s5))),
            mixed.sub(&expanded),
            s3.mul(&s3).add(&c3.mul(&c3)).sub(&Poly::constant(1.0)),
        ];
        let out = rewrite(&zeros, &sy, 1000, false).expect("there is something to rewrite");
        for (i, p) in out.iter().enumerate() {
            assert!(
                p.terms.iter().all(|t| t.1.abs() < 1e-14),
                "{i}: {p:?} is not zero"
            );
        }
        let kept = rewrite(std::slice::from_ref(&s23), &sy, 1000, true);
        assert!(kept.is_none(), "q2 + q3 is a chain: {kept:?}");
        let written = rewrite(std::slice::from_ref(&s23), &sy, 1000, false).unwrap();
        assert_eq!(written[0].terms.len(), 4, "{:?}", written[0]);
    }
}
