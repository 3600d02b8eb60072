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
}

impl ExprKind {
    pub fn prefix(self) -> &'static str {
        match self {
            ExprKind::P => "P",
            ExprKind::H => "H",
            ExprKind::C => "C",
            ExprKind::HG => "hG",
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
    let parts: Vec<String> = index.iter().map(|i| (i + 1).to_string()).collect();
    let sep = if dof > 9 { "_" } else { "" };
    format!("{}{}", kind.prefix(), parts.join(sep))
}

/// All expressions in the model's order: P_i, H_ij (i <= j), C_ijk (j <= k), h_G,i.
pub fn split(p: Vec<Poly>, symbols: &Symbols) -> Vec<Expression> {
    let n = p.len();
    let mut h = vec![vec![Vec::new(); n]; n];
    let mut c = vec![vec![vec![Vec::new(); n]; n]; n];
    let mut g = vec![Vec::new(); n];
    for (i, pi) in p.iter().enumerate() {
        for (m, k) in &pi.terms {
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
            let mono = Mono::from_factors(rest);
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
