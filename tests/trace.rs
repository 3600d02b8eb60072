//! The trace of phase 3 (`symdyn trace`, the page's `#trace`): replaying its steps on the developed polynomial
//! (remove the two addends compared, and the others a product-to-sum collapse took, add what the identity
//! produced, unite like addends) gives exactly the
//! reduced polynomial; the planar 2R's H11 shows the sin^2 + cos^2 = 1 step the textbook derivation has.
#![cfg(not(target_family = "wasm"))]

use std::collections::HashMap;
use symdyn::expr::trig;
use symdyn::expr::Mono;
use symdyn::{generate_developed, Options};

fn replay(robot: &str, name: &str) -> usize {
    let urdf = symdyn::robot::bundled::robot(robot).expect("bundled");
    let mut m = generate_developed(urdf, &Options::default()).expect("develops");
    let e = m.expression(name).expect("expression").clone();
    let (reduced, stats, steps) =
        trig::eliminate_traced(&e.developed, &mut m.symbols, &symdyn::Limits::default());
    assert_eq!(
        steps.len(),
        stats.identities,
        "{robot} {name}: one step per identity"
    );
    let mut work: HashMap<Mono, f64> = e.developed.terms.iter().cloned().collect();
    for (i, s) in steps.iter().enumerate() {
        for (mono, k) in s.pair.iter().chain(&s.also) {
            let have = work
                .remove(mono)
                .unwrap_or_else(|| panic!("step {i}: {mono:?} not there"));
            assert_eq!(have, *k, "step {i}: coefficient of the compared addend");
        }
        for (mono, k) in &s.produced {
            *work.entry(mono.clone()).or_insert(0.0) += k;
        }
        for (mono, after) in &s.united {
            let now = work.get(mono).copied().unwrap_or(0.0);
            if *after == 0.0 {
                assert!(now.abs() < 1e-9, "step {i}: a cancelled addend left {now}");
                work.remove(mono);
            } else {
                assert!(
                    (now - after).abs() <= 1e-12 * after.abs(),
                    "step {i}: united"
                );
            }
        }
    }
    work.retain(|_, k| k.abs() > 1e-12);
    let want: HashMap<Mono, f64> = reduced.terms.iter().cloned().collect();
    assert_eq!(
        work.len(),
        want.len(),
        "{robot} {name}: addends after the replay"
    );
    for (mono, k) in &want {
        let got = work.get(mono).copied().unwrap_or(f64::NAN);
        assert!(
            (got - k).abs() <= 1e-12 * k.abs().max(1.0),
            "{robot} {name}: {mono:?} {got} vs {k}"
        );
    }
    steps.len()
}

#[test]
fn replaying_the_trace_gives_the_reduced_form() {
    assert!(replay("planar2r", "H11") >= 1);
    assert!(replay("puma560", "H22") > 10);
    assert!(replay("puma560", "P2") > 100);
    assert!(replay("stanford", "H11") > 1);
    assert!(replay("puma560", "hG2") > 1);
}

#[test]
fn puma_hg2_collapses_its_c2_addends_in_product_to_sum_form() {
    // by hand (gravity on link 2): h_G,2 has c2 in one addend only once reduced; the pairwise identities alone
    // left c2, c2 s3^2, c3 cos(q2 - q3) and cos(q2 + 2 q3), which the collapse takes together
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let mut m = symdyn::generate(urdf, &Options::default()).unwrap();
    let t = symdyn::export::trace::trace(&mut m, "hG2").expect("traces");
    let step = t
        .steps
        .iter()
        .find(|s| s.identity == trig::COLLAPSE)
        .expect("a product-to-sum step");
    assert!(
        !step.also.is_empty(),
        "a collapse takes more than two addends"
    );
    let developed = m.expression("hG2").unwrap().developed.clone();
    let (reduced, _) = trig::eliminate(&developed, &mut m.symbols, &symdyn::Limits::default());
    let trig_of = |v| {
        m.symbols
            .trig_of(v)
            .map(|(a, s)| (s, m.symbols.angle(a).terms.clone()))
    };
    let c2: Vec<_> = reduced
        .terms
        .iter()
        .filter(|(mono, _)| {
            let f: Vec<_> = mono.factors().collect();
            f.len() == 1 && trig_of(f[0].0) == Some((false, vec![(1, 1.0)]))
        })
        .collect();
    assert_eq!(c2.len(), 1, "{reduced:?}");
    // the textbook's form: c2, s2, s23, c23 (links 2 and 3), c4 s5 c23 and c5 s23 (the wrist's centre of mass)
    assert_eq!(reduced.len(), 6, "{reduced:?}");
    assert_eq!(t.reduced_addends, reduced.len());
}

#[test]
fn planar_2r_h11_uses_sin2_plus_cos2() {
    let urdf = symdyn::robot::bundled::robot("planar2r").unwrap();
    let mut m = symdyn::generate(urdf, &Options::default()).unwrap();
    let t = symdyn::export::trace::trace(&mut m, "H11").expect("traces");
    let step = t
        .steps
        .iter()
        .find(|s| s.identity == "sin^2 + cos^2 = 1")
        .expect("a sin^2 + cos^2 = 1 step");
    // the two addends compared carry s_2^2 and c_2^2 with the same coefficient
    assert!(step.compared[0].contains("s_{2}^{2}") || step.compared[1].contains("s_{2}^{2}"));
    assert!(step.compared[0].contains("c_{2}^{2}") || step.compared[1].contains("c_{2}^{2}"));
    assert_eq!(t.counts["sin^2 + cos^2 = 1"], 1);
    assert_eq!(t.developed_addends, 4);
    assert_eq!(t.reduced_addends, 2);
    let e = symdyn::export::trace::trace(&mut m, "H9").expect_err("no such expression");
    assert!(e.to_string().contains("H9"), "{e}");
}
