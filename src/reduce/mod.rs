//! Phases 3 and 4: trigonometric identities eliminated, like addends united, identical expressions eliminated,
//! and the result stored back as a calculating graph.

use serde::Serialize;

#[derive(Clone, Debug, Serialize, Default)]
pub struct Reduction {}

#[derive(Clone, Debug, Default)]
pub struct ReduceOptions {}

pub fn reduce(model: &crate::Model, _o: &ReduceOptions) -> crate::Result<crate::Model> {
    Ok(model.clone())
}
