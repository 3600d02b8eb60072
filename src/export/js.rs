//! JavaScript (ES module) and TypeScript: functions of array-likes of numbers returning `Float64Array`s, matrices
//! flat and row-major (the layout of the wasm API's `eval` and of the C), result fields in camelCase.

use super::emit::{self, Func, Operand};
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

/// The closed-chain inverse dynamics (see `c::closed_id`), returning `{ P, sigma }`; J is flat, row-major
/// (m x n), as every function returns it.
fn closed_id(model: &Model, args: &[String], typed: bool) -> String {
    let c = emit::ClosedId::of(model);
    let (n, m, p) = (c.n, c.m, c.p());
    let ret = if typed {
        ": { P: Float64Array; sigma: Float64Array }"
    } else {
        ""
    };
    let mut s = format!("\n// Closed-chain inverse dynamics: P (zero at the passive joints) and sigma.\nexport function closed_inverse_dynamics({}){ret} {{\n", args.join(", "));
    s += &format!("  const PASSIVE = [{}];\n", c.passive_list(0));
    s += &format!(
        "  const P = inverse_dynamics(q, dq, ddq{p});\n  const J = closure_jacobian(q{p});\n"
    );
    if typed {
        s += &closed_solve_ts(n, m);
        return s;
    }
    s += &format!("  const A = PASSIVE.map((pi) => Array.from({{ length: {m} }}, (_, k) => J[k * {n} + pi]));\n  const b = PASSIVE.map((pi) => P[pi]);\n");
    s += &format!("  for (let k = 0; k < {m}; k++) {{\n    let piv = k;\n    for (let i = k + 1; i < {m}; i++) if (Math.abs(A[i][k]) > Math.abs(A[piv][k])) piv = i;\n    [A[k], A[piv]] = [A[piv], A[k]];\n    [b[k], b[piv]] = [b[piv], b[k]];\n    for (let i = k + 1; i < {m}; i++) {{\n      const f = A[i][k] / A[k][k];\n      for (let j = k; j < {m}; j++) A[i][j] -= f * A[k][j];\n      b[i] -= f * b[k];\n    }}\n  }}\n");
    s += &format!("  const sigma = new Float64Array({m});\n  for (let k = {m} - 1; k >= 0; k--) {{\n    let t = b[k];\n    for (let j = k + 1; j < {m}; j++) t -= A[k][j] * sigma[j];\n    sigma[k] = t / A[k][k];\n  }}\n");
    s += &format!("  for (let i = 0; i < {n}; i++) for (let k = 0; k < {m}; k++) P[i] -= J[k * {n} + i] * sigma[k];\n  for (const pi of PASSIVE) P[pi] = 0;\n  return {{ P, sigma }};\n}}\n");
    s
}

/// The TypeScript of the same elimination, every index checked.
fn closed_solve_ts(n: usize, m: usize) -> String {
    let mut s = format!("  const A = PASSIVE.map((pi) => Array.from({{ length: {m} }}, (_, k) => J[k * {n} + pi]!));\n  const b = PASSIVE.map((pi) => P[pi]!);\n");
    s += &format!("  for (let k = 0; k < {m}; k++) {{\n    let piv = k;\n    for (let i = k + 1; i < {m}; i++) if (Math.abs(A[i]![k]!) > Math.abs(A[piv]![k]!)) piv = i;\n    [A[k], A[piv]] = [A[piv]!, A[k]!];\n    [b[k], b[piv]] = [b[piv]!, b[k]!];\n    const Ak = A[k]!;\n    for (let i = k + 1; i < {m}; i++) {{\n      const Ai = A[i]!;\n      const f = Ai[k]! / Ak[k]!;\n      for (let j = k; j < {m}; j++) Ai[j]! -= f * Ak[j]!;\n      b[i]! -= f * b[k]!;\n    }}\n  }}\n");
    s += &format!("  const sigma = new Float64Array({m});\n  for (let k = {m} - 1; k >= 0; k--) {{\n    const Ak = A[k]!;\n    let t = b[k]!;\n    for (let j = k + 1; j < {m}; j++) t -= Ak[j]! * sigma[j]!;\n    sigma[k] = t / Ak[k]!;\n  }}\n");
    s += &format!("  for (let i = 0; i < {n}; i++) for (let k = 0; k < {m}; k++) P[i]! -= J[k * {n} + i]! * sigma[k]!;\n  for (const pi of PASSIVE) P[pi] = 0;\n  return {{ P, sigma }};\n}}\n");
    s
}

/// What the functions return, for the header.
const RETURNS: &str = "Every function takes array-likes of numbers and returns Float64Arrays: a vector of length n, a \
                       matrix flat and row-major (entry (i, j) at [i*cols + j]); two results come as one object \
                       whose fields are the C function's output arguments ({ P, sigma }, { dtau_dq, dtau_ddq }).";

pub fn module(model: &Model, funcs: &[Func], typed: bool) -> String {
    let n = model.dof();
    let what = if typed {
        "TypeScript module"
    } else {
        "JavaScript module"
    };
    let mut lines = header::header(model, funcs, what, None);
    let last = lines.len().saturating_sub(1);
    lines.insert(last, RETURNS.into());
    let mut s = syntax::line_comment(&lines, "//");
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
        let results = f.results();
        let ret = match (typed, results.len()) {
            (false, _) => String::new(),
            (true, 1) => ": Float64Array".into(),
            (true, _) => {
                let fields: Vec<String> = results
                    .iter()
                    .map(|r| format!("{}: Float64Array", r.0))
                    .collect();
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
        // each result filled entry by entry (a new Float64Array is zeros: constant zeros are not written)
        let single = results.len() == 1;
        for (k, (_, range)) in results.iter().enumerate() {
            let r = if single {
                "r".to_string()
            } else {
                format!("r{k}")
            };
            s.push_str(&format!(
                "  const {r} = new Float64Array({});\n",
                range.len()
            ));
            for (i, x) in range.clone().enumerate() {
                if f.entries[x] == Operand::Const(0.0) {
                    continue;
                }
                s.push_str(&format!("  {r}[{i}] = {};\n", syntax.entry(f, x)));
            }
        }
        if single {
            s.push_str("  return r;\n}\n");
        } else {
            let fields: Vec<String> = results
                .iter()
                .enumerate()
                .map(|(k, (name, _))| format!("{name}: r{k}"))
                .collect();
            s.push_str(&format!("  return {{ {} }};\n}}\n", fields.join(", ")));
        }
    }
    s
}
