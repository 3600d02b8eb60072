//! Exported code, compiled or run by the real tools (gcc, rustc, node, python3 + numpy, octave-cli), agrees
//! with the reference fixtures; the operation counts in each C header match the emitted code.
//!
//! Generated code and drivers go to target/export-tests/<lang>/<robot>/. A language whose tool is missing is
//! skipped with a loud message.
#![cfg(not(target_family = "wasm"))]

mod common;

use common::{nums, out_dir, run, strip_ts};
use std::process::Command;
use std::sync::OnceLock;
use symdyn::export::{self, names, syntax, ExportOptions, Target};
use symdyn::{generate, reduce, Model, Options, ReduceOptions};

struct Case {
    label: &'static str,
    model: Model,
    fx: common::Fixture,
    /// A model in internal parameters: the URDF frames' parameter values, which the driver maps with the
    /// exported `internal_parameters` before calling the model.
    urdf_params: Option<Vec<f64>>,
}

impl Case {
    /// A case driven with the model's own parameter values; its DOF order is the fixture's.
    fn new(label: &'static str, model: Model, fx: common::Fixture) -> Case {
        assert_eq!(model.dof_names(), fx.dof_names, "{label}: DOF order");
        Case {
            label,
            model,
            fx,
            urdf_params: None,
        }
    }
}

fn build(label: &'static str, urdf: &str, fx: common::Fixture, symbolic: bool) -> Case {
    build_with(label, urdf, fx, symbolic, false)
}

/// `base_params`: the model in base parameters (symbolic, the code takes theta_b and g).
fn build_with(
    label: &'static str,
    urdf: &str,
    fx: common::Fixture,
    symbolic: bool,
    base_params: bool,
) -> Case {
    let o = Options {
        symbolic,
        base_params,
        ..Options::default()
    };
    let m = generate(urdf, &o).expect("generate");
    Case::new(
        label,
        reduce(&m, &ReduceOptions::default()).expect("reduce"),
        fx,
    )
}

/// A symbolic model in internal parameters (`--internal-parameters`), driven with the URDF's parameter values
/// (those of the same robot's model in URDF-frame parameters: the URDF's inertials) through the exported map.
fn internal(label: &'static str, urdf: &str, fx: common::Fixture) -> Case {
    let o = |internal_parameters| Options {
        symbolic: true,
        internal_parameters,
        ..Options::default()
    };
    let model = generate(urdf, &o(true)).expect("generate");
    let urdf_values = generate(urdf, &o(false)).expect("generate").param_values;
    assert_ne!(model.param_values, urdf_values, "{label}: the frames moved");
    Case {
        urdf_params: Some(urdf_values),
        ..Case::new(label, model, fx)
    }
}

/// What `symdyn export` writes (no `reduce` first: `export::prepared` develops the closed forms that compete,
/// h_G and H, under their budgets): for the re-framed robots (tests/data/reframed, every link frame turned about
/// its joint axis and shifted along it), whose joint-space dynamics are the original's, so the original's
/// Pinocchio fixture is the truth.
fn unreduced(label: &'static str, urdf: &str, fx: common::Fixture) -> Case {
    Case::new(
        label,
        generate(urdf, &Options::default()).expect("generate"),
        fx,
    )
}

/// The robots every language is checked on (built once per test binary).
fn cases() -> &'static [Case] {
    static CASES: OnceLock<Vec<Case>> = OnceLock::new();
    CASES.get_or_init(|| {
        let (u1, f1) = reference!("ur5");
        let (u2, f2) = reference!("panda_arm");
        let (u3, f3) = reference!("solo12");
        let (u4, f4) = project_fixture!("robots/puma560.urdf", "puma560");
        let (u5, f5) = project_fixture!("robots/planar2r.urdf", "planar2r");
        let (u6, f6) = project_fixture!("robots/puma560.urdf", "puma560");
        let (u7, f7) = project_fixture!("robots/puma560.urdf", "puma560");
        let (u8, f8) = reference!("ur5");
        let (u9, f9) = project_fixture!("robots/puma560.urdf", "puma560");
        let (_, f10) = project_fixture!("robots/puma560.urdf", "puma560");
        let (_, f11) = reference!("iiwa");
        let (_, f12) = reference!("ur5");
        let (u13, f13) = reference!("twodofs");
        vec![
            build("ur5", u1, f1, false),
            build("panda_arm", u2, f2, false),
            build("solo12", u3, f3, false),
            build("puma560", u4, f4, false),
            build("planar2r", u5, f5, false),
            build("puma560_symbolic", u6, f6, true),
            // in base parameters: the code's parameters are theta_b (fewer than 10 per body) and g
            build_with("puma560_symbolic_base", u7, f7, true, true),
            build_with("ur5_symbolic_base", u8, f8, true, true),
            build_with("puma560_base", u9, f9, false, true),
            unreduced("puma560_reframed", reframed!("puma560"), f10),
            unreduced("iiwa_reframed", reframed!("iiwa"), f11),
            internal("ur5_reframed_internal", reframed!("ur5"), f12),
            // its joint axes are vertical: the gravity vector is zero and reads no q
            build("twodofs", u13, f13, false),
        ]
    })
}

fn code(m: &Model, t: Target) -> String {
    export::export(m, t, &ExportOptions::default()).expect("export")
}

/// Driver output: per state, lines `tau ...`, `M ...` (row-major), `g ...`, `n ...`, `C ...` (row-major).
fn check_printed(c: &Case, lang: &str, text: &str) {
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let labels = ["tau", "M", "g", "n", "C"];
    assert_eq!(
        lines.len(),
        5 * c.fx.states.len(),
        "{lang} {}: printed lines\n{text}",
        c.label
    );
    let n = c.model.dof();
    for (k, st) in c.fx.states.iter().enumerate() {
        let mut got: Vec<Vec<f64>> = Vec::new();
        for (j, want) in labels.iter().enumerate() {
            let mut it = lines[5 * k + j].split_whitespace();
            assert_eq!(it.next(), Some(*want), "{lang} {}: line label", c.label);
            got.push(
                it.map(|x| {
                    x.parse::<f64>()
                        .unwrap_or_else(|_| panic!("{lang}: not a number: {x}"))
                })
                .collect(),
            );
        }
        let ctx = format!("{lang} {} state {k}", c.label);
        let rows = |v: &[f64]| -> Vec<Vec<f64>> { v.chunks(n).map(|r| r.to_vec()).collect() };
        common::assert_vec(&format!("{ctx} tau"), &got[0], &st.tau);
        common::assert_mat(&format!("{ctx} M"), &rows(&got[1]), &st.m);
        common::assert_vec(&format!("{ctx} g"), &got[2], &st.g);
        common::assert_vec(&format!("{ctx} n"), &got[3], &st.n);
        common::assert_mat(&format!("{ctx} C"), &rows(&got[4]), &st.c);
    }
}

/// `[[..], [..]]`-style nested literal of the states' q, dq or ddq.
fn table(c: &Case, pick: fn(&common::RefState) -> &Vec<f64>, open: &str, close: &str) -> String {
    common::table(c.fx.states.iter().map(pick), open, close)
}

fn symbolic(c: &Case) -> bool {
    !c.model.param_values.is_empty()
}

#[test]
fn c_code_matches_fixtures() {
    if !common::have_tool("gcc") {
        return;
    }
    for c in cases() {
        let d = out_dir("c", c.label);
        let m = &c.model;
        let p = names::prefix(&m.robot.name);
        let (n, s) = (m.dof(), c.fx.states.len());
        std::fs::write(d.join(export::c::header_name(m)), code(m, Target::CHeader)).unwrap();
        std::fs::write(d.join("dynamics.c"), code(m, Target::C)).unwrap();
        let pa = if symbolic(c) { ", P" } else { "" };
        let mut drv = format!(
            "#include <stdio.h>\n#include \"{}\"\n",
            export::c::header_name(m)
        );
        drv += &format!(
            "static const double Q[{s}][{n}] = {};\n",
            table(c, |x| &x.q, "{", "}")
        );
        drv += &format!(
            "static const double DQ[{s}][{n}] = {};\n",
            table(c, |x| &x.dq, "{", "}")
        );
        drv += &format!(
            "static const double DDQ[{s}][{n}] = {};\n",
            table(c, |x| &x.ddq, "{", "}")
        );
        let mut first = String::new();
        if let Some(u) = &c.urdf_params {
            drv += &format!(
                "static const double U[{}] = {{{}}};\nstatic double P[{}];\n",
                u.len(),
                nums(u),
                u.len()
            );
            first = format!("    {p}_internal_parameters(U, P);\n");
        } else if symbolic(c) {
            drv += &format!(
                "static const double P[{}] = {{{}}};\n",
                m.param_values.len(),
                nums(&m.param_values)
            );
        }
        drv += "static void pr(const char *l, const double *v, int m)\n{\n    printf(\"%s\", l);\n    for (int i = 0; i < m; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n";
        drv += &format!(
            "int main(void)\n{{\n{first}    for (int k = 0; k < {s}; k++) {{\n        double tau[{n}], H[{nn}], g[{n}], n[{n}], C[{nn}];\n        {p}_inverse_dynamics(Q[k], DQ[k], DDQ[k]{pa}, tau);\n        {p}_inertia_matrix(Q[k]{pa}, H);\n        {p}_gravity(Q[k]{pa}, g);\n        {p}_coriolis(Q[k], DQ[k]{pa}, n);\n        {p}_christoffel(Q[k], DQ[k]{pa}, C);\n        pr(\"tau\", tau, {n}); pr(\"M\", H, {nn}); pr(\"g\", g, {n}); pr(\"n\", n, {n}); pr(\"C\", C, {nn});\n    }}\n    return 0;\n}}\n",
            nn = n * n
        );
        std::fs::write(d.join("main.c"), drv).unwrap();
        run(
            Command::new("gcc")
                .current_dir(&d)
                .args(common::C_FLAGS)
                .args(["dynamics.c", "main.c", "-o", "main", "-lm"]),
            &format!("gcc {}", c.label),
        );
        let out = run(&mut Command::new(d.join("main")), "C driver");
        check_printed(c, "C", &out);
    }
}

/// The counts written in the C header (`name: mul/add/trig`) equal the operators of each function body.
#[test]
fn c_header_counts_match_the_code() {
    for c in cases() {
        let src = code(&c.model, Target::C);
        let p = names::prefix(&c.model.robot.name);
        for o in symdyn::reduce::Output::ALL {
            let f = o.function_name();
            let line = src
                .lines()
                .find(|l| {
                    l.trim_start().starts_with(&format!("* {f}: "))
                        || l.starts_with(&format!(" *   {f}: "))
                })
                .unwrap_or_else(|| panic!("{}: no count line for {f}", c.label));
            let stated: Vec<usize> = line
                .split(": ")
                .nth(1)
                .and_then(|r| r.split_whitespace().next())
                .expect("counts")
                .split('/')
                .map(|x| x.parse().expect("count"))
                .collect();
            let start = src
                .find(&format!("void {p}_{f}("))
                .expect("function present");
            let body_start = start + src[start..].find("\n{\n").expect("body");
            let body_end = body_start + src[body_start..].find("\n}\n").expect("end");
            let counted = syntax::count_text(&src[body_start..body_end]);
            assert_eq!(
                [counted.mul, counted.add, counted.trig],
                [stated[0], stated[1], stated[2]],
                "{} {f}: counts in the code vs the header",
                c.label
            );
        }
    }
}

#[test]
fn rust_code_matches_fixtures() {
    if !common::have_tool("rustc") {
        return;
    }
    for c in cases() {
        let d = out_dir("rust", c.label);
        let m = &c.model;
        let (n, s) = (m.dof(), c.fx.states.len());
        std::fs::write(d.join("dynamics.rs"), code(m, Target::Rust)).unwrap();
        let pa = if symbolic(c) { ", &P" } else { "" };
        let mut drv = String::from("mod dynamics;\n");
        let mut first = String::new();
        drv += &format!(
            "const Q: [[f64; {n}]; {s}] = {};\n",
            table(c, |x| &x.q, "[", "]")
        );
        drv += &format!(
            "const DQ: [[f64; {n}]; {s}] = {};\n",
            table(c, |x| &x.dq, "[", "]")
        );
        drv += &format!(
            "const DDQ: [[f64; {n}]; {s}] = {};\n",
            table(c, |x| &x.ddq, "[", "]")
        );
        if let Some(u) = &c.urdf_params {
            drv += &format!("const U: [f64; {}] = [{}];\n", u.len(), nums(u));
            first =
                "    #[allow(non_snake_case)]\n    let P = dynamics::internal_parameters(&U);\n"
                    .into();
        } else if symbolic(c) {
            drv += &format!(
                "const P: [f64; {}] = [{}];\n",
                m.param_values.len(),
                nums(&m.param_values)
            );
        }
        drv += "fn pr(l: &str, v: &[f64]) {\n    print!(\"{l}\");\n    for x in v {\n        print!(\" {x:?}\");\n    }\n    println!();\n}\n";
        drv += &format!(
            "fn main() {{\n{first}    for k in 0..{s} {{\n        pr(\"tau\", &dynamics::inverse_dynamics(&Q[k], &DQ[k], &DDQ[k]{pa}));\n        pr(\"M\", &dynamics::inertia_matrix(&Q[k]{pa}).concat());\n        pr(\"g\", &dynamics::gravity(&Q[k]{pa}));\n        pr(\"n\", &dynamics::coriolis(&Q[k], &DQ[k]{pa}));\n        pr(\"C\", &dynamics::christoffel(&Q[k], &DQ[k]{pa}).concat());\n    }}\n}}\n"
        );
        std::fs::write(d.join("main.rs"), drv).unwrap();
        run(
            Command::new("rustc")
                .current_dir(&d)
                .args(["--edition", "2021", "-C", "opt-level=0", "-D", "warnings"])
                .args(["main.rs", "-o", "main"]),
            &format!("rustc {}", c.label),
        );
        let out = run(&mut Command::new(d.join("main")), "Rust driver");
        check_printed(c, "Rust", &out);
    }
}

fn js_driver(c: &Case, module: &str) -> String {
    let pa = if symbolic(c) { ", P" } else { "" };
    let mut drv = format!("import * as d from './{module}';\n");
    drv += &format!("const Q = {};\n", table(c, |x| &x.q, "[", "]"));
    drv += &format!("const DQ = {};\n", table(c, |x| &x.dq, "[", "]"));
    drv += &format!("const DDQ = {};\n", table(c, |x| &x.ddq, "[", "]"));
    if let Some(u) = &c.urdf_params {
        drv += &format!("const P = d.internal_parameters([{}]);\n", nums(u));
    } else if symbolic(c) {
        drv += &format!("const P = [{}];\n", nums(&c.model.param_values));
    }
    drv += "const pr = (l, v) => {\n  if (!(v instanceof Float64Array)) throw new Error(`${l}: not a Float64Array`);\n  console.log([l, ...Array.from(v, String)].join(' '));\n};\n";
    drv += &format!(
        "for (let k = 0; k < Q.length; k++) {{\n  pr('tau', d.inverse_dynamics(Q[k], DQ[k], DDQ[k]{pa}));\n  pr('M', d.inertia_matrix(Q[k]{pa}));\n  pr('g', d.gravity(Q[k]{pa}));\n  pr('n', d.coriolis(Q[k], DQ[k]{pa}));\n  pr('C', d.christoffel(Q[k], DQ[k]{pa}));\n}}\n"
    );
    drv
}

#[test]
fn js_and_ts_code_match_fixtures() {
    if !common::have_tool("node") {
        return;
    }
    for c in cases() {
        let d = out_dir("js", c.label);
        let m = &c.model;
        std::fs::write(d.join("dynamics.mjs"), code(m, Target::Js)).unwrap();
        let ts = code(m, Target::Ts);
        assert!(ts.contains("q: ArrayLike<number>") && ts.contains("): Float64Array {"));
        std::fs::write(d.join("dynamics.ts"), &ts).unwrap();
        std::fs::write(d.join("dynamics_ts.mjs"), strip_ts(&ts)).unwrap();
        for (lang, module) in [("JS", "dynamics.mjs"), ("TS", "dynamics_ts.mjs")] {
            let drv = format!("driver_{lang}.mjs");
            std::fs::write(d.join(&drv), js_driver(c, module)).unwrap();
            let out = run(
                Command::new("node").current_dir(&d).arg(&drv),
                &format!("node {lang} {}", c.label),
            );
            check_printed(c, lang, &out);
        }
    }
}

fn py_driver(c: &Case, numpy: bool) -> String {
    let pa = if symbolic(c) { ", P" } else { "" };
    let mut drv = String::from("import sys\nsys.path.insert(0, '.')\nimport dynamics as d\n");
    drv += &format!("Q = {}\n", table(c, |x| &x.q, "[", "]"));
    drv += &format!("DQ = {}\n", table(c, |x| &x.dq, "[", "]"));
    drv += &format!("DDQ = {}\n", table(c, |x| &x.ddq, "[", "]"));
    if let Some(u) = &c.urdf_params {
        drv += &format!("P = d.internal_parameters([{}])\n", nums(u));
    } else if symbolic(c) {
        drv += &format!("P = [{}]\n", nums(&c.model.param_values));
    }
    if numpy {
        drv += "import numpy as np\nQ, DQ, DDQ = np.array(Q), np.array(DQ), np.array(DDQ)\n";
        drv += "flat = lambda v: [float(x) for x in np.asarray(v).ravel()]\n";
    } else {
        drv += "flat = lambda v: [x for r in v for x in (r if isinstance(r, list) else [r])]\n";
    }
    drv += "pr = lambda l, v: print(l, *[repr(float(x)) for x in flat(v)])\n";
    drv += &format!(
        "for k in range(len(Q)):\n    pr('tau', d.inverse_dynamics(Q[k], DQ[k], DDQ[k]{pa}))\n    pr('M', d.inertia_matrix(Q[k]{pa}))\n    pr('g', d.gravity(Q[k]{pa}))\n    pr('n', d.coriolis(Q[k], DQ[k]{pa}))\n    pr('C', d.christoffel(Q[k], DQ[k]{pa}))\n"
    );
    drv
}

#[test]
fn python_and_numpy_code_match_fixtures() {
    if !common::have_tool("python3") {
        return;
    }
    let numpy_ok = common::have_numpy();
    for c in cases() {
        for (lang, target, numpy) in [
            ("python", Target::Python, false),
            ("numpy", Target::Numpy, true),
        ] {
            if numpy && !numpy_ok {
                continue;
            }
            let d = out_dir(lang, c.label);
            std::fs::write(d.join("dynamics.py"), code(&c.model, target)).unwrap();
            std::fs::write(d.join("driver.py"), py_driver(c, numpy)).unwrap();
            let out = run(
                Command::new("python3").current_dir(&d).arg("driver.py"),
                &format!("python3 {lang} {}", c.label),
            );
            check_printed(c, lang, &out);
        }
    }
}

#[test]
fn matlab_code_runs_in_octave_and_matches_fixtures() {
    if !common::have_tool("octave-cli") {
        return;
    }
    for c in cases() {
        let d = out_dir("matlab", c.label);
        let m = &c.model;
        let main = export::matlab::function_name(m);
        std::fs::write(d.join(format!("{main}.m")), code(m, Target::Matlab)).unwrap();
        let pa = if symbolic(c) { ", P" } else { "" };
        let mat = |pick: fn(&common::RefState) -> &Vec<f64>| {
            let rows: Vec<String> = c.fx.states.iter().map(|s| nums(pick(s))).collect();
            format!("[{}]", rows.join("; "))
        };
        let mut drv = String::from("1;\nfunction pr(l, v)\n  fprintf('%s', l);\n  fprintf(' %.17g', v);\n  fprintf('\\n');\nend\n");
        drv += &format!("d = {main}();\n");
        drv += &format!(
            "Q = {};\nDQ = {};\nDDQ = {};\n",
            mat(|x| &x.q),
            mat(|x| &x.dq),
            mat(|x| &x.ddq)
        );
        if let Some(u) = &c.urdf_params {
            drv += &format!("P = d.internal_parameters([{}]');\n", nums(u));
        } else if symbolic(c) {
            drv += &format!("P = [{}]';\n", nums(&m.param_values));
        }
        drv += &format!(
            "for k = 1:size(Q, 1)\n  q = Q(k, :)'; dq = DQ(k, :)'; ddq = DDQ(k, :)';\n  pr('tau', d.inverse_dynamics(q, dq, ddq{pa}));\n  H = d.inertia_matrix(q{pa}); pr('M', reshape(H.', 1, []));\n  pr('g', d.gravity(q{pa}));\n  pr('n', d.coriolis(q, dq{pa}));\n  C = d.christoffel(q, dq{pa}); pr('C', reshape(C.', 1, []));\nend\n"
        );
        std::fs::write(d.join("driver.m"), drv).unwrap();
        let out = run(
            Command::new("octave-cli")
                .current_dir(&d)
                .args(["--no-gui", "--norc", "--quiet", "driver.m"]),
            &format!("octave {}", c.label),
        );
        check_printed(c, "MATLAB", &out);
    }
}

/// What `symdyn export` writes without `reduce` first: H closed where its closed form is cheaper than the
/// CRBA (`export::prepared` develops it under a budget tied to the recursion's cost), the recursion where it is
/// not; the numbers are the header's (checked against the code by `c_header_counts_match_the_code`, the closed
/// H against Pinocchio by every language on the re-framed cases).
#[test]
fn the_default_export_writes_the_cheaper_form_of_h() {
    for (name, urdf) in [
        ("ur5", reference!("ur5").0),
        ("iiwa", reference!("iiwa").0),
        (
            "puma560",
            project_fixture!("robots/puma560.urdf", "puma560").0,
        ),
    ] {
        let m = generate(urdf, &Options::default()).expect("generate");
        let src = code(&m, Target::C);
        let line = src
            .lines()
            .find(|l| l.starts_with(" *   inertia_matrix: "))
            .expect("a count line for H");
        let nums = |s: &str| -> Vec<usize> {
            s.split('/')
                .map(|x| {
                    x.trim_matches(|c: char| !c.is_ascii_digit())
                        .parse()
                        .unwrap()
                })
                .collect()
        };
        let rest = line.split("(closed form; recursive form would be ").nth(1);
        let rest = rest.unwrap_or_else(|| panic!("{name}: H closed in the default export: {line}"));
        let closed = nums(
            line.split(": ")
                .nth(1)
                .unwrap()
                .split_whitespace()
                .next()
                .unwrap(),
        );
        let rec = nums(rest.split([';', ')']).next().unwrap());
        assert!(
            closed[0] <= rec[0] && closed[1] <= rec[1],
            "{name}: closed H {closed:?} against the recursion's {rec:?}"
        );
    }
}

/// `outputs` limits the functions emitted.
#[test]
fn outputs_option_limits_functions() {
    let c = &cases()[4];
    let o = ExportOptions {
        outputs: vec![symdyn::reduce::Output::HG],
    };
    let src = export::export(&c.model, Target::C, &o).unwrap();
    assert!(src.contains("_gravity(") && !src.contains("_inverse_dynamics("));
    let py = export::export(&c.model, Target::Python, &o).unwrap();
    assert!(py.contains("def gravity(") && !py.contains("def christoffel("));
}

/// The code of a model in base parameters says so in its header and defines each base parameter there.
#[test]
fn base_parameter_code_header_lists_the_definitions() {
    let c = cases()
        .iter()
        .find(|c| c.label == "puma560_symbolic_base")
        .unwrap();
    let id = symdyn::identify::identify(&c.model).unwrap();
    let src = code(&c.model, Target::C);
    assert!(src.contains("6 DOF, symbolic base parameters."), "{src}");
    assert!(src.contains(&format!(
        "The parameters are base parameters: the {} identifiable combinations of the 60 standard ones",
        id.rank
    )));
    for b in &id.base {
        assert!(src.contains(&format!(" *   {}\n", b.text)), "{}", b.text);
    }
    assert!(src.contains(&format!("const double params[{}]", id.rank + 1)));
    assert!(src.contains("ZZ2R"));
}
