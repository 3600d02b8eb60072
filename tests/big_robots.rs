//! Robots too large to develop whole: the Unitree G1 humanoid (29 DOF) and the TIAGo dual (101 DOF), both from
//! example-robot-data. Their model is the recursion alone; it, its exported C (gcc -std=c99 -Wall -Wextra -Werror) and
//! `symdyn eval` agree with Pinocchio at the reference states (reordered by joint name: Pinocchio orders a
//! link's children by joint name, symdyn by declaration).
#![cfg(not(target_family = "wasm"))]

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::reduce::Output;
use symdyn::{generate, Form, Model, Options};

fn model_and_fixture(urdf: &str, fx: common::Fixture) -> (Model, common::Fixture) {
    let m = generate(urdf, &Options::default()).expect("generates");
    let fx = fx.reordered(&m.dof_names());
    (m, fx)
}

fn g1() -> (Model, common::Fixture) {
    let (u, f) = reference!("g1");
    model_and_fixture(u, f)
}

fn tiago() -> (Model, common::Fixture) {
    let (u, f) = reference!("tiago_dual");
    model_and_fixture(u, f)
}

fn rows(v: &[f64], n: usize) -> Vec<Vec<f64>> {
    v.chunks(n).map(|r| r.to_vec()).collect()
}

/// Every output's function graph (what export emits) agrees with Pinocchio.
fn outputs_agree(label: &str, m: &Model, fx: &common::Fixture) {
    let n = m.dof();
    assert_eq!(m.outputs.len(), Output::ALL.len(), "{label}: every output");
    for (k, st) in fx.states.iter().enumerate() {
        let values = m.values(&st.state(), None).expect("values");
        for o in &m.outputs {
            let got = o.graph.eval(&o.nodes, &values);
            let ctx = format!("{label} state {k} output {}", o.output.name());
            match o.output {
                Output::P => common::assert_vec(&ctx, &got, &st.tau),
                Output::H => common::assert_mat(&ctx, &rows(&got, n), &st.m),
                Output::HG => common::assert_vec(&ctx, &got, &st.g),
                Output::N => common::assert_vec(&ctx, &got, &st.n),
                Output::C => common::assert_mat(&ctx, &rows(&got, n), &st.c),
                Output::Nle => {
                    let h: Vec<f64> = st.n.iter().zip(&st.g).map(|(a, b)| a + b).collect();
                    common::assert_vec(&ctx, &got, &h)
                }
                other => panic!("{label}: a tree has no {} output", other.name()),
            }
        }
    }
}

#[test]
fn g1_recursion_and_graph_match_pinocchio() {
    let (m, fx) = g1();
    assert_eq!(m.dof(), 29);
    assert!(m.expressions.is_empty(), "generate develops nothing");
    outputs_agree("g1", &m, &fx);
    for (k, st) in fx.states.iter().enumerate() {
        let d = m.eval(&st.state(), None, Form::Graph).expect("evaluates");
        common::assert_dynamics(&format!("g1 state {k} graph"), &d, st);
    }
}

#[test]
fn tiago_dual_recursion_matches_pinocchio() {
    let (m, fx) = tiago();
    assert_eq!(m.dof(), 101);
    outputs_agree("tiago_dual", &m, &fx);
    let st = &fx.states[0];
    let d = m.eval(&st.state(), None, Form::Graph).expect("evaluates");
    common::assert_dynamics("tiago_dual state 0 graph", &d, st);
}

fn out_dir(label: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/export-tests/big")
        .join(label);
    std::fs::create_dir_all(&d).expect("create test dir");
    d
}

fn nums(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The C of every output, compiled with warnings as errors and run at the reference states.
fn c_code_agrees(label: &str, m: &Model, fx: &common::Fixture) {
    let d = out_dir(label);
    let p = names::prefix(&m.robot.name);
    let (n, s) = (m.dof(), fx.states.len());
    let code = |t| export::export(m, t, &ExportOptions::default()).expect("export");
    std::fs::write(d.join(export::c::header_name(m)), code(Target::CHeader)).unwrap();
    std::fs::write(d.join("dynamics.c"), code(Target::C)).unwrap();
    let table = |pick: fn(&common::RefState) -> &Vec<f64>| {
        let r: Vec<String> = fx
            .states
            .iter()
            .map(|x| format!("{{{}}}", nums(pick(x))))
            .collect();
        format!("{{{}}}", r.join(", "))
    };
    let mut drv = format!(
        "#include <stdio.h>\n#include \"{}\"\n",
        export::c::header_name(m)
    );
    drv += &format!("static const double Q[{s}][{n}] = {};\n", table(|x| &x.q));
    drv += &format!("static const double DQ[{s}][{n}] = {};\n", table(|x| &x.dq));
    drv += &format!(
        "static const double DDQ[{s}][{n}] = {};\n",
        table(|x| &x.ddq)
    );
    drv += "static double H[NN], C[NN];\n";
    drv += "static void pr(const char *l, const double *v, int m)\n{\n    printf(\"%s\", l);\n    for (int i = 0; i < m; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n";
    drv += &format!(
        "int main(void)\n{{\n    for (int k = 0; k < {s}; k++) {{\n        double tau[{n}], g[{n}], n[{n}], h[{n}];\n        {p}_inverse_dynamics(Q[k], DQ[k], DDQ[k], tau);\n        {p}_inertia_matrix(Q[k], H);\n        {p}_gravity(Q[k], g);\n        {p}_coriolis(Q[k], DQ[k], n);\n        {p}_christoffel(Q[k], DQ[k], C);\n        {p}_nonlinear_effects(Q[k], DQ[k], h);\n        pr(\"tau\", tau, {n}); pr(\"M\", H, NN); pr(\"g\", g, {n}); pr(\"n\", n, {n}); pr(\"C\", C, NN); pr(\"h\", h, {n});\n    }}\n    return 0;\n}}\n"
    );
    std::fs::write(d.join("main.c"), drv.replace("NN", &(n * n).to_string())).unwrap();
    let o = Command::new("gcc")
        .current_dir(&d)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-O0"])
        .args(["dynamics.c", "main.c", "-o", "main", "-lm"])
        .output()
        .expect("gcc runs");
    assert!(
        o.status.success(),
        "gcc {label}: {}",
        String::from_utf8_lossy(&o.stderr)
            .chars()
            .take(3000)
            .collect::<String>()
    );
    let o = Command::new(d.join("main")).output().expect("driver runs");
    assert!(o.status.success(), "{label} driver failed");
    let text = String::from_utf8_lossy(&o.stdout);
    let lines = common::printed_rows(&text);
    assert_eq!(lines.len(), 6 * s, "{label}: printed lines");
    for (k, st) in fx.states.iter().enumerate() {
        let ctx = format!("{label} C code state {k}");
        let l = &lines[6 * k..6 * k + 6];
        common::assert_vec(&format!("{ctx} tau"), &l[0], &st.tau);
        common::assert_mat(&format!("{ctx} M"), &rows(&l[1], n), &st.m);
        common::assert_vec(&format!("{ctx} g"), &l[2], &st.g);
        common::assert_vec(&format!("{ctx} n"), &l[3], &st.n);
        common::assert_mat(&format!("{ctx} C"), &rows(&l[4], n), &st.c);
        let h: Vec<f64> = st.n.iter().zip(&st.g).map(|(a, b)| a + b).collect();
        common::assert_vec(&format!("{ctx} h"), &l[5], &h);
    }
}

#[test]
fn g1_c_code_compiles_and_matches_pinocchio() {
    if !common::have_tool("gcc") {
        return;
    }
    let (m, fx) = g1();
    c_code_agrees("g1", &m, &fx);
}

#[test]
fn tiago_dual_c_code_compiles_and_matches_pinocchio() {
    if !common::have_tool("gcc") {
        return;
    }
    let (m, fx) = tiago();
    c_code_agrees("tiago_dual", &m, &fx);
}

#[test]
fn development_is_per_expression_and_bounded() {
    // the G1 develops its distal expressions and its waist's, far larger; a small budget leaves the waist's
    // undeveloped and nothing else
    let (mut m, fx) = g1();
    m.develop_selection(
        &symdyn::Selection::Outputs(vec![Output::HG]),
        &mut |_, _, _| true,
    )
    .expect("develops what it can");
    let distal = m
        .expression("hG29")
        .expect("the last wrist's gravity term is developed");
    let values = m.values(&fx.states[0].state(), None).expect("values");
    let want = fx.states[0].g[28];
    let got = distal.developed.eval(&values);
    assert!(
        common::close(got, want, want.abs()),
        "hG29: {got} vs {want}"
    );
    // the waist joints carry both arms: far larger than the wrist
    let waist = m
        .expression("hG13")
        .expect("the waist's gravity term is developed under the default budget")
        .developed
        .len();
    assert!(waist > 100 * distal.developed.len(), "hG13 {waist} addends");
    // a small budget leaves it undeveloped, with the reason, and the recursion still exports
    let mut small = generate(
        reference!("g1").0,
        &Options {
            max_addends: 2000,
            ..Options::default()
        },
    )
    .expect("generates");
    small
        .develop_selection(
            &symdyn::Selection::Outputs(vec![Output::HG]),
            &mut |_, _, _| true,
        )
        .expect("develops what it can");
    let why = small
        .not_developed("hG13")
        .expect("hG13 is over 2000 addends");
    assert!(matches!(why.reason, "budget" | "work"), "{why:?}");
    assert!(why.message.contains("hG13"), "{}", why.message);
    assert!(small.expression("hG29").is_some());
    let r = symdyn::reduce(
        &small,
        &symdyn::ReduceOptions {
            develop: symdyn::Selection::None,
            ..Default::default()
        },
    )
    .expect("reduces what is developed");
    let hg = r.outputs.iter().find(|o| o.output == Output::HG).unwrap();
    assert!(hg.closed.is_none(), "no closed h_G without hG13");
    assert_eq!(hg.chosen, symdyn::reduce::Choice::Recursive);
}

/// The forward dynamics as exported, against Pinocchio: tau = rnea(q, q', q'') at each reference state gives
/// its q'' back. On the TIAGo dual's long chains the articulated-body recursion is kept, cheaper than the LTDL of
/// H alone (which gives the same q'').
#[test]
fn forward_dynamics_inverts_pinocchios_rnea_on_the_big_robots() {
    for (label, (m, fx)) in [("g1", g1()), ("tiago_dual", tiago())] {
        let p = symdyn::pipeline::prepare(&m, &[Output::FD], false)
            .expect("prepares")
            .model;
        let mut symbols = p.symbols.clone();
        let ltdl = symdyn::recursion::motion::forward_dynamics_code(
            &p.outputs,
            None,
            None,
            None,
            &mut symbols,
        )
        .expect("LTDL");
        for (k, st) in fx.states.iter().enumerate() {
            let ddq = p
                .forward_dynamics(&st.q, &st.dq, &st.tau, None)
                .expect("forward dynamics");
            // H's conditioning over a long tree scales the rounding of tau = rnea(q'') up
            let near = |what: &str, got: &[f64]| {
                let scale = 1.0 + common::scale_of(&st.ddq);
                for (i, (a, b)) in got.iter().zip(&st.ddq).enumerate() {
                    assert!(
                        (a - b).abs() <= 1e-8 * scale,
                        "{label} state {k} {what}[{i}]: {a}, Pinocchio {b}"
                    );
                }
            };
            assert_eq!(ddq.len(), st.ddq.len());
            near("FD(rnea)", &ddq);
            let v = symbols.values_with_tau(&st.q, &st.dq, &st.ddq, &st.tau, &p.param_values, &[]);
            let by_ltdl = ltdl.graph.eval(&ltdl.nodes, &v);
            near("LTDL(rnea)", &by_ltdl);
        }
        if label == "tiago_dual" {
            let fd = p
                .outputs
                .iter()
                .find(|c| c.output == Output::FD)
                .expect("FD");
            let (a, b) = (
                fd.graph.counts(&fd.nodes, &p.symbols),
                ltdl.graph.counts(&ltdl.nodes, &symbols),
            );
            assert!(
                a.mul + a.add < b.mul + b.add,
                "{label}: FD {a:?}, LTDL alone {b:?}"
            );
        }
    }
}
