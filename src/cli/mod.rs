//! The command line, as a library function from arguments to output text (so it is testable).

mod args;
mod state;

use crate::error::{Error, Result};
use crate::model::{generate, generate_graph, Form, Model, Options};
use args::Args;
use std::fmt::Write;

const USAGE: &str = "usage:
  symdyn generate ROBOT [--symbolic] [--max-addends N]
  symdyn eval ROBOT --state STATE.json [--from graph|analytic|reduced] [--symbolic]
ROBOT is a URDF file or the name of a bundled robot (puma560, stanford, rx90, planar2r).
";

pub fn run(argv: &[String]) -> Result<String> {
    let Some((cmd, rest)) = argv.split_first() else {
        return Ok(USAGE.to_string());
    };
    let args = Args::parse(rest)?;
    match cmd.as_str() {
        "generate" => cmd_generate(&args),
        "eval" => cmd_eval(&args),
        "help" | "--help" | "-h" => Ok(USAGE.to_string()),
        other => Err(Error::Argument(format!("unknown command \"{other}\"\n{USAGE}"))),
    }
}

fn options(a: &Args) -> Result<Options> {
    let mut o = Options { symbolic: a.flag("symbolic"), ..Options::default() };
    if let Some(n) = a.value("max-addends") {
        o.max_addends = n.parse().map_err(|_| Error::Argument(format!("--max-addends: not a number: {n}")))?;
    }
    Ok(o)
}

fn robot_text(a: &Args) -> Result<String> {
    let path = a.positional(0).ok_or_else(|| Error::Argument(format!("missing ROBOT\n{USAGE}")))?;
    match std::fs::read_to_string(path) {
        Ok(t) => Ok(t),
        Err(e) => match crate::bundled::robot(path) {
            Some(t) => Ok(t.to_string()),
            None => Err(Error::Argument(format!("cannot read {path}: {e}"))),
        },
    }
}

fn cmd_generate(a: &Args) -> Result<String> {
    let text = robot_text(a)?;
    let model = generate(&text, &options(a)?)?;
    let mut out = String::new();
    summary(&model, &mut out);
    Ok(out)
}

pub(crate) fn summary(model: &Model, out: &mut String) {
    let _ = writeln!(out, "robot {}: {} DOF, {} moving bodies, {} mode", model.robot.name, model.dof(), model.robot.bodies.len(), if model.options.symbolic { "symbolic" } else { "numeric" });
    for (i, d) in model.robot.dofs.iter().enumerate() {
        let _ = writeln!(out, "  q{} = {} ({:?}{})", i + 1, d.joint, d.kind, if d.continuous { ", continuous" } else { "" });
    }
    let c = model.graph.counts(&model.tau, &model.symbols);
    let _ = writeln!(out, "phase 1, Newton-Euler graph: {} nodes, {} operations ({} mul, {} add, {} trig)", model.graph.len(), model.graph.op_nodes(&model.tau), c.mul, c.add, c.trig);
    let _ = writeln!(out, "phase 2, fully developed expressions:");
    let _ = writeln!(out, "  {:<8} {:>8} {:>8}", "name", "addends", "factors");
    for e in &model.expressions {
        if !e.developed.is_zero() {
            let _ = writeln!(out, "  {:<8} {:>8} {:>8}", e.name, e.developed.len(), e.developed.factor_count());
        }
    }
    let total: usize = model.expressions.iter().map(|e| e.developed.len()).sum();
    let _ = writeln!(out, "  total {} addends in {} non-zero expressions ({} cancelled addends dropped)", total, model.expressions.iter().filter(|e| !e.developed.is_zero()).count(), model.dropped_addends());
}

fn cmd_eval(a: &Args) -> Result<String> {
    let text = robot_text(a)?;
    let opts = options(a)?;
    let from = a.value("from").unwrap_or("analytic");
    let mut note = String::new();
    let (model, form) = match from {
        "graph" => (generate_graph(&text, &opts)?, Form::Graph),
        "analytic" | "reduced" => match generate(&text, &opts) {
            Ok(mut m) => {
                if from == "reduced" {
                    m = crate::reduce::reduce(&m, &Default::default())?;
                    (m, Form::Reduced)
                } else {
                    (m, Form::Developed)
                }
            }
            Err(e @ Error::Budget { .. }) => {
                note = format!("{e}; evaluating the graph instead");
                (generate_graph(&text, &opts)?, Form::Graph)
            }
            Err(e) => return Err(e),
        },
        other => return Err(Error::Argument(format!("--from: expected graph, analytic or reduced, got \"{other}\""))),
    };
    let path = a.value("state").ok_or_else(|| Error::Argument("eval needs --state STATE.json".into()))?;
    let json = std::fs::read_to_string(path).map_err(|e| Error::Argument(format!("cannot read {path}: {e}")))?;
    let state = state::parse(&json, &model)?;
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
