//! Crate-wide rules every phase obeys: the error type, the work limits and their stop reasons, the numerical
//! tolerances, the one random generator, the one sort and the one counting rule for operations.

pub mod cost;
pub mod error;
pub mod limits;
pub mod numeric;
pub mod rng;
pub mod sort;
