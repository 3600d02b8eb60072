//! Python: plain (lists, `math`) or NumPy (arrays, `np.sin`; matrices as (n, n) arrays).

use super::emit::{self, func_name, Func, Syntax};
use crate::model::Model;

const PLAIN: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    num: emit::num,
    sin: |a| format!("math.sin({a})"),
    cos: |a| format!("math.cos({a})"),
};

const NUMPY: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    num: emit::num,
    sin: |a| format!("np.sin({a})"),
    cos: |a| format!("np.cos({a})"),
};

pub fn module(model: &Model, funcs: &[Func], numpy: bool) -> String {
    let n = model.dof();
    let syn = if numpy { &NUMPY } else { &PLAIN };
    let what = if numpy {
        "Python (NumPy) module"
    } else {
        "Python module"
    };
    let mut s = emit::line_comment(&emit::header(model, funcs, what), "#");
    s.push_str(if numpy {
        "\nimport numpy as np\n"
    } else {
        "\nimport math\n"
    });
    s.push_str(&format!("\nDOF = {n}\n"));
    if !model.symbols.param_names.is_empty() {
        s.push_str(&format!("NPARAMS = {}\n", model.symbols.param_names.len()));
    }
    for f in funcs {
        let args: Vec<&str> = f.inputs.iter().map(|i| i.name()).collect();
        s.push_str(&format!(
            "\n\ndef {}({}):\n",
            func_name(f.output),
            args.join(", ")
        ));
        s.push_str(&syn.lines(f, "    ", "", ""));
        let e: Vec<String> = (0..f.entries.len()).map(|k| syn.entry(f, k)).collect();
        let body = if f.output.is_matrix() {
            let rows: Vec<String> = e.chunks(n).map(|r| format!("[{}]", r.join(", "))).collect();
            format!("[{}]", rows.join(", "))
        } else {
            format!("[{}]", e.join(", "))
        };
        if numpy {
            s.push_str(&format!("    return np.array({body}, dtype=float)\n"));
        } else {
            s.push_str(&format!("    return {body}\n"));
        }
    }
    s
}
