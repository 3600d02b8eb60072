//! Identification: the regressor Y(q, q', q'') with P = Y theta for the standard inertial parameters (XX, XY,
//! XZ, YY, YZ, ZZ about the body-frame origin, MX, MY, MZ, M per moving body, in that order), and the base
//! parameters, the identifiable combinations: by default Gautier-Khalil's grouping rules in closed form on the
//! internal frames (`grouping`), completed by the numerical rank of what they leave and written in the model's
//! parameters through the frames' parameter map; or the numerical rank alone (greedy in parameter order, so a
//! later body's parameters are grouped into earlier ones as the rules would). Y_b is the derivative of the
//! recursion in base parameters (`Options::base_params`), and theta_b = G theta.

pub mod estimate;
pub mod excitation;
pub mod grouping;
pub mod parameter_map;
pub mod regressor;

use crate::expr::{Var, VarId};
use crate::graph::{Graph, NodeId};
use crate::model::{Grouping, Model};
use crate::recursion::forms::{Output, OutputCode};
use crate::recursion::newton_euler;
use crate::recursion::recursive::recursive_code;
use crate::robot::{Mat3, Robot, Vec3};
use crate::rules::error::{Error, Result};
use crate::rules::numeric::{GROUPING_COEF_TOL, GROUPING_TOL, MAP_TOL, RANK_TOL};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::sync::Arc;

pub use crate::recursion::base_params::{BaseParam, BaseSubstitution, Source};
pub use crate::rules::limits::RANK_STATES;
use crate::rules::limits::{COMPETE_MIN_STATES, COMPETE_ROWS_PER_COLUMN};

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
    /// How the base parameters were found (the rules fall back to the rank where they do not apply).
    pub grouping: Grouping,
    /// Largest relative residual of Y theta - Y_b theta_b over the stacked states, column by column of Y
    /// (rounding, ~1e-13: the groupings are exact).
    pub grouping_residual: f64,
    #[serde(skip)]
    pub regressor: OutputCode,
    #[serde(skip)]
    pub base_regressor: OutputCode,
    #[serde(skip)]
    substitution: BaseSubstitution,
}

impl Identification {
    /// The base parameters as the front ends show them (JSON): rank, standard and unidentifiable parameter
    /// names, how they were grouped, and each base parameter's name, definition and terms by standard
    /// parameter name. `values_inline`: each base parameter carries its URDF value (the JS result); otherwise
    /// the values are one list beside them, with the grouping's residual (the CLI's `stats --json`).
    pub fn base_parameters_json(&self, values_inline: bool) -> serde_json::Value {
        let values = self.base_values(&self.values);
        let base: Vec<serde_json::Value> = self
            .base
            .iter()
            .zip(&values)
            .map(|(b, v)| {
                let terms: Vec<serde_json::Value> = b
                    .terms
                    .iter()
                    .map(|(j, k)| serde_json::json!([self.params[*j], k]))
                    .collect();
                let mut e = serde_json::json!({
                    "name": b.name, "text": b.text, "source": b.source, "terms": terms,
                });
                if values_inline {
                    e["value"] = serde_json::json!(v);
                }
                e
            })
            .collect();
        let mut out = serde_json::json!({
            "rank": self.rank, "standard": self.params, "unidentifiable": self.unidentifiable,
            "grouping": self.grouping, "base": base,
        });
        if !values_inline {
            out["grouping_residual"] = serde_json::json!(self.grouping_residual);
            out["values"] = serde_json::json!(values);
        }
        out
    }

    /// The substitution that writes a model in these base parameters.
    pub fn substitution(&self) -> BaseSubstitution {
        self.substitution.clone()
    }

    /// How the base parameters were found, in words.
    pub fn method_text(&self) -> String {
        let rank = format!("numerical rank of the regressor over {RANK_STATES} random states");
        match self.grouping {
            Grouping::Rules => format!(
                "Gautier-Khalil's grouping rules in closed form on the internal frames, then the {rank} \
                 (dropping what has no effect; {} definitions completed by it)",
                self.base.iter().filter(|b| b.source == Source::Rank).count()
            ),
            Grouping::Rank => rank,
        }
    }

    /// theta_b from the standard parameters.
    pub fn base_values(&self, theta: &[f64]) -> Vec<f64> {
        values_of(&self.base, theta)
    }
}

fn values_of(base: &[BaseParam], theta: &[f64]) -> Vec<f64> {
    base.iter()
        .map(|b| b.terms.iter().map(|&(j, k)| k * theta[j]).sum())
        .collect()
}

/// The regressor graph, its entries (row-major), the parameter names and their values.
type RegressorGraph = (Graph, Vec<NodeId>, Vec<String>, Vec<f64>);

/// How Y's entries are differentiated out of the recursion: a forward sweep per parameter (the graph the
/// regressor's code is written from) or a reverse sweep per row, one sweep for all parameters (the graph only
/// evaluated, for the rank and the grouping: about a tenth of the sweeps for the same values).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sweep {
    Columns,
    Rows,
}

/// Y as a graph over the model's variables, computed in the body frames of `robot` (the model's own or another
/// of its framings): entries row-major (DOF x parameters), the parameter names and values. The parameters are
/// the standard ones the bodies' parameters are (`Body::parameters`), or with `base` the base parameters (then
/// this is Y_b). Built on a symbolic copy of the recursion, differentiated by the inertial parameters (P is
/// linear in them) as `sweep` says, with g at its value. None when that framing needs a variable the model's
/// symbols do not have.
fn regressor_graph(
    model: &Model,
    robot: &Robot,
    base: Option<Arc<BaseSubstitution>>,
    sweep: Sweep,
) -> Option<RegressorGraph> {
    let n = model.dof();
    // the parameters, then g, whatever the model's own parameters are; all specialised away below
    let mut s = model.symbols.clone();
    s.param_names.clear();
    let mut ne = newton_euler::build(robot, true, true, base.as_deref(), &mut s);
    let mut registered = ne.param_values.clone();
    crate::recursion::joint_terms::add(
        &mut ne.graph,
        &mut s,
        &mut ne.tau,
        robot,
        true,
        base.as_deref(),
        &mut registered,
    );
    let joint = robot.joint_params();
    let (names, values): (Vec<String>, Vec<f64>) = match &base {
        None => (
            s.param_names[..10 * robot.bodies.len()]
                .iter()
                .cloned()
                .chain(joint.iter().map(|p| p.name.clone()))
                .collect(),
            robot
                .bodies
                .iter()
                .flat_map(|b| b.parameters().as_array())
                .chain(joint.iter().map(|p| p.value))
                .collect(),
        ),
        Some(b) => (
            b.base.iter().map(|p| p.name.clone()).collect(),
            b.values.clone(),
        ),
    };
    let np = names.len();
    let gnorm = robot.gravity.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut g = ne.graph;
    let mut vars = Vec::with_capacity(np);
    for name in &names {
        let idx = s.param_names.iter().position(|x| x == name)?;
        vars.push(s.intern(Var::Param(idx as u32)));
    }
    let zero = g.constant(0.0);
    let mut entries = vec![zero; n * np];
    match sweep {
        Sweep::Columns => {
            let part = g.reachable(&ne.tau);
            for (j, &v) in vars.iter().enumerate() {
                let d = g.derivative_over(&part, &ne.tau, v, &s);
                for i in 0..n {
                    entries[i * np + j] = d[i];
                }
            }
        }
        Sweep::Rows => {
            let column: crate::expr::fxhash::FxHashMap<VarId, usize> =
                vars.iter().enumerate().map(|(j, &v)| (v, j)).collect();
            for i in 0..n {
                for (v, a) in g.adjoints(ne.tau[i], crate::graph::deps::PARAM) {
                    if let Some(&j) = column.get(&v) {
                        entries[i * np + j] = a;
                    }
                }
            }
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
pub(crate) fn framings(model: &Model) -> Vec<&Robot> {
    let mut out = vec![&model.robot];
    if urdf_parameters(&model.robot) {
        out.extend(
            model
                .frame_alternatives
                .iter()
                .filter(|r| urdf_parameters(r)),
        );
    }
    out
}

fn urdf_parameters(r: &Robot) -> bool {
    r.bodies
        .iter()
        .all(|b| b.frame.as_ref().is_none_or(|f| f.urdf_parameters))
}

/// The whole of Y in whichever framing computes it with the fewest operations (`rules::cost::cheaper`).
fn cheapest(out: Output, graphs: &[RegressorGraph], model: &Model) -> OutputCode {
    let mut best: Option<OutputCode> = None;
    for (g, entries, _, _) in graphs {
        let code = recursive_code(out, g, entries, &model.symbols);
        let better = match (best.as_ref().and_then(|b| b.recursive), code.recursive) {
            (None, _) => true,
            (Some(b), Some(c)) => !crate::rules::cost::cheaper(b, c),
            _ => false,
        };
        if better {
            best = Some(code);
        }
    }
    best.expect("the model's own framing always gives Y")
}

/// Y of `graph` stacked over `states` (rows: state by state, DOF by DOF).
fn stacked(model: &Model, graph: &RegressorGraph, states: &[[Vec<f64>; 3]]) -> DMatrix<f64> {
    let n = model.dof();
    let (g, entries, names, _) = graph;
    let np = names.len();
    let points: Vec<Vec<f64>> = states
        .iter()
        .map(|[q, dq, ddq]| {
            // a floating base turned by the state's unused base slots (any orientation will do for the rank)
            let rot = match model.robot.floating {
                Some(_) => {
                    let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + 1.0).sqrt();
                    crate::robot::mat3::quaternion_matrix(
                        q[0] / norm,
                        q[1] / norm,
                        q[2] / norm,
                        1.0 / norm,
                    )
                    .to_vec()
                }
                None => Vec::new(),
            };
            model.symbols.values(q, dq, ddq, &model.param_values, &rot)
        })
        .collect();
    let mut w = DMatrix::<f64>::zeros(n * states.len(), np);
    for (k, y) in g.eval_points(entries, &points).into_iter().enumerate() {
        for i in 0..n {
            for j in 0..np {
                w[(k * n + i, j)] = y[i * np + j];
            }
        }
    }
    w
}

/// The numerical decomposition of the columns `cols` of `w`: greedy in their order, a column is kept when it
/// is independent of the kept ones; every other non-zero column is a combination of the kept ones (least
/// squares, refused unless exact to `GROUPING_TOL`). Returns the kept columns, for each its combination
/// (column, coefficient; itself first with 1); zero columns are neither.
type Decomposition = (Vec<usize>, Vec<Vec<(usize, f64)>>);

fn decompose(w: &DMatrix<f64>, cols: &[usize], names: &[String]) -> Result<Decomposition> {
    let norms: Vec<f64> = (0..w.ncols()).map(|j| w.column(j).norm()).collect();
    let big = cols.iter().fold(0.0f64, |a, &j| a.max(norms[j]));
    let zero = |j: usize| norms[j] <= RANK_TOL * big;
    let mut basis: Vec<DVector<f64>> = Vec::new();
    let mut kept: Vec<usize> = Vec::new();
    for &j in cols {
        if zero(j) {
            continue;
        }
        let mut v = w.column(j) / norms[j];
        for b in &basis {
            let d = b.dot(&v);
            // v - d b in place (the same roundings as v - b * d, without a vector per basis column)
            v.axpy(-d, b, 1.0);
        }
        let r = v.norm();
        if r > RANK_TOL.sqrt() {
            basis.push(v / r);
            kept.push(j);
        }
    }
    let yb = DMatrix::from_fn(w.nrows(), kept.len(), |r, c| w[(r, kept[c])]);
    let qr = yb.clone().qr();
    // Q formed once, if a column needs it: forming it is the dearest part of a solve
    let mut qt = None;
    let mut terms: Vec<Vec<(usize, f64)>> = kept.iter().map(|&j| vec![(j, 1.0)]).collect();
    for &j in cols {
        if kept.contains(&j) || zero(j) {
            continue;
        }
        let col = w.column(j).into_owned();
        let rhs = &*qt.get_or_insert_with(|| qr.q().transpose()) * &col;
        let k = qr
            .r()
            .solve_upper_triangular(&rhs)
            .ok_or_else(|| Error::Argument("internal: base regressor is singular".into()))?;
        let residual = (&yb * &k - &col).norm() / norms[j];
        if residual > GROUPING_TOL {
            return Err(Error::Argument(format!(
                "identification: parameter {} is not a combination of the base parameters (residual {residual:.1e}); the \
                 regressor is ill-conditioned at the random states",
                names[j]
            )));
        }
        for (c, &kc) in k.iter().enumerate() {
            if kc.abs() > GROUPING_COEF_TOL * (1.0 + norms[j] / norms[kept[c]]) {
                terms[c].push((j, kc));
            }
        }
    }
    Ok((kept, terms))
}

/// A base parameter from its definition over the standard parameters.
fn base_param(
    names: &[String],
    keeps: usize,
    grouped: bool,
    mut terms: Vec<(usize, f64)>,
    source: Source,
) -> BaseParam {
    let name = if grouped {
        format!("{}R", names[keeps])
    } else {
        names[keeps].clone()
    };
    // the kept parameter first, then in parameter order
    crate::rules::sort::sort_by_key(&mut terms, |&(j, _)| (j != keeps, j));
    let mut text = format!("{name} =");
    for (i, &(p, k)) in terms.iter().enumerate() {
        let sign = match (i, k < 0.0) {
            (0, false) => "",
            (0, true) => " -",
            (_, false) => " +",
            (_, true) => " -",
        };
        let c = match coef_text(k) {
            one if one == "1" => String::new(),
            t => format!("{t} "),
        };
        text += &format!("{sign} {c}{}", names[p]);
    }
    BaseParam {
        name,
        keeps,
        terms,
        text,
        source,
    }
}

/// The base parameters by the numerical rank alone, over the standard parameters.
fn by_rank(w: &DMatrix<f64>, names: &[String]) -> Result<Vec<BaseParam>> {
    let cols: Vec<usize> = (0..names.len()).collect();
    let (kept, terms) = decompose(w, &cols, names)?;
    Ok(kept
        .iter()
        .zip(terms)
        .map(|(&j, t)| base_param(names, j, t.len() > 1, t, Source::Rank))
        .collect())
}

/// The framing the rules run in: the internal frames of the convention (modified DH / Khalil-Kleinfinger from
/// the joint axes, not the frames the cost search moved to a centre of mass), so that the definitions are the
/// textbook's whatever framing the model computes in; the model's own frames when its parameters are its
/// internal frames' (`Options::internal_parameters`).
fn rules_framing(model: &Model) -> Robot {
    if urdf_parameters(&model.robot) {
        crate::robot::frames::convention(&model.robot)
    } else {
        model.robot.clone()
    }
}

/// The rules' base parameters with the factor their slot takes each with, their slots (internal parameters),
/// and the frame of the slots per body.
type RulesFound = (Vec<(BaseParam, f64)>, Vec<usize>, Vec<Option<(Mat3, Vec3)>>);

/// The base parameters by the closed-form rules (`grouping`) in the internal frames, completed by the numerical
/// rank of the columns they keep; written in the standard parameters through each body's parameter map, with
/// the slots of the substitution in the internal frames. None where the rules do not apply.
fn by_rules(
    model: &Model,
    states: &[[Vec<f64>; 3]],
    names: &[String],
) -> Result<Option<RulesFound>> {
    let a = rules_framing(model);
    let Some(rules) = crate::identify::grouping::group(&a) else {
        return Ok(None);
    };
    // Y about the internal frames' own parameters
    let mut own = a.clone();
    for b in &mut own.bodies {
        if let Some(f) = &mut b.frame {
            f.urdf_parameters = false;
        }
    }
    let Some(ya) = regressor_graph(model, &own, None, Sweep::Rows) else {
        return Ok(None);
    };
    let w = stacked(model, &ya, states);
    // the joint parameters after the inertial ones, each its own, but for Khalil's rule: the motor inertia of
    // a revolute joint on the fixed base turns with body 1 about z_1, its column is ZZ_1's (ZZ1R = ZZ1 + Ia1)
    let first_joint = 10 * a.bodies.len();
    let mut defs = rules.defs.clone();
    for (t, p) in a.joint_params().iter().enumerate() {
        let x = first_joint + t;
        defs.push(Some(std::collections::BTreeMap::from([(x, 1.0)])));
        let drives: Vec<usize> = (0..a.bodies.len())
            .filter(|&k| a.bodies[k].drive.dof == p.dof)
            .collect();
        if let ([k], 0) = (drives.as_slice(), p.kind) {
            let body = &a.bodies[*k];
            let zz = 10 * k + 5;
            if body.parent.is_none()
                && body.kind == crate::robot::JointKind::Revolute
                && body.drive.multiplier == 1.0
                && defs[zz].is_some()
            {
                defs[x] = None;
                if let Some(d) = defs[zz].as_mut() {
                    d.insert(x, 1.0);
                }
            }
        }
    }
    let survivors: Vec<usize> = (0..defs.len()).filter(|&x| defs[x].is_some()).collect();
    let (kept, terms) = decompose(&w, &survivors, &ya.2)?;
    // each body's map from the standard parameters to the internal frame's
    let maps: Vec<[[f64; 10]; 10]> = a
        .bodies
        .iter()
        .map(|b| match &b.frame {
            Some(f) if f.urdf_parameters => f.parameter_map(),
            _ => std::array::from_fn(|s| std::array::from_fn(|t| if s == t { 1.0 } else { 0.0 })),
        })
        .collect();
    let mut base = Vec::new();
    let mut slots = Vec::new();
    for (&x, t) in kept.iter().zip(&terms) {
        // over the internal parameters: the rules' definition of x, plus the rank's combination of others
        let mut def = defs[x].clone().unwrap_or_default();
        for &(y, c) in &t[1..] {
            for (&z, &d) in defs[y].iter().flatten() {
                *def.entry(z).or_insert(0.0) += c * d;
            }
        }
        let grouped = def.len() > 1;
        // over the standard parameters
        let mut std = std::collections::BTreeMap::<usize, f64>::new();
        for (&z, &c) in &def {
            if z >= first_joint {
                // a joint parameter means the same in every frame
                *std.entry(z).or_insert(0.0) += c;
                continue;
            }
            let (body, s) = (z / 10, z % 10);
            for (tt, &m) in maps[body][s].iter().enumerate() {
                if m != 0.0 {
                    *std.entry(10 * body + tt).or_insert(0.0) += c * m;
                }
            }
        }
        let largest = std.values().fold(0.0f64, |a, c| a.max(c.abs()));
        let std: Vec<(usize, f64)> = std
            .into_iter()
            .filter(|&(_, c)| c.abs() > MAP_TOL * largest)
            .collect();
        let source = if t.len() > 1 {
            Source::Rank
        } else {
            Source::Rules
        };
        // named after a standard parameter of its body with coefficient +-1 (the same one first), turned so that
        // it reads +1 (XZ5 = XZ5, not XZ5 = - XZ5_urdf) and its slot takes it with -1; where none is (a frame
        // turned by another angle than a multiple of 90 degrees) after the internal parameter
        let unit = |j: usize, c: f64| j / 10 == x / 10 && ((c.abs() - 1.0).abs() < MAP_TOL);
        let candidates = std
            .iter()
            .filter(|&&(j, c)| j == x && unit(j, c))
            .chain(std.iter().filter(|&&(j, c)| j != x && unit(j, c)));
        let named = candidates
            .copied()
            .find(|&(j, _)| !base.iter().any(|(b, _): &(BaseParam, f64)| b.keeps == j));
        let (keeps, f) = named.map_or((x, 1.0), |(j, c)| (j, c.signum()));
        let std = std.into_iter().map(|(j, c)| (j, f * c)).collect::<Vec<_>>();
        let grouped = grouped || std.len() > 1;
        base.push((base_param(names, keeps, grouped, std, source), f));
        slots.push(x);
    }
    let about = a
        .bodies
        .iter()
        .map(|b| Some(crate::robot::frames::pose_in_urdf(b)))
        .collect();
    Ok(Some((base, slots, about)))
}

/// Deterministic states for the rank and the base substitution's checks (`rules::rng::XorShift`; fewer
/// states are the first of more).
fn random_states(n: usize, count: usize) -> Vec<[Vec<f64>; 3]> {
    let mut rng = crate::rules::rng::XorShift(0x2545_f491_4f6c_dd1d);
    let mut next = |a: f64| rng.symmetric(a);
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
    let f = found(model, &framings(model), Sweep::Columns, States::Rank)?;
    Ok(Identification {
        rank: f.substitution.base.len(),
        grouping: f.grouping,
        grouping_residual: f.grouping_residual,
        regressor: cheapest(Output::Y, &f.graphs, model),
        base_regressor: cheapest(Output::Yb, &f.base_graphs, model),
        params: f.graphs[0].2.clone(),
        values: f.graphs[0].3.clone(),
        base: f.substitution.base.clone(),
        unidentifiable: f.unidentifiable,
        substitution: f.substitution,
    })
}

/// How far Y_b G is from a column of Y whose norm is `norm` (`big` the largest column's), relative: to the
/// column's norm, or, for an unidentifiable column (zero to `RANK_TOL`, which G drops), to `big`, since its
/// residue is rounding of the whole regressor (a framing's rounding leaves ~1e-15 there; measured relative to
/// the threshold it read 2.5e-9 on a Stanford arm framing and lost the arm its base-parameter recursions).
fn column_residual(diff: f64, norm: f64, big: f64) -> f64 {
    let scale = if norm <= RANK_TOL * big { big } else { norm };
    if scale > 0.0 {
        diff / scale
    } else {
        0.0
    }
}

/// The base-parameter substitution of a model and how exact it is (the largest relative residual of
/// Y - Y_b G), found in the model's own framing only: what a model needs to let its recursions in base
/// parameters compete (`Model::recursive_forms`), without the regressor's code.
pub fn base_substitution(model: &Model) -> Result<(BaseSubstitution, f64)> {
    // a symbolic model's code computes its base parameters with these coefficients as they are found, a
    // numeric model's values are rounded (`frames::snap_parameters`): only the numeric ones take fewer states
    let states = if model.options.symbolic {
        States::Rank
    } else {
        States::Compete
    };
    let f = found(model, &[&model.robot], Sweep::Rows, states)?;
    Ok((f.substitution, f.grouping_residual))
}

/// What `identify` finds before writing code: Y and Y_b graphs (one per framing), the substitution, and the
/// checks' results.
struct Found {
    graphs: Vec<RegressorGraph>,
    base_graphs: Vec<RegressorGraph>,
    substitution: BaseSubstitution,
    unidentifiable: Vec<String>,
    grouping: Grouping,
    grouping_residual: f64,
}

/// How many random states the regressor is stacked over.
#[derive(Clone, Copy)]
enum States {
    /// `RANK_STATES`, identification's.
    Rank,
    /// Fewer, for the substitution a numeric model's recursions compete through: its exactness is checked
    /// over them alike (`COMPETE_ROWS_PER_COLUMN` rows per parameter column).
    Compete,
}

impl States {
    fn count(self, parameters: usize, dof: usize) -> usize {
        match self {
            States::Rank => RANK_STATES,
            States::Compete => (COMPETE_ROWS_PER_COLUMN * parameters)
                .div_ceil(dof.max(1))
                .clamp(COMPETE_MIN_STATES, RANK_STATES),
        }
    }
}

/// What identification finds, with Y and Y_b differentiated as `sweep` says (`Sweep::Rows` where their graphs
/// are only evaluated), over the random states `states` says.
fn found(model: &Model, framings: &[&Robot], sweep: Sweep, states: States) -> Result<Found> {
    if model.robot.floating.is_some() {
        // the grouping rules and the regressor's parameter list are a fixed base's
        return Err(Error::Argument(format!(
            "identification (the regressor Y, Y_b and the base parameters) is for a fixed base; robot \"{}\" \
             has a floating base",
            model.robot.name
        )));
    }
    let internal = || {
        Error::Argument("internal: the regressor uses a variable the model does not have".into())
    };
    let graphs: Vec<RegressorGraph> = framings
        .iter()
        .filter_map(|r| regressor_graph(model, r, None, sweep))
        .collect();
    let (_, _, names, values) = graphs.first().ok_or_else(internal)?;
    let np = names.len();
    let sts = random_states(model.dof(), states.count(np, model.dof()));
    let w = stacked(model, &graphs[0], &sts);
    let norms: Vec<f64> = (0..np).map(|j| w.column(j).norm()).collect();
    let big = norms.iter().fold(0.0f64, |a, &b| a.max(b));
    let unidentifiable: Vec<String> = (0..np)
        .filter(|&j| norms[j] <= RANK_TOL * big)
        .map(|j| names[j].clone())
        .collect();
    let rules = match model.options.grouping {
        Grouping::Rules => by_rules(model, &sts, names)?,
        Grouping::Rank => None,
    };
    let (grouping, base, slots, about) = match rules {
        Some((base, slots, about)) => (Grouping::Rules, base, slots, about),
        None => {
            let base: Vec<(BaseParam, f64)> =
                by_rank(&w, names)?.into_iter().map(|b| (b, 1.0)).collect();
            let slots = base.iter().map(|(b, _)| b.keeps).collect();
            (Grouping::Rank, base, slots, Vec::new())
        }
    };
    let mut slot = vec![None; np];
    for (k, ((_, f), &x)) in base.iter().zip(&slots).enumerate() {
        slot[x] = Some((k, *f));
    }
    let base: Vec<BaseParam> = base.into_iter().map(|(b, _)| b).collect();
    let substitution = BaseSubstitution {
        slot,
        about,
        values: values_of(&base, values),
        base,
        standard: names.clone(),
        standard_values: values.clone(),
        computed: None,
    };
    // Y_b: the derivative of the recursion in base parameters, in each framing
    let sub = Arc::new(substitution.clone());
    let base_graphs: Vec<RegressorGraph> = framings
        .iter()
        .filter_map(|r| regressor_graph(model, r, Some(sub.clone()), sweep))
        .collect();
    // exactness: Y = Y_b G over the stacked states, column by column
    let wb = stacked(model, base_graphs.first().ok_or_else(internal)?, &sts);
    let mut gmat = DMatrix::<f64>::zeros(substitution.base.len(), np);
    for (k, b) in substitution.base.iter().enumerate() {
        for &(j, c) in &b.terms {
            gmat[(k, j)] = c;
        }
    }
    let diff = &wb * &gmat - &w;
    let mut grouping_residual = 0.0f64;
    for j in 0..np {
        let r = column_residual(diff.column(j).norm(), norms[j], big);
        if r > GROUPING_TOL {
            return Err(Error::Argument(format!(
                "identification: parameter {} is not the base parameters' combination (residual {r:.1e}); the \
                 regressor is ill-conditioned at the random states",
                names[j]
            )));
        }
        grouping_residual = grouping_residual.max(r);
    }
    Ok(Found {
        graphs,
        base_graphs,
        substitution,
        unidentifiable,
        grouping,
        grouping_residual,
    })
}

#[cfg(test)]
mod tests {
    use super::column_residual;

    #[test]
    fn a_dropped_column_is_exact_only_when_it_is_rounding_of_the_whole_regressor() {
        let big = 268.0;
        // a zero column with the residue of one framing's rounding (Stanford arm: 6.8e-15 against 268)
        assert!(column_residual(6.8e-15, 6.8e-15, big) < 1e-16);
        // a small but real column that a grouping dropped: not exact
        let norm = 1e-9 * big;
        assert!((column_residual(norm, norm, big) - 1e-9).abs() < 1e-18);
        // a kept column: relative to itself, however small it is next to the others
        let norm = 1e-6 * big;
        assert!((column_residual(1e-3 * norm, norm, big) - 1e-3).abs() < 1e-15);
        assert_eq!(column_residual(0.0, 0.0, 0.0), 0.0);
    }
}
