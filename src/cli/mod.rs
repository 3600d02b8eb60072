//! The command line, as a library function from arguments to output text (so it is testable).

mod args;
mod state;

use crate::error::{Error, Result};
use crate::model::{generate, generate_graph, Form, Model, Options};
use args::Args;
use std::fmt::Write;

const USAGE: &str = "usage:
  symdyn generate ROBOT [--symbolic] [--max-addends N] [--no-mimic]
  symdyn stats ROBOT [--symbolic] [--json]
  symdyn eval ROBOT --state STATE.json [--from graph|analytic|reduced] [--symbolic]
  symdyn export ROBOT --lang c|c-header|rust|js|ts|python|numpy|matlab|latex [--symbolic] [--outputs P,H,hG,n,C] [-o FILE]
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
        "stats" => cmd_stats(&args),
        "export" => cmd_export(&args),
        "help" | "--help" | "-h" => Ok(USAGE.to_string()),
        other => Err(Error::Argument(format!(
            "unknown command \"{other}\"\n{USAGE}"
        ))),
    }
}

fn options(a: &Args) -> Result<Options> {
    let mut o = Options {
        symbolic: a.flag("symbolic"),
        mimic: !a.flag("no-mimic"),
        ..Options::default()
    };
    if let Some(n) = a.value("max-addends") {
        o.max_addends = n
            .parse()
            .map_err(|_| Error::Argument(format!("--max-addends: not a number: {n}")))?;
    }
    Ok(o)
}

fn robot_text(a: &Args) -> Result<String> {
    let path = a
        .positional(0)
        .ok_or_else(|| Error::Argument(format!("missing ROBOT\n{USAGE}")))?;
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
        other => {
            return Err(Error::Argument(format!(
                "--from: expected graph, analytic or reduced, got \"{other}\""
            )))
        }
    };
    let path = a
        .value("state")
        .ok_or_else(|| Error::Argument("eval needs --state STATE.json".into()))?;
    let json = std::fs::read_to_string(path)
        .map_err(|e| Error::Argument(format!("cannot read {path}: {e}")))?;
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

fn cmd_stats(a: &Args) -> Result<String> {
    let text = robot_text(a)?;
    let model = generate(&text, &options(a)?)?;
    let r = crate::reduce::reduce(&model, &Default::default())?;
    let red = r.reduction.as_ref().expect("reduce fills the reduction");
    if a.flag("json") {
        let exprs: Vec<_> = r
            .expressions
            .iter()
            .map(|e| {
                let before = crate::stats::flat(&e.developed, &r.symbols);
                let after = crate::stats::flat(e.best(), &r.symbols);
                serde_json::json!({"name": e.name, "developed": before, "reduced": after})
            })
            .collect();
        let v = serde_json::json!({
            "robot": r.robot.name, "dof_names": r.dof_names(), "symbolic": r.options.symbolic,
            "phases": red.phases, "identities": red.identities, "identical_expressions": red.identical_expressions,
            "newton_euler": red.newton_euler, "dropped_addends": r.dropped_addends(),
            "outputs": red.outputs.iter().map(|o| serde_json::json!({"output": o.output, "chosen": o.chosen, "closed": o.closed, "recursive": o.recursive})).collect::<Vec<_>>(),
            "expressions": exprs,
        });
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
    for p in &red.phases {
        let _ = writeln!(
            out,
            "{:<40} {:>9} {:>8} {:>8} {:>6}",
            p.label, p.counts.addends, p.counts.mul, p.counts.add, p.counts.trig
        );
    }
    let _ = writeln!(
        out,
        "identities applied: {}; identical expressions: {}; cancelled addends dropped: {}",
        red.identities,
        red.identical_expressions,
        r.dropped_addends()
    );
    let ne = red.newton_euler;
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
    for o in &red.outputs {
        let rec = o
            .recursive
            .map_or("-".to_string(), |c| format!("{}/{}", c.mul, c.add));
        let _ = writeln!(
            out,
            "{:<8} {:>10} {:>18} {:>18}",
            o.output.name(),
            format!("{:?}", o.chosen).to_lowercase(),
            format!("{}/{}", o.closed.mul, o.closed.add),
            rec
        );
    }
    let _ = writeln!(
        out,
        "\n{:<8} {:>9} {:>9} {:>7} {:>7}",
        "expr", "addends", "reduced", "mul", "add"
    );
    for e in &r.expressions {
        if e.developed.is_zero() {
            continue;
        }
        let after = crate::stats::flat(e.best(), &r.symbols);
        let _ = writeln!(
            out,
            "{:<8} {:>9} {:>9} {:>7} {:>7}",
            e.name,
            e.developed.len(),
            after.addends,
            after.mul,
            after.add
        );
    }
    Ok(out)
}

/// `symdyn export`: the model as code or LaTeX; with `-o foo.c` the header `foo.h` is written beside it.
fn cmd_export(a: &Args) -> Result<String> {
    use crate::export::{c, export, ExportOptions, Target};
    let lang = a.value("lang").unwrap_or("c");
    let target = Target::parse(lang).ok_or_else(|| {
        Error::Argument(format!(
            "--lang: unknown target \"{lang}\" (c, c-header, rust, js, ts, python, numpy, matlab, latex)"
        ))
    })?;
    let mut eo = ExportOptions::default();
    if let Some(list) = a.value("outputs") {
        eo.outputs = list
            .split(',')
            .filter(|s| !s.trim().is_empty())
            .map(|s| {
                crate::reduce::Output::parse(s.trim()).ok_or_else(|| {
                    Error::Argument(format!(
                        "--outputs: unknown output \"{s}\" (P, H, hG, n, C)"
                    ))
                })
            })
            .collect::<Result<_>>()?;
    }
    let text = robot_text(a)?;
    let model = generate(&text, &options(a)?)?;
    let model = crate::reduce::reduce(&model, &Default::default())?;
    let mut code = export(&model, target, &eo)?;
    let Some(path) = a.value("o") else {
        return Ok(code);
    };
    let write = |p: &std::path::Path, s: &str| {
        std::fs::write(p, s)
            .map_err(|e| Error::Argument(format!("cannot write {}: {e}", p.display())))
    };
    let path = std::path::Path::new(path);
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
