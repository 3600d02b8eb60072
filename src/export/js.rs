//! JavaScript (ES module) and TypeScript: functions over arrays; matrices as arrays of rows.

use super::emit::{self, func_name, Func, Syntax};
use crate::model::Model;

pub const SYNTAX: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    num: emit::num,
    sin: |a| format!("Math.sin({a})"),
    cos: |a| format!("Math.cos({a})"),
};

pub fn module(model: &Model, funcs: &[Func], typed: bool) -> String {
    let n = model.dof();
    let what = if typed {
        "TypeScript module"
    } else {
        "JavaScript module"
    };
    let mut s = emit::line_comment(&emit::header(model, funcs, what), "//");
    let (num_t, arr_t) = if typed {
        (": number", ": ArrayLike<number>")
    } else {
        ("", "")
    };
    s.push_str(&format!("\nexport const DOF{num_t} = {n};\n"));
    if !model.symbols.param_names.is_empty() {
        s.push_str(&format!(
            "export const NPARAMS{num_t} = {};\n",
            model.symbols.param_names.len()
        ));
    }
    for f in funcs {
        let args: Vec<String> = f
            .inputs
            .iter()
            .map(|i| format!("{}{arr_t}", i.name()))
            .collect();
        let ret = match (typed, f.output.is_matrix()) {
            (false, _) => "",
            (true, true) => ": number[][]",
            (true, false) => ": number[]",
        };
        s.push_str(&format!(
            "\nexport function {}({}){ret} {{\n",
            func_name(f.output),
            args.join(", ")
        ));
        s.push_str(&SYNTAX.lines(f, "  ", "const ", ";"));
        let e: Vec<String> = (0..f.entries.len()).map(|k| SYNTAX.entry(f, k)).collect();
        if f.output.is_matrix() {
            let rows: Vec<String> = e.chunks(n).map(|r| format!("[{}]", r.join(", "))).collect();
            s.push_str(&format!("  return [{}];\n}}\n", rows.join(", ")));
        } else {
            s.push_str(&format!("  return [{}];\n}}\n", e.join(", ")));
        }
    }
    s
}
