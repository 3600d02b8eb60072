//! How the sines and cosines a graph uses are computed: the angles that are *evaluated* (one vectorised
//! kernel in C and Rust, library calls elsewhere) and the compound angles *formed* from the joint angles'
//! sines and cosines by the sum formulas (sin(a + b) = sa cb + ca sb, cos(a + b) = ca cb - sa sb).
//!
//! One plan serves the operation counts (`Graph::counts`) and every emitter, so the counts stated with an
//! output are those of its code: an evaluated angle costs its `trig` values (and the mul/add of its argument,
//! once per angle), a formed one the mul/add of its formulas (the counting rule of `rules::cost`: a sine
//! or cosine of a compound angle is either one trig or, when formed from others, its mul/add).

use crate::expr::fxhash::FxHashMap;
use crate::expr::{Angle, Symbols, VarId};
use crate::rules::cost::OpCounts;

/// A compound angle is formed when its coefficients are integers summing (in absolute value) to at most
/// this, so at most 3 sum-formula steps (each at most 4 mul + 2 add, against a kernel lane of ~60
/// instructions or a libm call of ~120, measured), and when the sine and cosine of every joint angle in it
/// are used anyway (so forming never adds an evaluated value, in any language).
pub const MAX_FORMED_ORDER: f64 = 4.0;

/// A value of the plan: the sine or cosine of evaluated angle k, or the result of step k.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Val {
    Sin(usize),
    Cos(usize),
    Step(usize),
}

/// One operation of the sum formulas (negation is free, as in the counting rule).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    Mul(Val, Val),
    Add(Val, Val),
    Sub(Val, Val),
    Neg(Val),
}

/// An evaluated angle and which of its sine and cosine are used.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluated {
    pub angle: Angle,
    pub sin: bool,
    pub cos: bool,
}

#[derive(Clone, Debug, Default)]
pub struct Plan {
    pub evaluated: Vec<Evaluated>,
    pub steps: Vec<Step>,
    /// For a step that is the sine (true) or cosine of an angle: that angle.
    pub labels: Vec<Option<(Angle, bool)>>,
    /// The value of each requested trigonometric variable, in request order.
    pub values: Vec<Val>,
}

/// sign * value, a value with the sign the formulas give it.
type Signed = (f64, Val);

struct Builder<'a> {
    plan: Plan,
    eval_index: FxHashMap<crate::expr::angle::AngleKey, usize>,
    /// Sine/cosine of formed angles, by (angle, sin).
    formed: FxHashMap<(crate::expr::angle::AngleKey, bool), Val>,
    products: FxHashMap<(Val, Val), Val>,
    requested: &'a [(Angle, bool)],
}

fn unit_joint(a: &Angle) -> Option<u16> {
    match a.terms.as_slice() {
        [(d, c)] if *c == 1.0 && a.offset == 0.0 => Some(*d),
        _ => None,
    }
}

fn joint_angle(d: u16) -> Angle {
    Angle::joint(d, 1.0, 0.0)
}

/// Whether `a` can be formed from the joint angles `joints` (sorted DOFs).
fn formable(a: &Angle, joints: &[u16]) -> bool {
    unit_joint(a).is_none()
        && !a.terms.is_empty()
        && a.offset == 0.0
        && a.terms.iter().all(|t| t.1.fract() == 0.0)
        && a.terms.iter().map(|t| t.1.abs()).sum::<f64>() <= MAX_FORMED_ORDER
        && a.terms.iter().all(|t| joints.binary_search(&t.0).is_ok())
}

impl Builder<'_> {
    fn step(&mut self, s: Step, label: Option<(Angle, bool)>) -> Val {
        self.plan.steps.push(s);
        self.plan.labels.push(label);
        Val::Step(self.plan.steps.len() - 1)
    }

    fn mul(&mut self, a: Val, b: Val) -> Val {
        let k = if a <= b { (a, b) } else { (b, a) };
        if let Some(&v) = self.products.get(&k) {
            return v;
        }
        let v = self.step(Step::Mul(k.0, k.1), None);
        self.products.insert(k, v);
        v
    }

    /// x + y with their signs, labelled as the sine or cosine of `label`; the result is positive or
    /// carries its sign through a free negation.
    fn combine(&mut self, x: Signed, y: Signed, label: (Angle, bool)) -> Val {
        let l = Some(label);
        match (x.0 > 0.0, y.0 > 0.0) {
            (true, true) => self.step(Step::Add(x.1, y.1), l),
            (true, false) => self.step(Step::Sub(x.1, y.1), l),
            (false, true) => self.step(Step::Sub(y.1, x.1), l),
            (false, false) => {
                let s = self.step(Step::Add(x.1, y.1), None);
                self.step(Step::Neg(s), l)
            }
        }
    }

    fn is_available(&self, a: &Angle) -> bool {
        let k = a.key();
        self.eval_index.contains_key(&k)
            || self.formed.contains_key(&(k.clone(), true))
            || self.formed.contains_key(&(k, false))
            || self.requested.iter().any(|r| r.0 == *a)
    }

    /// sin (true) or cos of a canonical angle that is evaluated or formable.
    fn get(&mut self, a: &Angle, sin: bool) -> Val {
        let key = a.key();
        if let Some(&k) = self.eval_index.get(&key) {
            let e = &mut self.plan.evaluated[k];
            if sin {
                e.sin = true;
                return Val::Sin(k);
            }
            e.cos = true;
            return Val::Cos(k);
        }
        if let Some(&v) = self.formed.get(&(key.clone(), sin)) {
            return v;
        }
        // a = alpha + sigma q_j, peeling one unit of a term whose rest is already at hand (else the last)
        let split = |j: usize| {
            let (d, c) = a.terms[j];
            let sigma = c.signum();
            let (alpha, eps) = a.combine(&Angle::joint(d, sigma, 0.0), -1.0).0.canonical();
            (alpha, eps, sigma, d)
        };
        let j = (0..a.terms.len())
            .find(|&j| {
                let (alpha, ..) = split(j);
                alpha.terms.is_empty() || self.is_available(&alpha)
            })
            .unwrap_or(a.terms.len() - 1);
        let (alpha, eps, sigma, d) = split(j);
        let beta = joint_angle(d);
        let v = if alpha.terms.is_empty() {
            // a = sigma q_j with |sigma| = 1 cannot be compound; guarded by `formable`
            self.get(&beta, sin)
        } else if sin {
            // sin(alpha + sigma b) = eps s_alpha c_b + sigma c_alpha s_b
            let (sa, cb) = (self.get(&alpha, true), self.get(&beta, false));
            let (ca, sb) = (self.get(&alpha, false), self.get(&beta, true));
            let p1 = self.mul(sa, cb);
            let p2 = self.mul(ca, sb);
            self.combine((eps, p1), (sigma, p2), (a.clone(), true))
        } else {
            // cos(alpha + sigma b) = c_alpha c_b - sigma eps s_alpha s_b
            let (ca, cb) = (self.get(&alpha, false), self.get(&beta, false));
            let (sa, sb) = (self.get(&alpha, true), self.get(&beta, true));
            let p1 = self.mul(ca, cb);
            let p2 = self.mul(sa, sb);
            self.combine((1.0, p1), (-sigma * eps, p2), (a.clone(), false))
        };
        self.formed.insert((key, sin), v);
        v
    }
}

/// The plan for the trigonometric variables `vars` (each `Var::Sin`/`Var::Cos`; others are ignored).
pub fn plan(symbols: &Symbols, vars: &[VarId]) -> Plan {
    let requested: Vec<(Angle, bool)> = vars
        .iter()
        .filter_map(|&v| symbols.trig_of(v))
        .map(|(a, sin)| (symbols.angle(a).clone(), sin))
        .collect();
    plan_angles(&requested)
}

/// The plan for sines (true) and cosines of canonical angles.
pub fn plan_angles(requested: &[(Angle, bool)]) -> Plan {
    // joints whose sine and cosine are both used: forming from them adds no evaluated value
    let has = |d: u16, sin: bool| {
        requested
            .iter()
            .any(|r| r.1 == sin && unit_joint(&r.0) == Some(d))
    };
    let mut joints: Vec<u16> = requested
        .iter()
        .filter_map(|r| unit_joint(&r.0))
        .filter(|&d| has(d, true) && has(d, false))
        .collect();
    crate::rules::sort::sort(&mut joints);
    joints.dedup();
    let mut b = Builder {
        plan: Plan::default(),
        eval_index: FxHashMap::default(),
        formed: FxHashMap::default(),
        products: FxHashMap::default(),
        requested,
    };
    // evaluated angles first, in order of first use
    for (a, _) in requested {
        if !formable(a, &joints) && !b.eval_index.contains_key(&a.key()) {
            b.eval_index.insert(a.key(), b.plan.evaluated.len());
            b.plan.evaluated.push(Evaluated {
                angle: a.clone(),
                sin: false,
                cos: false,
            });
        }
    }
    // formed ones from the simplest up, so that a compound angle finds its parts already formed
    let mut order: Vec<usize> = (0..requested.len()).collect();
    crate::rules::sort::sort_by(&mut order, |&x, &y| {
        let w = |a: &Angle| a.terms.iter().map(|t| t.1.abs()).sum::<f64>();
        w(&requested[x].0).total_cmp(&w(&requested[y].0))
    });
    let mut values = vec![Val::Step(usize::MAX); requested.len()];
    for i in order {
        values[i] = b.get(&requested[i].0, requested[i].1);
    }
    b.plan.values = values;
    b.plan
}

impl Plan {
    /// The plan's operations by the counting rule: each evaluated sine or cosine one `trig`, the argument of
    /// each evaluated angle its adds (and muls by non-unit coefficients) once, each formula step its mul/add.
    pub fn counts(&self) -> OpCounts {
        let mut c = OpCounts::default();
        for e in &self.evaluated {
            c.trig += usize::from(e.sin) + usize::from(e.cos);
            let a = &e.angle;
            c.add += a.terms.len().saturating_sub(1)
                + usize::from(a.offset != 0.0 && !a.terms.is_empty());
            c.mul += a.terms.iter().filter(|t| t.1.abs() != 1.0).count();
        }
        for s in &self.steps {
            match s {
                Step::Mul(..) => c.mul += 1,
                Step::Add(..) | Step::Sub(..) => c.add += 1,
                Step::Neg(_) => {}
            }
        }
        c
    }

    /// Values of the evaluated sines and cosines and of every step, at joint positions `q`.
    pub fn eval(&self, q: &[f64]) -> (Vec<(f64, f64)>, Vec<f64>) {
        let ev: Vec<(f64, f64)> = self
            .evaluated
            .iter()
            .map(|e| {
                let x = e.angle.value(q);
                (x.sin(), x.cos())
            })
            .collect();
        let mut st: Vec<f64> = Vec::with_capacity(self.steps.len());
        for s in &self.steps {
            let v = |x: &Val, st: &[f64]| match *x {
                Val::Sin(k) => ev[k].0,
                Val::Cos(k) => ev[k].1,
                Val::Step(k) => st[k],
            };
            let r = match s {
                Step::Mul(a, b) => v(a, &st) * v(b, &st),
                Step::Add(a, b) => v(a, &st) + v(b, &st),
                Step::Sub(a, b) => v(a, &st) - v(b, &st),
                Step::Neg(a) => -v(a, &st),
            };
            st.push(r);
        }
        (ev, st)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ang(terms: &[(u16, f64)]) -> Angle {
        Angle {
            terms: terms.to_vec(),
            offset: 0.0,
        }
    }

    /// Every formed value equals the library's sine or cosine of its angle (an independent evaluation).
    #[test]
    fn formed_values_are_the_sines_and_cosines() {
        let j = |d| ang(&[(d, 1.0)]);
        let mut req = vec![];
        for d in 1..4 {
            req.push((j(d), true));
            req.push((j(d), false));
        }
        let compound = [
            ang(&[(1, 1.0), (2, 1.0)]),
            ang(&[(1, 1.0), (2, -1.0)]),
            ang(&[(1, 1.0), (2, 2.0)]),
            ang(&[(1, 1.0), (2, 1.0), (3, 1.0)]),
            ang(&[(1, 1.0), (2, 1.0), (3, -2.0)]),
            ang(&[(2, 2.0)]),
            ang(&[(2, 1.0), (3, -1.0)]),
        ];
        for a in &compound {
            req.push((a.clone(), true));
            req.push((a.clone(), false));
        }
        // not formable: a joint not evaluated, one whose cosine is not used, a non-integer coefficient, an
        // offset
        req.push((j(4), true));
        let kept = [
            ang(&[(1, 1.0), (5, 1.0)]),
            ang(&[(1, 1.0), (4, 1.0)]),
            ang(&[(1, 0.5), (2, 1.0)]),
            Angle {
                terms: vec![(1, 1.0), (2, 1.0)],
                offset: 0.25,
            },
        ];
        for a in &kept {
            req.push((a.clone(), true));
        }
        let p = plan_angles(&req);
        assert_eq!(p.evaluated.len(), 4 + kept.len());
        let q = [0.3, -1.1, 0.7, 2.9, -0.4, 1.3];
        let (ev, st) = p.eval(&q);
        for (i, (a, sin)) in req.iter().enumerate() {
            let x = a.value(&q);
            let want = if *sin { x.sin() } else { x.cos() };
            let got = match p.values[i] {
                Val::Sin(k) => ev[k].0,
                Val::Cos(k) => ev[k].1,
                Val::Step(k) => st[k],
            };
            assert!(
                (got - want).abs() < 1e-15,
                "{a:?} sin={sin}: {got} vs {want}"
            );
        }
        let c = p.counts();
        assert_eq!(c.trig, 7 + kept.len());
        // sin and cos of q2+q3 cost 4 mul + 2 add; every formed pair at most 3 such steps
        assert!(c.mul <= 4 * 3 * compound.len() && c.add >= 2 * compound.len());
    }

    #[test]
    fn a_sum_of_two_joints_costs_four_mul_two_add() {
        let req = vec![
            (ang(&[(1, 1.0)]), true),
            (ang(&[(1, 1.0)]), false),
            (ang(&[(2, 1.0)]), true),
            (ang(&[(2, 1.0)]), false),
            (ang(&[(1, 1.0), (2, 1.0)]), true),
            (ang(&[(1, 1.0), (2, 1.0)]), false),
        ];
        let c = plan_angles(&req).counts();
        assert_eq!((c.mul, c.add, c.trig), (4, 2, 4));
        // the double angle shares its product: sin 2a = sa ca + ca sa
        let req = vec![
            (ang(&[(1, 1.0)]), true),
            (ang(&[(1, 1.0)]), false),
            (ang(&[(1, 2.0)]), true),
        ];
        let c = plan_angles(&req).counts();
        assert_eq!((c.mul, c.add, c.trig), (1, 1, 2));
    }
}
