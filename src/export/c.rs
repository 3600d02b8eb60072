//! C99: a header (`<prefix>_dynamics.h`) and a source file that includes it. Matrices are row-major
//! `double H[N*N]`; in symbolic mode `const double params[NP]` is the last input.

use super::emit::{self, func_name, result_name, Func, Input, Syntax};
use super::names;
use crate::model::Model;

pub const SYNTAX: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    num: emit::num,
    sin: |a| format!("sin({a})"),
    cos: |a| format!("cos({a})"),
};

fn block_comment(lines: &[String]) -> String {
    let mut s = String::from("/*\n");
    for l in lines {
        s.push_str(&format!(" * {l}\n"));
    }
    s.push_str(" */\n");
    s
}

fn signature(model: &Model, prefix: &str, f: &Func) -> String {
    let n = model.dof();
    let np = model.symbols.param_names.len();
    let mut args: Vec<String> = f
        .inputs
        .iter()
        .map(|i| match i {
            Input::Params => format!("const double params[{np}]"),
            i => format!("const double {}[{n}]", i.name()),
        })
        .collect();
    args.push(format!(
        "double {}[{}]",
        result_name(f.output),
        emit::entries(f.output, n)
    ));
    format!("void {prefix}_{}({})", func_name(f.output), args.join(", "))
}

/// The header file name for a robot: `<prefix>_dynamics.h`.
pub fn header_name(model: &Model) -> String {
    format!("{}_dynamics.h", names::prefix(&model.robot.name))
}

pub fn header(model: &Model, funcs: &[Func]) -> String {
    let prefix = names::prefix(&model.robot.name);
    let guard = format!("{}_DYNAMICS_H", prefix.to_ascii_uppercase());
    let mut s = block_comment(&emit::header(model, funcs, "C header"));
    s.push_str(&format!("#ifndef {guard}\n#define {guard}\n\n"));
    s.push_str(&format!(
        "#define {}_DOF {}\n",
        prefix.to_ascii_uppercase(),
        model.dof()
    ));
    if !model.symbols.param_names.is_empty() {
        s.push_str(&format!(
            "#define {}_NPARAMS {}\n",
            prefix.to_ascii_uppercase(),
            model.symbols.param_names.len()
        ));
    }
    s.push_str("\n#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
    for f in funcs {
        s.push_str(&format!("{};\n", signature(model, &prefix, f)));
    }
    s.push_str("\n#ifdef __cplusplus\n}\n#endif\n\n");
    s.push_str(&format!("#endif /* {guard} */\n"));
    s
}

pub fn source(model: &Model, funcs: &[Func]) -> String {
    let prefix = names::prefix(&model.robot.name);
    let mut s = block_comment(&emit::header(model, funcs, "C source"));
    s.push_str(&format!(
        "#include <math.h>\n#include \"{}\"\n",
        header_name(model)
    ));
    for f in funcs {
        s.push_str(&format!("\n{}\n{{\n", signature(model, &prefix, f)));
        s.push_str(&SYNTAX.lines(f, "    ", "const double ", ";"));
        let r = result_name(f.output);
        for k in 0..f.entries.len() {
            s.push_str(&format!("    {r}[{k}] = {};\n", SYNTAX.entry(f, k)));
        }
        s.push_str("}\n");
    }
    s
}
