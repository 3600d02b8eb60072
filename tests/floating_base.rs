//! Floating bases (a free-flyer root, Pinocchio's conventions) against Pinocchio's `JointModelFreeFlyer` on
//! Solo-12, the G1 (29 joints) and TALOS (32 joints, mimic joints independent): tau, M, g, n, C and A_G at
//! random base orientations and twists, from the graph and from the code of every export language; and the
//! physics that needs no reference (a robot at rest carries its weight on its base; A_G v's linear part is
//! the mass times the centre of mass's velocity).
#![cfg(not(target_family = "wasm"))]

mod common;

use common::{nums, out_dir, run, strip_ts};
use serde::Deserialize;
use std::process::Command;
use std::sync::OnceLock;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::{generate, Form, Model, Options, State};

#[derive(Deserialize)]
struct Fixture {
    name: String,
    dof_names: Vec<String>,
    mass: f64,
    states: Vec<FState>,
}

#[derive(Deserialize)]
struct FState {
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    tau: Vec<f64>,
    #[serde(rename = "M")]
    m: Vec<Vec<f64>>,
    g: Vec<f64>,
    n: Vec<f64>,
    #[serde(rename = "C")]
    c: Vec<Vec<f64>>,
    #[serde(rename = "Ag")]
    ag: Vec<Vec<f64>>,
    vcom: Vec<f64>,
}

impl Fixture {
    /// The fixture in the DOF order `names` (Pinocchio visits a link's children by joint name, symdyn in
    /// declaration order): every velocity-indexed row and column, and the joints' part of q.
    fn reordered(mut self, names: &[String]) -> Fixture {
        let p: Vec<usize> = names
            .iter()
            .map(|n| {
                self.dof_names
                    .iter()
                    .position(|m| m == n)
                    .expect("same DOFs")
            })
            .collect();
        let v = |x: &[f64]| -> Vec<f64> { p.iter().map(|&i| x[i]).collect() };
        let m = |x: &[Vec<f64>]| -> Vec<Vec<f64>> { p.iter().map(|&i| v(&x[i])).collect() };
        for s in &mut self.states {
            let q: Vec<f64> = s.q[..7]
                .iter()
                .copied()
                .chain(p[6..].iter().map(|&i| s.q[i + 1]))
                .collect();
            *s = FState {
                q,
                v: v(&s.v),
                a: v(&s.a),
                tau: v(&s.tau),
                m: m(&s.m),
                g: v(&s.g),
                n: v(&s.n),
                c: m(&s.c),
                ag: s.ag.iter().map(|r| v(r)).collect(),
                vcom: s.vcom.clone(),
            };
        }
        self.dof_names = names.to_vec();
        self
    }
}

impl FState {
    fn state(&self) -> State {
        State {
            q: self.q.clone(),
            dq: self.v.clone(),
            ddq: self.a.clone(),
        }
    }
}

macro_rules! floating {
    ($name:literal, $urdf:literal) => {
        (
            include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/reference/urdf/",
                $urdf,
                ".urdf"
            )),
            serde_json::from_str::<Fixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/fixtures/floating/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

fn options() -> Options {
    Options {
        floating_base: true,
        // Pinocchio's URDF parser without its mimic option: mimic joints are DOFs
        mimic: false,
        ..Options::default()
    }
}

struct Case {
    urdf: &'static str,
    model: Model,
    fx: Fixture,
}

fn cases() -> &'static [Case] {
    static CASES: OnceLock<Vec<Case>> = OnceLock::new();
    CASES.get_or_init(|| {
        [
            floating!("solo12", "solo12"),
            floating!("g1", "g1"),
            floating!("talos", "talos_reduced"),
        ]
        .into_iter()
        .map(|(urdf, fx)| {
            let model = generate(urdf, &options()).expect("generates");
            let mut sorted = model.dof_names();
            sorted.sort();
            let mut theirs = fx.dof_names.clone();
            theirs.sort();
            assert_eq!(sorted, theirs, "{}: DOFs", fx.name);
            let fx = fx.reordered(&model.dof_names());
            Case { urdf, model, fx }
        })
        .collect()
    })
}

#[test]
fn the_graph_matches_pinocchio_free_flyer() {
    for c in cases() {
        for (k, s) in c.fx.states.iter().enumerate() {
            let ctx = format!("{} state {k}", c.fx.name);
            let d = c
                .model
                .eval(&s.state(), None, Form::Graph)
                .expect("evaluates");
            common::assert_vec(&format!("{ctx} tau"), &d.tau, &s.tau);
            common::assert_mat(&format!("{ctx} M"), &d.m, &s.m);
            common::assert_vec(&format!("{ctx} g"), &d.g, &s.g);
            common::assert_vec(&format!("{ctx} n"), &d.n, &s.n);
            common::assert_mat(&format!("{ctx} C"), &d.c, &s.c);
            let ag = c.model.centroidal_map(&s.state()).expect("A_G");
            common::assert_mat(&format!("{ctx} Ag"), &ag, &s.ag);
        }
    }
}

/// The total mass from the URDF text alone: every `<mass value="...">`.
fn urdf_mass(urdf: &str) -> f64 {
    urdf.split("<mass")
        .skip(1)
        .map(|rest| {
            let v = rest.split("value=\"").nth(1).expect("a mass value");
            v[..v.find('"').expect("quoted")]
                .parse::<f64>()
                .expect("a number")
        })
        .sum()
}

#[test]
fn a_robot_at_rest_carries_its_weight_on_its_base() {
    for c in cases() {
        let mass = urdf_mass(c.urdf);
        assert!(
            (mass - c.fx.mass).abs() < 1e-9 * mass,
            "{}: mass",
            c.fx.name
        );
        for s in &c.fx.states {
            let mut st = s.state();
            st.dq.iter_mut().for_each(|x| *x = 0.0);
            st.ddq.iter_mut().for_each(|x| *x = 0.0);
            let d = c.model.eval(&st, None, Form::Graph).expect("evaluates");
            // the base holds the robot up: its force is m g upward, in the base frame R^T (0, 0, m g)
            let [x, y, z, w] = [st.q[3], st.q[4], st.q[5], st.q[6]];
            let up_in_base = [
                2.0 * (x * z - w * y),
                2.0 * (y * z + w * x),
                1.0 - 2.0 * (x * x + y * y),
            ];
            for (i, up) in up_in_base.iter().enumerate() {
                let want = mass * 9.81 * up;
                assert!(
                    (d.tau[i] - want).abs() < 1e-9 * mass * 9.81,
                    "{}: base force {i}: {} against {want}",
                    c.fx.name,
                    d.tau[i]
                );
            }
        }
    }
}

#[test]
fn centroidal_momentum_is_mass_times_com_velocity() {
    for c in cases() {
        for s in &c.fx.states {
            let ag = c.model.centroidal_map(&s.state()).expect("A_G");
            for (i, row) in ag.iter().take(3).enumerate() {
                let l: f64 = row.iter().zip(&s.v).map(|(a, b)| a * b).sum();
                let want = c.fx.mass * s.vcom[i];
                assert!(
                    (l - want).abs() < 1e-9 * c.fx.mass * (1.0 + want.abs()),
                    "{}: linear momentum {i}: {l} against m v_com {want}",
                    c.fx.name
                );
            }
        }
    }
}

#[test]
fn a_urdf_floating_joint_is_the_same_free_flyer() {
    // Solo-12 with its own <joint type="floating"> from a world link, read without the option
    let (urdf, fx) = floating!("solo12", "solo12");
    let root = "<link name=\"base_link\">";
    assert!(urdf.contains(root));
    let with_joint = urdf.replacen(
        root,
        "<link name=\"world\"/>\n  <joint name=\"root_joint\" type=\"floating\">\n    <parent link=\"world\"/>\n    \
         <child link=\"base_link\"/>\n  </joint>\n  <link name=\"base_link\">",
        1,
    );
    let model = generate(
        &with_joint,
        &Options {
            mimic: false,
            ..Options::default()
        },
    )
    .expect("generates");
    assert_eq!(model.robot.base_model(), "floating base (free-flyer root)");
    for s in &fx.states {
        let d = model
            .eval(&s.state(), None, Form::Graph)
            .expect("evaluates");
        common::assert_vec("floating joint tau", &d.tau, &s.tau);
    }
}

fn code(m: &Model, t: Target) -> String {
    export::export(m, t, &ExportOptions::default()).expect("export")
}

/// Driver output per state: lines `tau`, `M`, `g`, `n`, `C`, `Ag` (matrices row-major).
fn check_printed(c: &Case, lang: &str, text: &str) {
    let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    let labels = ["tau", "M", "g", "n", "C", "Ag"];
    assert_eq!(
        lines.len(),
        labels.len() * c.fx.states.len(),
        "{lang} {}: lines\n{text}",
        c.fx.name
    );
    let n = c.model.dof();
    for (k, s) in c.fx.states.iter().enumerate() {
        let got: Vec<Vec<f64>> = labels
            .iter()
            .enumerate()
            .map(|(j, want)| {
                let mut it = lines[labels.len() * k + j].split_whitespace();
                assert_eq!(it.next(), Some(*want), "{lang} {}: label", c.fx.name);
                it.map(|x| {
                    x.parse::<f64>()
                        .unwrap_or_else(|_| panic!("{lang}: not a number: {x}"))
                })
                .collect()
            })
            .collect();
        let ctx = format!("{lang} {} state {k}", c.fx.name);
        let rows = |v: &[f64]| -> Vec<Vec<f64>> { v.chunks(n).map(|r| r.to_vec()).collect() };
        common::assert_vec(&format!("{ctx} tau"), &got[0], &s.tau);
        common::assert_mat(&format!("{ctx} M"), &rows(&got[1]), &s.m);
        common::assert_vec(&format!("{ctx} g"), &got[2], &s.g);
        common::assert_vec(&format!("{ctx} n"), &got[3], &s.n);
        common::assert_mat(&format!("{ctx} C"), &rows(&got[4]), &s.c);
        common::assert_mat(&format!("{ctx} Ag"), &rows(&got[5]), &s.ag);
    }
}

fn table(c: &Case, pick: fn(&FState) -> &Vec<f64>, open: &str, close: &str) -> String {
    common::table(c.fx.states.iter().map(pick), open, close)
}

#[test]
fn every_header_lists_the_configuration_and_the_velocity_order() {
    let c = &cases()[0];
    for t in [
        Target::C,
        Target::CHeader,
        Target::Rust,
        Target::Js,
        Target::Ts,
        Target::Python,
        Target::Matlab,
    ] {
        let text = code(&c.model, t);
        for (i, name) in c.model.robot.config_names().iter().enumerate() {
            assert!(
                text.contains(&format!("q[{i}]: \"{name}\"")),
                "{t:?}: q[{i}] {name}"
            );
        }
        for (i, name) in c.fx.dof_names.iter().enumerate() {
            assert!(
                text.contains(&format!("v[{i}]: \"{name}\"")),
                "{t:?}: v[{i}] {name}"
            );
        }
    }
    assert!(code(&c.model, Target::C).contains("void solo_inverse_dynamics(const double q[19], const double dq[18], const double ddq[18], double tau[18])"));
}

#[test]
fn c_code_matches_pinocchio_free_flyer() {
    if !common::have_tool("gcc") {
        return;
    }
    for c in cases() {
        let d = out_dir("c-floating", &c.fx.name);
        let m = &c.model;
        let p = names::prefix(&m.robot.name);
        let (n, nq, s) = (m.dof(), m.robot.config_len(), c.fx.states.len());
        std::fs::write(d.join(export::c::header_name(m)), code(m, Target::CHeader)).unwrap();
        std::fs::write(d.join("dynamics.c"), code(m, Target::C)).unwrap();
        let mut drv = format!(
            "#include <stdio.h>\n#include \"{}\"\n",
            export::c::header_name(m)
        );
        drv += &format!(
            "static const double Q[{s}][{nq}] = {};\n",
            table(c, |x| &x.q, "{", "}")
        );
        drv += &format!(
            "static const double V[{s}][{n}] = {};\n",
            table(c, |x| &x.v, "{", "}")
        );
        drv += &format!(
            "static const double A[{s}][{n}] = {};\n",
            table(c, |x| &x.a, "{", "}")
        );
        drv += "static void pr(const char *l, const double *v, int m)\n{\n    printf(\"%s\", l);\n    for (int i = 0; i < m; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}\n";
        drv += &format!(
            "int main(void)\n{{\n    for (int k = 0; k < {s}; k++) {{\n        double tau[{n}], H[{nn}], g[{n}], n[{n}], C[{nn}], Ag[{n6}];\n        {p}_inverse_dynamics(Q[k], V[k], A[k], tau);\n        {p}_inertia_matrix(Q[k], H);\n        {p}_gravity(Q[k], g);\n        {p}_coriolis(Q[k], V[k], n);\n        {p}_christoffel(Q[k], V[k], C);\n        {p}_centroidal_momentum_matrix(Q[k], Ag);\n        pr(\"tau\", tau, {n}); pr(\"M\", H, {nn}); pr(\"g\", g, {n}); pr(\"n\", n, {n}); pr(\"C\", C, {nn}); pr(\"Ag\", Ag, {n6});\n    }}\n    return 0;\n}}\n",
            nn = n * n,
            n6 = 6 * n
        );
        std::fs::write(d.join("main.c"), drv).unwrap();
        run(
            Command::new("gcc")
                .current_dir(&d)
                .args(common::C_FLAGS)
                .args(["dynamics.c", "main.c", "-o", "main", "-lm"]),
            &format!("gcc {}", c.fx.name),
        );
        let out = run(&mut Command::new(d.join("main")), "C driver");
        check_printed(c, "C", &out);
    }
}

#[test]
fn rust_code_matches_pinocchio_free_flyer() {
    if !common::have_tool("rustc") {
        return;
    }
    for c in cases() {
        let d = out_dir("rust-floating", &c.fx.name);
        let m = &c.model;
        let (n, nq, s) = (m.dof(), m.robot.config_len(), c.fx.states.len());
        std::fs::write(d.join("dynamics.rs"), code(m, Target::Rust)).unwrap();
        let mut drv = String::from("mod dynamics;\n");
        drv += &format!(
            "const Q: [[f64; {nq}]; {s}] = {};\n",
            table(c, |x| &x.q, "[", "]")
        );
        drv += &format!(
            "const V: [[f64; {n}]; {s}] = {};\n",
            table(c, |x| &x.v, "[", "]")
        );
        drv += &format!(
            "const A: [[f64; {n}]; {s}] = {};\n",
            table(c, |x| &x.a, "[", "]")
        );
        drv += "fn pr(l: &str, v: &[f64]) {\n    print!(\"{l}\");\n    for x in v {\n        print!(\" {x:?}\");\n    }\n    println!();\n}\n";
        drv += &format!(
            "fn main() {{\n    for k in 0..{s} {{\n        pr(\"tau\", &dynamics::inverse_dynamics(&Q[k], &V[k], &A[k]));\n        pr(\"M\", &dynamics::inertia_matrix(&Q[k]).concat());\n        pr(\"g\", &dynamics::gravity(&Q[k]));\n        pr(\"n\", &dynamics::coriolis(&Q[k], &V[k]));\n        pr(\"C\", &dynamics::christoffel(&Q[k], &V[k]).concat());\n        pr(\"Ag\", &dynamics::centroidal_momentum_matrix(&Q[k]).concat());\n    }}\n}}\n"
        );
        std::fs::write(d.join("main.rs"), drv).unwrap();
        run(
            Command::new("rustc")
                .current_dir(&d)
                .args(["--edition", "2021", "-C", "opt-level=1", "-D", "warnings"])
                .args(["main.rs", "-o", "main"]),
            &format!("rustc {}", c.fx.name),
        );
        let out = run(&mut Command::new(d.join("main")), "Rust driver");
        check_printed(c, "Rust", &out);
    }
}

#[test]
fn js_and_ts_code_match_pinocchio_free_flyer() {
    if !common::have_tool("node") {
        return;
    }
    for c in cases() {
        let d = out_dir("js-floating", &c.fx.name);
        std::fs::write(d.join("dynamics.mjs"), code(&c.model, Target::Js)).unwrap();
        std::fs::write(
            d.join("dynamics_ts.mjs"),
            strip_ts(&code(&c.model, Target::Ts)),
        )
        .unwrap();
        for (lang, module) in [("JS", "dynamics.mjs"), ("TS", "dynamics_ts.mjs")] {
            let mut drv = format!("import * as d from './{module}';\n");
            drv += &format!("const Q = {};\n", table(c, |x| &x.q, "[", "]"));
            drv += &format!("const V = {};\n", table(c, |x| &x.v, "[", "]"));
            drv += &format!("const A = {};\n", table(c, |x| &x.a, "[", "]"));
            drv += "const pr = (l, v) => {\n  if (!(v instanceof Float64Array)) throw new Error(`${l}: not a Float64Array`);\n  console.log([l, ...Array.from(v, String)].join(' '));\n};\n";
            drv += "for (let k = 0; k < Q.length; k++) {\n  pr('tau', d.inverse_dynamics(Q[k], V[k], A[k]));\n  pr('M', d.inertia_matrix(Q[k]));\n  pr('g', d.gravity(Q[k]));\n  pr('n', d.coriolis(Q[k], V[k]));\n  pr('C', d.christoffel(Q[k], V[k]));\n  pr('Ag', d.centroidal_momentum_matrix(Q[k]));\n}\n";
            let file = format!("driver_{lang}.mjs");
            std::fs::write(d.join(&file), drv).unwrap();
            let out = run(
                Command::new("node").current_dir(&d).arg(&file),
                &format!("node {lang}"),
            );
            check_printed(c, lang, &out);
        }
    }
}

#[test]
fn python_and_numpy_code_match_pinocchio_free_flyer() {
    if !common::have_tool("python3") || !common::have_numpy() {
        return;
    }
    for c in cases() {
        for (lang, target) in [("python", Target::Python), ("numpy", Target::Numpy)] {
            let d = out_dir(&format!("{lang}-floating"), &c.fx.name);
            std::fs::write(d.join("dynamics.py"), code(&c.model, target)).unwrap();
            let mut drv = String::from(
                "import sys\nsys.path.insert(0, '.')\nimport numpy as np\nimport dynamics as d\n",
            );
            drv += &format!("Q = {}\n", table(c, |x| &x.q, "[", "]"));
            drv += &format!("V = {}\n", table(c, |x| &x.v, "[", "]"));
            drv += &format!("A = {}\n", table(c, |x| &x.a, "[", "]"));
            drv += "flat = lambda v: [float(x) for x in np.asarray(v, dtype=float).ravel()]\n";
            drv += "pr = lambda l, v: print(l, *[repr(x) for x in flat(v)])\n";
            drv += "for k in range(len(Q)):\n    pr('tau', d.inverse_dynamics(Q[k], V[k], A[k]))\n    pr('M', d.inertia_matrix(Q[k]))\n    pr('g', d.gravity(Q[k]))\n    pr('n', d.coriolis(Q[k], V[k]))\n    pr('C', d.christoffel(Q[k], V[k]))\n    pr('Ag', d.centroidal_momentum_matrix(Q[k]))\n";
            std::fs::write(d.join("driver.py"), drv).unwrap();
            let out = run(
                Command::new("python3").current_dir(&d).arg("driver.py"),
                &format!("python3 {lang}"),
            );
            check_printed(c, lang, &out);
        }
    }
}

#[test]
fn matlab_code_runs_in_octave_and_matches_pinocchio_free_flyer() {
    if !common::have_tool("octave-cli") {
        return;
    }
    for c in cases() {
        let d = out_dir("matlab-floating", &c.fx.name);
        let m = &c.model;
        let main = export::matlab::function_name(m);
        std::fs::write(d.join(format!("{main}.m")), code(m, Target::Matlab)).unwrap();
        let mat = |pick: fn(&FState) -> &Vec<f64>| {
            let rows: Vec<String> = c.fx.states.iter().map(|s| nums(pick(s))).collect();
            format!("[{}]", rows.join("; "))
        };
        let mut drv = String::from("1;\nfunction pr(l, v)\n  fprintf('%s', l);\n  fprintf(' %.17g', v);\n  fprintf('\\n');\nend\n");
        drv += &format!(
            "d = {main}();\nQ = {};\nV = {};\nA = {};\n",
            mat(|x| &x.q),
            mat(|x| &x.v),
            mat(|x| &x.a)
        );
        drv += "for k = 1:size(Q, 1)\n  q = Q(k, :)'; v = V(k, :)'; a = A(k, :)';\n  pr('tau', d.inverse_dynamics(q, v, a));\n  H = d.inertia_matrix(q); pr('M', reshape(H.', 1, []));\n  pr('g', d.gravity(q));\n  pr('n', d.coriolis(q, v));\n  C = d.christoffel(q, v); pr('C', reshape(C.', 1, []));\n  G = d.centroidal_momentum_matrix(q); pr('Ag', reshape(G.', 1, []));\nend\n";
        std::fs::write(d.join("driver.m"), drv).unwrap();
        let out = run(
            Command::new("octave-cli")
                .current_dir(&d)
                .args(["--no-gui", "--norc", "--quiet", "driver.m"]),
            "octave",
        );
        check_printed(c, "MATLAB", &out);
    }
}

#[test]
fn cli_eval_takes_the_base_state_and_names_the_base_first() {
    let c = &cases()[0];
    let s = &c.fx.states[0];
    let joints = &c.fx.dof_names[6..];
    let by_name = |x: &[f64]| -> serde_json::Value {
        joints
            .iter()
            .zip(x)
            .map(|(n, v)| (n.clone(), serde_json::json!(v)))
            .collect()
    };
    let state = serde_json::json!({
        "q": by_name(&s.q[7..]), "dq": by_name(&s.v[6..]), "ddq": by_name(&s.a[6..]),
        "base": {"position": &s.q[..3], "quaternion": &s.q[3..7], "velocity": &s.v[..6], "acceleration": &s.a[..6]},
    });
    let d = out_dir("cli-floating", "solo12");
    std::fs::write(d.join("solo12.urdf"), c.urdf).unwrap();
    std::fs::write(d.join("state.json"), state.to_string()).unwrap();
    let out = run(
        Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .current_dir(&d)
            .args([
                "eval",
                "solo12.urdf",
                "--floating-base",
                "--state",
                "state.json",
            ]),
        "symdyn eval --floating-base",
    );
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let names: Vec<String> = serde_json::from_value(v["dof_names"].clone()).unwrap();
    assert_eq!(
        names[..6],
        ["base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"]
    );
    assert_eq!(names, c.fx.dof_names);
    let vec = |k: &str| -> Vec<f64> { serde_json::from_value(v[k].clone()).unwrap() };
    let mat = |k: &str| -> Vec<Vec<f64>> { serde_json::from_value(v[k].clone()).unwrap() };
    common::assert_vec("eval tau", &vec("tau"), &s.tau);
    common::assert_mat("eval M", &mat("M"), &s.m);
    common::assert_vec("eval g", &vec("g"), &s.g);
    common::assert_vec("eval n", &vec("n"), &s.n);
    common::assert_mat("eval C", &mat("C"), &s.c);
    common::assert_mat("eval Ag", &mat("Ag"), &s.ag);
    // stats says which base model it used; a fixed Solo-12 gets the note
    let stats = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .current_dir(&d)
            .args(args)
            .output()
            .expect("runs")
    };
    let o = stats(&[
        "stats",
        "solo12.urdf",
        "--floating-base",
        "--develop",
        "none",
    ]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("floating base (free-flyer root)"));
    let o = stats(&["stats", "solo12.urdf", "--develop", "none"]);
    assert!(String::from_utf8_lossy(&o.stdout).contains("fixed base"));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--floating-base"));
}

/// The message of an error (the call must fail).
fn error_of<T>(r: symdyn::Result<T>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_floating_bases_are_clear_errors() {
    let (urdf, _) = floating!("solo12", "solo12");
    let err = |text: &str, o: &Options| error_of(generate(text, o));
    // a floating joint must leave the root
    let deep = urdf.replacen(
        "<joint name=\"FL_HFE\" type=\"revolute\">",
        "<joint name=\"FL_HFE\" type=\"floating\">",
        1,
    );
    let e = err(&deep, &Options::default());
    assert!(
        e.contains("floating joint \"FL_HFE\"") && e.contains("not the root link"),
        "{e}"
    );
    // a second moving subtree on the world beside the floating base
    let beside = urdf.replacen(
        "<joint name=\"FL_HAA\" type=\"revolute\">",
        "<joint name=\"FL_HAA\" type=\"floating\">",
        1,
    );
    let e = err(&beside, &Options::default());
    assert!(e.contains("beside the floating base"), "{e}");
    // identification is a fixed base's
    let e = err(
        urdf,
        &Options {
            base_params: true,
            ..options()
        },
    );
    assert!(e.contains("fixed base"), "{e}");
    // the quaternion must be a unit one; q has 7 + n entries
    let m = generate(urdf, &options()).expect("generates");
    let mut s = State {
        q: vec![0.0; 19],
        dq: vec![0.0; 18],
        ddq: vec![0.0; 18],
    };
    s.q[6] = 2.0;
    let e = error_of(m.eval(&s, None, Form::Graph));
    assert!(e.contains("quaternion") && e.contains("norm 2"), "{e}");
    s.q.pop();
    let e = error_of(m.eval(&s, None, Form::Graph));
    assert!(e.contains("q has 18 entries") && e.contains("19"), "{e}");
}

#[test]
fn symbolic_floating_model_and_its_latex() {
    let c = &cases()[0];
    // the symbolic model (the base's parameters XX0 ... M0 after the bodies', then g) at the URDF's values
    let m = generate(
        c.urdf,
        &Options {
            symbolic: true,
            ..options()
        },
    )
    .expect("generates");
    let names = &m.symbols.param_names;
    assert_eq!(names.len(), 10 * 13 + 1);
    assert_eq!(
        names[120..131],
        ["XX0", "XY0", "XZ0", "YY0", "YZ0", "ZZ0", "MX0", "MY0", "MZ0", "M0", "g"]
    );
    for s in &c.fx.states {
        let d = m.eval(&s.state(), None, Form::Graph).expect("evaluates");
        common::assert_vec("symbolic tau", &d.tau, &s.tau);
        common::assert_mat("symbolic M", &d.m, &s.m);
    }
    // the document names the base's coordinates and fits the page
    let tex = code(&c.model, Target::Latex);
    assert!(tex.contains("floating base (free-flyer root at link \\texttt{base\\_link})"));
    assert!(
        tex.contains("R_{3"),
        "gravity through the orientation's entries"
    );
    common::assert_latex_fits_page("solo12_floating", &tex);
}
