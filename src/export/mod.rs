//! Export: LaTeX and code (C, Rust, JavaScript/TypeScript, Python/NumPy, MATLAB/Octave) from a model.
//!
//! Code comes from the chosen graph of each output (`reduce::OutputCode`) through one shared emitter
//! (`emit`): sines and cosines computed once at the top, one named intermediate per operation node, so the
//! operation counts written in each file's header are the counts of its code. URDF names reach the code only
//! as the sanitised identifier prefix and as escaped text in comments (`names`).

pub mod c;
pub mod emit;
pub mod js;
pub mod latex;
pub mod latex_identification;
pub mod matlab;
pub mod names;
pub mod python;
pub mod rust;
pub mod sincos;
pub mod trace;

use crate::model::Model;
use crate::reduce::Output;
use crate::rules::error::{Error, Result};
use std::borrow::Cow;

/// What to emit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Latex,
    C,
    CHeader,
    Rust,
    Js,
    Ts,
    Python,
    Numpy,
    Matlab,
}

impl Target {
    pub const ALL: [Target; 9] = [
        Target::Latex,
        Target::C,
        Target::CHeader,
        Target::Rust,
        Target::Js,
        Target::Ts,
        Target::Python,
        Target::Numpy,
        Target::Matlab,
    ];

    pub fn parse(s: &str) -> Option<Target> {
        Some(match s {
            "latex" | "tex" => Target::Latex,
            "c" => Target::C,
            "c-header" | "h" => Target::CHeader,
            "rust" | "rs" => Target::Rust,
            "js" | "javascript" => Target::Js,
            "ts" | "typescript" => Target::Ts,
            "python" | "py" => Target::Python,
            "numpy" => Target::Numpy,
            "matlab" | "octave" | "m" => Target::Matlab,
            _ => return None,
        })
    }

    /// The usual file name extension.
    pub fn extension(self) -> &'static str {
        match self {
            Target::Latex => "tex",
            Target::C => "c",
            Target::CHeader => "h",
            Target::Rust => "rs",
            Target::Js => "mjs",
            Target::Ts => "ts",
            Target::Python | Target::Numpy => "py",
            Target::Matlab => "m",
        }
    }

    /// A file name for the robot's export: `<prefix>_dynamics.<ext>` (MATLAB needs exactly this name).
    pub fn file_name(self, model: &Model) -> String {
        format!(
            "{}_dynamics.{}",
            names::prefix(&model.robot.name),
            self.extension()
        )
    }
}

/// Options of `export`.
#[derive(Clone, Debug)]
pub struct ExportOptions {
    /// Which functions to emit (default: all).
    pub outputs: Vec<Output>,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            outputs: Output::ALL.to_vec(),
        }
    }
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

/// The model as text in `target`: code from each output's chosen form (the recursion, or the closed form
/// where `reduce` found it cheaper); LaTeX from the expressions developed so far (`prepared`).
pub fn export(model: &Model, target: Target, options: &ExportOptions) -> Result<String> {
    if options.outputs.is_empty() && target != Target::Latex {
        return Err(Error::Argument(
            "export: no outputs selected (choose from P, H, hG, n, C, h)".into(),
        ));
    }
    let model = prepared(model)?;
    let mut outputs: Vec<Output> = Vec::new();
    let mut wanted = options.outputs.clone();
    // by default a closed chain also exports its closure (B, phi, J, the closed-chain inverse dynamics)
    let default = wanted == Output::ALL.to_vec();
    if model.closure.is_some() && default {
        wanted.extend(Output::CLOSURE);
    }
    // and a symbolic model in internal parameters the map from the URDF frames' parameters, as code
    if crate::identify::parameter_map::has_map(&model) && default && target != Target::Latex {
        wanted.extend(Output::PARAMETERS);
    }
    for o in &wanted {
        if o.is_closure() && model.closure.is_none() {
            return Err(Error::Argument(format!(
                "export: output {} is for closed chains, and robot \"{}\" has no loop_joint",
                o.name(),
                model.robot.name
            )));
        }
        if *o == Output::Theta && target == Target::Latex {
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
    let funcs = emit::functions(&model, &outputs);
    Ok(match target {
        // with Y or Yb asked for, the base parameters and the regressor's entries too
        Target::Latex if identification => {
            let id = match id {
                Some(i) => i,
                None => crate::identify::identify(&model)?,
            };
            latex::document_with(&model, &latex_identification::latex_sections(&model, &id)?)
        }
        Target::Latex => latex::document(&model),
        Target::C => c::source(&model, &funcs),
        Target::CHeader => c::header(&model, &funcs),
        Target::Rust => rust::module(&model, &funcs),
        Target::Js => js::module(&model, &funcs, false),
        Target::Ts => js::module(&model, &funcs, true),
        Target::Python => python::module(&model, &funcs, false),
        Target::Numpy => python::module(&model, &funcs, true),
        Target::Matlab => matlab::file(&model, &funcs),
    })
}
