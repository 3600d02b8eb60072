//! Identification against Pinocchio (scripts/make_regressor_fixtures.py): the regressor equals
//! `computeJointTorqueRegressor` after mapping Pinocchio's 10 parameters per joint to symdyn's (a permutation:
//! both take the inertia about the joint-frame origin in the joint frame), Y theta = tau; the number of base
//! parameters is the numerical rank Pinocchio's stacked regressor has (planar 2R: 6 with gravity in its plane,
//! 4 with gravity along its axes), Y_b theta_b = Y theta. The exported regressor and base regressor, run in
//! every language (gcc, rustc, node, python3 with and without numpy, octave-cli), give Pinocchio's Y entry by
//! entry and its tau; a missing tool fails the test when SYMDYN_REQUIRE_TOOLS is set.
#![cfg(not(target_family = "wasm"))]

mod common;

use serde::Deserialize;
use std::process::Command;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::identify::{identify, Identification};
use symdyn::model::{Frames, Grouping};
use symdyn::reduce::Output;
use symdyn::{generate, Model, Options};

#[derive(Deserialize, Clone)]
struct Fx {
    dof_names: Vec<String>,
    symdyn_to_pinocchio_index: Vec<usize>,
    symdyn_param_names: Vec<String>,
    theta_symdyn: Vec<f64>,
    base_rank: usize,
    base_rank_gravity_normal: Option<usize>,
    gravity_normal: Option<Vec<f64>>,
    states: Vec<St>,
}

#[derive(Deserialize, Clone)]
struct St {
    q: Vec<f64>,
    dq: Vec<f64>,
    ddq: Vec<f64>,
    tau: Vec<f64>,
    #[serde(rename = "Y")]
    y: Vec<Vec<f64>>,
}

fn robots() -> Vec<(&'static str, &'static str, Fx)> {
    macro_rules! r {
        ($name:literal, $urdf:literal) => {
            (
                $name,
                include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $urdf)),
                serde_json::from_str::<Fx>(include_str!(concat!(
                    env!("CARGO_MANIFEST_DIR"),
                    "/tests/data/fixtures/regressor/",
                    $name,
                    ".json"
                )))
                .expect("fixture parses"),
            )
        };
    }
    vec![
        r!("planar2r", "robots/planar2r.urdf"),
        r!("puma560", "robots/puma560.urdf"),
        r!("ur5", "tests/data/reference/urdf/ur5.urdf"),
        r!("panda_arm", "tests/data/reference/urdf/panda_arm.urdf"),
    ]
}

/// symdyn's parameters of a body, in order: the inertia tensor's entries and the first moments about the
/// body-frame origin in the body frame, then the mass.
const SYMDYN_PARAMS: [&str; 10] = ["XX", "XY", "XZ", "YY", "YZ", "ZZ", "MX", "MY", "MZ", "M"];

/// Pinocchio's index of symdyn's parameter k of a body, in Pinocchio's order per joint
/// [m, mc_x, mc_y, mc_z, Ixx, Ixy, Iyy, Ixz, Iyz, Izz]. Both take the inertia about the joint (body) frame's
/// origin in that frame, so the map is a permutation without signs: XX -> Ixx (4), XY -> Ixy (5),
/// XZ -> Ixz (7), YY -> Iyy (6), YZ -> Iyz (8), ZZ -> Izz (9), MX, MY, MZ -> mc (1, 2, 3), M -> m (0).
const PINOCCHIO_INDEX: [usize; 10] = [4, 5, 7, 6, 8, 9, 1, 2, 3, 0];

/// Pinocchio's regressor column of symdyn's parameter j: parameter j % 10 of body j / 10, whose joint is
/// Pinocchio's joint j / 10 (serial chains, the same DOF order).
fn pinocchio_column(j: usize) -> usize {
    10 * (j / 10) + PINOCCHIO_INDEX[j % 10]
}

fn close(what: &str, a: f64, b: f64, scale: f64) {
    assert!(
        (a - b).abs() <= 1e-9 * scale.max(1.0),
        "{what}: {a} vs {b} (diff {:e})",
        a - b
    );
}

#[test]
fn regressor_equals_pinocchio_and_reproduces_tau() {
    for (name, urdf, fx) in robots() {
        let m = generate(urdf, &Options::default()).expect("generates");
        assert_eq!(m.dof_names(), fx.dof_names, "{name}: DOF order");
        let id = identify(&m).expect("identifies");
        assert_eq!(
            id.params, fx.symdyn_param_names,
            "{name}: parameter names and order"
        );
        let np = id.params.len();
        assert_eq!(np, 10 * m.dof(), "{name}: one body per DOF");
        assert_eq!(
            fx.symdyn_to_pinocchio_index, PINOCCHIO_INDEX,
            "{name}: column map"
        );
        for (j, p) in id.params.iter().enumerate() {
            let want = format!("{}{}", SYMDYN_PARAMS[j % 10], j / 10 + 1);
            assert_eq!(*p, want, "{name}: parameter {j}");
        }
        assert_eq!(id.values.len(), fx.theta_symdyn.len(), "{name}: parameters");
        assert!(!fx.states.is_empty(), "{name}: fixture states");
        for (j, (a, b)) in id.values.iter().zip(&fx.theta_symdyn).enumerate() {
            close(&format!("{name} theta[{j}] from the URDF"), *a, *b, b.abs());
        }
        let n = m.dof();
        for (k, st) in fx.states.iter().enumerate() {
            let s = symdyn::State {
                q: st.q.clone(),
                dq: st.dq.clone(),
                ddq: st.ddq.clone(),
            };
            let vals = m.values(&s, None).unwrap();
            let y = id.regressor.graph.eval(&id.regressor.nodes, &vals);
            assert_eq!(y.len(), n * np);
            let scale = st.y.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
            for i in 0..n {
                for j in 0..np {
                    let pj = pinocchio_column(j);
                    close(
                        &format!("{name} state {k} Y[{i}][{}]", id.params[j]),
                        y[i * np + j],
                        st.y[i][pj],
                        scale,
                    );
                }
                let tau: f64 = (0..np).map(|j| y[i * np + j] * id.values[j]).sum();
                close(
                    &format!("{name} state {k} (Y theta)[{i}]"),
                    tau,
                    st.tau[i],
                    st.tau[i].abs(),
                );
            }
            // the base regressor with the base parameters gives the same torques
            let yb = id
                .base_regressor
                .graph
                .eval(&id.base_regressor.nodes, &vals);
            let tb = id.base_values(&id.values);
            for i in 0..n {
                let t: f64 = (0..id.rank).map(|c| yb[i * id.rank + c] * tb[c]).sum();
                close(
                    &format!("{name} state {k} (Y_b theta_b)[{i}]"),
                    t,
                    st.tau[i],
                    st.tau[i].abs(),
                );
            }
        }
        assert_eq!(
            id.rank, fx.base_rank,
            "{name}: base parameters = numerical rank"
        );
        assert_eq!(id.base.len(), id.rank);
    }
}

#[test]
fn planar_2r_base_parameters_with_gravity_in_and_normal_to_its_plane() {
    let (_, urdf, fx) = robots().into_iter().next().unwrap();
    let id = identify(&generate(urdf, &Options::default()).unwrap()).unwrap();
    assert_eq!(id.rank, 6);
    let texts: Vec<&str> = id.base.iter().map(|b| b.text.as_str()).collect();
    assert!(texts.contains(&"ZZ1R = ZZ1 + 0.25 M2"), "{texts:?}");
    assert!(texts.contains(&"MX1R = MX1 + 0.5 M2"), "{texts:?}");
    let g = fx.gravity_normal.expect("gravity along the axes");
    let normal = Options {
        gravity: [g[0], g[1], g[2]],
        ..Options::default()
    };
    let id = identify(&generate(urdf, &normal).unwrap()).unwrap();
    assert_eq!(Some(id.rank), fx.base_rank_gravity_normal);
    assert_eq!(id.rank, 4);
}

/// A robot's exported regressor (Y and Yb), checked against its Pinocchio fixture.
struct Exported {
    label: &'static str,
    model: Model,
    id: Identification,
    fx: Fx,
}

impl Exported {
    /// The parameters the exported functions take last (a symbolic model's), else none.
    fn params(&self) -> Option<&[f64]> {
        (!self.model.param_values.is_empty()).then_some(&self.model.param_values[..])
    }

    fn code(&self, t: Target) -> String {
        let o = ExportOptions {
            outputs: vec![Output::Y, Output::Yb],
        };
        export::export(&self.model, t, &o).expect("export")
    }

    /// The fixture states' q, dq or ddq as a nested literal.
    fn table(&self, pick: fn(&St) -> &Vec<f64>, open: &str, close: &str) -> String {
        common::table(self.fx.states.iter().map(pick), open, close)
    }
}

/// The fixture robots with numeric parameters, and PUMA 560 with symbolic ones (whose regressor takes params
/// and never reads them).
fn exported() -> Vec<Exported> {
    let mut v: Vec<Exported> = robots()
        .into_iter()
        .map(|(label, urdf, fx)| {
            let model = generate(urdf, &Options::default()).expect("generates");
            let id = identify(&model).expect("identifies");
            Exported {
                label,
                model,
                id,
                fx,
            }
        })
        .collect();
    let (_, urdf, fx) = robots().into_iter().nth(1).unwrap();
    let model = generate(
        urdf,
        &Options {
            symbolic: true,
            ..Options::default()
        },
    )
    .expect("generates");
    let id = identify(&model).expect("identifies");
    v.push(Exported {
        label: "puma560_symbolic",
        model,
        id,
        fx,
    });
    v
}

/// A driver's output: per fixture state a line `Y ...` (row-major, DOF x standard parameters) and a line
/// `Yb ...` (row-major, DOF x base parameters). Every entry of Y equals Pinocchio's regressor (columns mapped);
/// Y = Y_b G entry by entry (G: the base parameters' definitions, theta_b = G theta), and Y_b theta_b equals
/// Pinocchio's tau.
fn check_printed(e: &Exported, lang: &str, text: &str) {
    let what = format!("{lang} {}", e.label);
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(
        lines.len(),
        2 * e.fx.states.len(),
        "{what}: printed lines\n{text}"
    );
    let (n, np, r) = (e.model.dof(), e.id.params.len(), e.id.rank);
    let tb = e.id.base_values(&e.id.values);
    let gmax =
        e.id.base
            .iter()
            .flat_map(|b| b.terms.iter().map(|t| t.1.abs()))
            .fold(1.0f64, f64::max);
    for (k, st) in e.fx.states.iter().enumerate() {
        let row = |line: &str, label: &str, len: usize| -> Vec<f64> {
            let mut it = line.split_whitespace();
            assert_eq!(it.next(), Some(label), "{what} state {k}: line label");
            let v: Vec<f64> = it
                .map(|x| {
                    x.parse()
                        .unwrap_or_else(|_| panic!("{what}: not a number: {x}"))
                })
                .collect();
            assert_eq!(v.len(), len, "{what} state {k}: entries of {label}");
            v
        };
        let y = row(lines[2 * k], "Y", n * np);
        let yb = row(lines[2 * k + 1], "Yb", n * r);
        let scale = st.y.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
        let mut g = vec![vec![0.0; np]; r];
        for (c, b) in e.id.base.iter().enumerate() {
            for &(j, coef) in &b.terms {
                g[c][j] = coef;
            }
        }
        for i in 0..n {
            for j in 0..np {
                let want = st.y[i][pinocchio_column(j)];
                let at = format!("{what} state {k} Y[{i}][{}]", e.id.params[j]);
                close(&at, y[i * np + j], want, scale);
                let ybg: f64 = (0..r).map(|c| yb[i * r + c] * g[c][j]).sum();
                close(&format!("{at} from Y_b G"), ybg, want, scale * gmax);
            }
            let t: f64 = (0..r).map(|c| yb[i * r + c] * tb[c]).sum();
            close(
                &format!("{what} state {k} (Y_b theta_b)[{i}]"),
                t,
                st.tau[i],
                st.tau[i].abs(),
            );
        }
    }
}

#[test]
fn exported_c_regressor_equals_pinocchio() {
    if !common::have_tool("gcc") {
        return;
    }
    for e in exported() {
        let d = common::out_dir("regressor-c", e.label);
        let m = &e.model;
        let h = export::c::header_name(m);
        std::fs::write(d.join(&h), e.code(Target::CHeader)).unwrap();
        std::fs::write(d.join("regressor.c"), e.code(Target::C)).unwrap();
        let p = names::prefix(&m.robot.name);
        let (n, s) = (m.dof(), e.fx.states.len());
        let (ny, nb) = (n * e.id.params.len(), n * e.id.rank);
        let mut drv = format!("#include <stdio.h>\n#include \"{h}\"\n");
        for (name, pick) in [
            ("Q", (|x| &x.q) as fn(&St) -> &Vec<f64>),
            ("DQ", |x| &x.dq),
            ("DDQ", |x| &x.ddq),
        ] {
            drv += &format!(
                "static const double {name}[{s}][{n}] = {};\n",
                e.table(pick, "{", "}")
            );
        }
        let pa = match e.params() {
            Some(v) => {
                drv += &format!(
                    "static const double P[{}] = {{{}}};\n",
                    v.len(),
                    common::nums(v)
                );
                ", P"
            }
            None => "",
        };
        drv += &format!("static double Y[{ny}], Yb[{nb}];\n");
        drv += "static void pr(const char *l, const double *v, int m)\n{\n    printf(\"%s\", l);\n    for (int i = 0; i < m; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n";
        drv += &format!(
            "int main(void)\n{{\n    for (int k = 0; k < {s}; k++) {{\n        {p}_regressor(Q[k], DQ[k], DDQ[k]{pa}, Y);\n        {p}_base_regressor(Q[k], DQ[k], DDQ[k]{pa}, Yb);\n        pr(\"Y\", Y, {ny});\n        pr(\"Yb\", Yb, {nb});\n    }}\n    return 0;\n}}\n"
        );
        std::fs::write(d.join("main.c"), drv).unwrap();
        common::run(
            Command::new("gcc")
                .current_dir(&d)
                .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"])
                .args(["regressor.c", "main.c", "-o", "main", "-lm"]),
            &format!("gcc {}", e.label),
        );
        let out = common::run(&mut Command::new(d.join("main")), "C driver");
        check_printed(&e, "C", &out);
    }
}

#[test]
fn exported_rust_regressor_equals_pinocchio() {
    if !common::have_tool("rustc") {
        return;
    }
    for e in exported() {
        let d = common::out_dir("regressor-rust", e.label);
        let (n, s) = (e.model.dof(), e.fx.states.len());
        std::fs::write(d.join("regressor.rs"), e.code(Target::Rust)).unwrap();
        let mut drv = String::from("mod regressor;\n");
        for (name, pick) in [
            ("Q", (|x| &x.q) as fn(&St) -> &Vec<f64>),
            ("DQ", |x| &x.dq),
            ("DDQ", |x| &x.ddq),
        ] {
            drv += &format!(
                "const {name}: [[f64; {n}]; {s}] = {};\n",
                e.table(pick, "[", "]")
            );
        }
        let pa = match e.params() {
            Some(v) => {
                drv += &format!("const P: [f64; {}] = [{}];\n", v.len(), common::nums(v));
                ", &P"
            }
            None => "",
        };
        drv += "fn pr(l: &str, v: &[f64]) {\n    print!(\"{l}\");\n    for x in v {\n        print!(\" {x:?}\");\n    }\n    println!();\n}\n";
        drv += &format!(
            "fn main() {{\n    for k in 0..{s} {{\n        pr(\"Y\", &regressor::regressor(&Q[k], &DQ[k], &DDQ[k]{pa}).concat());\n        pr(\"Yb\", &regressor::base_regressor(&Q[k], &DQ[k], &DDQ[k]{pa}).concat());\n    }}\n}}\n"
        );
        std::fs::write(d.join("main.rs"), drv).unwrap();
        common::run(
            Command::new("rustc")
                .current_dir(&d)
                .args(["--edition", "2021", "-C", "opt-level=0", "-D", "warnings"])
                .args(["main.rs", "-o", "main"]),
            &format!("rustc {}", e.label),
        );
        let out = common::run(&mut Command::new(d.join("main")), "Rust driver");
        check_printed(&e, "Rust", &out);
    }
}

#[test]
fn exported_js_and_ts_regressor_equals_pinocchio() {
    if !common::have_tool("node") {
        return;
    }
    for e in exported() {
        let d = common::out_dir("regressor-js", e.label);
        std::fs::write(d.join("regressor.mjs"), e.code(Target::Js)).unwrap();
        std::fs::write(
            d.join("regressor_ts.mjs"),
            common::strip_ts(&e.code(Target::Ts)),
        )
        .unwrap();
        for (lang, module) in [("JS", "regressor.mjs"), ("TS", "regressor_ts.mjs")] {
            let mut drv = format!("import * as d from './{module}';\n");
            drv += &format!("const Q = {};\n", e.table(|x| &x.q, "[", "]"));
            drv += &format!("const DQ = {};\n", e.table(|x| &x.dq, "[", "]"));
            drv += &format!("const DDQ = {};\n", e.table(|x| &x.ddq, "[", "]"));
            let pa = match e.params() {
                Some(v) => {
                    drv += &format!("const P = [{}];\n", common::nums(v));
                    ", P"
                }
                None => "",
            };
            drv += "const pr = (l, v) => {\n  if (!(v instanceof Float64Array)) throw new Error(`${l}: not a Float64Array`);\n  console.log([l, ...Array.from(v, String)].join(' '));\n};\n";
            drv += &format!(
                "for (let k = 0; k < Q.length; k++) {{\n  pr('Y', d.regressor(Q[k], DQ[k], DDQ[k]{pa}));\n  pr('Yb', d.base_regressor(Q[k], DQ[k], DDQ[k]{pa}));\n}}\n"
            );
            let file = format!("driver_{lang}.mjs");
            std::fs::write(d.join(&file), drv).unwrap();
            let out = common::run(
                Command::new("node").current_dir(&d).arg(&file),
                &format!("node {lang} {}", e.label),
            );
            check_printed(&e, lang, &out);
        }
    }
}

#[test]
fn exported_python_and_numpy_regressor_equals_pinocchio() {
    if !common::have_tool("python3") {
        return;
    }
    let numpy_ok = common::have_numpy();
    for e in exported() {
        for (lang, target, numpy) in [
            ("python", Target::Python, false),
            ("numpy", Target::Numpy, true),
        ] {
            if numpy && !numpy_ok {
                continue;
            }
            let d = common::out_dir(&format!("regressor-{lang}"), e.label);
            std::fs::write(d.join("regressor.py"), e.code(target)).unwrap();
            let mut drv =
                String::from("import sys\nsys.path.insert(0, '.')\nimport regressor as d\n");
            drv += &format!("Q = {}\n", e.table(|x| &x.q, "[", "]"));
            drv += &format!("DQ = {}\n", e.table(|x| &x.dq, "[", "]"));
            drv += &format!("DDQ = {}\n", e.table(|x| &x.ddq, "[", "]"));
            let pa = match e.params() {
                Some(v) => {
                    drv += &format!("P = [{}]\n", common::nums(v));
                    ", P"
                }
                None => "",
            };
            if numpy {
                // the NumPy module returns arrays: the driver passes arrays too
                drv +=
                    "import numpy as np\nQ, DQ, DDQ = np.array(Q), np.array(DQ), np.array(DDQ)\n";
                drv += "flat = lambda v: [float(x) for x in np.asarray(v).ravel()]\n";
            } else {
                drv += "flat = lambda v: [x for r in v for x in r]\n";
            }
            drv += "pr = lambda l, v: print(l, *[repr(float(x)) for x in flat(v)])\n";
            drv += &format!(
                "for k in range(len(Q)):\n    pr('Y', d.regressor(Q[k], DQ[k], DDQ[k]{pa}))\n    pr('Yb', d.base_regressor(Q[k], DQ[k], DDQ[k]{pa}))\n"
            );
            std::fs::write(d.join("driver.py"), drv).unwrap();
            let out = common::run(
                Command::new("python3").current_dir(&d).arg("driver.py"),
                &format!("python3 {lang} {}", e.label),
            );
            check_printed(&e, lang, &out);
        }
    }
}

#[test]
fn exported_matlab_regressor_runs_in_octave_and_equals_pinocchio() {
    if !common::have_tool("octave-cli") {
        return;
    }
    for e in exported() {
        let d = common::out_dir("regressor-matlab", e.label);
        let main = export::matlab::function_name(&e.model);
        std::fs::write(d.join(format!("{main}.m")), e.code(Target::Matlab)).unwrap();
        let mat = |pick: fn(&St) -> &Vec<f64>| {
            let rows: Vec<String> = e.fx.states.iter().map(|s| common::nums(pick(s))).collect();
            format!("[{}]", rows.join("; "))
        };
        let mut drv = String::from(
            "1;\nfunction pr(l, v)\n  fprintf('%s', l);\n  fprintf(' %.17g', v);\n  fprintf('\\n');\nend\n",
        );
        drv += &format!("d = {main}();\n");
        drv += &format!(
            "Q = {};\nDQ = {};\nDDQ = {};\n",
            mat(|x| &x.q),
            mat(|x| &x.dq),
            mat(|x| &x.ddq)
        );
        let pa = match e.params() {
            Some(v) => {
                drv += &format!("P = [{}]';\n", common::nums(v));
                ", P"
            }
            None => "",
        };
        drv += &format!(
            "for k = 1:size(Q, 1)\n  q = Q(k, :)'; dq = DQ(k, :)'; ddq = DDQ(k, :)';\n  Y = d.regressor(q, dq, ddq{pa}); pr('Y', reshape(Y.', 1, []));\n  Yb = d.base_regressor(q, dq, ddq{pa}); pr('Yb', reshape(Yb.', 1, []));\nend\n"
        );
        std::fs::write(d.join("driver.m"), drv).unwrap();
        let out = common::run(
            Command::new("octave-cli")
                .current_dir(&d)
                .args(["--no-gui", "--norc", "--quiet", "driver.m"]),
            &format!("octave {}", e.label),
        );
        check_printed(&e, "MATLAB", &out);
    }
}

fn base_options(symbolic: bool) -> Options {
    Options {
        symbolic,
        base_params: true,
        ..Options::default()
    }
}

/// The model in base parameters (symbolic: its parameters are theta_b and g; numeric: the same constants)
/// gives Pinocchio's tau at the fixture states, from the graph and, for the small robots, from the reduced
/// expressions.
#[test]
fn model_in_base_parameters_gives_pinocchio_tau() {
    for (name, urdf, fx) in robots() {
        let id = identify(&generate(urdf, &Options::default()).unwrap()).unwrap();
        let base = generate(urdf, &base_options(true)).expect("base-parameter model");
        let mut want: Vec<String> = id.base.iter().map(|b| b.name.clone()).collect();
        want.push("g".into());
        assert_eq!(base.symbols.param_names, want, "{name}: parameters");
        assert!(
            id.rank < 10 * base.robot.bodies.len(),
            "{name}: fewer base than standard parameters"
        );
        let tb = id.base_values(&id.values);
        for (k, (a, b)) in base.param_values.iter().zip(&tb).enumerate() {
            close(&format!("{name} theta_b[{k}]"), *a, *b, b.abs());
        }
        let numeric = generate(urdf, &base_options(false)).unwrap();
        let reduced = (base.dof() <= 6)
            .then(|| symdyn::reduce(&base, &symdyn::ReduceOptions::default()).expect("reduces"));
        for (k, st) in fx.states.iter().enumerate() {
            let s = symdyn::State {
                q: st.q.clone(),
                dq: st.dq.clone(),
                ddq: st.ddq.clone(),
            };
            let mut forms = vec![
                (
                    "symbolic graph",
                    base.eval(&s, None, symdyn::Form::Graph).unwrap(),
                ),
                (
                    "numeric graph",
                    numeric.eval(&s, None, symdyn::Form::Graph).unwrap(),
                ),
            ];
            if let Some(r) = &reduced {
                forms.push(("reduced", r.eval(&s, None, symdyn::Form::Reduced).unwrap()));
            }
            for (form, d) in forms {
                for i in 0..base.dof() {
                    close(
                        &format!("{name} {form} state {k} tau[{i}]"),
                        d.tau[i],
                        st.tau[i],
                        st.tau[i].abs(),
                    );
                }
            }
        }
    }
}

/// The substitution is exact for every theta, not only the URDF's: each base parameter stands in the place of
/// the standard parameter it keeps (its Y_b column is that parameter's Y column), the others are zero, and the
/// model in base parameters at theta_b(theta) equals the standard model at theta, for random theta and states.
#[test]
fn base_substitution_is_exact_for_any_parameters() {
    for ((name, urdf, _), grouping) in robots()
        .into_iter()
        .flat_map(|r| [(r.clone(), Grouping::Rules), (r, Grouping::Rank)])
    {
        let name = format!("{name} ({grouping:?})");
        let std_model = symbolic_model(urdf, grouping, Frames::Auto);
        let id = identify(&std_model).unwrap();
        assert_eq!(id.grouping, grouping, "{name}");
        assert!(
            id.grouping_residual < 1e-10,
            "{name}: grouping residual {:e}",
            id.grouping_residual
        );
        let sub = id.substitution();
        for (k, b) in id.base.iter().enumerate() {
            assert_eq!(b.terms[0], (b.keeps, 1.0), "{name} {}: keeps first", b.name);
            // one slot per base parameter
            assert_eq!(
                sub.slot.iter().flatten().filter(|s| s.0 == k).count(),
                1,
                "{name} {}",
                b.name
            );
            // by the rank alone, the grouped parameters come after the one kept (greedy in parameter order)
            assert!(
                grouping == Grouping::Rules || b.terms[1..].iter().all(|&(j, _)| j > b.keeps),
                "{name} {}",
                b.text
            );
        }
        assert_eq!(sub.slot.iter().flatten().count(), id.rank);
        let base = generate(
            urdf,
            &Options {
                grouping,
                ..base_options(true)
            },
        )
        .unwrap();
        let mut rng = common::Rng(0x9e37_79b9_7f4a_7c15);
        for k in 0..5 {
            // theta: each URDF value scaled by a random factor, plus noise (any theta, physical or not)
            let theta: Vec<f64> = id
                .values
                .iter()
                .map(|v| v * (1.0 + rng.sym(0.5)) + rng.sym(0.1))
                .collect();
            let mut p_std = theta.clone();
            p_std.push(9.81);
            let mut p_base = id.base_values(&theta);
            p_base.push(9.81);
            let s = rng.state(base.dof());
            let a = std_model
                .eval(&s, Some(&p_std), symdyn::Form::Graph)
                .unwrap();
            let b = base.eval(&s, Some(&p_base), symdyn::Form::Graph).unwrap();
            let scale = a.tau.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for i in 0..base.dof() {
                close(
                    &format!("{name} draw {k} tau[{i}]"),
                    b.tau[i],
                    a.tau[i],
                    scale,
                );
                for j in 0..base.dof() {
                    close(
                        &format!("{name} draw {k} M[{i}][{j}]"),
                        b.m[i][j],
                        a.m[i][j],
                        scale,
                    );
                }
            }
        }
    }
}

/// The substitution a numeric model's recursions compete through is found over fewer random states than
/// identification's: it is identification's substitution all the same (the same base parameters in the same
/// slots, coefficients and values to rounding), exact to `BASE_EXACT_TOL`, on every fixture robot and with
/// either grouping.
#[test]
fn the_competing_substitution_over_fewer_states_is_identification_s() {
    for ((name, urdf, _), grouping) in robots()
        .into_iter()
        .flat_map(|r| [(r.clone(), Grouping::Rules), (r, Grouping::Rank)])
    {
        let name = format!("{name} ({grouping:?})");
        let m = numeric_model(urdf, grouping);
        let id = identify(&m).unwrap();
        let (sub, residual) = symdyn::identify::base_substitution(&m).unwrap();
        assert!(
            residual <= symdyn::rules::numeric::BASE_EXACT_TOL,
            "{name}: residual {residual:e}"
        );
        let want = id.substitution();
        assert_eq!(sub.slot.len(), want.slot.len(), "{name}: slots");
        for (k, (a, b)) in sub.slot.iter().zip(&want.slot).enumerate() {
            assert_eq!(a.map(|s| s.0), b.map(|s| s.0), "{name}: slot {k}");
        }
        let names = |s: &symdyn::identify::BaseSubstitution| {
            s.base.iter().map(|b| b.name.clone()).collect::<Vec<_>>()
        };
        assert_eq!(names(&sub), names(&want), "{name}: base parameters");
        for (a, b) in sub.base.iter().zip(&want.base) {
            let at =
                |b: &symdyn::identify::BaseParam| b.terms.iter().map(|t| t.0).collect::<Vec<_>>();
            assert_eq!(at(a), at(b), "{name} {}: terms", a.name);
            for (x, y) in a.terms.iter().zip(&b.terms) {
                close(
                    &format!("{name} {} coefficient", a.name),
                    x.1,
                    y.1,
                    y.1.abs(),
                );
            }
        }
        let scale = want.values.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (k, (x, y)) in sub.values.iter().zip(&want.values).enumerate() {
            close(&format!("{name} value {k}"), *x, *y, scale);
        }
    }
}

/// P in base parameters is cheaper than P in standard parameters (PUMA 560, symbolic); a numeric model lets
/// its recursions in base parameters compete by default (the grouped parameters' zeros customised away), so
/// its P is the base-parameter model's or cheaper, and below the standard parameters' own recursion in every
/// framing of the model.
#[test]
fn p_in_base_parameters_costs_less() {
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let p = |o: &Options| {
        let m = generate(urdf, o).unwrap();
        let c = m.outputs.iter().find(|c| c.output == Output::P).unwrap();
        c.graph.counts(&c.nodes, &m.symbols)
    };
    let symbolic = Options {
        symbolic: true,
        ..Options::default()
    };
    let (std_counts, base_counts) = (p(&symbolic), p(&base_options(true)));
    assert!(
        base_counts.mul < std_counts.mul && base_counts.add < std_counts.add,
        "symbolic: P in base parameters {base_counts:?}, standard {std_counts:?}"
    );
    for (name, urdf, _) in robots() {
        let m = generate(urdf, &Options::default()).unwrap();
        let c = m.outputs.iter().find(|c| c.output == Output::P).unwrap();
        let default = c.graph.counts(&c.nodes, &m.symbols);
        let b = generate(urdf, &base_options(false)).unwrap();
        let bc = b.outputs.iter().find(|c| c.output == Output::P).unwrap();
        let base = bc.graph.counts(&bc.nodes, &b.symbols);
        // the standard parameters' recursion of P in each of the model's framings
        let mut symbols = m.symbols.clone();
        for robot in m.framings() {
            let all = symdyn::recursion::recursive::recursive_all(
                &mut symdyn::recursion::recursive::Source {
                    robot,
                    symbolic: false,
                    base: None,
                    symbols: &mut symbols,
                },
            );
            let standard = all
                .iter()
                .find(|c| c.output == Output::P)
                .and_then(|c| c.recursive)
                .unwrap();
            assert!(
                default.mul < standard.mul && default.add < standard.add,
                "{name}: numeric P {default:?}, the standard parameters' recursion {standard:?}"
            );
        }
        assert!(
            default.mul + default.add <= base.mul + base.add,
            "{name}: numeric P {default:?}, in base parameters {base:?}"
        );
    }
}

/// Y and Y_b are computed in the cheapest of the model's framings (`Frames::Auto`: the internal frames searched
/// for P, for H, and the URDF's), with the URDF frames' parameters in each: never dearer than in the URDF's
/// frames or in the internal frames alone, and the same columns (Y theta = tau is checked above on the
/// chosen code).
#[test]
fn regressor_is_computed_in_the_cheapest_framing() {
    for (name, urdf, _) in robots() {
        let id = |frames: Frames| {
            let m = generate(
                urdf,
                &Options {
                    frames,
                    ..Options::default()
                },
            )
            .unwrap();
            identify(&m).unwrap()
        };
        let auto = id(Frames::Auto);
        for other in [Frames::Urdf, Frames::Internal] {
            let o = id(other);
            assert_eq!(
                auto.params, o.params,
                "{name} {other:?}: the same parameters"
            );
            assert_eq!(auto.rank, o.rank, "{name} {other:?}");
            for (what, a, b) in [
                ("Y", &auto.regressor, &o.regressor),
                ("Y_b", &auto.base_regressor, &o.base_regressor),
            ] {
                let (a, b) = (a.recursive.unwrap(), b.recursive.unwrap());
                assert!(
                    (a.mul + a.add, a.mul) <= (b.mul + b.add, b.mul),
                    "{name}: {what} in the chosen framing {a:?} is dearer than in {other:?} {b:?}"
                );
            }
        }
    }
}

/// Y's entries as expressions (`symdyn::identify::regressor`): developed and reduced, each equals Pinocchio's regressor
/// entry at the fixture states (the zero entries too); the planar 2R's MX2 column is the hand derivation,
/// Y_1,MX2 = l1 (2 c2 q1'' + c2 q2'' - 2 s2 q1' q2' - s2 q2'^2) + g c12 and Y_2,MX2 = l1 (c2 q1'' + s2 q1'^2)
/// + g c12 (l1 = 0.5, g = 9.81, gravity in the plane along -y of the base: the URDF's axes).
#[test]
fn regressor_entries_developed_and_reduced_equal_pinocchio() {
    for (name, urdf, fx) in robots().into_iter().take(3) {
        let m = generate(urdf, &Options::default()).unwrap();
        let id = identify(&m).unwrap();
        let rx = symdyn::identify::regressor::develop(&m, &id).unwrap();
        assert!(rx.not_developed.is_none(), "{name}: {:?}", rx.not_developed);
        let np = id.params.len();
        assert_eq!(rx.entries.len() + rx.zero, m.dof() * np);
        let st = rx.stats(&id, m.dof());
        assert!(
            st.reduced.addends <= st.developed.addends && st.reduced.ops.mul < st.developed.ops.mul,
            "{name}: {st:?}"
        );
        for (k, s) in fx.states.iter().enumerate() {
            let vals = rx.symbols.values(&s.q, &s.dq, &s.ddq, &m.param_values, &[]);
            let scale = s.y.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
            let mut got = vec![0.0; m.dof() * np];
            for e in &rx.entries {
                let (d, r) = (e.developed.eval(&vals), e.reduced.eval(&vals));
                close(&format!("{name} state {k} {} reduced", e.name), r, d, scale);
                got[e.row * np + e.param] = r;
            }
            for i in 0..m.dof() {
                for j in 0..np {
                    let pj = pinocchio_column(j);
                    close(
                        &format!("{name} state {k} Y[{i}][{}]", id.params[j]),
                        got[i * np + j],
                        s.y[i][pj],
                        scale,
                    );
                }
            }
            if name == "planar2r" {
                let (q, dq, ddq) = (&s.q, &s.dq, &s.ddq);
                let (s2, c2, c12) = (q[1].sin(), q[1].cos(), (q[0] + q[1]).cos());
                let (l1, g) = (0.5, 9.81);
                let mx2 = id.params.iter().position(|p| p == "MX2").unwrap();
                let y1 = l1
                    * (2.0 * c2 * ddq[0] + c2 * ddq[1]
                        - 2.0 * s2 * dq[0] * dq[1]
                        - s2 * dq[1] * dq[1])
                    + g * c12;
                let y2 = l1 * (c2 * ddq[0] + s2 * dq[0] * dq[0]) + g * c12;
                close("planar2r Y_1,MX2 by hand", got[mx2], y1, 10.0);
                close("planar2r Y_2,MX2 by hand", got[np + mx2], y2, 10.0);
            }
        }
    }
}

/// `export --lang latex --outputs Y,Yb`: the document has the base parameters and the regressor's entries, and
/// compiles with pdflatex with no row off the page (PUMA 560).
#[test]
fn latex_document_with_the_regressor_compiles() {
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let m = generate(urdf, &Options::default()).unwrap();
    let opts = ExportOptions {
        outputs: vec![Output::Y, Output::Yb],
    };
    let doc = export::export(&m, Target::Latex, &opts).unwrap();
    assert!(
        doc.contains("\\paragraph{Base parameters.} The 36 identifiable combinations of the 60")
    );
    assert!(doc.contains("ZZ_{2R} &= ZZ_{2} "), "ZZ2R's definition");
    assert!(doc.contains("\\paragraph{Regressor.}"));
    assert!(doc.contains("Y_{2,MX_{3}} &="), "an entry of Y");
    // the default document stays as it was
    assert!(
        !export::export(&m, Target::Latex, &ExportOptions::default())
            .unwrap()
            .contains("Regressor")
    );
    common::assert_latex_fits_page("puma_regressor", &doc);
}

/// Y_b theta_b = Y theta within 1e-9 at `states` random states, each with its own random theta (the URDF's
/// values scaled and shifted), so the base regressor is exact for any parameters, not only the URDF's.
fn assert_base_exact(
    name: &str,
    m: &symdyn::model::Model,
    rules: &symdyn::identify::Identification,
    seed: u64,
    states: usize,
) {
    let np = rules.params.len();
    let n = m.dof();
    let mut rng = common::Rng(seed);
    for k in 0..states {
        let theta: Vec<f64> = rules
            .values
            .iter()
            .map(|v| v * (1.0 + rng.sym(0.5)) + rng.sym(0.1))
            .collect();
        let tb = rules.base_values(&theta);
        let s = rng.state(n);
        let vals = m.values(&s, None).unwrap();
        let y = rules.regressor.graph.eval(&rules.regressor.nodes, &vals);
        let yb = rules
            .base_regressor
            .graph
            .eval(&rules.base_regressor.nodes, &vals);
        for i in 0..n {
            let a: f64 = (0..np).map(|j| y[i * np + j] * theta[j]).sum();
            let b: f64 = (0..rules.rank)
                .map(|c| yb[i * rules.rank + c] * tb[c])
                .sum();
            let scale: f64 = (0..np).map(|j| (y[i * np + j] * theta[j]).abs()).sum();
            assert!(
                (a - b).abs() <= 1e-9 * scale.max(1.0),
                "{name} state {k} row {i}: Y theta {a}, Y_b theta_b {b}"
            );
        }
    }
}

/// Gautier-Khalil's grouping rules in closed form (the default) give as many base parameters as the
/// numerical rank (symdyn's over 200 states, and Pinocchio's stacked regressor's in the fixture), all from the
/// rules on these robots (none completed by the rank), and Y_b theta_b = Y theta at random states for random
/// theta (not only the URDF's), within 1e-9.
#[test]
fn closed_form_rules_give_the_rank_and_an_exact_base_regressor() {
    for (name, urdf, fx) in robots() {
        let m = generate(urdf, &Options::default()).unwrap();
        let rules = identify(&m).unwrap();
        let rank = identify(
            &generate(
                urdf,
                &Options {
                    grouping: Grouping::Rank,
                    ..Options::default()
                },
            )
            .unwrap(),
        )
        .unwrap();
        assert_eq!(rules.grouping, Grouping::Rules, "{name}");
        assert_eq!(rank.grouping, Grouping::Rank, "{name}");
        assert_eq!(rules.rank, rank.rank, "{name}: rules and rank");
        assert_eq!(rules.rank, fx.base_rank, "{name}: Pinocchio's rank");
        let from_rank: Vec<&str> = rules
            .base
            .iter()
            .filter(|b| b.source == symdyn::identify::Source::Rank)
            .map(|b| b.text.as_str())
            .collect();
        assert!(
            from_rank.is_empty(),
            "{name}: completed by the rank: {from_rank:?}"
        );
        assert_base_exact(name, &m, &rules, 0x2545_f491_4f6c_dd1d, 50);
    }
}

/// The PUMA 560's grouped parameters are the published closed forms: Khalil & Dombre's general rules
/// (ch. 12; Gautier & Khalil 1990) for revolute joint j in modified DH, written out here from the book,
///   XXR_j = XX_j - YY_j,
///   XXR_{j-1} = XX_{j-1} + YY_j + 2 r_j MZ_j + r_j^2 M_j,
///   XYR_{j-1} = XY_{j-1} + d_j S(a_j) (MZ_j + r_j M_j),   XZR_{j-1} = XZ_{j-1} - d_j C(a_j) (MZ_j + r_j M_j),
///   YYR_{j-1} = YY_{j-1} + C^2(a_j) YY_j + 2 r_j C^2(a_j) MZ_j + (d_j^2 + r_j^2 C^2(a_j)) M_j,
///   YZR_{j-1} = YZ_{j-1} + C(a_j) S(a_j) (YY_j + 2 r_j MZ_j + r_j^2 M_j),
///   ZZR_{j-1} = ZZ_{j-1} + S^2(a_j) YY_j + 2 r_j S^2(a_j) MZ_j + (d_j^2 + r_j^2 S^2(a_j)) M_j,
///   MXR_{j-1} = MX_{j-1} + d_j M_j,   MYR_{j-1} = MY_{j-1} - S(a_j) (MZ_j + r_j M_j),
///   MZR_{j-1} = MZ_{j-1} + C(a_j) (MZ_j + r_j M_j),   MR_{j-1} = M_{j-1} + M_j,
/// applied from j = 6 down to 1 (a joint on the base passes nothing on) to the PUMA's modified DH table
/// (Corke's data, the bundled URDF's frames: alpha = 0, 90, 0, -90, 90, -90 degrees; d = 0, 0, 0.4318,
/// 0.0203, 0, 0; r = 0, 0, 0.15005, 0.4318, 0, 0), leave 42 parameters, of which link 1's XXR1, XY1, XZ1,
/// YZ1, MXR1 and MYR1 are not identifiable (the particular rule for a first axis along gravity: only ZZR1
/// is): symdyn's 36 base parameters are the other 36, each with the book's definition. Two by hand with the
/// PUMA's numbers: ZZR2 = ZZ2 + d3^2 (M3 + M4 + M5 + M6), d3^2 = 0.4318^2 = 0.18645124 (alpha3 = 0, and
/// MR3 = M3 + ... + M6); ZZR1 = ZZ1 + YYR2 (alpha2 = 90 deg, d2 = r2 = 0) with YYR2's MZ3 coefficient
/// 2 r3 = 0.3001 and M3 coefficient d3^2 + r3^2 = 0.18645124 + 0.0225150025 = 0.2089662425.
#[test]
fn puma_grouped_parameters_are_the_published_closed_forms() {
    use std::collections::BTreeMap;
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let id = identify(&generate(urdf, &Options::default()).unwrap()).unwrap();
    let deg = std::f64::consts::PI / 180.0;
    let alpha = [0.0, 90.0, 0.0, -90.0, 90.0, -90.0].map(|a: f64| a * deg);
    let d = [0.0, 0.0, 0.4318, 0.0203, 0.0, 0.0];
    let r = [0.0, 0.0, 0.15005, 0.4318, 0.0, 0.0];
    let (xx, xy, xz, yy, yz, zz, mx, my, mz, m) = (0, 1, 2, 3, 4, 5, 6, 7, 8, 9);
    type Def = BTreeMap<usize, f64>;
    let mut def: Vec<Option<Def>> = (0..60).map(|x| Some(BTreeMap::from([(x, 1.0)]))).collect();
    let add = |to: &mut Def, from: &Def, k: f64| {
        for (&x, &c) in from {
            *to.entry(x).or_insert(0.0) += k * c;
        }
    };
    for j in (0..6).rev() {
        let p = |s: usize| 10 * j + s;
        let yyj = def[p(yy)].take().unwrap();
        let mzj = def[p(mz)].take().unwrap();
        let mj = def[p(m)].take().unwrap();
        add(def[p(xx)].as_mut().unwrap(), &yyj, -1.0);
        if j == 0 {
            continue;
        }
        let q = |s: usize| 10 * (j - 1) + s;
        let (sa, ca) = (alpha[j].sin(), alpha[j].cos());
        let (dj, rj) = (d[j], r[j]);
        // (MZ_j + r_j M_j) and (YY_j + 2 r_j MZ_j + r_j^2 M_j)
        let mut mzr = mzj.clone();
        add(&mut mzr, &mj, rj);
        let mut yyr = yyj.clone();
        add(&mut yyr, &mzj, 2.0 * rj);
        add(&mut yyr, &mj, rj * rj);
        let rules: [(usize, Vec<(&Def, f64)>); 10] = [
            (xx, vec![(&yyr, 1.0)]),
            (xy, vec![(&mzr, dj * sa)]),
            (xz, vec![(&mzr, -dj * ca)]),
            (yy, vec![(&yyr, ca * ca), (&mj, dj * dj)]),
            (yz, vec![(&yyr, ca * sa)]),
            (zz, vec![(&yyr, sa * sa), (&mj, dj * dj)]),
            (mx, vec![(&mj, dj)]),
            (my, vec![(&mzr, -sa)]),
            (mz, vec![(&mzr, ca)]),
            (m, vec![(&mj, 1.0)]),
        ];
        for (s, parts) in rules {
            for (from, k) in parts {
                add(def[q(s)].as_mut().unwrap(), from, k);
            }
        }
    }
    let survivors: Vec<usize> = (0..60).filter(|&x| def[x].is_some()).collect();
    assert_eq!(survivors.len(), 42, "the general rules leave 42");
    let not_identifiable = [xx, xy, xz, yz, mx, my];
    let expected: Vec<usize> = survivors
        .iter()
        .copied()
        .filter(|x| !not_identifiable.contains(x))
        .collect();
    let mut got: Vec<usize> = id.base.iter().map(|b| b.keeps).collect();
    got.sort();
    assert_eq!(got, expected, "symdyn's base parameters are the book's 36");
    for b in &id.base {
        let book = def[b.keeps].as_ref().unwrap();
        let mine: Def = b.terms.iter().copied().collect();
        let keys: std::collections::BTreeSet<usize> = book
            .iter()
            .filter(|(_, c)| c.abs() > 1e-12)
            .map(|(&x, _)| x)
            .chain(mine.keys().copied())
            .collect();
        for x in keys {
            let (a, e) = (
                mine.get(&x).copied().unwrap_or(0.0),
                book.get(&x).copied().unwrap_or(0.0),
            );
            assert!(
                (a - e).abs() < 1e-9,
                "{}: coefficient of {} is {a}, the book's {e}",
                b.text,
                id.params[x]
            );
        }
        assert_eq!(b.source, symdyn::identify::Source::Rules, "{}", b.text);
    }
    // the two by hand
    let coef = |name: &str, of: &str| {
        let b = id.base.iter().find(|b| b.name == name).unwrap();
        let j = id.params.iter().position(|p| p == of).unwrap();
        b.terms.iter().find(|t| t.0 == j).map_or(0.0, |t| t.1)
    };
    for of in ["M3", "M4", "M5", "M6"] {
        assert!((coef("ZZ2R", of) - 0.18645124).abs() < 1e-12, "ZZ2R, {of}");
    }
    assert!((coef("ZZ1R", "MZ3") - 0.3001).abs() < 1e-12);
    assert!((coef("ZZ1R", "M3") - 0.2089662425).abs() < 1e-12);
    assert!((coef("ZZ1R", "YY2") - 1.0).abs() < 1e-12);
}

/// The rules with prismatic joints and on a tree: the Stanford arm (prismatic joint 3 in the chain) and the
/// Panda with its hand (two prismatic fingers, one mimicking the other, on a tree). The prismatic link's
/// inertia tensor goes to its parent (no base parameter is named after XX3 .. ZZ3 of the Stanford arm, and
/// XX2R holds XX3 with coefficient 1), the count equals the rank alone's, the fingers' mimic pairing (which
/// no general rule covers) is completed by the rank, and Y_b theta_b = Y theta at random theta within 1e-9.
#[test]
fn rules_with_prismatic_joints_and_on_a_tree() {
    let stanford = symdyn::robot::bundled::robot("stanford").unwrap();
    let panda = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference/urdf/panda.urdf"
    ));
    for (name, urdf) in [("stanford", stanford), ("panda", panda)] {
        let id_of = |grouping| {
            let m = numeric_model(urdf, grouping);
            let id = identify(&m).unwrap();
            (m, id)
        };
        let (m, rules) = id_of(Grouping::Rules);
        let (_, rank) = id_of(Grouping::Rank);
        assert_eq!(rules.rank, rank.rank, "{name}: rules and rank");
        let from_rank = rules
            .base
            .iter()
            .filter(|b| b.source == symdyn::identify::Source::Rank)
            .count();
        if name == "stanford" {
            assert_eq!(from_rank, 0, "{name}");
            for p in ["XX3", "XY3", "XZ3", "YY3", "YZ3", "ZZ3"] {
                let j = rules.params.iter().position(|x| x == p).unwrap();
                assert!(rules.base.iter().all(|b| b.keeps != j), "{name}: {p} kept");
            }
            let xx2 = rules.base.iter().find(|b| b.name == "XX2R").unwrap();
            let xx3 = rules.params.iter().position(|x| x == "XX3").unwrap();
            assert!(xx2.terms.contains(&(xx3, 1.0)), "{}", xx2.text);
        } else {
            assert!(from_rank > 0, "{name}: the mimic fingers need the rank");
        }
        assert_base_exact(name, &m, &rules, 0x51_7cc1_b727_220a, 30);
    }
}

/// The export's header says which functions a model computes through its base parameters: a numeric model's
/// constants are base-parameter values, not the URDF's; a symbolic one computes them from its own parameters.
#[test]
fn header_says_which_functions_use_base_parameters() {
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let header = |symbolic: bool| {
        let m = generate(
            urdf,
            &Options {
                symbolic,
                ..Options::default()
            },
        )
        .unwrap();
        export::export(&m, Target::C, &ExportOptions::default()).unwrap()
    };
    for (symbolic, whose) in [
        (false, "(the URDF's inertial parameters grouped"),
        (true, "(params' inertial parameters grouped into their identifiable combinations, computed first;"),
    ] {
        let text = header(symbolic);
        let line = text
            .lines()
            .find(|l| l.contains("Computed through the base parameters"))
            .expect("the PUMA's header names its functions in base parameters");
        assert!(line.contains(whose), "symbolic {symbolic}: {line}");
        assert!(line.contains("inverse_dynamics"), "{line}");
    }
}

/// A symbolic model keeps its user's parameters, and its recursions through the base parameters compute
/// theta_b = G theta from them: at random parameters (the URDF's scaled and shifted, no longer a physical
/// body's; g random too) its chosen P is Pinocchio's regressor times theta, with either grouping. The PUMA's P,
/// h_G and C go through the base parameters.
#[test]
fn symbolic_recursions_through_base_parameters_hold_for_any_parameters() {
    use symdyn::model::State;
    let mut rng = common::Rng(0x0b5e_ba5e_d00d_2026);
    for grouping in [Grouping::Rules, Grouping::Rank] {
        for (name, urdf, fx) in robots() {
            let m = symbolic_model(urdf, grouping, Frames::Auto);
            let label = format!("{name} {grouping:?}");
            let through: Vec<Output> = m
                .outputs
                .iter()
                .filter(|c| c.in_base_parameters)
                .map(|c| c.output)
                .collect();
            if name == "puma560" && grouping == Grouping::Rules {
                for out in [Output::P, Output::HG, Output::C] {
                    assert!(
                        through.contains(&out),
                        "{label}: {out:?} not through the base parameters"
                    );
                }
            }
            let np = fx.theta_symdyn.len();
            assert_eq!(
                m.param_values.len(),
                np + 1,
                "{label}: the parameters, then g"
            );
            let g0 = m.param_values[np];
            for (k, st) in fx.states.iter().enumerate() {
                let mut params = m.param_values.clone();
                for (p, v) in params.iter_mut().zip(&fx.theta_symdyn) {
                    *p = v * (1.0 + rng.sym(0.5)) + rng.sym(0.1);
                }
                // Pinocchio's Y is at the URDF's g: Y theta at g' is its rate part plus g'/g times its
                // gravity part, and the gravity part is Y at q' = q'' = 0, which the fixture does not hold, so
                // g stays the URDF's here and is random in the next test
                params[np] = g0;
                let s = State {
                    q: st.q.clone(),
                    dq: st.dq.clone(),
                    ddq: st.ddq.clone(),
                };
                let vals = m.values(&s, Some(&params)).unwrap();
                let p = m.outputs.iter().find(|c| c.output == Output::P).unwrap();
                let got = p.graph.eval(&p.nodes, &vals);
                for (i, g) in got.iter().enumerate() {
                    let terms = (0..np).map(|j| {
                        st.y[i][10 * (j / 10) + fx.symdyn_to_pinocchio_index[j % 10]] * params[j]
                    });
                    let scale: f64 = terms.clone().map(f64::abs).sum();
                    let want: f64 = terms.sum();
                    assert!(
                        (g - want).abs() <= 1e-9 * scale.max(1.0),
                        "{label} state {k} P[{i}]: {g} against Pinocchio's Y theta {want}"
                    );
                }
            }
        }
    }
}

/// The same for every output, on robots with prismatic joints and a tree too, in every choice of frames and
/// with either grouping, at random parameters and a random g: the chosen recursions of P, H, h_G, n, C and h
/// compute what the standard parameters' graph computes (itself checked against Pinocchio elsewhere).
#[test]
fn symbolic_outputs_through_base_parameters_equal_the_standard_graph() {
    use symdyn::model::{Form, State};
    let mut rng = common::Rng(0x5eed_0fba_5e20_2027);
    let robots = [
        (
            "puma560",
            symdyn::robot::bundled::robot("puma560")
                .unwrap()
                .to_string(),
        ),
        (
            "stanford",
            symdyn::robot::bundled::robot("stanford")
                .unwrap()
                .to_string(),
        ),
        (
            "stress",
            std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/stress.urdf"
            ))
            .unwrap(),
        ),
    ];
    let mut through = 0;
    for (name, urdf) in &robots {
        for grouping in [Grouping::Rules, Grouping::Rank] {
            for frames in [Frames::Auto, Frames::Urdf, Frames::Internal] {
                let m = symbolic_model(urdf, grouping, frames);
                let label = format!("{name} {grouping:?} {frames:?}");
                through += m.outputs.iter().filter(|c| c.in_base_parameters).count();
                let n = m.dof();
                for k in 0..3 {
                    let params: Vec<f64> = m
                        .param_values
                        .iter()
                        .map(|v| v * (1.0 + rng.sym(0.5)) + rng.sym(0.1))
                        .collect();
                    let s: State = rng.state(n);
                    let truth = m.eval(&s, Some(&params), Form::Graph).unwrap();
                    let vals = m.values(&s, Some(&params)).unwrap();
                    let flat =
                        |x: &Vec<Vec<f64>>| x.iter().flatten().copied().collect::<Vec<f64>>();
                    let nle: Vec<f64> = truth.n.iter().zip(&truth.g).map(|(a, b)| a + b).collect();
                    for (out, want) in [
                        (Output::P, truth.tau.clone()),
                        (Output::H, flat(&truth.m)),
                        (Output::HG, truth.g.clone()),
                        (Output::N, truth.n.clone()),
                        (Output::C, flat(&truth.c)),
                        (Output::Nle, nle),
                    ] {
                        let c = m.outputs.iter().find(|c| c.output == out).unwrap();
                        let got = c.graph.eval(&c.nodes, &vals);
                        assert_eq!(got.len(), want.len(), "{label}: {out:?} size");
                        let scale = want.iter().fold(1e-3f64, |a, x| a.max(x.abs()));
                        for (i, (a, b)) in got.iter().zip(&want).enumerate() {
                            assert!(
                                (a - b).abs() <= 1e-9 * scale,
                                "{label} state {k}: {out:?}[{i}] {a} against the standard graph's {b} (base: {})",
                                c.in_base_parameters
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(through > 0, "no output went through the base parameters");
}

/// A numeric model's recursion of P in base parameters keeps the digits: at Pinocchio's fixture states it gives
/// Pinocchio's tau within 1e-13 of the largest torque (rounding the base values to 12 digits, as the frames'
/// numbers are, was 5e-13 off on the PUMA). On the robots whose URDFs write exact right angles (ur5 writes
/// 1.57079632679, 3e-10 from Pinocchio's model whatever the parameters).
#[test]
fn base_parameter_recursions_keep_every_digit() {
    for (name, urdf, fx) in robots() {
        if name == "ur5" {
            continue;
        }
        let m = generate(urdf, &Options::default()).unwrap();
        let p = m.outputs.iter().find(|c| c.output == Output::P).unwrap();
        assert!(
            p.in_base_parameters,
            "{name}: numeric P is not the base parameters' recursion"
        );
        for st in &fx.states {
            let vals = m
                .symbols
                .values(&st.q, &st.dq, &st.ddq, &m.param_values, &[]);
            let got = p.graph.eval(&p.nodes, &vals);
            let scale = st.tau.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            for (i, (a, b)) in got.iter().zip(&st.tau).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-13 * scale,
                    "{name} P[{i}]: {a} against Pinocchio's {b} (largest torque {scale})"
                );
            }
        }
    }
}

/// Whatever the grouping (rules or rank) and whichever parameters the model names (the URDF frames' or, with
/// `internal_parameters`, its internal frames'), a numeric model's chosen recursions of P, H and h_G compute
/// what its standard parameters' graph computes (itself checked against Pinocchio), in every framing that
/// competed: the rank's slots are the model's own parameters, so only framings where those mean the same may
/// take them.
#[test]
fn base_parameter_recursions_hold_for_every_grouping_and_parameter_frame() {
    use symdyn::model::{Form, State};
    let urdf = symdyn::robot::bundled::robot("puma560").unwrap();
    let fx = &robots().into_iter().find(|r| r.0 == "puma560").unwrap().2;
    for grouping in [Grouping::Rules, Grouping::Rank] {
        for internal_parameters in [false, true] {
            let m = generate(
                urdf,
                &Options {
                    grouping,
                    internal_parameters,
                    ..Options::default()
                },
            )
            .unwrap();
            let label = format!("{grouping:?}, internal parameters {internal_parameters}");
            for st in &fx.states {
                let s = State {
                    q: st.q.clone(),
                    dq: st.dq.clone(),
                    ddq: st.ddq.clone(),
                };
                let truth = m.eval(&s, None, Form::Graph).unwrap();
                let vals = m
                    .symbols
                    .values(&st.q, &st.dq, &st.ddq, &m.param_values, &[]);
                let flat_m: Vec<f64> = truth.m.iter().flatten().copied().collect();
                for (out, want) in [
                    (Output::P, &truth.tau),
                    (Output::H, &flat_m),
                    (Output::HG, &truth.g),
                ] {
                    let c = m.outputs.iter().find(|c| c.output == out).unwrap();
                    let got = c.graph.eval(&c.nodes, &vals);
                    let scale = want.iter().fold(1e-3f64, |a, x| a.max(x.abs()));
                    for (i, (a, b)) in got.iter().zip(want.iter()).enumerate() {
                        assert!(
                            (a - b).abs() <= 1e-9 * scale,
                            "{label}: {out:?}[{i}] {a} against the graph's {b}"
                        );
                    }
                }
            }
        }
    }
}

/// The robot's numeric model, its base parameters found by `grouping`.
fn numeric_model(urdf: &str, grouping: Grouping) -> symdyn::Model {
    generate(
        urdf,
        &Options {
            grouping,
            ..Options::default()
        },
    )
    .unwrap()
}

/// The robot's symbolic model in `frames`, its base parameters found by `grouping`.
fn symbolic_model(urdf: &str, grouping: Grouping, frames: Frames) -> symdyn::Model {
    generate(
        urdf,
        &Options {
            symbolic: true,
            grouping,
            frames,
            ..Options::default()
        },
    )
    .unwrap()
}
