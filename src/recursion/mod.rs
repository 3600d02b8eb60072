//! Phase 1: the Newton-Euler calculating graph of the robot and every output's customised recursion (the
//! Newton-Euler recursion, the composite-rigid-body recursion for H, the loop-closure constraints of a closed
//! chain), built over the graph of `crate::graph`.

pub mod aba;
pub mod base_params;
pub mod centroidal;
pub mod closure;
pub mod crba;
pub mod forms;
pub mod jacobian;
pub mod joint_terms;
pub mod kinematics;
pub mod motion;
pub mod newton_euler;
pub mod recursive;
pub mod rnea_derivatives;
