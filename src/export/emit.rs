//! The shared emitter: each output's chosen graph as a language-neutral function (trig lines, one statement per
//! operation node, output entries), and the header text every target writes in its own comment syntax.
//!
//! Counting: every statement is one operation node, so the binary operators of the emitted body are exactly
//! the graph's `mul`/`add` counts; a compound angle `q[1] + q[2]` inside `sin(...)` costs its adds (and a
//! non-unit coefficient its mul), as the counting rule of DESIGN.md says; negation is a free unary minus.

use super::names::comment_text;
use crate::expr::Var;
use crate::graph::{Node, NodeId};
use crate::model::Model;
use crate::reduce::{Choice, Output, OutputCode};
use crate::rules::cost::OpCounts;

/// One operand of a statement.
#[derive(Clone, Debug, PartialEq)]
pub enum Operand {
    Const(f64),
    Q(usize),
    Dq(usize),
    Ddq(usize),
    Param(usize),
    /// A sine or cosine evaluated at the top (index into `Func::trig`).
    Trig(usize),
    /// A sine or cosine formed by the sum formulas, or one of their products (index into `Func::formed`).
    Formed(usize),
    /// An intermediate (index into `Func::stmts`).
    Tmp(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    Add,
    Sub,
    Mul,
}

#[derive(Clone, Debug)]
pub enum Stmt {
    Bin(Op, Operand, Operand),
    Neg(Operand),
}

/// An angle `sum coef * q[dof] + offset` whose sine and cosine are evaluated (not formed).
#[derive(Clone, Debug)]
pub struct EvalAngle {
    pub terms: Vec<(usize, f64)>,
    pub offset: f64,
    /// Name of the argument when it is written once for both functions (`ang3`).
    pub arg_name: String,
}

impl EvalAngle {
    /// A bare `q[i]`: nothing to compute for the argument.
    pub fn is_joint(&self) -> bool {
        self.offset == 0.0 && self.terms.len() == 1 && self.terms[0].1 == 1.0
    }
}

/// An evaluated `sin` or `cos` of angle `angle` (index into `Func::angles`), named `s23`/`c23` (unit
/// coefficients) or `s_a7`.
#[derive(Clone, Debug)]
pub struct TrigLine {
    pub name: String,
    pub sin: bool,
    pub angle: usize,
}

/// One line of the sum formulas: a product (`t4`) or a formed sine or cosine (`s23`, `c_a8`).
#[derive(Clone, Debug)]
pub struct FormLine {
    pub name: String,
    pub stmt: Stmt,
}

/// An input array of a function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    Q,
    Dq,
    Ddq,
    Params,
}

impl Input {
    pub fn name(self) -> &'static str {
        match self {
            Input::Q => "q",
            Input::Dq => "dq",
            Input::Ddq => "ddq",
            Input::Params => "params",
        }
    }
}

/// One output function, ready for any language.
#[derive(Clone, Debug)]
pub struct Func {
    pub output: Output,
    pub inputs: Vec<Input>,
    /// Angles evaluated, their sines and cosines, and the sum formulas forming the compound ones.
    pub angles: Vec<EvalAngle>,
    pub trig: Vec<TrigLine>,
    pub formed: Vec<FormLine>,
    pub stmts: Vec<Stmt>,
    /// Entry k (vector index, or row-major matrix index) and its value.
    pub entries: Vec<Operand>,
    pub counts: OpCounts,
    pub chosen: Choice,
    /// The other forms and their costs (both pure forms when the mixed one is chosen).
    pub alternatives: Vec<(Choice, OpCounts)>,
    /// The entries (row-major indices) a mixed form takes from the closed form.
    pub closed_entries: Vec<usize>,
    /// The model's recursion in base parameters (`OutputCode::in_base_parameters`) is what it computes.
    pub in_base_parameters: bool,
    /// Shape of the result (a vector is `(len, 1)`); matrices are row-major.
    pub rows: usize,
    pub cols: usize,
}

/// Function name (without prefix) of an output.
pub fn func_name(o: Output) -> &'static str {
    match o {
        Output::P => "inverse_dynamics",
        Output::H => "inertia_matrix",
        Output::HG => "gravity",
        Output::N => "coriolis",
        Output::C => "christoffel",
        Output::Nle => "nonlinear_effects",
        Output::B => "closure_matrix",
        Output::Phi => "closure_residual",
        Output::J => "closure_jacobian",
        Output::Pc => "closed_inverse_dynamics",
        Output::Y => "regressor",
        Output::Yb => "base_regressor",
        Output::Theta => "internal_parameters",
    }
}

/// Name of the result of an output function.
pub fn result_name(o: Output) -> &'static str {
    match o {
        Output::P => "tau",
        Output::H => "H",
        Output::HG => "hG",
        Output::N => "n",
        Output::C => "C",
        Output::Nle => "h",
        Output::B => "B",
        Output::Phi => "phi",
        Output::J => "J",
        Output::Pc => "P",
        Output::Y => "Y",
        Output::Yb => "Yb",
        Output::Theta => "theta",
    }
}

/// (rows, columns) of an output's result for a model with n DOF and m constraint rows.
pub fn shape(o: Output, n: usize, m: usize) -> (usize, usize) {
    match o {
        Output::H | Output::C => (n, n),
        Output::B => (n, m),
        Output::J => (m, n),
        Output::Phi => (m, 1),
        _ => (n, 1),
    }
}

/// `s23` (unit coefficients), else `s_<tag>` (`tag`: the angle's number in the model, or `f3` for an
/// angle only the sum formulas use).
fn trig_name(terms: &[(u16, f64)], offset: f64, sin: bool, tag: &str, dof: usize) -> String {
    let c = if sin { 's' } else { 'c' };
    if offset == 0.0 && terms.iter().all(|t| t.1 == 1.0) {
        let sep = if dof > 9 { "_" } else { "" };
        let d: Vec<String> = terms.iter().map(|t| (t.0 + 1).to_string()).collect();
        format!("{c}{}", d.join(sep))
    } else {
        format!("{c}_{tag}")
    }
}

/// The evaluated angles, their sines and cosines and the sum formulas of a function, from the plan of its
/// trigonometric variables `vars` (in graph order); returns the operand of each variable.
fn trig_part(
    model: &Model,
    vars: &[crate::expr::VarId],
) -> (Vec<EvalAngle>, Vec<TrigLine>, Vec<FormLine>, Vec<Operand>) {
    use crate::graph::trig_plan::{Step, Val};
    let n = model.dof();
    let plan = crate::graph::trig_plan::plan(&model.symbols, vars);
    // names of the model's own angles: by their number in the symbol table
    let mut tags: Vec<(crate::expr::Angle, String)> = Vec::new();
    for &v in vars {
        if let Some((a, _)) = model.symbols.trig_of(v) {
            tags.push((model.symbols.angle(a).clone(), format!("a{a}")));
        }
    }
    let mut extra = 0usize;
    let mut tag = |a: &crate::expr::Angle| -> String {
        if let Some(t) = tags.iter().find(|t| t.0 == *a) {
            return t.1.clone();
        }
        let t = format!("f{extra}");
        extra += 1;
        tags.push((a.clone(), t.clone()));
        t
    };
    let mut angles = Vec::new();
    let mut trig = Vec::new();
    let mut eval_op: Vec<[Option<Operand>; 2]> = Vec::new();
    for (k, e) in plan.evaluated.iter().enumerate() {
        let t = tag(&e.angle);
        angles.push(EvalAngle {
            terms: e
                .angle
                .terms
                .iter()
                .map(|&(d, c)| (d as usize, c))
                .collect(),
            offset: e.angle.offset,
            arg_name: format!("ang{k}"),
        });
        let mut ops = [None, None];
        for (i, sin) in [(0, true), (1, false)] {
            if (sin && e.sin) || (!sin && e.cos) {
                trig.push(TrigLine {
                    name: trig_name(&e.angle.terms, e.angle.offset, sin, &t, n),
                    sin,
                    angle: k,
                });
                ops[i] = Some(Operand::Trig(trig.len() - 1));
            }
        }
        eval_op.push(ops);
    }
    let mut formed: Vec<FormLine> = Vec::new();
    let op = |v: &Val, eval_op: &[[Option<Operand>; 2]]| -> Operand {
        match *v {
            Val::Sin(k) => eval_op[k][0].clone().expect("planned sine"),
            Val::Cos(k) => eval_op[k][1].clone().expect("planned cosine"),
            Val::Step(k) => Operand::Formed(k),
        }
    };
    let mut products = 0usize;
    for (k, st) in plan.steps.iter().enumerate() {
        let stmt = match st {
            Step::Mul(a, b) => Stmt::Bin(Op::Mul, op(a, &eval_op), op(b, &eval_op)),
            Step::Add(a, b) => Stmt::Bin(Op::Add, op(a, &eval_op), op(b, &eval_op)),
            Step::Sub(a, b) => Stmt::Bin(Op::Sub, op(a, &eval_op), op(b, &eval_op)),
            Step::Neg(a) => Stmt::Neg(op(a, &eval_op)),
        };
        let name = match &plan.labels[k] {
            Some((a, sin)) => trig_name(&a.terms, a.offset, *sin, &tag(a), n),
            None => {
                products += 1;
                format!("t{}", products - 1)
            }
        };
        formed.push(FormLine { name, stmt });
    }
    let ops = plan.values.iter().map(|v| op(v, &eval_op)).collect();
    (angles, trig, formed, ops)
}

/// The function of one output in its chosen form: only the nodes reachable from the entries it must compute
/// (the upper triangle of H; the lower triangle repeats those values), in graph order.
pub fn build(model: &Model, code: &OutputCode) -> Func {
    let n = model.dof();
    let out = code.output;
    let g = &code.graph;
    let needed: Vec<NodeId> = (0..code.nodes.len())
        .filter(|&x| out != Output::H || x / n <= x % n)
        .map(|x| code.nodes[x])
        .collect();
    let seen = g.reachable(&needed);
    let mut map: Vec<Option<Operand>> = vec![None; g.nodes.len()];
    // the sines and cosines first, as the plan computes them (the one `Graph::counts` counts)
    let trig_vars: Vec<crate::expr::VarId> = g
        .nodes
        .iter()
        .enumerate()
        .filter_map(|(i, node)| match node {
            Node::Var(v) if seen[i] && model.symbols.trig_of(*v).is_some() => Some(*v),
            _ => None,
        })
        .collect();
    let (angles, trig, formed, trig_ops) = trig_part(model, &trig_vars);
    let mut next_trig = trig_ops.into_iter();
    let mut stmts = Vec::new();
    for (i, node) in g.nodes.iter().enumerate() {
        if !seen[i] {
            continue;
        }
        let m =
            |x: &NodeId, map: &[Option<Operand>]| map[*x as usize].clone().expect("topological");
        let op = match node {
            Node::Const(c) => Operand::Const(*c),
            Node::Var(v) => match *model.symbols.var(*v) {
                Var::Q(d) => Operand::Q(d as usize),
                Var::Dq(d) => Operand::Dq(d as usize),
                Var::Ddq(d) => Operand::Ddq(d as usize),
                Var::Param(p) => Operand::Param(p as usize),
                Var::Sin(_) | Var::Cos(_) => next_trig.next().expect("planned"),
            },
            Node::Add(a, b) => {
                stmts.push(Stmt::Bin(Op::Add, m(a, &map), m(b, &map)));
                Operand::Tmp(stmts.len() - 1)
            }
            Node::Sub(a, b) => {
                stmts.push(Stmt::Bin(Op::Sub, m(a, &map), m(b, &map)));
                Operand::Tmp(stmts.len() - 1)
            }
            Node::Mul(a, b) => {
                // constants first: 0.4318 * s2
                let (x, y) = (m(a, &map), m(b, &map));
                let (x, y) = if matches!(y, Operand::Const(_)) {
                    (y, x)
                } else {
                    (x, y)
                };
                stmts.push(Stmt::Bin(Op::Mul, x, y));
                Operand::Tmp(stmts.len() - 1)
            }
            Node::Neg(a) => {
                stmts.push(Stmt::Neg(m(a, &map)));
                Operand::Tmp(stmts.len() - 1)
            }
        };
        map[i] = Some(op);
    }
    let entries = (0..code.nodes.len())
        .map(|x| {
            let src = if out == Output::H && x / n > x % n {
                (x % n) * n + x / n
            } else {
                x
            };
            map[code.nodes[src] as usize]
                .clone()
                .expect("entry reachable")
        })
        .collect();
    let mut inputs = Vec::new();
    if out.uses_q() {
        inputs.push(Input::Q);
    }
    if out.uses_dq() {
        inputs.push(Input::Dq);
    }
    if out.uses_ddq() {
        inputs.push(Input::Ddq);
    }
    if !model.symbols.param_names.is_empty() {
        inputs.push(Input::Params);
    }
    let closed = code.closed.map(|c| (Choice::Closed, c));
    let recursive = code.recursive.map(|r| (Choice::Recursive, r));
    let (counts, alternatives, closed_entries) = match (code.chosen, &code.mixed) {
        (Choice::Closed, _) => (
            code.closed.unwrap_or_default(),
            Vec::from_iter(recursive),
            Vec::new(),
        ),
        (Choice::Mixed, Some((k, entries))) => (
            *k,
            closed.into_iter().chain(recursive).collect(),
            entries.clone(),
        ),
        _ => (
            code.recursive.unwrap_or_default(),
            Vec::from_iter(closed),
            Vec::new(),
        ),
    };
    let (rows, cols) = match out {
        Output::Y | Output::Yb => (n, code.nodes.len() / n.max(1)),
        Output::Theta => (code.nodes.len(), 1),
        _ => shape(out, n, closure_rows(model)),
    };
    Func {
        output: out,
        inputs,
        angles,
        trig,
        formed,
        stmts,
        entries,
        counts,
        chosen: code.chosen,
        alternatives,
        closed_entries,
        in_base_parameters: code.in_base_parameters && code.chosen != Choice::Closed,
        rows,
        cols,
    }
}

/// Constraint rows of a closed chain (0 for a tree).
pub fn closure_rows(model: &Model) -> usize {
    model.closure.as_ref().map_or(0, |c| c.rows.len())
}

/// Operation counts of an m x m solve by Gaussian elimination and back substitution (divisions as mul).
pub fn solve_counts(m: usize) -> OpCounts {
    let mut c = OpCounts::default();
    for k in 0..m {
        let rest = m - k - 1;
        // eliminate below the pivot: one division and (rest + 1) products and differences per row
        c.mul += rest * (rest + 2);
        c.add += rest * (rest + 1);
        // back substitution of row k
        c.mul += rest + 1;
        c.add += rest;
    }
    c
}

/// The closed-chain inverse dynamics: tau of the tree, J, the m x m solve J_p^T sigma = tau_p, P = tau - J^T sigma.
fn closed_id(model: &Model, p: &Func, j: &Func) -> Func {
    let (n, m) = (model.dof(), closure_rows(model));
    let solve = solve_counts(m);
    let counts = OpCounts {
        mul: p.counts.mul + j.counts.mul + solve.mul + n * m,
        add: p.counts.add + j.counts.add + solve.add + n * m,
        trig: p.counts.trig.max(j.counts.trig),
    };
    Func {
        output: Output::Pc,
        inputs: p.inputs.clone(),
        angles: Vec::new(),
        trig: Vec::new(),
        formed: Vec::new(),
        stmts: Vec::new(),
        entries: Vec::new(),
        counts,
        chosen: Choice::Recursive,
        alternatives: Vec::new(),
        closed_entries: Vec::new(),
        in_base_parameters: p.in_base_parameters,
        rows: n,
        cols: 1,
    }
}

/// The functions to emit, in the order of `outputs` (the closed-chain inverse dynamics brings the tree's
/// inverse dynamics and the constraint Jacobian it calls).
pub fn functions(model: &Model, outputs: &[Output]) -> Vec<Func> {
    let mut want: Vec<Output> = Vec::new();
    for &o in outputs {
        if o == Output::Pc {
            for dep in [Output::P, Output::J] {
                if !want.contains(&dep) && !outputs.contains(&dep) {
                    want.push(dep);
                }
            }
        }
        if !want.contains(&o) {
            want.push(o);
        }
    }
    let mut funcs: Vec<Func> = Vec::new();
    for o in want {
        if o == Output::Pc {
            let find = |x: Output, fs: &[Func]| fs.iter().position(|f| f.output == x);
            if let (Some(p), Some(j)) = (find(Output::P, &funcs), find(Output::J, &funcs)) {
                let f = closed_id(model, &funcs[p], &funcs[j]);
                funcs.push(f);
            }
            continue;
        }
        if let Some(c) = model.outputs.iter().find(|c| c.output == o) {
            funcs.push(build(model, c));
        }
    }
    funcs
}

/// Language syntax for the shared statement renderer.
pub struct Syntax {
    /// `q[0]` (0) or `q(1)` (1).
    pub base: usize,
    pub open: char,
    pub close: char,
    /// Number literal.
    pub num: fn(f64) -> String,
    /// `sin(x)` in this language, given the argument text.
    pub sin: fn(&str) -> String,
    pub cos: fn(&str) -> String,
}

impl Syntax {
    pub fn index(&self, array: &str, i: usize) -> String {
        format!("{array}{}{}{}", self.open, i + self.base, self.close)
    }

    pub fn operand(&self, f: &Func, o: &Operand) -> String {
        match o {
            Operand::Const(c) => {
                let s = (self.num)(*c);
                if *c < 0.0 {
                    format!("({s})")
                } else {
                    s
                }
            }
            Operand::Q(d) => self.index("q", *d),
            Operand::Dq(d) => self.index("dq", *d),
            Operand::Ddq(d) => self.index("ddq", *d),
            Operand::Param(p) => self.index("params", *p),
            Operand::Trig(t) => f.trig[*t].name.clone(),
            Operand::Formed(k) => f.formed[*k].name.clone(),
            Operand::Tmp(k) => format!("x{k}"),
        }
    }

    /// Right-hand side of statement k: `a + b`, `a * b`, `-a` (binary operators spaced, unary minus not).
    pub fn stmt(&self, f: &Func, s: &Stmt) -> String {
        match s {
            Stmt::Bin(op, a, b) => {
                let o = match op {
                    Op::Add => "+",
                    Op::Sub => "-",
                    Op::Mul => "*",
                };
                format!("{} {o} {}", self.operand(f, a), self.operand(f, b))
            }
            Stmt::Neg(a) => format!("-{}", self.operand(f, a)),
        }
    }

    /// The argument of an evaluated angle, `q[1] + q[2]` (spaced binary operators).
    pub fn angle(&self, t: &EvalAngle) -> String {
        let mut arg = String::new();
        for (k, &(d, c)) in t.terms.iter().enumerate() {
            let q = self.index("q", d);
            let a = c.abs();
            if k == 0 {
                if c < 0.0 {
                    arg.push('-');
                }
            } else {
                arg.push_str(if c < 0.0 { " - " } else { " + " });
            }
            if a == 1.0 {
                arg.push_str(&q);
            } else {
                arg.push_str(&format!("{} * {q}", (self.num)(a)));
            }
        }
        if t.offset != 0.0 {
            if t.terms.is_empty() {
                arg.push_str(&(self.num)(t.offset));
            } else {
                arg.push_str(if t.offset < 0.0 { " - " } else { " + " });
                arg.push_str(&(self.num)(t.offset.abs()));
            }
        }
        arg
    }
}

/// Shortest round-trip float literal valid in C, Rust, JS, Python and MATLAB (`0.4318`, `1.0`, `1e-5`).
pub fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        // the graph never holds these for a valid model; keep the code compilable anyway
        "0.0".into()
    }
}

/// Header lines (without comment markers): robot, DOF order, units, parameters, counts, version. URDF text is
/// passed through `comment_text`. `kernel`: the name of the sine-and-cosine kernel the code calls, if any
/// (else each sine and cosine is a library call).
pub fn header(model: &Model, funcs: &[Func], what: &str, kernel: Option<&str>) -> Vec<String> {
    let mut h = Vec::new();
    h.push(format!(
        "{what} generated by symdyn {} from the URDF robot {}",
        env!("CARGO_PKG_VERSION"),
        comment_text(&model.robot.name)
    ));
    h.push(format!(
        "{} DOF, {} parameters. Units SI: rad, m (positions), rad/s, m/s, rad/s^2, m/s^2; N, N*m (forces); kg, kg*m^2.",
        model.dof(),
        match (param_names(model).is_empty(), model.base.is_some()) {
            (true, false) => "numeric",
            (true, true) => "numeric base",
            (false, false) => "symbolic",
            (false, true) => "symbolic base",
        }
    ));
    h.push("DOF order (index: joint, kind):".into());
    for (i, d) in model.robot.dofs.iter().enumerate() {
        h.push(format!(
            "  q[{i}]: {} ({})",
            comment_text(&d.joint),
            match d.kind {
                crate::robot::JointKind::Revolute => "revolute, rad",
                crate::robot::JointKind::Prismatic => "prismatic, m",
            }
        ));
    }
    let params = param_names(model);
    if !params.is_empty() {
        h.push(format!("Parameter order (params[0..{}]):", params.len()));
        for line in params.chunks(10) {
            h.push(format!("  {}", line.join(" ")));
        }
    }
    let map_written = funcs.iter().any(|f| f.output == Output::Theta);
    h.extend(frames_lines(model, &params, map_written));
    if let Some(b) = &model.base {
        h.extend(base_lines(b, !params.is_empty()));
    }
    let in_base: Vec<&str> = funcs
        .iter()
        .filter(|f| f.in_base_parameters)
        .map(|f| func_name(f.output))
        .collect();
    if !in_base.is_empty() {
        // a numeric model's base parameters are constants; a symbolic one computes them from its parameters
        let how = if params.is_empty() {
            "the URDF's inertial parameters grouped into their identifiable combinations, the grouped ones zero"
        } else {
            "params' inertial parameters grouped into their identifiable combinations, computed first"
        };
        h.push(format!(
            "Computed through the base parameters ({how}; the same results): {}.",
            in_base.join(", ")
        ));
    }
    h.push("Operation counts (mul/add/trig; negation free; each sine and cosine once):".into());
    let formed = |f: &Func| f.formed.iter().filter(|l| !l.name.starts_with('t')).count();
    for f in funcs {
        let mut alt: String = f
            .alternatives
            .iter()
            .map(|(c, k)| {
                format!(
                    "; {} form would be {}/{}/{}",
                    choice_name(*c),
                    k.mul,
                    k.add,
                    k.trig
                )
            })
            .collect();
        if !f.closed_entries.is_empty() {
            let names: Vec<String> = f
                .closed_entries
                .iter()
                .map(|&x| match f.cols {
                    1 => format!("{}", x + 1),
                    cols => format!("({},{})", x / cols + 1, x % cols + 1),
                })
                .collect();
            alt = format!(
                "; entries {} from the closed form, the others from the recursion{alt}",
                names.join(" ")
            );
        }
        let sums = match formed(f) {
            0 => String::new(),
            k => format!("; {k} sines/cosines of compound angles by the sum formulas"),
        };
        if f.output == Output::Theta {
            h.push(format!(
                "  {}: {}/{}/0 (the parameter map above, once per parameter vector)",
                func_name(f.output),
                f.counts.mul,
                f.counts.add
            ));
            continue;
        }
        h.push(format!(
            "  {}: {}/{}/{} ({} form{alt}{sums})",
            func_name(f.output),
            f.counts.mul,
            f.counts.add,
            f.counts.trig,
            choice_name(f.chosen)
        ));
    }
    let any_trig = funcs.iter().any(|f| !f.angles.is_empty());
    h.push(match kernel {
        _ if !any_trig => "trig: none (these functions take no sine or cosine).".into(),
        Some(k) => format!(
            "trig: sines and cosines evaluated, all of a function's by one call of the vectorised kernel {k} (no libm call for |angle| <= 102943 rad)."
        ),
        None => "trig: sines and cosines evaluated, one library call each.".into(),
    });
    if funcs.iter().any(|f| formed(f) > 0) {
        h.push("Compound angles whose joints' sines and cosines are at hand are formed by the sum formulas, their mul/add counted.".into());
    }
    h.push(
        "Matrices are row-major where flat. Do not edit: regenerate with `symdyn export`.".into(),
    );
    h
}

/// Which body frames the model was computed in and, in a symbolic model, which frames its parameters are
/// about (with the linear map from the URDF frames' parameters when they are the internal frames').
fn frames_lines(model: &Model, params: &[String], map_written: bool) -> Vec<String> {
    let bodies = &model.robot.bodies;
    let moved: Vec<(usize, &crate::robot::frames::FrameChange)> = bodies
        .iter()
        .enumerate()
        .filter_map(|(k, b)| b.frame.as_ref().map(|f| (k, f)))
        .collect();
    if moved.is_empty() {
        return vec!["Computed in the URDF's link frames.".into()];
    }
    let mut h = vec![format!(
        "Computed in symdyn's internal body frames (modified DH / Khalil-Kleinfinger from the joint axes; \
         {} of {} bodies moved){}; joint-space results do not depend on them.",
        moved.len(),
        bodies.len(),
        if model.frame_alternatives.is_empty() {
            ""
        } else {
            ", each function in the frames (these, the URDF's or a variant) where it costs least"
        }
    )];
    if params.is_empty() {
        return h;
    }
    if moved.iter().all(|(_, f)| f.urdf_parameters) {
        h.push("Parameters XXk..Mk are about the URDF's link frames.".into());
        return h;
    }
    h.push(format!(
        "Parameters XXk..Mk are about symdyn's internal frames; from the URDF frames' (suffix _urdf{}):",
        if map_written {
            "; the function internal_parameters computes them"
        } else {
            ""
        }
    ));
    const NAMES: [&str; 10] = crate::robot::inertia::PARAM_NAMES;
    for (k, f) in moved {
        for (s, row) in f.parameter_map().iter().enumerate() {
            let terms: Vec<String> = (0..10)
                .filter(|&t| row[t] != 0.0)
                .map(|t| format!("{} {}{}_urdf", num(row[t]), NAMES[t], k + 1))
                .collect();
            h.push(format!("  {}{} = {}", NAMES[s], k + 1, terms.join(" + ")));
        }
    }
    h
}

/// What a model in base parameters computes with: each base parameter's definition over the standard ones
/// (the parameters XXk..Mk the frames line describes), which the texts name only by symdyn's own names.
fn base_lines(b: &crate::identify::BaseSubstitution, symbolic: bool) -> Vec<String> {
    let mut h = vec![if symbolic {
        format!(
            "The parameters are base parameters: the {} identifiable combinations of the {} standard ones \
             (XXk..Mk per body); P = Y_b(q, dq, ddq) theta_b. Their definitions:",
            b.base.len(),
            b.standard.len()
        )
    } else {
        format!(
            "Written in base parameters: the URDF's {} standard parameters grouped into {} identifiable \
             combinations, whose values are the constants; the same P. Their definitions:",
            b.standard.len(),
            b.base.len()
        )
    }];
    h.extend(b.base.iter().map(|p| format!("  {}", p.text)));
    h
}

pub fn choice_name(c: Choice) -> &'static str {
    match c {
        Choice::Closed => "closed",
        Choice::Recursive => "recursive",
        Choice::Mixed => "mixed",
    }
}

/// Parameter names, sanitised, in parameter order (empty in numeric mode).
pub fn param_names(model: &Model) -> Vec<String> {
    model
        .symbols
        .param_names
        .iter()
        .map(|p| super::names::identifier(p))
        .collect()
}

/// Count of `(mul, add, trig)` in an emitted body, by the textual rule the header counts follow: binary
/// operators are written ` * `, ` + `, ` - ` (spaced; unary minus and number exponents are not), and each
/// sine or cosine is one `sin(` / `cos(` call or one read of the kernel's results (` = sn[`, ` = cs[`).
pub fn count_text(body: &str) -> OpCounts {
    OpCounts {
        mul: body.matches(" * ").count(),
        add: body.matches(" + ").count() + body.matches(" - ").count(),
        trig: body.matches("sin(").count()
            + body.matches("cos(").count()
            + body.matches(" = sn[").count()
            + body.matches(" = cs[").count(),
    }
}

impl Syntax {
    /// The body lines of a target that calls its library's sine and cosine: those calls (an angle's argument
    /// written once, as `ang3`, when both functions take it), then `body_lines`.
    pub fn lines(&self, f: &Func, indent: &str, decl: &str, end: &str) -> String {
        let mut s = String::new();
        for (k, a) in f.angles.iter().enumerate() {
            let uses = f.trig.iter().filter(|t| t.angle == k).count();
            let arg = if a.is_joint() || uses < 2 {
                self.angle(a)
            } else {
                s.push_str(&format!(
                    "{indent}{decl}{} = {}{end}\n",
                    a.arg_name,
                    self.angle(a)
                ));
                a.arg_name.clone()
            };
            for t in f.trig.iter().filter(|t| t.angle == k) {
                let call = if t.sin {
                    (self.sin)(&arg)
                } else {
                    (self.cos)(&arg)
                };
                s.push_str(&format!("{indent}{decl}{} = {call}{end}\n", t.name));
            }
        }
        s + &self.body_lines(f, indent, decl, end)
    }

    /// The body lines every target shares after its sines and cosines: the sum formulas forming the compound
    /// angles, then one named intermediate per operation node, as `<indent><decl>name = rhs<end>`.
    pub fn body_lines(&self, f: &Func, indent: &str, decl: &str, end: &str) -> String {
        let mut s = String::new();
        for l in &f.formed {
            s.push_str(&format!(
                "{indent}{decl}{} = {}{end}\n",
                l.name,
                self.stmt(f, &l.stmt)
            ));
        }
        for (k, st) in f.stmts.iter().enumerate() {
            s.push_str(&format!("{indent}{decl}x{k} = {}{end}\n", self.stmt(f, st)));
        }
        s
    }

    /// Entry k of a function's result as text.
    pub fn entry(&self, f: &Func, k: usize) -> String {
        self.operand(f, &f.entries[k])
    }
}

/// Every header line prefixed by a line-comment marker.
pub fn line_comment(lines: &[String], marker: &str) -> String {
    lines
        .iter()
        .map(|l| format!("{marker} {l}\n").replace(&format!("{marker} \n"), &format!("{marker}\n")))
        .collect()
}

/// What the closed-chain inverse dynamics of every language needs: DOF, constraint rows, passive DOFs (0-based)
/// and whether the functions take `params`.
pub struct ClosedId {
    pub n: usize,
    pub m: usize,
    pub passive: Vec<usize>,
    pub params: bool,
}

impl ClosedId {
    pub fn of(model: &Model) -> ClosedId {
        ClosedId {
            n: model.dof(),
            m: closure_rows(model),
            passive: model
                .closure
                .as_ref()
                .map_or(Vec::new(), |c| c.passive.clone()),
            params: !model.symbols.param_names.is_empty(),
        }
    }

    /// `, params` when the functions take parameters.
    pub fn p(&self) -> &'static str {
        if self.params {
            ", params"
        } else {
            ""
        }
    }

    pub fn passive_list(&self, base: usize) -> String {
        self.passive
            .iter()
            .map(|i| (i + base).to_string())
            .collect::<Vec<_>>()
            .join(", ")
    }
}
