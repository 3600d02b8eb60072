//! Phase 2: the fully developed analytic expressions. P_i is the graph developed into polynomial form; H_ij,
//! C_ijk and h_G,i are read off it by degree in q' and q'' (P is linear in q'', quadratic in q', never both).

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

    pub fn prefix(self) -> &'static str {
        match self {
            ExprKind::P => "P",
            ExprKind::H => "H",
            ExprKind::C => "C",
            ExprKind::HG => "hG",
            ExprKind::B => "B",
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

/// Expression name from kind and 1-based indices: H12, C123; with more than 9 DOF the indices are separated (H1_12).
pub fn expr_name(kind: ExprKind, index: &[usize], dof: usize) -> String {
    format!("{}{}", kind.prefix(), indices(index, dof, "_"))
}

/// The LaTeX of an expression name: P_{1}, H_{12}, C_{123}, h_{G,2}; past 9 DOF the indices are separated
/// (H_{1,12}) exactly where `expr_name` separates them (H1_12), whatever the indices' values.
pub fn latex_name(kind: ExprKind, index: &[usize], dof: usize) -> String {
    let ix = indices(index, dof, ",");
    match kind {
        ExprKind::HG => format!("h_{{G,{ix}}}"),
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
    };
    ok.then_some((kind, index))
}

/// Number of expressions of each kind for `dof` DOF: P and h_G n, H n(n+1)/2, C n^2(n+1)/2 (B: see
/// `Model::count`, it depends on the closure's rows).
pub fn count(kind: ExprKind, dof: usize) -> usize {
    match kind {
        ExprKind::B => 0,
        ExprKind::P | ExprKind::HG => dof,
        ExprKind::H => dof * (dof + 1) / 2,
        ExprKind::C => dof * dof * (dof + 1) / 2,
    }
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
    want.sort_unstable();
    let terms: Vec<(Mono, f64)> = p
        .terms
        .iter()
        .filter_map(|(m, k)| {
            let (d2, mut d1, rest) = rates(m, symbols);
            d1.sort_unstable();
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
