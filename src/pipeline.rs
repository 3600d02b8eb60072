//! The phases in order: `generate` (the URDF read, the body frames chosen, phase 1's calculating graph and
//! every output's customised recursion, the recursions in base parameters competing), `develop` and `reduce`
//! (phases 2 to 4, in `crate::develop` and `crate::reduce`), and `prepare` (what an export prints: the cheaper
//! of each output's recursion and closed form).

use crate::expr::Symbols;
use crate::identify::regressor::RegressorExpressions;
use crate::identify::{BaseSubstitution, Identification};
use crate::model::{Frames, Model, Options};
use crate::recursion::forms::{Output, OutputCode};
use crate::recursion::newton_euler;
use crate::recursion::recursive::{recursive_all_memo, Source};
use crate::robot::{Body, Mat3, Robot, Vec3};
use crate::rules::error::{Error, Result};
use crate::rules::limits::Spent;
use std::borrow::Cow;
use std::sync::Arc;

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
    let (outputs, tally) = crate::rules::numeric::tallied(|| recursive_forms(&mut model));
    model.outputs = outputs;
    model.tally = model.tally.plus(tally);
    progress("recursive forms", 2, 2);
    Ok(model)
}

/// URDF text -> model through phase 1 only: robot and calculating graphs, no output functions.
pub fn generate_graph(urdf: &str, options: &Options) -> Result<Model> {
    let (model, tally) = crate::rules::numeric::tallied(|| build_graph(urdf, options));
    model.map(|m| Model { tally, ..m })
}

fn build_graph(urdf: &str, options: &Options) -> Result<Model> {
    if options.max_addends == 0 {
        return Err(Error::Argument(
            "the addend budget (--max-addends, maxAddends) must be positive".into(),
        ));
    }
    if !(options.snap_angles.is_finite() && (0.0..=0.1).contains(&options.snap_angles)) {
        return Err(Error::Argument(format!(
            "the angle snapping tolerance (--snap-angles, snapAngles) must be from 0 to 0.1 rad, got {}",
            options.snap_angles
        )));
    }
    // the model squares gravity's length: one past double precision would make every result NaN
    let g = options.gravity;
    if !(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).is_finite() {
        return Err(Error::Argument(format!(
            "gravity must be 3 finite numbers of a finite length, got [{:e}, {:e}, {:e}]",
            g[0], g[1], g[2]
        )));
    }
    let mut robot = crate::robot::urdf::robot_from_urdf_snapped(
        urdf,
        options.gravity,
        options.mimic,
        options.snap_angles,
        options.floating_base,
    )?;
    if !options.joint_terms.is_empty() && !robot.loops.is_empty() {
        return Err(Error::Argument(format!(
            "friction and motor inertia are for open chains; robot \"{}\" has loop joints",
            robot.name
        )));
    }
    if !options.joint_terms.is_empty() && robot.floating.is_some() {
        return Err(Error::Argument(format!(
            "friction and motor inertia are for a fixed base; robot \"{}\" has a floating base",
            robot.name
        )));
    }
    robot.joint_terms = options.joint_terms;
    let (robot, frame_alternatives) = crate::recursion::recursive::framed(
        robot,
        options.frames,
        options.symbolic,
        options.internal_parameters,
    );
    // the frames' approximations, once, for the framing the graph is built in
    crate::rules::numeric::note_all(robot.frame_approximations);
    let mut base = None;
    if options.base_params {
        // the base parameters come from the standard model's regressor
        let standard = Options {
            base_params: false,
            ..options.clone()
        };
        let id = crate::identify::identify(&graph_of(robot.clone(), Vec::new(), &standard, None)?)?;
        base = Some(Arc::new(id.substitution()));
    }
    graph_of(
        robot,
        alternatives_for(frame_alternatives, options),
        options,
        base,
    )
}

/// Each output keeps the cheaper of its recursion in `out` and in `other` (the same outputs, in order); an
/// empty `out` takes `other`.
fn keep_cheaper(out: &mut Vec<OutputCode>, other: Vec<OutputCode>) {
    if out.is_empty() {
        *out = other;
        return;
    }
    for (o, a) in out.iter_mut().zip(other) {
        if let (Some(oc), Some(ac)) = (o.recursive, a.recursive) {
            if !crate::rules::cost::cheaper(oc, ac) {
                *o = a;
            }
        }
    }
}

/// The other framings whose recursions may compete: in base parameters only while their parameters mean the
/// same as the main framing's (the URDF frames', not each framing's own).
fn alternatives_for(alternatives: Vec<Robot>, options: &Options) -> Vec<Robot> {
    if options.base_params && options.internal_parameters {
        Vec::new()
    } else {
        alternatives
    }
}

/// Phase 1 of a parsed robot (in its frames, with the other framings that compete) (in base parameters with `base`).
fn graph_of(
    robot: Robot,
    frame_alternatives: Vec<Robot>,
    options: &Options,
    base: Option<Arc<BaseSubstitution>>,
) -> Result<Model> {
    let mut symbols = Symbols::default();
    let ne = newton_euler::build(
        &robot,
        options.symbolic,
        true,
        base.as_deref(),
        &mut symbols,
    );
    let nog = newton_euler::build(
        &robot,
        options.symbolic,
        false,
        base.as_deref(),
        &mut symbols,
    );
    let mut param_values = ne.param_values;
    crate::recursion::joint_terms::register(
        &robot,
        options.symbolic,
        base.as_deref(),
        &mut symbols,
        &mut param_values,
    );
    let closure =
        crate::recursion::closure::build(&robot, options.active.as_deref(), &mut symbols)?;
    Ok(Model {
        robot,
        options: options.clone(),
        symbols,
        base,
        graph: ne.graph,
        tau: ne.tau,
        graph_nog: nog.graph,
        tau_nog: nog.tau,
        param_values,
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
        seconds: Vec::new(),
        centroidal: Default::default(),
        competing_base: Default::default(),
    })
}

/// Up to this many bodies a numeric model in base parameters also builds its recursions in standard ones.
const STANDARD_ALSO_BODIES: usize = 3;

/// Every output's customised recursion.
pub fn recursive_forms(model: &mut Model) -> Vec<OutputCode> {
    let own_base = model.base.clone();
    // the same outputs through the base parameters in every framing (the grouped parameters' zeros
    // customised away); the function of q, q', q'' is the same, P = Y theta = Y_b theta_b (symbolic: theta_b
    // = G theta computed first)
    let base = competing_base(model);
    // a numeric model whose base parameters compete builds no recursion in standard parameters: the base
    // parameters' recursion is the standard one with the grouped parameters' zeros customised away, never
    // dearer output by output on the robots measured but the smallest, where the standard ones cost next to
    // nothing to build and may save an addition
    let standard = base.is_none()
        || model.options.symbolic
        || model.robot.bodies.len() <= STANDARD_ALSO_BODIES;
    // framings may build identical graphs for some outputs: each is refactored once
    let framings = usize::from(standard)
        + model.frame_alternatives.len()
        + base.as_ref().map_or(0, |c| c.framings.len());
    let mut memo = crate::graph::opt::Memo::for_framings(framings);
    let mut out = if standard {
        recursive_all_memo(
            &mut Source {
                robot: &model.robot,
                symbolic: model.options.symbolic,
                base: own_base.as_deref(),
                symbols: &mut model.symbols,
            },
            &mut memo,
        )
    } else {
        Vec::new()
    };
    // the same outputs in other frames: each output keeps its cheapest recursion. A framing equal to one
    // built already gives the same recursions; a numeric model's framing that competes in base parameters is
    // not built in standard ones
    let mut built = vec![framing_key(&model.robot)];
    if let Some(c) = base.as_ref().filter(|_| !model.options.symbolic) {
        built.extend(c.framings.iter().map(framing_key));
    }
    for robot in &model.frame_alternatives {
        if !first_build(&mut built, framing_key(robot)) {
            continue;
        }
        keep_cheaper(
            &mut out,
            recursive_all_memo(
                &mut Source {
                    robot,
                    symbolic: model.options.symbolic,
                    base: own_base.as_deref(),
                    symbols: &mut model.symbols,
                },
                &mut memo,
            ),
        );
    }
    if let Some(c) = base {
        let (sub, framings) = (&c.sub, &c.framings);
        let mut built = Vec::new();
        for robot in framings {
            let key = if model.options.symbolic {
                framing_key(robot)
            } else {
                base_framing_key(robot)
            };
            if !first_build(&mut built, key) {
                continue;
            }
            let mut alt = recursive_all_memo(
                &mut Source {
                    robot,
                    symbolic: model.options.symbolic,
                    base: Some(sub),
                    symbols: &mut model.symbols,
                },
                &mut memo,
            );
            for a in &mut alt {
                a.in_base_parameters = true;
            }
            keep_cheaper(&mut out, alt);
        }
    }
    if let Some(c) = &model.closure {
        out.extend(crate::recursion::recursive::closure_codes(
            c,
            model.dof(),
            &model.symbols,
        ));
    }
    out
}

/// What makes two framings of one robot build the same recursions: its bodies (frames, parameters) and the
/// root frame's turn (gravity, loops and the floating base turn with it). Debug prints floats exactly.
fn framing_key(robot: &Robot) -> String {
    format!(
        "{:?}",
        (
            &robot.bodies,
            robot.base_rot,
            robot.gravity,
            &robot.floating,
            &robot.loops
        )
    )
}

/// `framing_key` for the recursions of a numeric model in base parameters, which take their inertial
/// parameters from the base parameters' values (`Builder::body_inertia`), not from the bodies: the bodies'
/// own parameters left out, and -0 written as 0 (a graph's constants are alike).
fn base_framing_key(robot: &Robot) -> String {
    let signless = |x: f64| x + 0.0;
    let pose = |(r, p): (Mat3, Vec3)| (r.map(|row| row.map(signless)), p.map(signless));
    let bodies: Vec<Body> = robot
        .bodies
        .iter()
        .map(|b| {
            let mut b = b.clone();
            b.inertia = Default::default();
            (b.rot, b.pos) = pose((b.rot, b.pos));
            b.axis = b.axis.map(signless);
            if let Some(f) = &mut b.frame {
                f.urdf_inertia = Default::default();
                (f.rot, f.pos) = pose((f.rot, f.pos));
            }
            b
        })
        .collect();
    format!(
        "{:?}",
        (
            &bodies,
            robot.base_rot.map(|row| row.map(signless)),
            robot.gravity,
            &robot.floating,
            &robot.loops
        )
    )
}

/// Whether a framing's `key` is not yet in `built` (then it is added).
fn first_build(built: &mut Vec<String>, key: String) -> bool {
    if built.contains(&key) {
        return false;
    }
    built.push(key);
    true
}

/// The framings a base-parameter substitution may be built in. The rules' slots are about their own frames
/// (`BaseSubstitution::about`), moved into any framing: every framing, and (with `Frames::Auto`) the
/// convention's frames the rules ran in, where the grouped parameters are exact zeros. The rank's slots are
/// the model's own parameters: only the framings whose parameters mean the same, those Y is computed in
/// (`identification::framings`).
fn base_framings(model: &Model, sub: &BaseSubstitution) -> Vec<Robot> {
    if sub.about.is_empty() {
        return crate::identify::framings(model)
            .into_iter()
            .cloned()
            .collect();
    }
    let mut framings: Vec<Robot> = model.framings().cloned().collect();
    if model.options.frames == Frames::Auto {
        framings.push(crate::robot::frames::convention(&model.robot));
    }
    framings
}

/// `exact_base_substitution` and the framings it is built in (`base_framings`), found on first use.
fn competing_base(model: &Model) -> Option<Arc<crate::model::CompetingBase>> {
    model
        .competing_base
        .get_or_init(|| {
            exact_base_substitution(model).map(|sub| {
                let framings = base_framings(model, &sub);
                Arc::new(crate::model::CompetingBase { sub, framings })
            })
        })
        .clone()
}

/// For a small model in standard parameters: its base-parameter substitution, when the grouping is exact to
/// rounding (`numeric::BASE_EXACT_TOL`); None otherwise (the recursions then stay the standard parameters'
/// alone). A symbolic model's parameters stay the user's: its base parameters are computed from them in
/// the recursion (`BaseSubstitution::computed`); not when they are its internal frames' parameters, whose
/// substitution the rules do not write (the model is then in neither the URDF's nor the rules' frames).
fn exact_base_substitution(model: &Model) -> Option<BaseSubstitution> {
    // with joint terms a friction coefficient may group with an inertial parameter (a constant gravity
    // torque), which only P's columns can tell apart from H's: those models keep their standard recursions
    if model.base.is_some()
        || !model.robot.joint_terms.is_empty()
        || (model.options.symbolic && model.options.internal_parameters)
        || model.robot.bodies.len() > crate::recursion::recursive::BASE_COMPETE_BODIES
    {
        return None;
    }
    let (mut sub, residual) = crate::identify::base_substitution(model).ok()?;
    if residual > crate::rules::numeric::BASE_EXACT_TOL {
        return None;
    }
    if model.options.symbolic {
        let defs: Vec<&[(usize, f64)]> = sub.base.iter().map(|p| p.terms.as_slice()).collect();
        sub.computed = Some(std::sync::Arc::new(crate::expr::base_sums::plan(&defs)));
    }
    Some(sub)
}

/// The model written in base parameters (what `generate` gives with `Options::base_params`): its robot's
/// recursions over the base parameters of its own regressor, unreduced. A model in base parameters already is
/// returned as it is.
pub fn in_base_parameters(model: &Model) -> Result<Model> {
    if model.base.is_some() {
        return Ok(model.clone());
    }
    let id = crate::identify::identify(model)?;
    let options = Options {
        base_params: true,
        ..model.options.clone()
    };
    let alternatives = alternatives_for(model.frame_alternatives.clone(), &options);
    let mut m = graph_of(
        model.robot.clone(),
        alternatives,
        &options,
        Some(Arc::new(id.substitution())),
    )?;
    m.outputs = recursive_forms(&mut m);
    Ok(m)
}

/// The model as export writes it: a reduced model as it is; otherwise its recursions (a graph-only model has
/// none yet) with the closed forms that are cheap to develop competing (h_G and H, each under a budget tied to
/// its recursion's cost: the ur5's closed H is 44/30 mul/add against the CRBA's 83/65), reduced, so that every
/// caller of an unreduced model gets the same code. Callers that export several targets keep this once.
pub fn prepared(model: &Model) -> Result<Cow<'_, Model>> {
    if model.reduction.is_some() {
        return Ok(Cow::Borrowed(model));
    }
    let mut m = model.clone();
    if m.outputs.is_empty() {
        m.outputs = crate::pipeline::recursive_forms(&mut m);
    }
    let competing: &[Output] = if m.closure.is_some() {
        &[Output::HG, Output::H, Output::B]
    } else {
        &[Output::HG, Output::H]
    };
    m.develop_competitive(competing, &mut |_, _, _| true)?;
    Ok(Cow::Owned(crate::reduce::reduce(
        &m,
        &crate::reduce::ReduceOptions {
            develop: crate::develop::Selection::None,
            ..Default::default()
        },
    )?))
}

/// The derivatives of P or the forward dynamics of a model with its outputs (`recursion::motion`); None for
/// any other output.
pub fn motion_code(model: &mut Model, out: Output) -> Option<OutputCode> {
    let n = model.dof();
    // the recursions of their own (the analytic derivatives, the articulated-body recursion) in every
    // framing the recursions compete in (the articulated-body recursion not in base parameters, barely
    // cheaper there for identifying the model a second time: design notes)
    let tree = crate::recursion::aba::Tree {
        robots: std::iter::once(&model.robot)
            .chain(&model.frame_alternatives)
            .collect(),
        symbolic: model.options.symbolic,
        base: model.base.as_deref(),
    };
    match out {
        Output::DP => {
            // and through the base parameters where P's recursions compete in them (their zeros customised
            // away, cheaper on the arms)
            let competing = competing_base(model);
            let base_tree = competing.as_ref().map(|c| crate::recursion::aba::Tree {
                robots: c.framings.iter().collect(),
                symbolic: model.options.symbolic,
                base: Some(&c.sub),
            });
            let mut trees = vec![(&tree, false)];
            trees.extend(base_tree.as_ref().map(|t| (t, true)));
            crate::recursion::motion::derivatives_code(
                &model.outputs,
                &trees,
                &mut model.symbols,
                n,
                model.robot.floating.is_some(),
            )
        }
        Output::FD => {
            let friction = crate::recursion::joint_terms::friction(
                &model.robot,
                &mut model.symbols,
                model.options.symbolic,
                model.base.as_deref(),
            );
            crate::recursion::motion::forward_dynamics_code(
                &model.outputs,
                model.closure.as_ref(),
                Some(&tree),
                friction.as_ref(),
                &mut model.symbols,
            )
        }
        _ => None,
    }
}

/// What an export prints: the model with every output's code chosen (`prepared`), the outputs asked for
/// (with a closed chain's closure and a parameter map by default, the regressor built when asked for), and
/// for a LaTeX document of Y or Yb the identification model and the regressor's developed entries.
pub struct Prepared<'a> {
    pub model: Cow<'a, Model>,
    pub outputs: Vec<Output>,
    pub identification: Option<(Identification, RegressorExpressions)>,
}

/// Everything an export of `asked` (in LaTeX when `latex`) prints, checked: outputs that do not apply to the
/// model are an error naming why.
pub fn prepare<'a>(model: &'a Model, asked: &[Output], latex: bool) -> Result<Prepared<'a>> {
    let model = prepared(model)?;
    let mut outputs: Vec<Output> = Vec::new();
    let mut wanted = asked.to_vec();
    // by default a closed chain also exports its closure (B, phi, J, the closed-chain inverse dynamics)
    let default = wanted == Output::ALL.to_vec();
    if model.closure.is_some() && default {
        wanted.extend(Output::CLOSURE);
    }
    // and a symbolic model in internal parameters the map from the URDF frames' parameters, as code
    if crate::identify::parameter_map::has_map(&model) && default && !latex {
        wanted.extend(Output::PARAMETERS);
    }
    // and a numeric floating base its centroidal momentum matrix
    if model.robot.floating.is_some() && model.symbols.param_names.is_empty() && default && !latex {
        wanted.extend(Output::FLOATING);
    }
    for o in &wanted {
        if o.is_closure() && model.closure.is_none() {
            return Err(Error::Argument(format!(
                "export: output {} is for closed chains, and robot \"{}\" has no loop_joint",
                o.name(),
                model.robot.name
            )));
        }
        if *o == Output::Ag && latex {
            return Err(Error::Argument(
                "export: output Ag (the centroidal momentum matrix) is written as code (--lang c, c-header, \
                 rust, js, ts, python, numpy or matlab), not in the LaTeX document"
                    .into(),
            ));
        }
        // dP's entries are expressions (developed and reduced below); FD's are quotients, code only
        if *o == Output::FD && latex {
            return Err(Error::Argument(format!(
                "export: output {} is written as code (--lang c, c-header, rust, js, ts, python, numpy or \
                 matlab); the LaTeX document does not list its entries",
                o.name()
            )));
        }
        if *o == Output::DP && latex && model.robot.floating.is_some() {
            return Err(Error::Argument(
                "export: output dP of a floating base is written as code (--lang c, c-header, rust, js, ts, \
                 python, numpy or matlab): its entries by the base's orientation are no developed expressions"
                    .into(),
            ));
        }
        if *o == Output::Theta && latex {
            return Err(Error::Argument(
                "export: output theta (the parameter map) is written as code (--lang c, c-header, rust, js, \
                 ts, python, numpy or matlab), not in the LaTeX document"
                    .into(),
            ));
        }
        if *o == Output::Theta && !crate::identify::parameter_map::has_map(&model) {
            return Err(Error::Argument(format!(
                "export: output theta (the internal frames' parameters from the URDF's) is for a symbolic \
                 model in internal parameters (--symbolic --internal-parameters) whose frames moved; robot \
                 \"{}\" {}",
                model.robot.name,
                if model.symbols.param_names.is_empty() {
                    "is numeric"
                } else if model.base.is_some() {
                    "is in base parameters"
                } else {
                    "has its parameters about the URDF's frames"
                }
            )));
        }
        if !outputs.contains(o) {
            outputs.push(*o);
        }
    }
    // identification outputs are built when asked for (a derivative per inertial parameter)
    let mut model = model;
    let identification = outputs.iter().any(|o| Output::IDENTIFICATION.contains(o));
    let mut id = None;
    if identification && !model.outputs.iter().any(|c| c.output == Output::Y) {
        let i = crate::identify::identify(&model)?;
        let m = model.to_mut();
        m.outputs.push(i.regressor.clone());
        m.outputs.push(i.base_regressor.clone());
        id = Some(i);
    }
    if outputs.contains(&Output::Theta) && !model.outputs.iter().any(|c| c.output == Output::Theta)
    {
        let m = model.to_mut();
        if let Some(code) = crate::identify::parameter_map::code(m) {
            m.outputs.push(code);
        }
    }
    if outputs.contains(&Output::Ag) && !model.outputs.iter().any(|c| c.output == Output::Ag) {
        let m = model.to_mut();
        let h = m
            .outputs
            .iter()
            .find(|c| c.output == Output::H)
            .ok_or_else(|| Error::Argument("export: the model has no inertia matrix".into()))?;
        let (g, nodes) =
            crate::recursion::centroidal::build(&m.robot, &h.graph, &h.nodes, &mut m.symbols)?;
        let code = crate::recursion::recursive::recursive_code(Output::Ag, &g, &nodes, &m.symbols);
        m.outputs.push(code);
    }
    // the LaTeX document of dP lists its entries dP_i/dq_j and dP_i/dq'_j, developed (and reduced, on a
    // reduced model) each under the limits; one past a limit is listed as not developed
    if latex && outputs.contains(&Output::DP) {
        let wanted = model.selected(&crate::model::Selection::Outputs(vec![Output::DP]))?;
        if wanted
            .iter()
            .any(|(k, ix)| model.developed_index(*k, ix).is_none())
        {
            let m = model.to_mut();
            for (k, ix) in wanted {
                let name = crate::expr::analytic::expr_name(k, &ix, m.dof());
                if let Err(e) = crate::reduce::develop_expression(m, &name, &mut |_, _, _| true) {
                    if m.not_developed(&name).is_none() {
                        return Err(e);
                    }
                }
            }
        }
    }
    // the derivatives of P and the forward dynamics are built when asked for, on the chosen forms (as code)
    for o in outputs
        .iter()
        .filter(|o| Output::MOTION.contains(o) && !latex)
    {
        if !model.outputs.iter().any(|c| c.output == *o) {
            let m = model.to_mut();
            if let Some(code) = motion_code(m, *o) {
                m.outputs.push(code);
            }
        }
    }
    // the LaTeX document of Y or Yb adds the base parameters and the regressor's developed entries
    let identification = match (latex && identification, id) {
        (false, _) => None,
        (true, id) => {
            let id = match id {
                Some(i) => i,
                None => crate::identify::identify(&model)?,
            };
            let rx = crate::identify::regressor::develop(&model, &id)?;
            Some((id, rx))
        }
    };
    Ok(Prepared {
        model,
        outputs,
        identification,
    })
}
