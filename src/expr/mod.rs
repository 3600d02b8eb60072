//! The algebra of fully developed expressions: variables (with angles for sin and cos), monomials, polynomials.

pub mod analytic;
pub mod angle;
pub mod base_sums;
pub mod cost;
pub mod fourier;
pub mod fxhash;
pub mod pair_sums;
pub mod poly;
pub mod symbols;
pub mod trig;

pub use angle::Angle;
pub use poly::{Mono, Poly};
pub use symbols::{Symbols, Var, VarId};
