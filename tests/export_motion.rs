//! The exported derivatives of P (`inverse_dynamics_derivatives(q, dq, ddq, dtau_dq, dtau_ddq)`) and forward
//! dynamics (`forward_dynamics(q, dq, tau, ddq)`) compiled or run in every language (gcc, rustc, node for JS and
//! TypeScript, python3 and NumPy, octave) against Pinocchio's computeRNEADerivatives and aba
//! (scripts/make_motion_fixtures.py), fixed and floating bases; the header's counts are the code's.
#![cfg(not(target_family = "wasm"))]

mod common;
use common::{nums, out_dir, run, C_FLAGS};
use common::{MotionFixture, MotionState};
use std::process::Command;
use std::sync::OnceLock;
use symdyn::recursion::forms::Output;
use symdyn::{generate, Model, Options, Target};

struct Case {
    model: Model,
    fx: MotionFixture,
}

macro_rules! case {
    ($urdf:literal, $name:literal, $floating:expr) => {{
        let fx: MotionFixture = serde_json::from_str(include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/fixtures/motion/",
            $name,
            ".json"
        )))
        .expect("fixture parses");
        let opts = Options {
            floating_base: $floating,
            mimic: !$floating,
            ..Options::default()
        };
        let urdf = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $urdf));
        Case {
            model: generate(urdf, &opts).expect("generates"),
            fx,
        }
    }};
}

fn cases() -> &'static [Case] {
    static CASES: OnceLock<Vec<Case>> = OnceLock::new();
    CASES.get_or_init(|| {
        vec![
            case!("robots/puma560.urdf", "puma560", false),
            case!("robots/stanford.urdf", "stanford", false),
            case!(
                "tests/data/reference/urdf/panda_arm.urdf",
                "panda_arm",
                false
            ),
            case!("tests/data/reference/urdf/ur5.urdf", "ur5", false),
            case!("tests/data/reference/urdf/iiwa.urdf", "iiwa", false),
            case!(
                "tests/data/reference/urdf/solo12.urdf",
                "solo12_floating",
                true
            ),
        ]
    })
}

fn code(m: &Model, t: Target) -> String {
    symdyn::export(
        m,
        t,
        &symdyn::ExportOptions {
            outputs: vec![Output::DP, Output::FD],
        },
    )
    .expect("exports")
}

fn rows(c: &Case, pick: fn(&MotionState) -> &Vec<f64>, open: &str, close: &str) -> String {
    common::table(c.fx.states.iter().map(pick), open, close)
}

/// Every state's three printed lines (`dq`, `dv`: the matrices row-major; `fd`) agree with Pinocchio's.
fn check_printed(c: &Case, lang: &str, out: &str) {
    let lines: Vec<Vec<f64>> = out
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|x| x.parse().expect("a number"))
                .collect()
        })
        .collect();
    assert_eq!(
        lines.len(),
        3 * c.fx.states.len(),
        "{lang} {}: printed lines",
        c.fx.name
    );
    for (k, s) in c.fx.states.iter().enumerate() {
        let ctx = format!("{lang} {} state {k}", c.fx.name);
        let mat = |m: &Vec<Vec<f64>>| m.concat();
        common::assert_vec(&format!("{ctx} dtau_dq"), &lines[3 * k], &mat(&s.dtau_dq));
        common::assert_vec(
            &format!("{ctx} dtau_ddq"),
            &lines[3 * k + 1],
            &mat(&s.dtau_dv),
        );
        common::assert_vec(&format!("{ctx} ddq (aba)"), &lines[3 * k + 2], &s.ddq_fd);
    }
}

#[test]
fn c_code_matches_pinocchio_and_its_header_counts() {
    if !common::have_tool("gcc") {
        return;
    }
    for c in cases() {
        let d = out_dir("c-motion", &c.fx.name);
        let m = &c.model;
        let src = code(m, Target::C);
        let header = code(m, Target::CHeader);
        let h = symdyn::export::c::header_name(m);
        std::fs::write(d.join("dynamics.c"), &src).unwrap();
        std::fs::write(d.join(&h), &header).unwrap();
        let p = symdyn::export::names::prefix(&m.robot.name);
        let (nq, nv, s) = (c.fx.states[0].q.len(), m.dof(), c.fx.states.len());
        // the signatures are the contract
        assert!(header.contains(&format!(
            "void {p}_inverse_dynamics_derivatives(const double q[{nq}], const double dq[{nv}], const double ddq[{nv}], double dtau_dq[{}], double dtau_ddq[{}]);",
            nv * nv,
            nv * nv
        )), "{}: dP's signature:\n{header}", c.fx.name);
        assert!(header.contains(&format!(
            "void {p}_forward_dynamics(const double q[{nq}], const double dq[{nv}], const double tau[{nv}], double ddq[{nv}]);"
        )), "{}: FD's signature:\n{header}", c.fx.name);
        // the header's mul/add of each function are the counts of its body
        for f in ["inverse_dynamics_derivatives", "forward_dynamics"] {
            let line = src
                .lines()
                .map(|l| l.trim_start().trim_start_matches('*').trim_start())
                .find(|l| l.starts_with(&format!("{f}: ")))
                .unwrap_or_else(|| panic!("{}: no count line for {f}", c.fx.name));
            let said: Vec<usize> = line[f.len() + 2..]
                .split(' ')
                .next()
                .expect("counts")
                .split('/')
                .map(|x| x.parse().expect("count"))
                .collect();
            let start = src.find(&format!("void {p}_{f}(")).expect("body");
            let body = &src[start..];
            let body = &body[..body.find("\n}\n").expect("end")];
            let body = &body[body.find('{').expect("open")..];
            let counted = symdyn::export::syntax::count_text(body);
            assert_eq!(
                (said[0], said[1]),
                (counted.mul, counted.add),
                "{} {f}: header {line:?} against the code",
                c.fx.name
            );
        }
        let mut drv = format!(
            "#include <stdio.h>\n#include \"{h}\"\nstatic const double Q[{s}][{nq}] = {};\nstatic const double V[{s}][{nv}] = {};\nstatic const double A[{s}][{nv}] = {};\nstatic const double T[{s}][{nv}] = {};\n",
            rows(c, |x| &x.q, "{", "}"),
            rows(c, |x| &x.dq, "{", "}"),
            rows(c, |x| &x.ddq, "{", "}"),
            rows(c, |x| &x.tau_fd, "{", "}"),
        );
        drv += "static void pr(const char *l, const double *v, int n) {\n    int i;\n    printf(\"%s\", l);\n    for (i = 0; i < n; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n";
        drv += &format!(
            "int main(void) {{\n    static double a[{}], b[{}], dd[{nv}];\n    int k;\n    for (k = 0; k < {s}; k++) {{\n        {p}_inverse_dynamics_derivatives(Q[k], V[k], A[k], a, b);\n        pr(\"dq\", a, {});\n        pr(\"dv\", b, {});\n        {p}_forward_dynamics(Q[k], V[k], T[k], dd);\n        pr(\"fd\", dd, {nv});\n    }}\n    return 0;\n}}\n",
            nv * nv,
            nv * nv,
            nv * nv,
            nv * nv
        );
        std::fs::write(d.join("main.c"), drv).unwrap();
        run(
            Command::new("gcc").current_dir(&d).args(C_FLAGS).args([
                "main.c",
                "dynamics.c",
                "-lm",
                "-o",
                "main",
            ]),
            &format!("gcc {}", c.fx.name),
        );
        check_printed(c, "C", &run(&mut Command::new(d.join("main")), "C driver"));
    }
}

#[test]
fn rust_code_matches_pinocchio() {
    if !common::have_tool("rustc") {
        return;
    }
    for c in cases() {
        let d = out_dir("rust-motion", &c.fx.name);
        let m = &c.model;
        std::fs::write(d.join("dynamics.rs"), code(m, Target::Rust)).unwrap();
        let (nq, nv, s) = (c.fx.states[0].q.len(), m.dof(), c.fx.states.len());
        let mut drv = String::from("mod dynamics;\n");
        drv += &format!(
            "const Q: [[f64; {nq}]; {s}] = {};\n",
            rows(c, |x| &x.q, "[", "]")
        );
        drv += &format!(
            "const V: [[f64; {nv}]; {s}] = {};\n",
            rows(c, |x| &x.dq, "[", "]")
        );
        drv += &format!(
            "const A: [[f64; {nv}]; {s}] = {};\n",
            rows(c, |x| &x.ddq, "[", "]")
        );
        drv += &format!(
            "const T: [[f64; {nv}]; {s}] = {};\n",
            rows(c, |x| &x.tau_fd, "[", "]")
        );
        drv += "fn pr(l: &str, v: &[f64]) {\n    print!(\"{l}\");\n    for x in v {\n        print!(\" {x:?}\");\n    }\n    println!();\n}\n";
        drv += &format!(
            "fn main() {{\n    for k in 0..{s} {{\n        let (a, b) = dynamics::inverse_dynamics_derivatives(&Q[k], &V[k], &A[k]);\n        pr(\"dq\", &a.concat());\n        pr(\"dv\", &b.concat());\n        pr(\"fd\", &dynamics::forward_dynamics(&Q[k], &V[k], &T[k]));\n    }}\n}}\n"
        );
        std::fs::write(d.join("main.rs"), drv).unwrap();
        run(
            Command::new("rustc")
                .current_dir(&d)
                .args(["--edition", "2021", "-C", "opt-level=0", "-D", "warnings"])
                .args(["main.rs", "-o", "main"]),
            &format!("rustc {}", c.fx.name),
        );
        check_printed(
            c,
            "Rust",
            &run(&mut Command::new(d.join("main")), "Rust driver"),
        );
    }
}

#[test]
fn js_and_ts_code_match_pinocchio() {
    if !common::have_tool("node") {
        return;
    }
    for c in cases() {
        let d = out_dir("js-motion", &c.fx.name);
        let m = &c.model;
        std::fs::write(d.join("dynamics.mjs"), code(m, Target::Js)).unwrap();
        let ts = code(m, Target::Ts);
        let ret = "): { dtau_dq: Float64Array; dtau_ddq: Float64Array } {";
        assert!(
            ts.contains(ret),
            "{}: dP's TypeScript return type",
            c.fx.name
        );
        std::fs::write(d.join("dynamics.ts"), &ts).unwrap();
        std::fs::write(
            d.join("dynamics_ts.mjs"),
            common::strip_ts(&ts.replace(ret, ") {")),
        )
        .unwrap();
        for (lang, module) in [("JS", "dynamics.mjs"), ("TS", "dynamics_ts.mjs")] {
            let mut drv = format!("import * as d from './{module}';\n");
            drv += &format!("const Q = {};\n", rows(c, |x| &x.q, "[", "]"));
            drv += &format!("const V = {};\n", rows(c, |x| &x.dq, "[", "]"));
            drv += &format!("const A = {};\n", rows(c, |x| &x.ddq, "[", "]"));
            drv += &format!("const T = {};\n", rows(c, |x| &x.tau_fd, "[", "]"));
            drv += "const pr = (l, v) => {\n  if (!(v instanceof Float64Array)) throw new Error(`${l}: not a Float64Array`);\n  console.log([l, ...Array.from(v, String)].join(' '));\n};\n";
            drv += "for (let k = 0; k < Q.length; k++) {\n  const r = d.inverse_dynamics_derivatives(Q[k], V[k], A[k]);\n  pr('dq', r.dtau_dq);\n  pr('dv', r.dtau_ddq);\n  pr('fd', d.forward_dynamics(Q[k], V[k], T[k]));\n}\n";
            let file = format!("driver_{lang}.mjs");
            std::fs::write(d.join(&file), drv).unwrap();
            let out = run(
                Command::new("node").current_dir(&d).arg(&file),
                &format!("node {lang} {}", c.fx.name),
            );
            check_printed(c, lang, &out);
        }
    }
}

#[test]
fn python_and_numpy_code_match_pinocchio() {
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
            let d = out_dir(&format!("{lang}-motion"), &c.fx.name);
            std::fs::write(d.join("dynamics.py"), code(&c.model, target)).unwrap();
            let mut drv =
                String::from("import sys\nsys.path.insert(0, '.')\nimport dynamics as d\n");
            drv += &format!("Q = {}\n", rows(c, |x| &x.q, "[", "]"));
            drv += &format!("V = {}\n", rows(c, |x| &x.dq, "[", "]"));
            drv += &format!("A = {}\n", rows(c, |x| &x.ddq, "[", "]"));
            drv += &format!("T = {}\n", rows(c, |x| &x.tau_fd, "[", "]"));
            if numpy {
                drv += "import numpy as np\nflat = lambda v: [float(x) for x in np.asarray(v).ravel()]\n";
            } else {
                drv += "flat = lambda v: [x for r in v for x in (r if isinstance(r, list) else [r])]\n";
            }
            drv += "pr = lambda l, v: print(l, *[repr(float(x)) for x in flat(v)])\n";
            drv += "for k in range(len(Q)):\n    a, b = d.inverse_dynamics_derivatives(Q[k], V[k], A[k])\n    pr('dq', a)\n    pr('dv', b)\n    pr('fd', d.forward_dynamics(Q[k], V[k], T[k]))\n";
            std::fs::write(d.join("driver.py"), drv).unwrap();
            let out = run(
                Command::new("python3").current_dir(&d).arg("driver.py"),
                &format!("python3 {lang} {}", c.fx.name),
            );
            check_printed(c, lang, &out);
        }
    }
}

#[test]
fn matlab_code_runs_in_octave_and_matches_pinocchio() {
    if !common::have_tool("octave-cli") {
        return;
    }
    for c in cases() {
        let d = out_dir("matlab-motion", &c.fx.name);
        let m = &c.model;
        let main = symdyn::export::matlab::function_name(m);
        std::fs::write(d.join(format!("{main}.m")), code(m, Target::Matlab)).unwrap();
        let mat = |pick: fn(&MotionState) -> &Vec<f64>| {
            let r: Vec<String> = c.fx.states.iter().map(|s| nums(pick(s))).collect();
            format!("[{}]", r.join("; "))
        };
        let mut drv = String::from("1;\nfunction pr(l, v)\n  fprintf('%s', l);\n  fprintf(' %.17g', v);\n  fprintf('\\n');\nend\n");
        drv += &format!("d = {main}();\n");
        drv += &format!(
            "Q = {};\nV = {};\nA = {};\nT = {};\n",
            mat(|x| &x.q),
            mat(|x| &x.dq),
            mat(|x| &x.ddq),
            mat(|x| &x.tau_fd)
        );
        drv += "for k = 1:size(Q, 1)\n  [a, b] = d.inverse_dynamics_derivatives(Q(k, :)', V(k, :)', A(k, :)');\n  pr('dq', reshape(a.', 1, []));\n  pr('dv', reshape(b.', 1, []));\n  pr('fd', d.forward_dynamics(Q(k, :)', V(k, :)', T(k, :)'));\nend\n";
        std::fs::write(d.join("driver.m"), drv).unwrap();
        let out = run(
            Command::new("octave-cli")
                .current_dir(&d)
                .args(["--no-gui", "--norc", "--quiet", "driver.m"]),
            &format!("octave {}", c.fx.name),
        );
        check_printed(c, "MATLAB", &out);
    }
}
