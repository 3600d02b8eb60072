//! Identification: the regressor Y(q, q', q'') with P = Y theta for the standard inertial parameters (XX, XY,
//! XZ, YY, YZ, ZZ about the body-frame origin, MX, MY, MZ, M per moving body, in that order), and the base
//! parameters: the identifiable combinations, found by the numerical rank of Y stacked over random states
//! (greedy in parameter order, so a later body's parameters are grouped into earlier ones as in Gautier-Khalil's
//! rules), with Y_b = the base columns of Y and theta_b = theta_base + K theta_dependent; and the substitution
//! that writes the model in base parameters (`Options::base_params`).

use crate::error::{Error, Result};
use crate::expr::Var;
use crate::forms::{Output, OutputCode};
use crate::graph::{Graph, NodeId};
use crate::model::Model;
use crate::newton_euler;
use crate::recursive::recursive_code;
use crate::robot::Robot;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// Random states the regressor is stacked over for the rank.
pub const RANK_STATES: usize = 200;
/// A column is independent of the ones kept when its normalised residual is above this.
const RANK_TOL: f64 = 1e-8;
/// Coefficients of a grouping this small are rounding.
const COEF_TOL: f64 = 1e-10;
/// A dependent column must be its grouping's combination of the kept columns to this (relative residual over
/// the stacked states); above it the grouping would not be exact and is refused.
const GROUPING_TOL: f64 = 1e-7;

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
    /// Largest relative residual of a dependent column against its combination of kept columns, over the
    /// stacked states (rounding, ~1e-13: the groupings are exact).
    pub grouping_residual: f64,
    #[serde(skip)]
    pub regressor: OutputCode,
    #[serde(skip)]
    pub base_regressor: OutputCode,
}

/// How a model in base parameters reads its inertial parameters. By the greedy selection, base parameter k's
/// column of Y_b is the column of the standard parameter it keeps, and every other column of Y is a combination
/// of those (Y_dep = Y_b K, checked to `GROUPING_TOL`), so P = Y theta = Y_b theta_b for every theta with
/// theta_b = theta_kept + K theta_dep. Y does not depend on theta, so the recursion with each kept standard
/// parameter renamed to its base parameter and every other inertial parameter set to zero computes
/// Y_b theta_b exactly: that is the model in base parameters.
#[derive(Clone, Debug, Serialize)]
pub struct BaseSubstitution {
    /// For each standard parameter (10 per moving body, in order): the base parameter in its place, or None
    /// (the parameter is grouped into a base one, or does not affect P, and is set to zero).
    pub slot: Vec<Option<usize>>,
    /// The base parameters, with their definitions.
    pub base: Vec<BaseParam>,
    /// Their values from the URDF (theta_b).
    pub values: Vec<f64>,
    /// The standard parameters' names (what the definitions refer to).
    pub standard: Vec<String>,
}

impl Identification {
    /// The substitution that writes a model in these base parameters.
    pub fn substitution(&self) -> BaseSubstitution {
        let mut slot = vec![None; self.params.len()];
        for (k, b) in self.base.iter().enumerate() {
            slot[b.keeps] = Some(k);
        }
        BaseSubstitution {
            slot,
            base: self.base.clone(),
            values: self.base_values(&self.values),
            standard: self.params.clone(),
        }
    }

    /// theta_b from the standard parameters.
    pub fn base_values(&self, theta: &[f64]) -> Vec<f64> {
        self.base
            .iter()
            .map(|b| b.terms.iter().map(|&(j, k)| k * theta[j]).sum())
            .collect()
    }
}

/// The regressor graph, its entries (row-major), the parameter names and their URDF values.
type RegressorGraph = (Graph, Vec<NodeId>, Vec<String>, Vec<f64>);

/// Y as a graph over the model's variables, computed in the body frames of `robot` (the model's own or another
/// of its framings): entries row-major (DOF x 10 per body), the parameter names and values. Built on a
/// symbolic copy of the recursion, differentiated by each inertial parameter (P is linear in them), with g at
/// its value. None when that framing needs a variable the model's symbols do not have.
fn regressor_graph(model: &Model, robot: &Robot) -> Option<RegressorGraph> {
    let n = model.dof();
    // the standard parameters, 0..10 n then g, whatever the model's own parameters are (none, the standard
    // ones under the same indices, or base ones); they are all specialised away below
    let mut s = model.symbols.clone();
    s.param_names.clear();
    s.base = None;
    let ne = newton_euler::build(robot, true, true, &mut s);
    let np = 10 * robot.bodies.len();
    let names: Vec<String> = s.param_names[..np].to_vec();
    // the URDF values, straight from the bodies (the same numbers the symbolic recursion registered)
    let values: Vec<f64> = robot
        .bodies
        .iter()
        .flat_map(|b| b.parameters().as_array())
        .collect();
    let gnorm = robot.gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut g = ne.graph;
    let mut entries = vec![0 as NodeId; n * np];
    for j in 0..np {
        let v = s.intern(Var::Param(j as u32));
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
    let same = g.nodes.iter().all(|node| match node {
        crate::graph::Node::Var(v) => {
            (*v as usize) < model.symbols.len() && model.symbols.var(*v) == s.var(*v)
        }
        _ => true,
    });
    same.then_some((g, entries, names, values))
}

/// The framings Y may be computed in: the model's own, then those of its other framings whose parameters are
/// the same (every body's the URDF frame's, as in the model), so that each column means the same parameter.
fn framings(model: &Model) -> Vec<&Robot> {
    let urdf_params = |r: &Robot| {
        r.bodies
            .iter()
            .all(|b| b.frame.as_ref().is_none_or(|f| f.urdf_parameters))
    };
    let mut out = vec![&model.robot];
    if urdf_params(&model.robot) {
        out.extend(model.frame_alternatives.iter().filter(|r| urdf_params(r)));
    }
    out
}

/// The columns `cols` of Y (all of them: None) in whichever framing computes them with the fewest operations
/// (`recursive::cheaper`); `graphs` are Y in each framing.
fn cheapest(
    out: Output,
    graphs: &[RegressorGraph],
    cols: Option<&[usize]>,
    model: &Model,
) -> OutputCode {
    let n = model.dof();
    let mut best: Option<OutputCode> = None;
    for (g, entries, names, _) in graphs {
        let np = names.len();
        let nodes: Vec<NodeId> = match cols {
            None => entries.clone(),
            Some(c) => (0..n)
                .flat_map(|i| c.iter().map(move |&j| entries[i * np + j]))
                .collect(),
        };
        let code = recursive_code(out, g, &nodes, &model.symbols);
        let better = match (
            &best,
            code.recursive,
            best.as_ref().and_then(|b| b.recursive),
        ) {
            (None, _, _) => true,
            (Some(_), Some(c), Some(b)) => !crate::recursive::cheaper(b, c),
            _ => false,
        };
        if better {
            best = Some(code);
        }
    }
    best.expect("the model's own framing always gives Y")
}

/// The model written in base parameters (what `generate` gives with `Options::base_params`): its robot's
/// recursions over the base parameters of its own regressor, unreduced. A model in base parameters already is
/// returned as it is.
pub fn in_base_parameters(model: &Model) -> Result<Model> {
    if model.symbols.base.is_some() {
        return Ok(model.clone());
    }
    let id = identify(model)?;
    let mut symbols = crate::expr::Symbols::default();
    symbols.base = Some(std::sync::Arc::new(id.substitution()));
    let options = crate::model::Options {
        base_params: true,
        ..model.options.clone()
    };
    let alternatives = crate::model::alternatives_for(model.frame_alternatives.clone(), &options);
    let mut m = crate::model::graph_of(model.robot.clone(), alternatives, &options, symbols)?;
    m.outputs = m.recursive_forms();
    Ok(m)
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
    let graphs: Vec<RegressorGraph> = framings(model)
        .into_iter()
        .filter_map(|r| regressor_graph(model, r))
        .collect();
    let Some((g, entries, names, values)) = graphs.first() else {
        return Err(Error::Argument(
            "internal: the regressor uses a variable the model does not have".into(),
        ));
    };
    let np = names.len();
    // stacked regressor over random states, columns normalised
    let sts = states(n, RANK_STATES);
    let mut w = DMatrix::<f64>::zeros(n * sts.len(), np);
    for (k, [q, dq, ddq]) in sts.iter().enumerate() {
        let vals = model.symbols.values(q, dq, ddq, &model.param_values);
        let y = g.eval(entries, &vals);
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
    let mut grouping_residual = 0.0f64;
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
        // the grouping is exact only if the column is that combination of the kept ones
        let residual = (&yb * &k - &col).norm() / norms[j];
        if residual > GROUPING_TOL {
            return Err(Error::Argument(format!(
                "identification: parameter {} is not a combination of the base parameters (residual {residual:.1e}); the \
                 regressor is ill-conditioned at the random states",
                names[j]
            )));
        }
        grouping_residual = grouping_residual.max(residual);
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
    Ok(Identification {
        rank: kept.len(),
        grouping_residual,
        regressor: cheapest(Output::Y, &graphs, None, model),
        base_regressor: cheapest(Output::Yb, &graphs, Some(&kept), model),
        params: names.clone(),
        values: values.clone(),
        base,
        unidentifiable,
    })
}
