//! JavaScript (ES module) and TypeScript: functions over arrays; matrices as arrays of rows.

use super::emit::{self, Func};
use super::header;
use super::syntax;
use super::syntax::Syntax;
use crate::model::Model;

pub const SYNTAX: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    after_index: "",
    num: syntax::num,
    sin: |a| format!("Math.sin({a})"),
    cos: |a| format!("Math.cos({a})"),
    sign: |a| format!("Math.sign({a})"),
};

/// TypeScript: the JavaScript syntax with every index checked (`q[0]!`), for `noUncheckedIndexedAccess`.
pub const TS_SYNTAX: Syntax = Syntax {
    after_index: "!",
    ..SYNTAX
};

/// The closed-chain inverse dynamics (see `c::closed_id`), returning `{ P, sigma }`.
fn closed_id(model: &Model, args: &[String], typed: bool) -> String {
    let c = emit::ClosedId::of(model);
    let (n, m, p) = (c.n, c.m, c.p());
    let (ret, mat) = if typed {
        (": { P: number[]; sigma: number[] }", ": number[][]")
    } else {
        ("", "")
    };
    let mut s = format!("\n// Closed-chain inverse dynamics: P (zero at the passive joints) and sigma.\nexport function closed_inverse_dynamics({}){ret} {{\n", args.join(", "));
    s += &format!("  const PASSIVE = [{}];\n", c.passive_list(0));
    s += &format!(
        "  const P = inverse_dynamics(q, dq, ddq{p});\n  const J{mat} = closure_jacobian(q{p});\n"
    );
    if typed {
        s += &closed_solve_ts(n, m);
        return s;
    }
    s += "  const A = PASSIVE.map((pi) => J.map((row) => row[pi]));\n  const b = PASSIVE.map((pi) => P[pi]);\n";
    s += &format!("  for (let k = 0; k < {m}; k++) {{\n    let piv = k;\n    for (let i = k + 1; i < {m}; i++) if (Math.abs(A[i][k]) > Math.abs(A[piv][k])) piv = i;\n    [A[k], A[piv]] = [A[piv], A[k]];\n    [b[k], b[piv]] = [b[piv], b[k]];\n    for (let i = k + 1; i < {m}; i++) {{\n      const f = A[i][k] / A[k][k];\n      for (let j = k; j < {m}; j++) A[i][j] -= f * A[k][j];\n      b[i] -= f * b[k];\n    }}\n  }}\n");
    s += &format!("  const sigma = new Array({m}).fill(0);\n  for (let k = {m} - 1; k >= 0; k--) {{\n    let t = b[k];\n    for (let j = k + 1; j < {m}; j++) t -= A[k][j] * sigma[j];\n    sigma[k] = t / A[k][k];\n  }}\n");
    s += &format!("  for (let i = 0; i < {n}; i++) for (let k = 0; k < {m}; k++) P[i] -= J[k][i] * sigma[k];\n  for (const pi of PASSIVE) P[pi] = 0;\n  return {{ P, sigma }};\n}}\n");
    s
}

/// The TypeScript of the same elimination, every index checked.
fn closed_solve_ts(n: usize, m: usize) -> String {
    let mut s = String::from("  const A = PASSIVE.map((pi) => J.map((row) => row[pi]!));\n  const b = PASSIVE.map((pi) => P[pi]!);\n");
    s += &format!("  for (let k = 0; k < {m}; k++) {{\n    let piv = k;\n    for (let i = k + 1; i < {m}; i++) if (Math.abs(A[i]![k]!) > Math.abs(A[piv]![k]!)) piv = i;\n    [A[k], A[piv]] = [A[piv]!, A[k]!];\n    [b[k], b[piv]] = [b[piv]!, b[k]!];\n    const Ak = A[k]!;\n    for (let i = k + 1; i < {m}; i++) {{\n      const Ai = A[i]!;\n      const f = Ai[k]! / Ak[k]!;\n      for (let j = k; j < {m}; j++) Ai[j]! -= f * Ak[j]!;\n      b[i]! -= f * b[k]!;\n    }}\n  }}\n");
    s += &format!("  const sigma: number[] = new Array({m}).fill(0);\n  for (let k = {m} - 1; k >= 0; k--) {{\n    const Ak = A[k]!;\n    let t = b[k]!;\n    for (let j = k + 1; j < {m}; j++) t -= Ak[j]! * sigma[j]!;\n    sigma[k] = t / Ak[k]!;\n  }}\n");
    s += &format!("  for (let i = 0; i < {n}; i++) for (let k = 0; k < {m}; k++) P[i]! -= J[k]![i]! * sigma[k]!;\n  for (const pi of PASSIVE) P[pi] = 0;\n  return {{ P, sigma }};\n}}\n");
    s
}

pub fn module(model: &Model, funcs: &[Func], typed: bool) -> String {
    let n = model.dof();
    let what = if typed {
        "TypeScript module"
    } else {
        "JavaScript module"
    };
    let mut s = syntax::line_comment(&header::header(model, funcs, what, None), "//");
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
        if f.output == crate::reduce::Output::Pc {
            s.push_str(&closed_id(model, &args, typed));
            continue;
        }
        let one = if f.output.is_matrix() {
            "number[][]"
        } else {
            "number[]"
        };
        let results = f.results();
        let ret = match (typed, results.len()) {
            (false, _) => String::new(),
            (true, 1) => format!(": {one}"),
            (true, _) => {
                let fields: Vec<String> =
                    results.iter().map(|r| format!("{}: {one}", r.0)).collect();
                format!(": {{ {} }}", fields.join("; "))
            }
        };
        s.push_str(&format!(
            "\nexport function {}({}){ret} {{\n",
            f.output.function_name(),
            args.join(", ")
        ));
        let syntax = if typed { &TS_SYNTAX } else { &SYNTAX };
        s.push_str(&syntax.lines(f, "  ", "const ", ";"));
        let value = |range: std::ops::Range<usize>| -> String {
            let e: Vec<String> = range.map(|k| syntax.entry(f, k)).collect();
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
        if results.len() == 1 {
            s.push_str(&format!("  return {};\n}}\n", value(0..f.entries.len())));
        } else {
            let fields: Vec<String> = results
                .into_iter()
                .map(|(name, range)| format!("{name}: {}", value(range)))
                .collect();
            s.push_str(&format!("  return {{ {} }};\n}}\n", fields.join(", ")));
        }
    }
    s
}
