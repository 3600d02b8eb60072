//! Phases 3 and 4 leave every value unchanged: reduced vs developed expressions at random states (1e-10 of
//! the expression's scale, the sum of its addends' magnitudes) for every ReduceOptions variant, numeric and
//! symbolic parameters; the phase-4 graph and every output graph (P, H, hG, n, C) evaluate to the same values
//! and agree with Pinocchio (fixtures); known closed forms come out (planar 2R a + b cos q2, PUMA cos(q2+q3),
//! the difference identity); and no identity is left to apply.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use common::Rng;
use symdyn::expr::trig;
use symdyn::expr::{Angle, Mono, Poly, Symbols, Var};
use symdyn::reduce::Output;
use symdyn::{generate_developed, reduce, Form, Limits, Model, Options, ReduceOptions};

/// Sum of |addend| at `values`: the scale against which rounding in an expression is judged.
fn abs_scale(p: &Poly, values: &[f64]) -> f64 {
    p.terms
        .iter()
        .map(|(m, k)| (k * m.eval(values)).abs())
        .sum()
}

/// Trigonometric identities on and off.
const TRIG_VARIANTS: [bool; 2] = [true, false];

fn opts(symbolic: bool) -> Options {
    Options {
        symbolic,
        ..Options::default()
    }
}

/// Every check of this file on one robot in one parameter mode.
fn check_reduce(name: &str, urdf: &str, fx: &common::Fixture, symbolic: bool, variants: &[bool]) {
    let model = generate_developed(urdf, &opts(symbolic)).expect("generates");
    assert_eq!(model.dof_names(), fx.dof_names, "{name}: DOF order");
    let n = model.dof();
    for &t in variants {
        let o = ReduceOptions {
            trig: t,
            ..ReduceOptions::default()
        };
        let ctx = format!(
            "{name} {} trig={t}",
            if symbolic { "symbolic" } else { "numeric" }
        );
        let r = reduce(&model, &o).expect("reduces");
        let red = r.reduction.as_ref().expect("reduction filled");
        assert_eq!(r.expressions.len(), model.expressions.len(), "{ctx}");
        assert_eq!(
            red.nodes.len(),
            r.expressions.len(),
            "{ctx}: one node per expression"
        );
        if !t {
            assert_eq!(red.identities, 0, "{ctx}: trig off");
            for e in &r.expressions {
                assert_eq!(
                    e.best().terms,
                    e.developed.terms,
                    "{ctx} {}: trig off changed it",
                    e.name
                );
            }
        }
        // never larger
        for e in &r.expressions {
            assert!(e.reduced.is_some(), "{ctx} {}: not reduced", e.name);
            assert!(
                e.best().len() <= e.developed.len(),
                "{ctx} {}: {} addends after reduction, {} before",
                e.name,
                e.best().len(),
                e.developed.len()
            );
        }

        // reduced == developed, and the phase-4 graph == reduced, at random states
        let mut rng = Rng(0x7777 ^ n as u64);
        for k in 0..8 {
            let s = rng.state(n);
            let values = r.values(&s, None).expect("values");
            let g4 = red.graph.eval(&red.nodes, &values);
            for (e, &gv) in r.expressions.iter().zip(&g4) {
                let dev = e.developed.eval(&values);
                let rv = e.best().eval(&values);
                let sc = abs_scale(&e.developed, &values);
                assert!(
                    (rv - dev).abs() <= 1e-10 * sc + 1e-300,
                    "{ctx} state {k} {}: reduced {rv} developed {dev} (diff {:e}, scale {sc:e})",
                    e.name,
                    rv - dev
                );
                let sr = abs_scale(e.best(), &values).max(sc);
                assert!(
                    (gv - rv).abs() <= 1e-10 * sr + 1e-300,
                    "{ctx} state {k} {}: phase-4 graph {gv} reduced {rv} (diff {:e})",
                    e.name,
                    gv - rv
                );
            }
        }

        // the reduced model and every output graph agree with Pinocchio
        for (k, st) in fx.states.iter().enumerate() {
            let s = st.state();
            let d = r.eval(&s, None, Form::Reduced).expect("evaluates");
            common::assert_dynamics(&format!("{ctx} fixture state {k} reduced"), &d, st);
            let values = r.values(&s, None).expect("values");
            let row_major = |m: &[Vec<f64>]| m.iter().flatten().copied().collect::<Vec<f64>>();
            for out in &r.outputs {
                let got = out.graph.eval(&out.nodes, &values);
                let want = match out.output {
                    Output::P => st.tau.clone(),
                    Output::H => row_major(&st.m),
                    Output::HG => st.g.clone(),
                    Output::N => st.n.clone(),
                    Output::Nle => st.n.iter().zip(&st.g).map(|(a, b)| a + b).collect(),
                    Output::C => row_major(&st.c),
                    other => panic!("a tree has no {} output", other.name()),
                };
                common::assert_vec(
                    &format!(
                        "{ctx} fixture state {k} output {} ({:?})",
                        out.output.name(),
                        out.chosen
                    ),
                    &got,
                    &want,
                );
            }
            let names: Vec<&str> = r.outputs.iter().map(|o| o.output.name()).collect();
            assert_eq!(names, ["P", "H", "hG", "n", "C", "h"], "{ctx}: outputs");
        }

        // nothing left to apply
        if t {
            let symbols: Symbols = r.symbols.clone();
            let mut before = 0;
            for e in &r.expressions {
                if let Some(pair) = common::identity_pair_left(e.best(), &symbols) {
                    panic!("{ctx} {}: an identity still applies to {pair}", e.name);
                }
                before += usize::from(common::identity_pair_left(&e.developed, &symbols).is_some());
            }
            // the search finds pairs where there are some: in the developed forms (before reduction)
            if red.identities > 0 {
                assert!(
                    before > 0,
                    "{ctx}: the brute-force search finds nothing even before reduction"
                );
            }
        }
    }
}

#[test]
fn reduce_planar2r() {
    let (u, f) = project_fixture!("robots/planar2r.urdf", "planar2r");
    check_reduce("planar2r", u, &f, false, &TRIG_VARIANTS);
    check_reduce("planar2r", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_puma560_numeric() {
    let (u, f) = project_fixture!("robots/puma560.urdf", "puma560");
    check_reduce("puma560", u, &f, false, &TRIG_VARIANTS);
}

#[test]
fn reduce_puma560_symbolic() {
    let (u, f) = project_fixture!("robots/puma560.urdf", "puma560");
    check_reduce("puma560", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_stanford() {
    let (u, f) = project_fixture!("robots/stanford.urdf", "stanford");
    check_reduce("stanford", u, &f, false, &TRIG_VARIANTS);
    check_reduce("stanford", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_rx90() {
    let (u, f) = project_fixture!("robots/rx90.urdf", "rx90");
    check_reduce("rx90", u, &f, false, &TRIG_VARIANTS);
    check_reduce("rx90", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_ur5_numeric() {
    let (u, f) = reference!("ur5");
    check_reduce("ur5", u, &f, false, &TRIG_VARIANTS);
}

#[test]
fn reduce_ur5_symbolic() {
    let (u, f) = reference!("ur5");
    check_reduce("ur5", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_solo12() {
    let (u, f) = reference!("solo12");
    check_reduce("solo12", u, &f, false, &TRIG_VARIANTS);
    check_reduce("solo12", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_stress() {
    let (u, f) = project_fixture!("tests/data/stress.urdf", "stress");
    check_reduce("stress", u, &f, false, &TRIG_VARIANTS);
    check_reduce("stress", u, &f, true, &TRIG_VARIANTS);
}

#[test]
fn reduce_panda_arm() {
    let (u, f) = reference!("panda_arm");
    check_reduce("panda_arm", u, &f, false, &TRIG_VARIANTS);
}

// ---------------------------------------------------------------------------------------------------------
// Known closed forms.

/// A sin/cos variable read back: (is sine, [(dof, coefficient)], offset).
type TrigOf = (bool, Vec<(u16, f64)>, f64);

fn trig_angle(symbols: &Symbols, v: u32) -> Option<TrigOf> {
    let (a, sine) = symbols.trig_of(v)?;
    let a = symbols.angle(a);
    Some((sine, a.terms.clone(), a.offset))
}

#[test]
fn planar2r_inertia_is_a_plus_b_cos_q2() {
    // by hand (Spong): H11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2) + 2 m2 l1 lc2 cos q2,
    // H12 = I2 + m2 lc2^2 + m2 l1 lc2 cos q2, H22 = I2 + m2 lc2^2, with the URDF's numbers
    let (l1, lc1, lc2, m1, m2, i1, i2) = (0.5, 0.25, 0.2, 1.2, 0.8, 0.025, 0.0107);
    let want = [
        (
            "H11",
            i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2),
            2.0 * m2 * l1 * lc2,
        ),
        ("H12", i2 + m2 * lc2 * lc2, m2 * l1 * lc2),
        ("H22", i2 + m2 * lc2 * lc2, 0.0),
    ];
    let (u, _) = project_fixture!("robots/planar2r.urdf", "planar2r");
    let r = reduce(
        &generate_developed(u, &opts(false)).expect("generates"),
        &Default::default(),
    )
    .expect("reduces");
    for (name, a, b) in want {
        let e = r.expression(name).expect("expression exists");
        let p = e.best();
        let (mut konst, mut cos) = (0.0, 0.0);
        for (m, k) in &p.terms {
            if m.is_one() {
                konst += k;
                continue;
            }
            let f: Vec<(u32, u32)> = m.factors().collect();
            assert_eq!(f.len(), 1, "{name}: monomial {m:?} is not 1 or cos q2");
            let (v, d) = f[0];
            assert_eq!(d, 1, "{name}: {m:?} has a power (sin^2 / cos^2 left)");
            assert_eq!(
                trig_angle(&r.symbols, v),
                Some((false, vec![(1, 1.0)], 0.0)),
                "{name}: factor {:?} is not cos q2",
                r.symbols.var(v)
            );
            cos += k;
        }
        assert!(
            (konst - a).abs() <= 1e-12,
            "{name}: constant {konst}, by hand {a}"
        );
        assert!(
            (cos - b).abs() <= 1e-12,
            "{name}: cos q2 coefficient {cos}, by hand {b}"
        );
        assert!(p.len() <= 2, "{name}: {} addends", p.len());
    }
    // gravity: hG1 = g ((m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1 + q2)), hG2 = g m2 lc2 cos(q1 + q2)
    let g = 9.81;
    for (name, c1, c12) in [
        ("hG1", g * (m1 * lc1 + m2 * l1), g * m2 * lc2),
        ("hG2", 0.0, g * m2 * lc2),
    ] {
        let p = r.expression(name).expect("exists").best();
        let (mut a, mut b) = (0.0, 0.0);
        for (m, k) in &p.terms {
            let f: Vec<(u32, u32)> = m.factors().collect();
            assert_eq!(f.len(), 1, "{name}: {m:?}");
            match trig_angle(&r.symbols, f[0].0) {
                Some((false, t, o)) if t == [(0, 1.0)] && o == 0.0 => a += k,
                Some((false, t, o)) if t == [(0, 1.0), (1, 1.0)] && o == 0.0 => b += k,
                other => panic!("{name}: factor {other:?} is neither cos q1 nor cos(q1+q2)"),
            }
        }
        assert!(
            (a - c1).abs() <= 1e-12 && (b - c12).abs() <= 1e-12,
            "{name}: {a} cos q1 + {b} cos(q1+q2)"
        );
    }
}

/// No addend M sin^2 x has a partner M cos^2 x.
fn assert_no_pythagorean_pair(ctx: &str, p: &Poly, symbols: &Symbols) {
    let monos: std::collections::HashSet<&Mono> = p.terms.iter().map(|(m, _)| m).collect();
    for (m, _) in &p.terms {
        for (v, d) in m.factors() {
            if d < 2 {
                continue;
            }
            if let Some((a, true)) = symbols.trig_of(v) {
                let c = (0..symbols.len() as u32).find(|&w| *symbols.var(w) == Var::Cos(a));
                if let Some(c) = c {
                    let rest = m.divide(v, 2).expect("degree >= 2");
                    let partner = rest.mul(&Mono::var(c, 2));
                    assert!(
                        !monos.contains(&partner),
                        "{ctx}: sin^2 + cos^2 pair left in {m:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn puma560_has_compound_angles_and_no_pythagorean_pairs() {
    let (u, _) = project_fixture!("robots/puma560.urdf", "puma560");
    for symbolic in [false, true] {
        let r = reduce(
            &generate_developed(u, &opts(symbolic)).expect("generates"),
            &Default::default(),
        )
        .expect("reduces");
        let mut compound = 0;
        let mut q2q3 = false;
        for e in &r.expressions {
            assert_no_pythagorean_pair(&format!("puma560 {}", e.name), e.best(), &r.symbols);
            for (m, _) in &e.best().terms {
                for (v, _) in m.factors() {
                    if let Some((false, t, _)) = trig_angle(&r.symbols, v) {
                        if t.len() == 2 {
                            compound += 1;
                            q2q3 |= t == [(1, 1.0), (2, 1.0)];
                        }
                    }
                }
            }
        }
        assert!(
            compound > 0,
            "puma560 symbolic={symbolic}: no cos of a two-joint angle"
        );
        assert!(
            q2q3,
            "puma560 symbolic={symbolic}: cos(q2 + q3) does not appear"
        );
        let red = r.reduction.as_ref().expect("reduced");
        assert!(red.identities > 0);
        // reduction shrinks the model
        let dev = &red.phases[0].counts;
        let trig = &red.phases[1].counts;
        assert!(trig.addends < dev.addends, "{trig:?} vs {dev:?}");
    }
}

// ---------------------------------------------------------------------------------------------------------
// Identities by hand.

struct Hand {
    s: Symbols,
}

impl Hand {
    fn new() -> Hand {
        let mut s = Symbols::default();
        // q1..q4 exist
        for i in 0..4 {
            s.intern(Var::Dq(i));
        }
        Hand { s }
    }
    fn angle(terms: &[(u16, f64)]) -> Angle {
        Angle {
            terms: terms.to_vec(),
            offset: 0.0,
        }
    }
    fn sin(&mut self, t: &[(u16, f64)]) -> u32 {
        match self.s.sin(Self::angle(t)) {
            symdyn::expr::symbols::Trig::Var(sign, v) => {
                assert_eq!(sign, 1.0);
                v
            }
            c => panic!("{c:?}"),
        }
    }
    fn cos(&mut self, t: &[(u16, f64)]) -> u32 {
        match self.s.cos(Self::angle(t)) {
            symdyn::expr::symbols::Trig::Var(_, v) => v,
            c => panic!("{c:?}"),
        }
    }
    fn dq(&mut self, i: u16) -> u32 {
        self.s.intern(Var::Dq(i))
    }
    /// The sine (true) or cosine of an angle with an offset (a mimic joint's m q + offset): its variable,
    /// a sine's sign checked to be +1.
    fn trig_at(&mut self, t: &[(u16, f64)], offset: f64, sine: bool) -> u32 {
        let (a, sign) = Angle {
            terms: t.to_vec(),
            offset,
        }
        .canonical();
        match if sine { self.s.sin(a) } else { self.s.cos(a) } {
            symdyn::expr::symbols::Trig::Var(s, v) if !sine || s * sign == 1.0 => v,
            c => panic!("{c:?}"),
        }
    }
}

fn poly(terms: Vec<(Vec<(u32, u32)>, f64)>) -> Poly {
    Poly::from_terms(terms.into_iter().map(|(f, k)| (Mono::from_factors(f), k)))
}

/// p == k * (the one variable of `want`'s single factor), as (coefficient, angle, sine).
fn single(p: &Poly, s: &Symbols) -> (f64, bool, Vec<(u16, f64)>) {
    assert_eq!(p.len(), 1, "expected one addend, got {p:?}");
    let (m, k) = &p.terms[0];
    let f: Vec<(u32, u32)> = m.factors().collect();
    let trig: Vec<(u32, u32)> = f
        .iter()
        .copied()
        .filter(|(v, _)| s.trig_of(*v).is_some())
        .collect();
    assert_eq!(trig.len(), 1, "expected one trig factor, got {m:?}");
    assert_eq!(trig[0].1, 1);
    let (sine, t, _) = trig_angle(s, trig[0].0).expect("trig");
    (*k, sine, t)
}

#[test]
fn difference_identity_gives_back_the_simpler_angle() {
    // cos(q2+q3) cos q2 + sin(q2+q3) sin q2 = cos q3
    let mut h = Hand::new();
    let (c23, s23) = (h.cos(&[(1, 1.0), (2, 1.0)]), h.sin(&[(1, 1.0), (2, 1.0)]));
    let (c2, s2) = (h.cos(&[(1, 1.0)]), h.sin(&[(1, 1.0)]));
    let p = poly(vec![
        (vec![(c23, 1), (c2, 1)], 1.0),
        (vec![(s23, 1), (s2, 1)], 1.0),
    ]);
    let (r, st) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(single(&r, &h.s), (1.0, false, vec![(2, 1.0)]), "{r:?}");
    assert!(st.identities >= 1);
    assert!(common::identity_pair_left(&r, &h.s).is_none());

    // sin(q2+q3) cos q2 - cos(q2+q3) sin q2 = sin q3, with a common factor 2.5 q'1
    let mut h = Hand::new();
    let (c23, s23) = (h.cos(&[(1, 1.0), (2, 1.0)]), h.sin(&[(1, 1.0), (2, 1.0)]));
    let (c2, s2) = (h.cos(&[(1, 1.0)]), h.sin(&[(1, 1.0)]));
    let d1 = h.dq(0);
    let p = poly(vec![
        (vec![(s23, 1), (c2, 1), (d1, 1)], 2.5),
        (vec![(c23, 1), (s2, 1), (d1, 1)], -2.5),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(single(&r, &h.s), (2.5, true, vec![(2, 1.0)]), "{r:?}");
    assert_eq!(r.terms[0].0.degree_of(d1), 1);

    // sum forms, then the Pythagorean identity: 3 (s1^2 + c1^2) q'2 = 3 q'2
    let mut h = Hand::new();
    let (c1, s1) = (h.cos(&[(0, 1.0)]), h.sin(&[(0, 1.0)]));
    let d2 = h.dq(1);
    let p = poly(vec![
        (vec![(s1, 2), (d2, 1)], 3.0),
        (vec![(c1, 2), (d2, 1)], 3.0),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(r.len(), 1);
    assert_eq!(r.terms[0].1, 3.0);
    assert_eq!(r.terms[0].0, Mono::var(d2, 1));

    // cos q1 cos q2 - sin q1 sin q2 = cos(q1+q2); sin q1 cos q2 + cos q1 sin q2 = sin(q1+q2)
    let mut h = Hand::new();
    let (c1, s1, c2, s2) = (
        h.cos(&[(0, 1.0)]),
        h.sin(&[(0, 1.0)]),
        h.cos(&[(1, 1.0)]),
        h.sin(&[(1, 1.0)]),
    );
    let p = poly(vec![
        (vec![(c1, 1), (c2, 1)], 0.7),
        (vec![(s1, 1), (s2, 1)], -0.7),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(single(&r, &h.s), (0.7, false, vec![(0, 1.0), (1, 1.0)]));
    let p = poly(vec![
        (vec![(s1, 1), (c2, 1)], -1.5),
        (vec![(c1, 1), (s2, 1)], -1.5),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(single(&r, &h.s), (-1.5, true, vec![(0, 1.0), (1, 1.0)]));
}

#[test]
fn identities_chain_to_a_fixed_point_and_keep_values() {
    // c1 c2 c3 - s1 s2 c3 - c1 s2 s3 - s1 c2 s3 = cos(q1+q2) c3 - sin(q1+q2) s3 = cos(q1+q2+q3)
    let mut h = Hand::new();
    let (c1, s1, c2, s2, c3, s3) = (
        h.cos(&[(0, 1.0)]),
        h.sin(&[(0, 1.0)]),
        h.cos(&[(1, 1.0)]),
        h.sin(&[(1, 1.0)]),
        h.cos(&[(2, 1.0)]),
        h.sin(&[(2, 1.0)]),
    );
    let p = poly(vec![
        (vec![(c1, 1), (c2, 1), (c3, 1)], 1.0),
        (vec![(s1, 1), (s2, 1), (c3, 1)], -1.0),
        (vec![(c1, 1), (s2, 1), (s3, 1)], -1.0),
        (vec![(s1, 1), (c2, 1), (s3, 1)], -1.0),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(
        single(&r, &h.s),
        (1.0, false, vec![(0, 1.0), (1, 1.0), (2, 1.0)]),
        "{r:?}"
    );
    // unequal coefficients: 2 s1^2 + 5 c1^2 + 0.3 s1 c2 + 0.1 c1 s2: values kept, nothing left to apply
    let p = poly(vec![
        (vec![(s1, 2)], 2.0),
        (vec![(c1, 2)], 5.0),
        (vec![(s1, 1), (c2, 1)], 0.3),
        (vec![(c1, 1), (s2, 1)], 0.1),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert!(common::identity_pair_left(&r, &h.s).is_none(), "{r:?}");
    let mut rng = Rng(99);
    for _ in 0..50 {
        let q: Vec<f64> = (0..4).map(|_| rng.sym(3.0)).collect();
        let v = h.s.values(&q, &[0.0; 4], &[0.0; 4], &[], &[]);
        let want = 2.0 * q[0].sin().powi(2)
            + 5.0 * q[0].cos().powi(2)
            + 0.3 * q[0].sin() * q[1].cos()
            + 0.1 * q[0].cos() * q[1].sin();
        assert!(
            (r.eval(&v) - want).abs() <= 1e-13,
            "{} vs {want}",
            r.eval(&v)
        );
        assert!((p.eval(&v) - want).abs() <= 1e-13);
    }
}

#[test]
fn addends_no_pair_can_take_collapse_through_their_product_to_sum_form() {
    // The PUMA's h_G,2 kept, before the product-to-sum look (no two of them match a pairwise identity):
    // a c2 + 2b c2 s3^2 + b c3 cos(q2 - q3) + (b/2) cos(q2 + 2 q3) = (a + 3b/2) c2, by hand:
    // c2 s3^2 = c2/2 - (cos(q2 + 2q3) + cos(q2 - 2q3))/4 and c3 cos(q2 - q3) = (c2 + cos(q2 - 2q3))/2.
    let (a, b) = (21.9852891, 10.1662992);
    let mut h = Hand::new();
    let (c2, s3, c3) = (h.cos(&[(1, 1.0)]), h.sin(&[(2, 1.0)]), h.cos(&[(2, 1.0)]));
    let c2m3 = h.cos(&[(1, 1.0), (2, -1.0)]);
    let c2p23 = h.cos(&[(1, 1.0), (2, 2.0)]);
    let p = poly(vec![
        (vec![(c2, 1)], a),
        (vec![(c2, 1), (s3, 2)], 2.0 * b),
        (vec![(c3, 1), (c2m3, 1)], b),
        (vec![(c2p23, 1)], b / 2.0),
    ]);
    assert!(common::identity_pair_left(&p, &h.s).is_none(), "{p:?}");
    let (r, st) = trig::eliminate(&p, &mut h.s, &Limits::default());
    let (k, sine, angle) = single(&r, &h.s);
    assert!((k - (a + 1.5 * b)).abs() <= 1e-13 * k, "{k}");
    assert_eq!((sine, angle), (false, vec![(1, 1.0)]));
    assert!(st.identities >= 1);

    // sum to product where the half sum and half difference are angles the model has:
    // k s3 + k sin(2 q2 + q3) = 2k sin(q2 + q3) cos q2, times a common q'1
    let mut h = Hand::new();
    let (s3, s2p23, d1) = (h.sin(&[(2, 1.0)]), h.sin(&[(1, 2.0), (2, 1.0)]), h.dq(0));
    let (s23, c2) = (h.sin(&[(1, 1.0), (2, 1.0)]), h.cos(&[(1, 1.0)]));
    let p = poly(vec![
        (vec![(s3, 1), (d1, 1)], -0.3849),
        (vec![(s2p23, 1), (d1, 1)], -0.3849),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!(
        r.terms[0].0,
        Mono::from_factors(vec![(s23, 1), (c2, 1), (d1, 1)])
    );
    assert!((r.terms[0].1 + 2.0 * 0.3849).abs() <= 1e-15, "{r:?}");

    // a double angle through its half, joining the constant: k - k cos(2q2 + 2q3) = 2k sin^2(q2 + q3);
    // and three addends that are one: 1e-4 s2^2 c3^2 + 1.5e-4 c2 s3 s23 + 5e-5 c2 s3 sin(q2 - q3)
    // = 1e-4 s23^2 (H11 of the PUMA, times s4^2)
    let mut h = Hand::new();
    let (s2, c2, s3, c3) = (
        h.sin(&[(1, 1.0)]),
        h.cos(&[(1, 1.0)]),
        h.sin(&[(2, 1.0)]),
        h.cos(&[(2, 1.0)]),
    );
    let (s23, s2m3, s4) = (
        h.sin(&[(1, 1.0), (2, 1.0)]),
        h.sin(&[(1, 1.0), (2, -1.0)]),
        h.sin(&[(3, 1.0)]),
    );
    let p = poly(vec![
        (vec![(s2, 2), (c3, 2), (s4, 2)], 1e-4),
        (vec![(c2, 1), (s3, 1), (s23, 1), (s4, 2)], 1.5e-4),
        (vec![(c2, 1), (s3, 1), (s2m3, 1), (s4, 2)], 5e-5),
    ]);
    assert!(common::identity_pair_left(&p, &h.s).is_none(), "{p:?}");
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!(r.terms[0].0, Mono::from_factors(vec![(s23, 2), (s4, 2)]));
    assert!((r.terms[0].1 - 1e-4).abs() <= 1e-18, "{r:?}");
    let mut rng = Rng(7);
    for _ in 0..50 {
        let q: Vec<f64> = (0..4).map(|_| rng.sym(3.0)).collect();
        let v = h.s.values(&q, &[0.0; 4], &[0.0; 4], &[], &[]);
        let want = 1e-4 * (q[1] + q[2]).sin().powi(2) * q[3].sin().powi(2);
        assert!(
            (p.eval(&v) - want).abs() <= 1e-18,
            "{} vs {want}",
            p.eval(&v)
        );
    }
}

#[test]
fn a_square_and_its_unit_partner_become_one_addend_in_the_pairwise_pass() {
    // k c3 q'1 s2^2 - k c3 q'1 = -k c3 q'1 c2^2 and k s3^2 c2^2 - k s3^2 = -k s3^2 s2^2 (degrees differ by 2:
    // no pair of equal degree), each one step of its own in the trace, not a product-to-sum collapse
    let mut h = Hand::new();
    let (s2, c2, s3, c3, d1) = (
        h.sin(&[(1, 1.0)]),
        h.cos(&[(1, 1.0)]),
        h.sin(&[(2, 1.0)]),
        h.cos(&[(2, 1.0)]),
        h.dq(0),
    );
    let k = 0.731;
    let p = poly(vec![
        (vec![(c3, 1), (d1, 1), (s2, 2)], k),
        (vec![(c3, 1), (d1, 1)], -k),
        (vec![(s3, 2), (c2, 2)], 2.0 * k),
        (vec![(s3, 2)], -2.0 * k),
    ]);
    let (r, _, steps) = trig::eliminate_traced(&p, &mut h.s, &Limits::default());
    let want = poly(vec![
        (vec![(c3, 1), (d1, 1), (c2, 2)], -k),
        (vec![(s3, 2), (s2, 2)], -2.0 * k),
    ]);
    assert_eq!(r, want, "{steps:?}");
    let mut names: Vec<&str> = steps.iter().map(|s| s.identity).collect();
    names.sort_unstable();
    assert_eq!(names, [trig::UNIT_COS, trig::UNIT_SIN], "{names:?}");
}

#[test]
fn double_angles_collapse_through_halves_with_offsets_and_mimic_multipliers() {
    // The third sum above with q2 a mimic joint's angle u = m q1 + o (m = 1/2, o = 0.3, as a URDF's
    // <mimic multiplier offset> gives): 1e-4 su^2 c3^2 + 1.5e-4 cu s3 sin(u + q3) + 5e-5 cu s3 sin(u - q3)
    // = 1e-4 sin^2(u + q3), by hand as before; its product-to-sum form holds cos(2u + 2q3), whose half has the
    // offset o and the multiplier 1/2.
    let (m, o) = (0.5, 0.3);
    let mut h = Hand::new();
    let (su, cu) = (
        h.trig_at(&[(0, m)], o, true),
        h.trig_at(&[(0, m)], o, false),
    );
    let (s3, c3) = (h.sin(&[(2, 1.0)]), h.cos(&[(2, 1.0)]));
    let (sup3, sum3) = (
        h.trig_at(&[(0, m), (2, 1.0)], o, true),
        h.trig_at(&[(0, m), (2, -1.0)], o, true),
    );
    let p = poly(vec![
        (vec![(su, 2), (c3, 2)], 1e-4),
        (vec![(cu, 1), (s3, 1), (sup3, 1)], 1.5e-4),
        (vec![(cu, 1), (s3, 1), (sum3, 1)], 5e-5),
    ]);
    assert!(common::identity_pair_left(&p, &h.s).is_none(), "{p:?}");
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    assert_eq!(r.len(), 1, "{r:?}");
    assert_eq!(r.terms[0].0, Mono::from_factors(vec![(sup3, 2)]));
    assert!((r.terms[0].1 - 1e-4).abs() <= 1e-18, "{r:?}");

    // and the model's own angles kept where a half would be no angle of the model: 2k s_u c_u c3
    // + k sin(2u + q3) + k sin(2u - q3) = 3k sin 2u c3 = (3k/2) (sin(2u + q3) + sin(2u - q3)), two addends
    // (sin 2u is no angle of the model, nor its product form)
    let mut h = Hand::new();
    let (su, cu, c3) = (
        h.trig_at(&[(0, m)], o, true),
        h.trig_at(&[(0, m)], o, false),
        h.cos(&[(2, 1.0)]),
    );
    let s2u3 = h.trig_at(&[(0, 2.0 * m), (2, 1.0)], 2.0 * o, true);
    let s2um3 = h.trig_at(&[(0, 2.0 * m), (2, -1.0)], 2.0 * o, true);
    let k = 0.125;
    let p = poly(vec![
        (vec![(su, 1), (cu, 1), (c3, 1)], 2.0 * k),
        (vec![(s2u3, 1)], k),
        (vec![(s2um3, 1)], k),
    ]);
    let (r, _) = trig::eliminate(&p, &mut h.s, &Limits::default());
    let mut rng = Rng(11);
    for _ in 0..50 {
        let q: Vec<f64> = (0..4).map(|_| rng.sym(3.0)).collect();
        let v = h.s.values(&q, &[0.0; 4], &[0.0; 4], &[], &[]);
        let u = m * q[0] + o;
        let want = 3.0 * k * (2.0 * u).sin() * q[2].cos();
        assert!(
            (r.eval(&v) - want).abs() <= 1e-15,
            "{} vs {want}",
            r.eval(&v)
        );
        assert!((p.eval(&v) - want).abs() <= 1e-15);
    }
    assert_eq!(r.len(), 2, "{r:?}");
}

#[test]
fn closed_forms_meet_the_recursion_where_the_collapse_leaves_the_textbook_forms() {
    // issue 13's target "closed H and h_G at or below the recursion": the PUMA's numeric h_G and the ur5's
    // numeric H are now below their recursions in mul and in add, and exported closed (the values of both
    // forms against Pinocchio are checked by check_reduce and by every exported language)
    let puma = project_fixture!("robots/puma560.urdf", "puma560").0;
    let ur5 = reference!("ur5").0;
    for (name, urdf, o) in [("puma560", puma, Output::HG), ("ur5", ur5, Output::H)] {
        let m = reduce(
            &generate_developed(urdf, &opts(false)).unwrap(),
            &Default::default(),
        )
        .unwrap();
        let c = m.outputs.iter().find(|c| c.output == o).expect("output");
        let (closed, rec) = (
            c.closed.expect("closed form"),
            c.recursive.expect("recursion"),
        );
        let ctx = format!("{name} {o:?}: closed {closed:?}, recursive {rec:?}");
        assert!(closed.mul <= rec.mul && closed.add <= rec.add, "{ctx}");
        assert_eq!(c.chosen, symdyn::reduce::Choice::Closed, "{ctx}");
    }
}

#[test]
fn reduced_model_is_a_model() {
    // reduce is a function of its input: the input is untouched, reducing twice gives the same expressions
    let (u, _) = project_fixture!("robots/stanford.urdf", "stanford");
    let m: Model = generate_developed(u, &opts(false)).expect("generates");
    let r1 = reduce(&m, &Default::default()).expect("reduces");
    assert!(m.reduction.is_none());
    assert!(m.expressions.iter().all(|e| e.reduced.is_none()));
    let r2 = reduce(&m, &Default::default()).expect("reduces");
    for (a, b) in r1.expressions.iter().zip(&r2.expressions) {
        assert_eq!(
            a.best().terms,
            b.best().terms,
            "{}: not deterministic",
            a.name
        );
    }
}

/// A robot's numeric model, developed and reduced.
fn reduced_numeric(urdf: &str) -> Model {
    reduce(
        &generate_developed(urdf, &opts(false)).unwrap(),
        &Default::default(),
    )
    .unwrap()
}

/// The output's exported graph computes what its recursion computes, at six random states.
fn assert_computes_its_recursion(m: &Model, o: Output, rng: &mut Rng) {
    let c = m.outputs.iter().find(|c| c.output == o).unwrap();
    let (rg, rn) = c.recursive_form();
    for k in 0..6 {
        let s = rng.state(m.dof());
        let values = m.values(&s, None).expect("values");
        let got = c.graph.eval(&c.nodes, &values);
        let want = rg.eval(rn, &values);
        common::assert_vec(&format!("state {k} {o:?} ({:?})", c.chosen), &got, &want);
    }
}

#[test]
fn a_mixed_output_takes_entries_from_both_forms_only_where_that_is_cheaper() {
    // the stress tree with mimic joints, its C: some entries are cheaper closed than from the recursion (the
    // choice per part of an output); the mixed C is cheaper than both pure forms and computes what the
    // recursion computes (both are checked against Pinocchio by check_reduce and by every exported language).
    // The stress tree without mimics has its whole C closed since its levels' combinations are exact.
    let m = reduced_numeric(project_fixture!("tests/data/stress_mimic.urdf", "stress_mimic").0);
    let c = m.outputs.iter().find(|c| c.output == Output::C).unwrap();
    assert_eq!(c.chosen, symdyn::reduce::Choice::Mixed, "{:?}", c.mixed);
    let (mixed, closed_entries) = c.mixed.clone().expect("the mixed form's cost");
    for pure in [c.closed.unwrap(), c.recursive.unwrap()] {
        assert!(
            mixed.mul + mixed.add < pure.mul + pure.add,
            "mixed {mixed:?} against {pure:?}"
        );
    }
    let n = m.dof();
    assert!(!closed_entries.is_empty() && closed_entries.len() < n * n);
    assert_computes_its_recursion(&m, Output::C, &mut Rng(0x4d49_5845));
}

/// Issue 13's targets for H and h_G on the 7-DOF arms: built level by level (`reduce::levels`: at each joint the
/// coefficients of all entries in one basis, as the recursion carries gravity and composite inertias from frame
/// to frame) over each joint's own sine and cosine (`reduce::single_angles`: phase 3's c35 ties joints 3 and 5
/// together), the iiwa's closed H costs less than its recursion in mul and in add and the panda_arm's closed
/// h_G too; both are exported, and so is the iiwa's h_G since its constant 0.3078 goes down to the 0.3078 c6 and
/// 0.3078 s6 already computed (`constant_sinking`: 37/19 -> 36/19 against 36/20). The panda_arm's H costs at
/// most the 192/197 its closed form had when it was the exported one (its values: check_reduce, against
/// Pinocchio). Each closed form computes what its recursion computes. (Horner rule alone: iiwa H 353/204, h_G 55/21; panda_arm
/// H 1615/1108, h_G 98/41.)
#[test]
fn the_seven_dof_arms_closed_h_and_h_g_are_at_their_recursions() {
    let mut rng = Rng(0x4847_3737);
    let iiwa = reduced_numeric(reference!("iiwa").0);
    let panda = reduced_numeric(reference!("panda_arm").0);
    let out = |m: &Model, o: Output| {
        let c = m.outputs.iter().find(|c| c.output == o).unwrap().clone();
        let (closed, rec) = (c.closed.unwrap(), c.recursive.unwrap());
        (c.chosen, closed, rec)
    };
    for (name, m, o) in [
        ("iiwa", &iiwa, Output::H),
        ("iiwa", &iiwa, Output::HG),
        ("panda_arm", &panda, Output::HG),
    ] {
        let (chosen, closed, rec) = out(m, o);
        assert!(
            closed.mul <= rec.mul && closed.add <= rec.add,
            "{name} {o:?}: closed {closed:?} against the recursion's {rec:?}"
        );
        assert_eq!(chosen, symdyn::reduce::Choice::Closed, "{name} {o:?}");
        assert_computes_its_recursion(m, o, &mut rng);
    }
    // the panda_arm's H: its recursion (201/171 since a - b is built as -(b - a)) is now below the closed
    // form's 192/197 that was exported before; whichever is chosen costs no more than that
    let c = panda
        .outputs
        .iter()
        .find(|c| c.output == Output::H)
        .unwrap();
    let chosen = match c.chosen {
        symdyn::reduce::Choice::Closed => c.closed.unwrap(),
        _ => c.recursive.unwrap(),
    };
    assert!(
        chosen.mul + chosen.add <= 192 + 197,
        "panda_arm H: {:?} {chosen:?} against the closed form's 192/197",
        c.chosen
    );
}

/// Issue 13's targets for H and h_G: with the sub-sums its entries share computed once (`reduce::shared`: H22,
/// H23 and H33 share four terms, H12 and H13 nine), the PUMA's closed H costs no more than its recursion in
/// mul and in add, and so does its closed h_G; both are the forms exported and compute what the recursion
/// computes (the closed forms are also checked against Pinocchio by check_reduce and by every exported
/// language). With the chain's order of the Horner rule (`factor::chain_priority`) its closed C is below the
/// recursion of C and exported; its closed P costs at most 2.15× the recursion's mul + add (3.7× before the
/// chain's order, 2.26× with it, 2.12× built level by level: `reduce::levels`).
#[test]
fn the_pumas_closed_h_hg_and_c_are_at_or_below_their_recursions() {
    let m = reduced_numeric(project_fixture!("robots/puma560.urdf", "puma560").0);
    let out = |o: Output| m.outputs.iter().find(|c| c.output == o).unwrap();
    let mut rng = Rng(0x5348_4152);
    for o in [Output::H, Output::HG, Output::C] {
        let c = out(o);
        let (closed, rec) = (c.closed.unwrap(), c.recursive.unwrap());
        assert!(
            closed.mul <= rec.mul && closed.add <= rec.add,
            "{o:?}: closed {closed:?} against the recursion's {rec:?}"
        );
        assert_eq!(c.chosen, symdyn::reduce::Choice::Closed, "{o:?}");
        assert_computes_its_recursion(&m, o, &mut rng);
    }
    let p = out(Output::P);
    let (closed, rec) = (p.closed.unwrap(), p.recursive.unwrap());
    assert!(
        100 * (closed.mul + closed.add) <= 215 * (rec.mul + rec.add),
        "P: closed {closed:?} against the recursion's {rec:?}"
    );
}

/// `reduce::shared` computes each entry it is given, whatever the entries share, in every build: the reduced
/// expressions of the PUMA's H and C with some entries repeated (as H's lower triangle repeats its upper one),
/// and entries that share no term (the chain's order alone), evaluated as polynomials at random states, are
/// the truth.
#[test]
fn shared_sub_sums_compute_every_entry() {
    let m = reduced_numeric(project_fixture!("robots/puma560.urdf", "puma560").0);
    let mut rng = Rng(0x5355_4d53);
    for kind in [symdyn::ExprKind::H, symdyn::ExprKind::C] {
        let mut polys: Vec<Poly> = m.expressions_of(kind).map(|e| e.best().clone()).collect();
        polys.insert(3, polys[1].clone());
        polys.push(polys[0].clone());
        // entry i's i-th term alone: no term in two entries
        let singles: Vec<Poly> = polys
            .iter()
            .filter(|p| !p.terms.is_empty())
            .take(4)
            .enumerate()
            .map(|(i, p)| Poly {
                terms: vec![p.terms[i.min(p.terms.len() - 1)].clone()],
            })
            .collect();
        for (label, polys, builds) in [("shared", &polys, 4), ("single terms", &singles, 1)] {
            let forms = symdyn::reduce::shared::forms(
                polys,
                &m.symbols,
                &m.limits(),
                &symdyn::reduce::factor::chain_priority(&m.symbols, m.dof()),
            );
            assert_eq!(forms.len(), builds, "{kind:?} {label}: the builds made");
            for (fi, (g, nodes)) in forms.iter().enumerate() {
                assert_eq!(nodes.len(), polys.len());
                for k in 0..4 {
                    let s = rng.state(6);
                    let values = m.values(&s, None).expect("values");
                    let got = g.eval(nodes, &values);
                    let want: Vec<f64> = polys.iter().map(|p| p.eval(&values)).collect();
                    common::assert_vec(
                        &format!("{kind:?} {label} build {fi} state {k}"),
                        &got,
                        &want,
                    );
                }
            }
        }
    }
}
