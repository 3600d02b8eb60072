//! The command line, as a library function from arguments to output text (so it is testable).

mod args;
mod state;
mod text;

use crate::develop::Selection;
use crate::model::{Form, Frames, Model, Options};
use crate::pipeline::{generate, generate_graph};
use crate::reduce::{reduce, ReduceOptions};
use crate::rules::error::{Error, Result};
use args::{Cli, Command, ModelArgs, Source};
use clap::{CommandFactory, Parser};

use std::path::Path;

/// Runs `symdyn ARGV...` (ARGV without the program name): the text for standard output, or the error for
/// standard error. Help and `--version` are output; clap's usage errors are errors (exit code 2, like ours).
pub fn run(argv: &[String]) -> Result<String> {
    let argv = std::iter::once("symdyn".to_string()).chain(argv.iter().cloned());
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => return clap_outcome(e),
    };
    let Some(command) = cli.command else {
        return Ok(with_newline(Cli::command().render_help().to_string()));
    };
    match command {
        Command::Generate { model, develop } => {
            cmd_generate(&model, develop.develop.unwrap_or(Selection::Default))
        }
        Command::Stats {
            model,
            develop,
            json,
        } => cmd_stats(&model, develop.develop.unwrap_or(Selection::Default), json),
        Command::Eval {
            model,
            state,
            from,
            derivatives,
        } => cmd_eval(&model, &state, from, derivatives),
        Command::Export {
            model,
            develop,
            lang,
            outputs,
            output,
        } => cmd_export(
            &model,
            develop.develop,
            lang,
            outputs.map(|o| o.0),
            output.as_deref(),
        ),
        Command::Trace {
            model,
            expression,
            json,
        } => cmd_trace(&model, &expression, json),
        Command::Identify {
            model,
            data,
            validate,
            format,
        } => cmd_identify(&model, &data, validate.as_deref(), format),
        Command::Excite {
            model,
            harmonics,
            period,
            limits,
            samples,
            coefficients,
        } => cmd_excite(
            &model,
            harmonics as usize,
            period,
            limits,
            samples as usize,
            coefficients.as_deref(),
        ),
        Command::Completions { shell } => {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "symdyn", &mut script);
            Ok(String::from_utf8_lossy(&script).into_owned())
        }
    }
}

/// What clap's "error" means: help and version are the output asked for; the rest are usage errors, in
/// clap's words (with its suggestion), the subcommand case worded as before ("unknown command").
fn clap_outcome(e: clap::Error) -> Result<String> {
    use clap::error::ErrorKind;
    let text = e.render().to_string();
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => Ok(with_newline(text)),
        kind => {
            let text = text.strip_prefix("error: ").unwrap_or(&text).trim_end();
            let text = match kind {
                ErrorKind::InvalidSubcommand => {
                    text.replacen("unrecognized subcommand", "unknown command", 1)
                }
                _ => text.to_string(),
            };
            Err(Error::Argument(text))
        }
    }
}

fn with_newline(mut s: String) -> String {
    if !s.ends_with('\n') {
        s.push('\n');
    }
    s
}

fn options(a: &ModelArgs) -> Options {
    let d = Options::default();
    // a flag that changes nothing says so (each command builds its options once)
    if a.internal_parameters && !a.symbolic {
        eprintln!(
            "symdyn: warning: --internal-parameters has no effect without --symbolic (a numeric model's \
             parameters are the URDF's numbers)"
        );
    } else if a.internal_parameters && a.frames == Frames::Urdf {
        eprintln!(
            "symdyn: warning: --internal-parameters has no effect with --frames urdf (the model is built in \
             the URDF's frames, whose parameters it takes)"
        );
    }
    Options {
        symbolic: a.symbolic,
        base_params: a.base_params,
        mimic: !a.no_mimic,
        active: a.active.as_ref().map(|list| {
            list.split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(str::to_string)
                .collect()
        }),
        snap_angles: a.snap_angles.unwrap_or(d.snap_angles),
        max_addends: a.max_addends.unwrap_or(d.max_addends),
        frames: a.frames,
        internal_parameters: a.internal_parameters,
        deadline_ms: a.deadline.map(|s| (s * 1000.0).round() as u64),
        grouping: a.grouping,
        floating_base: a.floating_base,
        joint_terms: crate::robot::JointTerms {
            armature: a.armature,
            ..a.friction.as_ref().map(|f| f.0).unwrap_or_default()
        },
        ..d
    }
}

/// The URDF text of ROBOT: the file of that name, else the bundled robot of that name.
fn robot_text(robot: &str) -> Result<String> {
    // bytes that are not UTF-8 become U+FFFD: the URDF reader says what the file is (binary, or text with a
    // stray Latin-1 letter in a comment, which still reads)
    match std::fs::read(robot).map(|b| String::from_utf8_lossy(&b).into_owned()) {
        Ok(t) => Ok(t),
        Err(e) => match crate::robot::bundled::robot(robot) {
            Some(t) => Ok(t.to_string()),
            None if Path::new(robot).exists() => {
                Err(Error::Argument(format!("cannot read {robot}: {e}")))
            }
            None => Err(Error::Argument(format!(
                "{robot} is neither a file nor a bundled robot ({})",
                args::bundled_names()
            ))),
        },
    }
}

fn reduced(model: &Model, develop: Selection) -> Result<Model> {
    reduce(
        model,
        &ReduceOptions {
            develop,
            ..ReduceOptions::default()
        },
    )
}

fn cmd_generate(a: &ModelArgs, develop: Selection) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let mut model = generate(&text, &options(a))?;
    warn(&model);
    model.develop_selection(&develop, &mut |_, _, _| true)?;
    let mut out = String::new();
    text::summary(&model, &mut out);
    Ok(out)
}

/// The model's warnings on stderr, in every command that reads a robot (stdout holds only the command's output).
fn warn(model: &Model) {
    let mut warning = String::new();
    text::near_right_angles(model, &mut warning);
    if !warning.is_empty() {
        eprint!("symdyn: {warning}");
    }
    if let Some(note) = model.robot.floating_base_note() {
        eprintln!("symdyn: {note}");
    }
}

fn cmd_eval(a: &ModelArgs, state: &Path, from: Source, derivatives: bool) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let opts = options(a);
    let graph = generate_graph(&text, &opts)?;
    warn(&graph);
    let json = read_file(state)?;
    let tau = state::parse_tau(&json, &graph)?;
    if graph.closure.is_some() {
        return eval_closed(&json, &graph, tau.as_deref(), derivatives);
    }
    let mut note = String::new();
    let (model, form) = match from {
        Source::Graph => (graph, Form::Graph),
        Source::Analytic | Source::Reduced => {
            let mut m = graph;
            if m.dof() > crate::rules::limits::C_TENSOR_DOF {
                note = format!(
                    "the developed form of a model over {} DOF is not formed (its C tensor alone has {} \
                     expressions); evaluating the graph instead",
                    crate::rules::limits::C_TENSOR_DOF,
                    crate::expr::analytic::count(crate::ExprKind::C, m.dof())
                );
                (m, Form::Graph)
            } else {
                m.develop_selection(&Selection::All, &mut |_, _, _| true)?;
                if let Some(u) = m.undeveloped.first() {
                    note = format!("{}; evaluating the graph instead", u.message);
                    (m, Form::Graph)
                } else if from == Source::Reduced {
                    (reduced(&m, Selection::All)?, Form::Reduced)
                } else {
                    (m, Form::Developed)
                }
            }
        }
    };
    let mut state = state::parse(&json, &model)?;
    // the forward dynamics (from the graph's recursions), and the rest at the acceleration it gives
    if let Some(t) = &tau {
        state.ddq = model.forward_dynamics(&state.q, &state.dq, t, None)?;
    }
    let d = model.eval(&state, None, form)?;
    if !note.is_empty() {
        eprintln!("symdyn: {note}");
    }
    let mut v = serde_json::json!({
        "dof_names": model.dof_names(),
        "form": format!("{form:?}").to_lowercase(),
        "tau": d.tau, "M": d.m, "C": d.c, "g": d.g, "n": d.n,
    });
    if model.robot.floating.is_some() && model.symbols.param_names.is_empty() {
        v["Ag"] = serde_json::json!(model.centroidal_map(&state)?);
    }
    if tau.is_some() {
        v["ddq"] = serde_json::json!(state.ddq);
    }
    if derivatives {
        let dp = model.eval_derivatives(&state, None)?;
        v["dtau_dq"] = serde_json::json!(dp.dtau_dq);
        v["dtau_ddq"] = serde_json::json!(dp.dtau_ddq);
    }
    finite_json(&v)
}

/// `eval`'s result as JSON text, refused when a number in it is not finite (JSON would show it as null): the
/// state's values (or the robot's) overflow double precision there.
fn finite_json(v: &serde_json::Value) -> Result<String> {
    fn first_null(v: &serde_json::Value, at: &mut String) -> bool {
        let mut within = |key: String, x: &serde_json::Value| {
            let len = at.len();
            at.push_str(&key);
            let found = first_null(x, at);
            if !found {
                at.truncate(len);
            }
            found
        };
        match v {
            serde_json::Value::Null => true,
            serde_json::Value::Array(xs) => xs
                .iter()
                .enumerate()
                .any(|(i, x)| within(format!("[{i}]"), x)),
            serde_json::Value::Object(m) => m.iter().any(|(k, x)| within(format!(".{k}"), x)),
            _ => false,
        }
    }
    let mut at = String::new();
    if first_null(v, &mut at) {
        return Err(Error::Argument(format!(
            "eval: the result {} is not finite: the state's values (or the robot's) overflow double precision",
            at.trim_start_matches('.')
        )));
    }
    Ok(serde_json::to_string_pretty(v).unwrap_or_default() + "\n")
}

/// `eval` of a closed chain: the state completed, P at the driven joints, B and sigma, and the tree's model;
/// with `tau` (the driven joints'), q'' by the forward dynamics at the completed q, q'.
fn eval_closed(
    json: &str,
    model: &Model,
    tau: Option<&[f64]>,
    derivatives: bool,
) -> Result<String> {
    let mut state = state::parse(json, model)?;
    if let Some(t) = tau {
        let assembled = model.complete(&state)?;
        state.q = assembled.q;
        state.dq = assembled.dq;
        state.ddq = model.forward_dynamics(&state.q, &state.dq, t, None)?;
    }
    let d = model.eval_closed(&state)?;
    let mut v = serde_json::json!({
        "dof_names": model.dof_names(),
        "form": "graph",
        "active": d.active, "q": d.q, "dq": d.dq, "ddq": d.ddq,
        "tau": d.tau, "B": d.b, "constraint_rows": d.constraint_rows, "sigma": d.sigma,
        "closure_residual": d.residual,
        "M": d.tree.m, "C": d.tree.c, "g": d.tree.g, "n": d.tree.n, "tree_tau": d.tree.tau,
    });
    if derivatives {
        let completed = crate::model::State {
            q: d.q.clone(),
            dq: d.dq.clone(),
            ddq: d.ddq.clone(),
        };
        let dp = model.eval_derivatives(&completed, None)?;
        v["tree_dtau_dq"] = serde_json::json!(dp.dtau_dq);
        v["tree_dtau_ddq"] = serde_json::json!(dp.dtau_ddq);
    }
    finite_json(&v)
}

/// STATE.json's text.
fn read_file(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| Error::Argument(format!("cannot read {}: {e}", path.display())))
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| Error::Argument(format!("cannot read {}: {e}", path.display())))
}

/// `symdyn identify ROBOT --data TRAIN.csv`: the base parameters estimated from a recording.
fn cmd_identify(
    a: &ModelArgs,
    data: &Path,
    validate: Option<&Path>,
    format: args::Format,
) -> Result<String> {
    use crate::identify::estimate;
    let text = robot_text(&a.robot)?;
    let model = generate_graph(&text, &options(a))?;
    warn(&model);
    // what the model can be identified as is said before the recordings are read
    estimate::check_model(&model)?;
    let id = crate::identify::identify(&model)?;
    let joints = model.dof_names();
    let train = estimate::read_csv(
        &read_text(data)?,
        &joints,
        &data.display().to_string(),
        true,
    )?;
    let test = match validate {
        Some(p) => Some(estimate::read_csv(
            &read_text(p)?,
            &joints,
            &p.display().to_string(),
            true,
        )?),
        None => None,
    };
    let e = estimate::estimate(&model, &id, &train, test.as_ref())?;
    for w in &e.warnings {
        eprintln!("symdyn: warning: {w}");
    }
    match format {
        args::Format::Json => Ok(serde_json::to_string_pretty(&e).unwrap_or_default() + "\n"),
        args::Format::Text => Ok(text::identification(&id, &e)),
    }
}

/// `symdyn excite ROBOT`: an exciting trajectory as CSV samples (and its coefficients).
fn cmd_excite(
    a: &ModelArgs,
    harmonics: usize,
    period: f64,
    limits: bool,
    samples: usize,
    coefficients: Option<&Path>,
) -> Result<String> {
    use crate::identify::excitation;
    let text = robot_text(&a.robot)?;
    let model = generate_graph(&text, &options(a))?;
    warn(&model);
    let id = crate::identify::identify(&model)?;
    let bounds = excitation::Bounds::of(&model.robot, limits);
    let t = excitation::optimise(
        &model,
        &id,
        &excitation::Settings::new(harmonics, period),
        &bounds,
    )?;
    eprintln!(
        "symdyn: condition number {:.4e} ({} evaluations)",
        t.condition_number, t.evaluations
    );
    if let Some(p) = coefficients {
        let json = serde_json::to_string_pretty(&t.coefficients_json(&model.dof_names()))
            .unwrap_or_default();
        std::fs::write(p, json + "\n")
            .map_err(|e| Error::Argument(format!("cannot write {}: {e}", p.display())))?;
    }
    Ok(t.csv(&model.dof_names(), samples))
}

/// `symdyn trace ROBOT NAME`: the identity applications that reduced one expression.
fn cmd_trace(a: &ModelArgs, name: &str, json: bool) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let mut model = generate(&text, &options(a))?;
    warn(&model);
    let t = crate::export::trace::trace(&mut model, name)?;
    if json {
        return Ok(serde_json::to_string_pretty(&t).unwrap_or_default() + "\n");
    }
    Ok(text::trace(&t))
}

fn cmd_stats(a: &ModelArgs, develop: Selection, json: bool) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let model = generate(&text, &options(a))?;
    warn(&model);
    let r = reduced(&model, develop)?;
    let st = crate::model::stats::Stats::of(&r);
    // the base parameters and the regressor's developed entries, for both layouts
    let ident = if a.base_params {
        let id = crate::identify::identify(&r)?;
        let rs = crate::identify::regressor::develop(&r, &id)?.stats(&id, r.dof());
        Some((id, rs))
    } else {
        None
    };
    if json {
        let mut v = serde_json::to_value(&st).unwrap_or_default();
        if let Some((id, rs)) = &ident {
            v["base_parameters"] = id.base_parameters_json(false);
            v["regressor"] = serde_json::to_value(rs).unwrap_or_default();
        }
        return Ok(serde_json::to_string_pretty(&v).unwrap_or_default() + "\n");
    }
    Ok(text::stats(
        &r,
        &st,
        ident.as_ref().map(|(id, rs)| (id, rs)),
    ))
}

/// `symdyn export`: the model as code or LaTeX; with `-o foo.c` the header `foo.h` is written beside it.
fn cmd_export(
    a: &ModelArgs,
    develop: Option<Selection>,
    target: crate::export::Target,
    outputs: Option<Vec<crate::reduce::Output>>,
    path: Option<&Path>,
) -> Result<String> {
    use crate::export::{c, print, ExportOptions, Target};
    // the header goes beside the C file with the extension .h: a path that already ends so would be both
    if let Some(p) = path.filter(|p| target == Target::C && p.with_extension("h") == *p) {
        return Err(Error::Argument(format!(
            "export --lang c -o \"{}\": the C source and its header would be the same file; give the source's \
             path (foo.c: the header is written beside it as foo.h), or --lang c-header for the header alone",
            p.display()
        )));
    }
    let mut eo = ExportOptions::default();
    if let Some(outputs) = outputs {
        eo.outputs = outputs;
    }
    let text = robot_text(&a.robot)?;
    let model = generate(&text, &options(a))?;
    warn(&model);
    // code from an unreduced model: the recursion, with h_G's closed form competing (see `export`);
    // LaTeX: the expressions
    let model = match (target, develop) {
        (Target::Latex, None) => reduced(&model, Selection::Default)?,
        (_, Some(develop)) => reduced(&model, develop)?,
        // prepared once for the code and its header
        _ => crate::pipeline::prepared(&model)?.into_owned(),
    };
    let prepared = crate::export::prepare(&model, target, &eo)?;
    let mut code = print(&prepared, target);
    let Some(path) = path else {
        return Ok(code);
    };
    let write = |p: &std::path::Path, s: &str| {
        std::fs::write(p, s)
            .map_err(|e| Error::Argument(format!("cannot write {}: {e}", p.display())))
    };
    let mut written = vec![path.display().to_string()];
    if target == Target::C {
        let h = path.with_extension("h");
        let hname = h
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_else(|| c::header_name(&model));
        let default = format!("#include \"{}\"", c::header_name(&model));
        code = code.replacen(
            &default,
            &format!("#include \"{}\"", hname.replace(['"', '\\', '\n'], "_")),
            1,
        );
        write(&h, &print(&prepared, Target::CHeader))?;
        written.push(h.display().to_string());
    }
    write(path, &code)?;
    Ok(format!("wrote {}\n", written.join(", ")))
}
