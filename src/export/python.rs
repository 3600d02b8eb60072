//! Python: plain (lists, `math`) or NumPy (arrays, `np.sin`; matrices as (n, n) arrays).

use super::emit::{self, Func};
use super::header;
use super::syntax;
use super::syntax::Syntax;
use crate::model::Model;

const PLAIN: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    after_index: "",
    num: syntax::num,
    sin: |a| format!("math.sin({a})"),
    cos: |a| format!("math.cos({a})"),
    sign: |a| format!("float(({a}>0)-({a}<0))"),
};

const NUMPY: Syntax = Syntax {
    base: 0,
    open: '[',
    close: ']',
    after_index: "",
    num: syntax::num,
    sin: |a| format!("np.sin({a})"),
    cos: |a| format!("np.cos({a})"),
    sign: |a| format!("np.sign({a})"),
};

/// The closed-chain inverse dynamics (see `c::closed_id`), returning (P, sigma).
fn closed_id(model: &Model, args: &[&str], numpy: bool) -> String {
    let c = emit::ClosedId::of(model);
    let p = c.p();
    let mut s = format!(
        "\n\ndef closed_inverse_dynamics({}):\n    \"\"\"Closed-chain inverse dynamics: (P, sigma), P zero at the passive joints.\"\"\"\n",
        args.join(", ")
    );
    s += &format!("    passive = [{}]\n", c.passive_list(0));
    s += &format!("    P = inverse_dynamics(q, dq, ddq{p})\n    J = closure_jacobian(q{p})\n");
    if numpy {
        s += "    sigma = np.linalg.solve(J[:, passive].T, P[passive])\n    P = P - J.T @ sigma\n    P[passive] = 0.0\n    return P, sigma\n";
        return s;
    }
    s += "    m = len(passive)\n    A = [[J[k][p] for k in range(m)] for p in passive]\n    b = [P[p] for p in passive]\n";
    s += "    for k in range(m):\n        piv = max(range(k, m), key=lambda i: abs(A[i][k]))\n        A[k], A[piv] = A[piv], A[k]\n        b[k], b[piv] = b[piv], b[k]\n        for i in range(k + 1, m):\n            f = A[i][k] / A[k][k]\n            for j in range(k, m):\n                A[i][j] -= f * A[k][j]\n            b[i] -= f * b[k]\n";
    s += "    sigma = [0.0] * m\n    for k in reversed(range(m)):\n        t = b[k] - sum(A[k][j] * sigma[j] for j in range(k + 1, m))\n        sigma[k] = t / A[k][k]\n";
    s += "    P = [P[i] - sum(J[k][i] * sigma[k] for k in range(m)) for i in range(len(P))]\n    for p in passive:\n        P[p] = 0.0\n    return P, sigma\n";
    s
}

pub fn module(model: &Model, funcs: &[Func], numpy: bool) -> String {
    let n = model.dof();
    let syn = if numpy { &NUMPY } else { &PLAIN };
    let what = if numpy {
        "Python (NumPy) module"
    } else {
        "Python module"
    };
    let mut s = syntax::line_comment(&header::header(model, funcs, what, None), "#");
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
        if f.output == crate::reduce::Output::Pc {
            s.push_str(&closed_id(model, &args, numpy));
            continue;
        }
        s.push_str(&format!(
            "\n\ndef {}({}):\n",
            f.output.function_name(),
            args.join(", ")
        ));
        s.push_str(&syn.lines(f, "    ", "", ""));
        let values: Vec<String> = f
            .results()
            .into_iter()
            .map(|(_, range)| {
                let e: Vec<String> = range.map(|k| syn.entry(f, k)).collect();
                let body = if f.output.is_matrix() {
                    let rows: Vec<String> = e
                        .chunks(f.cols)
                        .map(|r| format!("[{}]", r.join(", ")))
                        .collect();
                    format!("[{}]", rows.join(", "))
                } else {
                    format!("[{}]", e.join(", "))
                };
                if numpy {
                    format!("np.array({body}, dtype=float)")
                } else {
                    body
                }
            })
            .collect();
        s.push_str(&format!("    return {}\n", values.join(", ")));
    }
    s
}
