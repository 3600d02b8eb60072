//! symdyn: the closed-form symbolic dynamic model of a robot from its URDF,
//! P = H(q) q'' + q'^T C(q) q' + h_G(q), by Rackovic's method (see DESIGN.md).
//!
//! `generate` (URDF -> calculating graph -> fully developed expressions), `reduce` (trigonometric identities,
//! identical expressions, reduced graph), `export` (LaTeX and code).

// Index loops read like the formulas they implement (H_ij, C_ijk).
#![allow(clippy::needless_range_loop)]

pub mod analytic;
pub mod base_sums;
pub mod bundled;
#[cfg(not(target_family = "wasm"))]
pub mod cli;
pub mod closed_eval;
pub mod closure;
pub mod constant_sinking;
pub mod crba;
pub mod develop;
pub mod error;
pub mod export;
pub mod expr;
pub mod forms;
pub mod graph;
pub mod graph_opt;
pub mod grouping;
pub mod horner;
pub mod identification;
pub mod kinematics;
pub mod limits;
pub mod model;
pub mod newton_euler;
pub mod numeric;
pub mod pair_sums;
pub mod parameter_map;
pub mod recursive;
pub mod reduce;
pub mod regressor;
pub mod rng;
pub mod robot;
pub mod stats;
pub mod trig_plan;
pub mod value_numbering;
#[cfg(target_family = "wasm")]
mod wasm;

pub use analytic::{ExprKind, Expression};
pub use develop::{NotDeveloped, Selection};
pub use error::{Error, Result};
pub use export::{export, ExportOptions, Target};
pub use limits::Limits;
pub use model::{
    generate, generate_developed, generate_graph, generate_with_progress, Dynamics, Form, Model,
    Options, State,
};
pub use reduce::{reduce, ReduceOptions};
