//! Closed chains (tests/data/loops: a planar four-bar, a slider-crank, a spatial loop with a spherical loop_joint,
//! a Delta-like mechanism with a Drake ball constraint) against Pinocchio's constrained forward dynamics
//! (`constraintDynamics`, scripts/make_loop_fixtures.py): from guesses a few degrees off, the completed state
//! closes the loops and equals Pinocchio's; the driven joints' P is the torque that made Pinocchio's q''; the
//! power balance holds; B's expressions are -J^T; the exported C closed-chain inverse dynamics agrees.
#![cfg(not(target_family = "wasm"))]

mod common;

use serde::Deserialize;
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::{generate, Error, Model, Options, State};

#[derive(Clone, Deserialize)]
struct LoopFixture {
    tree_joints: Vec<String>,
    active: Vec<String>,
    constraint_rows: Vec<String>,
    states: Vec<LoopState>,
}

#[derive(Clone, Deserialize)]
struct LoopState {
    q: HashMap<String, f64>,
    q_guess: HashMap<String, f64>,
    dq: HashMap<String, f64>,
    ddq: HashMap<String, f64>,
    tau_active: HashMap<String, f64>,
}

macro_rules! mechanism {
    ($name:literal) => {
        (
            $name,
            include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/loops/",
                $name,
                ".urdf"
            )),
            serde_json::from_str::<LoopFixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/fixtures/loops/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

fn all() -> Vec<(&'static str, &'static str, LoopFixture)> {
    vec![
        mechanism!("fourbar"),
        mechanism!("slider_crank"),
        mechanism!("spatial"),
        mechanism!("delta"),
    ]
}

fn by_dof(m: &Model, v: &HashMap<String, f64>) -> Vec<f64> {
    m.dof_names()
        .iter()
        .map(|n| v.get(n).copied().unwrap_or(0.0))
        .collect()
}

fn close(what: &str, got: f64, want: f64, scale: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * scale.max(1.0),
        "{what}: got {got}, want {want} (diff {:e})",
        got - want
    );
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

#[test]
fn completed_states_and_driven_torques_match_pinocchio() {
    // in symdyn's internal frames (the loop anchors and the base moved with them) and in the URDF's
    let framings = [symdyn::model::Frames::Internal, symdyn::model::Frames::Urdf];
    for ((name, urdf, fx), frames) in all()
        .into_iter()
        .flat_map(|x| framings.map(|f| (x.clone(), f)))
    {
        let opts = Options {
            frames,
            ..Options::default()
        };
        let m = generate(urdf, &opts).expect("generates");
        let name = format!("{name} {frames:?}");
        let c = m.closure.as_ref().expect("a closed chain");
        let mut names = m.dof_names();
        names.sort();
        let mut want = fx.tree_joints.clone();
        want.sort();
        assert_eq!(names, want, "{name}: tree joints");
        let active: Vec<String> = c.active.iter().map(|&i| m.dof_names()[i].clone()).collect();
        let mut fa = fx.active.clone();
        fa.sort();
        let mut a2 = active.clone();
        a2.sort();
        assert_eq!(a2, fa, "{name}: driven joints from <transmission>");
        let rows: Vec<&str> = c.rows.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(rows, fx.constraint_rows, "{name}: rows kept");
        for (k, st) in fx.states.iter().enumerate() {
            let ctx = format!("{name} state {k}");
            // the guess: passive joints a few degrees off; passive rates given as garbage are ignored
            let mut dq = by_dof(&m, &st.dq);
            let mut ddq = by_dof(&m, &st.ddq);
            for &i in &c.passive {
                dq[i] = 123.0;
                ddq[i] = -77.0;
            }
            let s = State {
                q: by_dof(&m, &st.q_guess),
                dq,
                ddq,
            };
            let d = m.eval_closed(&s).expect("evaluates");
            assert!(
                d.residual <= 1e-12,
                "{ctx}: closure residual {:e}",
                d.residual
            );
            let (q, dqw, ddqw) = (by_dof(&m, &st.q), by_dof(&m, &st.dq), by_dof(&m, &st.ddq));
            for i in 0..m.dof() {
                close(&format!("{ctx} q[{i}]"), d.q[i], q[i], 1.0, 1e-10);
                close(
                    &format!("{ctx} dq[{i}]"),
                    d.dq[i],
                    dqw[i],
                    max_abs(&dqw),
                    1e-9,
                );
                close(
                    &format!("{ctx} ddq[{i}]"),
                    d.ddq[i],
                    ddqw[i],
                    max_abs(&ddqw),
                    1e-9,
                );
            }
            // the driven torques that made Pinocchio's accelerations; zero at the passive joints
            let tau_a: Vec<f64> = st.tau_active.values().copied().collect();
            for (j, want) in &st.tau_active {
                let i = m.robot.dof_index(j).expect("driven joint");
                close(
                    &format!("{ctx} P[{j}]"),
                    d.tau[i],
                    *want,
                    max_abs(&tau_a),
                    1e-9,
                );
            }
            for &i in &c.passive {
                assert_eq!(d.tau[i], 0.0, "{ctx}: P at a passive joint");
            }
            // power balance: the reactions do no work (J q' = 0)
            let n = m.dof();
            let power_in: f64 = (0..n).map(|i| d.tau[i] * d.dq[i]).sum();
            let hq: Vec<f64> = (0..n)
                .map(|i| {
                    (0..n).map(|j| d.tree.m[i][j] * d.ddq[j]).sum::<f64>()
                        + (0..n).map(|j| d.tree.c[i][j] * d.dq[j]).sum::<f64>()
                        + d.tree.g[i]
                })
                .collect();
            let power_tree: f64 = (0..n).map(|i| hq[i] * d.dq[i]).sum();
            let scale: f64 = (0..n).map(|i| (hq[i] * d.dq[i]).abs()).sum();
            close(&format!("{ctx} power"), power_in, power_tree, scale, 1e-9);
            // B sigma closes the tree's equation: P = tau_tree + B sigma
            for i in 0..n {
                let bs: f64 = (0..c.rows.len()).map(|r| d.b[i][r] * d.sigma[r]).sum();
                close(
                    &format!("{ctx} row {i} of P = tau + B sigma"),
                    d.tau[i],
                    d.tree.tau[i] + bs,
                    max_abs(&d.tree.tau),
                    1e-9,
                );
            }
        }
    }
}

#[test]
fn b_expressions_are_minus_j_transpose_developed_and_reduced() {
    for (name, urdf, fx) in all() {
        let m = generate(urdf, &Options::default()).expect("generates");
        let r = symdyn::reduce(&m, &Default::default()).expect("reduces");
        let c = r.closure.as_ref().unwrap();
        let st = &fx.states[0];
        let s = State {
            q: by_dof(&r, &st.q),
            dq: by_dof(&r, &st.dq),
            ddq: by_dof(&r, &st.ddq),
        };
        let d = r.eval_closed(&s).expect("evaluates");
        let values = r.values(&s, None).unwrap();
        for i in 0..r.dof() {
            for row in 0..c.rows.len() {
                let e = r
                    .expressions
                    .iter()
                    .find(|e| e.kind == symdyn::ExprKind::B && e.index == [i, row])
                    .unwrap_or_else(|| panic!("{name}: B[{i}][{row}] developed"));
                let dev = e.developed.eval(&values);
                let red = e.best().eval(&values);
                close(
                    &format!("{name} {} developed", e.name),
                    dev,
                    d.b[i][row],
                    1.0,
                    1e-12,
                );
                close(
                    &format!("{name} {} reduced", e.name),
                    red,
                    d.b[i][row],
                    1.0,
                    1e-12,
                );
            }
        }
        let text = export::export(&r, Target::Latex, &ExportOptions::default()).unwrap();
        assert!(text.contains("B_{11}"), "{name}: B in the LaTeX");
    }
}

fn nums(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[test]
fn exported_c_closed_chain_inverse_dynamics_matches_pinocchio() {
    if !common::have_tool("gcc") {
        return;
    }
    for (name, urdf, fx) in all() {
        let m = generate(urdf, &Options::default()).expect("generates");
        let c = m.closure.as_ref().unwrap();
        let (n, rows) = (m.dof(), c.rows.len());
        let d = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("target/export-tests/loops")
            .join(name);
        std::fs::create_dir_all(&d).unwrap();
        let code = |t| export::export(&m, t, &ExportOptions::default()).expect("export");
        std::fs::write(d.join(export::c::header_name(&m)), code(Target::CHeader)).unwrap();
        std::fs::write(d.join("dynamics.c"), code(Target::C)).unwrap();
        let p = names::prefix(&m.robot.name);
        let mut drv = format!(
            "#include <stdio.h>\n#include \"{}\"\nint main(void)\n{{\n",
            export::c::header_name(&m)
        );
        for (k, st) in fx.states.iter().enumerate() {
            drv += &format!(
                "  {{\n    const double q[{n}] = {{{}}}, dq[{n}] = {{{}}}, ddq[{n}] = {{{}}};\n    double P[{n}], sigma[{rows}], phi[{rows}];\n    int i;\n    {p}_closed_inverse_dynamics(q, dq, ddq, P, sigma);\n    {p}_closure_residual(q, phi);\n    printf(\"P{k}\");\n    for (i = 0; i < {n}; i++) printf(\" %.17g\", P[i]);\n    printf(\"\\nphi{k}\");\n    for (i = 0; i < {rows}; i++) printf(\" %.17g\", phi[i]);\n    printf(\"\\n\");\n  }}\n",
                nums(&by_dof(&m, &st.q)),
                nums(&by_dof(&m, &st.dq)),
                nums(&by_dof(&m, &st.ddq))
            );
        }
        drv += "  return 0;\n}\n";
        std::fs::write(d.join("main.c"), drv).unwrap();
        let o = Command::new("gcc")
            .current_dir(&d)
            .args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-O0",
            ])
            .args(["dynamics.c", "main.c", "-o", "main", "-lm"])
            .output()
            .expect("gcc runs");
        assert!(
            o.status.success(),
            "gcc {name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let out = Command::new(d.join("main")).output().expect("runs");
        let text = String::from_utf8_lossy(&out.stdout);
        let lines: Vec<Vec<f64>> = text
            .lines()
            .map(|l| {
                l.split_whitespace()
                    .skip(1)
                    .map(|x| x.parse().unwrap())
                    .collect()
            })
            .collect();
        for (k, st) in fx.states.iter().enumerate() {
            let (pv, phi) = (&lines[2 * k], &lines[2 * k + 1]);
            assert!(max_abs(phi) < 1e-12, "{name} state {k}: residual {phi:?}");
            let tau_a: Vec<f64> = st.tau_active.values().copied().collect();
            for (j, want) in &st.tau_active {
                let i = m.robot.dof_index(j).unwrap();
                close(
                    &format!("{name} C state {k} P[{j}]"),
                    pv[i],
                    *want,
                    max_abs(&tau_a),
                    1e-9,
                );
            }
            for &i in &c.passive {
                assert_eq!(pv[i], 0.0, "{name}: passive P in C");
            }
        }
    }
}

const FOURBAR: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/loops/fourbar.urdf"
));

fn refused(text: &str, opts: &Options) -> String {
    match generate(text, opts) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_loops_are_clear_errors() {
    let o = Options::default();
    let unknown = FOURBAR.replace("<link2 link=\"rocker\"", "<link2 link=\"rockr\"");
    let e = refused(&unknown, &o);
    assert!(
        e.contains("close") && e.contains("rockr") && e.contains("does not exist"),
        "{e}"
    );
    let itself = FOURBAR.replace("<link2 link=\"rocker\"", "<link2 link=\"coupler_tip\"");
    let e = refused(&itself, &o);
    assert!(e.contains("close") && e.contains("itself"), "{e}");
    let welded = FOURBAR.replace("<link2 link=\"rocker\"", "<link2 link=\"coupler\"");
    let e = refused(&welded, &o);
    assert!(e.contains("welded"), "{e}");
    // without <transmission> and without --active: say how to name the driven joints
    let start = FOURBAR.find("<transmission").expect("has a transmission");
    let end = FOURBAR.rfind("</transmission>").expect("closes") + "</transmission>".len();
    let undriven = format!("{}{}", &FOURBAR[..start], &FOURBAR[end..]);
    let e = refused(&undriven, &o);
    assert!(e.contains("--active") && e.contains("transmission"), "{e}");
    // --active overrides, and must name moving joints
    let m = generate(
        &undriven,
        &Options {
            active: Some(vec!["rocker".into()]),
            ..Options::default()
        },
    )
    .expect("driven by --active");
    assert_eq!(m.closure.unwrap().active, vec![2]);
    let e = refused(
        &undriven,
        &Options {
            active: Some(vec!["nosuch".into()]),
            ..Options::default()
        },
    );
    assert!(e.contains("nosuch"), "{e}");
    let e = refused(
        &undriven,
        &Options {
            active: Some(vec!["crank".into(), "rocker".into()]),
            ..Options::default()
        },
    );
    assert!(e.contains("must be driven"), "{e}");
    let bad_type = FOURBAR.replace(
        "<loop_joint name=\"close\" type=\"revolute\">",
        "<loop_joint name=\"close\" type=\"hinge\">",
    );
    assert_ne!(bad_type, FOURBAR);
    let e = refused(&bad_type, &o);
    assert!(e.contains("hinge") && e.contains("close"), "{e}");
}

#[test]
fn a_guess_that_does_not_converge_is_an_error_naming_the_loop() {
    let m = generate(FOURBAR, &Options::default()).unwrap();
    // crank angle with no assembly nearby, rocker pointing away
    let s = State {
        q: vec![0.0, 3.0, 1.0e6],
        dq: vec![0.0; 3],
        ddq: vec![0.0; 3],
    };
    match m.eval_closed(&s) {
        Err(Error::Argument(e)) => assert!(
            e.contains("close") && (e.contains("converge") || e.contains("singular")),
            "{e}"
        ),
        other => panic!("expected an error, got {other:?}"),
    }
}

/// The closed-chain inverse dynamics in the other languages (JS, Python, NumPy, Rust, Octave) on every
/// mechanism's first state: the driven torques of Pinocchio, zero at the passive joints.
#[test]
fn exported_closed_chain_inverse_dynamics_in_every_language() {
    let langs: Vec<(&str, Target)> = [
        ("node", Target::Js),
        ("python3", Target::Python),
        ("python3", Target::Numpy),
        ("rustc", Target::Rust),
        ("octave-cli", Target::Matlab),
    ]
    .into_iter()
    .filter(|(tool, t)| common::have_tool(tool) && (*t != Target::Numpy || common::have_numpy()))
    .collect();
    for (name, urdf, fx) in all() {
        let m = generate(urdf, &Options::default()).expect("generates");
        let c = m.closure.as_ref().unwrap();
        let st = &fx.states[0];
        let (q, dq, ddq) = (by_dof(&m, &st.q), by_dof(&m, &st.dq), by_dof(&m, &st.ddq));
        for (_, t) in &langs {
            let d = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("target/export-tests/loops")
                .join(format!("{name}-{t:?}"));
            std::fs::create_dir_all(&d).unwrap();
            let code = export::export(&m, *t, &ExportOptions::default()).expect("export");
            let (q, dq, ddq) = (nums(&q), nums(&dq), nums(&ddq));
            let run = |cmd: &mut Command| {
                let o = cmd.current_dir(&d).output().expect("tool runs");
                assert!(
                    o.status.success(),
                    "{name} {t:?}: {}",
                    String::from_utf8_lossy(&o.stderr)
                );
                String::from_utf8_lossy(&o.stdout).into_owned()
            };
            let out = match t {
                Target::Js => {
                    std::fs::write(d.join("dynamics.mjs"), &code).unwrap();
                    let drv = format!("import * as d from './dynamics.mjs';\nconst r = d.closed_inverse_dynamics([{q}], [{dq}], [{ddq}]);\nconsole.log(r.P.join(' '));\n");
                    std::fs::write(d.join("main.mjs"), drv).unwrap();
                    run(Command::new("node").arg("main.mjs"))
                }
                Target::Python | Target::Numpy => {
                    std::fs::write(d.join("dynamics.py"), &code).unwrap();
                    let drv = format!("import dynamics as d\nP, s = d.closed_inverse_dynamics([{q}], [{dq}], [{ddq}])\nprint(' '.join(repr(float(x)) for x in P))\n");
                    std::fs::write(d.join("main.py"), drv).unwrap();
                    run(Command::new("python3").arg("main.py"))
                }
                Target::Rust => {
                    std::fs::write(d.join("dynamics.rs"), &code).unwrap();
                    let drv = format!("mod dynamics;\nfn main() {{\n    let (p, _s) = dynamics::closed_inverse_dynamics(&[{q}], &[{dq}], &[{ddq}]);\n    let t: Vec<String> = p.iter().map(|x| format!(\"{{x:?}}\")).collect();\n    println!(\"{{}}\", t.join(\" \"));\n}}\n");
                    std::fs::write(d.join("main.rs"), drv).unwrap();
                    run(Command::new("rustc").args([
                        "--edition",
                        "2021",
                        "-O",
                        "main.rs",
                        "-o",
                        "main",
                    ]));
                    run(&mut Command::new(d.join("main")))
                }
                _ => {
                    let file = format!("{}.m", symdyn::export::matlab::function_name(&m));
                    std::fs::write(d.join(&file), &code).unwrap();
                    let f = symdyn::export::matlab::function_name(&m);
                    let drv = format!("d = {f}();\n[P, s] = d.closed_inverse_dynamics([{q}]', [{dq}]', [{ddq}]');\nprintf('%.17g ', P); printf('\\n');\n");
                    run(Command::new("octave-cli").args(["--no-gui", "--eval", &drv]))
                }
            };
            let p: Vec<f64> = out
                .split_whitespace()
                .map(|x| x.parse().expect("number"))
                .collect();
            assert_eq!(p.len(), m.dof(), "{name} {t:?}: {out}");
            let tau_a: Vec<f64> = st.tau_active.values().copied().collect();
            for (j, want) in &st.tau_active {
                let i = m.robot.dof_index(j).unwrap();
                close(
                    &format!("{name} {t:?} P[{j}]"),
                    p[i],
                    *want,
                    max_abs(&tau_a),
                    1e-9,
                );
            }
            for &i in &c.passive {
                assert!(p[i].abs() == 0.0, "{name} {t:?}: passive P {}", p[i]);
            }
        }
    }
}
