//! The model: the robot, its calculating graph (phase 1), its fully developed expressions (phase 2) and, after
//! `reduce`, the reduced expressions and graph (phases 3 and 4); and evaluation of every form at numbers.

pub mod closed_eval;
pub mod motion_eval;
pub mod reduction;
pub mod stats;

use crate::expr::analytic::{self, ExprKind, Expression};
use crate::expr::{Symbols, Var};
use crate::graph::{Graph, NodeId};
use crate::model::reduction::Reduction;
use crate::recursion::forms::{Output, OutputCode};
use crate::robot::Robot;
use crate::rules::error::{Error, Result};
use crate::rules::limits::{Limits, Spent};
use serde::Serialize;

/// Which expressions to develop.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Selection {
    /// Nothing (the model works from its recursive forms).
    None,
    /// Every expression up to `C_TENSOR_DOF` DOF; H and h_G above.
    Default,
    /// Every expression, the C tensor included.
    All,
    /// The expressions the closed forms of these outputs need.
    Outputs(Vec<Output>),
    /// These expressions, by name.
    Names(Vec<String>),
}

/// Options of `generate`.
#[derive(Clone, Debug, Serialize)]
pub struct Options {
    /// Inertial parameters and g as symbols (the model SYMORO and SymPyBotics generate).
    pub symbolic: bool,
    /// Gravity in the root frame.
    pub gravity: [f64; 3],
    /// Largest number of addends any developed expression (or intermediate) may reach; it also sets the work
    /// limits of development (see `limits::Limits::from_budget`).
    pub max_addends: usize,
    /// Honour `<mimic>` joints (fewer DOF; the mimicked DOF carries the generalized force). When false, a mimic
    /// joint is an independent DOF (what Pinocchio does without its mimic option).
    pub mimic: bool,
    /// The driven joints of a closed chain (overrides the URDF's `<transmission>` elements).
    pub active: Option<Vec<String>>,
    /// rpy angles within this of a multiple of pi/2 are taken as that multiple (`numeric::RIGHT_ANGLE_TOL`).
    pub snap_angles: f64,
    /// The body frames the model is built in (joint-space results are the same in every choice).
    pub frames: Frames,
    /// In a symbolic model in internal frames, the parameters are the internal frames' (otherwise the URDF
    /// frames', moved into the internal frames by a constant linear map in the graph).
    pub internal_parameters: bool,
    /// The model in base parameters (`identification::BaseSubstitution`): with `symbolic`, its parameters are
    /// the base parameters (ZZ2R ...) and g; numeric, the same constants (zeros where a parameter is grouped).
    pub base_params: bool,
    /// Wall-clock time one call may spend developing and reducing, in ms (None: no deadline). What it stops
    /// is recorded (expressions not developed, reason "deadline"; reductions cut short), never an abort.
    pub deadline_ms: Option<u64>,
    /// How the base parameters are found (`identification`): Gautier-Khalil's closed-form rules completed by
    /// the numerical rank, or the numerical rank alone.
    pub grouping: Grouping,
    /// A free 6-DOF joint at the root link (Pinocchio's free-flyer; a URDF's own `floating` joint floats the
    /// robot either way).
    pub floating_base: bool,
    /// Motor inertia and friction added to each DOF's force (`robot::JointTerms`; none by default).
    pub joint_terms: crate::robot::JointTerms,
}

/// How the base parameters are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Grouping {
    /// The grouping rules in closed form on the internal frames (`grouping`), then the numerical rank of what
    /// they leave (the particular cases near the base), the result written in the model's parameters.
    Rules,
    /// The numerical rank of the regressor alone, columns kept greedily in parameter order.
    Rank,
}

impl Grouping {
    pub fn parse(s: &str) -> Option<Grouping> {
        match s {
            "rules" => Some(Grouping::Rules),
            "rank" => Some(Grouping::Rank),
            _ => None,
        }
    }
}

pub use crate::robot::frames::Frames;

impl Default for Options {
    fn default() -> Self {
        Options {
            symbolic: false,
            gravity: [0.0, 0.0, -9.81],
            max_addends: crate::rules::limits::DEFAULT_BUDGET,
            mimic: true,
            active: None,
            snap_angles: crate::rules::numeric::RIGHT_ANGLE_TOL,
            frames: Frames::Auto,
            internal_parameters: false,
            base_params: false,
            deadline_ms: None,
            grouping: Grouping::Rules,
            floating_base: false,
            joint_terms: Default::default(),
        }
    }
}

/// A state of the mechanism, by DOF.
#[derive(Clone, Debug, Default)]
pub struct State {
    pub q: Vec<f64>,
    pub dq: Vec<f64>,
    pub ddq: Vec<f64>,
}

/// The model's quantities at one state: P = H q'' + C q' + h_G, n = C q'.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Dynamics {
    pub tau: Vec<f64>,
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    pub g: Vec<f64>,
    pub n: Vec<f64>,
}

/// Which form of the model to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// The Newton-Euler calculating graph (phase 1).
    Graph,
    /// The fully developed expressions (phase 2).
    Developed,
    /// The reduced expressions (phase 3); the developed ones when the model is not reduced.
    Reduced,
}

/// Why an expression has no developed form.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NotDeveloped {
    pub name: String,
    /// `budget`, `work`, `degree`, `bound` (the model's total work or memory), `deadline`, `cancelled`.
    pub reason: &'static str,
    /// The error text, naming the expression and the limit.
    pub message: String,
    /// Addends reached when the budget stopped it (a lower bound of its size).
    pub size: Option<usize>,
}

/// Progress of a development: (what, done, total); returning false cancels.
pub type Progress<'a> = &'a mut dyn FnMut(&str, usize, usize) -> bool;

#[derive(Clone, Debug, Serialize)]
pub struct Model {
    pub robot: Robot,
    pub options: Options,
    pub symbols: Symbols,
    /// In a model in base parameters: the base parameters standing in for the standard ones (every recursion
    /// of the model reads its inertial parameters through it).
    #[serde(skip)]
    pub base: Option<std::sync::Arc<crate::recursion::base_params::BaseSubstitution>>,
    /// Phase 1: the Newton-Euler graph; `tau[i]` is the node of P_i.
    pub graph: Graph,
    pub tau: Vec<NodeId>,
    /// The same recursion without gravity (what H_ij and C_ijk are developed from).
    pub graph_nog: Graph,
    pub tau_nog: Vec<NodeId>,
    /// URDF values of the symbolic parameters (empty in numeric mode).
    pub param_values: Vec<f64>,
    /// Every output function (P, H, h_G, n, C, h): the customised recursion from `generate`; after `reduce`,
    /// the cheaper of it and the closed form where the closed form's expressions are developed.
    pub outputs: Vec<OutputCode>,
    /// Phase 2 (and 3): the expressions developed so far, in the model's order (P, H, C, h_G).
    pub expressions: Vec<Expression>,
    /// Expressions whose development was tried and did not complete, with the reason.
    pub undeveloped: Vec<NotDeveloped>,
    /// Work and addends spent by the developments so far (bounded by `limits()`).
    pub spent: Spent,
    /// Addends dropped and numbers taken exact by a tolerance in the work this model kept (`numeric`).
    pub tally: crate::rules::numeric::Tally,
    /// Phases 3 and 4, after `reduce`.
    pub reduction: Option<Reduction>,
    /// The loop-closure constraints of a closed chain (None for a tree).
    pub closure: Option<crate::recursion::closure::Closure>,
    /// A tighter work limit while closed forms are only tried for competition (`develop_competitive`).
    #[serde(skip)]
    pub(crate) work_cap: Option<u64>,
    /// When the running call's time is up (`Options::deadline_ms`; set by `timed`).
    #[serde(skip)]
    pub(crate) deadline: Option<crate::rules::limits::Deadline>,
    /// The robot in other body frames whose recursions compete output by output (`recursive::framed`).
    #[serde(skip)]
    pub(crate) frame_alternatives: Vec<Robot>,
    /// Seconds spent per output on its closed form (developing its expressions competitively, their
    /// identities, building and choosing its forms).
    #[serde(skip)]
    pub seconds: Vec<(crate::recursion::forms::Output, f64)>,
    /// A floating base's centroidal graph, built on first use: a page's sliders ask for A_G at every move.
    #[serde(skip)]
    pub(crate) centroidal: std::sync::OnceLock<std::sync::Arc<CentroidalGraph>>,
    /// The base-parameter substitution a model in standard parameters competes in, with the framings it is
    /// built in (`pipeline::competing_base`), found once: its recursions and its dP's both read it.
    #[serde(skip)]
    pub(crate) competing_base: std::sync::OnceLock<Option<std::sync::Arc<CompetingBase>>>,
}

/// A base-parameter substitution and the framings its recursions are built in.
#[derive(Debug)]
pub(crate) struct CompetingBase {
    pub sub: crate::recursion::base_params::BaseSubstitution,
    pub framings: Vec<Robot>,
}

/// The CRBA's graph extended by A_G's entries, over its own copy of the symbols (A_G's axes add the base
/// orientation's entries the model's own graphs may not use).
#[derive(Debug)]
pub(crate) struct CentroidalGraph {
    symbols: Symbols,
    graph: Graph,
    ag: Vec<NodeId>,
}

impl Model {
    pub fn dof(&self) -> usize {
        self.robot.dofs.len()
    }

    /// The robot in the frames the model is built in, then the other framings whose recursions compete.
    pub fn framings(&self) -> impl Iterator<Item = &Robot> {
        std::iter::once(&self.robot).chain(&self.frame_alternatives)
    }

    pub fn dof_names(&self) -> Vec<String> {
        self.robot.dof_names()
    }

    /// Whether every expression (the C tensor included) is developed.
    pub fn is_developed(&self) -> bool {
        ExprKind::ALL.into_iter().all(|k| self.has_all(k))
    }

    /// Number of expressions of a kind in this model (B: DOF times constraint rows).
    pub fn count(&self, kind: ExprKind) -> usize {
        match kind {
            ExprKind::B => self.dof() * self.closure.as_ref().map_or(0, |c| c.rows.len()),
            k => analytic::count(k, self.dof()),
        }
    }

    /// Whether every expression of a kind is developed.
    pub fn has_all(&self, kind: ExprKind) -> bool {
        self.expressions.iter().filter(|e| e.kind == kind).count() == self.count(kind)
    }

    /// Run `f` under this call's deadline: the clock starts here unless an enclosing call started it.
    pub(crate) fn timed<T>(&mut self, f: impl FnOnce(&mut Model) -> T) -> T {
        if self.deadline.is_some() {
            return f(self);
        }
        self.deadline = self
            .options
            .deadline_ms
            .map(crate::rules::limits::Deadline::after);
        let r = f(self);
        self.deadline = None;
        r
    }

    /// The limits of this model's developments (from `Options::max_addends`).
    pub fn limits(&self) -> Limits {
        Limits {
            deadline_ms: self.options.deadline_ms,
            deadline: self.deadline,
            ..Limits::from_budget(self.options.max_addends)
        }
    }

    pub fn expression(&self, name: &str) -> Option<&Expression> {
        self.expressions.iter().find(|e| e.name == name)
    }

    pub fn expressions_of(&self, kind: ExprKind) -> impl Iterator<Item = &Expression> {
        self.expressions.iter().filter(move |e| e.kind == kind)
    }

    /// Addends dropped as cancelled while developing (each once, where it cancelled).
    pub fn dropped_addends(&self) -> usize {
        self.tally.dropped
    }

    fn check_state(&self, s: &State, params: &[f64]) -> Result<()> {
        let n = self.dof();
        for (name, v) in [("q", &s.q), ("dq", &s.dq), ("ddq", &s.ddq)] {
            let len = if name == "q" {
                self.robot.config_len()
            } else {
                n
            };
            if v.len() != len {
                let what = match (name, self.robot.floating.is_some()) {
                    ("q", true) => format!(
                        "{len} entries (the base's position and quaternion x y z w, then {} joints)",
                        n - crate::robot::BASE_DOFS
                    ),
                    _ => format!("{n} DOF"),
                };
                return Err(Error::Argument(format!(
                    "{name} has {} entries, the model has {what}",
                    v.len()
                )));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(Error::Argument(format!(
                    "{name}[{i}] is not a finite number"
                )));
            }
        }
        if params.len() != self.symbols.param_names.len() {
            return Err(Error::Argument(format!(
                "{} parameters given, the model has {}",
                params.len(),
                self.symbols.param_names.len()
            )));
        }
        Ok(())
    }

    /// Variable values at a state (parameters default to the URDF's values).
    pub fn values(&self, s: &State, params: Option<&[f64]>) -> Result<Vec<f64>> {
        self.values_over(&self.symbols, s, params)
    }

    /// `values` of every variable in `symbols` (the model's, or a copy that interned more).
    fn values_over(
        &self,
        symbols: &Symbols,
        s: &State,
        params: Option<&[f64]>,
    ) -> Result<Vec<f64>> {
        let params = params.unwrap_or(&self.param_values);
        self.check_state(s, params)?;
        if self.robot.floating.is_none() {
            return Ok(symbols.values(&s.q, &s.dq, &s.ddq, params, &[]));
        }
        let [x, y, z, w] = [s.q[3], s.q[4], s.q[5], s.q[6]];
        if let Some(why) = crate::rules::numeric::quaternion_refusal([x, y, z, w]) {
            return Err(Error::Argument(why));
        }
        let rot = crate::robot::mat3::quaternion_matrix(x, y, z, w);
        // the joints' positions by DOF (the base's six have none)
        let mut q = vec![0.0; self.dof()];
        q[crate::robot::BASE_DOFS..].copy_from_slice(&s.q[crate::robot::BASE_DOFS + 1..]);
        Ok(symbols.values(&q, &s.dq, &s.ddq, params, &rot))
    }

    /// A floating base's centroidal momentum matrix A_G (6 rows, linear then angular, about the centre of
    /// mass in world-aligned axes) at a state, from the CRBA's graph (`recursion::centroidal`).
    pub fn centroidal_map(&self, s: &State) -> Result<Vec<Vec<f64>>> {
        let c = match self.centroidal.get() {
            Some(c) => c.clone(),
            None => {
                let mut symbols = self.symbols.clone();
                let (g, h) = crate::recursion::crba::build(
                    &self.robot,
                    self.options.symbolic,
                    self.base.as_deref(),
                    &mut symbols,
                );
                let (graph, ag) =
                    crate::recursion::centroidal::build(&self.robot, &g, &h, &mut symbols)?;
                let c = std::sync::Arc::new(CentroidalGraph { symbols, graph, ag });
                self.centroidal.get_or_init(|| c).clone()
            }
        };
        let values = self.values_over(&c.symbols, s, None)?;
        let x = c.graph.eval(&c.ag, &values);
        Ok(x.chunks(self.dof()).map(|r| r.to_vec()).collect())
    }

    /// tau, M, C (Christoffel form), g and n at a state, from the chosen form. tau includes the joint terms
    /// (motor inertia and friction, `robot::JointTerms`) and M the motor inertias; C, g and n are the rigid
    /// body's.
    pub fn eval(&self, s: &State, params: Option<&[f64]>, form: Form) -> Result<Dynamics> {
        let mut d = self.eval_rigid(s, params, form)?;
        if !self.robot.joint_terms.is_empty() {
            let values = self.values(s, params)?;
            let terms = |armature: bool| {
                crate::recursion::joint_terms::eval(
                    &self.robot,
                    &self.symbols,
                    self.options.symbolic,
                    self.base.as_deref(),
                    &values,
                    armature,
                )
                .ok_or_else(|| {
                    Error::Argument(
                        "internal: the joint terms use a variable the model does not have".into(),
                    )
                })
            };
            for (t, j) in d.tau.iter_mut().zip(terms(false)?) {
                *t += j;
            }
            for (j, ia) in terms(true)?.into_iter().enumerate() {
                d.m[j][j] += ia;
            }
        }
        Ok(d)
    }

    fn eval_rigid(&self, s: &State, params: Option<&[f64]>, form: Form) -> Result<Dynamics> {
        match form {
            Form::Graph => self.eval_graph(s, params),
            Form::Developed | Form::Reduced => {
                if !self.is_developed() {
                    let why = self
                        .undeveloped
                        .first()
                        .map(|u| format!(": {}", u.message))
                        .unwrap_or_else(|| " (develop them first)".into());
                    return Err(Error::Argument(format!(
                        "not every expression of the model is developed{why}; evaluate the graph form instead"
                    )));
                }
                let values = self.values(s, params)?;
                fn pick(e: &Expression, reduced: bool) -> &crate::expr::Poly {
                    if reduced {
                        e.best()
                    } else {
                        &e.developed
                    }
                }
                let n = self.dof();
                let mut d = Dynamics {
                    tau: vec![0.0; n],
                    m: vec![vec![0.0; n]; n],
                    c: vec![vec![0.0; n]; n],
                    g: vec![0.0; n],
                    n: vec![0.0; n],
                };
                for e in &self.expressions {
                    let x = pick(e, form == Form::Reduced).eval(&values);
                    let ix = &e.index;
                    match e.kind {
                        ExprKind::P => d.tau[ix[0]] = x,
                        ExprKind::H => {
                            d.m[ix[0]][ix[1]] = x;
                            d.m[ix[1]][ix[0]] = x;
                        }
                        ExprKind::HG => d.g[ix[0]] = x,
                        ExprKind::B | ExprKind::DPDq | ExprKind::DPDdq => {}
                        ExprKind::C => {
                            let (i, j, k) = (ix[0], ix[1], ix[2]);
                            d.n[i] += x * s.dq[j] * s.dq[k];
                            // Christoffel symbols: c_ijk = c_ikj = coefficient / 2 off the diagonal
                            if j == k {
                                d.c[i][j] += x * s.dq[j];
                            } else {
                                d.c[i][j] += 0.5 * x * s.dq[k];
                                d.c[i][k] += 0.5 * x * s.dq[j];
                            }
                        }
                    }
                }
                Ok(d)
            }
        }
    }

    /// The scale of P and of h_G at a state: the recursion evaluated in absolute values, every sine and cosine
    /// taken as 1 (their bound), so a term that cancels at this pose still counts. A value at most
    /// `CANCEL_TOL` times its scale is rounding of an exact zero (a joint whose load the pose cancels).
    pub fn magnitudes(&self, s: &State, params: Option<&[f64]>) -> Result<(Vec<f64>, Vec<f64>)> {
        let mut v = self.values(s, params)?;
        for (id, x) in v.iter_mut().enumerate() {
            if matches!(*self.symbols.var(id as u32), Var::Sin(_) | Var::Cos(_)) {
                *x = 1.0;
            }
        }
        let tau = self.graph.eval_magnitude(&self.tau, &v);
        for (id, x) in v.iter_mut().enumerate() {
            if matches!(*self.symbols.var(id as u32), Var::Dq(_) | Var::Ddq(_)) {
                *x = 0.0;
            }
        }
        let g = self.graph.eval_magnitude(&self.tau, &v);
        Ok((tau, g))
    }

    /// The same quantities from the recursion alone: M by unit accelerations, the Christoffel symbols by
    /// polarisation of the quadratic form n(q') (c_ijk = (n(e_j + e_k) - n(e_j) - n(e_k)) / 2).
    fn eval_graph(&self, s: &State, params: Option<&[f64]>) -> Result<Dynamics> {
        let n = self.dof();
        let base = self.values(s, params)?;
        let run = |dq: &[f64], ddq: &[f64]| -> Vec<f64> {
            let mut v = base.clone();
            for (id, x) in v.iter_mut().enumerate() {
                match *self.symbols.var(id as u32) {
                    Var::Dq(i) => *x = dq[i as usize],
                    Var::Ddq(i) => *x = ddq[i as usize],
                    _ => {}
                }
            }
            self.graph.eval(&self.tau, &v)
        };
        let zero = vec![0.0; n];
        let unit = |j: usize| {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            e
        };
        let tau = run(&s.dq, &s.ddq);
        let g = run(&zero, &zero);
        let minus_g = |v: Vec<f64>| -> Vec<f64> { v.iter().zip(&g).map(|(a, b)| a - b).collect() };
        let mut m = vec![vec![0.0; n]; n];
        for j in 0..n {
            let col = minus_g(run(&zero, &unit(j)));
            for i in 0..n {
                m[i][j] = col[i];
            }
        }
        let nv = minus_g(run(&s.dq, &zero));
        let diag: Vec<Vec<f64>> = (0..n).map(|j| minus_g(run(&unit(j), &zero))).collect();
        let mut c = vec![vec![0.0; n]; n];
        for j in 0..n {
            for k in j..n {
                let gamma: Vec<f64> = if j == k {
                    diag[j].clone()
                } else {
                    let mut e = unit(j);
                    e[k] = 1.0;
                    let both = minus_g(run(&e, &zero));
                    (0..n)
                        .map(|i| 0.5 * (both[i] - diag[j][i] - diag[k][i]))
                        .collect()
                };
                for i in 0..n {
                    c[i][j] += gamma[i] * s.dq[k];
                    if j != k {
                        c[i][k] += gamma[i] * s.dq[j];
                    }
                }
            }
        }
        Ok(Dynamics {
            tau,
            m,
            c,
            g,
            n: nv,
        })
    }
}
