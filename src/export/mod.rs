//! Export: LaTeX and code (C, Rust, JavaScript/TypeScript, Python/NumPy, MATLAB/Octave) from a model.
//!
//! Code comes from the chosen graph of each output (`reduce::OutputCode`) through one shared emitter
//! (`emit`): sines and cosines computed once at the top, one named intermediate per operation node, so the
//! operation counts written in each file's header are the counts of its code. URDF names reach the code only
//! as the sanitised identifier prefix and as escaped text in comments (`names`).

pub mod c;
pub mod emit;
pub mod header;
pub mod js;
pub mod latex;
pub mod latex_identification;
pub mod matlab;
pub mod names;
pub mod order;
pub mod python;
pub mod rust;
pub mod sincos;
pub mod syntax;
pub mod trace;

use crate::model::Model;
use crate::pipeline::Prepared;
use crate::reduce::Output;
use crate::rules::error::{Error, Result};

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

/// The model as text in `target`: code from each output's chosen form (the recursion, or the closed form
/// where `reduce` found it cheaper); LaTeX from the expressions developed so far (`pipeline::prepare`).
pub fn export(model: &Model, target: Target, options: &ExportOptions) -> Result<String> {
    Ok(print(&prepare(model, target, options)?, target))
}

/// What `export` prints in `target`, prepared once for every code target (a C file and its header print
/// the same forward dynamics and derivatives, which are built here).
pub fn prepare<'a>(
    model: &'a Model,
    target: Target,
    options: &ExportOptions,
) -> Result<Prepared<'a>> {
    if options.outputs.is_empty() && target != Target::Latex {
        return Err(Error::Argument(
            "export: no outputs selected (choose from P, H, hG, n, C, h)".into(),
        ));
    }
    crate::pipeline::prepare(model, &options.outputs, target == Target::Latex)
}

/// What `prepare` made, as text in `target`.
pub fn print(p: &Prepared, target: Target) -> String {
    let model = &*p.model;
    let funcs = emit::functions(model, &p.outputs);
    match target {
        // with Y or Yb asked for, the base parameters and the regressor's entries too
        Target::Latex => match &p.identification {
            Some((id, rx)) => {
                latex::document_with(model, &latex_identification::latex_sections(model, id, rx))
            }
            None => latex::document(model),
        },
        Target::C => c::source(model, &funcs),
        Target::CHeader => c::header(model, &funcs),
        Target::Rust => rust::module(model, &funcs),
        Target::Js => js::module(model, &funcs, false),
        Target::Ts => js::module(model, &funcs, true),
        Target::Python => python::module(model, &funcs, false),
        Target::Numpy => python::module(model, &funcs, true),
        Target::Matlab => matlab::file(model, &funcs),
    }
}
