//! The model: the robot, its calculating graph (phase 1), its fully developed expressions (phase 2) and, after
//! `reduce`, the reduced expressions and graph (phases 3 and 4); and evaluation of every form at numbers.

use crate::analytic::{ExprKind, Expression};
use crate::develop::NotDeveloped;
use crate::error::{Error, Result};
use crate::expr::{Symbols, Var};
use crate::forms::{OutputCode, Reduction};
use crate::graph::{Graph, NodeId};
use crate::limits::Spent;
use crate::newton_euler;
use crate::robot::Robot;
use serde::Serialize;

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

/// Which body frames the recursion uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Frames {
    /// The cheaper (P and H recursions, mul + add) of symdyn's internal frames and the URDF's link frames.
    Auto,
    /// symdyn's own frames from the joint axes (`robot::frames`).
    Internal,
    /// The URDF's link frames.
    Urdf,
}

impl Frames {
    pub fn parse(s: &str) -> Option<Frames> {
        match s {
            "auto" => Some(Frames::Auto),
            "internal" => Some(Frames::Internal),
            "urdf" => Some(Frames::Urdf),
            _ => None,
        }
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            symbolic: false,
            gravity: [0.0, 0.0, -9.81],
            max_addends: crate::limits::DEFAULT_BUDGET,
            mimic: true,
            active: None,
            snap_angles: crate::numeric::RIGHT_ANGLE_TOL,
            frames: Frames::Auto,
            internal_parameters: false,
            base_params: false,
            deadline_ms: None,
            grouping: Grouping::Rules,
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

#[derive(Clone, Debug, Serialize)]
pub struct Model {
    pub robot: Robot,
    pub options: Options,
    pub symbols: Symbols,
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
    pub tally: crate::numeric::Tally,
    /// Phases 3 and 4, after `reduce`.
    pub reduction: Option<Reduction>,
    /// The loop-closure constraints of a closed chain (None for a tree).
    pub closure: Option<crate::closure::Closure>,
    /// A tighter work limit while closed forms are only tried for competition (`develop_competitive`).
    #[serde(skip)]
    pub(crate) work_cap: Option<u64>,
    /// When the running call's time is up (`Options::deadline_ms`; set by `timed`).
    #[serde(skip)]
    pub(crate) deadline: Option<crate::limits::Deadline>,
    /// The robot in other body frames whose recursions compete output by output (`recursive::framed`).
    #[serde(skip)]
    pub(crate) frame_alternatives: Vec<Robot>,
}

/// URDF text -> model: the robot, the calculating graph and every output's customised recursion (no full
/// development; time and size linear in the number of bodies, C aside).
pub fn generate(urdf: &str, options: &Options) -> Result<Model> {
    generate_with_progress(urdf, options, &mut |_, _, _| true)
}

/// `generate` and then phase 2 in full (`Model::develop`): the model of Racković's method for a robot small
/// enough to develop whole.
pub fn generate_developed(urdf: &str, options: &Options) -> Result<Model> {
    let mut model = generate(urdf, options)?;
    model.develop()?;
    Ok(model)
}

/// `generate` with progress reports (step, done, total); returning false cancels.
pub fn generate_with_progress(
    urdf: &str,
    options: &Options,
    progress: crate::develop::Progress,
) -> Result<Model> {
    let mut model = generate_graph(urdf, options)?;
    if !progress("recursive forms", 1, 2) {
        return Err(Error::Cancelled("the model".into()));
    }
    let (outputs, tally) = crate::numeric::tallied(|| model.recursive_forms());
    model.outputs = outputs;
    model.tally = model.tally.plus(tally);
    progress("recursive forms", 2, 2);
    Ok(model)
}

/// URDF text -> model through phase 1 only: robot and calculating graphs, no output functions.
pub fn generate_graph(urdf: &str, options: &Options) -> Result<Model> {
    let (model, tally) = crate::numeric::tallied(|| build_graph(urdf, options));
    model.map(|m| Model { tally, ..m })
}

fn build_graph(urdf: &str, options: &Options) -> Result<Model> {
    if options.max_addends == 0 {
        return Err(Error::Argument("max_addends must be positive".into()));
    }
    if !(options.snap_angles.is_finite() && (0.0..=0.1).contains(&options.snap_angles)) {
        return Err(Error::Argument(format!(
            "snap_angles must be a tolerance from 0 to 0.1 rad, got {}",
            options.snap_angles
        )));
    }
    let robot = crate::robot::urdf::robot_from_urdf_snapped(
        urdf,
        options.gravity,
        options.mimic,
        options.snap_angles,
    )?;
    let (robot, frame_alternatives) = crate::recursive::framed(robot, options);
    // the frames' approximations, once, for the framing the graph is built in
    crate::numeric::note_all(robot.frame_approximations);
    let mut symbols = Symbols::default();
    if options.base_params {
        // the base parameters come from the standard model's regressor
        let standard = Options {
            base_params: false,
            ..options.clone()
        };
        let id = crate::identification::identify(&graph_of(
            robot.clone(),
            Vec::new(),
            &standard,
            Symbols::default(),
        )?)?;
        symbols.base = Some(std::sync::Arc::new(id.substitution()));
    }
    graph_of(
        robot,
        alternatives_for(frame_alternatives, options),
        options,
        symbols,
    )
}

/// Each output keeps the cheaper of its recursion in `out` and in `other` (the same outputs, in order).
fn keep_cheaper(out: &mut [OutputCode], other: Vec<OutputCode>) {
    for (o, a) in out.iter_mut().zip(other) {
        if let (Some(oc), Some(ac)) = (o.recursive, a.recursive) {
            if !crate::recursive::cheaper(oc, ac) {
                *o = a;
            }
        }
    }
}

/// The other framings whose recursions may compete: in base parameters only while their parameters mean the
/// same as the main framing's (the URDF frames', not each framing's own).
pub(crate) fn alternatives_for(alternatives: Vec<Robot>, options: &Options) -> Vec<Robot> {
    if options.base_params && options.internal_parameters {
        Vec::new()
    } else {
        alternatives
    }
}

/// Phase 1 of a parsed robot (in its frames, with the other framings that compete) over `symbols` (which may
/// hold a base-parameter substitution).
pub(crate) fn graph_of(
    robot: Robot,
    frame_alternatives: Vec<Robot>,
    options: &Options,
    mut symbols: Symbols,
) -> Result<Model> {
    let ne = newton_euler::build(&robot, options.symbolic, true, &mut symbols);
    let nog = newton_euler::build(&robot, options.symbolic, false, &mut symbols);
    let closure = crate::closure::build(&robot, options.active.as_deref(), &mut symbols)?;
    Ok(Model {
        robot,
        options: options.clone(),
        symbols,
        graph: ne.graph,
        tau: ne.tau,
        graph_nog: nog.graph,
        tau_nog: nog.tau,
        param_values: ne.param_values,
        outputs: Vec::new(),
        expressions: Vec::new(),
        undeveloped: Vec::new(),
        spent: Spent::default(),
        tally: Default::default(),
        reduction: None,
        closure,
        work_cap: None,
        deadline: None,
        frame_alternatives,
    })
}

impl Model {
    pub fn dof(&self) -> usize {
        self.robot.dofs.len()
    }

    /// Every output's customised recursion.
    pub fn recursive_forms(&mut self) -> Vec<OutputCode> {
        let mut out = crate::recursive::recursive_all(&mut crate::recursive::Source {
            robot: &self.robot,
            symbolic: self.options.symbolic,
            symbols: &mut self.symbols,
        });
        // the same outputs in other frames: each output keeps its cheapest recursion
        for robot in &self.frame_alternatives {
            keep_cheaper(
                &mut out,
                crate::recursive::recursive_all(&mut crate::recursive::Source {
                    robot,
                    symbolic: self.options.symbolic,
                    symbols: &mut self.symbols,
                }),
            );
        }
        // the same outputs through the base parameters in every framing (the grouped parameters' zeros
        // customised away); the function of q, q', q'' is the same, P = Y theta = Y_b theta_b (symbolic: theta_b
        // = G theta computed first)
        if let Some(sub) = self.exact_base_substitution() {
            let framings = self.base_framings(&sub);
            self.symbols.base = Some(std::sync::Arc::new(sub));
            for robot in &framings {
                let mut alt = crate::recursive::recursive_all(&mut crate::recursive::Source {
                    robot,
                    symbolic: self.options.symbolic,
                    symbols: &mut self.symbols,
                });
                for a in &mut alt {
                    a.in_base_parameters = true;
                }
                keep_cheaper(&mut out, alt);
            }
            self.symbols.base = None;
        }
        if let Some(c) = &self.closure {
            out.extend(crate::recursive::closure_codes(
                c,
                self.dof(),
                &self.symbols,
            ));
        }
        out
    }

    /// The robot in the frames the model is built in, then the other framings whose recursions compete.
    pub fn framings(&self) -> impl Iterator<Item = &Robot> {
        std::iter::once(&self.robot).chain(&self.frame_alternatives)
    }

    /// The framings a base-parameter substitution may be built in. The rules' slots are about their own frames
    /// (`BaseSubstitution::about`), moved into any framing: every framing, and (with `Frames::Auto`) the
    /// convention's frames the rules ran in, where the grouped parameters are exact zeros. The rank's slots are
    /// the model's own parameters: only the framings whose parameters mean the same, those Y is computed in
    /// (`identification::framings`).
    fn base_framings(&self, sub: &crate::identification::BaseSubstitution) -> Vec<Robot> {
        if sub.about.is_empty() {
            return crate::identification::framings(self)
                .into_iter()
                .cloned()
                .collect();
        }
        let mut framings: Vec<Robot> = self.framings().cloned().collect();
        if self.options.frames == Frames::Auto {
            framings.push(crate::robot::frames::convention(&self.robot));
        }
        framings
    }

    /// For a small model in standard parameters: its base-parameter substitution, when the grouping is exact to
    /// rounding (`numeric::BASE_EXACT_TOL`); None otherwise (the recursions then stay the standard parameters'
    /// alone). A symbolic model's parameters stay the user's: its base parameters are computed from them in
    /// the recursion (`BaseSubstitution::computed`); not when they are its internal frames' parameters, whose
    /// substitution the rules do not write (the model is then in neither the URDF's nor the rules' frames).
    fn exact_base_substitution(&self) -> Option<crate::identification::BaseSubstitution> {
        if self.symbols.base.is_some()
            || (self.options.symbolic && self.options.internal_parameters)
            || self.robot.bodies.len() > crate::recursive::BASE_COMPETE_BODIES
        {
            return None;
        }
        let (mut sub, residual) = crate::identification::base_substitution(self).ok()?;
        if residual > crate::numeric::BASE_EXACT_TOL {
            return None;
        }
        if self.options.symbolic {
            let defs: Vec<&[(usize, f64)]> = sub.base.iter().map(|p| p.terms.as_slice()).collect();
            sub.computed = Some(std::sync::Arc::new(crate::base_sums::plan(&defs)));
        }
        Some(sub)
    }

    pub fn dof_names(&self) -> Vec<String> {
        self.robot.dof_names()
    }

    /// Whether every expression (the C tensor included) is developed.
    pub fn is_developed(&self) -> bool {
        [
            ExprKind::P,
            ExprKind::H,
            ExprKind::C,
            ExprKind::HG,
            ExprKind::B,
        ]
        .into_iter()
        .all(|k| self.has_all(k))
    }

    /// Phase 2 in full, in one pass over the graph: every expression developed, or the limit it outgrew as the
    /// error (`develop_selection` develops what it can instead).
    pub fn develop(&mut self) -> Result<()> {
        if self.is_developed() {
            return Ok(());
        }
        self.timed(|m| m.develop_shared(&mut |_, _, _| true))
    }

    /// Run `f` under this call's deadline: the clock starts here unless an enclosing call started it.
    pub(crate) fn timed<T>(&mut self, f: impl FnOnce(&mut Model) -> T) -> T {
        if self.deadline.is_some() {
            return f(self);
        }
        self.deadline = self.options.deadline_ms.map(crate::limits::Deadline::after);
        let r = f(self);
        self.deadline = None;
        r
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
            if v.len() != n {
                return Err(Error::Argument(format!(
                    "{name} has {} entries, the model has {n} DOF",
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
        let params = params.unwrap_or(&self.param_values);
        self.check_state(s, params)?;
        Ok(self.symbols.values(&s.q, &s.dq, &s.ddq, params))
    }

    /// tau, M, C (Christoffel form), g and n at a state, from the chosen form.
    pub fn eval(&self, s: &State, params: Option<&[f64]>, form: Form) -> Result<Dynamics> {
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
                        ExprKind::B => {}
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
