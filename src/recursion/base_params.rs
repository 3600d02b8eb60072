//! A model in base parameters, as the recursion reads it: which base parameter stands in each standard
//! parameter's slot. The identification (the `identify` layer) finds the base parameters; the recursion builders
//! take this substitution as an argument.

use crate::expr::base_sums::Plan;
use crate::robot::{Mat3, Vec3};
use serde::Serialize;

/// Where a base parameter's definition comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// The closed-form grouping rules alone (exact coefficients from the frames' constants).
    Rules,
    /// The numerical decomposition added to it (least-squares coefficients), or found it alone.
    Rank,
}

impl Source {
    pub fn as_str(self) -> &'static str {
        match self {
            Source::Rules => "rules",
            Source::Rank => "rank",
        }
    }
}

/// One base parameter: `name` = sum of coefficient x standard parameter.
#[derive(Clone, Debug, Serialize)]
pub struct BaseParam {
    pub name: String,
    /// Index of the standard parameter it is named after (with coefficient 1 in its definition, unless the
    /// rules' frame is turned so that none of its body's has; then its internal parameter's index).
    pub keeps: usize,
    /// (standard parameter index, coefficient), in parameter order, the kept one first when it appears.
    pub terms: Vec<(usize, f64)>,
    /// As text: `ZZ2R = ZZ2 + 0.185 M3 + ...`.
    pub text: String,
    /// Whether the definition is the closed-form rules' alone or the numerical decomposition's.
    pub source: Source,
}

/// How a model in base parameters reads its inertial parameters: base parameter k stands in the slot of the
/// parameter it keeps, every other inertial parameter is zero. The kept parameters' columns span Y
/// (Y = Y_b G, checked to `GROUPING_TOL`), so P = Y theta = Y_b theta_b for every theta with theta_b = G theta;
/// Y does not depend on theta, so that recursion computes Y_b theta_b exactly: the model in base parameters.
/// With the rules the slots are the parameters about the internal frames the rules ran in (`about`), moved
/// into whatever frames a recursion uses.
#[derive(Clone, Debug, Serialize, Default)]
pub struct BaseSubstitution {
    /// For each parameter slot (10 per moving body, in order): the base parameter in its place and the factor
    /// it is taken with (1, or -1 where a definition was turned to read like its standard parameter), or None
    /// (the parameter is grouped into a base one, or does not affect P, and is set to zero).
    pub slot: Vec<Option<(usize, f64)>>,
    /// Per body, when the slots are the parameters about another frame than the standard parameters' (the
    /// rules' internal frames): that frame's pose in the URDF body frame.
    pub about: Vec<Option<(Mat3, Vec3)>>,
    /// The base parameters, with their definitions.
    pub base: Vec<BaseParam>,
    /// Their values from the URDF (theta_b).
    pub values: Vec<f64>,
    /// The standard parameters' names (what the definitions refer to).
    pub standard: Vec<String>,
    /// Their values from the URDF.
    pub standard_values: Vec<f64>,
    /// Some: the base parameters are computed from the standard ones inside the recursion, by this plan of
    /// shared sums (a symbolic model in its user's parameters, `Model::recursive_forms`); None: they are
    /// parameters of their own (or, numeric, constants).
    #[serde(skip)]
    pub computed: Option<std::sync::Arc<Plan>>,
}
