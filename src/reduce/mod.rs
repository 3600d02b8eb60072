//! Phases 3 and 4: trigonometric identities eliminated, like addends united, identical expressions eliminated,
//! and the result stored back as a calculating graph.

use serde::Serialize;

#[derive(Clone, Debug, Serialize, Default)]
pub struct Reduction {}
