//! The command line, as a library function from arguments to output text (so it is testable).

mod args;
mod state;

use crate::develop::Selection;
use crate::model::{Form, Frames, Model, Options};
use crate::pipeline::{generate, generate_graph};
use crate::reduce::{reduce, ReduceOptions};
use crate::rules::error::{clip, Error, Result};
use args::{Cli, Command, ModelArgs, Source};
use clap::{CommandFactory, Parser};
use std::fmt::Write;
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
        Command::Eval { model, state, from } => cmd_eval(&model, &state, from),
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
        ..d
    }
}

/// The URDF text of ROBOT: the file of that name, else the bundled robot of that name.
fn robot_text(robot: &str) -> Result<String> {
    match std::fs::read_to_string(robot) {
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
    summary(&model, &mut out);
    Ok(out)
}

pub(crate) fn summary(model: &Model, out: &mut String) {
    let _ = writeln!(
        out,
        "robot {}: {} DOF, {} moving bodies, {} mode",
        model.robot.name,
        model.dof(),
        model.robot.bodies.len(),
        if model.options.symbolic {
            "symbolic"
        } else {
            "numeric"
        }
    );
    for (i, d) in model.robot.dofs.iter().enumerate() {
        let _ = writeln!(
            out,
            "  q{} = {} ({:?}{})",
            i + 1,
            d.joint,
            d.kind,
            if d.continuous { ", continuous" } else { "" }
        );
    }
    if let Some(cl) = &model.closure {
        let names = |ix: &[usize]| {
            ix.iter()
                .map(|&i| model.robot.dofs[i].joint.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            out,
            "closed chain: {} loops ({}), {} constraint rows ({}){}; driven: {}; passive: {}",
            model.robot.loops.len(),
            model
                .robot
                .loops
                .iter()
                .map(|l| format!("{} {:?}", l.name, l.kind).to_lowercase())
                .collect::<Vec<_>>()
                .join(", "),
            cl.rows.len(),
            cl.rows
                .iter()
                .map(|r| r.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            if cl.dropped.is_empty() {
                String::new()
            } else {
                format!("; identically zero, dropped: {}", cl.dropped.join(", "))
            },
            names(&cl.active),
            names(&cl.passive)
        );
    }
    let c = model.graph.counts(&model.tau, &model.symbols);
    let _ = writeln!(
        out,
        "phase 1, Newton-Euler graph: {} nodes, {} operations ({} mul, {} add, {} trig)",
        model.graph.len(),
        model.graph.op_nodes(&model.tau),
        c.mul,
        c.add,
        c.trig
    );
    let _ = writeln!(out, "output functions (customised recursion):");
    for o in &model.outputs {
        let c = o.recursive.unwrap_or_default();
        let _ = writeln!(
            out,
            "  {:<4} {} mul, {} add, {} trig",
            o.output.name(),
            c.mul,
            c.add,
            c.trig
        );
    }
    let _ = writeln!(out, "phase 2, fully developed expressions:");
    let _ = writeln!(out, "  {:<8} {:>8} {:>8}", "name", "addends", "factors");
    for e in &model.expressions {
        if !e.developed.is_zero() {
            let _ = writeln!(
                out,
                "  {:<8} {:>8} {:>8}",
                e.name,
                e.developed.len(),
                e.developed.factor_count()
            );
        }
    }
    let total: usize = model.expressions.iter().map(|e| e.developed.len()).sum();
    let _ = writeln!(
        out,
        "  total {} addends in {} non-zero expressions ({} cancelled addends dropped)",
        total,
        model
            .expressions
            .iter()
            .filter(|e| !e.developed.is_zero())
            .count(),
        model.dropped_addends()
    );
    not_developed(model, out);
}

/// The model's warnings on stderr, as every command gives them (stdout holds only the command's output).
fn warn(model: &Model) {
    let mut warning = String::new();
    near_right_angles(model, &mut warning);
    if !warning.is_empty() {
        eprint!("symdyn: {warning}");
    }
}

/// Inertias that are only nearly physical, and rpy angles probably meant as right angles, which keep the model
/// from being the customised one (names cut when long).
fn near_right_angles(model: &Model, out: &mut String) {
    for w in &model.robot.inertia_warnings {
        let _ = writeln!(out, "warning: {}", clip(w));
    }
    let near = &model.robot.near_right_angles;
    if near.is_empty() {
        return;
    }
    let worst = near.iter().fold(0.0f64, |a, n| a.max(n.distance));
    let _ = writeln!(
        out,
        "warning: {} rpy angles are near a multiple of pi/2 but not taken as one (sin/cos not exact, so the model \
         is larger than the customised one); snap them with --snap-angles {:.0e}:",
        near.len(),
        (worst * 2.0).max(1e-8)
    );
    for n in near.iter().take(8) {
        let _ = writeln!(
            out,
            "  {}: {} is {:.3e} from {}",
            clip(&n.element),
            n.value,
            n.distance,
            n.nearest
        );
    }
}

/// The expressions whose development was tried and did not complete, with the reason (first few in text).
fn not_developed(model: &Model, out: &mut String) {
    const SHOWN: usize = 12;
    if model.undeveloped.is_empty() {
        return;
    }
    let _ = writeln!(
        out,
        "  not developed ({}; their graph form stands in):",
        model.undeveloped.len()
    );
    for u in model.undeveloped.iter().take(SHOWN) {
        let _ = writeln!(out, "    {}: {}", u.name, u.message);
    }
    if model.undeveloped.len() > SHOWN {
        let _ = writeln!(
            out,
            "    ... and {} more (symdyn stats --json lists them all)",
            model.undeveloped.len() - SHOWN
        );
    }
}

fn cmd_eval(a: &ModelArgs, state: &Path, from: Source) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let opts = options(a);
    let closed = generate_graph(&text, &opts)?;
    if closed.closure.is_some() {
        return eval_closed(state, &closed);
    }
    let mut note = String::new();
    let (model, form) = match from {
        Source::Graph => (generate_graph(&text, &opts)?, Form::Graph),
        Source::Analytic | Source::Reduced => {
            let mut m = generate_graph(&text, &opts)?;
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
    let state = read_state(state, &model)?;
    let d = model.eval(&state, None, form)?;
    if !note.is_empty() {
        eprintln!("symdyn: {note}");
    }
    let v = serde_json::json!({
        "dof_names": model.dof_names(),
        "form": format!("{form:?}").to_lowercase(),
        "tau": d.tau, "M": d.m, "C": d.c, "g": d.g, "n": d.n,
    });
    Ok(serde_json::to_string_pretty(&v).unwrap_or_default() + "\n")
}

/// `eval` of a closed chain: the state completed, P at the driven joints, B and sigma, and the tree's model.
fn eval_closed(state: &Path, model: &Model) -> Result<String> {
    let state = read_state(state, model)?;
    let d = model.eval_closed(&state)?;
    let v = serde_json::json!({
        "dof_names": model.dof_names(),
        "form": "graph",
        "active": d.active, "q": d.q, "dq": d.dq, "ddq": d.ddq,
        "tau": d.tau, "B": d.b, "constraint_rows": d.constraint_rows, "sigma": d.sigma,
        "closure_residual": d.residual,
        "M": d.tree.m, "C": d.tree.c, "g": d.tree.g, "n": d.tree.n, "tree_tau": d.tree.tau,
    });
    Ok(serde_json::to_string_pretty(&v).unwrap_or_default() + "\n")
}

/// STATE.json (see `state`).
fn read_state(path: &Path, model: &Model) -> Result<crate::model::State> {
    let json = std::fs::read_to_string(path)
        .map_err(|e| Error::Argument(format!("cannot read {}: {e}", path.display())))?;
    state::parse(&json, model)
}

/// `symdyn trace ROBOT NAME`: the identity applications that reduced one expression.
fn cmd_trace(a: &ModelArgs, name: &str, json: bool) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let mut model = generate(&text, &options(a))?;
    let t = crate::export::trace::trace(&mut model, name)?;
    if json {
        return Ok(serde_json::to_string_pretty(&t).unwrap_or_default() + "\n");
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} addends developed, {} after {} identity applications",
        t.name, t.developed_addends, t.reduced_addends, t.identities
    );
    for (k, c) in &t.counts {
        let _ = writeln!(out, "  {k}: {c}");
    }
    for (i, s) in t.steps.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>5}. {}: {}  and  {}{}  ->  {}{}",
            i + 1,
            s.identity,
            s.compared[0],
            s.compared[1],
            s.also
                .iter()
                .map(|a| format!("  and  {a}"))
                .collect::<String>(),
            if s.produced.is_empty() {
                "0".to_string()
            } else {
                s.produced.join(" ")
            },
            if s.united.is_empty() {
                String::new()
            } else {
                format!("  (united: {})", s.united.join(", "))
            }
        );
    }
    if t.truncated {
        let _ = writeln!(out, "  ... (the first {} steps shown)", t.steps.len());
    }
    Ok(out)
}

fn cmd_stats(a: &ModelArgs, develop: Selection, json: bool) -> Result<String> {
    let text = robot_text(&a.robot)?;
    let model = generate(&text, &options(a))?;
    warn(&model);
    let r = reduced(&model, develop)?;
    let st = crate::model::stats::Stats::of(&r);
    let ident = if a.base_params {
        Some(crate::identify::identify(&r)?)
    } else {
        None
    };
    if json {
        let mut v = serde_json::to_value(&st).unwrap_or_default();
        if let Some(id) = &ident {
            v["base_parameters"] = serde_json::json!({
                "rank": id.rank, "standard": id.params, "unidentifiable": id.unidentifiable,
                "grouping": id.grouping, "grouping_residual": id.grouping_residual,
                "base": id.base.iter().map(|b| serde_json::json!({
                    "name": b.name, "text": b.text, "source": b.source,
                    "terms": b.terms.iter().map(|(j, k)| serde_json::json!([id.params[*j], k])).collect::<Vec<_>>(),
                })).collect::<Vec<_>>(),
                "values": id.base_values(&id.values),
            });
            let rx = crate::identify::regressor::develop(&r, id)?;
            v["regressor"] = serde_json::to_value(rx.stats(id, r.dof())).unwrap_or_default();
        }
        return Ok(serde_json::to_string_pretty(&v).unwrap_or_default() + "\n");
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "robot {} ({} DOF, {})",
        r.robot.name,
        r.dof(),
        if r.options.symbolic {
            "symbolic parameters"
        } else {
            "numeric parameters"
        }
    );
    let _ = writeln!(
        out,
        "\n{:<40} {:>9} {:>8} {:>8} {:>6}",
        "phase (all expressions)", "addends", "mul", "add", "trig"
    );
    for p in &st.phases {
        let _ = writeln!(
            out,
            "{:<40} {:>9} {:>8} {:>8} {:>6}",
            p.label, p.counts.addends, p.counts.ops.mul, p.counts.ops.add, p.counts.ops.trig
        );
    }
    let _ = writeln!(
        out,
        "identities applied: {}; identical expressions: {}; cancelled addends dropped: {}",
        st.identities, st.identical_expressions, st.dropped_addends
    );
    if !st.reduction_limited.is_empty() {
        let _ = writeln!(
            out,
            "reductions cut short by a limit (still exact, less reduced): {}",
            st.reduction_limited
                .iter()
                .map(|l| format!("{} ({})", l.name, l.limit))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let ap = st.approximations;
    let _ = writeln!(
        out,
        "numbers taken as exact by a tolerance (src/numeric.rs): {} cancelled addends, {} coefficients equated, \
         {} angle numbers gridded, {} constants rounded to 0, {} angles snapped to a multiple of pi/2; \
         internal frames: {} numbers snapped (parallel axes, zero normals, 0 and 1 entries), {} rounded to 12 digits",
        ap.cancelled,
        ap.equated,
        ap.gridded,
        ap.rounded,
        ap.snapped,
        ap.frames_snapped,
        ap.frames_rounded
    );
    let ne = st.newton_euler.ops;
    let _ = writeln!(
        out,
        "Newton-Euler graph of P: {} mul, {} add, {} trig",
        ne.mul, ne.add, ne.trig
    );
    let _ = writeln!(
        out,
        "\n{:<8} {:>10} {:>18} {:>18}",
        "output", "chosen", "closed mul/add", "recursive mul/add"
    );
    for o in &st.outputs {
        let show = |c: Option<crate::rules::cost::OpCounts>| {
            c.map_or("not developed".to_string(), |c| {
                format!("{}/{}", c.mul, c.add)
            })
        };
        let _ = writeln!(
            out,
            "{:<8} {:>10} {:>18} {:>18}",
            o.output.name(),
            format!("{:?}", o.chosen).to_lowercase(),
            show(o.closed),
            show(o.recursive)
        );
    }
    let in_base: Vec<&str> = st
        .outputs
        .iter()
        .filter(|o| o.in_base_parameters)
        .map(|o| o.output.name())
        .collect();
    if !in_base.is_empty() {
        let _ = writeln!(
            out,
            "recursions computed through the base parameters (the grouped parameters moved into those they group \
             with; the same results): {}",
            in_base.join(", ")
        );
    }
    for o in &st.outputs {
        if let Some(m) = o.mixed {
            let _ = writeln!(
                out,
                "{} mixed (some entries from the closed form, the others from the recursion): {}/{}",
                o.output.name(),
                m.mul,
                m.add
            );
        }
    }
    let _ = writeln!(
        out,
        "\n{:<8} {:>9} {:>9} {:>7} {:>7}",
        "expr", "addends", "reduced", "mul", "add"
    );
    for e in &st.expressions {
        let crate::model::stats::ExprStats::Developed {
            name,
            developed,
            reduced,
            ..
        } = e
        else {
            continue;
        };
        if developed.addends == 0 {
            continue;
        }
        let after = reduced.unwrap_or(*developed);
        let _ = writeln!(
            out,
            "{:<8} {:>9} {:>9} {:>7} {:>7}",
            name, developed.addends, after.addends, after.ops.mul, after.ops.add
        );
    }
    not_developed(&r, &mut out);
    if let Some(id) = &ident {
        let _ = writeln!(
            out,
            "\nbase parameters: {} of {} standard ({}); not identifiable: {}",
            id.rank,
            id.params.len(),
            id.method_text(),
            if id.unidentifiable.is_empty() {
                "none".to_string()
            } else {
                id.unidentifiable.join(" ")
            }
        );
        for (b, v) in id.base.iter().zip(id.base_values(&id.values)) {
            let _ = writeln!(out, "  {}    (= {v:.6}; {})", b.text, b.source.as_str());
        }
        let rs = crate::identify::regressor::develop(&r, id)?.stats(id, r.dof());
        match &rs.not_developed {
            Some(why) => {
                let _ = writeln!(out, "regressor entries not developed: {why}");
            }
            None => {
                let c = |k: crate::model::stats::Counts| {
                    format!(
                        "{} addends ({} mul, {} add)",
                        k.addends, k.ops.mul, k.ops.add
                    )
                };
                let _ = writeln!(
                    out,
                    "regressor Y: {} of {} entries non-zero; developed {}, reduced {}; its Y_b columns: developed {}, reduced {}",
                    rs.non_zero,
                    rs.entries,
                    c(rs.developed),
                    c(rs.reduced),
                    c(rs.base_developed),
                    c(rs.base_reduced)
                );
            }
        }
    }
    Ok(out)
}

/// `symdyn export`: the model as code or LaTeX; with `-o foo.c` the header `foo.h` is written beside it.
fn cmd_export(
    a: &ModelArgs,
    develop: Option<Selection>,
    target: crate::export::Target,
    outputs: Option<Vec<crate::reduce::Output>>,
    path: Option<&Path>,
) -> Result<String> {
    use crate::export::{c, export, ExportOptions, Target};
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
    let mut code = export(&model, target, &eo)?;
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
        write(&h, &export(&model, Target::CHeader, &eo)?)?;
        written.push(h.display().to_string());
    }
    write(path, &code)?;
    Ok(format!("wrote {}\n", written.join(", ")))
}
