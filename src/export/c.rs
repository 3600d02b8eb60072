//! C99: a header (`<prefix>_dynamics.h`) and a source file that includes it. Matrices are row-major
//! `double H[N*N]`; in symbolic mode `const double params[NP]` is the last input.

use super::emit::{self, Func, Input};
use super::header;
use super::names;
use super::order;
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
    sin: |a| format!("sin({a})"),
    cos: |a| format!("cos({a})"),
    sign: |a| format!("(double)(({a}>0)-({a}<0))"),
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
            Input::Q => format!("const double q[{}]", model.robot.config_len()),
            i => format!("const double {}[{n}]", i.name()),
        })
        .collect();
    for name in f.output.result_names() {
        args.push(format!("double {name}[{}]", f.rows * f.cols));
    }
    if f.output == crate::reduce::Output::Pc {
        args.push(format!("double sigma[{}]", emit::closure_rows(model)));
    }
    format!(
        "void {prefix}_{}({})",
        f.output.function_name(),
        args.join(", ")
    )
}

/// A function's statements and result stores: in the graph's order with the stores last, or, for a large
/// function, in the order that keeps few values live with each store right after its value (`order`). Not
/// where a result has an input's length: a caller may pass one array as both (in place), which only stores
/// after the last read keep right.
fn body(model: &Model, f: &Func, out: &mut String) {
    let results = f.results();
    let store = |out: &mut String, f: &Func, k: usize| {
        let (r, range) = results
            .iter()
            .find(|(_, range)| range.contains(&k))
            .expect("every entry is in a result");
        out.push_str("    ");
        out.push_str(r);
        out.push('[');
        syntax::push_decimal(out, k - range.start);
        out.push_str("] = ");
        SYNTAX.push_operand(out, f, &f.entries[k]);
        out.push_str(";\n");
    };
    let n = model.dof();
    let lengths: Vec<usize> = f
        .inputs
        .iter()
        .map(|i| match i {
            Input::Params => model.symbols.param_names.len(),
            Input::Q => model.robot.config_len(),
            _ => n,
        })
        .collect();
    let in_place = lengths.contains(&(f.rows * f.cols));
    let Some(o) = (!in_place).then(|| order::ordered(f)).flatten() else {
        SYNTAX.push_body_lines(out, f, "    ", "const double ", ";", |_, _| {});
        for k in 0..f.entries.len() {
            store(out, f, k);
        }
        return;
    };
    let g = &o.func;
    SYNTAX.push_body_lines(out, g, "    ", "const double ", ";", |out, k| {
        for &e in &o.stored_after[k] {
            store(out, g, e);
        }
    });
    for &e in &o.stored_last {
        store(out, g, e);
    }
}

/// The header file name for a robot: `<prefix>_dynamics.h`.
pub fn header_name(model: &Model) -> String {
    format!("{}_dynamics.h", names::prefix(&model.robot.name))
}

pub fn header(model: &Model, funcs: &[Func]) -> String {
    let prefix = names::prefix(&model.robot.name);
    let guard = format!("{}_DYNAMICS_H", prefix.to_ascii_uppercase());
    let mut s = block_comment(&header::header(
        model,
        funcs,
        "C header",
        Some(&format!("{prefix}_trig")),
    ));
    s.push_str(&format!("#ifndef {guard}\n#define {guard}\n\n"));
    s.push_str(&format!(
        "#define {}_DOF {}\n",
        prefix.to_ascii_uppercase(),
        model.dof()
    ));
    if model.robot.floating.is_some() {
        s.push_str(&format!(
            "#define {}_NQ {}\n",
            prefix.to_ascii_uppercase(),
            model.robot.config_len()
        ));
    }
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

/// The closed-chain inverse dynamics: the tree's inverse dynamics and constraint Jacobian, then
/// J_p^T sigma = tau_p by Gaussian elimination with partial pivoting, P = tau - J^T sigma (0 at passive joints).
fn closed_id(model: &Model, prefix: &str, f: &Func) -> String {
    let c = emit::ClosedId::of(model);
    let (n, m, p) = (c.n, c.m, c.p());
    let mut s = format!("\n{}\n{{\n", signature(model, prefix, f));
    s += &format!(
        "    static const int passive[{m}] = {{{}}};\n",
        c.passive_list(0)
    );
    s += &format!(
        "    double J[{}], A[{m}][{m}], b[{m}];\n    int i, j, k, r;\n",
        m * n
    );
    s += &format!("    {prefix}_inverse_dynamics(q, dq, ddq{p}, P);\n    {prefix}_closure_jacobian(q{p}, J);\n");
    s += &format!("    for (r = 0; r < {m}; r++) {{\n        for (k = 0; k < {m}; k++) A[r][k] = J[k * {n} + passive[r]];\n        b[r] = P[passive[r]];\n    }}\n");
    s += &format!("    for (k = 0; k < {m}; k++) {{\n        int piv = k;\n        for (i = k + 1; i < {m}; i++) if (fabs(A[i][k]) > fabs(A[piv][k])) piv = i;\n        for (j = 0; j < {m}; j++) {{ double t = A[k][j]; A[k][j] = A[piv][j]; A[piv][j] = t; }}\n        {{ double t = b[k]; b[k] = b[piv]; b[piv] = t; }}\n        for (i = k + 1; i < {m}; i++) {{\n            double f = A[i][k] / A[k][k];\n            for (j = k; j < {m}; j++) A[i][j] -= f * A[k][j];\n            b[i] -= f * b[k];\n        }}\n    }}\n");
    s += &format!("    for (k = {m} - 1; k >= 0; k--) {{\n        double t = b[k];\n        for (j = k + 1; j < {m}; j++) t -= A[k][j] * sigma[j];\n        sigma[k] = t / A[k][k];\n    }}\n");
    s += &format!("    for (i = 0; i < {n}; i++)\n        for (k = 0; k < {m}; k++) P[i] -= J[k * {n} + i] * sigma[k];\n    for (r = 0; r < {m}; r++) P[passive[r]] = 0.0;\n}}\n");
    s
}

/// The sines and cosines of a function: its evaluated angles through the kernel in one call, each value read
/// from the kernel's results (`const double s2 = sn[0];`).
fn trig_lines(prefix: &str, f: &Func) -> String {
    if f.angles.is_empty() {
        return String::new();
    }
    let l = sincos::lanes(f.angles.len());
    let mut args: Vec<String> = f.angles.iter().map(|a| SYNTAX.angle(a)).collect();
    args.resize(l, "0.0".into());
    let mut s = format!(
        "    const double ang[{l}] = {{{}}};\n    double sn[{l}], cs[{l}];\n    {prefix}_trig({l}, ang, sn, cs);\n",
        args.join(", ")
    );
    for t in &f.trig {
        let arr = if t.sin { "sn" } else { "cs" };
        s.push_str(&format!(
            "    const double {} = {arr}[{}];\n",
            t.name, t.angle
        ));
    }
    s
}

pub fn source(model: &Model, funcs: &[Func]) -> String {
    let prefix = names::prefix(&model.robot.name);
    let mut s = block_comment(&header::header(
        model,
        funcs,
        "C source",
        Some(&format!("{prefix}_trig")),
    ));
    let lanes = funcs
        .iter()
        .map(|f| sincos::lanes(f.angles.len()))
        .max()
        .unwrap_or(0);
    s.push_str("#include <math.h>\n");
    if lanes > 0 {
        s.push_str("#include <stdint.h>\n#include <string.h>\n");
    }
    s.push_str(&format!("#include \"{}\"\n", header_name(model)));
    if lanes > 0 {
        s.push_str(&sincos::c_kernel(&prefix, lanes));
    }
    for f in funcs {
        if f.output == crate::reduce::Output::Pc {
            s.push_str(&closed_id(model, &prefix, f));
            continue;
        }
        s.push_str(&format!("\n{}\n{{\n", signature(model, &prefix, f)));
        // an input the body never reads, marked used (clean under -Wextra)
        for i in f.inputs.iter().filter(|i| !f.uses(**i)) {
            s.push_str(&format!("    (void){};\n", i.name()));
        }
        s.push_str(&trig_lines(&prefix, f));
        body(model, f, &mut s);
        s.push_str("}\n");
    }
    s
}
