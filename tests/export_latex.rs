//! LaTeX export: every expression string (developed and reduced) and every graph equation renders with KaTeX
//! (`throwOnError: true`), and the notation is the documented one.
#![cfg(not(target_family = "wasm"))]

mod common;

use std::path::Path;
use std::process::Command;
use symdyn::export::latex::{self, Which};
use symdyn::{generate, reduce, Form, Model, Options, ReduceOptions};

fn model(urdf: &str, symbolic: bool) -> Model {
    let o = Options {
        symbolic,
        ..Options::default()
    };
    reduce(&generate(urdf, &o).unwrap(), &ReduceOptions::default()).unwrap()
}

fn strings(m: &Model, label: &str) -> Vec<(String, String)> {
    let mut v = Vec::new();
    for e in &m.expressions {
        for (f, fname) in [(Form::Developed, "developed"), (Form::Reduced, "reduced")] {
            let s = latex::expression(m, &e.name, f).unwrap();
            v.push((format!("{label} {} {fname}", e.name), s));
        }
    }
    for (w, wname) in [(Which::NewtonEuler, "ne"), (Which::Reduced, "reduced")] {
        let eq = latex::graph_equations(m, w);
        assert!(!eq.is_empty(), "{label}: {wname} graph equations");
        for (name, s) in eq {
            v.push((format!("{label} graph {wname} {name}"), s));
        }
    }
    v
}

const PLANAR: &str = include_str!("../robots/planar2r.urdf");
const PUMA: &str = include_str!("../robots/puma560.urdf");

#[test]
fn notation() {
    let m = model(PUMA, false);
    let h = latex::expression(&m, "H11", Form::Reduced).unwrap();
    assert!(h.starts_with("\\begin{aligned}\nH_{11} ={} & "), "{h}");
    assert!(h.contains("c_{23}") || h.contains("s_{23}"), "{h}");
    let g = latex::expression(&m, "hG2", Form::Reduced).unwrap();
    assert!(
        g.starts_with("h_{G,2} = ") || g.contains("h_{G,2} ={}"),
        "{g}"
    );
    let p = latex::expression(&m, "P1", Form::Developed).unwrap();
    assert!(p.contains("\\ddot{q}_{1}") && p.contains("\\dot{q}_{2}"));
    assert!(!p.contains("e-") && !p.contains("NaN"), "compact numbers");
    let full = latex::expression_with(
        &m,
        "H11",
        Form::Reduced,
        &latex::LatexOptions {
            trig: latex::TrigNotation::Full,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(full.contains("\\cos\\left(q_{2} + q_{3}\\right)") || full.contains("\\sin"));
    assert!(latex::expression(&m, "X9", Form::Reduced).is_err());
    let s = model(PLANAR, true);
    let p = latex::expression(&s, "P1", Form::Reduced).unwrap();
    assert!(p.contains("M_{2}") && p.contains("g"), "{p}");
    assert_eq!(latex::number(0.4318), "0.4318");
    assert_eq!(latex::number(2.0), "2");
    assert_eq!(latex::number(1.5e-7), "1.5 \\cdot 10^{-7}");
    let doc = symdyn::export(&m, symdyn::Target::Latex, &Default::default()).unwrap();
    assert!(doc.contains("\\usepackage{amsmath}") && doc.ends_with("\\end{document}\n"));
}

#[test]
fn every_latex_string_renders_with_katex() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    if !common::have_tool("node") {
        return;
    }
    if !root.join("node_modules/katex").exists() {
        let ok = Command::new("npm")
            .arg("install")
            .current_dir(root)
            .status()
            .is_ok_and(|s| s.success());
        assert!(ok, "npm install (for KaTeX) failed");
    }
    let mut all = strings(&model(PLANAR, false), "planar2r");
    all.extend(strings(&model(PLANAR, true), "planar2r_symbolic"));
    all.extend(strings(&model(PUMA, false), "puma560"));
    // the derivative entries dP_i/dq_j, dP_i/dq'_j (numeric and symbolic)
    for (symbolic, label) in [(false, "planar2r_dP"), (true, "planar2r_symbolic_dP")] {
        let o = Options {
            symbolic,
            ..Options::default()
        };
        let dp = ReduceOptions {
            develop: symdyn::Selection::Outputs(vec![symdyn::recursion::forms::Output::DP]),
            ..ReduceOptions::default()
        };
        let m = reduce(&generate(PLANAR, &o).unwrap(), &dp).unwrap();
        all.extend(strings(&m, label));
    }
    let d = root.join("target/export-tests/katex");
    std::fs::create_dir_all(&d).unwrap();
    let json: Vec<_> = all
        .iter()
        .map(|(n, s)| serde_json::json!({"name": n, "tex": s}))
        .collect();
    std::fs::write(
        d.join("strings.json"),
        serde_json::to_string(&json).unwrap(),
    )
    .unwrap();
    let script = format!(
        "const {{ createRequire }} = require('module');\n\
         const r = createRequire({root:?} + '/package.json');\n\
         const katex = r('katex');\n\
         const items = JSON.parse(require('fs').readFileSync('strings.json', 'utf8'));\n\
         let bad = 0;\n\
         for (const it of items) {{\n\
           try {{ katex.renderToString(it.tex, {{ throwOnError: true, displayMode: true }}); }}\n\
           catch (e) {{ if (bad++ < 10) console.log(it.name + ': ' + e.message + '\\n' + it.tex.slice(0, 300)); }}\n\
         }}\n\
         console.log('rendered ' + items.length + ', failed ' + bad);\n\
         process.exit(bad ? 1 : 0);\n",
        root = root.display().to_string()
    );
    std::fs::write(d.join("render.cjs"), script).unwrap();
    let o = Command::new("node")
        .arg("render.cjs")
        .current_dir(&d)
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    eprintln!("{out}");
    assert!(
        o.status.success(),
        "KaTeX failed:\n{out}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// The LaTeX document of the PUMA 560, numeric and symbolic, compiles with pdflatex and no row runs off the
/// page (no overfull box wider than 1 pt).
#[test]
fn the_latex_document_compiles_with_rows_that_fit_the_page() {
    for symbolic in [false, true] {
        let m = model(PUMA, symbolic);
        let name = if symbolic { "puma_symbolic" } else { "puma" };
        let doc = symdyn::export(&m, symdyn::Target::Latex, &Default::default()).unwrap();
        if !common::assert_latex_fits_page(name, &doc) {
            return;
        }
    }
}

/// One naming rule for the expression names and their LaTeX: past 9 DOF the indices are separated whatever
/// their values (H1_2 is H_{1,2}, not H_{12}, which would read as H12 of a small robot), below they run
/// together; the page's `latexName` is the same function (`analytic::latex_name`).
#[test]
fn names_separate_indices_past_nine_dof() {
    use symdyn::expr::analytic::{expr_name, latex_name, ExprKind};
    let solo = include_str!("data/reference/urdf/solo12.urdf");
    let g = generate(solo, &Options::default()).unwrap();
    assert_eq!(g.dof(), 12);
    let names = ["H1_2", "hG3", "H2_11"];
    let o = ReduceOptions {
        develop: symdyn::Selection::Names(names.iter().map(|s| s.to_string()).collect()),
        ..ReduceOptions::default()
    };
    let m = reduce(&g, &o).unwrap();
    for (name, tex) in [
        ("H1_2", "H_{1,2}"),
        ("hG3", "h_{G,3}"),
        ("H2_11", "H_{2,11}"),
    ] {
        let s = latex::expression(&m, name, Form::Reduced).unwrap();
        assert!(
            s.starts_with(&format!("{tex} =")) || s.contains(&format!("{tex} ={{}}")),
            "{name}: {s}"
        );
    }
    assert_eq!(expr_name(ExprKind::H, &[0, 1], 12), "H1_2");
    assert_eq!(latex_name(ExprKind::H, &[0, 1], 12), "H_{1,2}");
    assert_eq!(latex_name(ExprKind::C, &[0, 1, 10], 12), "C_{1,2,11}");
    assert_eq!(latex_name(ExprKind::HG, &[9], 12), "h_{G,10}");
    // 9 DOF and fewer: run together (no index can reach 10)
    assert_eq!(expr_name(ExprKind::C, &[0, 1, 8], 9), "C129");
    assert_eq!(latex_name(ExprKind::C, &[0, 1, 8], 9), "C_{129}");
    assert_eq!(latex_name(ExprKind::HG, &[1], 6), "h_{G,2}");
    let p = latex::expression(&model(PUMA, false), "H23", Form::Reduced).unwrap();
    assert!(p.contains("H_{23} ="), "{p}");
}

/// A closed chain's document says what its model is: the headline has + B(q) sigma, and the DOF list marks
/// the driven and passive joints (the four-bar's, as its Pinocchio fixture lists them: crank driven;
/// coupler and rocker passive).
#[test]
fn closed_chain_document_has_b_sigma_and_the_driven_joints() {
    let urdf = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/loops/fourbar.urdf"),
    )
    .expect("fourbar");
    let m = model(&urdf, false);
    let doc = latex::document(&m);
    assert!(
        doc.contains("+ B(q)\\,\\sigma$"),
        "headline without B sigma:\n{}",
        &doc[..doc.len().min(1500)]
    );
    assert!(
        doc.contains("3 joints, 1 driven, 2 passive"),
        "{}",
        &doc[..doc.len().min(1500)]
    );
    for (joint, role) in [
        ("crank", "driven"),
        ("coupler", "passive"),
        ("rocker", "passive"),
    ] {
        assert!(
            doc.contains(&format!("joint \\texttt{{{joint}}} (revolute, {role})")),
            "{joint} {role}"
        );
    }
    // a tree's headline stays without B
    let planar = model(include_str!("../robots/planar2r.urdf"), false);
    assert!(!latex::document(&planar).contains("\\sigma"));
}
