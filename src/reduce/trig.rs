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
use crate::expr::poly::{Accumulator, CANCEL_TOL};
use crate::expr::symbols::Trig;
use crate::expr::{Mono, Poly, Symbols, VarId};

/// Two coefficients are equal (or opposite) when they differ by less than this, relative to the larger.
pub const COEF_EQ_TOL: f64 = 1e-10;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= COEF_EQ_TOL * a.abs().max(b.abs())
}

/// What an identity does to a pair: the two addends go, these come.
struct Rewrite {
    remove: [Mono; 2],
    add: Vec<(Mono, f64)>,
}

/// The working set: monomial -> coefficient.
struct Work<'a> {
    map: FxHashMap<Mono, f64>,
    symbols: &'a mut Symbols,
    applied: usize,
}

/// A trig factor of a monomial: (var, angle number, is sine).
fn trig_factors(m: &Mono, symbols: &Symbols) -> Vec<(VarId, u32, bool)> {
    m.factors()
        .filter_map(|(v, _)| symbols.trig_of(v).map(|(a, s)| (v, a, s)))
        .collect()
}

impl Work<'_> {
    fn sin_cos_var(&mut self, angle: u32, sine: bool) -> VarId {
        let a = self.symbols.angle(angle).clone();
        let t = if sine {
            self.symbols.sin(a)
        } else {
            self.symbols.cos(a)
        };
        match t {
            Trig::Var(_, id) => id,
            Trig::Const(_) => unreachable!("an interned angle has a joint term"),
        }
    }

    /// sin or cos of x + sign*y, as (coefficient, monomial factor).
    fn trig_of_combination(
        &mut self,
        x: u32,
        y: u32,
        sign: f64,
        sine: bool,
    ) -> (f64, Option<VarId>) {
        let a = self.symbols.angle(x).combine(self.symbols.angle(y), sign);
        let t = if sine {
            self.symbols.sin(a)
        } else {
            self.symbols.cos(a)
        };
        match t {
            Trig::Var(s, id) => (s, Some(id)),
            Trig::Const(c) => (c, None),
        }
    }

    /// Try the identities on the addend `m` with factor pair (f1, f2); `exact`: only the one-addend forms.
    fn rewrite_for(&mut self, m: &Mono, k1: f64, exact: bool) -> Option<Rewrite> {
        let tf = trig_factors(m, self.symbols);
        for i in 0..tf.len() {
            for j in i..tf.len() {
                let (v1, a1, s1) = tf[i];
                let (v2, a2, s2) = tf[j];
                if i == j && m.degree_of(v1) < 2 {
                    continue;
                }
                // M: the remaining factors
                let rest = if i == j {
                    m.divide(v1, 2)?
                } else {
                    m.divide(v1, 1)?.divide(v2, 1)?
                };
                if a1 == a2 {
                    // sin x sin x with partner cos x cos x (only the sin² addend looks, so each pair is seen once)
                    if !(s1 && s2) {
                        continue;
                    }
                    let c = self.sin_cos_var(a1, false);
                    let partner = rest.mul(&Mono::var(c, 2));
                    let Some(&k2) = self.map.get(&partner) else {
                        continue;
                    };
                    if same(k1, k2) {
                        return Some(Rewrite {
                            remove: [m.clone(), partner],
                            add: vec![(rest, k1)],
                        });
                    }
                    if !exact {
                        // k1 s² + k2 c² = k2 + (k1 - k2) s²
                        let s = self.sin_cos_var(a1, true);
                        return Some(Rewrite {
                            remove: [m.clone(), partner],
                            add: vec![(rest.clone(), k2), (rest.mul(&Mono::var(s, 2)), k1 - k2)],
                        });
                    }
                    continue;
                }
                // distinct angles: orient so that this addend is sin x cos y (or cos x cos y)
                let (x, y) = if s1 || !s2 { (a1, a2) } else { (a2, a1) };
                let (sx, cx) = (self.sin_cos_var(x, true), self.sin_cos_var(x, false));
                let sy = self.sin_cos_var(y, true);
                match (s1, s2) {
                    (true, false) | (false, true) => {
                        // partner cos x sin y
                        let partner = rest.mul(&Mono::var(cx, 1)).mul(&Mono::var(sy, 1));
                        let Some(&k2) = self.map.get(&partner) else {
                            continue;
                        };
                        // k1 sx cy + k2 cx sy = (k1+k2)/2 sin(x+y) + (k1-k2)/2 sin(x-y)
                        let plus = (k1 + k2) / 2.0;
                        let minus = (k1 - k2) / 2.0;
                        let is_one = same(k1, k2) || same(k1, -k2);
                        if exact && !is_one {
                            continue;
                        }
                        let mut add = Vec::new();
                        for (coef, sign) in [(plus, 1.0), (minus, -1.0)] {
                            if coef.abs() <= COEF_EQ_TOL * k1.abs().max(k2.abs()) {
                                continue;
                            }
                            let (s, var) = self.trig_of_combination(x, y, sign, true);
                            if let Some(v) = var {
                                add.push((rest.mul(&Mono::var(v, 1)), s * coef));
                            } else if s != 0.0 {
                                add.push((rest.clone(), s * coef));
                            }
                        }
                        return Some(Rewrite {
                            remove: [m.clone(), partner],
                            add,
                        });
                    }
                    (false, false) => {
                        // cos x cos y with partner sin x sin y
                        let partner = rest.mul(&Mono::var(sx, 1)).mul(&Mono::var(sy, 1));
                        let Some(&k2) = self.map.get(&partner) else {
                            continue;
                        };
                        // k1 cx cy + k2 sx sy = (k1-k2)/2 cos(x+y) + (k1+k2)/2 cos(x-y)
                        let plus = (k1 - k2) / 2.0;
                        let minus = (k1 + k2) / 2.0;
                        let is_one = same(k1, k2) || same(k1, -k2);
                        if exact && !is_one {
                            continue;
                        }
                        let mut add = Vec::new();
                        for (coef, sign) in [(plus, 1.0), (minus, -1.0)] {
                            if coef.abs() <= COEF_EQ_TOL * k1.abs().max(k2.abs()) {
                                continue;
                            }
                            let (s, var) = self.trig_of_combination(x, y, sign, false);
                            if let Some(v) = var {
                                add.push((rest.mul(&Mono::var(v, 1)), s * coef));
                            } else if s != 0.0 {
                                add.push((rest.clone(), s * coef));
                            }
                        }
                        return Some(Rewrite {
                            remove: [m.clone(), partner],
                            add,
                        });
                    }
                    (true, true) => continue,
                }
            }
        }
        None
    }

    fn apply(&mut self, r: Rewrite) {
        let big = r
            .remove
            .iter()
            .map(|m| self.map.get(m).copied().unwrap_or(0.0).abs())
            .fold(0.0, f64::max);
        for m in &r.remove {
            self.map.remove(m);
        }
        for (m, k) in r.add {
            let e = self.map.entry(m.clone()).or_insert(0.0);
            let before = *e;
            *e += k;
            if e.abs() <= CANCEL_TOL * before.abs().max(k.abs()).max(big * COEF_EQ_TOL) {
                self.map.remove(&m);
            }
        }
        self.applied += 1;
    }

    /// One stage to its fixed point.
    fn run(&mut self, exact: bool) -> bool {
        let mut any = false;
        loop {
            let mut keys: Vec<Mono> = self.map.keys().cloned().collect();
            keys.sort_unstable();
            let mut changed = false;
            for m in keys {
                let Some(&k) = self.map.get(&m) else { continue };
                if let Some(r) = self.rewrite_for(&m, k, exact) {
                    self.apply(r);
                    changed = true;
                    if !exact {
                        // after one unequal rewrite, go back to the exact stage
                        return true;
                    }
                }
            }
            if !changed {
                return any;
            }
            any = true;
        }
    }
}

/// Statistics of one elimination.
#[derive(Clone, Copy, Debug, Default)]
pub struct TrigStats {
    pub identities: usize,
}

/// Eliminate the identities from `p` to a fixed point.
pub fn eliminate(p: &Poly, symbols: &mut Symbols) -> (Poly, TrigStats) {
    let mut w = Work {
        map: p.terms.iter().cloned().collect(),
        symbols,
        applied: 0,
    };
    loop {
        w.run(true);
        if !w.run(false) {
            break;
        }
    }
    let applied = w.applied;
    let mut acc = Accumulator::with_capacity(w.map.len());
    for (m, k) in w.map {
        acc.add(m, k);
    }
    let mut out = acc.finish(0);
    out.dropped = p.dropped;
    (
        out,
        TrigStats {
            identities: applied,
        },
    )
}

/// A pair of addends that an identity above still matches (any coefficients), if there is one.
pub fn applicable(p: &Poly, symbols: &mut Symbols) -> Option<String> {
    let mut w = Work {
        map: p.terms.iter().cloned().collect(),
        symbols,
        applied: 0,
    };
    let mut keys: Vec<Mono> = w.map.keys().cloned().collect();
    keys.sort_unstable();
    for m in keys {
        let k = w.map[&m];
        if let Some(r) = w.rewrite_for(&m, k, false) {
            return Some(format!("{:?} and {:?}", r.remove[0], r.remove[1]));
        }
    }
    None
}
