//! Closed chains (tests/data/loops: a planar four-bar, a slider-crank, a spatial loop with a spherical loop_joint,
//! a Delta-like mechanism with a Drake ball constraint) against Pinocchio's constrained forward dynamics
//! (`constraintDynamics`, scripts/make_loop_fixtures.py): from guesses a few degrees off, the completed state
//! closes the loops and equals Pinocchio's; the driven joints' P is the torque that made Pinocchio's q''; sigma
//! is Pinocchio's multiplier; B is -J^T with J the central differences of phi; the power balance holds; the
//! exported closure functions agree in every language. A fixed loop_joint is checked against the tree it is
//! equivalent to.
#![cfg(not(target_family = "wasm"))]

mod common;

use serde::Deserialize;
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::recursion::forms::Output;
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
    /// Pinocchio's multipliers `data.lambda_c` turned into world components (R1 lambda_c), by row name.
    lambda_pinocchio_world: HashMap<String, f64>,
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

/// The fixture's (closed) states in the model's DOF order.
fn states_of(m: &Model, fx: &LoopFixture) -> Vec<State> {
    fx.states
        .iter()
        .map(|st| State {
            q: by_dof(m, &st.q),
            dq: by_dof(m, &st.dq),
            ddq: by_dof(m, &st.ddq),
        })
        .collect()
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

use common::nums;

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
    // the line of the element, counted in the text
    let line_of = |text: &str, what: &str| {
        1 + text[..text.find(what).expect("in the text")]
            .matches('\n')
            .count()
    };
    let at = line_of(&bad_type, "<loop_joint name=\"close\"");
    assert!(
        e.contains(&format!("line {at}: loop_joint \"close\"")),
        "{e}"
    );
    // numbers of an anchor, an axis, a Drake ball constraint: the line, element and attribute named
    for (from, to, element) in [
        (
            "<link1 link=\"coupler_tip\" xyz=\"0.02 0 0\"",
            "<link1 link=\"coupler_tip\" xyz=\"0.02 x 0\"",
            "<link1>: attribute xyz: \"x\" is not a number",
        ),
        (
            "<link2 link=\"rocker\" xyz=\"0.25 0 0\"",
            "<link2 link=\"rocker\" xyz=\"0.25 0\"",
            "<link2>: attribute xyz: cannot read three numbers",
        ),
        (
            "<link2 link=\"rocker\" xyz=\"0.25 0 0\"",
            "<link2 link=\"rocker\" xyz=\"0.25 0 inf\"",
            "<link2>: attribute xyz: \"0.25 0 inf\" (three finite numbers expected)",
        ),
    ] {
        let bad = FOURBAR.replace(from, to);
        assert_ne!(bad, FOURBAR, "{from}");
        let e = refused(&bad, &o);
        let at = line_of(&bad, to);
        assert!(
            e.contains(&format!("line {at}: loop_joint \"close\" {element}")),
            "{e}"
        );
    }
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

/// Step of the central differences of phi that J is checked against (error about h^2 plus rounding / h).
const FD_STEP: f64 = 1e-6;

/// Every point at which phi is differenced: for each DOF j, q + h e_j then q - h e_j.
fn fd_points(q: &[f64]) -> Vec<Vec<f64>> {
    (0..q.len())
        .flat_map(|j| {
            [FD_STEP, -FD_STEP].map(|h| {
                let mut p = q.to_vec();
                p[j] += h;
                p
            })
        })
        .collect()
}

/// J[r][j] by central differences of phi given at `fd_points`.
fn fd_jacobian(phi: &[Vec<f64>], n: usize, rows: usize) -> Vec<Vec<f64>> {
    (0..rows)
        .map(|r| {
            (0..n)
                .map(|j| (phi[2 * j][r] - phi[2 * j + 1][r]) / (2.0 * FD_STEP))
                .collect()
        })
        .collect()
}

/// sigma against Pinocchio's multipliers, row by row. The convention: symdyn's position rows are the world
/// components of p1 - p2 (anchor 1 on link1), J = d phi / dq, B = -J^T, so P = tau_tree - J^T sigma; Pinocchio
/// (CONTACT_3D, LOCAL) has M q'' + h = tau + Jc^T lambda_c with lambda_c the force on link1 in the anchor-1
/// frame R1. So sigma = R1 lambda_c, same sign, rows matched by name (`lambda_pinocchio_world`).
fn assert_sigma_is_pinocchios(ctx: &str, rows: &[String], sigma: &[f64], st: &LoopState) {
    assert_eq!(sigma.len(), rows.len(), "{ctx}: sigma's length");
    let want: Vec<f64> = rows
        .iter()
        .map(|r| {
            *st.lambda_pinocchio_world
                .get(r)
                .unwrap_or_else(|| panic!("{ctx}: row {r} not in the fixture"))
        })
        .collect();
    for (r, name) in rows.iter().enumerate() {
        close(
            &format!("{ctx} sigma[{name}]"),
            sigma[r],
            want[r],
            max_abs(&want),
            1e-9,
        );
    }
}

/// B = -J^T against central differences of phi (`b` is n x rows, `j_fd` rows x n).
fn assert_b_is_minus_fd_jacobian(ctx: &str, b: &[Vec<f64>], j_fd: &[Vec<f64>]) {
    for (r, row) in j_fd.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            close(
                &format!("{ctx} B[{j}][{r}] = -dphi_{r}/dq_{j}"),
                b[j][r],
                -want,
                1.0,
                1e-8,
            );
        }
    }
}

#[test]
fn sigma_is_pinocchios_multiplier_and_b_is_minus_d_phi_dq() {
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
        let c = m.closure.as_ref().expect("a closed chain");
        let rows: Vec<String> = c.rows.iter().map(|r| r.name.clone()).collect();
        let n = m.dof();
        let zero = vec![0.0; n];
        let phi = |q: &[f64]| {
            let vals = m.symbols.values(q, &zero, &zero, &m.param_values, &[]);
            c.graph.eval(&c.residual, &vals)
        };
        for (k, st) in fx.states.iter().enumerate() {
            let ctx = format!("{name} {frames:?} state {k}");
            let s = State {
                q: by_dof(&m, &st.q),
                dq: by_dof(&m, &st.dq),
                ddq: by_dof(&m, &st.ddq),
            };
            let d = m.eval_closed(&s).expect("evaluates");
            assert_eq!(d.constraint_rows, rows, "{ctx}: rows");
            assert_sigma_is_pinocchios(&ctx, &rows, &d.sigma, st);
            let at: Vec<Vec<f64>> = fd_points(&s.q).iter().map(|q| phi(q)).collect();
            assert_b_is_minus_fd_jacobian(&ctx, &d.b, &fd_jacobian(&at, n, rows.len()));
        }
    }
}

/// The venv python of scripts/pyenv.sh when it imports numpy; a failure under SYMDYN_REQUIRE_TOOLS, a loud skip
/// otherwise.
fn venv_python() -> Option<String> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("scripts/pyenv.sh");
    let py = Command::new("bash")
        .arg(script)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .last()
                .map(str::to_owned)
        })
        .filter(|py| {
            Command::new(py)
                .args(["-c", "import numpy"])
                .status()
                .is_ok_and(|s| s.success())
        });
    assert!(
        py.is_some() || !common::tools_required(),
        "the venv python of scripts/pyenv.sh with numpy is missing (SYMDYN_REQUIRE_TOOLS is set)"
    );
    if py.is_none() {
        eprintln!("\n!!!!!!!! SKIPPED: no venv python with numpy; the NumPy export is NOT checked !!!!!!!!\n");
    }
    py
}

/// `[[a, b], [c, d]]`-style nested list of rows.
fn rows_of(v: &[Vec<f64>], open: &str, close: &str) -> String {
    let r: Vec<String> = v
        .iter()
        .map(|x| format!("{open}{}{close}", nums(x)))
        .collect();
    format!("{open}{}{close}", r.join(", "))
}

/// The points at which the exported inverse dynamics is differenced, for each state: q +- h e_j (q', q'' the
/// state's), then q' +- h e_j.
fn motion_points(states: &[State]) -> Vec<[Vec<f64>; 3]> {
    let mut points = Vec::new();
    for s in states {
        for x in fd_points(&s.q) {
            points.push([x, s.dq.clone(), s.ddq.clone()]);
        }
        for x in fd_points(&s.dq) {
            points.push([s.q.clone(), x, s.ddq.clone()]);
        }
    }
    points
}

/// A driver that prints, per state, `P`, `sigma`, `B` (n x rows, row-major), `J` (rows x n, row-major), `fd`
/// (the forward dynamics from `tau`), `dq` and `dv` (dtau/dq and dtau/dq', row-major) lines, then one `phi`
/// line per point of `qp` and one `tau` line (the spanning tree's inverse dynamics) per point of `pts`.
fn closure_driver(
    t: Target,
    m: &Model,
    s: &[State],
    tau: &[Vec<f64>],
    qp: &[Vec<f64>],
    pts: &[[Vec<f64>; 3]],
) -> String {
    let (n, rows, ns, nk) = (
        m.dof(),
        m.closure.as_ref().unwrap().rows.len(),
        s.len(),
        qp.len(),
    );
    let q: Vec<Vec<f64>> = s.iter().map(|x| x.q.clone()).collect();
    let dq: Vec<Vec<f64>> = s.iter().map(|x| x.dq.clone()).collect();
    let ddq: Vec<Vec<f64>> = s.iter().map(|x| x.ddq.clone()).collect();
    let col = |k: usize| -> Vec<Vec<f64>> { pts.iter().map(|x| x[k].clone()).collect() };
    let (pq, pdq, pddq, np) = (col(0), col(1), col(2), pts.len());
    match t {
        Target::C => {
            let p = names::prefix(&m.robot.name);
            format!(
                "#include <stdio.h>\n#include \"{h}\"\nstatic void pr(const char *l, const double *v, int n)\n{{\n  int i;\n  printf(\"%s\", l);\n  for (i = 0; i < n; i++) printf(\" %.17g\", v[i]);\n  printf(\"\\n\");\n}}\nstatic const double Q[{ns}][{n}] = {}, DQ[{ns}][{n}] = {}, DDQ[{ns}][{n}] = {}, TAU[{ns}][{n}] = {}, QP[{nk}][{n}] = {};\nstatic const double PQ[{np}][{n}] = {}, PDQ[{np}][{n}] = {}, PDDQ[{np}][{n}] = {};\nint main(void)\n{{\n  int k;\n  for (k = 0; k < {ns}; k++) {{\n    double P[{n}], sigma[{rows}], B[{n} * {rows}], J[{rows} * {n}], fd[{n}], a[{n} * {n}], b[{n} * {n}];\n    {p}_closed_inverse_dynamics(Q[k], DQ[k], DDQ[k], P, sigma);\n    {p}_closure_matrix(Q[k], B);\n    {p}_closure_jacobian(Q[k], J);\n    {p}_forward_dynamics(Q[k], DQ[k], TAU[k], fd);\n    {p}_inverse_dynamics_derivatives(Q[k], DQ[k], DDQ[k], a, b);\n    pr(\"P\", P, {n});\n    pr(\"sigma\", sigma, {rows});\n    pr(\"B\", B, {n} * {rows});\n    pr(\"J\", J, {rows} * {n});\n    pr(\"fd\", fd, {n});\n    pr(\"dq\", a, {n} * {n});\n    pr(\"dv\", b, {n} * {n});\n  }}\n  for (k = 0; k < {nk}; k++) {{\n    double phi[{rows}];\n    {p}_closure_residual(QP[k], phi);\n    pr(\"phi\", phi, {rows});\n  }}\n  for (k = 0; k < {np}; k++) {{\n    double tau[{n}];\n    {p}_inverse_dynamics(PQ[k], PDQ[k], PDDQ[k], tau);\n    pr(\"tau\", tau, {n});\n  }}\n  return 0;\n}}\n",
                rows_of(&q, "{", "}"),
                rows_of(&dq, "{", "}"),
                rows_of(&ddq, "{", "}"),
                rows_of(tau, "{", "}"),
                rows_of(qp, "{", "}"),
                rows_of(&pq, "{", "}"),
                rows_of(&pdq, "{", "}"),
                rows_of(&pddq, "{", "}"),
                h = export::c::header_name(m),
            )
        }
        Target::Rust => format!(
            "mod dynamics;\nfn pr(l: &str, v: &[f64]) {{\n    print!(\"{{l}}\");\n    for x in v {{\n        print!(\" {{x:?}}\");\n    }}\n    println!();\n}}\nconst Q: [[f64; {n}]; {ns}] = {};\nconst DQ: [[f64; {n}]; {ns}] = {};\nconst DDQ: [[f64; {n}]; {ns}] = {};\nconst TAU: [[f64; {n}]; {ns}] = {};\nconst QP: [[f64; {n}]; {nk}] = {};\nconst PQ: [[f64; {n}]; {np}] = {};\nconst PDQ: [[f64; {n}]; {np}] = {};\nconst PDDQ: [[f64; {n}]; {np}] = {};\nfn main() {{\n    for k in 0..{ns} {{\n        let (p, s) = dynamics::closed_inverse_dynamics(&Q[k], &DQ[k], &DDQ[k]);\n        pr(\"P\", &p);\n        pr(\"sigma\", &s);\n        pr(\"B\", &dynamics::closure_matrix(&Q[k]).concat());\n        pr(\"J\", &dynamics::closure_jacobian(&Q[k]).concat());\n        pr(\"fd\", &dynamics::forward_dynamics(&Q[k], &DQ[k], &TAU[k]));\n        let (a, b) = dynamics::inverse_dynamics_derivatives(&Q[k], &DQ[k], &DDQ[k]);\n        pr(\"dq\", &a.concat());\n        pr(\"dv\", &b.concat());\n    }}\n    for q in &QP {{\n        pr(\"phi\", &dynamics::closure_residual(q));\n    }}\n    for k in 0..{np} {{\n        pr(\"tau\", &dynamics::inverse_dynamics(&PQ[k], &PDQ[k], &PDDQ[k]));\n    }}\n}}\n",
            rows_of(&q, "[", "]"),
            rows_of(&dq, "[", "]"),
            rows_of(&ddq, "[", "]"),
            rows_of(tau, "[", "]"),
            rows_of(qp, "[", "]"),
            rows_of(&pq, "[", "]"),
            rows_of(&pdq, "[", "]"),
            rows_of(&pddq, "[", "]"),
        ),
        Target::Js => format!(
            "import * as d from './dynamics.mjs';\nconst pr = (l, v) => {{\n  if (!(v instanceof Float64Array)) throw new Error(`${{l}}: not a Float64Array`);\n  console.log([l, ...Array.from(v, (x) => x.toPrecision(17))].join(' '));\n}};\nconst Q = {}, DQ = {}, DDQ = {}, TAU = {}, QP = {};\nconst PQ = {}, PDQ = {}, PDDQ = {};\nfor (let k = 0; k < Q.length; k++) {{\n  const r = d.closed_inverse_dynamics(Q[k], DQ[k], DDQ[k]);\n  pr('P', r.P);\n  pr('sigma', r.sigma);\n  pr('B', d.closure_matrix(Q[k]));\n  pr('J', d.closure_jacobian(Q[k]));\n  pr('fd', d.forward_dynamics(Q[k], DQ[k], TAU[k]));\n  const g = d.inverse_dynamics_derivatives(Q[k], DQ[k], DDQ[k]);\n  pr('dq', g.dtau_dq);\n  pr('dv', g.dtau_ddq);\n}}\nfor (const q of QP) pr('phi', d.closure_residual(q));\nfor (let k = 0; k < PQ.length; k++) pr('tau', d.inverse_dynamics(PQ[k], PDQ[k], PDDQ[k]));\n",
            rows_of(&q, "[", "]"),
            rows_of(&dq, "[", "]"),
            rows_of(&ddq, "[", "]"),
            rows_of(tau, "[", "]"),
            rows_of(qp, "[", "]"),
            rows_of(&pq, "[", "]"),
            rows_of(&pdq, "[", "]"),
            rows_of(&pddq, "[", "]"),
        ),
        Target::Python | Target::Numpy => {
            let arr = if t == Target::Numpy { "np.array" } else { "" };
            format!(
                "import sys\nsys.path.insert(0, '.')\nimport numpy as np\nimport dynamics as d\npr = lambda l, v: print(l, *[repr(float(x)) for x in np.asarray(v, dtype=float).ravel()])\nQ, DQ, DDQ, TAU, QP = {arr}({}), {arr}({}), {arr}({}), {arr}({}), {arr}({})\nPQ, PDQ, PDDQ = {arr}({}), {arr}({}), {arr}({})\nfor k in range(len(Q)):\n    P, s = d.closed_inverse_dynamics(Q[k], DQ[k], DDQ[k])\n    pr('P', P)\n    pr('sigma', s)\n    pr('B', d.closure_matrix(Q[k]))\n    pr('J', d.closure_jacobian(Q[k]))\n    pr('fd', d.forward_dynamics(Q[k], DQ[k], TAU[k]))\n    a, b = d.inverse_dynamics_derivatives(Q[k], DQ[k], DDQ[k])\n    pr('dq', a)\n    pr('dv', b)\nfor q in QP:\n    pr('phi', d.closure_residual(q))\nfor k in range(len(PQ)):\n    pr('tau', d.inverse_dynamics(PQ[k], PDQ[k], PDDQ[k]))\n",
                rows_of(&q, "[", "]"),
                rows_of(&dq, "[", "]"),
                rows_of(&ddq, "[", "]"),
                rows_of(tau, "[", "]"),
                rows_of(qp, "[", "]"),
                rows_of(&pq, "[", "]"),
                rows_of(&pdq, "[", "]"),
                rows_of(&pddq, "[", "]"),
            )
        }
        _ => {
            let mat = |v: &[Vec<f64>]| {
                let r: Vec<String> = v.iter().map(|x| nums(x)).collect();
                format!("[{}]", r.join("; "))
            };
            format!(
                "1;\nfunction pr(l, v)\n  fprintf('%s', l);\n  fprintf(' %.17g', v);\n  fprintf('\\n');\nend\nd = {f}();\nQ = {};\nDQ = {};\nDDQ = {};\nTAU = {};\nQP = {};\nPQ = {};\nPDQ = {};\nPDDQ = {};\nfor k = 1:size(Q, 1)\n  q = Q(k, :)'; dq = DQ(k, :)'; ddq = DDQ(k, :)';\n  [P, s] = d.closed_inverse_dynamics(q, dq, ddq);\n  pr('P', P);\n  pr('sigma', s);\n  B = d.closure_matrix(q); pr('B', reshape(B.', 1, []));\n  J = d.closure_jacobian(q); pr('J', reshape(J.', 1, []));\n  pr('fd', d.forward_dynamics(q, dq, TAU(k, :)'));\n  [a, b] = d.inverse_dynamics_derivatives(q, dq, ddq);\n  pr('dq', reshape(a.', 1, []));\n  pr('dv', reshape(b.', 1, []));\nend\nfor k = 1:size(QP, 1)\n  pr('phi', d.closure_residual(QP(k, :)'));\nend\nfor k = 1:size(PQ, 1)\n  pr('tau', d.inverse_dynamics(PQ(k, :)', PDQ(k, :)', PDDQ(k, :)'));\nend\n",
                mat(&q),
                mat(&dq),
                mat(&ddq),
                mat(tau),
                mat(qp),
                mat(&pq),
                mat(&pdq),
                mat(&pddq),
                f = export::matlab::function_name(m),
            )
        }
    }
}

/// The exported closure functions in every language, at every state of every mechanism: the closed-chain
/// inverse dynamics gives Pinocchio's driven torques (zero at the passive joints) and Pinocchio's multipliers
/// as sigma; closure_matrix and closure_jacobian are -J^T and J by central differences of the exported
/// closure_residual, which vanishes at the closed states; forward_dynamics from the driven joints' torques
/// (the passive joints' entries set to 1000, which it must not read) gives Pinocchio's constrained
/// accelerations; inverse_dynamics_derivatives is the spanning tree's, central differences of the exported
/// inverse_dynamics by q and by q' (the header says so).
#[test]
fn exported_closure_functions_in_every_language_match_pinocchio() {
    let venv = venv_python();
    let mut langs: Vec<(String, Target)> = Vec::new();
    for (tool, t) in [
        ("gcc", Target::C),
        ("rustc", Target::Rust),
        ("node", Target::Js),
        ("python3", Target::Python),
        ("octave-cli", Target::Matlab),
    ] {
        if common::have_tool(tool) {
            langs.push((tool.to_owned(), t));
        }
    }
    if let Some(py) = venv {
        langs.push((py, Target::Numpy));
    }
    for (name, urdf, fx) in all() {
        let m = generate(urdf, &Options::default()).expect("generates");
        let c = m.closure.as_ref().unwrap();
        let rows: Vec<String> = c.rows.iter().map(|r| r.name.clone()).collect();
        let (n, nr) = (m.dof(), rows.len());
        let states = states_of(&m, &fx);
        let qp: Vec<Vec<f64>> = states.iter().flat_map(|s| fd_points(&s.q)).collect();
        let mut all_q = qp.clone();
        all_q.extend(states.iter().map(|s| s.q.clone()));
        // the forward dynamics from the driven joints' torques (the passive joints' 1000 must not be read)
        let tau: Vec<Vec<f64>> = fx
            .states
            .iter()
            .map(|st| {
                let mut t = by_dof(&m, &st.tau_active);
                for &p in &c.passive {
                    t[p] = 1000.0;
                }
                t
            })
            .collect();
        let pts = motion_points(&states);
        let mut outputs = Output::ALL.to_vec();
        outputs.extend(Output::CLOSURE);
        outputs.extend([Output::FD, Output::DP]);
        let with_fd = ExportOptions { outputs };
        let header = export::export(&m, Target::CHeader, &with_fd).expect("export");
        assert!(
            header.contains("the spanning tree's (the loops cut)")
                && header.contains("inverse_dynamics_derivatives")
                && header.contains("forward_dynamics reads tau at the driven joints only"),
            "{name}: the header says what the functions of a closed chain are:\n{header}"
        );
        for (tool, t) in &langs {
            let d = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("target/export-tests/loops")
                .join(format!("{name}-{t:?}"));
            std::fs::create_dir_all(&d).unwrap();
            let code = |t| export::export(&m, t, &with_fd).expect("export");
            let drv = closure_driver(*t, &m, &states, &tau, &all_q, &pts);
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
                Target::C => {
                    std::fs::write(d.join(export::c::header_name(&m)), &header).unwrap();
                    std::fs::write(d.join("dynamics.c"), code(Target::C)).unwrap();
                    std::fs::write(d.join("main.c"), drv).unwrap();
                    run(Command::new(tool).args(common::C_FLAGS).args([
                        "dynamics.c",
                        "main.c",
                        "-o",
                        "main",
                        "-lm",
                    ]));
                    run(&mut Command::new(d.join("main")))
                }
                Target::Rust => {
                    std::fs::write(d.join("dynamics.rs"), code(*t)).unwrap();
                    std::fs::write(d.join("main.rs"), drv).unwrap();
                    run(Command::new(tool).args([
                        "--edition",
                        "2021",
                        "-O",
                        "main.rs",
                        "-o",
                        "main",
                    ]));
                    run(&mut Command::new(d.join("main")))
                }
                Target::Js => {
                    std::fs::write(d.join("dynamics.mjs"), code(*t)).unwrap();
                    std::fs::write(d.join("main.mjs"), drv).unwrap();
                    run(Command::new(tool).arg("main.mjs"))
                }
                Target::Python | Target::Numpy => {
                    std::fs::write(d.join("dynamics.py"), code(*t)).unwrap();
                    std::fs::write(d.join("main.py"), drv).unwrap();
                    run(Command::new(tool).arg("main.py"))
                }
                _ => {
                    let f = export::matlab::function_name(&m);
                    std::fs::write(d.join(format!("{f}.m")), code(*t)).unwrap();
                    std::fs::write(d.join("main.m"), drv).unwrap();
                    run(Command::new(tool).args(["--no-gui", "--norc", "--quiet", "main.m"]))
                }
            };
            let lines = |label: &str| -> Vec<Vec<f64>> {
                out.lines()
                    .filter(|l| l.split_whitespace().next() == Some(label))
                    .map(|l| {
                        l.split_whitespace()
                            .skip(1)
                            .map(|x| x.parse().expect("a number"))
                            .collect()
                    })
                    .collect()
            };
            let (p, sigma, b, j, phi, fd) = (
                lines("P"),
                lines("sigma"),
                lines("B"),
                lines("J"),
                lines("phi"),
                lines("fd"),
            );
            let (dtau_dq, dtau_ddq, taus) = (lines("dq"), lines("dv"), lines("tau"));
            assert_eq!(p.len(), states.len(), "{name} {t:?}: {out}");
            assert_eq!(fd.len(), states.len(), "{name} {t:?}: fd lines");
            assert_eq!(phi.len(), all_q.len(), "{name} {t:?}: phi lines");
            assert_eq!(dtau_dq.len(), states.len(), "{name} {t:?}: dtau_dq lines");
            assert_eq!(dtau_ddq.len(), states.len(), "{name} {t:?}: dtau_ddq lines");
            assert_eq!(taus.len(), pts.len(), "{name} {t:?}: tau lines");
            for (k, st) in fx.states.iter().enumerate() {
                let ctx = format!("{name} {t:?} state {k}");
                let tau_a: Vec<f64> = st.tau_active.values().copied().collect();
                for (jn, want) in &st.tau_active {
                    let i = m.robot.dof_index(jn).unwrap();
                    close(
                        &format!("{ctx} P[{jn}]"),
                        p[k][i],
                        *want,
                        max_abs(&tau_a),
                        1e-9,
                    );
                }
                for &i in &c.passive {
                    assert_eq!(p[k][i], 0.0, "{ctx}: passive P");
                }
                assert_sigma_is_pinocchios(&ctx, &rows, &sigma[k], st);
                let want = by_dof(&m, &st.ddq);
                assert_eq!(fd[k].len(), n, "{ctx}: forward_dynamics's entries");
                for i in 0..n {
                    close(
                        &format!("{ctx} forward_dynamics[{i}]"),
                        fd[k][i],
                        want[i],
                        max_abs(&want),
                        1e-8,
                    );
                }
                // inverse_dynamics_derivatives is the spanning tree's: central differences of the exported
                // inverse_dynamics at this state's points, 2 n for q, then 2 n for q'
                let at = |half: usize, jj: usize, sign: usize| {
                    &taus[k * 4 * n + half * 2 * n + 2 * jj + sign]
                };
                let (a, bd) = (&dtau_dq[k], &dtau_ddq[k]);
                assert_eq!(a.len(), n * n, "{ctx}: dtau_dq's entries");
                assert_eq!(bd.len(), n * n, "{ctx}: dtau_ddq's entries");
                let big = a
                    .iter()
                    .chain(bd.iter())
                    .fold(0.0f64, |x, y| x.max(y.abs()));
                for jj in 0..n {
                    for i in 0..n {
                        let by_q = (at(0, jj, 0)[i] - at(0, jj, 1)[i]) / (2.0 * FD_STEP);
                        let by_v = (at(1, jj, 0)[i] - at(1, jj, 1)[i]) / (2.0 * FD_STEP);
                        close(
                            &format!("{ctx} dtau_dq[{i}][{jj}]"),
                            a[i * n + jj],
                            by_q,
                            big,
                            1e-6,
                        );
                        close(
                            &format!("{ctx} dtau_ddq[{i}][{jj}]"),
                            bd[i * n + jj],
                            by_v,
                            big,
                            1e-6,
                        );
                    }
                }
                let at_q = &phi[qp.len() + k];
                assert!(max_abs(at_q) < 1e-12, "{ctx}: residual {at_q:?}");
                let j_fd = fd_jacobian(&phi[2 * n * k..2 * n * (k + 1)], n, nr);
                let bm: Vec<Vec<f64>> = b[k].chunks(nr).map(|r| r.to_vec()).collect();
                assert_eq!(bm.len(), n, "{ctx}: B's rows");
                assert_b_is_minus_fd_jacobian(&format!("{ctx} closure_matrix"), &bm, &j_fd);
                for r in 0..nr {
                    for jj in 0..n {
                        close(
                            &format!("{ctx} closure_jacobian[{r}][{jj}]"),
                            j[k][r * n + jj],
                            j_fd[r][jj],
                            1.0,
                            1e-8,
                        );
                    }
                }
            }
        }
    }
}

/// A two-joint arm (a1 about z, a2 about y) whose last body is welded by `<loop_joint type="fixed">` to the
/// last link of a massless 6R chain from the base; only that link (`p6`) has mass. The chain follows the arm,
/// so the mechanism is the arm carrying p6 rigidly: `welded_tree` is that tree, the independent truth. The
/// anchor on a2 has a turn, so the rotation rows are exercised away from the identity.
const WELD_XYZ: [f64; 3] = [0.9, 0.0, 0.35];
const WELD_RPY: [f64; 3] = [0.1, -0.2, 0.3];
const P6_MASS: f64 = 0.8;
const P6_COM: [f64; 3] = [0.05, 0.02, -0.03];

fn v3(v: [f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

fn joint(name: &str, parent: &str, xyz: [f64; 3], rpy: [f64; 3], axis: &str) -> String {
    let kind = if axis.is_empty() { "fixed" } else { "revolute" };
    let axis = if axis.is_empty() {
        String::new()
    } else {
        format!(
            "<axis xyz=\"{axis}\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"5\"/>"
        )
    };
    format!(
        "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{name}\"/><origin xyz=\"{}\" rpy=\"{}\"/>{axis}</joint>\n",
        v3(xyz),
        v3(rpy)
    )
}

fn link(name: &str, mass: f64, com: [f64; 3], i: [f64; 3]) -> String {
    format!(
        "<link name=\"{name}\"><inertial><origin xyz=\"{}\"/><mass value=\"{mass}\"/><inertia ixx=\"{}\" ixy=\"0.001\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial></link>\n",
        v3(com),
        i[0],
        i[1],
        i[2]
    )
}

fn arm() -> String {
    link("a1", 0.5, [0.0, 0.01, 0.05], [0.01, 0.012, 0.008])
        + &link("a2", 1.0, [0.15, 0.0, 0.01], [0.004, 0.02, 0.021])
        + &joint("a1", "base", [0.0, 0.0, 0.1], [0.0; 3], "0 0 1")
        + &joint("a2", "a1", [0.0, 0.0, 0.2], [0.0; 3], "0 1 0")
}

fn p6_link() -> String {
    link("p6", P6_MASS, P6_COM, [0.003, 0.004, 0.005])
}

fn welded_mechanism() -> String {
    let mut u = String::from("<robot name=\"weld\"><link name=\"base\"/>\n") + &arm();
    let chain = [
        ([0.6, 0.0, 0.0], "0 0 1"),
        ([0.0, 0.0, 0.3], "0 1 0"),
        ([0.0, 0.0, 0.35], "0 1 0"),
        ([0.3, 0.0, 0.0], "1 0 0"),
        ([0.0, 0.0, 0.0], "0 1 0"),
        ([0.0, 0.0, 0.0], "0 0 1"),
    ];
    let mut parent = "base".to_owned();
    for (k, (xyz, axis)) in chain.iter().enumerate() {
        let name = format!("p{}", k + 1);
        u += &if k == 5 {
            p6_link()
        } else {
            format!("<link name=\"{name}\"/>\n")
        };
        u += &joint(&name, &parent, *xyz, [0.0; 3], axis);
        parent = name;
    }
    u += &format!(
        "<loop_joint name=\"weld\" type=\"fixed\"><link1 link=\"p6\" xyz=\"0 0 0\" rpy=\"0 0 0\"/><link2 link=\"a2\" xyz=\"{}\" rpy=\"{}\"/></loop_joint>\n",
        v3(WELD_XYZ),
        v3(WELD_RPY)
    );
    u += "<transmission name=\"t1\"><joint name=\"a1\"/></transmission><transmission name=\"t2\"><joint name=\"a2\"/></transmission>\n";
    u + "</robot>\n"
}

fn welded_tree() -> String {
    String::from("<robot name=\"welded\"><link name=\"base\"/>\n")
        + &arm()
        + &p6_link()
        + &joint("p6", "a2", WELD_XYZ, WELD_RPY, "")
        + "</robot>\n"
}

fn mat_mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn rot(axis: usize, t: f64) -> [[f64; 3]; 3] {
    let (s, c) = t.sin_cos();
    match axis {
        0 => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        1 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        _ => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

#[test]
fn a_fixed_loop_joint_gives_six_rows_and_the_welded_trees_dynamics() {
    let m = generate(&welded_mechanism(), &Options::default()).expect("generates");
    let tree = generate(&welded_tree(), &Options::default()).expect("the tree generates");
    let c = m.closure.as_ref().expect("a closed chain");
    let rows: Vec<&str> = c.rows.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(
        rows,
        ["weld.x", "weld.y", "weld.z", "weld.rx", "weld.ry", "weld.rz"],
        "six rows kept ({:?} dropped)",
        c.dropped
    );
    assert_eq!(m.dof(), 8);
    let (ia1, ia2) = (
        m.robot.dof_index("a1").unwrap(),
        m.robot.dof_index("a2").unwrap(),
    );
    assert_eq!(c.active, vec![ia1, ia2]);
    let mut rng = common::Rng(0x5eed_f1ed);
    for k in 0..5 {
        let (qa, dqa, ddqa) = (rng.vec(2, 0.3), rng.vec(2, 1.5), rng.vec(2, 2.0));
        // static at the first state: sigma by hand below
        let (dqa, ddqa) = if k == 0 {
            (vec![0.0; 2], vec![0.0; 2])
        } else {
            (dqa, ddqa)
        };
        let place = |v: &[f64]| {
            let mut x = vec![0.0; 8];
            x[ia1] = v[0];
            x[ia2] = v[1];
            x
        };
        let s = State {
            q: place(&qa),
            dq: place(&dqa),
            ddq: place(&ddqa),
        };
        let d = m
            .eval_closed(&s)
            .expect("the weld closes from the zero guess");
        assert!(d.residual <= 1e-12, "state {k}: residual {:e}", d.residual);
        let want = tree
            .eval(
                &State {
                    q: qa.clone(),
                    dq: dqa.clone(),
                    ddq: ddqa.clone(),
                },
                None,
                symdyn::Form::Graph,
            )
            .expect("the tree evaluates");
        for (i, j) in [ia1, ia2].into_iter().enumerate() {
            close(
                &format!("state {k} P[{j}]"),
                d.tau[j],
                want.tau[i],
                max_abs(&want.tau),
                1e-9,
            );
        }
        if k == 0 {
            // Static: the weld holds p6 up. Position rows are p1 - p2, so sigma_xyz is the force on link1 (p6),
            // F = -m g. Rotation rows are e_k . (w2 - w1) in the anchor-1 frame, so the moment on p6 about the
            // anchor is -R1 sigma_r; it balances gravity's moment c x (m g): sigma_r = R1^T (c x m g) with
            // c = R1 c_local, i.e. c_local x (m R1^T g). R1 = R_a2(q) R(rpy) at closure.
            let g = [0.0, 0.0, -9.81];
            let r1 = mat_mul(
                mat_mul(rot(2, qa[0]), rot(1, qa[1])),
                mat_mul(
                    mat_mul(rot(2, WELD_RPY[2]), rot(1, WELD_RPY[1])),
                    rot(0, WELD_RPY[0]),
                ),
            );
            let gl: Vec<f64> = (0..3)
                .map(|i| (0..3).map(|j| r1[j][i] * g[j]).sum())
                .collect();
            let c = P6_COM;
            let mg = |i: usize| P6_MASS * gl[i];
            let moment = [
                c[1] * mg(2) - c[2] * mg(1),
                c[2] * mg(0) - c[0] * mg(2),
                c[0] * mg(1) - c[1] * mg(0),
            ];
            let want: Vec<f64> = g.iter().map(|x| -P6_MASS * x).chain(moment).collect();
            for (r, w) in want.iter().enumerate() {
                close(
                    &format!("static sigma[{}]", rows[r]),
                    d.sigma[r],
                    *w,
                    max_abs(&want),
                    1e-9,
                );
            }
        }
    }
}

/// Where the loops lose a constraint (the Delta-like mechanism at q = 0, its passive joints' Jacobian singular)
/// the exported closed-chain inverse dynamics gives NaN, in Octave as in C: Octave's backslash would warn and
/// return finite values there.
#[test]
fn a_singular_closure_is_nan_in_octave_as_in_c() {
    if !(common::have_tool("gcc") && common::have_tool("octave-cli")) {
        return;
    }
    let (_, urdf, _) = mechanism!("delta");
    let m = generate(urdf, &Options::default()).expect("generates");
    let (n, rows) = (m.dof(), m.closure.as_ref().unwrap().rows.len());
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/export-tests/loops/delta-singular");
    std::fs::create_dir_all(&d).unwrap();
    let mut outputs = Output::ALL.to_vec();
    outputs.extend(Output::CLOSURE);
    let opts = ExportOptions { outputs };
    let code = |t| export::export(&m, t, &opts).expect("export");
    let run = |cmd: &mut Command| {
        let o = cmd.current_dir(&d).output().expect("tool runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    std::fs::write(d.join(export::c::header_name(&m)), code(Target::CHeader)).unwrap();
    std::fs::write(d.join("dynamics.c"), code(Target::C)).unwrap();
    let p = names::prefix(&m.robot.name);
    std::fs::write(
        d.join("main.c"),
        format!(
            "#include <stdio.h>\n#include \"{h}\"\nint main(void)\n{{\n  double q[{n}] = {{0}}, v[{n}] = {{0}}, a[{n}] = {{0}}, P[{n}], s[{rows}];\n  int i;\n  {p}_closed_inverse_dynamics(q, v, a, P, s);\n  for (i = 0; i < {rows}; i++) printf(\"%g\\n\", s[i]);\n  return 0;\n}}\n",
            h = export::c::header_name(&m)
        ),
    )
    .unwrap();
    run(Command::new("gcc").args(common::C_FLAGS).args([
        "dynamics.c",
        "main.c",
        "-o",
        "main",
        "-lm",
    ]));
    let c_sigma = run(&mut Command::new(d.join("main")));
    let f = export::matlab::function_name(&m);
    std::fs::write(d.join(format!("{f}.m")), code(Target::Matlab)).unwrap();
    std::fs::write(
        d.join("main.m"),
        format!("1;\nd = {f}();\n[P, s] = d.closed_inverse_dynamics(zeros({n}, 1), zeros({n}, 1), zeros({n}, 1));\nfprintf('%g\\n', s);\n"),
    )
    .unwrap();
    let m_sigma = run(Command::new("octave-cli").args(["--no-gui", "--norc", "--quiet", "main.m"]));
    let nan = |out: &str| {
        out.lines()
            .filter(|l| l.trim().trim_start_matches('-').eq_ignore_ascii_case("nan"))
            .count()
    };
    assert_eq!(
        nan(&c_sigma),
        rows,
        "C's sigma at the singular pose: {c_sigma}"
    );
    assert_eq!(
        nan(&m_sigma),
        rows,
        "Octave's sigma at the singular pose: {m_sigma}"
    );
}
