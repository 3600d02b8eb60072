//! Rust: one module of free functions over fixed-size arrays (`[[f64; N]; N]` for matrices).

use super::emit::{self, func_name, result_name, Func, Input, Syntax};
use crate::model::Model;

pub const SYNTAX: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    num: emit::num,
    sin: |a| format!("f64::sin({a})"),
    cos: |a| format!("f64::cos({a})"),
};

pub fn module(model: &Model, funcs: &[Func]) -> String {
    let n = model.dof();
    let np = model.symbols.param_names.len();
    let mut s = emit::line_comment(&emit::header(model, funcs, "Rust module"), "//");
    s.push_str("#![allow(dead_code, unused_variables, unused_parens, clippy::all)]\n\n");
    s.push_str(&format!(
        "/// Number of degrees of freedom.\npub const DOF: usize = {n};\n"
    ));
    if np > 0 {
        s.push_str(&format!(
            "/// Number of parameters.\npub const NPARAMS: usize = {np};\n"
        ));
    }
    for f in funcs {
        let args: Vec<String> = f
            .inputs
            .iter()
            .map(|i| match i {
                Input::Params => format!("params: &[f64; {np}]"),
                i => format!("{}: &[f64; {n}]", i.name()),
            })
            .collect();
        let ret = if f.output.is_matrix() {
            format!("[[f64; {n}]; {n}]")
        } else {
            format!("[f64; {n}]")
        };
        s.push_str(&format!(
            "\n/// {} ({}).\npub fn {}({}) -> {ret} {{\n",
            func_name(f.output).replace('_', " "),
            result_name(f.output),
            func_name(f.output),
            args.join(", ")
        ));
        s.push_str(&SYNTAX.lines(f, "    ", "let ", ";"));
        let e: Vec<String> = (0..f.entries.len()).map(|k| SYNTAX.entry(f, k)).collect();
        if f.output.is_matrix() {
            let rows: Vec<String> = e.chunks(n).map(|r| format!("[{}]", r.join(", "))).collect();
            s.push_str(&format!("    [{}]\n}}\n", rows.join(", ")));
        } else {
            s.push_str(&format!("    [{}]\n}}\n", e.join(", ")));
        }
    }
    s
}
