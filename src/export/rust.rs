//! Rust: one module of free functions over fixed-size arrays (`[[f64; N]; N]` for matrices).

use super::emit::{self, Func, Input};
use super::header;
use super::sincos;
use super::syntax;
use super::syntax::Syntax;
use crate::model::Model;

pub const SYNTAX: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    after_index: "",
    num: syntax::num,
    sin: |a| format!("f64::sin({a})"),
    cos: |a| format!("f64::cos({a})"),
    sign: |a| format!("(if {a}>0.0 {{ 1.0 }} else if {a}<0.0 {{ -1.0 }} else {{ 0.0 }})"),
};

/// The closed-chain inverse dynamics (see `c::closed_id`), returning (P, sigma).
fn closed_id(model: &Model, args: &[String]) -> String {
    let c = emit::ClosedId::of(model);
    let (n, m, p) = (c.n, c.m, c.p());
    let mut s = format!("\n/// Closed-chain inverse dynamics: (P, sigma), P zero at the passive joints.\npub fn closed_inverse_dynamics({}) -> ([f64; {n}], [f64; {m}]) {{\n", args.join(", "));
    s += &format!(
        "    const PASSIVE: [usize; {m}] = [{}];\n",
        c.passive_list(0)
    );
    s += &format!(
        "    let mut p = inverse_dynamics(q, dq, ddq{p});\n    let jac = closure_jacobian(q{p});\n"
    );
    s += &format!("    let mut a = [[0.0f64; {m}]; {m}];\n    let mut b = [0.0f64; {m}];\n");
    s += &format!("    for r in 0..{m} {{\n        for k in 0..{m} {{\n            a[r][k] = jac[k][PASSIVE[r]];\n        }}\n        b[r] = p[PASSIVE[r]];\n    }}\n");
    s += &format!("    for k in 0..{m} {{\n        let mut piv = k;\n        for i in k + 1..{m} {{\n            if a[i][k].abs() > a[piv][k].abs() {{\n                piv = i;\n            }}\n        }}\n        a.swap(k, piv);\n        b.swap(k, piv);\n        for i in k + 1..{m} {{\n            let f = a[i][k] / a[k][k];\n            for j in k..{m} {{\n                a[i][j] -= f * a[k][j];\n            }}\n            b[i] -= f * b[k];\n        }}\n    }}\n");
    s += &format!("    let mut sigma = [0.0f64; {m}];\n    for k in (0..{m}).rev() {{\n        let mut t = b[k];\n        for j in k + 1..{m} {{\n            t -= a[k][j] * sigma[j];\n        }}\n        sigma[k] = t / a[k][k];\n    }}\n");
    s += &format!("    for i in 0..{n} {{\n        for k in 0..{m} {{\n            p[i] -= jac[k][i] * sigma[k];\n        }}\n    }}\n    for r in 0..{m} {{\n        p[PASSIVE[r]] = 0.0;\n    }}\n    (p, sigma)\n}}\n");
    s
}

/// The sines and cosines of a function: its evaluated angles through the kernel in one call
/// (`let s2 = sn[0];`).
fn trig_lines(f: &Func) -> String {
    if f.angles.is_empty() {
        return String::new();
    }
    let l = sincos::lanes(f.angles.len());
    let mut args: Vec<String> = f.angles.iter().map(|a| SYNTAX.angle(a)).collect();
    args.resize(l, "0.0".into());
    let mut s = format!("    let (sn, cs) = trig(&[{}]);\n", args.join(", "));
    for t in &f.trig {
        let arr = if t.sin { "sn" } else { "cs" };
        s.push_str(&format!("    let {} = {arr}[{}];\n", t.name, t.angle));
    }
    s
}

pub fn module(model: &Model, funcs: &[Func]) -> String {
    let n = model.dof();
    let np = model.symbols.param_names.len();
    let mut s = syntax::line_comment(
        &header::header(model, funcs, "Rust module", Some("trig")),
        "//",
    );
    s.push_str("#![allow(dead_code, unused_variables, unused_parens, clippy::all)]\n\n");
    s.push_str(&format!(
        "/// Number of degrees of freedom.\npub const DOF: usize = {n};\n"
    ));
    if np > 0 {
        s.push_str(&format!(
            "/// Number of parameters.\npub const NPARAMS: usize = {np};\n"
        ));
    }
    if funcs.iter().any(|f| !f.angles.is_empty()) {
        s.push_str(&sincos::rust_kernel());
    }
    for f in funcs {
        let args: Vec<String> = f
            .inputs
            .iter()
            .map(|i| match i {
                Input::Params => format!("params: &[f64; {np}]"),
                Input::Q => format!("q: &[f64; {}]", model.robot.config_len()),
                i => format!("{}: &[f64; {n}]", i.name()),
            })
            .collect();
        if f.output == crate::reduce::Output::Pc {
            s.push_str(&closed_id(model, &args));
            continue;
        }
        let one = if f.output.is_matrix() {
            format!("[[f64; {}]; {}]", f.cols, f.rows)
        } else {
            format!("[f64; {}]", f.rows)
        };
        let results = f.results();
        let ret = if results.len() == 1 {
            one
        } else {
            format!("({})", vec![one; results.len()].join(", "))
        };
        s.push_str(&format!(
            "\n/// {} ({}).\npub fn {}({}) -> {ret} {{\n",
            f.output.function_name().replace('_', " "),
            f.output.result_names().join(", "),
            f.output.function_name(),
            args.join(", ")
        ));
        s.push_str(&trig_lines(f));
        s.push_str(&SYNTAX.body_lines(f, "    ", "let ", ";"));
        let value = |range: std::ops::Range<usize>| -> String {
            let e: Vec<String> = range.map(|k| SYNTAX.entry(f, k)).collect();
            if f.output.is_matrix() {
                let rows: Vec<String> = e
                    .chunks(f.cols)
                    .map(|r| format!("[{}]", r.join(", ")))
                    .collect();
                format!("[{}]", rows.join(", "))
            } else {
                format!("[{}]", e.join(", "))
            }
        };
        let values: Vec<String> = results.into_iter().map(|(_, r)| value(r)).collect();
        if values.len() == 1 {
            s.push_str(&format!("    {}\n}}\n", values[0]));
        } else {
            s.push_str(&format!("    ({})\n}}\n", values.join(", ")));
        }
    }
    s
}
