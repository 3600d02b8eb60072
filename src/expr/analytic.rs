//! Phase 2: the fully developed analytic expressions. P_i is the graph developed into polynomial form; H_ij,
//! C_ijk and h_G,i are read off it by degree in q' and q'' (P is linear in q'', quadratic in q', never both);
//! the derivative entries dP_i/dq_j and dP_i/dq'_j are P_i differentiated as a polynomial (`partial`).

use crate::expr::{Mono, Poly, Symbols, Var};
use serde::Serialize;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum ExprKind {
    /// P_i: joint force (inverse dynamics).
    P,
    /// H_ij: coefficient of q''_j in P_i (i <= j; H is symmetric).
    H,
    /// C_ijk: coefficient of the monomial q'_j q'_k in P_i (j <= k).
    C,
    /// h_G,i: gravity term (P at q' = q'' = 0).
    HG,
    /// B_ir: matrix of chain closure (closed chains), DOF i, constraint row r: B = -J^T.
    B,
    /// dP_i/dq_j: entry (i, j) of the derivative of P by the joint positions (the output dP's first matrix).
    DPDq,
    /// dP_i/dq'_j: entry (i, j) of the derivative of P by the joint velocities (dP's second matrix).
    DPDdq,
}

impl ExprKind {
    /// Every kind, in the model's order.
    pub const ALL: [ExprKind; 5] = [
        ExprKind::P,
        ExprKind::H,
        ExprKind::C,
        ExprKind::HG,
        ExprKind::B,
    ];

    /// The derivative entries' kinds (developed only when asked for: `--develop dP`, by name).
    pub const DERIVATIVES: [ExprKind; 2] = [ExprKind::DPDq, ExprKind::DPDdq];

    /// The kind's name: the prefix of its expressions' names (P1, hG2), or for a derivative entry its kind
    /// (`dPdq`, `dPddq`; the entries are named dP1/dq2, dP1/ddq2).
    pub fn prefix(self) -> &'static str {
        match self {
            ExprKind::P => "P",
            ExprKind::H => "H",
            ExprKind::C => "C",
            ExprKind::HG => "hG",
            ExprKind::B => "B",
            ExprKind::DPDq => "dPdq",
            ExprKind::DPDdq => "dPddq",
        }
    }

    /// The derivative entries' variable: q_j (dP_i/dq_j) or q'_j (dP_i/dq'_j); None for the other kinds.
    pub fn wrt(self, j: usize) -> Option<Var> {
        match self {
            ExprKind::DPDq => Some(Var::Q(j as u16)),
            ExprKind::DPDdq => Some(Var::Dq(j as u16)),
            _ => None,
        }
    }
}

/// One model expression in developed form (and, after `reduce`, reduced form).
#[derive(Clone, Debug, Serialize)]
pub struct Expression {
    pub name: String,
    pub kind: ExprKind,
    /// 0-based DOF indices (i; i j; i j k).
    pub index: Vec<usize>,
    pub developed: Poly,
    pub reduced: Option<Poly>,
}

impl Expression {
    /// The reduced form when there is one, else the developed form.
    pub fn best(&self) -> &Poly {
        self.reduced.as_ref().unwrap_or(&self.developed)
    }
}

/// Expression name from kind and 1-based indices: H12, C123; with more than 9 DOF the indices are separated
/// (H1_12). A derivative entry is dP1/dq2 (dP_1/dq_2) or dP1/ddq2 (dP_1/dq'_2, the d of `dtau_ddq`), at any DOF.
pub fn expr_name(kind: ExprKind, index: &[usize], dof: usize) -> String {
    match kind {
        ExprKind::DPDq | ExprKind::DPDdq => format!(
            "dP{}/{}{}",
            index[0] + 1,
            if kind == ExprKind::DPDq { "dq" } else { "ddq" },
            index[1] + 1
        ),
        _ => format!("{}{}", kind.prefix(), indices(index, dof, "_")),
    }
}

/// The LaTeX of an expression name: P_{1}, H_{12}, C_{123}, h_{G,2}; past 9 DOF the indices are separated
/// (H_{1,12}) exactly where `expr_name` separates them (H1_12), whatever the indices' values.
pub fn latex_name(kind: ExprKind, index: &[usize], dof: usize) -> String {
    let ix = indices(index, dof, ",");
    match kind {
        ExprKind::HG => format!("h_{{G,{ix}}}"),
        ExprKind::DPDq => format!(
            "\\frac{{\\partial P_{{{}}}}}{{\\partial q_{{{}}}}}",
            index[0] + 1,
            index[1] + 1
        ),
        ExprKind::DPDdq => format!(
            "\\frac{{\\partial P_{{{}}}}}{{\\partial \\dot{{q}}_{{{}}}}}",
            index[0] + 1,
            index[1] + 1
        ),
        k => format!("{}_{{{ix}}}", k.prefix()),
    }
}

/// The 1-based indices of a name, joined by `sep` past 9 DOF (where "H123" would be ambiguous), else run
/// together: the one rule of every name formatter.
fn indices(index: &[usize], dof: usize, sep: &str) -> String {
    let parts: Vec<String> = index.iter().map(|i| (i + 1).to_string()).collect();
    parts.join(if dof > 9 { sep } else { "" })
}

/// Expression name back to kind and 0-based indices (the inverse of `expr_name`); None when it names no
/// expression of a model with `dof` DOF.
pub fn parse_name(name: &str, dof: usize) -> Option<(ExprKind, Vec<usize>)> {
    if let Some(rest) = name.strip_prefix("dP") {
        return parse_derivative(rest, dof);
    }
    let (kind, rest) = [
        ExprKind::HG,
        ExprKind::P,
        ExprKind::H,
        ExprKind::C,
        ExprKind::B,
    ]
    .into_iter()
    .find_map(|k| name.strip_prefix(k.prefix()).map(|r| (k, r)))?;
    let parts: Vec<&str> = if dof > 9 {
        rest.split('_').collect()
    } else {
        rest.char_indices()
            .map(|(i, c)| &rest[i..i + c.len_utf8()])
            .collect()
    };
    let index: Vec<usize> = parts
        .iter()
        .map(|p| match p.parse::<usize>() {
            Ok(v) if (1..=dof).contains(&v) && !p.starts_with('0') => Some(v - 1),
            _ => None,
        })
        .collect::<Option<_>>()?;
    let ok = match kind {
        ExprKind::P | ExprKind::HG => index.len() == 1,
        ExprKind::H => index.len() == 2 && index[0] <= index[1],
        ExprKind::C => index.len() == 3 && index[1] <= index[2],
        // the row index is checked against the closure by the model
        ExprKind::B => index.len() == 2,
        ExprKind::DPDq | ExprKind::DPDdq => false, // named dP1/dq2, parsed above
    };
    ok.then_some((kind, index))
}

/// `1/dq2` or `1/ddq2` (after `dP`) to the derivative entry's kind and 0-based (i, j).
fn parse_derivative(rest: &str, dof: usize) -> Option<(ExprKind, Vec<usize>)> {
    let (i, rest) = rest.split_once('/')?;
    let (kind, j) = match rest.strip_prefix("ddq") {
        Some(j) => (ExprKind::DPDdq, j),
        None => (ExprKind::DPDq, rest.strip_prefix("dq")?),
    };
    let one = |p: &str| match p.parse::<usize>() {
        Ok(v)
            if (1..=dof).contains(&v)
                && p.bytes().all(|b| b.is_ascii_digit())
                && !p.starts_with('0') =>
        {
            Some(v - 1)
        }
        _ => None,
    };
    Some((kind, vec![one(i)?, one(j)?]))
}

/// Number of expressions of each kind for `dof` DOF: P and h_G n, H n(n+1)/2, C n^2(n+1)/2 (B: see
/// `Model::count`, it depends on the closure's rows).
pub fn count(kind: ExprKind, dof: usize) -> usize {
    match kind {
        ExprKind::B => 0,
        ExprKind::P | ExprKind::HG => dof,
        ExprKind::H => dof * (dof + 1) / 2,
        ExprKind::C => dof * dof * (dof + 1) / 2,
        ExprKind::DPDq | ExprKind::DPDdq => dof * dof,
    }
}

/// dp/dx for x a joint position `Var::Q(j)` or velocity `Var::Dq(j)`, by the product rule on each addend: a
/// factor x^d gives d x^(d-1); sin(a) gives a_j cos(a) and cos(a) gives -a_j sin(a) when the angle a has the
/// term a_j q_j (a revolute joint enters only through its sines and cosines, a mimic joint with its multiplier).
/// sgn q' is constant where it is differentiable. Err(size) when the result would pass `max_addends`.
pub fn partial(
    p: &Poly,
    symbols: &mut Symbols,
    x: Var,
    max_addends: usize,
) -> std::result::Result<Poly, usize> {
    let j = match x {
        Var::Q(j) | Var::Dq(j) => j,
        _ => return Ok(Poly::zero()),
    };
    let id = symbols.intern_lookup(x);
    let mut acc = crate::expr::poly::Accumulator::default();
    for (m, k) in &p.terms {
        for (v, d) in m.factors() {
            let (coef, partner) = match *symbols.var(v) {
                _ if Some(v) == id => (f64::from(d), None),
                Var::Sin(a) | Var::Cos(a) if matches!(x, Var::Q(_)) => {
                    let Some(&(_, c)) = symbols.angle(a).terms.iter().find(|t| t.0 == j) else {
                        continue;
                    };
                    let sine = matches!(symbols.var(v), Var::Sin(_));
                    let partner = symbols.intern(if sine { Var::Cos(a) } else { Var::Sin(a) });
                    let sign = if sine { 1.0 } else { -1.0 };
                    (sign * c * f64::from(d), Some(partner))
                }
                _ => continue,
            };
            let Some(mut rest) = m.divide(v, 1) else {
                continue;
            };
            if let Some(w) = partner {
                rest = rest.mul(&Mono::var(w, 1));
            }
            acc.add(rest, k * coef);
            if acc.len() > max_addends {
                return Err(acc.len());
            }
        }
    }
    Ok(acc.finish())
}

/// The rates in an addend: the q'' factor (at most one), the q' factors with degrees, and the rest.
pub fn rates(m: &Mono, symbols: &Symbols) -> (Option<usize>, Vec<(usize, u32)>, Mono) {
    let mut ddq = None;
    let mut dq: Vec<(usize, u32)> = Vec::new();
    let mut rest: Vec<(u32, u32)> = Vec::new();
    for (v, d) in m.factors() {
        match *symbols.var(v) {
            Var::Ddq(j) => ddq = Some(j as usize),
            Var::Dq(j) => dq.push((j as usize, d)),
            _ => rest.push((v, d)),
        }
    }
    (ddq, dq, Mono::from_factors(rest))
}

/// All expressions in the model's order: P_i, H_ij (i <= j), C_ijk (j <= k), h_G,i.
pub fn split(p: Vec<Poly>, symbols: &Symbols) -> Vec<Expression> {
    let n = p.len();
    let mut h = vec![vec![Vec::new(); n]; n];
    let mut c = vec![vec![vec![Vec::new(); n]; n]; n];
    let mut g = vec![Vec::new(); n];
    for (i, pi) in p.iter().enumerate() {
        for (m, k) in &pi.terms {
            let (ddq, dq, mono) = rates(m, symbols);
            match (ddq, dq.as_slice()) {
                (Some(j), []) => h[i][j].push((mono, *k)),
                (None, [(j, 2)]) => c[i][*j][*j].push((mono, *k)),
                (None, [(j, 1), (l, 1)]) => c[i][*j.min(l)][*j.max(l)].push((mono, *k)),
                (None, []) => g[i].push((mono, *k)),
                // not produced by the recursion (P is linear in q'' and quadratic in q'); kept whole in h_G
                _ => g[i].push((m.clone(), *k)),
            }
        }
    }
    let mut out = Vec::new();
    let mk = |kind, index: Vec<usize>, developed: Poly| Expression {
        name: expr_name(kind, &index, n),
        kind,
        index,
        developed,
        reduced: None,
    };
    for (i, pi) in p.into_iter().enumerate() {
        out.push(mk(ExprKind::P, vec![i], pi));
    }
    for i in 0..n {
        for j in i..n {
            out.push(mk(
                ExprKind::H,
                vec![i, j],
                Poly::from_terms(std::mem::take(&mut h[i][j])),
            ));
        }
    }
    for i in 0..n {
        for j in 0..n {
            for k in j..n {
                out.push(mk(
                    ExprKind::C,
                    vec![i, j, k],
                    Poly::from_terms(std::mem::take(&mut c[i][j][k])),
                ));
            }
        }
    }
    for (i, gi) in g.into_iter().enumerate() {
        out.push(mk(ExprKind::HG, vec![i], Poly::from_terms(gi)));
    }
    out
}

/// The addends of `p` whose rates are exactly `ddq` and `dq`, with those rates taken out.
pub fn rate_part(p: &Poly, symbols: &Symbols, ddq: Option<usize>, dq: &[(usize, u32)]) -> Poly {
    let mut want: Vec<(usize, u32)> = dq.to_vec();
    crate::rules::sort::sort(&mut want);
    let terms: Vec<(Mono, f64)> = p
        .terms
        .iter()
        .filter_map(|(m, k)| {
            let (d2, mut d1, rest) = rates(m, symbols);
            crate::rules::sort::sort(&mut d1);
            (d2 == ddq && d1 == want).then_some((rest, *k))
        })
        .collect();
    Poly::from_terms(terms)
}

/// The expressions of row i read off a developed P_i: P_i itself, H_ij (named with i <= j), C_ijk, h_G,i.
pub fn split_row(i: usize, p: Poly, n: usize, symbols: &Symbols) -> Vec<Expression> {
    let mut h = vec![Vec::new(); n];
    let mut c = vec![vec![Vec::new(); n]; n];
    let mut g = Vec::new();
    for (m, k) in &p.terms {
        let (ddq, dq, mono) = rates(m, symbols);
        match (ddq, dq.as_slice()) {
            (Some(j), []) => h[j].push((mono, *k)),
            (None, [(j, 2)]) => c[*j][*j].push((mono, *k)),
            (None, [(j, 1), (l, 1)]) => c[*j.min(l)][*j.max(l)].push((mono, *k)),
            (None, []) => g.push((mono, *k)),
            _ => g.push((m.clone(), *k)),
        }
    }
    let mk = |kind, index: Vec<usize>, developed: Poly| Expression {
        name: expr_name(kind, &index, n),
        kind,
        index,
        developed,
        reduced: None,
    };
    let mut out = vec![mk(ExprKind::P, vec![i], p.clone())];
    for (j, hj) in h.into_iter().enumerate() {
        out.push(mk(
            ExprKind::H,
            vec![i.min(j), i.max(j)],
            Poly::from_terms(hj),
        ));
    }
    for (j, cj) in c.into_iter().enumerate() {
        for (k, cjk) in cj.into_iter().enumerate().skip(j) {
            out.push(mk(ExprKind::C, vec![i, j, k], Poly::from_terms(cjk)));
        }
    }
    out.push(mk(ExprKind::HG, vec![i], Poly::from_terms(g)));
    out
}
