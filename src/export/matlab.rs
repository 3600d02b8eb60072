//! MATLAB/Octave: one function file `<prefix>_dynamics.m` whose main function returns a struct of handles to
//! the local functions (`d = puma560_dynamics(); tau = d.inverse_dynamics(q, dq, ddq);`). Vectors are columns.

use super::emit::{self, Func};
use super::header;
use super::names;
use super::syntax;
use super::syntax::Syntax;
use crate::model::Model;

const SYNTAX: Syntax = Syntax {
    base: 1,
    open: '(',
    close: ')',
    after_index: "",
    num: syntax::num,
    sin: |a| format!("sin({a})"),
    cos: |a| format!("cos({a})"),
    sign: |a| format!("sign({a})"),
};

/// The file (and main function) name: `<prefix>_dynamics`.
pub fn function_name(model: &Model) -> String {
    format!("{}_dynamics", names::prefix(&model.robot.name))
}

pub fn file(model: &Model, funcs: &[Func]) -> String {
    let n = model.dof();
    let main = function_name(model);
    let mut s = format!("function d = {main}()\n");
    s.push_str(&syntax::line_comment(
        &header::header(model, funcs, "MATLAB/Octave function file", None),
        "%",
    ));
    s.push_str(&format!("  d = struct();\n  d.dof = {n};\n"));
    if !model.symbols.param_names.is_empty() {
        s.push_str(&format!(
            "  d.nparams = {};\n",
            model.symbols.param_names.len()
        ));
    }
    for f in funcs {
        let name = f.output.function_name();
        s.push_str(&format!("  d.{name} = @{name};\n"));
    }
    s.push_str("end\n");
    for f in funcs {
        let args: Vec<&str> = f.inputs.iter().map(|i| i.name()).collect();
        if f.output == crate::reduce::Output::Pc {
            let c = emit::ClosedId::of(model);
            let p = c.p();
            s.push_str(&format!(
                "\nfunction [P, sigma] = closed_inverse_dynamics({})\n  % Closed-chain inverse dynamics: P (zero at the passive joints) and sigma.\n  passive = [{}];\n  P = inverse_dynamics(q, dq, ddq{p});\n  J = closure_jacobian(q{p});\n  % singular where the loops lose a constraint: NaN, as the other languages' elimination gives (Octave's\n  % backslash would warn and return finite values)\n  A = J(:, passive).';\n  if rcond(A) < eps\n    sigma = NaN(numel(passive), 1);\n  else\n    sigma = A \\ P(passive);\n  end\n  P = P - J.' * sigma;\n  P(passive) = 0;\nend\n",
                args.join(", "),
                c.passive_list(1)
            ));
            continue;
        }
        let names = f.output.result_names();
        let lhs = if names.len() == 1 {
            names[0].to_string()
        } else {
            format!("[{}]", names.join(", "))
        };
        s.push_str(&format!(
            "\nfunction {lhs} = {}({})\n",
            f.output.function_name(),
            args.join(", ")
        ));
        s.push_str(&SYNTAX.lines(f, "  ", "", ";"));
        for (r, range) in f.results() {
            let first = range.start;
            if f.output.is_matrix() {
                s.push_str(&format!("  {r} = zeros({}, {});\n", f.rows, f.cols));
                for k in range {
                    s.push_str(&format!(
                        "  {r}({}, {}) = {};\n",
                        (k - first) / f.cols + 1,
                        (k - first) % f.cols + 1,
                        SYNTAX.entry(f, k)
                    ));
                }
            } else {
                s.push_str(&format!("  {r} = zeros({}, 1);\n", f.rows));
                for k in range {
                    s.push_str(&format!(
                        "  {r}({}) = {};\n",
                        k - first + 1,
                        SYNTAX.entry(f, k)
                    ));
                }
            }
        }
        s.push_str("end\n");
    }
    s
}
