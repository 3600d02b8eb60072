//! The algebra of fully developed expressions: variables (with angles for sin and cos), monomials, polynomials.

pub mod angle;
pub mod fxhash;
pub mod poly;
pub mod symbols;

pub use angle::Angle;
pub use poly::{Mono, Poly};
pub use symbols::{Symbols, Var, VarId};
