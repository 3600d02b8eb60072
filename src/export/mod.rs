//! Export: LaTeX and code (C, Rust, JavaScript/TypeScript, Python, MATLAB/Octave) from a model.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::reduce::Output;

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

/// The model as text in `target` (the model is reduced first if it is not).
pub fn export(_model: &Model, _target: Target, _options: &ExportOptions) -> Result<String> {
    Err(Error::Argument("export is not implemented yet".into()))
}
