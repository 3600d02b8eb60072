//! symdyn: the closed-form symbolic dynamic model of a robot from its URDF,
//! P = H(q) q'' + q'^T C(q) q' + h_G(q) + B(q) sigma, by Racković's method (see ARCHITECTURE.md).
//!
//! The modules below are layers in the order data flows; each uses only the ones listed before it
//! (`tests/layers.rs` keeps it so).

// Index loops read like the formulas they implement (H_ij, C_ijk).
#![allow(clippy::needless_range_loop)]

pub mod rules;

pub mod expr;

pub mod robot;

pub mod graph;

pub mod recursion;

pub mod model;

pub mod develop;

pub mod reduce;

pub mod identify;

pub mod pipeline;

pub mod export;

#[cfg(target_family = "wasm")]
mod wasm;

#[cfg(not(target_family = "wasm"))]
pub mod cli;

pub use develop::{NotDeveloped, Selection};
pub use export::{export, ExportOptions, Target};
pub use expr::analytic::{ExprKind, Expression};
pub use model::{Dynamics, Form, Model, Options, State};
pub use pipeline::{generate, generate_developed, generate_graph, generate_with_progress};
pub use reduce::{reduce, ReduceOptions};
pub use rules::error::{Error, Result};
pub use rules::limits::Limits;
