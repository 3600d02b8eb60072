//! The shared emitter: each output's chosen graph as a language-neutral function (trig lines, one statement per
//! operation node, output entries), and the header text every target writes in its own comment syntax.
//!
//! Counting: every statement is one operation node, so the binary operators of the emitted body are exactly
//! the graph's `mul`/`add` counts; a compound angle `q[1] + q[2]` inside `sin(...)` costs its adds (and a
//! non-unit coefficient its mul), as the counting rule (`rules::cost`) says; negation is a free unary minus.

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
    /// sgn(q'_i), written from `dq` by the language's sign (0 at 0).
    SgnDq(usize),
    /// The forward dynamics' joint forces.
    Tau(usize),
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
    /// Written as ` / ` and counted as a multiplication (the counting rule).
    Div,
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
    Tau,
    Params,
}

impl Input {
    pub fn name(self) -> &'static str {
        match self {
            Input::Q => "q",
            Input::Dq => "dq",
            Input::Ddq => "ddq",
            Input::Tau => "tau",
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

impl Func {
    /// Each result's name and its entries (indices into `entries`), in order: one block of `rows x cols`
    /// per result name of the output.
    pub fn results(&self) -> Vec<(&'static str, std::ops::Range<usize>)> {
        let size = self.rows * self.cols;
        self.output
            .result_names()
            .iter()
            .enumerate()
            .map(|(k, &name)| (name, k * size..(k + 1) * size))
            .collect()
    }

    /// Whether the body reads `input` (an angle, a statement or an entry refers to it). A function takes the
    /// inputs of its output's kind; some of its bodies never read one (a regressor its `params`, a gravity
    /// vector with no joint turning against gravity its `q`). The closed-chain inverse dynamics reads all.
    pub fn uses(&self, input: Input) -> bool {
        if self.output == Output::Pc {
            return true;
        }
        let reads = |o: &Operand| {
            matches!(
                (input, o),
                (Input::Q, Operand::Q(_))
                    | (Input::Dq, Operand::Dq(_) | Operand::SgnDq(_))
                    | (Input::Ddq, Operand::Ddq(_))
                    | (Input::Tau, Operand::Tau(_))
                    | (Input::Params, Operand::Param(_))
            )
        };
        let stmt = |s: &Stmt| match s {
            Stmt::Bin(_, a, b) => reads(a) || reads(b),
            Stmt::Neg(a) => reads(a),
        };
        (input == Input::Q && self.angles.iter().any(|a| !a.terms.is_empty()))
            || self.formed.iter().any(|l| stmt(&l.stmt))
            || self.stmts.iter().any(stmt)
            || self.entries.iter().any(reads)
    }
}

/// (rows, columns) of an output's result for a model with n DOF and m constraint rows.
pub fn shape(o: Output, n: usize, m: usize) -> (usize, usize) {
    match o {
        Output::H | Output::C | Output::DP => (n, n),
        Output::B => (n, m),
        Output::J => (m, n),
        Output::Phi => (m, 1),
        Output::Ag => (6, n),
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
                .map(|&(d, c)| (model.robot.config_index(d as usize), c))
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
    let mut rotation = BaseRotation::default();
    for (i, node) in g.nodes.iter().enumerate() {
        if !seen[i] {
            continue;
        }
        let m =
            |x: &NodeId, map: &[Option<Operand>]| map[*x as usize].clone().expect("topological");
        let op = match node {
            Node::Const(c) => Operand::Const(*c),
            Node::Var(v) => match *model.symbols.var(*v) {
                Var::Q(d) => Operand::Q(model.robot.config_index(d as usize)),
                Var::Dq(d) => Operand::Dq(d as usize),
                Var::Ddq(d) => Operand::Ddq(d as usize),
                Var::SgnDq(d) => Operand::SgnDq(d as usize),
                Var::Param(p) => Operand::Param(p as usize),
                Var::Tau(d) => Operand::Tau(d as usize),
                Var::Sin(_) | Var::Cos(_) => next_trig.next().expect("planned"),
                Var::BaseRot(k) => rotation.entry(k as usize, &mut stmts),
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
            Node::Div(a, b) => {
                stmts.push(Stmt::Bin(Op::Div, m(a, &map), m(b, &map)));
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
    if out.uses_tau() {
        inputs.push(Input::Tau);
    }
    if !model.symbols.param_names.is_empty() {
        inputs.push(Input::Params);
    }
    let closed = code.closed.map(|c| (Choice::Closed, c));
    let recursive = code.recursive.map(|r| (Choice::Recursive, r));
    let (mut counts, alternatives, closed_entries) = match (code.chosen, &code.mixed) {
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
    // the base orientation from the quaternion: statements the graph counts as leaves
    counts.mul += rotation.counts.mul;
    counts.add += rotation.counts.add;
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

/// A floating base's orientation R from its quaternion q[3..7] (x, y, z, w), entry by entry as the body first
/// needs it, each product once (Eigen's and Pinocchio's arithmetic).
#[derive(Default)]
struct BaseRotation {
    made: std::collections::HashMap<&'static str, Operand>,
    counts: OpCounts,
}

impl BaseRotation {
    fn stmt(&mut self, stmts: &mut Vec<Stmt>, op: Op, a: Operand, b: Operand) -> Operand {
        match op {
            Op::Mul | Op::Div => self.counts.mul += 1,
            Op::Add | Op::Sub => self.counts.add += 1,
        }
        stmts.push(Stmt::Bin(op, a, b));
        Operand::Tmp(stmts.len() - 1)
    }

    /// `2 a b` for quaternion components a, b (indices 0..4 of x y z w): `ta * b` with `ta = 2 a`.
    fn product(&mut self, stmts: &mut Vec<Stmt>, a: usize, b: usize) -> Operand {
        const NAMES: [[&str; 4]; 4] = [
            ["txx", "txy", "txz", "txw"],
            ["tyx", "tyy", "tyz", "tyw"],
            ["tzx", "tzy", "tzz", "tzw"],
            ["twx", "twy", "twz", "tww"],
        ];
        if let Some(o) = self.made.get(NAMES[a][b]) {
            return o.clone();
        }
        const TWICE: [&str; 4] = ["tx", "ty", "tz", "tw"];
        let t = match self.made.get(TWICE[a]) {
            Some(o) => o.clone(),
            None => {
                let o = self.stmt(stmts, Op::Mul, Operand::Const(2.0), Operand::Q(3 + a));
                self.made.insert(TWICE[a], o.clone());
                o
            }
        };
        let o = self.stmt(stmts, Op::Mul, t, Operand::Q(3 + b));
        self.made.insert(NAMES[a][b], o.clone());
        o
    }

    /// R[k / 3][k % 3].
    fn entry(&mut self, k: usize, stmts: &mut Vec<Stmt>) -> Operand {
        let (x, y, z, w) = (0, 1, 2, 3);
        // diagonal: 1 - (2 a a + 2 b b); off the diagonal: 2 a b -+ 2 c w
        let (i, j) = (k / 3, k % 3);
        if i == j {
            let (a, b) = [(y, z), (x, z), (x, y)][i];
            let p = self.product(stmts, a, a);
            let q = self.product(stmts, b, b);
            let s = self.stmt(stmts, Op::Add, p, q);
            return self.stmt(stmts, Op::Sub, Operand::Const(1.0), s);
        }
        let c = 3 - i - j;
        let sign = if (i + 1) % 3 == j { Op::Sub } else { Op::Add };
        let (lo, hi) = (i.min(j), i.max(j));
        let p = self.product(stmts, hi, lo);
        let r = self.product(stmts, c, w);
        self.stmt(stmts, sign, p, r)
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
