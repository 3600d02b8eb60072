//! The trace of phase 3 (`symdyn trace`, the page's `#trace`): replaying its steps on the developed polynomial
//! (remove the two addends compared, add what the identity produced, unite like addends) gives exactly the
//! reduced polynomial; the planar 2R's H11 shows the sin^2 + cos^2 = 1 step the textbook derivation has.
#![cfg(not(target_family = "wasm"))]

use std::collections::HashMap;
use symdyn::expr::Mono;
use symdyn::reduce::trig;
use symdyn::{generate_developed, Options};

fn replay(robot: &str, name: &str) -> usize {
    let urdf = symdyn::bundled::robot(robot).expect("bundled");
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
        for (mono, k) in &s.pair {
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
}

#[test]
fn planar_2r_h11_uses_sin2_plus_cos2() {
    let urdf = symdyn::bundled::robot("planar2r").unwrap();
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
