//! The limits of the rewriting loops (`Limits`): a deadline stops development and reduction with that reason
//! recorded per expression (never an abort, never a wrong number), and the counted limits (identity rounds,
//! angle table, phase-4 memo and Horner depth) cut the work short while every value stays Pinocchio's.
//! A deadline of 0 ms has passed at its first look at the clock; the one positive deadline is far below the
//! Panda arm's full development (seconds) and far above its first expression's, and the one time asserted is a
//! ratio to that full development in the same run.
#![cfg(not(target_family = "wasm"))]

mod common;

use common::Rng;
use std::process::Command;
use symdyn::expr::trig;
use symdyn::expr::{Poly, Symbols};
use symdyn::reduce::factor::Factorer;
use symdyn::{
    generate, generate_developed, reduce, Form, Limits, Model, Options, ReduceOptions, State,
};

const PUMA: &str = include_str!("../robots/puma560.urdf");

fn deadline(ms: u64) -> Options {
    Options {
        deadline_ms: Some(ms),
        ..Options::default()
    }
}

/// tau, M, g of `m` at the fixture's states equal Pinocchio's.
fn matches_pinocchio(ctx: &str, m: &Model, fx: &common::Fixture, form: Form) {
    for (k, r) in fx.states.iter().enumerate() {
        let d = m.eval(&r.state(), None, form).expect("evaluates");
        common::assert_vec(&format!("{ctx} state {k} tau"), &d.tau, &r.tau);
        common::assert_vec(&format!("{ctx} state {k} g"), &d.g, &r.g);
    }
}

#[test]
fn a_deadline_stops_development_of_a_big_robot_with_that_reason() {
    let (urdf, fx) = reference!("g1");
    let g =
        generate(urdf, &deadline(0)).expect("generates (the recursion is not under the deadline)");
    let fx = fx.reordered(&g.dof_names());
    let r = reduce(&g, &ReduceOptions::default()).expect("a deadline is an outcome, not an error");
    assert!(
        r.expressions.is_empty(),
        "nothing is developed past a deadline of 0 ms"
    );
    assert!(
        !r.undeveloped.is_empty(),
        "the expressions tried are recorded"
    );
    for u in &r.undeveloped {
        assert_eq!(u.reason, "deadline", "{}: {}", u.name, u.message);
        assert!(
            u.message.contains("deadline of 0 ms") && u.message.contains(&u.name),
            "{}: the message names the limit and the expression: {}",
            u.name,
            u.message
        );
    }
    // the statistics say so, and the recursion still stands in with Pinocchio's numbers
    let json = symdyn::model::stats::report(&r);
    let reasons: Vec<&str> = json["expressions"]
        .as_array()
        .expect("expressions")
        .iter()
        .map(|e| e["reason"].as_str().unwrap_or("none"))
        .collect();
    assert!(
        !reasons.is_empty() && reasons.iter().all(|&x| x == "deadline"),
        "{reasons:?}"
    );
    assert_eq!(json["limits"]["deadline_ms"], 0);
    matches_pinocchio("g1 past its deadline", &r, &fx, Form::Graph);
    // without a deadline the same robot develops its expressions (the default has none)
    assert_eq!(Options::default().deadline_ms, None);
}

#[test]
fn a_deadline_is_looked_at_during_the_development() {
    // a clock looked at only on entry would develop everything or nothing
    let (urdf, fx) = reference!("panda_arm");
    let all = ReduceOptions {
        develop: symdyn::develop::Selection::All,
        ..ReduceOptions::default()
    };
    let g = generate(urdf, &deadline(300)).expect("generates");
    let fx = fx.reordered(&g.dof_names());
    let start = std::time::Instant::now();
    let r = reduce(&g, &all).expect("a deadline is an outcome, not an error");
    let late = start.elapsed();
    assert!(!r.expressions.is_empty(), "the cheap ones are developed");
    assert!(
        r.undeveloped.iter().any(|u| u.reason == "deadline"),
        "the rest is marked: {:?}",
        r.undeveloped.iter().map(|u| u.reason).collect::<Vec<_>>()
    );
    // what was developed is Pinocchio's: P_i is tau_i, H and h_G their entries, and a row's C_ijk (the
    // coefficients of q'_j q'_k in P_i, j <= k) give its Coriolis and centrifugal torque n_i
    let n = g.dof();
    let mut checked = [0usize; 4];
    for (k, st) in fx.states.iter().enumerate() {
        let v = r.symbols.values(&st.q, &st.dq, &st.ddq, &[], &[]);
        let mut rows = vec![(0usize, 0.0f64); n];
        for e in &r.expressions {
            let got = e.best().eval(&v);
            let (want, of, slot) = match e.kind {
                symdyn::ExprKind::P => (st.tau[e.index[0]], &st.tau, 0),
                symdyn::ExprKind::HG => (st.g[e.index[0]], &st.g, 1),
                symdyn::ExprKind::H => (st.m[e.index[0]][e.index[1]], &st.m[e.index[0]], 2),
                symdyn::ExprKind::C => {
                    let (i, j, l) = (e.index[0], e.index[1], e.index[2]);
                    rows[i].0 += 1;
                    rows[i].1 += got * st.dq[j] * st.dq[l];
                    continue;
                }
                _ => continue,
            };
            checked[slot] += 1;
            assert!(
                common::close(got, want, common::scale_of(of)),
                "state {k} {}: {got} against Pinocchio's {want}",
                e.name
            );
        }
        for (i, &(count, sum)) in rows.iter().enumerate() {
            if count == n * (n + 1) / 2 {
                checked[3] += 1;
                assert!(
                    common::close(sum, st.n[i], common::scale_of(&st.n)),
                    "state {k} row {i}: sum of C_ijk q'_j q'_k {sum} against Pinocchio's n {}",
                    st.n[i]
                );
            }
        }
    }
    assert!(
        checked.iter().filter(|&&c| c > 0).count() >= 2,
        "entries of at least two kinds are checked: {checked:?}"
    );
    // the reduced graph built past the deadline computes those expressions, and the recursion stands in for the
    // rest
    let red = r.reduction.as_ref().expect("reduced");
    for st in &fx.states {
        let v = r.symbols.values(&st.q, &st.dq, &st.ddq, &[], &[]);
        let got = red.graph.eval(&red.nodes, &v);
        let want: Vec<f64> = r.expressions.iter().map(|e| e.best().eval(&v)).collect();
        common::assert_vec("panda's reduced graph past its deadline", &got, &want);
    }
    matches_pinocchio("panda past its deadline", &r, &fx, Form::Graph);
    // returns in time: the same development without a deadline, timed in the same run, takes several times as
    // long (a ratio, so that the machine's load cancels); past its deadline the reduction builds no
    // alternatives on what is left unreduced
    let g_full = generate(urdf, &Options::default()).expect("generates");
    let start = std::time::Instant::now();
    let full = reduce(&g_full, &all).expect("reduces");
    let whole = start.elapsed();
    assert!(
        full.expressions.len() > r.expressions.len(),
        "the whole development develops more"
    );
    assert!(
        late.as_secs_f64() < 0.5 * whole.as_secs_f64(),
        "past a 300 ms deadline {late:?}, the whole development {whole:?}"
    );
}

#[test]
fn a_deadline_cuts_the_identities_short_and_keeps_the_values() {
    let (urdf, fx) = project_fixture!("robots/puma560.urdf", "puma560");
    let developed = generate_developed(urdf, &Options::default()).expect("develops");
    let fx = fx.reordered(&developed.dof_names());
    let full = reduce(&developed, &ReduceOptions::default()).unwrap();
    assert!(
        full.reduction.as_ref().unwrap().limited.is_empty(),
        "no limit hit by default"
    );
    // the same developed model, its calls now under a deadline of 0 ms
    let mut late = developed.clone();
    late.options.deadline_ms = Some(0);
    let r = reduce(&late, &ReduceOptions::default()).expect("reduces");
    let red = r.reduction.as_ref().unwrap();
    assert_eq!(
        red.limited.len(),
        r.expressions.len(),
        "every reduction cut short"
    );
    assert!(
        red.limited.iter().all(|l| l.limit == "deadline"),
        "{:?}",
        red.limited
    );
    assert_eq!(red.identities, 0);
    let json = symdyn::model::stats::report(&r);
    assert_eq!(json["reduction_limited"][0]["limit"], "deadline");
    for (e, f) in r.expressions.iter().zip(&full.expressions) {
        assert_eq!(
            e.best().terms,
            e.developed.terms,
            "{}: not rewritten",
            e.name
        );
        assert!(e.best().len() >= f.best().len(), "{}", e.name);
    }
    matches_pinocchio("puma past its deadline", &r, &fx, Form::Reduced);
    matches_pinocchio("puma reduced", &full, &fx, Form::Reduced);
}

/// The largest developed PUMA expression and the symbols it lives in.
fn puma_expression() -> (Poly, Symbols, String) {
    let m = generate_developed(PUMA, &Options::default()).unwrap();
    let e = m
        .expressions
        .iter()
        .max_by_key(|e| e.developed.len())
        .unwrap();
    (e.developed.clone(), m.symbols.clone(), e.name.clone())
}

fn agree(ctx: &str, a: &Poly, b: &Poly, s: &Symbols, dof: usize) {
    let mut rng = Rng(0x5eed_1234_abcd_ef01);
    for _ in 0..5 {
        let st: State = rng.state(dof);
        let v = s.values(&st.q, &st.dq, &st.ddq, &[], &[]);
        let (x, y) = (a.eval(&v), b.eval(&v));
        assert!(
            (x - y).abs() <= 1e-9 * x.abs().max(1.0),
            "{ctx}: {x} against {y}"
        );
    }
}

#[test]
fn identity_rounds_and_the_angle_table_are_bounded() {
    let (p, s0, name) = puma_expression();
    let free = {
        let mut s = s0.clone();
        let (r, st) = trig::eliminate(&p, &mut s, &Limits::default());
        assert_eq!(
            st.limited, None,
            "{name}: the default limits are not reached"
        );
        (r, st, s)
    };
    assert!(
        free.0.len() < p.len() && free.2.angle_count() > s0.angle_count(),
        "{name} needs new angles"
    );

    // no round at all: nothing rewritten, and said so
    let mut s = s0.clone();
    let rounds = Limits {
        max_rounds: 0,
        ..Limits::default()
    };
    let (r, st) = trig::eliminate(&p, &mut s, &rounds);
    assert_eq!((st.limited, st.identities), (Some("rounds"), 0), "{name}");
    assert_eq!(r.terms, p.terms, "{name}: zero rounds leave it as it was");

    // an angle table that cannot grow: identities that need a new angle are refused, the rest apply
    let mut s = s0.clone();
    let angles = Limits {
        max_angles: s0.angle_count(),
        ..Limits::default()
    };
    let (r, st) = trig::eliminate(&p, &mut s, &angles);
    assert_eq!(st.limited, Some("angles"), "{name}");
    assert_eq!(
        s.angle_count(),
        s0.angle_count(),
        "{name}: the table did not grow"
    );
    assert!(
        st.identities > 0 && r.len() < p.len(),
        "{name}: sin^2 + cos^2 still applies"
    );
    assert!(
        r.len() > free.0.len(),
        "{name}: less reduced than without the limit"
    );
    agree(&format!("{name} under the angle limit"), &r, &p, &s, 6);
    agree(&format!("{name} reduced"), &free.0, &p, &free.2, 6);
}

#[test]
fn phase_four_memo_and_horner_depth_are_bounded() {
    let (p, s, name) = puma_expression();
    let build = |l: &Limits| {
        let mut f = Factorer::new(&s, l);
        let node = f.build(&p);
        let c = f.graph.counts(&[node], &s);
        (f.graph, node, c.total())
    };
    let (g0, n0, cost) = build(&Limits::default());
    // depth 0: no common factor taken out by the Horner rule, a plain sum of products, dearer
    let (g1, n1, flat) = build(&Limits {
        max_depth: 0,
        ..Limits::default()
    });
    assert!(flat > cost, "{name}: Horner {cost} against plain {flat}");
    // no memo: the same graph by hash-consing alone
    let (g2, n2, _) = build(&Limits {
        max_memo: 0,
        ..Limits::default()
    });
    let mut rng = Rng(42);
    for _ in 0..5 {
        let st = rng.state(6);
        let v = s.values(&st.q, &st.dq, &st.ddq, &[], &[]);
        let want = p.eval(&v);
        for (what, g, n) in [
            ("default", &g0, n0),
            ("depth 0", &g1, n1),
            ("no memo", &g2, n2),
        ] {
            let got = g.eval(&[n], &v)[0];
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1.0),
                "{name} {what}: {got} against {want}"
            );
        }
    }
}

#[test]
fn cli_deadline_is_reported_per_expression() {
    let out = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["stats", "puma560", "--deadline", "0", "--json"])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let ex = v["expressions"].as_array().expect("expressions");
    assert!(!ex.is_empty());
    assert!(ex.iter().all(|e| e["reason"] == "deadline"), "{ex:?}");
    let text = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(["stats", "puma560", "--deadline", "0"])
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("deadline of 0 ms reached before"), "{text}");
    for bad in ["-1", "soon", "inf"] {
        let out = Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .args(["stats", "puma560", &format!("--deadline={bad}")])
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains("--deadline") && err.contains("seconds"),
            "{bad}: {err}"
        );
    }
}
