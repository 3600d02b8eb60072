//! Identification: the regressor Y(q, q', q'') with P = Y theta for the standard inertial parameters (XX, XY,
//! XZ, YY, YZ, ZZ about the body-frame origin, MX, MY, MZ, M per moving body, in that order), and the base
//! parameters: the identifiable combinations, found by the numerical rank of Y stacked over random states
//! (greedy in parameter order, so a later body's parameters are grouped into earlier ones as in Gautier-Khalil's
//! rules), with Y_b = the base columns of Y and theta_b = theta_base + K theta_dependent.

use crate::error::{Error, Result};
use crate::expr::Var;
use crate::forms::{Output, OutputCode};
use crate::graph::{Graph, NodeId};
use crate::model::Model;
use crate::newton_euler;
use crate::recursive::recursive_code;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// Random states the regressor is stacked over for the rank.
pub const RANK_STATES: usize = 200;
/// A column is independent of the ones kept when its normalised residual is above this.
const RANK_TOL: f64 = 1e-8;
/// Coefficients of a grouping this small are rounding.
const COEF_TOL: f64 = 1e-10;

/// One base parameter: `name` = sum of coefficient x standard parameter.
#[derive(Clone, Debug, Serialize)]
pub struct BaseParam {
    pub name: String,
    /// Index of the standard parameter it keeps.
    pub keeps: usize,
    /// (standard parameter index, coefficient), the kept one first with coefficient 1.
    pub terms: Vec<(usize, f64)>,
    /// As text: `ZZ2R = ZZ2 + 0.185 M3 + ...`.
    pub text: String,
}

/// The identification model of a robot.
#[derive(Clone, Debug, Serialize)]
pub struct Identification {
    /// Standard parameter names, in order (10 per moving body).
    pub params: Vec<String>,
    /// Their values from the URDF.
    pub values: Vec<f64>,
    pub base: Vec<BaseParam>,
    /// Standard parameters that do not affect P at all.
    pub unidentifiable: Vec<String>,
    /// Numerical rank of the stacked regressor (= the number of base parameters).
    pub rank: usize,
    #[serde(skip)]
    pub regressor: OutputCode,
    #[serde(skip)]
    pub base_regressor: OutputCode,
}

impl Identification {
    /// theta_b from the standard parameters.
    pub fn base_values(&self, theta: &[f64]) -> Vec<f64> {
        self.base
            .iter()
            .map(|b| b.terms.iter().map(|&(j, k)| k * theta[j]).sum())
            .collect()
    }
}

/// Y as a graph over the model's variables: entries row-major (DOF x 10 per body), its parameter names and
/// values. Built on a symbolic copy of the recursion, differentiated by each inertial parameter (P is linear
/// in them), with g at its value.
/// The regressor graph, its entries (row-major), the parameter names and their URDF values.
type RegressorGraph = (Graph, Vec<NodeId>, Vec<String>, Vec<f64>);

fn regressor_graph(model: &Model) -> Result<RegressorGraph> {
    let n = model.dof();
    let mut s = model.symbols.clone();
    let first = s.param_names.len();
    let ne = newton_euler::build(&model.robot, true, true, &mut s);
    // in a symbolic model the parameters exist already (the same names, so the same indices)
    let start = if model.options.symbolic { 0 } else { first };
    let np = 10 * model.robot.bodies.len();
    let names: Vec<String> = s.param_names[start..start + np].to_vec();
    // the URDF values, straight from the bodies (the same numbers the symbolic recursion registered)
    let values: Vec<f64> = model
        .robot
        .bodies
        .iter()
        .flat_map(|b| b.parameters().as_array())
        .collect();
    let gnorm = model
        .robot
        .gravity
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    let mut g = ne.graph;
    let mut entries = vec![0 as NodeId; n * np];
    for j in 0..np {
        let v = s.intern(Var::Param((start + j) as u32));
        let d = g.derivative(&ne.tau, v, &s);
        for i in 0..n {
            entries[i * np + j] = d[i];
        }
    }
    let sym = &s;
    let (g, entries) = g.specialise(&entries, sym, |v| match *sym.var(v) {
        Var::Param(_) => Some(gnorm),
        _ => None,
    });
    // every variable left must mean the same in the model's own symbols
    for node in &g.nodes {
        if let crate::graph::Node::Var(v) = node {
            let same = (*v as usize) < model.symbols.len() && model.symbols.var(*v) == s.var(*v);
            if !same {
                return Err(Error::Argument(
                    "internal: the regressor uses a variable the model does not have".into(),
                ));
            }
        }
    }
    Ok((g, entries, names, values))
}

/// Deterministic states for the rank (xorshift).
fn states(n: usize, count: usize) -> Vec<[Vec<f64>; 3]> {
    let mut x = 0x2545_f491_4f6c_dd1du64;
    let mut next = |a: f64| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        a * ((x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0)
    };
    (0..count)
        .map(|_| {
            [
                (0..n).map(|_| next(std::f64::consts::PI)).collect(),
                (0..n).map(|_| next(2.0)).collect(),
                (0..n).map(|_| next(3.0)).collect(),
            ]
        })
        .collect()
}

fn coef_text(k: f64) -> String {
    let t = format!("{:.6}", k.abs());
    let t = t.trim_end_matches('0').trim_end_matches('.').to_string();
    if t.is_empty() {
        format!("{:e}", k.abs())
    } else {
        t
    }
}

/// The regressor, the base parameters and the base regressor of a model.
pub fn identify(model: &Model) -> Result<Identification> {
    let n = model.dof();
    let (g, entries, names, values) = regressor_graph(model)?;
    let np = names.len();
    // stacked regressor over random states, columns normalised
    let sts = states(n, RANK_STATES);
    let mut w = DMatrix::<f64>::zeros(n * sts.len(), np);
    for (k, [q, dq, ddq]) in sts.iter().enumerate() {
        let vals = model.symbols.values(q, dq, ddq, &model.param_values);
        let y = g.eval(&entries, &vals);
        for i in 0..n {
            for j in 0..np {
                w[(k * n + i, j)] = y[i * np + j];
            }
        }
    }
    let norms: Vec<f64> = (0..np).map(|j| w.column(j).norm()).collect();
    let big = norms.iter().fold(0.0f64, |a, &b| a.max(b));
    // greedy in parameter order: keep a column when it is independent of the kept ones
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let mut kept: Vec<usize> = Vec::new();
    let mut unidentifiable = Vec::new();
    for j in 0..np {
        if norms[j] <= RANK_TOL * big {
            unidentifiable.push(names[j].clone());
            continue;
        }
        let mut v = w.column(j) / norms[j];
        for b in &basis {
            let d = b.dot(&v);
            v -= b * d;
        }
        let r = v.norm();
        if r > RANK_TOL.sqrt() {
            basis.push(v / r);
            kept.push(j);
        }
    }
    // K: the dependent columns as combinations of the kept ones (least squares, exact up to rounding)
    let yb = DMatrix::from_fn(w.nrows(), kept.len(), |r, c| w[(r, kept[c])]);
    let qr = yb.clone().qr();
    let mut terms: Vec<Vec<(usize, f64)>> = kept.iter().map(|&j| vec![(j, 1.0)]).collect();
    for j in 0..np {
        if kept.contains(&j) || norms[j] <= RANK_TOL * big {
            continue;
        }
        let col = w.column(j).into_owned();
        let rhs = qr.q().transpose() * &col;
        let k = qr
            .r()
            .solve_upper_triangular(&rhs)
            .ok_or_else(|| Error::Argument("internal: base regressor is singular".into()))?;
        for (c, &kc) in k.iter().enumerate() {
            if kc.abs() > COEF_TOL * (1.0 + norms[j] / norms[kept[c]]) {
                terms[c].push((j, kc));
            }
        }
    }
    let base: Vec<BaseParam> = kept
        .iter()
        .zip(terms)
        .map(|(&j, t)| {
            let name = if t.len() > 1 {
                format!("{}R", names[j])
            } else {
                names[j].clone()
            };
            let mut text = format!("{name} = {}", names[j]);
            for &(p, k) in &t[1..] {
                text += &format!(
                    " {} {} {}",
                    if k < 0.0 { "-" } else { "+" },
                    coef_text(k),
                    names[p]
                );
            }
            BaseParam {
                name,
                keeps: j,
                terms: t,
                text,
            }
        })
        .collect();
    let yb_nodes: Vec<NodeId> = (0..n)
        .flat_map(|i| kept.iter().map(move |&j| (i, j)))
        .map(|(i, j)| entries[i * np + j])
        .collect();
    Ok(Identification {
        rank: kept.len(),
        regressor: recursive_code(Output::Y, &g, &entries, &model.symbols),
        base_regressor: recursive_code(Output::Yb, &g, &yb_nodes, &model.symbols),
        params: names,
        values,
        base,
        unidentifiable,
    })
}
