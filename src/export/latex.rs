//! LaTeX: model expressions (developed or reduced) in standard notation, the calculating graphs as lists of
//! short named equations, and a standalone document of the whole model.
//!
//! Notation: q_i, \dot q_i, \ddot q_i; s_{23} = sin(q_2 + q_3) and c_{23} for sums of joint positions with
//! unit coefficients (or \sin(q_2 + q_3) with `TrigNotation::Full`); other angles always written out, e.g.
//! \sin(2 q_{1} - q_{4} + 0.1). Expressions H_{ij}, C_{ijk}, h_{G,i}, P_i; parameters XX_{1} ... M_{6}, g.
//! Long sums are broken over lines in an `aligned` environment (KaTeX renders it).

use super::names;
use crate::expr::{Mono, Poly, Var, VarId};
use crate::graph::{Graph, Node, NodeId};
use crate::model::{Form, Model};
use crate::rules::error::{Error, Result};
use std::fmt::Write;

/// How sines and cosines of sums of joint positions are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TrigNotation {
    /// s_{23}, c_{1} (angles with non-unit coefficients or offsets are still written out).
    #[default]
    Short,
    /// \sin(q_{2} + q_{3}).
    Full,
}

/// Options of the LaTeX output.
#[derive(Clone, Copy, Debug)]
pub struct LatexOptions {
    pub trig: TrigNotation,
    /// Addends per line of a long sum.
    pub per_line: usize,
}

impl Default for LatexOptions {
    fn default() -> Self {
        LatexOptions {
            trig: TrigNotation::Short,
            per_line: 4,
        }
    }
}

/// Which calculating graph `graph_equations` lists.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// Phase 1: the Newton-Euler recursion (`model.graph`, named nodes such as w2z, F3x, P1).
    NewtonEuler,
    /// Phase 4: the reduced expressions as a factored graph (`reduction.graph`).
    Reduced,
}

/// A number, compactly: rounded to 12 significant digits, then the shortest digits (0.4318, 2, 9.81); very small or large magnitudes as
/// `1.5 \cdot 10^{-7}`.
pub fn number(x: f64) -> String {
    // 12 significant digits: what is below is rounding noise of the coefficients (0.16000000000000003)
    let x: f64 = format!("{x:.11e}").parse().unwrap_or(x);
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        return format!("{x}");
    }
    let e = format!("{x:e}");
    match e.split_once('e') {
        Some(("1", p)) => format!("10^{{{p}}}"),
        Some(("-1", p)) => format!("-10^{{{p}}}"),
        Some((m, p)) => format!("{m} \\cdot 10^{{{p}}}"),
        None => e,
    }
}

fn q(d: usize) -> String {
    format!("q_{{{}}}", d + 1)
}

/// The angle sum_j a_j q_j + offset as LaTeX: `2 q_{1} - q_{4} + 0.1`.
fn angle_text(terms: &[(u16, f64)], offset: f64) -> String {
    let mut s = String::new();
    for (k, &(d, c)) in terms.iter().enumerate() {
        if k == 0 {
            if c < 0.0 {
                s.push('-');
            }
        } else {
            s.push_str(if c < 0.0 { " - " } else { " + " });
        }
        if c.abs() != 1.0 {
            s.push_str(&number(c.abs()));
            s.push(' ');
        }
        s.push_str(&q(d as usize));
    }
    if offset != 0.0 {
        s.push_str(if offset < 0.0 { " - " } else { " + " });
        s.push_str(&number(offset.abs()));
    }
    s
}

/// Abbreviations in rows of at most three that fit the page (long compound angles get rows of their own).
fn abbreviation_rows(ab: &[String]) -> Vec<String> {
    // TeX source characters of a row that still fits the text width
    const ROW_CHARS: usize = 125;
    let mut rows: Vec<Vec<&str>> = Vec::new();
    for a in ab {
        match rows.last_mut() {
            Some(r)
                if r.len() < 3
                    && r.iter().map(|x| x.len() + 9).sum::<usize>() + a.len() <= ROW_CHARS =>
            {
                r.push(a)
            }
            _ => rows.push(vec![a]),
        }
    }
    rows.into_iter().map(|r| r.join(", \\quad ")).collect()
}

/// A floating base's velocity coordinate (linear v, angular omega; base frame) or its derivative.
fn base_rate(d: usize, derivative: bool) -> String {
    let (symbol, axis) = (["v", "\\omega"][d / 3], ["x", "y", "z"][d % 3]);
    if derivative {
        format!("\\dot{{{symbol}}}_{{{axis}}}")
    } else {
        format!("{symbol}_{{{axis}}}")
    }
}

/// A symbolic parameter name: letters then an index subscript (`XX1` -> `XX_{1}`, `g` -> `g`).
fn param(name: &str) -> String {
    let clean: String = name.chars().filter(|c| c.is_ascii_alphanumeric()).collect();
    let split = clean
        .find(|c: char| c.is_ascii_digit())
        .unwrap_or(clean.len());
    let (letters, digits) = clean.split_at(split);
    let letters = if letters.is_empty() { "p" } else { letters };
    if digits.is_empty() {
        letters.to_string()
    } else {
        format!("{letters}_{{{digits}}}")
    }
}

/// A variable raised to `deg`.
fn var_pow(model: &Model, v: VarId, deg: u32, o: &LatexOptions) -> String {
    let pow = |base: String| {
        if deg == 1 {
            base
        } else {
            format!("{base}^{{{deg}}}")
        }
    };
    match *model.symbols.var(v) {
        Var::Q(d) => pow(q(d as usize)),
        Var::Dq(d) if (d as usize) < model.robot.base_dofs() => pow(base_rate(d as usize, false)),
        Var::Ddq(d) if (d as usize) < model.robot.base_dofs() => pow(base_rate(d as usize, true)),
        Var::Dq(d) => pow(format!("\\dot{{q}}_{{{}}}", d + 1)),
        Var::Tau(d) => pow(format!("\\tau_{{{}}}", d + 1)),
        Var::Ddq(d) => pow(format!("\\ddot{{q}}_{{{}}}", d + 1)),
        Var::BaseRot(k) => pow(format!("R_{{{}{}}}", k / 3 + 1, k % 3 + 1)),
        Var::SgnDq(d) => pow(format!("\\operatorname{{sgn}}(\\dot{{q}}_{{{}}})", d + 1)),
        Var::Param(p) => pow(param(
            model
                .symbols
                .param_names
                .get(p as usize)
                .map_or("p", |s| s.as_str()),
        )),
        Var::Sin(a) | Var::Cos(a) => {
            let sin = matches!(model.symbols.var(v), Var::Sin(_));
            let angle = model.symbols.angle(a);
            let unit = angle.offset == 0.0 && angle.terms.iter().all(|t| t.1 == 1.0);
            if unit && o.trig == TrigNotation::Short {
                let sep = if model.dof() > 9 { "," } else { "" };
                let d: Vec<String> = angle.terms.iter().map(|t| (t.0 + 1).to_string()).collect();
                pow(format!(
                    "{}_{{{}}}",
                    if sin { 's' } else { 'c' },
                    d.join(sep)
                ))
            } else {
                let f = if sin { "\\sin" } else { "\\cos" };
                let p = if deg == 1 {
                    String::new()
                } else {
                    format!("^{{{deg}}}")
                };
                format!(
                    "{f}{p}\\left({}\\right)",
                    angle_text(&angle.terms, angle.offset)
                )
            }
        }
    }
}

fn rank(v: &Var) -> u8 {
    match v {
        Var::Param(_) => 0,
        Var::Q(_) | Var::BaseRot(_) => 1,
        Var::Sin(_) | Var::Cos(_) => 2,
        Var::Dq(_) | Var::SgnDq(_) => 3,
        Var::Tau(_) => 5,
        Var::Ddq(_) => 4,
    }
}

/// One addend without its sign: `0.4318 s_{2} c_{23} \dot{q}_{1}`.
fn addend(model: &Model, m: &Mono, k: f64, o: &LatexOptions) -> String {
    let mut f: Vec<(VarId, u32)> = m.factors().collect();
    crate::rules::sort::sort_by_key(&mut f, |&(v, _)| (rank(model.symbols.var(v)), v));
    let mut parts: Vec<String> = Vec::new();
    let a = k.abs();
    if a != 1.0 || f.is_empty() {
        parts.push(number(a));
    }
    parts.extend(f.iter().map(|&(v, d)| var_pow(model, v, d, o)));
    parts.join(" ")
}

/// A polynomial as signed addends: `["0.5 s_{1}", "- c_{2}", ...]` (first without a leading `+`).
pub fn addends(model: &Model, p: &Poly, o: &LatexOptions) -> Vec<String> {
    p.terms
        .iter()
        .enumerate()
        .map(|(i, (m, k))| {
            let body = addend(model, m, *k, o);
            match (i, *k < 0.0) {
                (0, true) => format!("-{body}"),
                (0, false) => body,
                (_, true) => format!("- {body}"),
                (_, false) => format!("+ {body}"),
            }
        })
        .collect()
}

/// Widest row of an expression in the document, in em of the article class's 10 pt text (its text is about
/// 34.5 em wide; the left-hand side and the indent take the rest).
const ROW_EM: f64 = 27.0;

/// Estimated typeset width of a LaTeX math fragment in em: digits and letters half an em, sub- and superscripts
/// at 70 %, a binary operator with its spacing about 0.8 em, a command about one em; braces nothing.
fn width_em(t: &str) -> f64 {
    let (mut w, mut scale, mut depth) = (0.0, 1.0, 0usize);
    let mut script_depth: Vec<usize> = Vec::new();
    let mut chars = t.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                let mut name = String::new();
                while let Some(&d) = chars.peek() {
                    if d.is_ascii_alphabetic() {
                        name.push(d);
                        chars.next();
                    } else {
                        break;
                    }
                }
                w += scale * if name == "cdot" { 0.6 } else { 1.0 };
            }
            '_' | '^' => {
                script_depth.push(depth + 1);
                scale = 0.7;
            }
            '{' => depth += 1,
            '}' => {
                if script_depth.last() == Some(&depth) {
                    script_depth.pop();
                    scale = if script_depth.is_empty() { 1.0 } else { 0.7 };
                }
                depth = depth.saturating_sub(1);
            }
            ' ' => w += 0.17,
            '+' | '-' | '=' => w += 0.8,
            _ => w += 0.5 * scale,
        }
    }
    w
}

/// Addends grouped greedily into rows no wider than `max_em` (a single wider addend is a row of its own).
fn lines_by_width(parts: &[String], max_em: f64) -> Vec<String> {
    if parts.is_empty() {
        return vec!["0".into()];
    }
    let mut rows: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut cur_w = 0.0;
    for p in parts {
        let w = width_em(p) + 0.3;
        if !cur.is_empty() && cur_w + w > max_em {
            rows.push(std::mem::take(&mut cur));
            cur_w = 0.0;
        }
        if !cur.is_empty() {
            cur.push(' ');
        }
        cur.push_str(p);
        cur_w += w;
    }
    rows.push(cur);
    rows
}

/// Addends grouped into lines of `per_line`.
fn lines(parts: &[String], per_line: usize) -> Vec<String> {
    if parts.is_empty() {
        return vec!["0".into()];
    }
    parts.chunks(per_line.max(1)).map(|c| c.join(" ")).collect()
}

/// `lhs = rhs` with a long right-hand side broken over lines in `aligned`.
fn equation(lhs: &str, rhs_lines: &[String]) -> String {
    if rhs_lines.len() <= 1 {
        return format!("{lhs} = {}", rhs_lines.first().map_or("0", |s| s.as_str()));
    }
    let mut s = format!("\\begin{{aligned}}\n{lhs} ={{}} & {}", rhs_lines[0]);
    for l in &rhs_lines[1..] {
        let _ = write!(s, " \\\\\n & {l}");
    }
    s.push_str("\n\\end{aligned}");
    s
}

/// LaTeX name of a model expression (`analytic::latex_name`).
pub fn expression_name(model: &Model, e: &crate::expr::analytic::Expression) -> String {
    crate::expr::analytic::latex_name(e.kind, &e.index, model.dof())
}

/// Any polynomial as a right-hand side (lines of a few addends).
pub fn poly(model: &Model, p: &Poly, o: &LatexOptions) -> Vec<String> {
    lines(&addends(model, p, o), o.per_line)
}

/// One expression (`"H12"`, `"hG2"`, ...) as `H_{12} = ...`, developed or reduced (`Form::Graph` is taken as
/// reduced; an unreduced model gives its developed form).
pub fn expression(model: &Model, name: &str, form: Form) -> Result<String> {
    expression_with(model, name, form, &LatexOptions::default())
}

pub fn expression_with(model: &Model, name: &str, form: Form, o: &LatexOptions) -> Result<String> {
    let e = model.expression(name).ok_or_else(|| {
        Error::Argument(format!(
            "no expression named \"{name}\" (names like P1, H12, C123, hG2)"
        ))
    })?;
    let p = match form {
        Form::Developed => &e.developed,
        Form::Reduced | Form::Graph => e.best(),
    };
    Ok(equation(&expression_name(model, e), &poly(model, p, o)))
}

/// LaTeX of a Newton-Euler graph variable name: w2z -> \omega_{2,z}, wd2z -> \dot{\omega}_{2,z},
/// vd2z -> \dot{v}_{2,z}, F3x -> F_{3,x}, P1 -> P_{1}; anything else letters + subscript.
fn ne_name(name: &str) -> String {
    let clean: String = name.chars().filter(|c| c.is_ascii_alphanumeric()).collect();
    let split = clean
        .find(|c: char| c.is_ascii_digit())
        .unwrap_or(clean.len());
    let (letters, rest) = clean.split_at(split);
    let sym = match letters {
        "w" => "\\omega".to_string(),
        "wd" => "\\dot{\\omega}".to_string(),
        "vd" => "\\dot{v}".to_string(),
        "" => "v".to_string(),
        l if l.len() == 1 => l.to_string(),
        l => format!("\\mathit{{{l}}}"),
    };
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    let axis = &rest[digits.len()..];
    match (digits.is_empty(), axis.is_empty()) {
        (true, true) => sym,
        (false, true) => format!("{sym}_{{{digits}}}"),
        (true, false) => format!("{sym}_{{{axis}}}"),
        (false, false) => format!("{sym}_{{{digits},{axis}}}"),
    }
}

const PREC_SUM: u8 = 1;
const PREC_NEG: u8 = 2;
const PREC_MUL: u8 = 3;
const PREC_ATOM: u8 = 4;

/// Longest inlined subexpression before it gets its own equation.
const INLINE_MAX: usize = 120;

/// The graph as equations: one per named node, per node used more than once, per output, and per node whose
/// text would grow too long; other nodes are inlined into their consumer.
fn equations(
    model: &Model,
    g: &Graph,
    outputs: &[(NodeId, String, String)],
    name_of: &dyn Fn(NodeId) -> Option<(String, String)>,
) -> Vec<(String, String)> {
    let roots: Vec<NodeId> = outputs.iter().map(|o| o.0).collect();
    let seen = g.reachable(&roots);
    let mut out_name: std::collections::HashMap<NodeId, (String, String)> = Default::default();
    for (node, plain, tex) in outputs {
        out_name
            .entry(*node)
            .or_insert_with(|| (plain.clone(), tex.clone()));
    }
    // parents only: an output's own use is not counted (it is named anyway)
    let mut uses = g.use_counts(&roots);
    for &r in &roots {
        uses[r as usize] -= 1;
    }
    let o = LatexOptions::default();
    // (text, precedence) of each node as an operand
    let mut text: Vec<(String, u8)> = vec![(String::new(), PREC_ATOM); g.len()];
    let mut out = Vec::new();
    let mut tmp = 0usize;
    let wrap = |t: &(String, u8), min: u8| {
        if t.1 < min {
            format!("\\left({}\\right)", t.0)
        } else {
            t.0.clone()
        }
    };
    for (i, n) in g.nodes.iter().enumerate() {
        if !seen[i] {
            continue;
        }
        let t = |x: NodeId| &text[x as usize];
        let (s, prec) = match *n {
            Node::Const(c) => {
                let s = number(c);
                let p = if c < 0.0 { PREC_NEG } else { PREC_ATOM };
                (s, p)
            }
            Node::Var(v) => (var_pow(model, v, 1, &o), PREC_ATOM),
            Node::Add(a, b) => {
                let rhs = t(b);
                let s = if rhs.1 == PREC_NEG && rhs.0.starts_with('-') {
                    format!("{} - {}", t(a).0, &rhs.0[1..])
                } else {
                    format!("{} + {}", t(a).0, rhs.0)
                };
                (s, PREC_SUM)
            }
            Node::Sub(a, b) => (
                format!("{} - {}", t(a).0, wrap(t(b), PREC_NEG + 1)),
                PREC_SUM,
            ),
            Node::Mul(a, b) => {
                let (x, y) = if matches!(g.nodes[b as usize], Node::Const(_)) {
                    (b, a)
                } else {
                    (a, b)
                };
                let (xs, ys) = (wrap(t(x), PREC_MUL), wrap(t(y), PREC_MUL));
                let sep = if ys.starts_with(|c: char| c.is_ascii_digit()) {
                    " \\cdot "
                } else {
                    " "
                };
                (format!("{xs}{sep}{ys}"), PREC_MUL)
            }
            Node::Div(a, b) => (format!("\\frac{{{}}}{{{}}}", t(a).0, t(b).0), PREC_ATOM),
            Node::Neg(a) => (format!("-{}", wrap(t(a), PREC_MUL)), PREC_NEG),
        };
        let id = i as NodeId;
        let is_op = !matches!(n, Node::Const(_) | Node::Var(_));
        let named = name_of(id).or_else(|| out_name.get(&id).cloned());
        let own = is_op && (named.is_some() || uses[i] > 1 || s.len() > INLINE_MAX);
        if own {
            let (plain, tex) = named.unwrap_or_else(|| {
                tmp += 1;
                (format!("t{tmp}"), format!("t_{{{tmp}}}"))
            });
            out.push((plain, format!("{tex} = {s}")));
            text[i] = (tex, PREC_ATOM);
        } else {
            text[i] = (s, prec);
        }
    }
    for (node, plain, tex) in outputs {
        let t = &text[*node as usize].0;
        if t != tex {
            out.push((plain.clone(), format!("{tex} = {t}")));
        }
    }
    out
}

/// The Newton-Euler graph (phase 1) or the reduced graph (phase 4) as `(name, "lhs = rhs")` equations in
/// computation order. Empty for `Reduced` when the model is not reduced.
pub fn graph_equations(model: &Model, which: Which) -> Vec<(String, String)> {
    match which {
        Which::NewtonEuler => {
            let g = &model.graph;
            let outs: Vec<(NodeId, String, String)> = model
                .tau
                .iter()
                .enumerate()
                .map(|(i, &t)| (t, format!("P{}", i + 1), format!("P_{{{}}}", i + 1)))
                .collect();
            let name_of = |id: NodeId| g.names.get(&id).map(|n| (n.clone(), ne_name(n)));
            equations(model, g, &outs, &name_of)
        }
        Which::Reduced => {
            let Some(r) = model.reduction.as_ref() else {
                return Vec::new();
            };
            let outs: Vec<(NodeId, String, String)> = model
                .expressions
                .iter()
                .zip(&r.nodes)
                .filter(|(e, _)| !e.best().is_zero())
                .map(|(e, &n)| (n, e.name.clone(), expression_name(model, e)))
                .collect();
            equations(model, &r.graph, &outs, &|_| None)
        }
    }
}

/// The definitions of the abbreviations used (`s_{23} = \sin(q_{2} + q_{3})`), for the document.
fn abbreviations(model: &Model, polys: &[&Poly]) -> Vec<String> {
    let mut vars: Vec<VarId> = polys
        .iter()
        .flat_map(|p| p.terms.iter().flat_map(|(m, _)| m.factors().map(|f| f.0)))
        .filter(|&v| model.symbols.trig_of(v).is_some())
        .collect();
    crate::rules::sort::sort(&mut vars);
    vars.dedup();
    let full = LatexOptions {
        trig: TrigNotation::Full,
        ..LatexOptions::default()
    };
    vars.into_iter()
        .filter_map(|v| {
            let short = var_pow(model, v, 1, &LatexOptions::default());
            let long = var_pow(model, v, 1, &full);
            (short != long).then(|| format!("{short} = {long}"))
        })
        .collect()
}

/// The whole model as a standalone LaTeX document (amsmath): DOF order, parameters, abbreviations and every
/// non-zero expression in reduced form (developed when the model is not reduced).
pub fn document(model: &Model) -> String {
    document_with(model, &[])
}

/// `document` with more sections (already LaTeX) before its end.
pub fn document_with(model: &Model, sections: &[String]) -> String {
    let o = LatexOptions::default();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "% Generated by symdyn {} from the URDF robot {}",
        env!("CARGO_PKG_VERSION"),
        names::comment_text(&model.robot.name)
    );
    s.push_str("\\documentclass{article}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n\\begin{document}\n");
    let _ = writeln!(
        s,
        "\\section*{{Dynamic model of \\texttt{{{}}}}}",
        names::latex_text(&model.robot.name)
    );
    match &model.closure {
        // a closed chain: the loops' reactions sigma enter through B, and only the driven joints have actuators
        Some(c) => {
            let _ = writeln!(
                s,
                "$P = H(q)\\,\\ddot{{q}} + \\dot{{q}}^T C(q)\\,\\dot{{q}} + h_G(q) + B(q)\\,\\sigma$, \
                 with $P_i = 0$ at the passive joints ($\\sigma$: the reactions that close the loops); \
                 {} joints, {} driven, {} passive; SI units.\n",
                model.robot.dofs.len(),
                c.active.len(),
                c.passive.len()
            );
        }
        None => s.push_str(
            "$P = H(q)\\,\\ddot{q} + \\dot{q}^T C(q)\\,\\dot{q} + h_G(q)$; SI units.\n\n",
        ),
    }
    s.push_str("\\paragraph{Degrees of freedom.}\n\\begin{itemize}\n");
    if let Some(f) = &model.robot.floating {
        let _ = writeln!(
            s,
            "\\item a floating base (free-flyer root at link \\texttt{{{}}}): velocities 1 to 6 are its twist in \
             its own frame, $v_x, v_y, v_z, \\omega_x, \\omega_y, \\omega_z$ (accelerations $\\dot{{v}}_x, \\ldots, \
             \\dot{{\\omega}}_z$), and $P_1, \\ldots, P_6$ the wrench on it (force, then moment); $R_{{ij}}$ are the \
             entries of its orientation (base to world axes), computed from its unit quaternion",
            names::latex_text(&f.link)
        );
    }
    for (i, d) in model.robot.dofs.iter().enumerate() {
        if i < model.robot.base_dofs() {
            continue;
        }
        let kind = match d.kind {
            crate::robot::JointKind::Revolute => "revolute",
            crate::robot::JointKind::Prismatic => "prismatic",
        };
        let role = match &model.closure {
            Some(c) if c.active.contains(&i) => ", driven",
            Some(_) => ", passive",
            None => "",
        };
        let _ = writeln!(
            s,
            "\\item $q_{{{}}}$: joint \\texttt{{{}}} ({kind}{role})",
            i + 1,
            names::latex_text(&d.joint)
        );
    }
    s.push_str("\\end{itemize}\n");
    if !model.symbols.param_names.is_empty() {
        let ps: Vec<String> = model
            .symbols
            .param_names
            .iter()
            .map(|p| format!("${}$", param(p)))
            .collect();
        let _ = writeln!(s, "\\paragraph{{Parameters.}} {}.", ps.join(", "));
    }
    let exprs: Vec<_> = model
        .expressions
        .iter()
        .filter(|e| !e.best().is_zero())
        .collect();
    let polys: Vec<&Poly> = exprs.iter().map(|e| e.best()).collect();
    let ab = abbreviations(model, &polys);
    if !ab.is_empty() {
        s.push_str("\\paragraph{Abbreviations.}\n\\begin{align*}\n");
        for row in abbreviation_rows(&ab) {
            let _ = writeln!(s, "{row} \\\\");
        }
        s.push_str("\\end{align*}\n");
    }
    let form = if model.reduction.is_some() {
        "reduced"
    } else {
        "fully developed"
    };
    if model.is_developed() {
        let _ = writeln!(
            s,
            "\\paragraph{{Expressions ({form}; those not listed are zero).}}"
        );
    } else {
        let _ = writeln!(
            s,
            "\\paragraph{{Expressions ({form}; those not listed are zero or not developed).}} {} of the \
             model's expressions are developed; the others are computed by the calculating graph of the \
             exported code.",
            model.expressions.len()
        );
        if !model.undeveloped.is_empty() {
            s.push_str("Not developed:\n\\begin{itemize}\n");
            for u in &model.undeveloped {
                let _ = writeln!(
                    s,
                    "\\item \\texttt{{{}}}: {}",
                    names::latex_text(&u.name),
                    names::latex_text(&u.message)
                );
            }
            s.push_str("\\end{itemize}\n");
        }
    }
    for e in exprs {
        let l = lines_by_width(&addends(model, e.best(), &o), ROW_EM);
        s.push_str("\\begin{align*}\n");
        let _ = write!(s, "{} &= {}", expression_name(model, e), l[0]);
        for line in &l[1..] {
            let _ = write!(s, " \\\\\n &\\quad {line}");
        }
        s.push_str("\n\\end{align*}\n");
    }
    let mut symbols = model.symbols.clone();
    if let Some(joint) = crate::recursion::joint_terms::polys(
        &model.robot,
        &mut symbols,
        model.options.symbolic,
        model.base.as_deref(),
        false,
    ) {
        let rows: Vec<(String, &Poly)> = joint
            .iter()
            .enumerate()
            .filter(|(_, p)| !p.is_zero())
            .map(|(j, p)| (format!("P_{{J,{}}}", j + 1), p))
            .collect();
        s.push_str(&equations_section(
            model,
            "Joint terms.",
            "Motor inertia and friction, added to each $P_i$ above (and the motor inertia to $H_{ii}$): \
             $P = H(q)\\,\\ddot{q} + \\dot{q}^T C(q)\\,\\dot{q} + h_G(q) + P_J(\\dot{q}, \\ddot{q})$.",
            &rows,
        ));
    }
    for x in sections {
        s.push_str(x);
    }
    s.push_str("\\end{document}\n");
    s
}

/// Equations `lhs = p` (rows broken by width, as in `document`) under a paragraph title and an introduction
/// (both LaTeX), with the abbreviations they use; `model` gives the symbols of the polynomials.
pub fn equations_section(
    model: &Model,
    title: &str,
    intro: &str,
    rows: &[(String, &Poly)],
) -> String {
    let o = LatexOptions::default();
    let mut s = format!("\\paragraph{{{title}}} {intro}\n");
    let polys: Vec<&Poly> = rows.iter().map(|r| r.1).collect();
    let ab = abbreviations(model, &polys);
    if !ab.is_empty() {
        s.push_str("Abbreviations:\n\\begin{align*}\n");
        for row in abbreviation_rows(&ab) {
            let _ = writeln!(s, "{row} \\\\");
        }
        s.push_str("\\end{align*}\n");
    }
    for (lhs, p) in rows {
        s.push_str(&broken_equation(lhs, &addends(model, p, &o)));
    }
    s
}

/// `lhs = parts...` as an `align*` whose rows are broken by their estimated width (as in `document`); `parts`
/// are the addends, each with its sign.
pub fn broken_equation(lhs: &str, parts: &[String]) -> String {
    let l = lines_by_width(parts, ROW_EM);
    let mut s = format!("\\begin{{align*}}\n{lhs} &= {}", l[0]);
    for line in &l[1..] {
        let _ = write!(s, " \\\\\n &\\quad {line}");
    }
    s.push_str("\n\\end{align*}\n");
    s
}

/// A parameter name in LaTeX (`ZZ2R` -> `ZZ_{2R}`).
pub fn param_name(name: &str) -> String {
    param(name)
}
